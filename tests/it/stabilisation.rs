//! One short run per stabilisation technique of `numerics` (docs/theory.md section 9), on the default
//! scene: each runs, stays bounded and is listed in summary.json's terms. How far each one
//! carries an inviscid drop, and at what cost in damping, is measured in docs/liquids.md.

use droplet::scene::{PAPER_SCENE, Scene};

/// Runs the default scene for `end_time` with `overrides`; returns the summary.
fn run(end_time: f64, overrides: &[&str]) -> droplet::run::Summary {
    let mut all: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    all.push(format!("run={{end_time: {end_time}}}"));
    let scene = Scene::parse(PAPER_SCENE, &all).unwrap();
    let out = tempfile::tempdir().unwrap();
    droplet::run::run(&scene, out.path()).unwrap().summary
}

fn assert_bounded(overrides: &[&str], term: &str) {
    // 5 ms: a sixth of the mode-2 period, ~1000 steps, through three searches of the grid.
    let summary = run(0.005, overrides);
    assert!(summary.completed(), "{overrides:?}: {:?}", summary.ending);
    // The first period's deviation of the paper's drop is 0.3-0.6% (docs/validation.md).
    assert!(summary.max_density_deviation < 0.01, "{overrides:?}: {}", summary.max_density_deviation);
    assert!(summary.terms.iter().any(|t| t == term), "{overrides:?}: {:?}", summary.terms);
}

#[test]
fn monaghan_cleary_viscosity_runs() {
    assert_bounded(&["numerics.viscous_operator=monaghan_cleary"], "monaghan_cleary_viscosity");
}

#[test]
fn density_diffusion_runs() {
    assert_bounded(&["numerics.density_diffusion=0.1"], "density_diffusion");
}

#[test]
fn particle_shifting_runs() {
    assert_bounded(&["numerics.shifting=1"], "shifting");
}

#[test]
fn tensile_control_runs() {
    assert_bounded(&["numerics.tensile_control=true"], "tensile_control");
}

/// Monaghan-Cleary's stiffness in the viscous limit of the time step: at 100 times water's
/// viscosity Morris's limit (nu dt M / h^2 = 1.5) failed the density limit at 0.25 ms.
#[test]
fn monaghan_cleary_at_100_times_water_viscosity_runs_with_the_default_time_step() {
    let summary = run(0.01, &["numerics.viscous_operator=monaghan_cleary", "fluid.viscosity=0.1"]);
    assert!(summary.completed(), "{:?}", summary.ending);
    assert!(summary.max_density_deviation < 0.01, "{}", summary.max_density_deviation);
}

/// The consistent viscous operator damps a very viscous drop (Oh = 0.26) as the exact theory
/// says, where Morris's gives -37% (docs/liquids.md); 60 ms, about 40 s.
#[test]
#[ignore = "a 60 ms run at 0.75 us steps: run with --ignored"]
fn monaghan_cleary_damps_a_very_viscous_drop_as_the_exact_theory() {
    let summary = run(0.06, &["numerics.viscous_operator=monaghan_cleary", "fluid.viscosity=0.1"]);
    assert!(summary.completed(), "{:?}", summary.ending);
    let mode2 = summary.oscillation.as_ref().and_then(|o| o.mode2.as_ref()).expect("a mode-2 oscillation");
    // Measured +7% at N = 1261; the bound for Oh >= 5e-3 is 10% (at N = 4921).
    let (damping, period) =
        (mode2.damping_error_vs_exact_req.unwrap(), mode2.period_error_vs_exact_req.unwrap());
    assert!(damping.abs() < 0.10, "damping {damping:+.3} against the exact theory");
    // Measured -0.9%: the Morris run is -6.3%.
    assert!(period.abs() < 0.02, "period {period:+.4} against the exact theory");
}

/// The tangent form of the surface force with the consistent viscous operator damps
/// glycerol-water (Oh = 0.027) as the exact theory says: Morris with the surface-spacing
/// delta gives -33% (docs/liquids.md); 0.4 s, about 40 s.
#[test]
#[ignore = "a 0.4 s run: run with --ignored"]
fn tangent_force_and_monaghan_cleary_damp_glycerol_water_as_the_exact_theory() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/liquids/glycerol_water_60.yaml");
    let overrides =
        ["numerics.viscous_operator=monaghan_cleary".into(), "surface_tension.delta=tangents".into()];
    let (scene, _) = Scene::load(std::path::Path::new(scene), &overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    let mode2 = summary.oscillation.as_ref().and_then(|o| o.mode2.as_ref()).expect("a mode-2 oscillation");
    let (damping, period) =
        (mode2.damping_error_vs_exact_req.unwrap(), mode2.period_error_vs_exact_req.unwrap());
    // Measured +5% at N = 1261; the bound for Oh >= 5e-3 is 10% (at N = 4921).
    assert!(damping.abs() < 0.10, "damping {damping:+.3} against the exact theory");
    // Measured -0.6%.
    assert!(period.abs() < 0.01, "period {period:+.4} against the exact theory");
}

