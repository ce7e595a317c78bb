//! What more than one test file needs.

use droplet_systems::Simulation;
use droplet_systems::params::Integrator;
use droplet_systems::particles::components::{Acceleration, Density, Velocity};

/// Kinetic plus internal energy (J per metre of depth) at the step the density holds, for a
/// step `dt`: for Verlet, Velocity is v at the half step after it, so v_n = v_(n+1/2) - dt/2 a_n.
pub fn kinetic_and_internal(sim: &mut Simulation, integrator: Integrator, dt: f64) -> f64 {
    let m = sim.discretisation().mass;
    let f = sim.discretisation().fluid.clone();
    let b = f.stiffness();
    let w = &mut sim.world;
    w.query::<(&Velocity, &Acceleration, &Density)>()
        .iter(w)
        .map(|(v, a, rho)| {
            let v_n = if integrator == Integrator::Verlet { v.0 - 0.5 * dt * a.0 } else { v.0 };
            let x = rho.0 / f.density;
            // e(rho) = integral of p / rho^2 from rho0 (Eq. 3).
            let e = b / f.density * ((x.powi(6) - 1.0) / 6.0 + 1.0 / x - 1.0);
            m * (0.5 * v_n.length_squared() + e)
        })
        .sum()
}
