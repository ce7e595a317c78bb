//! Tensile-instability control (Sun et al. 2018, CPC 224:63, Eq. 14): where particle i has a
//! negative pressure away from the free surface, the pressure gradient of Eq. 15 takes
//! p_j/rho_j^2 - p_i/rho_i^2 in place of the sum, so that a pair under tension does not
//! attract and clump. The difference of the two forms is 2 m (p_i/rho_i^2) sum_j grad_i W_ij,
//! which this term adds; in the free-surface region (div r below [`SURFACE_REGION_DIV_R`]) the
//! sum is kept, since the difference form loses the surface's missing neighbours.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::free_surface::SURFACE_REGION_DIV_R;
use super::{Needs, PairTerm, Scalar, Vector};

/// Sun et al. (2018)'s switch of the pressure gradient.
pub struct TensileControl {
    /// Particle mass m (kg per metre of depth).
    pub mass: f64,
}

impl PairTerm<Fluid> for TensileControl {
    const NEEDS: Needs = Needs { pressure: true, volume: true, ..Needs::NONE };
    /// sum_j grad_i W_ij and div r_i.
    type Sums = (Vector, Scalar);
    type Out = ();

    #[inline(always)]
    fn add(&self, (grad, div_r): &mut Self::Sums, pair: &FluidPair) {
        *grad += pair.grad_w;
        *div_r += super::free_surface::div_r_of(pair);
    }

    #[inline(always)]
    fn write(&self, inp: &FluidInput, i: usize, (grad, div_r): &Self::Sums, _: (), rates: &mut FluidRates) {
        let p_i = inp.p[i].0;
        if p_i < 0.0 && div_r.total() >= SURFACE_REGION_DIV_R {
            rates.acceleration += 2.0 * self.mass * p_i * grad.total();
        }
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("tensile_control");
    }
}
