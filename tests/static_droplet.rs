//! The static droplet of the paper's section 4.1: curvature settles to 1/R (Eq. 32).

use droplet::scene::Scene;

#[test]
fn settled_curvature_matches_one_over_r_csf() {
    let scene = Scene::parse(include_str!("../scenarios/static_csf_331.yaml"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap();
    assert!(summary.completed(), "{:?}", summary.outcome);
    let s = summary.settled.expect("a settled surface");
    println!(
        "kappa R_c {:.5} +- {:.4}, R_c {:.5e} m, interior p {:.2} Pa vs sigma/R_c {:.2} Pa, max speed {:.2e} m/s",
        s.kappa_rc_mean,
        s.kappa_rc_spread,
        s.surface_radius,
        s.interior_pressure,
        s.laplace_pressure,
        s.max_speed
    );
    // The claim of issue 2: the surface mean of kappa R_c within 1% of 1 after settling
    // (the reference implementation measured 0.9990 at N = 331).
    assert!((s.kappa_rc_mean - 1.0).abs() < 0.01, "kappa R_c = {}", s.kappa_rc_mean);
    // The droplet keeps its size: R_c within one spacing of R.
    assert!((s.surface_radius - scene.geometry.radius).abs() < scene.geometry.spacing);
}
