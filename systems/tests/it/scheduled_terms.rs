//! A scene schedules only the pair terms its physics needs: no viscosity without viscosity,
//! no free surface or curvature for IIF or no surface tension (the free surface only where
//! shifting reads it), the IIF force only for IIF, and each stabilisation term only when the
//! scene's numerics ask for it, and continuity only for the leapfrog (Verlet sums the density
//! from the positions in a stage of its own).

use droplet_systems::Simulation;
use droplet_systems::SphSystems;
use droplet_systems::params::{Discretisation, Fluid, Integrator, Layout, Numerics, Scales, ViscousOperator};
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::surface_tension::csf::{CsfDelta, CsfParams};
use droplet_systems::surface_tension::iif::IifParams;

/// The model's and the viscosity's terms: the defaults with shifting off.
fn terms(model: SurfaceTension, viscosity: f64) -> Vec<&'static str> {
    terms_with(model, viscosity, unshifted())
}

fn unshifted() -> Numerics {
    Numerics { shifting: Some(0.0), ..Default::default() }
}

fn terms_with(model: SurfaceTension, viscosity: f64, numerics: Numerics) -> Vec<&'static str> {
    schedule_of(model, viscosity, numerics).0
}

/// The terms a step runs and the stages that took time.
fn schedule_of(
    model: SurfaceTension,
    viscosity: f64,
    numerics: Numerics,
) -> (Vec<&'static str>, Vec<SphSystems>) {
    let (radius, rings) = (1e-3, 6);
    let x = ring_packing(radius, rings);
    let spacing = radius / (rings - 1) as f64;
    let fluid = Fluid { density: 1000.0, viscosity, surface_tension: 0.0728, sound_speed: 5.0 };
    let area_per_particle = ring_area_per_particle(radius, spacing, x.len());
    let layout = Layout {
        spacing,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(radius, radius + 0.5 * spacing),
    };
    let mut sim = Simulation::new(&x, Discretisation::new(fluid, numerics, layout), &model);
    // The schedule is built and its systems run without an access conflict.
    sim.step();
    assert!(sim.diagnostics().failure.is_none());
    (sim.terms().to_vec(), sim.timings().per_stage().map(|(stage, _)| stage).collect())
}

const FLUID: [&str; 2] = ["pressure_gradient", "nearest_pair"];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    FLUID.iter().chain(extra).copied().collect()
}

#[test]
fn no_surface_tension_runs_the_fluid_terms_only() {
    assert_eq!(terms(SurfaceTension::None {}, 0.0), with(&[]));
    assert_eq!(terms(SurfaceTension::None {}, 1e-3), with(&["monaghan_cleary_viscosity"]));
}

#[test]
fn csf_runs_free_surface_curvature_and_its_force() {
    let csf = |delta| SurfaceTension::Csf(CsfParams { delta });
    assert_eq!(
        terms(csf(CsfDelta::SurfaceSpacing), 1e-3),
        with(&["monaghan_cleary_viscosity", "free_surface", "curvature", "csf_force_surface_spacing"])
    );
    assert_eq!(terms(csf(CsfDelta::Literal), 0.0), with(&["free_surface", "curvature", "csf_force_literal"]));
    assert_eq!(terms(csf(CsfDelta::Tangents), 0.0), with(&["free_surface", "line_tension"]));
}

/// What a scene that names only geometry, fluid, model and run gets: Monaghan-Cleary viscosity,
/// shifting and the tangent CSF force (docs/liquids.md, how the defaults are chosen).
#[test]
fn a_physics_only_csf_scene_gets_the_defaults() {
    let csf = SurfaceTension::Csf(CsfParams { delta: CsfDelta::default() });
    assert_eq!(
        terms_with(csf, 1e-3, Numerics::default()),
        with(&["monaghan_cleary_viscosity", "free_surface", "shifting", "line_tension"])
    );
}

#[test]
fn iif_runs_its_pair_force_and_no_free_surface() {
    let iif = SurfaceTension::Iif(IifParams { strength: 1e-3 });
    assert_eq!(terms(iif.clone(), 0.0), with(&["iif_force"]));
    assert_eq!(terms(iif, 1e-3), with(&["monaghan_cleary_viscosity", "iif_force"]));
}

#[test]
fn each_stabilisation_term_runs_only_when_asked() {
    let numerics = |f: fn(&mut Numerics)| {
        let mut n = unshifted();
        f(&mut n);
        n
    };
    let iif = SurfaceTension::Iif(IifParams { strength: 1e-3 });
    let morris = numerics(|n| n.viscous_operator = ViscousOperator::Morris);
    assert_eq!(terms_with(iif.clone(), 1e-3, morris.clone()), with(&["morris_viscosity", "iif_force"]));
    assert_eq!(terms_with(iif.clone(), 0.0, morris), with(&["iif_force"]), "no viscosity without viscosity");
    let all = numerics(|n| {
        n.density_diffusion = Some(0.1);
        n.shifting = Some(1.0);
        n.tensile_control = true;
    });
    assert_eq!(
        terms_with(iif, 0.0, all),
        with(&["density_diffusion", "tensile_control", "iif_force", "free_surface", "shifting"])
    );
}

#[test]
fn the_leapfrog_runs_continuity_and_verlet_the_density_stage() {
    let leapfrog = Numerics { integrator: Integrator::Leapfrog, ..unshifted() };
    let (terms, stages) = schedule_of(SurfaceTension::None {}, 0.0, leapfrog);
    assert_eq!(terms, ["continuity", "pressure_gradient", "nearest_pair"]);
    assert!(!stages.contains(&SphSystems::Density), "{stages:?}");
    let (terms, stages) = schedule_of(SurfaceTension::None {}, 0.0, unshifted());
    assert_eq!(terms, FLUID);
    assert!(stages.contains(&SphSystems::Density), "{stages:?}");
}
