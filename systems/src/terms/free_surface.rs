//! Free-surface detection (Eq. 27) and normals (Eq. 28): div r_i = -sum_j V_j r_ij . grad_i W_ij,
//! about 2 with full support; particle i is on the surface when div r_i <= threshold, and there
//! its inward normal is n_i = grad c_i / |grad c_i| with grad c_i = sum_j V_j grad_i W_ij.

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Scalar, Vector};
use crate::particles::components::{Normal, PositionDivergence, SurfaceFlag};
use glam::DVec2;

/// div r below which a particle is in the free-surface region: half-way from the surface
/// threshold (1.5) to a full support (2).
pub const SURFACE_REGION_DIV_R: f64 = 1.75;

/// The pairs' shares of div r_i (Eq. 27): -V_j r_ij . grad_i W_ij = -V_j F_ij r_ij^2.
#[inline(always)]
pub fn div_r_of(pair: &FluidPair) -> Scalar {
    -pair.vol_j * pair.f_ij * pair.r2
}

/// Adds the pairs to div r_i (Eq. 27) and grad c_i = sum_j V_j grad_i W_ij (Eq. 28).
#[inline(always)]
pub fn add_pair(div_r: &mut Scalar, grad_c: &mut Vector, pair: &FluidPair) {
    *div_r += div_r_of(pair);
    *grad_c += pair.vol_j * pair.grad_w;
}

/// Eqs. 27 and 28.
pub struct FreeSurface {
    /// A particle is on the surface when div r <= this.
    pub threshold: f64,
}

impl PairTerm<Fluid> for FreeSurface {
    const NEEDS: Needs = Needs { volume: true, ..Needs::NONE };
    /// div r_i and grad c_i.
    type Sums = (Scalar, Vector);
    type Out = (&'static mut PositionDivergence, (&'static mut SurfaceFlag, &'static mut Normal));

    #[inline(always)]
    fn add(&self, (div_r, grad_c): &mut Self::Sums, pair: &FluidPair) {
        add_pair(div_r, grad_c, pair);
    }

    #[inline(always)]
    fn write(
        &self,
        _: &FluidInput,
        _: usize,
        (div_r, grad_c): &Self::Sums,
        (div, (flag, normal)): (&mut PositionDivergence, (&mut SurfaceFlag, &mut Normal)),
        results: &mut FluidRates,
    ) {
        (results.div_r, results.grad_c) = (div_r.total(), grad_c.total());
        div.0 = results.div_r;
        flag.0 = div.0 <= self.threshold;
        normal.0 = if flag.0 { results.grad_c.normalize_or_zero() } else { DVec2::ZERO };
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("free_surface");
    }
}
