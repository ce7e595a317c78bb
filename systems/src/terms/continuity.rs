//! Continuity (Eq. 14): D rho_i/Dt = sum_j m_j (v_i - v_j) . grad_i W_ij.

use super::fluid::{Fluid, FluidInput, FluidLanes, FluidRates};
use super::{Needs, PairTerm, Scalar};
use crate::lanes::{LANES, total};

/// Eq. 14 with one mass m for every particle.
pub struct Continuity {
    /// Particle mass m (kg per metre of depth).
    pub mass: f64,
}

impl PairTerm<Fluid> for Continuity {
    const NEEDS: Needs = Needs { velocity: true, ..Needs::NONE };
    /// sum_j v_ij . grad_i W_ij.
    type Sums = Scalar;
    type Out = ();

    fn start(&self, _: &FluidInput, _: usize) -> Scalar {
        [0.0; LANES]
    }

    #[inline(always)]
    fn add(&self, sums: &mut Scalar, _: &FluidInput, _: usize, l: &FluidLanes) {
        let ([rx, ry], [vx, vy]) = (&l.r_ij, &l.v_ij);
        for k in 0..LANES {
            let (gx, gy) = (l.f_ij[k] * rx[k], l.f_ij[k] * ry[k]);
            sums[k] += vx[k] * gx + vy[k] * gy;
        }
    }

    #[inline(always)]
    fn write(&self, _: &FluidInput, _: usize, sums: &Scalar, _: (), rates: &mut FluidRates) {
        rates.density_rate += self.mass * total(sums);
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("continuity");
    }
}
