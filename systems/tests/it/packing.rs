//! The paper's ring packing (its particle counts), the spatial order that keeps neighbours
//! close in memory, and the area-preserving stretch to the paper's ellipse.

use droplet_systems::particles::packing::*;
use glam::DVec2;
use std::f64::consts::PI;
#[test]
fn ring_packing_counts_match_the_paper() {
    for (rings, n) in [(11, 331), (21, 1261), (31, 2791), (41, 4921)] {
        let x = ring_packing(1.0e-3, rings);
        assert_eq!(x.len(), n);
        let outer = x.iter().map(|p| p.length()).fold(0.0, f64::max);
        assert!((outer - 1.0e-3).abs() < 1e-15);
    }
}

#[test]
fn spatial_order_is_a_permutation_that_keeps_cells_together() {
    let x = ring_packing(1.0e-3, 21);
    let order = spatial_order(&x, 1.0e-4);
    let mut seen = order.clone();
    seen.sort();
    assert_eq!(seen, (0..x.len()).collect::<Vec<_>>());
    // Neighbours in space sit closer in memory: the mean index distance of the pairs
    // within 3 spacings is smaller than in the ring order, where radial neighbours are
    // a ring (6b particles) apart.
    let mut rank = vec![0; x.len()];
    for (k, &i) in order.iter().enumerate() {
        rank[i] = k;
    }
    let (mut ring_gap, mut z_gap, mut pairs) = (0usize, 0usize, 0usize);
    for i in 0..x.len() {
        for j in 0..i {
            if (x[i] - x[j]).length() < 3.0e-4 {
                ring_gap += i - j;
                z_gap += rank[i].abs_diff(rank[j]);
                pairs += 1;
            }
        }
    }
    println!("mean index gap: ring {}, Z-order {}", ring_gap / pairs, z_gap / pairs);
    assert!(z_gap < ring_gap);
}

#[test]
fn stretch_preserves_area_and_gives_the_paper_semi_axes() {
    let theta = 0.55 * PI;
    let mut p = vec![DVec2::new(2.0e-3, 0.0), DVec2::new(0.0, 2.0e-3)];
    stretch(&mut p, theta);
    // docs/theory.md section 4: semi-axes 2.164 mm (x) and 1.848 mm (y), to the quoted digits.
    assert!((p[0].x - 2.164e-3).abs() < 0.5e-6, "{}", p[0].x);
    assert!((p[1].y - 1.848e-3).abs() < 0.5e-6, "{}", p[1].y);
    assert!((p[0].x * p[1].y / 4.0e-6 - 1.0).abs() < 1e-12);
}
