//! The paper's modified continuum surface force (Eq. 25) on surface particles:
//! a_i = sigma kappa_i n_i l_i / m_i, where l_i is the length of free surface that particle i
//! carries. The paper's delta = 1/Δs makes l_i = V_i/Δs; SPEC.md section 7 shows that this
//! drifts on a stretched droplet, and the surface-spacing form measures l_i instead.
//!
//! The model adds free-surface detection (Eqs. 27, 28) to the fluid pass and runs one surface
//! pass: the curvature (Eq. 29), then this force, which reads the curvature it leaves.

use crate::components::Acceleration;
use crate::model::Model;
use crate::params::Discretisation;
use crate::terms::curvature::CurvatureTerm;
use crate::terms::fluid::Fluid;
use crate::terms::free_surface::FreeSurface;
use crate::terms::surface::{self, Surface, SurfaceInput, SurfacePair, SurfaceResults};
use crate::terms::{Compiled, Needs, PairTerm, Then};
use bevy_ecs::prelude::*;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// How the surface delta function of Eq. 25 is discretised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CsfDelta {
    /// delta = 1/Δs as the paper writes it: l_i = V_i / Δs.
    Literal,
    /// l_i = half the distance between the nearest surface neighbour on each side of i along
    /// its tangent (SPEC.md section 7).
    SurfaceSpacing,
    /// Eq. 25 integrated over the arc that particle i carries: sigma (t_ahead + t_behind), the
    /// unit vectors from i to its nearest surface neighbour on each side, which is minus the
    /// gradient of sigma times the length of the surface polygon.
    Tangents,
}

/// Parameters of the CSF model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CsfParams {
    pub delta: CsfDelta,
}

/// The systems of the CSF model, inside the `SurfaceTension` stage.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CsfSystems;

impl Model for CsfParams {
    fn fluid_terms<T: PairTerm<Fluid>>(
        &self,
        disc: &Discretisation,
        terms: T,
        next: impl Then<Fluid>,
    ) -> Compiled {
        next.then((terms, FreeSurface { threshold: disc.numerics.surface_threshold }))
    }

    fn surface_pass(&self, disc: &Discretisation) -> Option<Compiled> {
        let sigma_over_m = disc.fluid.surface_tension / disc.mass;
        let pass = match self.delta {
            CsfDelta::Literal => {
                let line = Literal { mass: disc.mass, spacing: disc.spacing };
                surface::Compile.then((CurvatureTerm, CsfForce { sigma_over_m, line }))
            }
            CsfDelta::SurfaceSpacing => {
                let support2 = disc.kernel.support() * disc.kernel.support();
                surface::Compile
                    .then((CurvatureTerm, CsfForce { sigma_over_m, line: SurfaceSpacing { support2 } }))
            }
            CsfDelta::Tangents => {
                let support2 = disc.kernel.support() * disc.kernel.support();
                surface::Compile
                    .then((CurvatureTerm, TangentForce { sigma_over_m, sides: SurfaceSpacing { support2 } }))
            }
        };
        Some(Compiled { system: pass.system.in_set(CsfSystems), terms: pass.terms })
    }
}

/// How a CSF force finds the length of surface l_i that particle i carries.
pub trait LineElement: Send + Sync + 'static {
    const NAME: &'static str;
    type Sums: Copy + Default;
    fn start(&self) -> Self::Sums;
    fn add(&self, sums: &mut Self::Sums, pair: &SurfacePair);
    fn length(&self, sums: &Self::Sums, input: &SurfaceInput, i: usize) -> f64;
}

/// l_i = V_i / Δs = m / (rho_i Δs): Eq. 25 as written.
pub struct Literal {
    mass: f64,
    spacing: f64,
}

impl LineElement for Literal {
    const NAME: &'static str = "csf_force_literal";
    type Sums = ();
    fn start(&self) {}
    fn add(&self, _: &mut (), _: &SurfacePair) {}
    fn length(&self, _: &(), input: &SurfaceInput, i: usize) -> f64 {
        self.mass / (input.rho[i].0 * self.spacing)
    }
}

