//! Curvature of the free surface (Eq. 29), from the flags and normals that group 1 found
//! (Eqs. 27, 28): kappa_i = -epsilon d [sum_j V_j (n_i - n_j) . grad_i W_ij] /
//! [sum_j V_j |r_ij| dW/dr], both sums over surface neighbours j only (docs/theory.md section 2);
//! zero off the surface or with no surface neighbour.

use super::surface::{Surface, SurfaceInput, SurfacePair, SurfaceResults};
use super::{Needs, PairTerm, Scalar};
use crate::particles::components::Curvature;

/// epsilon * d of Eq. 29 (epsilon = 0.5, d = 2): the reading of docs/theory.md section 2, under which
/// points on a circle with radial normals give kappa = 1/R exactly.
const CURVATURE_SCALE: f64 = 0.5 * 2.0;

/// Eq. 29: stores [`Curvature`] and leaves it in the results for the terms after it.
pub struct CurvatureTerm;

impl PairTerm<Surface> for CurvatureTerm {
    const NEEDS: Needs = Needs::NONE;
    /// The numerator and the denominator of Eq. 29.
    type Sums = (Scalar, Scalar);
    type Out = &'static mut Curvature;

    #[inline(always)]
    fn add(&self, (num, den): &mut Self::Sums, pair: &SurfacePair) {
        let w = pair.on_surface * pair.vol_j * pair.f_ij;
        *num += w * (pair.n_i - pair.n_j).dot(pair.r_ij);
        // |r_ij| dW/dr = F_ij r^2.
        *den += w * pair.r2;
    }

    #[inline(always)]
    fn write(
        &self,
        _: &SurfaceInput,
        _: usize,
        (num, den): &Self::Sums,
        out: &mut Curvature,
        results: &mut SurfaceResults,
    ) {
        let den = den.total();
        out.0 = if den != 0.0 { -CURVATURE_SCALE * num.total() / den } else { 0.0 };
        results.curvature = out.0;
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("curvature");
    }
}
