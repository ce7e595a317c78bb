//! The Wendland C2 kernel in 2D with support radius 3h (Eq. 13), as pure functions.
//!
//! With s = r/(3h): W = 7/(9 pi h^2) (1-s)^4 (1+4s), dW/dr = -(140/(27 pi h^3)) s (1-s)^3.

use std::f64::consts::PI;

/// Wendland C2 kernel of smoothing length `h`; support radius `3h` (Eq. 13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wendland2D {
    h: f64,
    support: f64,
    /// 1/(3h): a multiply in place of a divide in every pair.
    inv_support: f64,
    w_norm: f64,
    dw_norm: f64,
}

impl Wendland2D {
    pub fn new(h: f64) -> Self {
        Self {
            h,
            support: 3.0 * h,
            inv_support: 1.0 / (3.0 * h),
            w_norm: 7.0 / (9.0 * PI * h * h),
            dw_norm: -140.0 / (27.0 * PI * h * h * h),
        }
    }

    /// Smoothing length h (m).
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Support radius 3h (m): W and its gradient vanish at and beyond it.
    pub fn support(&self) -> f64 {
        self.support
    }

    /// W(r) (1/m^2), Eq. 13.
    #[inline]
    pub fn w(&self, r: f64) -> f64 {
        let s = r * self.inv_support;
        // Branch-free (zero from t = 0 beyond the support), so a loop over pairs can vectorise.
        let t = (1.0 - s).max(0.0);
        self.w_norm * t * t * t * t * (1.0 + 4.0 * s)
    }

    /// dW/dr (1/m^3), never positive.
    #[inline]
    pub fn dw_dr(&self, r: f64) -> f64 {
        let s = r * self.inv_support;
        if s >= 1.0 {
            return 0.0;
        }
        let t = 1.0 - s;
        self.dw_norm * s * t * t * t
    }

    /// (W(0), 1/(3h)) with W(r) = W(0) max(1 - s, 0)^4 (1 + 4s), s = r/(3h).
    pub fn w_constants(&self) -> (f64, f64) {
        (self.w_norm, self.inv_support)
    }

    /// (c, 1/(3h)) with F(r) = c max(1 - r/(3h), 0)^3.
    pub fn factor_constants(&self) -> (f64, f64) {
        (self.dw_norm * self.inv_support, self.inv_support)
    }

    /// F(r) = (1/r) dW/dr, finite as r -> 0: grad_i W_ij = F r_ij for r_ij = x_i - x_j, and
    /// the Morris viscosity weight (Eq. 15).
    #[inline]
    pub fn dw_dr_over_r(&self, r: f64) -> f64 {
        // Branch-free (zero from t = 0 beyond the support), so a loop over pairs can vectorise.
        let t = (1.0 - r * self.inv_support).max(0.0);
        self.dw_norm * self.inv_support * t * t * t
    }
}
