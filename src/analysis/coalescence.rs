//! Hopper's exact coalescence of two equal viscous cylinders in plane Stokes flow
//! (docs/theory.md section 3), and the neck half-width that a run's particles give.
//!
//! Two cylinders of radius a touch at t = 0 and merge into one of radius sqrt(2) a. The free
//! surface is the image of the unit circle under z = sqrt(2) a (1 - nu^2) zeta /
//! [sqrt(1 + nu^2) (1 - nu zeta^2)], with nu falling from 1 (touching) to 0 (round) as
//!
//!     tau(nu) = pi / (2 sqrt 2) int_{nu^2}^1 dm / (m sqrt(1 + m) K(m))        (T29)
//!
//! (tau = sigma t / (mu a), K the complete elliptic integral of the parameter m), and the neck
//! half-width on the line across the line of centres is r_n = sqrt(2) a (1 - nu) / sqrt(1 + nu^2)
//! (T30).

use glam::DVec2;
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2};

/// Simpson intervals of T29 (see `tau_of_nu`); 4096 keep r_n within 1e-8 a of the exact for
/// 0.05 <= tau <= 10 (the module's test).
const INTERVALS: usize = 4096;

/// K(m) = pi / (2 AGM(1, sqrt(1 - m))), infinite at m = 1.
fn elliptic_k(m: f64) -> f64 {
    let (mut a, mut b) = (1.0, (1.0 - m).max(0.0).sqrt());
    if b == 0.0 {
        return f64::INFINITY;
    }
    while (a - b).abs() > 1e-15 * a {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    FRAC_PI_2 / a
}

/// T29: the dimensionless time at which the shape parameter is nu, for 0 < nu <= 1.
fn tau_of_nu(nu: f64) -> f64 {
    // m = e^s takes out the 1/m, and s = s0 (1 - u)^2, s0 = 2 ln nu, the infinite slope at
    // m = 1, where the integrand falls to zero as 1 / ln(16 / (1 - m)): a smooth integrand on [0, 1].
    let s0 = 2.0 * nu.ln();
    let f = |u: f64| {
        let m = (s0 * (1.0 - u) * (1.0 - u)).exp();
        -2.0 * s0 * (1.0 - u) / ((1.0 + m).sqrt() * elliptic_k(m))
    };
    let step = 1.0 / INTERVALS as f64;
    let inner: f64 = (1..INTERVALS).map(|k| if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * step)).sum();
    PI / (2.0 * SQRT_2) * step / 3.0 * (f(0.0) + inner + f(1.0))
}

/// The shape parameter nu at the dimensionless time tau = sigma t / (mu a) > 0, by bisection
/// of T29 (tau falls as nu rises).
fn nu_of_tau(tau: f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if tau_of_nu(mid) > tau { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// T30: Hopper's neck half-width over a at tau = sigma t / (mu a); 0 at tau <= 0.
pub fn hopper_neck(tau: f64) -> f64 {
    if tau <= 0.0 {
        return 0.0;
    }
    let nu = nu_of_tau(tau);
    SQRT_2 * (1.0 - nu) / (1.0 + nu * nu).sqrt()
}

/// The neck half-width of particles merging along the x axis, on the line x = x_c through
/// their centroid: on each side of the axis, the outermost particle within Δs left of the line
/// and the one within Δs right of it, joined by a straight line read at x_c (a band of width
/// Δs alone may hold no particle of the outermost row); half the distance between the two
/// sides' readings, plus the half row outside them (a particle stands for a cell of side Δs,
/// as the particles' area N Δs² does). 0 when no particle is within Δs of the line.
pub fn neck_half_width(x: &[DVec2], spacing: f64) -> f64 {
    let centre = x.iter().sum::<DVec2>() / x.len() as f64;
    // The outermost of the particles with offset (dx, dy) from the centre that `keep` admits.
    let outermost = |keep: &dyn Fn(DVec2) -> bool| {
        x.iter().map(|p| *p - centre).filter(|d| keep(*d)).max_by(|a, b| a.y.abs().total_cmp(&b.y.abs()))
    };
    let side = |sign: f64| {
        let near = |d: DVec2| d.y * sign > 0.0 && d.x.abs() <= spacing;
        let left = outermost(&|d| near(d) && d.x < 0.0);
        let right = outermost(&|d| near(d) && d.x >= 0.0);
        match (left, right) {
            (Some(l), Some(r)) if r.x > l.x => (l.y + (r.y - l.y) * (-l.x) / (r.x - l.x)).abs(),
            (Some(p), _) | (_, Some(p)) => p.y.abs(),
            (None, None) => f64::NAN,
        }
    };
    let width = 0.5 * (side(1.0) + side(-1.0)) + 0.5 * spacing;
    if width.is_nan() { 0.0 } else { width }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// r_n / a from an adaptive quadrature of T29 and its inversion to 1e-13 (scipy, checked
    /// there against a direct plane-Stokes solve) at tau = 0.05, 0.2, 0.5, 1, 2, 10: 1e-8, the
    /// Simpson sum's error and more.
    #[test]
    fn the_neck_follows_hoppers_exact_solution() {
        let exact = [
            (0.05, 0.08574386807062441),
            (0.2, 0.2659368377409588),
            (0.5, 0.5288681609123274),
            (1.0, 0.8257766825917284),
            (2.0, 1.1439892843349582),
            (10.0, 1.4133426617761387),
        ];
        for (tau, r) in exact {
            assert!((hopper_neck(tau) - r).abs() < 1e-8, "tau {tau}: {} against {r}", hopper_neck(tau));
        }
        assert_eq!(hopper_neck(0.0), 0.0);
    }

    /// K(0) = pi/2 and K(1/2) = Gamma(1/4)^2 / (4 sqrt(pi)) = 1.854074677301372.
    #[test]
    fn the_elliptic_integral_is_exact_where_known() {
        assert!((elliptic_k(0.0) - FRAC_PI_2).abs() < 1e-15);
        assert!((elliptic_k(0.5) - 1.854074677301372).abs() < 1e-14);
        assert_eq!(elliptic_k(1.0), f64::INFINITY);
    }

    /// A column three particles high at the centroid gives 1.5 spacings; a neck of two columns
    /// Δs/2 either side of the line, whose outermost particles are at +-(1, 2) and +-(2, 3)
    /// spacings, reads 2.5 at the line plus the half row; and a neck with no particle within Δs
    /// of the line is none.
    #[test]
    fn the_measured_neck_is_the_outermost_rows_read_at_the_line_plus_the_half_row() {
        let d = 1.0e-4;
        let mut x: Vec<DVec2> = (-1..=1).map(|k| DVec2::new(0.0, k as f64 * d)).collect();
        x.extend([DVec2::new(-5.0 * d, 4.0 * d), DVec2::new(5.0 * d, -4.0 * d)]);
        assert!((neck_half_width(&x, d) - 1.5 * d).abs() < 1e-15);
        let at = |x: f64, y: f64| DVec2::new(x * d, y * d);
        let necked =
            [at(-0.5, 2.0), at(0.5, 3.0), at(-0.5, -2.0), at(0.5, -3.0), at(-0.5, 0.0), at(0.5, 0.0)];
        assert!((neck_half_width(&necked, d) - 3.0 * d).abs() < 1e-15, "{}", neck_half_width(&necked, d));
        let apart = [at(-3.0, 1.0), at(3.0, 1.0), at(-3.0, -1.0), at(3.0, -1.0)];
        assert_eq!(neck_half_width(&apart, d), 0.0);
    }
}
