//! Property tests of the Wendland C2 kernel (Eq. 13) for random smoothing lengths and
//! distances: unit integral, symmetry, positivity, monotone decay, compact support, and a
//! gradient that is the derivative of W.

use droplet_systems::kernel::Wendland2D;
use glam::DVec2;
use proptest::prelude::*;
use std::f64::consts::PI;

/// Smoothing lengths from a micrometre to a metre, uniform in the exponent.
fn smoothing_length() -> impl Strategy<Value = f64> {
    (-6.0f64..0.0).prop_map(|e| 10f64.powf(e))
}

/// Integral of W over the plane by Simpson's rule in r on [0, 3h] (2 pi r W(r) dr).
fn radial_integral(k: &Wendland2D, intervals: usize) -> f64 {
    let l = k.support();
    let d = l / intervals as f64;
    let f = |r: f64| 2.0 * PI * r * k.w(r);
    let mut sum = f(0.0) + f(l);
    for i in 1..intervals {
        sum += f(i as f64 * d) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * d / 3.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn integrates_to_one_for_any_h(h in smoothing_length()) {
        let total = radial_integral(&Wendland2D::new(h), 2000);
        // Simpson on a degree-6 polynomial in r: error ~ (1/2000)^4, far below 1e-10.
        prop_assert!((total - 1.0).abs() < 1e-10, "h {h}: integral {total}");
    }

    #[test]
    fn positive_inside_zero_outside_and_decreasing(h in smoothing_length(), a in 0.0f64..1.0, b in 0.0f64..1.0) {
        let k = Wendland2D::new(h);
        let (near, far) = (a.min(b) * k.support(), a.max(b) * k.support());
        prop_assert!(k.w(near) > 0.0 && k.w(far) > 0.0, "h {h}: W({near}) or W({far}) not positive");
        // Non-increasing, to round-off of the polynomial.
        prop_assert!(k.w(near) >= k.w(far) - 1e-12 * k.w(0.0), "h {h}: W grows from {near} to {far}");
        prop_assert!(k.dw_dr(near) <= 0.0 && k.dw_dr_over_r(near) <= 0.0);
        // At and beyond the support, exactly zero.
        let outside = k.support() * (1.0 + a * 10.0);
        prop_assert_eq!(k.w(outside), 0.0);
        prop_assert_eq!(k.dw_dr(outside), 0.0);
        prop_assert_eq!(k.dw_dr_over_r(outside), 0.0);
    }

    #[test]
    fn symmetric_in_i_and_j_with_an_antisymmetric_gradient(
        h in smoothing_length(),
        xi in prop::array::uniform2(-1.0f64..1.0),
        dir in 0.0f64..std::f64::consts::TAU,
        s in 0.0f64..1.2,
    ) {
        let k = Wendland2D::new(h);
        let x_i = DVec2::from(xi) * 10.0 * h;
        let x_j = x_i + s * k.support() * DVec2::from_angle(dir);
        let (r_ij, r_ji) = (x_i - x_j, x_j - x_i);
        prop_assert_eq!(k.w(r_ij.length()), k.w(r_ji.length()));
        let grad_w_ij = k.dw_dr_over_r(r_ij.length()) * r_ij;
        let grad_w_ji = k.dw_dr_over_r(r_ji.length()) * r_ji;
        prop_assert_eq!(grad_w_ij, -grad_w_ji);
    }

    #[test]
    fn gradient_is_the_derivative_of_w(h in smoothing_length(), s in 0.01f64..0.99) {
        let k = Wendland2D::new(h);
        let r = s * k.support();
        let d = 1e-6 * h;
        let fd = (k.w(r + d) - k.w(r - d)) / (2.0 * d);
        let scale = k.dw_dr(0.3 * k.support()).abs();
        // Central difference of a smooth polynomial, step 1e-6 h: error far below 1e-6 of the slope scale.
        prop_assert!((k.dw_dr(r) - fd).abs() <= 1e-6 * scale, "h {h} r {r}: {} vs {fd}", k.dw_dr(r));
        prop_assert!((k.dw_dr_over_r(r) * r - k.dw_dr(r)).abs() <= 1e-12 * scale);
    }

    #[test]
    fn scales_as_one_over_h_squared(h in smoothing_length(), s in 0.0f64..1.0) {
        let (k, unit) = (Wendland2D::new(h), Wendland2D::new(1.0));
        let (w, w1) = (k.w(s * k.support()) * h * h, unit.w(s * unit.support()));
        prop_assert!((w - w1).abs() <= 1e-12 * unit.w(0.0), "h {h}: {w} vs {w1}");
    }
}
