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

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    /// Midpoint-rule integral over the support disc of f(x, y), on a grid of n x n cells.
    fn integrate(k: &Wendland2D, n: usize, f: impl Fn(DVec2) -> f64) -> f64 {
        let l = k.support();
        let d = 2.0 * l / n as f64;
        let mut sum = 0.0;
        for a in 0..n {
            for b in 0..n {
                let p = DVec2::new(-l + (a as f64 + 0.5) * d, -l + (b as f64 + 0.5) * d);
                sum += f(p) * d * d;
            }
        }
        sum
    }

    #[test]
    fn integrates_to_one() {
        let k = Wendland2D::new(1.3e-4);
        let total = integrate(&k, 800, |p| k.w(p.length()));
        // Midpoint rule on 800^2 cells of a C2 function: error well below 1e-5.
        assert!((total - 1.0).abs() < 1e-5, "integral {total}");
    }

    #[test]
    fn zero_first_moment_and_second_moment_matches_closed_form() {
        let h = 1.0e-4;
        let k = Wendland2D::new(h);
        let mx = integrate(&k, 600, |p| p.x * k.w(p.length()));
        let my = integrate(&k, 600, |p| p.y * k.w(p.length()));
        // Odd integrand on a symmetric grid: zero to round-off relative to h.
        assert!(mx.abs() < 1e-12 * h && my.abs() < 1e-12 * h, "first moment {mx} {my}");
        // Closed form: int r^2 W dA = 2 pi (3h)^4 7/(pi (3h)^2) int_0^1 s^3 (1-s)^4 (1+4s) ds
        // = 126 h^2 * 5/504 = 1.25 h^2. Midpoint rule: relative error well below 1e-4.
        let m2 = integrate(&k, 600, |p| p.length_squared() * k.w(p.length()));
        assert!((m2 / (1.25 * h * h) - 1.0).abs() < 1e-4, "second moment {m2}");
    }

    #[test]
    fn gradient_points_from_i_to_j_and_matches_finite_difference() {
        let k = Wendland2D::new(1.0e-4);
        for &r in &[1.0e-6, 0.5e-4, 1.0e-4, 2.0e-4, 2.9e-4] {
            let d = 1e-9;
            let fd = (k.w(r + d) - k.w(r - d)) / (2.0 * d);
            // Central difference of a smooth polynomial: relative error ~ (d/h)^2.
            assert!((k.dw_dr(r) - fd).abs() <= 1e-6 * fd.abs().max(1.0), "r {r}: {} vs {fd}", k.dw_dr(r));
            assert!(k.dw_dr(r) < 0.0);
            let r_ij = DVec2::new(r, 0.0);
            assert!((k.dw_dr_over_r(r) * r_ij).x < 0.0, "grad_i W_ij must point from i towards j");
            assert!((k.dw_dr_over_r(r) - k.dw_dr(r) / r).abs() <= 1e-12 * k.dw_dr_over_r(r).abs());
        }
    }

    #[test]
    fn compact_support() {
        let k = Wendland2D::new(1.0e-4);
        assert_eq!(k.w(k.support()), 0.0);
        assert_eq!(k.w(5.0e-4), 0.0);
        assert_eq!(k.dw_dr(k.support()), 0.0);
        assert!(k.w(0.9999 * k.support()) > 0.0);
    }
}
