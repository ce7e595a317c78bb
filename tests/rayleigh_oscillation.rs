//! The oscillating droplet of the paper's section 4.2 against Rayleigh's mode-2 period (Eq. 34).

use droplet::scene::{DEFAULT_SCENE, Scene};

#[test]
fn period_matches_rayleigh_mode_two_csf() {
    // The default scene: N = 1261, CSF with the surface-spacing delta, three periods.
    let scene = Scene::parse(DEFAULT_SCENE, &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap();
    assert!(summary.completed(), "{:?}", summary.outcome);
    let osc = summary.oscillation.expect("an oscillation");
    println!(
        "period {:.5} s over {} maxima: {:+.3}% vs T(R_eq) = {:.5} s, {:+.3}% vs T(R) = {:.5} s",
        osc.period,
        osc.peaks.len(),
        100.0 * osc.period_error_vs_req,
        osc.theory_period_req,
        100.0 * osc.period_error_vs_r,
        osc.theory_period_r
    );
    assert!(osc.peaks.len() >= 4, "three full periods expected, got maxima {:?}", osc.peaks);
    // SPEC.md section 7: the error against T(R) is first order in Δs, and R_eq = R + Δs/2
    // absorbs it; the reference implementation gave -0.4% at N = 1261. Claim: within 1%.
    assert!(
        osc.period_error_vs_req.abs() < 0.01,
        "period error vs T(R_eq) {:+.3}%",
        100.0 * osc.period_error_vs_req
    );
    // Weakly compressible: c_s = 5 m/s keeps density within 1% (paper: 0.6% worst).
    assert!(
        summary.max_density_error_first_period < 0.01,
        "density error {}",
        summary.max_density_error_first_period
    );
}
