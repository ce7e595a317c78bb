//! Curvature of the free surface (Eq. 29), from the flags and normals that group 1 found
//! (Eqs. 27, 28): kappa_i = -epsilon d [sum_j V_j (n_i - n_j) . grad_i W_ij] /
//! [sum_j V_j |r_ij| dW/dr], both sums over surface neighbours j only (SPEC.md section 2);
//! zero off the surface or with no surface neighbour.

use super::surface::{Surface, SurfaceInput, SurfaceLanes, SurfaceResults};
use super::{Needs, PairTerm, Scalar};
use crate::components::Curvature;
use crate::lanes::{LANES, total};

/// epsilon * d of Eq. 29 (epsilon = 0.5, d = 2): the reading of SPEC.md section 2, under which
/// points on a circle with radial normals give kappa = 1/R exactly.
const CURVATURE_SCALE: f64 = 0.5 * 2.0;

/// Eq. 29: stores [`Curvature`] and leaves it in the results for the terms after it.
pub struct CurvatureTerm;

impl PairTerm<Surface> for CurvatureTerm {
    const NEEDS: Needs = Needs::NONE;
    /// The numerator and the denominator of Eq. 29.
    type Sums = (Scalar, Scalar);
    type Out = &'static mut Curvature;

    fn start(&self, _: &SurfaceInput, _: usize) -> Self::Sums {
        ([0.0; LANES], [0.0; LANES])
    }

    #[inline(always)]
    fn add(&self, (num, den): &mut Self::Sums, inp: &SurfaceInput, i: usize, l: &SurfaceLanes) {
        let n_i = inp.normal[i].0;
        let [rx, ry] = &l.r_ij;
        for k in 0..LANES {
            let w = l.on_surface[k] * l.vol_j[k] * l.f_ij[k];
            // |r_ij| dW/dr = F_ij r^2.
            num[k] += w * ((n_i.x - l.n_j[0][k]) * rx[k] + (n_i.y - l.n_j[1][k]) * ry[k]);
            den[k] += w * l.r2[k];
        }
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
        let den = total(den);
        out.0 = if den != 0.0 { -CURVATURE_SCALE * total(num) / den } else { 0.0 };
        results.curvature = out.0;
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("curvature");
    }
}
