//! Free-surface geometry on the paper's ring packing before anything moves (Eqs. 27-29).

use droplet::run::build;
use droplet::scene::Scene;
use droplet_systems::particles::components::{Curvature, Normal, Position, PositionDivergence, SurfaceFlag};

const STATIC: &str = include_str!("../../scenarios/paper/static_csf_331.yaml");

/// (x, div r, surface, normal, kappa) of one particle.
type Row = (glam::DVec2, f64, bool, glam::DVec2, f64);

/// Every particle of the static scene at `spacing`, probed at t = 0, and the radius.
fn probe(spacing: f64) -> (f64, Vec<Row>) {
    let scene = Scene::parse(STATIC, &[format!("geometry.spacing={spacing:e}")]).unwrap();
    let mut sim = build(&scene);
    sim.probe_surface();
    let w = &mut sim.world;
    let rows = w
        .query::<(&Position, &PositionDivergence, &SurfaceFlag, &Normal, &Curvature)>()
        .iter(w)
        .map(|(x, d, s, n, k)| (x.0, d.0, s.0, n.0, k.0))
        .collect();
    (scene.ring().unwrap().radius, rows)
}

#[test]
fn div_r_is_two_inside_and_only_the_outer_ring_is_surface() {
    for spacing in [1.0e-4, 5.0e-5, 2.5e-5] {
        let (radius, rows) = probe(spacing);
        for (x, div, surface, _, _) in &rows {
            let depth = radius - x.length();
            let outer = depth < 0.5 * spacing;
            assert_eq!(*surface, outer, "spacing {spacing}: particle at r = {} (div r {div})", x.length());
            if depth > 3.0 * spacing {
                // Full support: the ring packing is not a lattice, and the discrete sum
                // ranges over [1.979, 2.067] (worst at the centre, where rings are sparse).
                assert!((div - 2.0).abs() < 0.07, "spacing {spacing}: div r {div} at depth {depth}");
            } else if !outer {
                // The second ring must sit clearly above the threshold 1.5 (measured >= 1.79).
                assert!(*div > 1.7, "spacing {spacing}: div r {div} just inside the surface");
            }
        }
    }
}

#[test]
fn curvature_of_the_initial_ring_is_one_over_r() {
    for spacing in [1.0e-4, 5.0e-5, 2.5e-5] {
        let (radius, rows) = probe(spacing);
        let surface: Vec<_> = rows.iter().filter(|r| r.2).collect();
        let mean = surface.iter().map(|r| r.4 * radius).sum::<f64>() / surface.len() as f64;
        // The claim: kappa R = 1 on the ring to 0.1% (measured: 1 to 1e-6).
        assert!((mean - 1.0).abs() < 1e-3, "spacing {spacing}: mean kappa R = {mean}");
        for (x, _, _, n, kappa) in &surface {
            // Normals point inward and radial to 1e-5 in the cosine.
            assert!(n.dot(-x.normalize()) > 1.0 - 1e-5, "normal {n} at {x}");
            // Per particle, Eq. 29 divides the small tangential errors of the colour-gradient
            // normals by the spacing: measured within 1.6% at N = 4921, tolerance 2%.
            assert!((kappa * radius - 1.0).abs() < 0.02, "spacing {spacing}: kappa R = {}", kappa * radius);
        }
    }
}
