//! The Wendland C2 kernel (Eq. 13) against its closed-form moments: unit integral, zero first
//! moment, second moment 1.25 h^2, and a gradient that is the derivative of W.

use droplet_systems::kernel::*;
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
