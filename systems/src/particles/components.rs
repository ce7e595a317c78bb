//! Per-particle state. Every particle carries every component from spawn to the end of the
//! run, so all particles share one table and each query yields them as one set of slices
//! (no archetype changes per step: the surface flag is data).

use bevy_ecs::prelude::*;
use glam::DVec2;

/// Position x (m).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Position(pub DVec2);

/// Velocity v (m/s): at step n for the leapfrog, at the half step after it for Verlet.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Velocity(pub DVec2);

/// Density rho (kg/m^3) at step n.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Density(pub f64);

/// Particle volume m / rho (m^2), kept with the density: the pair loops read it instead of
/// dividing by rho_j per pair.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Volume(pub f64);

/// p / rho^2 (m^5 / (kg s^2)) from the equation of state (Eq. 3): the per-particle factor
/// of the pressure gradient (Eq. 15), once per particle instead of a division per pair.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct PressureTerm(pub f64);

/// Velocity at step n-1, for the leapfrog update (Eq. 17).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct PreviousVelocity(pub DVec2);

/// Density at step n-1, for the leapfrog update (Eq. 16).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct PreviousDensity(pub f64);

/// c_i of the summed density rho_i = c_i + m sum_j W_ij (kg/m^3): the initial density less
/// the initial sum, so that the sum is Eq. 14 integrated exactly along the particle paths
/// (see [`crate::integrate::density`]); changed only by rates outside Eq. 14 (density diffusion).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct DensityOffset(pub f64);

/// D rho / Dt (kg/m^3/s): for the leapfrog Eq. 14 and any density diffusion; for Verlet,
/// whose density is summed, the diffusion's part alone.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct DensityRate(pub f64);

/// D v / Dt (m/s^2): pressure, viscosity and surface tension, Eq. 15.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Acceleration(pub DVec2);

/// Divergence of position div r (Eq. 27): about 2 with full kernel support.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct PositionDivergence(pub f64);

/// Whether the particle is on the free surface (div r <= threshold, Eq. 27).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct SurfaceFlag(pub bool);

/// Inward unit surface normal (Eq. 28); zero off the surface.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Normal(pub DVec2);

/// Curvature kappa (1/m), Eq. 29; zero off the surface.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct Curvature(pub f64);

/// Distance to the nearest neighbour within the support (m), at the start of the step;
/// infinite with none. The diagnostics take the smallest to detect clumping.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct NearestNeighbour(pub f64);

/// (2h)^2 [K <grad rho>_i / rho0 + R V_i sum_j (W_ij/W(Δs))^4 grad_i W_ij], projected at the
/// free surface: the direction and size of particle shifting before its factor (see
/// `terms::shifting`).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct ShiftDirection(pub DVec2);

/// Shifting's sums over the neighbours that read positions only (see `terms::shifting`),
/// summed by the Density stage: sum_j grad_i W_ij and sum_j (W_ij/W(Δs))^4 grad_i W_ij (1/m^3).
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct ShiftSums {
    pub grad_w: DVec2,
    pub tensile: DVec2,
}

/// Everything a particle is spawned with.
#[derive(Bundle, Clone, Copy, Debug, Default)]
pub struct ParticleBundle {
    pub position: Position,
    pub velocity: Velocity,
    pub density: Density,
    pub volume: Volume,
    pub pressure_term: PressureTerm,
    pub previous_velocity: PreviousVelocity,
    pub previous_density: PreviousDensity,
    pub density_offset: DensityOffset,
    pub density_rate: DensityRate,
    pub acceleration: Acceleration,
    pub divergence: PositionDivergence,
    pub surface: SurfaceFlag,
    pub normal: Normal,
    pub curvature: Curvature,
    pub nearest: NearestNeighbour,
    pub shift: ShiftDirection,
    pub shift_sums: ShiftSums,
}

impl ParticleBundle {
    /// A particle of mass `m` at `x` moving at `v` with density `rho`.
    pub fn moving(x: DVec2, v: DVec2, m: f64, rho: f64) -> Self {
        Self {
            position: Position(x),
            velocity: Velocity(v),
            previous_velocity: PreviousVelocity(v),
            density: Density(rho),
            volume: Volume(m / rho),
            previous_density: PreviousDensity(rho),
            nearest: NearestNeighbour(f64::INFINITY),
            ..Default::default()
        }
    }
}

impl ParticleBundle {
    /// A wall particle of mass `m` at `x` with density `rho`, at rest: never on the free surface
    /// (its div r is infinite, so the alpha shape takes it for no vertex either).
    pub fn wall(x: DVec2, m: f64, rho: f64) -> Self {
        Self { divergence: PositionDivergence(f64::INFINITY), ..Self::moving(x, DVec2::ZERO, m, rho) }
    }
}

/// The particles' slices from a contiguous query: all particles live in one table (see the
/// module note), so there is exactly one item, or none for an empty world.
pub(crate) fn single_table<T>(mut tables: impl Iterator<Item = T>) -> Option<T> {
    let first = tables.next();
    assert!(tables.next().is_none(), "particles must share one table: spawn them with ParticleBundle only");
    first
}
