//! The failure checks of docs/theory.md section 5 fire on constructed cases and name the reason: a
//! time step far above the acoustic limit diverges, an IIF strength far too high clumps, and a
//! NaN is caught on the step it appears.

use droplet::run::build;
use droplet::scene::Scene;
use droplet_systems::Simulation;
use droplet_systems::diagnostics::{Failure, FailureReason};
use droplet_systems::params::Discretisation;
use droplet_systems::particles::components::Velocity;

const STATIC_CSF_331: &str = include_str!("../../scenarios/paper/static_csf_331.yaml");
const STATIC_IIF_331: &str = include_str!("../../scenarios/paper/static_iif_331.yaml");

/// Steps until the diagnostics record a failure, at most `max_steps`.
fn first_failure(sim: &mut Simulation, max_steps: u64) -> Option<Failure> {
    for _ in 0..max_steps {
        sim.step();
        if let Some(f) = sim.diagnostics().failure.clone() {
            return Some(f);
        }
    }
    None
}

#[test]
fn time_step_far_above_the_acoustic_limit_diverges() {
    let mut sim = build(&Scene::parse(STATIC_CSF_331, &[]).unwrap());
    // Set on the engine, so that no scene check stands in the way: 20 times the acoustic
    // limit h/(4 c_s) = 5e-6 s.
    sim.world.resource_mut::<Discretisation>().numerics.fixed_dt = Some(1.0e-4);
    let f = first_failure(&mut sim, 1000).expect("the run must fail");
    println!("step {}: {}", f.step, f.reason);
    assert_eq!(f.reason.class(), "diverged", "{}", f.reason);
    assert!(
        matches!(f.reason, FailureReason::NonFinite { .. } | FailureReason::DensityLimit { .. }),
        "{:?}",
        f.reason
    );
}

#[test]
fn iif_strength_far_too_high_clumps() {
    // Ten times the calibrated s_ij, inviscid. The pair force also compresses the fluid by
    // about 20%, so the density limit is lifted to let the pair check end the run.
    let scene = Scene::parse(
        STATIC_IIF_331,
        &[
            "surface_tension.strength=0.274".into(),
            "fluid.viscosity=0".into(),
            "numerics.density_limit=1.0".into(),
        ],
    )
    .unwrap();
    let mut sim = build(&scene);
    let f = first_failure(&mut sim, 4000).expect("the run must fail");
    println!("step {}: {}", f.step, f.reason);
    assert_eq!(f.reason.class(), "clumped", "{}", f.reason);
    let FailureReason::Clumped { distance, limit } = f.reason else { panic!("{:?}", f.reason) };
    assert!(distance < limit && limit == 0.2 * 1.0e-4, "{distance} {limit}");
}

#[test]
fn nan_velocity_is_caught_on_the_step_it_appears() {
    let mut sim = build(&Scene::parse(STATIC_CSF_331, &[]).unwrap());
    assert!(first_failure(&mut sim, 5).is_none());
    // The first particle in storage order, so that no earlier particle it feeds is reported first.
    let world = &mut sim.world;
    world.query::<&mut Velocity>().iter_mut(world).next().unwrap().0.x = f64::NAN;
    sim.step();
    let f = sim.diagnostics().failure.clone().expect("caught on this step");
    assert_eq!(f.step, 6);
    assert_eq!(f.time, sim.clock().time);
    // x^{n+1} = x^n + v^n dt takes the NaN first, and position is checked first.
    assert_eq!(f.reason, FailureReason::NonFinite { quantity: "position", particle: 0 });
    assert_eq!(f.reason.to_string(), "position of particle 0 is not finite");
    assert_eq!(f.reason.class(), "diverged");
}
