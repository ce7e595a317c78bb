//! The neighbour grid on fixed clouds: its candidates right after a search are exactly the
//! pairs within the search radius, and they serve until a particle moves half the skin.

use droplet_systems::kernel::Wendland2D;
use droplet_systems::pairs::neighbours::*;
use droplet_systems::particles::components::Position;
use glam::DVec2;

fn brute_force(x: &[DVec2], radius: f64) -> Vec<Vec<u32>> {
    (0..x.len())
        .map(|i| {
            (0..x.len() as u32)
                .filter(|&j| j as usize != i && (x[i] - x[j as usize]).length() < radius)
                .collect()
        })
        .collect()
}

#[test]
fn matches_brute_force_and_grows_past_a_full_row() {
    // A jittered lattice plus a dense clump (more than 64 in range) and a far outlier.
    let mut x = Vec::new();
    let mut seed = 12345u64;
    let mut rand = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for a in 0..30 {
        for b in 0..30 {
            x.push(DVec2::new(a as f64 + 0.3 * rand(), b as f64 + 0.3 * rand()));
        }
    }
    for _ in 0..100 {
        x.push(DVec2::new(10.0 + 0.5 * rand(), 10.0 + 0.5 * rand()));
    }
    x.push(DVec2::new(1.0e3, -4.0e2));
    // Exactly on cell edges.
    x.push(DVec2::new(3.0, 3.0));
    x.push(DVec2::new(6.0, 3.0));
    let kernel = Wendland2D::new(1.0);
    let mut nb = Neighbours::default();
    nb.rebuild(&x.iter().map(|&p| Position(p)).collect::<Vec<_>>(), &kernel);
    // Right after a search the candidates are exactly the pairs within the search radius.
    let expected = brute_force(&x, (1.0 + SKIN) * kernel.support());
    for (i, exp) in expected.iter().enumerate() {
        let mut got = nb.of(i).to_vec();
        got.sort();
        assert_eq!(&got, exp, "particle {i}");
    }
    assert_eq!(nb.searches, 1);
}

#[test]
fn candidates_serve_until_a_particle_moves_half_the_skin() {
    let kernel = Wendland2D::new(1.0);
    let mut x: Vec<DVec2> =
        (0..20).flat_map(|a| (0..20).map(move |b| DVec2::new(a as f64, b as f64))).collect();
    let mut nb = Neighbours::default();
    // Every pair within the support is a candidate, and no candidate is farther than
    // the search radius plus the two particles' allowed moves.
    let check = |nb: &Neighbours, x: &[DVec2]| {
        let farthest = (1.0 + 2.0 * SKIN) * kernel.support();
        for (i, within) in brute_force(x, kernel.support()).iter().enumerate() {
            let got = nb.of(i);
            assert!(within.iter().all(|j| got.contains(j)), "particle {i}: {within:?} not in {got:?}");
            assert!(got.iter().all(|&j| (x[i] - x[j as usize]).length() < farthest), "particle {i}");
        }
    };
    let positions = |x: &[DVec2]| x.iter().map(|&p| Position(p)).collect::<Vec<_>>();
    nb.rebuild(&positions(&x), &kernel);
    // Pairs exactly one support apart enter it when two particles close in, each by a
    // little less than half the skin: no new search, yet they are candidates.
    let step = 0.45 * SKIN * kernel.support();
    x[0].x += step;
    x[60].x -= step;
    nb.rebuild(&positions(&x), &kernel);
    check(&nb, &x);
    assert_eq!(nb.searches, 1);
    x[5].y += 0.6 * SKIN * kernel.support();
    nb.rebuild(&positions(&x), &kernel);
    check(&nb, &x);
    assert_eq!(nb.searches, 2);
}