/// l_i = half the distance between the nearest surface neighbours of i on either side of its
/// tangent; the distance to the one side found when the other is empty; 0 for an isolated
/// surface particle (SPEC.md section 7).
pub struct SurfaceSpacing {
    /// (3h)^2: the candidates beyond the support are not neighbours.
    support2: f64,
}

/// The nearest surface neighbour found on one side: r_ij^2 and r_ij.
type Side = (f64, DVec2);

impl LineElement for SurfaceSpacing {
    const NAME: &'static str = "csf_force_surface_spacing";
    /// Ahead of i along the tangent, and behind.
    type Sums = (Side, Side);

    fn start(&self) -> Self::Sums {
        ((f64::INFINITY, DVec2::ZERO), (f64::INFINITY, DVec2::ZERO))
    }

    fn add(&self, (ahead, behind): &mut Self::Sums, pair: &SurfacePair) {
        if pair.on_surface == 0.0 || pair.r2 >= self.support2 {
            return;
        }
        // x_j - x_i = -r_ij.
        let side = if (-pair.r_ij).dot(pair.n_i.perp()) >= 0.0 { ahead } else { behind };
        if pair.r2 < side.0 {
            *side = (pair.r2, pair.r_ij);
        }
    }

    fn length(&self, (ahead, behind): &Self::Sums, _: &SurfaceInput, _: usize) -> f64 {
        match (ahead.0.is_finite(), behind.0.is_finite()) {
            (true, true) => 0.5 * (behind.1 - ahead.1).length(),
            (true, false) => ahead.0.sqrt(),
            (false, true) => behind.0.sqrt(),
            (false, false) => 0.0,
        }
    }
}

/// Eq. 25: adds sigma kappa_i n_i l_i / m to the acceleration of every surface particle, with
/// kappa_i from the curvature term before it.
pub struct CsfForce<L> {
    sigma_over_m: f64,
    line: L,
}

impl<L: LineElement> PairTerm<Surface> for CsfForce<L> {
    const NEEDS: Needs = Needs::NONE;
    type Sums = L::Sums;
    type Out = &'static mut Acceleration;

    fn start(&self, _: &SurfaceInput, _: usize) -> L::Sums {
        self.line.start()
    }

    #[inline(always)]
    fn add(&self, sums: &mut L::Sums, _: usize, pair: &SurfacePair) {
        self.line.add(sums, pair);
    }

    fn write(
        &self,
        input: &SurfaceInput,
        i: usize,
        sums: &L::Sums,
        acc: &mut Acceleration,
        results: &mut SurfaceResults,
    ) {
        if input.flag[i].0 {
            let l_i = self.line.length(sums, input, i);
            acc.0 += self.sigma_over_m * results.curvature * l_i * input.normal[i].0;
        }
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push(L::NAME);
    }
}

/// The tangent form of Eq. 25 (see [`CsfDelta::Tangents`]): adds
/// (sigma / m) (t_ahead + t_behind) to the acceleration of every surface particle.
pub struct TangentForce {
    sigma_over_m: f64,
    sides: SurfaceSpacing,
}

impl PairTerm<Surface> for TangentForce {
    const NEEDS: Needs = Needs::NONE;
    type Sums = (Side, Side);
    type Out = &'static mut Acceleration;

    fn start(&self, _: &SurfaceInput, _: usize) -> Self::Sums {
        self.sides.start()
    }

    #[inline(always)]
    fn add(&self, sums: &mut Self::Sums, _: usize, pair: &SurfacePair) {
        self.sides.add(sums, pair);
    }

    fn write(
        &self,
        input: &SurfaceInput,
        i: usize,
        (ahead, behind): &Self::Sums,
        acc: &mut Acceleration,
        _: &mut SurfaceResults,
    ) {
        if input.flag[i].0 {
            // x_j - x_i = -r_ij; a side with no neighbour adds nothing.
            let unit = |(r2, r_ij): &Side| if r2.is_finite() { -*r_ij / r2.sqrt() } else { DVec2::ZERO };
            acc.0 += self.sigma_over_m * (unit(ahead) + unit(behind));
        }
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("csf_force_tangents");
    }
}
