//! Property test of the neighbour grid: for random clouds, with particles exactly on cell
//! edges, pairs exactly one support apart, duplicates and far outliers, every pair within the
//! support is among the candidates, before and after the particles move, and no candidate is
//! farther than the search radius plus what the two particles may have moved since.

use droplet_systems::kernel::Wendland2D;
use droplet_systems::pairs::neighbours::{Neighbours, SKIN};
use droplet_systems::particles::components::Position;
use glam::DVec2;
use proptest::prelude::*;

fn check(nb: &Neighbours, x: &[DVec2], kernel: &Wendland2D) -> Result<(), TestCaseError> {
    let farthest = (1.0 + 2.0 * SKIN) * kernel.support();
    for i in 0..x.len() {
        let got = nb.of(i);
        for j in 0..x.len() {
            let r = (x[i] - x[j]).length();
            if j != i && r < kernel.support() {
                prop_assert!(got.contains(&(j as u32)), "pair {} {} at {} is not a candidate", i, j, r);
            }
        }
        let mut sorted = got.to_vec();
        sorted.sort();
        sorted.dedup();
        prop_assert_eq!(sorted.len(), got.len(), "particle {} has a candidate twice", i);
        for &j in got {
            prop_assert!(j as usize != i, "particle {} is its own candidate", i);
            prop_assert!((x[i] - x[j as usize]).length() < farthest, "candidate {} of {} too far", j, i);
        }
    }
    Ok(())
}

fn positions(x: &[DVec2]) -> Vec<Position> {
    x.iter().map(|&p| Position(p)).collect()
}

/// A random cloud for smoothing length `h`, all in the quadrant x, y >= 0 with a particle at
/// the origin, so that the grid's cells start there and `edge` points sit on cell edges.
#[derive(Debug, Clone)]
struct Cloud {
    h: f64,
    x: Vec<DVec2>,
}

fn cloud() -> impl Strategy<Value = Cloud> {
    let h = prop_oneof![Just(1.0), Just(0.25), 0.05f64..5.0];
    let unit = || (0.0f64..1.0, 0.0f64..1.0);
    (
        h,
        1.0f64..30.0,
        prop::collection::vec(unit(), 0..200),
        prop::collection::vec((0u32..12, 0u32..12, any::<bool>(), 0.0f64..1.0), 0..24),
        prop::collection::vec(unit(), 0..8),
        prop::collection::vec(unit(), 0..3),
        prop::collection::vec(0usize..1000, 0..4),
    )
        .prop_map(|(h, size, random, edges, at_support, outliers, duplicates)| {
            let support = 3.0 * h;
            // The search cell is the support plus the skin, as the grid builds it.
            let cell = support + SKIN * support;
            let side = size * support;
            let mut x = vec![DVec2::ZERO];
            x.extend(random.iter().map(|&(a, b)| side * DVec2::new(a, b)));
            for &(i, j, both, t) in &edges {
                let y = if both { j as f64 * cell } else { t * side };
                x.push(DVec2::new(i as f64 * cell, y));
            }
            for &(a, b) in &at_support {
                let p = side * DVec2::new(a, b);
                x.extend([p, p + DVec2::new(support, 0.0), p + DVec2::new(0.0, support)]);
            }
            x.extend(outliers.iter().map(|&(a, b)| 1000.0 * support * DVec2::new(0.5 + a, b)));
            for &k in &duplicates {
                let p = x[k % x.len()];
                x.push(p);
            }
            Cloud { h, x }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn candidates_hold_every_pair_within_the_support(c in cloud(), moves in prop::collection::vec((0.0f64..1.0, 0.0f64..std::f64::consts::TAU), 1..4)) {
        let kernel = Wendland2D::new(c.h);
        let mut x = c.x.clone();
        let mut nb = Neighbours::default();
        nb.rebuild(&positions(&x), &kernel);
        check(&nb, &x, &kernel)?;
        // Moves of up to a fifth of the support: some within half the skin (the candidates
        // serve), some beyond (a new search).
        for (k, &(size, angle)) in moves.iter().enumerate() {
            for (i, p) in x.iter_mut().enumerate() {
                let turn = angle + 0.7 * (i + k) as f64;
                *p += 0.2 * size * kernel.support() * DVec2::from_angle(turn);
            }
            nb.rebuild(&positions(&x), &kernel);
            check(&nb, &x, &kernel)?;
        }
    }
}

#[test]
fn empty_and_single_particle_clouds_have_no_pairs() {
    let kernel = Wendland2D::new(1.0);
    let mut nb = Neighbours::default();
    nb.rebuild(&[], &kernel);
    nb.rebuild(&[Position(DVec2::new(3.0, -2.0))], &kernel);
    assert!(nb.of(0).is_empty());
}
