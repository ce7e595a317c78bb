//! Morris et al. (1997) viscosity, the viscous part of the momentum equation (Eq. 15):
//! a_i = sum_j m_j (mu_i + mu_j)/(rho_i rho_j) (v_i - v_j) (1/r_ij) dW/dr. With one mu it is
//! (2 mu / rho_i) sum_j V_j v_ij F_ij. At a free surface it dissipates mu |grad u|^2 rather than
//! 2 mu e:e (docs/theory.md section 8).

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Vector};

/// The viscous part of Eq. 15 for one dynamic viscosity.
pub struct MorrisViscosity {
    /// 2 mu (Pa s).
    pub two_mu: f64,
}

impl PairTerm<Fluid> for MorrisViscosity {
    const NEEDS: Needs = Needs { velocity: true, volume: true, ..Needs::NONE };
    /// sum_j V_j v_ij F_ij.
    type Sums = Vector;
    type Out = ();

    #[inline(always)]
    fn add(&self, sums: &mut Vector, pair: &FluidPair) {
        *sums += (pair.f_ij * pair.vol_j) * pair.v_ij;
    }

    #[inline(always)]
    fn write(&self, inp: &FluidInput, i: usize, sums: &Vector, _: (), rates: &mut FluidRates) {
        rates.acceleration += (self.two_mu / inp.rho[i].0) * sums.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("morris_viscosity");
    }
}
