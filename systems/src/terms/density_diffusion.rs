//! delta-SPH density diffusion (Molteni & Colagrossi 2009, CPC 180:861, Eq. 8) added to the
//! continuity equation (Eq. 14): D rho_i/Dt += delta h c_s sum_j psi_ij . grad_i W_ij V_j with
//! psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / r_ij^2, that is -2 delta h c_s sum_j (rho_j -
//! rho_i) F_ij V_j. It damps the pressure noise of the weakly compressible scheme; with no
//! gravity Fourtakas et al. (2019)'s hydrostatic correction is zero, so this is their DDT too.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Scalar};

/// The diffusive term of Molteni & Colagrossi, each particle at its drop's delta
/// ([`crate::particles::drops::Drops::diffusion`]).
pub struct DensityDiffusion {
    /// -2 h c_s (m^2/s).
    pub coefficient: f64,
}

impl PairTerm<Fluid> for DensityDiffusion {
    const NEEDS: Needs = Needs { volume: true, density: true, ..Needs::NONE };
    /// sum_j (rho_j - rho_i) F_ij V_j.
    type Sums = Scalar;
    type Out = ();

    #[inline(always)]
    fn add(&self, sums: &mut Scalar, pair: &FluidPair) {
        *sums += pair.rho_ji * pair.f_ij * pair.vol_j;
    }

    #[inline(always)]
    fn write(&self, inp: &FluidInput, i: usize, sums: &Scalar, _: (), rates: &mut FluidRates) {
        rates.density_rate += self.coefficient * inp.diffusion[i] * sums.total();
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("density_diffusion");
    }
}
