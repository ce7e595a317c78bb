//! Time step (Eqs. 21-24 with the capillary and viscous limits) and the two updates: the
//! paper's leapfrog-style Verlet (Eqs. 16-18) with a forward Euler step every M steps
//! (Eqs. 19, 20), and kick-drift-kick velocity Verlet on the summed density ([`density`]).

pub mod density;
pub mod shift;

use crate::ELEMENTWISE_MIN_LEN;
use crate::params::{Discretisation, Integrator};
use crate::particles::components::single_table;
use crate::particles::components::{
    Acceleration, Density, DensityOffset, DensityRate, Position, PreviousDensity, PreviousVelocity, Velocity,
    Volume,
};
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use rayon::prelude::*;
use std::f64::consts::PI;

/// Coefficient of the capillary wave limit dt <= 0.25 sqrt(rho h^3 / (2 pi sigma))
/// (Brackbill et al. 1992, as used by Morris 2000).
pub const CAPILLARY_COEFFICIENT: f64 = 0.25;
/// Coefficient of the viscous diffusion limit dt <= 0.125 h^2 / nu (Morris et al. 1997); nu is
/// scaled by the operator's stiffness ([`crate::params::ViscousOperator::stiffness`]).
pub const VISCOUS_COEFFICIENT: f64 = 0.125;
/// The leapfrog (Eqs. 16, 17) amplifies a viscous mode between its Euler steps (Eqs. 19, 20),
/// so its limit is dt <= C h^2 / (nu M) with M the Euler interval. Measured at 100 times
/// water's viscosity, N = 1261: nu dt M / h^2 = 1.75 completed 50 ms and 2.5 failed the density
/// limit within 2 ms at M = 50, 1.25 completed at M = 25, 5 failed at M = 100.
pub const LEAPFROG_VISCOUS_COEFFICIENT: f64 = 1.5;

/// Simulated time.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq)]
pub struct SimClock {
    /// Time (s) after the last completed step.
    pub time: f64,
    /// Number of completed steps.
    pub step: u64,
    /// The last step's Δt (s).
    pub dt: f64,
}

impl SimClock {
    /// Counts a completed step of `dt`.
    fn advance(&mut self, dt: f64) {
        self.dt = dt;
        self.time += dt;
        self.step += 1;
    }
}

/// Δt for the step from the accelerations `a` the step's passes summed.
fn step_size(disc: &Discretisation, a: &[Acceleration]) -> f64 {
    let lengths = a.par_iter().with_min_len(ELEMENTWISE_MIN_LEN).map(|a| a.0.length());
    time_step(disc, lengths.reduce(|| 0.0, f64::max))
}

/// Δt for the next step, given max_i |a_i| (m/s^2).
pub fn time_step(disc: &Discretisation, max_acceleration: f64) -> f64 {
    if let Some(dt) = disc.numerics.fixed_dt {
        return dt;
    }
    let (h, fluid) = (disc.h(), &disc.fluid);
    // Eq. 21; Eq. 22 reduces to it without artificial viscosity.
    let acoustic = h / fluid.sound_speed;
    // Eq. 23.
    let force = if max_acceleration > 0.0 { (h / max_acceleration).sqrt() } else { f64::INFINITY };
    // Eq. 24.
    let mut dt = disc.numerics.dt_safety * acoustic.min(force);
    if fluid.surface_tension > 0.0 {
        dt = dt.min(
            CAPILLARY_COEFFICIENT * (fluid.density * h * h * h / (2.0 * PI * fluid.surface_tension)).sqrt(),
        );
    }
    if fluid.viscosity > 0.0 {
        let nu = fluid.kinematic_viscosity() * disc.numerics.viscous_operator.stiffness();
        dt = dt.min(VISCOUS_COEFFICIENT * h * h / nu);
        if disc.numerics.integrator == Integrator::Leapfrog {
            let m = f64::from(disc.numerics.euler_interval);
            dt = dt.min(LEAPFROG_VISCOUS_COEFFICIENT * h * h / (nu * m));
        }
    }
    dt
}

type IntegrateQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static mut Position,
        &'static mut Velocity,
        &'static mut PreviousVelocity,
        &'static mut Density,
        &'static mut PreviousDensity,
        &'static mut Volume,
        &'static Acceleration,
        &'static DensityRate,
    ),
>;

/// Stage `Integrate`: advances x, v and rho by one step and the clock by Δt. The body force
/// joins the accelerations here; being uniform it leaves the time step's force limit alone.
pub fn integrate(
    mut query: IntegrateQuery,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
    mut clock: ResMut<SimClock>,
) {
    let Some((mut x, mut v, mut v_prev, mut rho, mut rho_prev, mut volume, a, drho)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let n = walls.fluid;
    let dt = step_size(&disc, &a[..n]);
    let (m, g) = (disc.mass, disc.body_force);
    let euler = clock.step.is_multiple_of(u64::from(disc.numerics.euler_interval));
    x[..n]
        .par_iter_mut()
        .zip(v[..n].par_iter_mut())
        .zip(v_prev.par_iter_mut())
        .zip(rho[..n].par_iter_mut())
        .zip(rho_prev.par_iter_mut())
        .zip(volume[..n].par_iter_mut())
        .zip(a.par_iter())
        .zip(drho.par_iter())
        .with_min_len(ELEMENTWISE_MIN_LEN)
        .for_each(|(((((((x, v), v_prev), rho), rho_prev), volume), a), drho)| {
            let (v_n, rho_n, a) = (v.0, rho.0, a.0 + g);
            // Eq. 18.
            x.0 += v_n * dt + 0.5 * dt * dt * a;
            if euler {
                // Eqs. 19, 20.
                v.0 = v_n + dt * a;
                rho.0 = rho_n + dt * drho.0;
            } else {
                // Eqs. 16, 17.
                v.0 = v_prev.0 + 2.0 * dt * a;
                rho.0 = rho_prev.0 + 2.0 * dt * drho.0;
            }
            v_prev.0 = v_n;
            rho_prev.0 = rho_n;
            volume.0 = m / rho.0;
        });
    clock.advance(dt);
}

type VerletQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static mut Position,
        &'static mut Velocity,
        &'static mut DensityOffset,
        &'static Acceleration,
        &'static DensityRate,
    ),
>;

/// Stage `Integrate` with [`Integrator::Verlet`]: Velocity holds v at the half step, so the
/// kick and drift of velocity Verlet merge into v^(n+1/2) = v^(n-1/2) + (dt_(n-1) + dt_n)/2 a^n
/// (from rest: v^(1/2) = dt_0/2 a^0) and x^(n+1) = x^n + dt_n v^(n+1/2). The density follows
/// from the new positions ([`crate::integrate::density`]); a rate outside Eq. 14 (density diffusion)
/// moves its offset.
pub fn verlet(
    mut query: VerletQuery,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
    mut clock: ResMut<SimClock>,
) {
    let Some((mut x, mut v, mut offset, a, drho)) = single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let n = walls.fluid;
    let dt = step_size(&disc, &a[..n]);
    let (kick, g) = (0.5 * (clock.dt + dt), disc.body_force);
    x[..n]
        .par_iter_mut()
        .zip(v[..n].par_iter_mut())
        .zip(offset.par_iter_mut())
        .zip(a.par_iter())
        .zip(drho.par_iter())
        .with_min_len(ELEMENTWISE_MIN_LEN)
        .for_each(|((((x, v), offset), a), drho)| {
            v.0 += kick * (a.0 + g);
            x.0 += dt * v.0;
            offset.0 += dt * drho.0;
        });
    clock.advance(dt);
}
