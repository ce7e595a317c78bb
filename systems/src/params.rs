//! Physical and numerical parameters, and the constants derived from them once per run.
//!
//! The types deserialize (serde) so that a scene can embed them, but the engine knows no
//! file format. Every field is SI.

use crate::kernel::Wendland2D;
use bevy_ecs::prelude::Resource;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Tait's exponent (Eq. 3).
pub const TAIT_GAMMA: i32 = 7;

/// The capillary Mach number U_c / c_s of the default sound speed, U_c = sqrt(sigma / (rho0 R)).
/// Shifting moves particles down the density gradient, and the mode's own pressure gradient
/// carries one of grad p / c_s^2, so it damps the mode at a rate of about 0.5 Ma_c^2 omega
/// (Galinstan, N = 1261, c_s = 5 to 14 m/s: 0.018 + 8.1 / c_s^2 1/s; docs/liquids.md). At
/// 0.02 that is 1.2e-4 / Oh of the weak viscous damping 1.63 Oh omega: 15% at Oh = 8e-4, the
/// bottom of the liquids matrix's range, and 0.13% of the amplitude a period with no viscosity.
pub const CAPILLARY_MACH: f64 = 0.02;

/// The capillary velocity U_c = sqrt(sigma / (rho0 R)) of a drop of radius R (m/s).
pub fn capillary_velocity(density: f64, surface_tension: f64, radius: f64) -> f64 {
    (surface_tension / (density * radius)).sqrt()
}

/// The default artificial sound speed U_c / [`CAPILLARY_MACH`] (m/s), so that every liquid
/// runs at the same capillary Mach number.
pub fn capillary_sound_speed(density: f64, surface_tension: f64, radius: f64) -> f64 {
    capillary_velocity(density, surface_tension, radius) / CAPILLARY_MACH
}

/// The Mach number of the default sound speed against the largest speed difference between
/// two bodies (or a body and rest): the density of a collision then varies by about that
/// much, within the density limit of 0.1.
pub const FLOW_MACH: f64 = 0.05;

/// The Mach number of the default sound speed against the capillary velocity of the spacing,
/// sqrt(sigma / (rho0 Δs)), the speed at which the rows of a closing neck meet where bodies
/// meet (T31). Measured on two touching 1 mm water drops at Δs = 25 µm: at 0.127 (c_s
/// 13.5 m/s) their surfaces met at 1.8 m/s in the neck and clumped at 0.17 ms, at 0.1 they ran
/// 20 ms; two 0.5 mm drops colliding off centre at Δs = 12.5 µm passed the density limit at
/// 0.12 and ran their 3 ms at 0.1.
pub const CONTACT_MACH: f64 = 0.1;

/// How a scene's liquid starts, as far as its defaults need to know.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// The paper's ring-packed drop, released from its Eq. 33 ellipse.
    Ring,
    /// Bodies of any shape, at any speeds.
    Bodies,
}

/// The scales a scene's defaults are chosen from (docs/theory.md section 10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// The length R (m) of the capillary velocity of the default sound speed and of the escape
    /// box: a drop's radius, or the smallest body's 2A/P.
    pub length: f64,
    /// The radius of the circle of the liquid's area (m), the smallest body's: Oh's (T14).
    pub equivalent_radius: f64,
    /// The largest speed difference between two bodies, or a body and rest (m/s).
    pub speed_differences: f64,
    /// Whether two or more bodies may meet.
    pub contacts: bool,
    pub start: Start,
}

impl Scales {
    /// A circular drop of radius `radius` at rest, its particles filling the circle of
    /// `equivalent_radius`.
    pub fn drop(radius: f64, equivalent_radius: f64) -> Self {
        Self {
            length: radius,
            equivalent_radius,
            speed_differences: 0.0,
            contacts: false,
            start: Start::Ring,
        }
    }

    /// The default sound speed (m/s): [`capillary_sound_speed`] of the length (T25), at least
    /// the speed differences over [`FLOW_MACH`] and, where bodies meet, the spacing's capillary
    /// velocity over [`CONTACT_MACH`] (T31).
    pub fn sound_speed(&self, density: f64, surface_tension: f64, spacing: f64) -> f64 {
        let contact = if self.contacts { capillary_velocity(density, surface_tension, spacing) } else { 0.0 };
        capillary_sound_speed(density, surface_tension, self.length)
            .max(self.speed_differences / FLOW_MACH)
            .max(contact / CONTACT_MACH)
    }
}