/// Shifting down the density gradient carries the inviscid drop (N = 1261) through the time at
/// which shifting towards a uniform kernel sum failed it (87 ms, the density limit at its
/// centre) and through the tip pair's burst after it (0.09-0.14 s, 0.34 m/s): 0.15 s, about
/// 25 s.
#[test]
fn shifting_carries_the_inviscid_drop_past_where_the_kernel_sum_shifting_failed() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/liquids/water_inviscid.yaml");
    let (scene, _) = Scene::load(std::path::Path::new(scene), &["run.end_time=0.15".into()]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    let mode2 = summary.oscillation.as_ref().and_then(|o| o.mode2.as_ref()).expect("a mode-2 oscillation");
    let period = mode2.period_error_vs_exact_req_at_amplitude.unwrap();
    eprintln!("period {:+.3}% against the exact theory at the release's amplitude", 100.0 * period);
    // The bound at N = 4921, against the period at the release's amplitude (measured
    // here +0.23%; +0.24% over 20 periods, +0.07% at N = 4921).
    assert!(period.abs() < 0.003, "period {period:+.4} against the exact theory at its amplitude");
}

/// A fifth of the Laplace pressure in the particles (the default) carries the inviscid drop at
/// N = 4921 past where all of it on the polygon clumped it (42.7 ms; a tenth failed the density
/// limit at 0.18 s, docs/liquids.md): 60 ms, about 2 periods, 24000 steps.
#[test]
#[ignore = "a 60 ms run at N = 4921, two minutes: run with --ignored"]
fn a_fifth_of_the_laplace_pressure_in_the_particles_carries_the_inviscid_drop_at_n_4921() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/liquids/water_inviscid.yaml");
    let overrides = ["geometry.spacing=0.00005".into(), "run.end_time=0.06".into()];
    let (scene, _) = Scene::load(std::path::Path::new(scene), &overrides).unwrap();
    assert_eq!(scene.ring().unwrap().particles(), 4921);
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    // The first period's deviation of the paper's drop is 0.3-0.6% (docs/validation.md).
    assert!(summary.max_density_deviation < 0.01, "{}", summary.max_density_deviation);
}

/// Runs the large deformation of the liquids matrix (water released from theta = 0.75 pi,
/// N = 1261) with its defaults for `end_time`.
fn large_deformation(end_time: f64) -> droplet::run::RunRecord {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/liquids/water_large_deformation.yaml");
    let (scene, _) = Scene::load(std::path::Path::new(scene), &[format!("run.end_time={end_time}")]).unwrap();
    let out = tempfile::tempdir().unwrap();
    droplet::run::run(&scene, out.path()).unwrap()
}

/// A large release's defaults (the Laplace pressure's share from the flattest side, density
/// diffusion) carry the drop through its first extreme without particle noise: with a fifth
/// of the Laplace pressure in the particles and no diffusion its kinetic energy there stayed
/// at 3.0e-5 J/m of noise, with the defaults 2.4e-6 (docs/liquids.md); 21 ms, 8000 steps.
#[test]
fn the_large_release_passes_its_first_extreme_without_particle_noise() {
    let record = large_deformation(0.021);
    assert!(record.summary.completed(), "{:?}", record.summary.ending);
    // The first extreme falls at about 15.5 ms (half the lengthened period).
    let extreme = record.samples.iter().filter(|s| s.time > 0.007).map(|s| s.kinetic_energy);
    let least = extreme.fold(f64::INFINITY, f64::min);
    // A tenth of the release's peak kinetic energy (1.2e-4 J/m): the noise was a quarter.
    assert!(least < 1.2e-5, "kinetic energy at the first extreme {least:e} J/m");
}

/// The stability target for the large deformation: 5 periods at N = 1261 with the
/// defaults (before them it clumped at 47 ms); 0.14 s, about a minute.
#[test]
#[ignore = "a 0.14 s run: run with --ignored"]
fn the_large_deformation_runs_five_periods() {
    let record = large_deformation(0.1395);
    assert!(record.summary.completed(), "{:?}", record.summary.ending);
}
