//! The static droplet of the paper's section 4.1 (N = 331): curvature settles to 1/R
//! (Eq. 32), the interior holds the Laplace pressure, spurious currents stay small; and the
//! paper's contrast with IIF.

use droplet::run::{FailureClass, Outcome, Summary};
use droplet::scene::Scene;
use droplet::targets;
use std::sync::OnceLock;

fn run(overrides: &[String]) -> Summary {
    let scene = Scene::parse(include_str!("../../scenarios/paper/static_csf_331.yaml"), overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    assert!(summary.completed(), "{:?}", summary.ending);
    summary
}

fn csf() -> &'static Summary {
    static CSF: OnceLock<Summary> = OnceLock::new();
    CSF.get_or_init(|| run(&[]))
}

#[test]
fn settled_curvature_matches_one_over_r_csf() {
    let s = csf().settled.as_ref().expect("a settled surface");
    println!("kappa R_c {:.5} +- {:.4}, R_c {:.5e} m", s.kappa_rc_mean, s.kappa_rc_spread, s.surface_radius);
    // Paper: 0.4% error; the project's target beyond it: 0.1% (measured 0.08%).
    assert!((s.kappa_rc_mean - 1.0).abs() < targets::KAPPA_ERROR, "kappa R_c = {}", s.kappa_rc_mean);
    // The surface stays evenly curved (measured 0.9%).
    assert!(s.kappa_rc_spread < targets::KAPPA_SPREAD, "spread {}", s.kappa_rc_spread);
    // The droplet keeps its size.
    let g = csf().scene.ring().unwrap();
    let drift = (s.surface_radius - g.radius).abs() / g.spacing;
    assert!(drift < targets::SURFACE_RADIUS_DRIFT, "R_c {} drifts {drift} spacings", s.surface_radius);
}

#[test]
fn interior_pressure_is_the_laplace_jump_over_r_eq_csf() {
    let s = csf().settled.as_ref().expect("a settled surface");
    // The particles fill pi R_eq^2 with R_eq = R + Δs/2: the pressure acts across 2 R_eq.
    let scene = &csf().scene;
    let laplace = scene.fluid.surface_tension / scene.ring().unwrap().equivalent_radius();
    println!("interior p {:.3} Pa vs sigma/R_eq {laplace:.3} Pa", s.interior_pressure);
    // Averaged over the second half of a Laplace start (measured 0.02%).
    let error = s.interior_pressure / laplace - 1.0;
    assert!(error.abs() < targets::LAPLACE_PRESSURE_ERROR, "p {}", s.interior_pressure);
}

#[test]
fn spurious_capillary_number_below_target_csf() {
    let s = csf().settled.as_ref().expect("a settled surface");
    println!("max speed {:.3e} m/s, Ca {:.2e}", s.max_speed, s.capillary_number);
    // The project's target (measured 6e-5).
    assert!(s.capillary_number < targets::CAPILLARY_NUMBER, "Ca {}", s.capillary_number);
}

#[test]
fn iif_curvature_is_far_less_uniform_than_csf() {
    // The paper's Figure 2: IIF leaves large variations of curvature along the surface.
    let iif = run(&[
        "geometry.laplace_start=false".into(),
        "fluid.sound_speed=10".into(),
        "surface_tension={model: iif, strength: 0.001}".into(),
        "run.end_time=0.02".into(),
    ]);
    let (c, i) = (csf().settled.as_ref().unwrap(), iif.settled.as_ref().unwrap());
    println!("spread of kappa R_c: CSF {:.4}, IIF {:.4}", c.kappa_rc_spread, i.kappa_rc_spread);
    // Measured 0.9% against about 30%.
    assert!(i.kappa_rc_spread > targets::IIF_SPREAD_RATIO * c.kappa_rc_spread);
}

#[test]
fn iif_at_the_paper_strength_fails_at_the_paper_sound_speed() {
    // docs/theory.md section 7: s_ij = 0.012 read as N/m is far too strong at c_s = 5 m/s.
    let scene = Scene::parse(
        include_str!("../../scenarios/paper/static_csf_331.yaml"),
        &["geometry.laplace_start=false".into(), "surface_tension={model: iif, strength: 0.012}".into()],
    )
    .unwrap();
    let out = tempfile::tempdir().unwrap();
    let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
    println!("{:?}", summary.ending);
    assert!(matches!(summary.ending.outcome, Outcome::Failed { class: FailureClass::Diverged, .. }));
    assert!(summary.ending.time < 1.0e-3, "fails within the first millisecond");
}
