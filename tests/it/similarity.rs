//! Dynamic similarity: with the default sound speed (capillary Mach number 0.02) a drop's run,
//! made dimensionless by R, U_c = sqrt(sigma / (rho0 R)) and rho0, depends only on Oh, N and the
//! release. Water's 2 mm drop and a Galinstan drop of 3 mm with its viscosity set to the same
//! Oh must then give the same history; a sound speed that did not follow U_c (or any
//! dimensional constant in the engine) would part them.

use droplet::analysis::Sample;
use droplet::scene::Scene;

const SCENE: &str = include_str!("../../scenarios/liquids/water_paper_drop.yaml");

/// The paper's drop at N = 331 for 600 steps, with `fluid` (rho, mu, sigma) and radius `r`,
/// sampled every 0.0123 R/U_c; returns the samples and the units (R, U_c, rho0).
fn run(fluid: [f64; 3], r: f64) -> (Vec<Sample>, [f64; 3]) {
    let [rho, mu, sigma] = fluid;
    let u_c = (sigma / (rho * r)).sqrt();
    let overrides = [
        format!("geometry.radius={r}"),
        format!("geometry.spacing={}", r / 10.0),
        format!("fluid.density={rho}"),
        format!("fluid.viscosity={mu}"),
        format!("fluid.surface_tension={sigma}"),
        "run={steps: 600}".to_owned(),
        format!("output.sample_interval={}", 0.0123 * r / u_c),
    ];
    let scene = Scene::parse(SCENE, &overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let record = droplet::run::run(&scene, out.path()).unwrap();
    assert!(record.summary.completed(), "{:?}", record.summary.ending);
    (record.samples, [r, u_c, rho])
}

#[test]
fn two_liquids_at_the_same_ohnesorge_number_run_the_same_dimensionless_history() {
    let (water, r): ([f64; 3], f64) = ([1000.0, 1.0e-3, 0.0728], 2.0e-3);
    let oh = water[1] / (water[0] * water[2] * r).sqrt();
    let (rho, sigma, r_b): (f64, f64, f64) = (6440.0, 0.718, 3.0e-3);
    let galinstan = [rho, oh * (rho * sigma * r_b).sqrt(), sigma];
    let (a, [ra, ua, rhoa]) = run(water, r);
    let (b, [rb, ub, rhob]) = run(galinstan, r_b);
    let (ta, tb) = (ra / ua, rb / ub);
    // A sample falls on the first step past its time, so round-off can move one by a step:
    // compare those that share theirs.
    let pairs: Vec<_> =
        a.iter().filter_map(|sa| b.iter().find(|sb| sb.step == sa.step).map(|sb| (sa, sb))).collect();
    assert!(
        pairs.len() > 20 && pairs.len() + 3 > a.len(),
        "{} of {} samples share a step",
        pairs.len(),
        a.len()
    );
    for (sa, sb) in pairs {
        // Dimensionless time, shape, speed, energy and density, each run's.
        let values = [
            (sa.time / ta, sb.time / tb),
            (sa.r_x / ra, sb.r_x / rb),
            (sa.mode2_amplitude / ra, sb.mode2_amplitude / rb),
            (sa.max_speed / ua, sb.max_speed / ub),
            (sa.kinetic_energy / (rhoa * ua * ua * ra * ra), sb.kinetic_energy / (rhob * ub * ub * rb * rb)),
            (sa.max_density_deviation, sb.max_density_deviation),
        ];
        for (k, (x, y)) in values.into_iter().enumerate() {
            // Round-off, grown over 600 steps of a chaotic particle system: 1e-6 of the value.
            let scale = x.abs().max(y.abs()).max(1e-9);
            assert!((x - y).abs() <= 1e-6 * scale, "step {}: quantity {k}: {x:e} against {y:e}", sa.step);
        }
    }
}
