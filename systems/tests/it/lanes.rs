//! The four-lane arithmetic of the pair loops: its cosine against the library's, its sums in a
//! fixed order, and the kernel in lanes against the scalar kernel.

use droplet_systems::kernel::Wendland2D;
use droplet_systems::pairs::lanes::*;
use droplet_systems::terms::{kernel_lanes, kernel_w_lanes};
use std::f64::consts::PI;

#[test]
fn cos_matches_the_library_over_zero_to_two_pi() {
    let n = 200_000;
    let x: Vec<f64> = (0..n)
        .map(|k| 2.0 * PI * k as f64 / n as f64)
        .chain([0.25 * PI, 0.5 * PI, 0.75 * PI, PI, 1.5 * PI, 2.0 * PI])
        .collect();
    let worst = x
        .chunks_exact(LANES)
        .flat_map(|x| {
            let c = cos(Scalar::from_array(x.try_into().unwrap()));
            (0..LANES).map(move |k| (c.lane(k) - x[k].cos()).abs())
        })
        .fold(0.0, f64::max);
    // Both within about an ulp of cos x (at most 1): their difference within two ulps of 1.
    assert!(worst <= 2.0 * f64::EPSILON, "largest difference {worst:e}");
}

#[test]
fn lanes_add_in_a_fixed_order() {
    assert_eq!(Scalar::from_array([1.0, 1e-16, -1.0, 1e-16]).total(), (1.0 + 1e-16) + (-1.0 + 1e-16));
}

/// The lanes give the scalar kernel lane by lane, beyond the support too.
#[test]
fn the_kernel_in_lanes_is_the_scalar_kernel() {
    let kernel = Wendland2D::new(1e-4);
    let (x, y) = ([0.0, 1e-4, -2.2e-4, 3.5e-4], [0.0, 0.5e-4, 0.3e-4, 0.0]);
    let w = kernel_w_lanes(&Vector::from_arrays(x, y), kernel);
    let (_, _, f) = kernel_lanes(&Vector::from_arrays(x, y), kernel);
    for k in 0..LANES {
        let r = x[k].hypot(y[k]);
        // Round-off of a few operations.
        assert!((w.lane(k) - kernel.w(r)).abs() <= 1e-12 * kernel.w(0.0), "lane {k}");
        assert!(
            (f.lane(k) - kernel.dw_dr_over_r(r)).abs() <= 1e-12 * kernel.dw_dr_over_r(0.0).abs(),
            "lane {k}"
        );
    }
}