/// The fluid (SI units).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Reference density rho0 (kg/m^3).
    pub density: f64,
    /// Dynamic viscosity mu (Pa s); 0 schedules no viscosity system.
    pub viscosity: f64,
    /// Surface tension coefficient sigma (N/m): drives CSF and the capillary time step limit.
    pub surface_tension: f64,
    /// Artificial sound speed c_s (m/s) of the equation of state (Eq. 4).
    pub sound_speed: f64,
}

impl Fluid {
    /// Tait's stiffness B = rho0 c_s^2 / 7 (Pa), Eq. 4.
    pub fn stiffness(&self) -> f64 {
        self.density * self.sound_speed * self.sound_speed / TAIT_GAMMA as f64
    }

    /// Pressure from density, p = B ((rho/rho0)^7 - 1) (Pa), Eq. 3.
    #[inline]
    pub fn pressure(&self, rho: f64) -> f64 {
        self.stiffness() * ((rho / self.density).powi(TAIT_GAMMA) - 1.0)
    }

    /// Density at pressure p, the inverse of Eq. 3 (kg/m^3).
    pub fn density_at(&self, p: f64) -> f64 {
        self.density * (1.0 + p / self.stiffness()).powf(1.0 / TAIT_GAMMA as f64)
    }

    /// Kinematic viscosity nu = mu / rho0 (m^2/s).
    pub fn kinematic_viscosity(&self) -> f64 {
        self.viscosity / self.density
    }
}

/// Discretisation, time stepping and the limits that end a run as failed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Numerics {
    /// Smoothing length over initial spacing, h/Δs (support 3h).
    pub h_over_dx: f64,
    /// A particle is on the free surface when div r <= this (Eq. 27).
    pub surface_threshold: f64,
    /// Factor on min(h/c_s, sqrt(h/|a|max)) in Eq. 24 (the paper's 1/4).
    pub dt_safety: f64,
    /// Fixed time step (s) in place of the adaptive one.
    pub fixed_dt: Option<f64>,
    /// Accept a `fixed_dt` above the stability limit of [`crate::integrate::time_step`]
    /// (the stability map runs there on purpose); scene loaders reject it otherwise.
    pub allow_unstable_dt: bool,
    /// The time integration.
    pub integrator: Integrator,
    /// Every this many steps (and on the first) the leapfrog update is a forward Euler step
    /// (Eqs. 19, 20).
    pub euler_interval: u32,
    /// The run fails when max |rho/rho0 - 1| exceeds this.
    pub density_limit: f64,
    /// The run fails when the nearest pair is closer than this fraction of Δs (clumping).
    pub clump_fraction: f64,
    /// The run fails when a particle leaves the box of this many length scales R about the
    /// initial centre; no box when unset.
    pub escape_radii: Option<f64>,
    /// The viscous term of the momentum equation (Eq. 15).
    pub viscous_operator: ViscousOperator,
    /// delta of the delta-SPH density diffusion (Molteni & Colagrossi 2009); 0 for none.
    /// Unset: [`Numerics::resolve`]'s for bodies; on a ring, each drop's own with the boundary
    /// polygon ([`density_diffusion_of_drop`]), else none.
    pub density_diffusion: Option<f64>,
    /// Factor C on the particle shifting of [`crate::terms::shifting`] (Sun et al. 2017's, down
    /// the density gradient); 0 for none. Unset: [`Numerics::resolve`]'s.
    pub shifting: Option<f64>,
    /// Sun et al. (2018)'s tensile-instability control of the pressure gradient.
    pub tensile_control: bool,
    /// The share of a drop's Laplace pressure p_b = sigma / R_eq that every particle's pressure
    /// carries with the tangent CSF delta; the boundary polygon's area carries the rest
    /// ([`crate::surface_tension::surface_polygon`]). 1 is Eq. 3 as the paper has it, and what every other
    /// surface force does (a scene may set the share only with the tangent delta). In the
    /// particles p_b is the lattice's stiffness against pairing, but also a shear elasticity
    /// of d2/3 of mode 2's capillary stiffness, damped as the lattice relaxes. Unset: each
    /// drop's own, from its particles as it runs ([`laplace_pressure_in_particles`]).
    pub laplace_pressure_in_particles: Option<f64>,
}

