//! Tartakovsky & Meakin's inter-particle interaction force (Eq. 35):
//! F_ij = s_ij cos(1.5 pi r_ij / (3h)) r_ij/|r_ij| for r_ij < 3h, repulsive below h and
//! attractive between h and 3h; the acceleration of i is sum_j F_ij / m_i. The model adds this
//! one pair term to the fluid pass and needs no free surface.

use super::model::Model;
use crate::pairs::lanes;
use crate::params::Discretisation;
use crate::terms::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use crate::terms::{Compiled, Needs, PairTerm, Then, Vector};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of the IIF model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IifParams {
    /// Pair force strength s_ij (N per metre of depth). The paper's "0.012 for water" has
    /// no units and no rule: this is the model's tuning parameter.
    pub strength: f64,
}

/// The label of the IIF model ([`Model::label`]).
pub const LABEL: &str = "IIF";

impl Model for IifParams {
    fn label(&self) -> &'static str {
        LABEL
    }

    fn positive_parameters(&self) -> Vec<(&'static str, f64, &'static str)> {
        // `model: none` is the way to no surface force; a negative s_ij pushes apart.
        vec![("strength", self.strength, "N/m")]
    }

    fn fluid_terms<T: PairTerm<Fluid>>(
        &self,
        disc: &Discretisation,
        terms: T,
        next: impl Then<Fluid>,
    ) -> Compiled {
        let support = disc.kernel.support();
        let force = IifForce { s_over_m: self.strength / disc.mass, support, phase: 1.5 * PI / support };
        next.then((terms, force))
    }

    fn surface_pass(&self, _: &Discretisation) -> Option<Compiled> {
        None
    }
}

/// Eq. 35 as an acceleration: sum_j (s/m) cos(1.5 pi r_ij/(3h)) r_ij/|r_ij|.
pub struct IifForce {
    /// s_ij / m (m/s^2).
    s_over_m: f64,
    /// 3h (m).
    support: f64,
    /// 1.5 pi / (3h) (1/m).
    phase: f64,
}

impl PairTerm<Fluid> for IifForce {
    const NEEDS: Needs = Needs::NONE;
    type Sums = Vector;
    type Out = ();

    #[inline(always)]
    fn add(&self, sum: &mut Vector, pair: &FluidPair) {
        let r = pair.r;
        // The lane-wise cosine of crate::pairs::lanes: the library's is a call per pair.
        let f = self.s_over_m * lanes::cos(self.phase * r) / r;
        // The cosine does not vanish at the support: beyond it a pair adds nothing.
        let f = r.below_or_zero(self.support, f);
        *sum += f * pair.r_ij;
    }

    #[inline(always)]
    fn write(&self, _: &FluidInput, _: usize, sum: &Vector, _: (), rates: &mut FluidRates) {
        rates.acceleration += sum.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("iif_force");
    }
}
