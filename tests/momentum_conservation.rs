//! Pressure, viscous and IIF forces act in equal and opposite pairs, so total momentum is
//! conserved to round-off (Eqs. 15, 35); CSF, a body force on the surface only, is not tested.

use droplet::run::build;
use droplet::scene::Scene;
use droplet_systems::components::{Position, PreviousVelocity, Velocity};

const STATIC: &str = include_str!("../scenarios/static_iif_331.yaml");

fn total_momentum_ratio(model: &str) -> f64 {
    let scene = Scene::parse(STATIC, &[format!("surface_tension={model}")]).unwrap();
    let mut sim = build(&scene);
    // An irregular start in position and velocity, so that no force cancels by symmetry;
    // the random velocities carry momentum, which the forces must not change.
    let mut seed = 7u64;
    let mut angle = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        glam::DVec2::from_angle((seed >> 11) as f64 / (1u64 << 53) as f64 * std::f64::consts::TAU)
    };
    let mut q = sim.world.query::<(&mut Position, &mut Velocity, &mut PreviousVelocity)>();
    for (mut x, mut v, mut v_prev) in q.iter_mut(&mut sim.world) {
        x.0 += 2.0e-5 * angle();
        v.0 = 1.0e-2 * angle();
        v_prev.0 = v.0;
    }
    let before = momentum(&mut sim);
    for _ in 0..200 {
        sim.step();
    }
    assert!(sim.diagnostics().failure.is_none(), "{:?}", sim.diagnostics().failure);
    let (after, scale) = momentum(&mut sim);
    assert!(scale > 0.0);
    (after - before.0).length() / scale
}

/// (sum m v, sum m |v|)
fn momentum(sim: &mut droplet_systems::Simulation) -> (glam::DVec2, f64) {
    let m = sim.discretisation().mass;
    let w = &mut sim.world;
    w.query::<&Velocity>()
        .iter(w)
        .fold((glam::DVec2::ZERO, 0.0), |(p, s), v| (p + m * v.0, s + m * v.0.length()))
}

#[test]
fn pressure_and_viscous_forces_conserve_momentum() {
    let ratio = total_momentum_ratio("{model: none}");
    // Round-off of ~1e3 pair sums per particle over 200 steps: far below 1e-12.
    assert!(ratio < 1e-12, "|change of sum m v| / sum m |v| = {ratio:e}");
}

#[test]
fn iif_forces_conserve_momentum() {
    let ratio = total_momentum_ratio("{model: iif, strength: 0.001}");
    assert!(ratio < 1e-12, "|change of sum m v| / sum m |v| = {ratio:e}");
}
