//! Per-step diagnostics and the failure checks of docs/theory.md section 5, plus wall time per stage.

use crate::integrate::SimClock;
use crate::params::Discretisation;
use crate::particles::components::{
    Acceleration, Density, NearestNeighbour, Position, Velocity, Volume, single_table,
};
use crate::stages::SphSystems;
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;
use std::fmt;
use std::time::{Duration, Instant};

/// Why a run failed.
#[derive(Clone, Debug, PartialEq)]
pub enum FailureReason {
    /// A position, velocity or density is NaN or infinite.
    NonFinite { quantity: &'static str, particle: usize },
    /// max |rho/rho0 - 1| exceeded the limit.
    DensityLimit { max_error: f64, limit: f64 },
    /// A particle left the box of `escape_radii` radii about the initial centre.
    Escaped { particle: usize, distance: f64, limit: f64 },
    /// The nearest pair came closer than `clump_fraction` of Δs.
    Clumped { distance: f64, limit: f64 },
}

impl FailureReason {
    /// A one-word class, as the stability map colours it.
    pub fn class(&self) -> &'static str {
        match self {
            Self::NonFinite { .. } => "diverged",
            Self::DensityLimit { .. } => "diverged",
            Self::Escaped { .. } => "escaped",
            Self::Clumped { .. } => "clumped",
        }
    }
}

impl fmt::Display for FailureReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite { quantity, particle } => {
                write!(f, "{quantity} of particle {particle} is not finite")
            }
            Self::DensityLimit { max_error, limit } => {
                write!(f, "max |rho/rho0 - 1| = {max_error:.4} exceeds the limit {limit}")
            }
            Self::Escaped { particle, distance, limit } => {
                write!(
                    f,
                    "particle {particle} is {distance:.3e} m from the centre, beyond the box half-width {limit:.3e} m"
                )
            }
            Self::Clumped { distance, limit } => {
                write!(f, "nearest pair {distance:.3e} m apart, closer than the clumping limit {limit:.3e} m")
            }
        }
    }
}

/// When and why the run failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub step: u64,
    pub time: f64,
    pub reason: FailureReason,
}

/// State of the particles after the last step.
#[derive(Resource, Clone, Debug, Default)]
pub struct Diagnostics {
    /// Total mass sum_i rho_i V_i (kg per metre of depth): N m while the volumes the pair
    /// terms read stay consistent with the densities.
    pub mass: f64,
    /// Total momentum (kg m/s per metre of depth).
    pub momentum: DVec2,
    /// The net force of the last step on the liquid but its body force, sum_i m a_i (N per
    /// metre of depth): the liquid's pairs cancel, so the walls' force and the surface model's.
    pub force: DVec2,
    /// Kinetic energy (J per metre of depth).
    pub kinetic_energy: f64,
    /// max |rho/rho0 - 1|.
    pub max_density_error: f64,
    /// Largest particle speed (m/s).
    pub max_speed: f64,
    /// Half the extent of the particle centres along x, the equatorial radius r_x (m).
    pub r_x: f64,
    /// Half the extent along y, r_y (m).
    pub r_y: f64,
    /// Centre of mass (m).
    pub centre: DVec2,
    /// Nearest pair distance at the start of the step (m).
    pub min_pair_distance: f64,
    /// Set on the first failing step; the run stops there.
    pub failure: Option<Failure>,
}

/// Particles per partial sum: fixed, so that the sums (and so the diagnostics) do not depend
/// on the thread count.
const CHUNK: usize = 1024;

/// Sums and extremes over one chunk of particles.
#[derive(Clone, Debug)]
pub(crate) struct Partial {
    mass: f64,
    momentum: DVec2,
    force: DVec2,
    kinetic_energy: f64,
    max_density_error: f64,
    max_speed: f64,
    nearest: f64,
    moment: DVec2,
    lo: DVec2,
    hi: DVec2,
    non_finite: Option<FailureReason>,
    escaped: Option<FailureReason>,
}

