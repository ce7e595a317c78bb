//! Property test of conservation over up to 200 steps of random small droplets from an
//! irregular start: the mass sum_i rho_i V_i stays N m (particles carry their mass, and the
//! volumes the pair terms read follow the densities), and pressure, viscous and IIF forces act
//! in equal and opposite pairs (Eqs. 15, 35, with either viscous operator, with or without
//! density diffusion, with either integrator), so total momentum changes only by round-off.
//! CSF, a body force on the surface, is checked for mass only. A drop that goes unstable is
//! checked up to the step where the run would stop.

use droplet_systems::Simulation;
use droplet_systems::params::{Discretisation, Fluid, Integrator, Layout, Numerics, Scales, ViscousOperator};
use droplet_systems::particles::components::{Position, PreviousVelocity, Velocity};
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::surface_tension::csf::{CsfDelta, CsfParams};
use droplet_systems::surface_tension::iif::IifParams;
use glam::DVec2;
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Droplet {
    rings: usize,
    spacing: f64,
    sound_speed: f64,
    viscosity: f64,
    h_over_dx: f64,
    viscous_operator: ViscousOperator,
    density_diffusion: f64,
    integrator: Integrator,
    model: SurfaceTension,
    /// Per particle: jitter (fraction of Δs, angle) and velocity (m/s, angle).
    kicks: Vec<(f64, f64, f64, f64)>,
    steps: usize,
}

fn droplet() -> impl Strategy<Value = Droplet> {
    let model = prop_oneof![
        Just(SurfaceTension::None {}),
        (0.0005f64..0.003).prop_map(|strength| SurfaceTension::Iif(IifParams { strength })),
        Just(SurfaceTension::Csf(CsfParams { delta: CsfDelta::SurfaceSpacing })),
    ];
    let kick = (0.0f64..0.1, 0.0f64..std::f64::consts::TAU, 0.0f64..0.01, 0.0f64..std::f64::consts::TAU);
    (
        4usize..9,
        5.0e-5f64..2.0e-4,
        5.0f64..20.0,
        prop_oneof![Just(0.0), 1.0e-4f64..1.0e-2],
        (0.9f64..1.3, prop_oneof![Just(ViscousOperator::Morris), Just(ViscousOperator::MonaghanCleary)]),
        (
            prop_oneof![Just(0.0), 0.05f64..0.2],
            prop_oneof![Just(Integrator::Leapfrog), Just(Integrator::Verlet)],
        ),
        model,
        prop::collection::vec(kick, 217),
        5usize..200,
    )
        .prop_map(
            |(
                rings,
                spacing,
                sound_speed,
                viscosity,
                (h_over_dx, viscous_operator),
                (density_diffusion, integrator),
                model,
                kicks,
                steps,
            )| {
                Droplet {
                    rings,
                    spacing,
                    sound_speed,
                    viscosity,
                    h_over_dx,
                    viscous_operator,
                    density_diffusion,
                    integrator,
                    model,
                    kicks,
                    steps,
                }
            },
        )
}

fn simulation(d: &Droplet) -> Simulation {
    let radius = d.spacing * (d.rings - 1) as f64;
    let x = ring_packing(radius, d.rings);
    let fluid = Fluid {
        density: 1000.0,
        viscosity: d.viscosity,
        surface_tension: 0.0728,
        sound_speed: d.sound_speed,
    };
    let numerics = Numerics {
        h_over_dx: d.h_over_dx,
        viscous_operator: d.viscous_operator,
        density_diffusion: Some(d.density_diffusion),
        integrator: d.integrator,
        ..Default::default()
    };
    let area_per_particle = ring_area_per_particle(radius, d.spacing, x.len());
    let layout = Layout {
        spacing: d.spacing,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(radius, radius + 0.5 * d.spacing),
    };
    let mut sim = Simulation::new(&x, Discretisation::new(fluid, numerics, layout), &d.model);
    // An irregular start in position and velocity, so that no force cancels by symmetry.
    let mut q = sim.world.query::<(&mut Position, &mut Velocity, &mut PreviousVelocity)>();
    for ((mut x, mut v, mut v_prev), &(jitter, a, speed, b)) in q.iter_mut(&mut sim.world).zip(&d.kicks) {
        x.0 += jitter * d.spacing * DVec2::from_angle(a);
        v.0 = speed * DVec2::from_angle(b);
        v_prev.0 = v.0;
    }
    sim
}

/// (sum m v, sum m |v|)
fn momentum(sim: &mut Simulation) -> (DVec2, f64) {
    let m = sim.discretisation().mass;
    let w = &mut sim.world;
    w.query::<&Velocity>().iter(w).fold((DVec2::ZERO, 0.0), |(p, s), v| (p + m * v.0, s + m * v.0.length()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn mass_and_momentum_are_conserved(d in droplet()) {
        let mut sim = simulation(&d);
        let particles = sim.world.query::<&Position>().iter(&sim.world).len();
        let before = momentum(&mut sim);
        let mass = particles as f64 * sim.discretisation().mass;
        for _ in 0..d.steps {
            sim.step();
            // rho V = m per particle to round-off: a relative 1e-14 over ~200 particles.
            let error = (sim.diagnostics().mass - mass).abs() / mass;
            prop_assert!(error <= 1e-14, "mass error {:e} at step {}", error, sim.clock().step);
            // A random drop may go unstable (a 37-particle CSF drop with delta = 0.2 fails the
            // density limit): a run stops there, and conservation is checked up to that step.
            if sim.diagnostics().failure.is_some() {
                break;
            }
        }
        if !matches!(d.model, SurfaceTension::Csf(_)) {
            let (after, scale) = momentum(&mut sim);
            let change = (after - before.0).length() / scale;
            // Round-off of ~30 pair terms per particle over < 200 steps: far below 1e-12.
            prop_assert!(change < 1e-12, "|change of sum m v| / sum m |v| = {:e}", change);
        }
    }
}
