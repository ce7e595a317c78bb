//! The same scene gives bit-identical results from run to run with the same thread count,
//! and across thread counts: every pair sum runs per particle in a fixed order, the only
//! parallel reductions (max |a|, nearest pair) are exact whatever the grouping, and the
//! diagnostics sum over fixed chunks.

use droplet::run::build;
use droplet::scene::Scene;
use droplet_systems::particles::components::{
    Acceleration, Curvature, Density, DensityRate, Normal, Position, PositionDivergence, PressureTerm,
    PreviousDensity, PreviousVelocity, Velocity, Volume,
};

const STEPS: usize = 150;

fn scene(model: &str) -> Scene {
    let text = include_str!("../../scenarios/paper/static_csf_331.yaml");
    // Stretched, so that the state is not symmetric and every stage does work.
    Scene::parse(text, &[format!("surface_tension={model}"), "geometry.stretch_theta=1.7".into()]).unwrap()
}

/// The bits of every stored quantity of every particle after STEPS steps in a pool of `threads`.
fn state_bits(scene: &Scene, threads: usize) -> Vec<u64> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut sim = build(scene);
        for _ in 0..STEPS {
            sim.step();
        }
        assert!(sim.diagnostics().failure.is_none(), "{:?}", sim.diagnostics().failure);
        let w = &mut sim.world;
        let mut bits = Vec::new();
        let mut q = w.query::<(
            (&Position, &Velocity, &Density, &Volume, &PressureTerm, &PreviousVelocity, &PreviousDensity),
            (&DensityRate, &Acceleration, &PositionDivergence, &Normal, &Curvature),
        )>();
        for ((x, v, rho, vol, p, v_prev, rho_prev), (drho, a, div, n, kappa)) in q.iter(w) {
            for value in [x.0.x, x.0.y, v.0.x, v.0.y, rho.0, vol.0, p.0, v_prev.0.x, v_prev.0.y, rho_prev.0] {
                bits.push(value.to_bits());
            }
            for value in [drho.0, a.0.x, a.0.y, div.0, n.0.x, n.0.y, kappa.0] {
                bits.push(value.to_bits());
            }
        }
        bits.push(sim.clock().time.to_bits());
        bits
    })
}

#[test]
fn same_scene_same_threads_gives_bit_identical_particles() {
    for model in ["{model: csf, delta: surface_spacing}", "{model: iif, strength: 0.001}"] {
        let scene = scene(model);
        let first = state_bits(&scene, 2);
        let second = state_bits(&scene, 2);
        assert_eq!(first.len(), 331 * 17 + 1);
        assert!(first == second, "{model}: two runs on 2 threads differ");
        assert!(state_bits(&scene, 1) == first, "{model}: 1 and 2 threads differ");
    }
}

#[test]
fn same_scene_gives_byte_identical_time_series() {
    let scene = Scene::parse(
        include_str!("../../scenarios/paper/static_iif_331.yaml"),
        &["run={steps: 100}".into(), "output.sample_interval=1.0e-5".into()],
    )
    .unwrap();
    let series = || {
        let out = tempfile::tempdir().unwrap();
        let pool = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        pool.install(|| droplet::run::run(&scene, out.path())).unwrap();
        std::fs::read(out.path().join("timeseries.csv")).unwrap()
    };
    let first = series();
    assert!(first.len() > 1000);
    assert!(first == series(), "two runs wrote different time series");
}
