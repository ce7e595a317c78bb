//! The distance from each particle to its nearest neighbour within the support, for the
//! clumping check of docs/theory.md section 5.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Scalar};
use crate::particles::components::NearestNeighbour;

/// Stores [`NearestNeighbour`]: infinite with no neighbour within the support.
pub struct NearestPair {
    /// (3h)^2 (m^2).
    pub support2: f64,
}

impl PairTerm<Fluid> for NearestPair {
    const NEEDS: Needs = Needs::NONE;
    /// The smallest r_ij^2 per lane.
    type Sums = Scalar;
    type Out = &'static mut NearestNeighbour;

    fn start(&self, _: &FluidInput, _: usize) -> Scalar {
        Scalar::splat(self.support2)
    }

    #[inline(always)]
    fn add(&self, nearest2: &mut Scalar, pair: &FluidPair) {
        *nearest2 = pair.r2.min(*nearest2);
    }

    #[inline(always)]
    fn write(
        &self,
        _: &FluidInput,
        _: usize,
        nearest2: &Scalar,
        out: &mut NearestNeighbour,
        _: &mut FluidRates,
    ) {
        let nearest2 = nearest2.0.to_array().into_iter().fold(self.support2, f64::min);
        out.0 = if nearest2 < self.support2 { nearest2.sqrt() } else { f64::INFINITY };
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("nearest_pair");
    }
}
