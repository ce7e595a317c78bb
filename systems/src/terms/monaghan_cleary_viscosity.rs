//! The Monaghan-Cleary (2005) / Español-Revenga (2003) viscous term, in place of Morris's in
//! Eq. 15: a_i = K (mu / rho_i) sum_j V_j (v_ij . r_ij) / (r_ij^2 + eta^2) grad_i W_ij with
//! K = 2(d + 2) = 8 in 2D and eta^2 = 0.01 h^2. Its sum converges to mu [2 e:e + (div u)^2]
//! even where a free surface cuts the support (Colagrossi et al. 2011, PRE 84:046705), so an
//! irrotational oscillation loses energy at the rate 2 mu e:e of the theory (docs/theory.md
//! section 8); Morris's converges to mu |grad u|^2 only in the bulk.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Vector};

/// K = 2(d + 2) in d = 2 dimensions.
pub const K: f64 = 8.0;

/// The Monaghan-Cleary viscous term for one dynamic viscosity.
pub struct MonaghanClearyViscosity {
    /// K mu (Pa s).
    pub k_mu: f64,
    /// eta^2 = 0.01 h^2 (m^2): keeps the pair finite as r_ij -> 0.
    pub eta2: f64,
}

impl PairTerm<Fluid> for MonaghanClearyViscosity {
    const NEEDS: Needs = Needs { velocity: true, volume: true, ..Needs::NONE };
    /// sum_j V_j (v_ij . r_ij) / (r_ij^2 + eta^2) grad_i W_ij.
    type Sums = Vector;
    type Out = ();

    #[inline(always)]
    fn add(&self, sums: &mut Vector, pair: &FluidPair) {
        let pi_ij = pair.vol_j * pair.v_ij.dot(pair.r_ij) / (pair.r2 + self.eta2);
        *sums += pi_ij * pair.grad_w;
    }

    #[inline(always)]
    fn write(&self, inp: &FluidInput, i: usize, sums: &Vector, _: (), rates: &mut FluidRates) {
        rates.acceleration += (self.k_mu / inp.rho[i].0) * sums.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("monaghan_cleary_viscosity");
    }
}