/// Stage `Diagnostics`: refreshes [`Diagnostics`] of the fluid and records the first failure.
pub(crate) fn diagnose(
    query: Query<(&Position, &Velocity, &Acceleration, &Density, &Volume, &NearestNeighbour)>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
    clock: Res<SimClock>,
    mut diag: ResMut<Diagnostics>,
    mut partials: Local<Vec<Partial>>,
) {
    let Some((x, v, a, rho, vol, nearest)) = single_table(query.contiguous_iter().expect("dense")) else {
        return;
    };
    let (m, rho0) = (disc.mass, disc.fluid.density);
    let n = &disc.numerics;
    let box_half = n.escape_radii.map_or(f64::INFINITY, |radii| radii * disc.radius);
    let f = walls.fluid;
    x[..f]
        .par_chunks(CHUNK)
        .zip(v[..f].par_chunks(CHUNK))
        .zip(a[..f].par_chunks(CHUNK))
        .zip(rho[..f].par_chunks(CHUNK))
        .zip(vol[..f].par_chunks(CHUNK))
        .zip(nearest[..f].par_chunks(CHUNK))
        .enumerate()
        .map(|(c, (((((x, v), a), rho), vol), nearest))| {
            let mut p = Partial {
                mass: 0.0,
                momentum: DVec2::ZERO,
                force: DVec2::ZERO,
                kinetic_energy: 0.0,
                max_density_error: 0.0,
                max_speed: 0.0,
                nearest: f64::INFINITY,
                moment: DVec2::ZERO,
                lo: DVec2::splat(f64::INFINITY),
                hi: DVec2::splat(f64::NEG_INFINITY),
                non_finite: None,
                escaped: None,
            };
            for (k, (((((x, v), a), rho), vol), nearest)) in
                x.iter().zip(v).zip(a).zip(rho).zip(vol).zip(nearest).enumerate()
            {
                let particle = c * CHUNK + k;
                if p.non_finite.is_none() {
                    p.non_finite = [
                        ("position", x.0.is_finite()),
                        ("velocity", v.0.is_finite()),
                        ("density", rho.0.is_finite()),
                    ]
                    .into_iter()
                    .find(|(_, ok)| !ok)
                    .map(|(quantity, _)| FailureReason::NonFinite { quantity, particle });
                }
                let off = (x.0 - disc.centre).abs().max_element();
                if p.escaped.is_none() && off > box_half {
                    p.escaped = Some(FailureReason::Escaped { particle, distance: off, limit: box_half });
                }
                p.mass += rho.0 * vol.0;
                p.momentum += m * v.0;
                p.force += m * a.0;
                p.kinetic_energy += 0.5 * m * v.0.length_squared();
                p.max_density_error = p.max_density_error.max((rho.0 / rho0 - 1.0).abs());
                p.max_speed = p.max_speed.max(v.0.length());
                p.nearest = p.nearest.min(nearest.0);
                p.moment += m * x.0;
                p.lo = p.lo.min(x.0);
                p.hi = p.hi.max(x.0);
            }
            p
        })
        .collect_into_vec(&mut partials);
    let mut d =
        Diagnostics { failure: diag.failure.take(), min_pair_distance: f64::INFINITY, ..Default::default() };
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    let (mut non_finite, mut escaped) = (None, None);
    for p in partials.iter() {
        d.mass += p.mass;
        d.momentum += p.momentum;
        d.force += p.force;
        d.kinetic_energy += p.kinetic_energy;
        d.max_density_error = d.max_density_error.max(p.max_density_error);
        d.max_speed = d.max_speed.max(p.max_speed);
        d.min_pair_distance = d.min_pair_distance.min(p.nearest);
        d.centre += p.moment;
        lo = lo.min(p.lo);
        hi = hi.max(p.hi);
        non_finite = non_finite.or_else(|| p.non_finite.clone());
        escaped = escaped.or_else(|| p.escaped.clone());
    }
    d.centre /= d.mass;
    d.r_x = 0.5 * (hi.x - lo.x);
    d.r_y = 0.5 * (hi.y - lo.y);
    if d.failure.is_none() {
        let clump = n.clump_fraction * disc.spacing;
        let reason = non_finite
            .or_else(|| {
                (d.max_density_error > n.density_limit).then_some(FailureReason::DensityLimit {
                    max_error: d.max_density_error,
                    limit: n.density_limit,
                })
            })
            .or(escaped)
            .or_else(|| {
                (d.min_pair_distance < clump)
                    .then_some(FailureReason::Clumped { distance: d.min_pair_distance, limit: clump })
            });
        d.failure = reason.map(|reason| Failure { step: clock.step, time: clock.time, reason });
    }
    *diag = d;
}

/// Wall time spent in each stage since the run began.
#[derive(Resource, Clone, Debug)]
pub struct StageTimings {
    mark: Instant,
    /// Indexed by `SphSystems as usize`.
    pub total: [Duration; SphSystems::ALL.len()],
}

impl Default for StageTimings {
    fn default() -> Self {
        Self { mark: Instant::now(), total: Default::default() }
    }
}

impl StageTimings {
    /// (stage, total wall time) for every stage that ran.
    pub fn per_stage(&self) -> impl Iterator<Item = (SphSystems, Duration)> + '_ {
        SphSystems::ALL.into_iter().zip(self.total).filter(|(_, t)| !t.is_zero())
    }
}

/// Starts the step's clock: scheduled first in the first stage.
pub fn start_stage_clock(mut timings: ResMut<StageTimings>) {
    timings.mark = Instant::now();
}

/// A system that charges the time since the last mark to `stage`: scheduled last in it.
pub fn lap(stage: SphSystems) -> impl FnMut(ResMut<StageTimings>) {
    move |mut timings: ResMut<StageTimings>| {
        let now = Instant::now();
        let spent = now - timings.mark;
        timings.total[stage as usize] += spent;
        timings.mark = now;
    }
}