/// The share of the Laplace pressure in the particles unless a scene sets it, measured: the
/// inviscid drop at N = 4921 runs 20 periods with 0.2 and fails at 0.18 s with 0.1 and at
/// 42.7 ms with 0 (docs/liquids.md).
pub const LAPLACE_PRESSURE_IN_PARTICLES: f64 = 0.2;

/// The share of the Laplace pressure in the particles of a scene with walls unless it sets
/// one (T36): all of it. The contact line's unbalanced pull spreads the liquid along the wall
/// under tension, and the particles' pressure must stay positive there: a water-glycerol drop
/// (Oh 0.22, whose own share is 0) spreading from 90 to 60 degrees clumped at its contact
/// line at 2.6 ms with its own share and ran its 30 ms with all of it (docs/theory.md section 2).
pub const WALL_LAPLACE_PRESSURE_IN_PARTICLES: f64 = 1.0;

/// The Ohnesorge number mu / sqrt(rho0 sigma R_eq) from which a drop gets no stabilisation of
/// its lattice, neither a share of its Laplace pressure in its particles nor shifting:
/// viscosity holds the lattice, and the share's shear elasticity (d2/3 of mode 2's stiffness
/// per unit share, `integrate/density.rs`) only shortens the period. Measured at N = 4921: with the share
/// 0.2 the period is -0.07% at Oh = 0.1 and -0.40% at 0.26, with none +0.07% and -0.25%. With
/// none the paper's release completes from Oh = 2.6e-3 up at N = 1261, and every release tried
/// from Oh = 0.1 up at N = 1261 and 4921, with shifting and without (docs/liquids.md).
pub const VISCOUS_OHNESORGE: f64 = 0.1;

/// Sun et al. (2017)'s factor C of the shifting a drop gets unless its scene sets it: without
/// shifting the paper's drop clumps at N = 4921, with it the inviscid drop runs 20 periods
/// (docs/liquids.md).
pub const SHIFTING: f64 = 1.0;

/// The least shifting factor C of a scene whose liquid meets a wall at a contact line, unless
/// it sets one (T38): a liquid whose own C is larger ([`shifting_for`]) keeps it (a water drop
/// on a 60 degree wall clumped at its contact line at 0.5 ms with 0.3, and ran 40 ms with its
/// own 1; so did a water drop hitting a wall at 1 m/s, at 0.3 ms). Without shifting, a viscous drop (Oh 0.22, whose own C is 0) spreading to 30
/// degrees clumped at its contact line at 2.2 ms and one receding to 150 degrees at 13.2 ms
/// (N = 2516); with it both run their course. At C = 1 the shifts pushed the liquid into the
/// wall, whose force then exceeded a resting drop's weight by 1.1-2.7% (Bo 1, N = 629); at 0.3
/// by 0.1-0.3%, as without shifting (docs/theory.md section 2, Contact line).
pub const CONTACT_LINE_SHIFTING: f64 = 0.3;

/// The shifting factor C of a drop at Ohnesorge number `ohnesorge`: none from
/// [`VISCOUS_OHNESORGE`] up, where the drop needs none to hold its lattice and shifting's own
/// pressure gradient damps mode 2 and shortens its period (Oh = 0.26, N = 4921: T -0.25% and
/// gamma -1.96% with it, -0.15% and -1.75% without); below, [`SHIFTING`].
pub fn shifting_for(ohnesorge: f64) -> f64 {
    if ohnesorge >= VISCOUS_OHNESORGE { 0.0 } else { SHIFTING }
}

/// The share of the Laplace pressure in the particles of a drop at Ohnesorge number `ohnesorge`
/// whose flattest surface has the curvature kappa (T27, applied per drop by
/// [`crate::particles::drops`]): none from [`VISCOUS_OHNESORGE`] up; below, 1 - kappa R_eq, at
/// least [`LAPLACE_PRESSURE_IN_PARTICLES`], so that the particle pressure sigma kappa - p_b stays
/// positive at the drop's flattest side, where the pair forces would otherwise pull (the
/// tensile instability). theta = 0.75 pi (0.73), N = 1261: the first extreme passes with
/// 6e-6 J/m of kinetic energy with 0.73 to 1, and 3e-5 J/m of particle noise with 0.2
/// (docs/liquids.md). The paper's release gives 0.19.
pub fn laplace_pressure_in_particles(flattest_curvature_times_req: f64, ohnesorge: f64) -> f64 {
    if ohnesorge >= VISCOUS_OHNESORGE {
        return 0.0;
    }
    (1.0 - flattest_curvature_times_req).clamp(LAPLACE_PRESSURE_IN_PARTICLES, 1.0)
}

