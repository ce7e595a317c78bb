//! The paper's modified continuum surface force (Eq. 25) on surface particles:
//! a_i = sigma kappa_i n_i l_i / m_i, where l_i is the length of free surface that particle i
//! carries. The paper's delta = 1/Δs makes l_i = V_i/Δs; docs/theory.md section 7 shows that this
//! drifts on a stretched droplet, and the surface-spacing form measures l_i instead.
//!
//! The model adds free-surface detection (Eqs. 27, 28) to the fluid pass and runs one surface
//! pass: the curvature (Eq. 29), then this force, which reads the curvature it leaves; the
//! tangent form needs no curvature and runs its line tension alone (the samples' curvature
//! comes from the probe, [`crate::Simulation::probe_surface`]).

use super::model::Model;
use crate::pairs::lanes::LANES;
use crate::params::Discretisation;
use crate::particles::components::Acceleration;
use crate::particles::drops::{DropRules, PerDrop};
use crate::surface_tension::surface_polygon;
use crate::terms::curvature::CurvatureTerm;
use crate::terms::fluid::Fluid;
use crate::terms::free_surface::FreeSurface;
use crate::terms::surface::{self, Surface, SurfaceInput, SurfacePair, SurfaceResults};
use crate::terms::{Compiled, Needs, PairTerm, Then};
use bevy_ecs::prelude::*;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// How the surface delta function of Eq. 25 is discretised; the tangent form by default, the
/// one that conserves energy and momentum (docs/liquids.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CsfDelta {
    /// delta = 1/Δs as the paper writes it: l_i = V_i / Δs.
    Literal,
    /// l_i = half the distance between the nearest surface neighbour on each side of i along
    /// its tangent (docs/theory.md section 7).
    SurfaceSpacing,
    /// Eq. 25 integrated over the free surface as a line tension: minus the gradient of sigma
    /// times the length of the boundary of the particles' alpha shape, sigma (t_ahead +
    /// t_behind) on each vertex from the unit vectors along its edges
    /// ([`crate::surface_tension::surface_polygon`]): conservative, with forces in equal and opposite pairs;
    /// the liquid's area, the boundary's polygon and the half row outside it, also carries the
    /// drop's Laplace pressure, all but the share `numerics.laplace_pressure_in_particles`,
    /// E = sigma L - p_b (A + L Δs/2).
    #[default]
    Tangents,
}

/// Parameters of the CSF model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CsfParams {
    #[serde(default)]
    pub delta: CsfDelta,
}

/// The systems of the CSF model, inside the `SurfaceTension` stage.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CsfSystems;

/// The label of the CSF model ([`Model::label`]), but for the literal delta's.
pub const LABEL: &str = "CSF";
/// The label of the CSF model with the literal delta.
pub const LITERAL_LABEL: &str = "CSF literal";

impl Model for CsfParams {
    fn label(&self) -> &'static str {
        if self.delta == CsfDelta::Literal { LITERAL_LABEL } else { LABEL }
    }

    fn has_boundary_polygon(&self) -> bool {
        self.delta == CsfDelta::Tangents
    }

    /// With the polygon, each drop's own share and delta unless the scene sets them (T27, T28:
    /// the delta's rule was measured with the polygon only).
    fn drop_rules(&self, disc: &Discretisation) -> DropRules {
        let n = &disc.numerics;
        if !self.has_boundary_polygon() {
            return DropRules::scene(n);
        }
        let own = |set: Option<f64>| set.map_or(PerDrop::Own, PerDrop::Fixed);
        DropRules { share: own(n.laplace_pressure_in_particles), diffusion: own(n.density_diffusion) }
    }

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
            // The line tension reads no curvature: the probe measures it at sample times.
            CsfDelta::Tangents => {
                Compiled { system: surface_polygon::line_tension.into_configs(), terms: vec!["line_tension"] }
            }
        };
        Some(Compiled { system: pass.system.in_set(CsfSystems), terms: pass.terms })
    }

    fn finds_free_surface(&self) -> bool {
        true
    }
}

/// How a CSF force discretises the surface element of particle i in Eq. 25.
pub trait LineElement: Send + Sync + 'static {
    const NAME: &'static str;
    type Sums: Copy + Default;
    fn start(&self) -> Self::Sums;
    /// Adds the pairs of the lanes.
    fn add(&self, sums: &mut Self::Sums, pairs: &SurfacePair);
    /// The integral of kappa n over the surface that i carries (1/sigma of its force, N/N):
    /// kappa_i n_i l_i for a length l_i.
    fn kappa_n_dl(&self, sums: &Self::Sums, input: &SurfaceInput, i: usize, kappa: f64) -> DVec2;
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
    fn kappa_n_dl(&self, _: &(), input: &SurfaceInput, i: usize, kappa: f64) -> DVec2 {
        kappa * self.mass / (input.rho[i].0 * self.spacing) * input.normal[i].0
    }
}

/// l_i = half the distance between the nearest surface neighbours of i on either side of its
/// tangent; the distance to the one side found when the other is empty; 0 for an isolated
/// surface particle (docs/theory.md section 7).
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

    fn add(&self, (ahead, behind): &mut Self::Sums, pairs: &SurfacePair) {
        let tangent = pairs.n_i.lane(0).perp();
        for k in 0..LANES {
            let (r2, r_ij) = (pairs.r2.lane(k), pairs.r_ij.lane(k));
            if pairs.on_surface.lane(k) == 0.0 || r2 >= self.support2 {
                continue;
            }
            // x_j - x_i = -r_ij.
            let side = if (-r_ij).dot(tangent) >= 0.0 { &mut *ahead } else { &mut *behind };
            if r2 < side.0 {
                *side = (r2, r_ij);
            }
        }
    }

    fn kappa_n_dl(&self, (ahead, behind): &Self::Sums, input: &SurfaceInput, i: usize, kappa: f64) -> DVec2 {
        let l_i = match (ahead.0.is_finite(), behind.0.is_finite()) {
            (true, true) => 0.5 * (behind.1 - ahead.1).length(),
            (true, false) => ahead.0.sqrt(),
            (false, true) => behind.0.sqrt(),
            (false, false) => 0.0,
        };
        kappa * l_i * input.normal[i].0
    }
}

/// Eq. 25: adds (sigma / m) kappa_i n_i l_i, as the line element `L` discretises it, to the
/// acceleration of every surface particle, with kappa_i from the curvature term before it.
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
    fn add(&self, sums: &mut L::Sums, pairs: &SurfacePair) {
        self.line.add(sums, pairs);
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
            acc.0 += self.sigma_over_m * self.line.kappa_n_dl(sums, input, i, results.curvature);
        }
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push(L::NAME);
    }
}
