//! The distance from each particle to its nearest neighbour within the support, for the
//! clumping check of SPEC.md section 5.

use super::fluid::{Fluid, FluidInput, FluidLanes, FluidRates};
use super::{Needs, PairTerm, Scalar};
use crate::components::NearestNeighbour;
use crate::lanes::LANES;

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
        [self.support2; LANES]
    }

    #[inline(always)]
    fn add(&self, nearest2: &mut Scalar, _: &FluidInput, _: usize, l: &FluidLanes) {
        for k in 0..LANES {
            nearest2[k] = if l.r2[k] < nearest2[k] { l.r2[k] } else { nearest2[k] };
        }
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
        let nearest2 = nearest2.iter().copied().fold(self.support2, f64::min);
        out.0 = if nearest2 < self.support2 { nearest2.sqrt() } else { f64::INFINITY };
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("nearest_pair");
    }
}
