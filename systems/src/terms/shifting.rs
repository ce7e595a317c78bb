//! Particle shifting after delta-plus-SPH (Sun et al. 2017, CMAME 315:25, Eq. 22): each step
//! moves particle i by
//! delta r_i = -C CFL Ma (2h)^2 [K <grad rho>_i / rho0 + R sum_j (W_ij / W(Δs))^n grad_i W_ij V_j]
//! with R = 0.2, n = 4 and CFL Ma = U_max dt / h; the tensile term R keeps pairs from closing in.
//! Sun et al.'s first part is grad c_i = sum_j grad_i W_ij V_j, which moves particles towards a
//! uniform kernel sum; here it is the density gradient <grad rho>_i = sum_j V_j (rho_j - rho_i)
//! grad_i W_ij instead, summed as m sum_j grad_i W_ij - rho_i grad c_i since V_j rho_j = m (no
//! gather of rho_j). The density (summed with offsets under Verlet, integrated under the
//! leapfrog) is the kernel sum corrected for the packing and the free surface's missing
//! support, uniform at rest: grad c moved the ring packing's tight centre apart, whose
//! particles carried their offsets with them and failed the inviscid drop (docs/liquids.md);
//! the density gradient moves nothing at rest and particles down a density peak, so a closing
//! pair parts and the mass moves with the particles (density diffusion smooths the peak away
//! and clumps). At the free surface only the component along it is kept: the shift is split
//! along the normal n_i = grad c_i / |grad c_i| (Eq. 28) and its normal part tapered by
//! (div r_i - 1.5)/(2 - 1.5), zero at and outside the surface threshold and whole inside (the
//! taper of DualSPHysics' JSphShifting on div r), so the surface does not move outward.
//! The sums that read positions only, sum_j grad_i W_ij and the tensile part, come from the
//! Density stage ([`PositionLanes`], [`ShiftSums`]), which has the kernel values already, so
//! the tensile part takes V_i for Sun et al.'s V_j (they differ by the density's variation over
//! the support, and the weight (W_ij/W(Δs))^4 keeps the sum to close pairs).

use super::fluid::{Fluid, FluidInput, FluidPair, FluidRates};
use super::{Needs, PairTerm, Scalar, Vector};
use crate::particles::components::{ShiftDirection, ShiftSums};
use glam::DVec2;

/// Sun et al.'s R and n.
const TENSILE_R: f64 = 0.2;
/// K, measured: the inviscid drop (N = 1261) runs 20 periods with K = 20, 30 and 50, and fails
/// at 82.8 ms with 10 and at 73.5 ms with 100 (docs/liquids.md).
const DENSITY_GRADIENT_K: f64 = 30.0;
/// div r below which a particle is isolated and does not shift (a full support gives 2).
const ISOLATED_DIV_R: f64 = 0.5;
/// div r from which the shift is whole (2D).
const BULK_DIV_R: f64 = 2.0;
/// No step moves a particle by more than this fraction of Δs.
pub const MAX_SHIFT: f64 = 0.05;

/// [`ShiftSums`] in lanes without their constant factors, as the Density stage adds its pairs:
/// sum_j t^3 r_ij and sum_j W_ij^4 t^3 r_ij, with F_ij = c t^3 (t = max(1 - r/(3h), 0)).
#[derive(Clone, Copy, Default)]
pub struct PositionLanes {
    grad_w: Vector,
    tensile: Vector,
}

impl PositionLanes {
    /// Adds the pairs r_ij with W_ij and t^3.
    #[inline(always)]
    pub fn add(&mut self, r_ij: &Vector, w: Scalar, t3: Scalar) {
        let g = t3 * *r_ij;
        let w2 = w * w;
        self.tensile += (w2 * w2) * g;
        self.grad_w += g;
    }

    /// The sums with c and 1/W(Δs)^4, for `kernel` at spacing `dx`.
    pub fn total(&self, kernel: crate::kernel::Wendland2D, dx: f64) -> ShiftSums {
        let (c, inv_w_dx) = (kernel.factor_constants().0, 1.0 / kernel.w(dx));
        ShiftSums { grad_w: c * self.grad_w.total(), tensile: c * inv_w_dx.powi(4) * self.tensile.total() }
    }
}

/// With the normal (grad c_i) and div r_i from free_surface before it (Eqs. 27, 28) and the
/// Density stage's [`ShiftSums`], stores (2h)^2 times the bracket, projected, as
/// [`ShiftDirection`]: a term of the fluid pass with no pair work of its own.
pub struct Shifting {
    /// The smoothing length h (m).
    pub h: f64,
    /// The surface threshold on div r (Eq. 27).
    pub surface_threshold: f64,
    /// 1 / rho0 (m^3/kg).
    pub inv_rho0: f64,
    /// Particle mass m (kg per metre of depth).
    pub mass: f64,
}

impl PairTerm<Fluid> for Shifting {
    const NEEDS: Needs = Needs::NONE;
    type Sums = ();
    type Out = &'static mut ShiftDirection;

    fn add(&self, _: &mut (), _: &FluidPair) {}

    #[inline(always)]
    fn write(
        &self,
        input: &FluidInput,
        i: usize,
        _: &(),
        out: &mut ShiftDirection,
        results: &mut FluidRates,
    ) {
        let (div_r, grad_c, h) = (results.div_r, results.grad_c, self.h);
        let sums = input.shift[i];
        let grad_rho = self.mass * sums.grad_w - input.rho[i].0 * grad_c;
        let density = DENSITY_GRADIENT_K * grad_rho * self.inv_rho0;
        let direction = -4.0 * h * h * (density + TENSILE_R * input.vol[i].0 * sums.tensile);
        out.0 = if div_r < ISOLATED_DIV_R {
            DVec2::ZERO
        } else {
            let n = grad_c.normalize_or_zero();
            let normal = direction.dot(n) * n;
            let taper =
                ((div_r - self.surface_threshold) / (BULK_DIV_R - self.surface_threshold)).clamp(0.0, 1.0);
            direction - (1.0 - taper) * normal
        };
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        names.push("shifting");
    }
}
