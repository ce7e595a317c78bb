//! The oscillating droplet of the paper's section 4.2 against Rayleigh's mode-2 period
//! (Eq. 34), from the paper's scene with its numerics (N = 1261, CSF, three periods), and the
//! same drop with the engine's defaults against the exact viscous theory.

use droplet::run::Summary;
use droplet::scene::{PAPER_SCENE, Scene};
use droplet::targets;
use std::sync::OnceLock;

fn paper_run() -> &'static Summary {
    static RUN: OnceLock<Summary> = OnceLock::new();
    RUN.get_or_init(|| {
        let scene = Scene::parse(PAPER_SCENE, &[]).unwrap();
        let out = tempfile::tempdir().unwrap();
        let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
        assert!(summary.completed(), "{:?}", summary.ending);
        summary
    })
}

#[test]
fn period_matches_rayleigh_mode_two_csf() {
    let osc = paper_run().oscillation.as_ref().expect("an oscillation");
    println!(
        "period (r_x) {:.5} s over {} maxima: {:+.3}% vs T(R_eq) = {:.5} s, {:+.3}% vs T(R) = {:.5} s",
        osc.period,
        osc.peaks.len(),
        100.0 * osc.period_error_vs_req,
        osc.theory_period_req,
        100.0 * osc.period_error_vs_r,
        osc.theory_period_r
    );
    assert!(osc.peaks.len() >= 4, "three full periods expected, got maxima {:?}", osc.peaks);
    // docs/theory.md section 7: the error against T(R) is first order in Δs and R_eq = R + Δs/2
    // absorbs it; the reference implementation gave -0.4% at N = 1261.
    assert!(
        osc.period_error_vs_req.abs() < targets::RX_PERIOD_ERROR,
        "period error vs T(R_eq) {:+.3}%",
        100.0 * osc.period_error_vs_req
    );
}

#[test]
fn mode_two_period_within_paper_accuracy_csf() {
    let osc = paper_run().oscillation.as_ref().expect("an oscillation");
    let m = osc.mode2.as_ref().expect("mode-2 maxima");
    println!(
        "period (a_2) {:.5} s: {:+.3}% vs T(R_eq), {:+.3}% vs T(R)",
        m.period,
        100.0 * m.period_error_vs_req,
        100.0 * m.period_error_vs_r
    );
    // The paper's 0.5%, against T(R_eq) (measured -0.24%): against T(R) the first-order
    // radius error, +3.8% here, dominates until N is large (docs/theory.md section 7).
    assert!(
        m.period_error_vs_req.abs() < targets::PAPER_PERIOD_ERROR,
        "{:+.3}%",
        100.0 * m.period_error_vs_req
    );
}

#[test]
fn density_deviation_within_paper_first_period_csf() {
    let d = paper_run().max_density_deviation_first_period;
    println!("max |rho/rho0 - 1| in the first period: {:.3}%", 100.0 * d);
    // Paper: 0.6% worst (measured 0.32% with the Laplace start).
    assert!(d < targets::PAPER_DENSITY_DEVIATION, "{d}");
}

#[test]
fn mode_two_damping_excess_over_viscous_theory_stays_as_measured_csf() {
    let osc = paper_run().oscillation.as_ref().expect("an oscillation");
    let gamma = osc.mode2.as_ref().and_then(|m| m.damping_rate).expect("a damping fit");
    let excess = gamma / osc.theory_damping_rate - 1.0;
    println!(
        "gamma {gamma:.3} 1/s against 4 nu / R^2 = {:.3} 1/s: {:+.1}%",
        osc.theory_damping_rate,
        100.0 * excess
    );
    // The SPH damps faster than viscous theory at every resolution (docs/validation.md); the
    // claim is that this excess is what was measured, so that a change of the dissipation
    // shows, in either direction.
    assert!(
        (excess - targets::PAPER_SCENE_DAMPING_EXCESS).abs() < targets::DAMPING_EXCESS_TOLERANCE,
        "damping {:+.1}% against 4 nu/R^2, measured {:+.0}%",
        100.0 * excess,
        100.0 * targets::PAPER_SCENE_DAMPING_EXCESS
    );
}

#[test]
fn summary_states_the_exact_viscous_mode_two_at_r_and_req_csf() {
    let osc = paper_run().oscillation.as_ref().expect("an oscillation");
    // docs/theory.md section 8's table (water, R = 2 and 2.05 mm), printed to six digits.
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-5;
    assert_eq!((osc.exact_r.radius, osc.exact_req.radius), (2.0e-3, 2.05e-3));
    assert!(close(osc.exact_r.period.unwrap(), 0.0268924) && close(osc.exact_r.damping_rate, 0.976720));
    assert!(close(osc.exact_req.period.unwrap(), 0.0279071) && close(osc.exact_req.damping_rate, 0.929794));
    let m = osc.mode2.as_ref().expect("mode-2 maxima");
    let gamma = m.damping_rate.expect("a damping fit");
    println!(
        "a_2: period {:+.3}%, damping {:+.1}% against the exact mode 2 at R_eq",
        100.0 * m.period_error_vs_exact_req.unwrap(),
        100.0 * m.damping_error_vs_exact_req.unwrap()
    );
    assert_eq!(m.damping_error_vs_exact_req, Some(gamma / osc.exact_req.damping_rate - 1.0));
    assert_eq!(m.period_error_vs_exact_req, Some(m.period / osc.exact_req.period.unwrap() - 1.0));
}

/// The demo's scene, the paper's drop with the engine's default numerics, over its first three
/// periods (N = 1261): its damping and period against the exact linear viscous mode 2.
#[test]
fn default_numerics_damp_the_paper_drop_as_the_exact_theory_csf() {
    let scene = Scene::parse(droplet::scene::DEFAULT_SCENE, &["run.end_time=0.086".into()]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    let m = summary.oscillation.as_ref().and_then(|o| o.mode2.as_ref()).expect("mode-2 maxima");
    let damping = m.damping_error_vs_exact_req.expect("a damping fit");
    let period = m.period_error_vs_exact_req_at_amplitude.expect("a period at the amplitude");
    println!(
        "a_2 over {} maxima: damping {:+.2}%, period at its amplitude {:+.3}%",
        m.peaks.len(),
        100.0 * damping,
        100.0 * period
    );
    // The demo's bound (measured +2.96%; +4.4% over 20 periods): the paper's numerics give +44%.
    assert!(damping.abs() < targets::DEFAULT_NUMERICS_DAMPING_ERROR, "damping {:+.2}%", 100.0 * damping);
    // The liquids' bound on the period at the release's amplitude (measured +0.24%).
    assert!(period.abs() < targets::LIQUID_PERIOD_ERROR, "period {:+.3}%", 100.0 * period);
}