/// The flattest curvature kappa R_eq (the lowest twentieth over its surface, T27) below which
/// a drop is strained and gets [`STRAINED_DENSITY_DIFFUSION`] (T28): (2/3)^(3/2), the least of
/// the Eq. 33 ellipse of amplitude eps = (a - b)/(a + b) = 0.2 (theta = 0.626 pi). The paper's
/// release (eps = 0.079) swings between 0.77 and 1.01 and gets none; the theta = 0.75 pi
/// release starts at 0.29 and stays below 0 from 4 ms on, its flat sides gone concave and
/// rough at the particle scale.
pub const STRAINED_CURVATURE: f64 = 0.544_331_053_951_817_4;

/// The delta-SPH density diffusion of a strained drop: the offsets of particles that move
/// between the surface and the interior follow their new neighbourhood, where without it
/// the second swing turns to particle noise (theta = 0.75 pi: clumped at 41-54 ms with the
/// share 0.73 to 1 alone; 5 periods at N = 1261 and 4921 with 0.03; docs/liquids.md). On the
/// paper's small release it would double the damping (+101% against the exact theory), and
/// the inviscid drop fails the density limit at 0.19 s.
pub const STRAINED_DENSITY_DIFFUSION: f64 = 0.03;

/// The delta of the density diffusion of a drop whose flattest surface has the curvature
/// kappa (T28, applied per drop by [`crate::particles::drops`]): [`STRAINED_DENSITY_DIFFUSION`]
/// below [`STRAINED_CURVATURE`], else none.
pub fn density_diffusion_of_drop(flattest_curvature_times_req: f64) -> f64 {
    if flattest_curvature_times_req < STRAINED_CURVATURE { STRAINED_DENSITY_DIFFUSION } else { 0.0 }
}

/// The delta-SPH density diffusion of a scene of bodies, the literature's value: a body starts
/// out of equilibrium (a square's corners, an impact), and without it the pressure noise of
/// that start turns into particle noise (the 2 mm water square: clumped at 9.3 ms; with 0.1
/// it runs 20 ms, its mode 4 decaying at 47 1/s, 55 with 0.03).
pub const BODIES_DENSITY_DIFFUSION: f64 = 0.1;

/// How a step advances the particles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// The paper's leapfrog-style Verlet on the continuity equation (Eqs. 14, 16-20).
    Leapfrog,
    /// Kick-drift-kick velocity Verlet with the density summed from the positions
    /// ([`crate::integrate::density`]): symplectic for the conservative forces, one evaluation a step.
    /// The default: it keeps the energy the leapfrog pumps into the particles (IIF's kinetic
    /// energy grows tenfold under the leapfrog) and has no leapfrog viscous limit (4.2 times
    /// fewer steps at 100 times water's viscosity), at 1.26 times the leapfrog's cost a step.
    #[default]
    Verlet,
}

/// The pairwise form of the viscous term.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViscousOperator {
    /// Morris et al. (1997), the paper's Eq. 15.
    Morris,
    /// Monaghan & Cleary (2005) / Español & Revenga (2003), K = 8: the default, since its
    /// dissipation is the exact one at a free surface (Colagrossi et al. 2011), where
    /// Morris's is half that of an irrotational oscillation (docs/theory.md section 8).
    #[default]
    MonaghanCleary,
}

impl ViscousOperator {
    /// The operator's stiffness against Morris's: its fastest viscous mode decays this many
    /// times faster, so the viscous limits of the time step are this many times shorter.
    /// Measured at 100 times water's viscosity (N = 1261, M = 50): Monaghan-Cleary failed at
    /// nu dt M / h^2 = 0.75 and completed 60 ms at 0.375, where Morris completes at 1.75.
    pub fn stiffness(self) -> f64 {
        match self {
            Self::Morris => 1.0,
            // K/2: the pair acts along r_ij with K = 8 where Morris has 2 mu.
            Self::MonaghanCleary => 4.0,
        }
    }
}

