//! The default time step holds a very viscous liquid: the leapfrog limit of
//! `systems/src/integrate/mod.rs` (nu dt M / h^2 <= 1.5) is part of Eqs. 21-24's minimum.

use droplet::scene::{PAPER_SCENE, Scene};

#[test]
fn a_liquid_at_100_times_water_viscosity_runs_with_the_default_time_step() {
    // Oh = 0.26 at R = 2 mm, N = 1261: with the acoustic step alone (nu dt M / h^2 = 2.5) this
    // failed the density limit at 1.4 ms; 10 ms is 70% of its exact decay time 1/gamma.
    let overrides = ["fluid.viscosity=0.1".to_string(), "run={end_time: 0.01}".to_string()];
    let scene = Scene::parse(PAPER_SCENE, &overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    assert!(summary.max_density_deviation < 0.01, "{}", summary.max_density_deviation);
}

/// Verlet's viscous update is forward Euler within each step, so only the diffusion limit
/// dt <= 0.125 h^2 / nu (scaled by the operator's stiffness) binds it: at 100 times water's
/// viscosity it takes a quarter of the leapfrog's steps for the same run (measured 19488
/// against 81200 over 60.9 ms, with the same period and damping to 0.03%).
#[test]
fn verlet_runs_a_very_viscous_liquid_in_fewer_steps() {
    let run = |integrator: &str| {
        let overrides = [
            "fluid.viscosity=0.1".to_string(),
            "numerics.viscous_operator=monaghan_cleary".to_string(),
            format!("numerics.integrator={integrator}"),
            "run={end_time: 0.01}".to_string(),
        ];
        let scene = Scene::parse(PAPER_SCENE, &overrides).unwrap();
        let out = tempfile::tempdir().unwrap();
        let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
        assert!(summary.completed(), "{integrator}: {:?}", summary.ending);
        assert!(summary.max_density_deviation < 0.01, "{integrator}: {}", summary.max_density_deviation);
        summary.steps
    };
    let (leapfrog, verlet) = (run("leapfrog"), run("verlet"));
    // The leapfrog's limit 1.5 h^2/(nu M) with M = 50 against 0.125 h^2/nu: 4.2 times.
    assert!(verlet * 4 <= leapfrog, "verlet {verlet} steps, leapfrog {leapfrog}");
}