impl Numerics {
    /// Fills every option left unset from the fluid, the scene's scales and whether the liquid
    /// has a `contact_line` (walls and a model whose boundary polygon ends at them): the one
    /// place the defaults are chosen (docs/theory.md section 10), called by a scene loader and
    /// again by [`crate::Simulation`], so that a program that builds the engine directly gets
    /// the same physics. Shifting follows Oh ([`shifting_for`]), and a contact line gets at
    /// least [`CONTACT_LINE_SHIFTING`] and [`WALL_LAPLACE_PRESSURE_IN_PARTICLES`]; bodies get
    /// [`BODIES_DENSITY_DIFFUSION`]. Left unset, the share of the
    /// Laplace pressure in the particles and, with the polygon, the ring's density diffusion
    /// are each drop's own, chosen by the engine from its particles as it runs
    /// ([`laplace_pressure_in_particles`], [`density_diffusion_of_drop`]).
    pub fn resolve(&mut self, fluid: &Fluid, scales: &Scales, contact_line: bool) {
        let oh = fluid.viscosity / (fluid.density * fluid.surface_tension * scales.equivalent_radius).sqrt();
        let own = shifting_for(oh);
        if contact_line {
            self.shifting.get_or_insert(own.max(CONTACT_LINE_SHIFTING));
            self.laplace_pressure_in_particles.get_or_insert(WALL_LAPLACE_PRESSURE_IN_PARTICLES);
        }
        self.shifting.get_or_insert(own);
        if scales.start == Start::Bodies {
            self.density_diffusion.get_or_insert(BODIES_DENSITY_DIFFUSION);
        }
    }

    /// The shifting factor C, once resolved; none before.
    pub fn shifting_factor(&self) -> f64 {
        self.shifting.unwrap_or(0.0)
    }
}

impl Default for Numerics {
    fn default() -> Self {
        Self {
            h_over_dx: 1.0,
            surface_threshold: 1.5,
            dt_safety: 0.25,
            fixed_dt: None,
            allow_unstable_dt: false,
            integrator: Integrator::default(),
            euler_interval: 50,
            density_limit: 0.1,
            clump_fraction: 0.2,
            escape_radii: None,
            viscous_operator: ViscousOperator::default(),
            density_diffusion: None,
            shifting: None,
            tensile_control: false,
            laplace_pressure_in_particles: None,
        }
    }
}

/// Constants of one run, derived once from the scene. Read by every system.
#[derive(Resource, Clone, Debug)]
pub struct Discretisation {
    pub fluid: Fluid,
    pub numerics: Numerics,
    /// Initial particle spacing Δs (m).
    pub spacing: f64,
    /// Mass of every particle (kg per metre of depth), rho0 V0.
    pub mass: f64,
    /// The length scale R (m) of the escape box: the drop's radius.
    pub radius: f64,
    /// What the defaults are chosen from.
    pub scales: Scales,
    /// Initial centre of mass (m), the centre of the escape box.
    pub centre: DVec2,
    /// A uniform body force per unit mass g (m/s^2), gravity say; zero for none.
    pub body_force: DVec2,
    /// Density every particle starts with (kg/m^3).
    pub initial_density: f64,
    pub kernel: Wendland2D,
}

/// The scalars of an initial particle layout.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Initial particle spacing Δs (m).
    pub spacing: f64,
    /// Area each particle fills (m^2).
    pub area_per_particle: f64,
    /// Uniform initial pressure (Pa); the density follows from Eq. 3 and the mass from it.
    pub initial_pressure: f64,
    /// What the defaults are chosen from; its length is the escape box's R.
    pub scales: Scales,
}

impl Discretisation {
    pub fn new(fluid: Fluid, numerics: Numerics, layout: Layout) -> Self {
        let kernel = Wendland2D::new(numerics.h_over_dx * layout.spacing);
        let initial_density = fluid.density_at(layout.initial_pressure);
        Self {
            mass: initial_density * layout.area_per_particle,
            initial_density,
            fluid,
            numerics,
            spacing: layout.spacing,
            radius: layout.scales.length,
            scales: layout.scales,
            centre: DVec2::ZERO,
            body_force: DVec2::ZERO,
            kernel,
        }
    }

    /// Smoothing length h (m).
    pub fn h(&self) -> f64 {
        self.kernel.h()
    }
}
