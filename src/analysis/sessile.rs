//! The exact shape of a 2D (planar) sessile drop on a flat wall (docs/theory.md section 3, "2D
//! sessile drop"): what the validations of a contact-angle model compare a settled drop with.
//!
//! A liquid ridge of cross-section A (m^2 per metre) rests on the wall y = 0 (liquid in y > 0)
//! at the static contact angle theta (inside the liquid), under gravity g >= 0 along -y, with
//! pressure 0 outside. Along the right half of the surface, with the arc length s and tangent
//! angle phi from the apex (0, h) (phi = 0) to the contact line (w, 0) (phi = theta), the depth
//! z = h - y and q = rho g / sigma = 1/l_c^2, Young-Laplace sigma kappa = p0 - rho g y is
//!
//!     dx/ds = cos(phi),  dz/ds = sin(phi),  dphi/ds = kappa = b + q z,  sigma b = p0 - rho g h  (S1)
//!
//! (b the apex curvature, p0 the pressure at the wall). d(-cos phi) = (b + q z) dz and
//! d(sin phi) = (b + q z) dx integrate exactly (int z dx = w h - A/2, Green) to
//!
//!     1 - cos(phi) = b z + q z^2/2,  so  kappa(phi) = sqrt(b^2 + 4 q sin^2(phi/2))           (S2)
//!     sin(theta) = b w + q (w h - A/2),  i.e.  2 w p0 = rho g A + 2 sigma sin(theta)          (S3)
//!
//! (S3: the wall carries the weight and the two contact lines' vertical pull). With ds =
//! dphi/kappa, x(phi) = int_0^phi cos/kappa = sin(phi)/kappa(phi) + q int_0^phi sin^2/kappa^3
//! (by parts: no cancellation where the profile overhangs) (S4), h = z(theta) = 4
//! sin^2(theta/2)/(b + kappa(theta)) and A = 2 (w h - int_0^theta z cos/kappa dphi) (S5): one root
//! find on b matches the area. g = 0 is the circular cap of radius R = 1/b,
//!
//!     A = R^2 (theta - sin(theta) cos(theta)),  w = R sin(theta),  h = R (1 - cos(theta))    (S6)
//!
//! and as A grows b l_c -> 8 tan(theta/4) e^{2 cos(theta/2) - 2 - w/l_c} (S7, the b = 0
//! meniscus matched to the flat top) and h -> h_inf = 2 l_c sin(theta/2) - b l_c^2 (S8, S2 at
//! the contact line). SI units; angles in radians.

use anyhow::{Result, ensure};
use std::f64::consts::{FRAC_PI_2, LN_2};

/// The exact drop: what a validation compares with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sessile {
    /// h, the apex above the wall (m).
    pub height: f64,
    /// 2 w, the wetted base (m).
    pub base_width: f64,
    /// The widest chord (m): 2 x(pi/2) where theta > pi/2 and the profile overhangs, else the base.
    pub max_width: f64,
    /// b (1/m); a puddle's b l_c ~ e^{-w/l_c} (S7) underflows to 0 beyond w ~ 700 l_c.
    pub apex_curvature: f64,
    /// p0 = sigma b + rho g h, the liquid's pressure at the wall (Pa).
    pub base_pressure: f64,
    /// 2 w p0 (N/m): the wall's normal push on the liquid, rho g A + 2 sigma sin(theta) (S3).
    pub wall_force: f64,
}

/// The g = 0 drop (S6): a circular cap, the limit every sessile drop approaches as Bo -> 0.
pub fn cap(area: f64, theta: f64, sigma: f64) -> Result<Sessile> {
    check_drop(area, theta)?;
    ensure!(sigma.is_finite() && sigma > 0.0, "surface tension {sigma} N/m: needs a finite sigma > 0");
    // theta - sin cos = (2 theta - sin 2 theta)/2, without the cancellation of small angles.
    let radius = (2.0 * area / x_minus_sin(2.0 * theta)).sqrt();
    let half_base = radius * theta.sin();
    let base_pressure = sigma / radius;
    Ok(Sessile {
        height: 2.0 * radius * (0.5 * theta).sin().powi(2),
        base_width: 2.0 * half_base,
        max_width: 2.0 * if theta > FRAC_PI_2 { radius } else { half_base },
        apex_curvature: 1.0 / radius,
        base_pressure,
        wall_force: 2.0 * half_base * base_pressure,
    })
}

/// The drop of area A and contact angle theta under gravity g >= 0 (S1-S5), exact to about
/// 1e-12 relative from Bo = rho g A/(pi sigma) = 0 (the cap) to puddles at Bo 1e4 and beyond.
pub fn sessile(area: f64, theta: f64, density: f64, sigma: f64, gravity: f64) -> Result<Sessile> {
    let drop = cap(area, theta, sigma)?;
    ensure!(density.is_finite() && density > 0.0, "density {density} kg/m^3: needs a finite rho > 0");
    ensure!(gravity.is_finite() && gravity >= 0.0, "gravity {gravity} m/s^2: needs a finite g >= 0");
    let q = density * gravity / sigma;
    // Below this Bond number gravity changes the shape by less than rounding (by ~Bo/sin theta),
    // and the capillary length's powers would leave the floats' range.
    if q * area < 1e-200 {
        return Ok(drop);
    }
    let capillary_length = q.sqrt().recip();
    let target = area * q;
    // The cap's curvature starts the bracket: gravity steepens kappa below the apex (S1), so the
    // same area needs a smaller b.
    let start = (drop.apex_curvature * capillary_length).ln();
    let log_b = solve_log_b(|log_b| (Reduced::new(log_b, theta).area / target).ln(), start)?;
    let reduced = Reduced::new(log_b, theta);
    let (b, h) = (log_b.exp() / capillary_length, reduced.height * capillary_length);
    let half_base = reduced.half_width * capillary_length;
    let base_pressure = sigma * b + density * gravity * h;
    Ok(Sessile {
        height: h,
        base_width: 2.0 * half_base,
        max_width: 2.0 * reduced.max_half_width * capillary_length,
        apex_curvature: b,
        base_pressure,
        wall_force: 2.0 * half_base * base_pressure,
    })
}

/// S8 with b = 0: the height 2 l_c sin(theta/2) that a widening puddle approaches from below.
pub fn puddle_height(theta: f64, capillary_length: f64) -> f64 {
    2.0 * capillary_length * (0.5 * theta).sin()
}

/// Area and angle of a drop that exists: a positive area and 0 < theta < pi.
fn check_drop(area: f64, theta: f64) -> Result<()> {
    ensure!(area.is_finite() && area > 0.0, "area {area} m^2: needs a finite A > 0");
    ensure!(theta > 0.0 && theta < std::f64::consts::PI, "contact angle {theta} rad: needs 0 < theta < pi");
    Ok(())
}

/// x - sin(x) for x >= 0, by its series below 1 where the difference cancels.
fn x_minus_sin(x: f64) -> f64 {
    if x >= 1.0 {
        return x - x.sin();
    }
    // x^3/3! - x^5/5! + ...: the terms fall by x^2/20 or faster, 1e-17 within 12 terms.
    let (mut term, mut sum) = (x * x * x / 6.0, 0.0);
    for k in 2..14 {
        sum += term;
        term *= -x * x / f64::from((2 * k) * (2 * k + 1));
    }
    sum
}

/// A drop in units of l_c, for the apex curvature B = b l_c = e^{log_b}: log_b keeps a puddle
/// whose B underflows (B ~ e^{-w/l_c}, S7) exact.
struct Reduced {
    height: f64,
    half_width: f64,
    /// x(pi/2) where the profile overhangs, else the half base.
    max_half_width: f64,
    area: f64,
}

impl Reduced {
    /// S4 and S5 by quadrature. Up to phi_c = min(theta, pi/2), 2 sin(phi/2) = B sinh(u) makes
    /// kappa = B cosh u (S2), the S4 integrand q sin^2/kappa^3 dphi = cos(phi/2) tanh^2(u) du, dx
    /// = cos(phi)/cos(phi/2) du and z = B (cosh u - 1): smooth through a flat top, whose length
    /// is u's. A long top's edge half is integrated in v = u_c - u, so that no node there carries
    /// the rounding of u ~ w/l_c. Beyond phi_c (theta > pi/2) kappa >= sqrt(2): phi is smooth.
    fn new(log_b: f64, theta: f64) -> Reduced {
        let b = log_b.exp();
        let kappa = |phi: f64| b.hypot(2.0 * (0.5 * phi).sin());
        let phi_c = theta.min(FRAC_PI_2);
        let (s_c, k_c) = ((0.5 * phi_c).sin(), kappa(phi_c));
        let u_c = asinh_exp((2.0 * s_c).ln() - log_b);
        // sin(phi/2), z and tanh(u) give [S4's integrand, z dx/du].
        let integrands = |s: f64, z: f64, tanh: f64| {
            let c = (1.0 - s * s).sqrt();
            [c * tanh * tanh, z * (1.0 - 2.0 * s * s) / c]
        };
        let from_apex = |u: f64| {
            let z = 2.0 * (log_b + 2.0 * ln_sinh(0.5 * u)).exp();
            integrands(0.5 * (log_b + ln_sinh(u)).exp(), z, u.tanh())
        };
        let mut sums = if u_c <= LONG_TOP {
            integrate(&from_apex, &[0.0, u_c], [0.0; 2])
        } else {
            // sinh, cosh of u_c - v by the addition theorems, with B sinh u_c = 2 s_c and B cosh
            // u_c = k_c: s = (E e^-v - D e^v)/2, z = E e^-v + D e^v - B, E, D = k_c/2 +- s_c, and
            // D = B^2/(4 E) without the cancellation.
            let ln_e = (0.5 * k_c + s_c).ln();
            let ln_d = 2.0 * (log_b - LN_2) - ln_e;
            let from_edge = |v: f64| {
                let (near, far) = ((ln_e - v).exp(), (ln_d + v).exp());
                integrands(0.5 * (near - far), near + far - b, (u_c - v).tanh())
            };
            // The apex half's z is e^{-u_c/2} of the edge half's: it needs only the sum's accuracy.
            let half = doubling(0.5 * u_c);
            let edge = integrate(&from_edge, &half, [0.0; 2]);
            add(edge, integrate(&from_apex, &half, edge))
        };
        let max_half_width = phi_c.sin() / k_c + sums[0];
        if theta > phi_c {
            let steep = |phi: f64| {
                let (k, s) = (kappa(phi), (0.5 * phi).sin());
                [phi.sin().powi(2) / k.powi(3), 4.0 * s * s / (b + k) * phi.cos() / k]
            };
            sums = add(sums, integrate(&steep, &[phi_c, theta], sums));
        }
        let half_width = theta.sin() / kappa(theta) + sums[0];
        let height = 4.0 * (0.5 * theta).sin().powi(2) / (b + kappa(theta));
        Reduced { height, half_width, max_half_width, area: 2.0 * (half_width * height - sums[1]) }
    }
}

/// The u_c above which a flat top's edge half is integrated from the edge: there z(u_c/2) > 2.7
/// B, so the edge form's - B costs under a digit, and below it the apex form's exponents are small.
const LONG_TOP: f64 = 4.0;

/// Breaks of [0, len] at 1, 2, 4, ...: every piece is no longer than its distance from 0, where
/// the integrand changes (the apex's u ~ 1, the edge's phi ~ 1), so that a rule sampling it
/// cannot miss the edge of a flat top thousands of l_c long.
fn doubling(len: f64) -> Vec<f64> {
    let mut breaks = vec![0.0];
    let mut d = 1.0;
    while d < len {
        breaks.push(d);
        d *= 2.0;
    }
    breaks.push(len);
    breaks
}

/// ln(sinh u) for u >= 0 without overflow: a puddle's u reaches w/l_c.
fn ln_sinh(u: f64) -> f64 {
    if u > 1.0 { u - LN_2 + (-(-2.0 * u).exp()).ln_1p() } else { u.sinh().ln() }
}

/// asinh(e^l) without overflow.
fn asinh_exp(l: f64) -> f64 {
    if l > 20.0 { l + LN_2 + 0.25 * (-2.0 * l).exp() } else { l.exp().asinh() }
}

fn add(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

/// The root of the decreasing `misfit` (ln of the area over the target's) in ln B: expanding
/// steps from `start` to a bracket, then bisection to the last float, which a monotone function
/// cannot fail.
fn solve_log_b(misfit: impl Fn(f64) -> f64, start: f64) -> Result<f64> {
    let (mut lo, mut hi) = (start, start);
    let (mut f_lo, mut f_hi) = (misfit(lo), misfit(hi));
    let mut step = 1.0;
    // 64 doublings reach ln B ~ -1e19, far past any drop of finite floats.
    for _ in 0..64 {
        ensure!(f_lo.is_finite() && f_hi.is_finite(), "the drop's area is not finite near ln(b l_c) = {lo}");
        if f_lo >= 0.0 && f_hi <= 0.0 {
            break;
        }
        if f_lo < 0.0 {
            (hi, f_hi) = (lo, f_lo);
            lo -= step;
            f_lo = misfit(lo);
        } else {
            (lo, f_lo) = (hi, f_hi);
            hi += step;
            f_hi = misfit(hi);
        }
        step *= 2.0;
    }
    ensure!(f_lo >= 0.0 && f_hi <= 0.0, "no apex curvature bracketed the area (ln(b l_c) in [{lo}, {hi}])");
    // Each halving keeps the bracket; the interval of doubles shrinks to adjacent floats in
    // fewer than 1200 halvings (2^65 wide down to 2^-1074).
    for _ in 0..1200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let f = misfit(mid);
        ensure!(f.is_finite(), "the drop's area is not finite at ln(b l_c) = {mid}");
        if f > 0.0 { lo = mid } else { hi = mid }
    }
    Ok(0.5 * (lo + hi))
}

/// Relative accuracy of each integral of `integrate`, in both components.
const QUADRATURE_TOLERANCE: f64 = 1e-14;
/// Pieces at which `integrate` stops halving: a bound on the cost, which smooth integrands
/// never reach (they take tens).
const QUADRATURE_INTERVALS: usize = 2000;

/// Gauss-Kronrod 7-15 nodes on [-1, 1] (the positive half; 0 last), Kronrod and Gauss weights
/// (the Gauss nodes are the odd entries).
const KRONROD_NODES: [f64; 8] = [
    0.9914553711208126,
    0.9491079123427585,
    0.8648644233597691,
    0.7415311855993945,
    0.5860872354676911,
    0.4058451513773972,
    0.20778495500789848,
    0.0,
];
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022935322010529224,
    0.06309209262997856,
    0.10479001032225019,
    0.14065325971552592,
    0.1690047266392679,
    0.19035057806478542,
    0.20443294007529889,
    0.20948214108472782,
];
const GAUSS_WEIGHTS: [f64; 4] =
    [0.1294849661688697, 0.27970539148927664, 0.3818300505051189, 0.4179591836734694];

/// The 15-point Kronrod integral of both components of f over [a, b], and its 7-point Gauss
/// companion's: their difference bounds the error.
fn kronrod(f: &impl Fn(f64) -> [f64; 2], a: f64, b: f64) -> ([f64; 2], [f64; 2]) {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut k, mut g) = ([0.0; 2], [0.0; 2]);
    for (i, (&x, &wk)) in KRONROD_NODES.iter().zip(&KRONROD_WEIGHTS).enumerate() {
        let values = if x == 0.0 { f(mid) } else { add(f(mid - half * x), f(mid + half * x)) };
        let wg = if i % 2 == 1 { GAUSS_WEIGHTS[i / 2] } else { 0.0 };
        k = add(k, values.map(|v| wk * v));
        g = add(g, values.map(|v| wg * v));
    }
    (k.map(|v| v * half), g.map(|v| v * half))
}

/// int f from the first break to the last, to be added to `sum`: the pieces between the breaks,
/// the one with the largest error (a Kronrod-Gauss difference) halved until the errors add up
/// to less than QUADRATURE_TOLERANCE of each component's total or `sum` (or the smallest normal
/// float), or QUADRATURE_INTERVALS pieces. The error is global, not per piece: a piece holding a
/// tiny part of the total (a flat top's z near the apex, whose relative rounding grows with
/// ln(b l_c)) needs no relative accuracy of its own. A NaN returns at once, for the root find
/// to report.
fn integrate(f: &impl Fn(f64) -> [f64; 2], breaks: &[f64], sum: [f64; 2]) -> [f64; 2] {
    let piece = |a: f64, b: f64| {
        let (k, g) = kronrod(f, a, b);
        (a, b, k, [(k[0] - g[0]).abs(), (k[1] - g[1]).abs()])
    };
    let mut parts: Vec<_> = breaks.windows(2).map(|p| piece(p[0], p[1])).collect();
    loop {
        let total = parts.iter().fold([0.0; 2], |sum, p| add(sum, p.2));
        let error = parts.iter().fold([0.0; 2], |sum, p| add(sum, p.3));
        let allowed: [f64; 2] = std::array::from_fn(|c| {
            (QUADRATURE_TOLERANCE * total[c].abs().max(sum[c].abs())).max(f64::MIN_POSITIVE)
        });
        let done = error[0] <= allowed[0] && error[1] <= allowed[1];
        if done || parts.len() >= QUADRATURE_INTERVALS || !(total[0] + total[1]).is_finite() {
            return total;
        }
        let share = |e: [f64; 2]| (e[0] / allowed[0]).max(e[1] / allowed[1]);
        let Some(worst) = (0..parts.len()).max_by(|&i, &j| share(parts[i].3).total_cmp(&share(parts[j].3)))
        else {
            return total;
        };
        let (a, b, _, _) = parts.swap_remove(worst);
        let mid = 0.5 * (a + b);
        parts.extend([piece(a, mid), piece(mid, b)]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const WATER: (f64, f64, f64) = (1000.0, 0.0728, 9.81);

    fn relative(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Water at the area of Bond number Bo = rho g A/(pi sigma), and its capillary length.
    fn water_area(bond: f64) -> (f64, f64) {
        let (rho, sigma, g) = WATER;
        (bond * PI * sigma / (rho * g), (sigma / (rho * g)).sqrt())
    }

    fn degrees(list: &[f64]) -> Vec<f64> {
        list.iter().map(|d| d.to_radians()).collect()
    }

    /// A second method: S1 itself (kappa = b + q z, not S2) integrated by RK4 in t, phi = B
    /// sinh t (uniform steps through a flat top), for a given apex curvature, with the area as
    /// 2 int x dz (not S5), Richardson-extrapolated from N and 2N steps. Returns (h, w, x(pi/2),
    /// A) in units of l_c.
    fn ode_drop(b: f64, theta: f64, steps: usize) -> [f64; 4] {
        let run = |n: usize| {
            let rhs = |t: f64, y: [f64; 3]| {
                let phi = b * t.sinh();
                let ds = b * t.cosh() / (b + y[1]);
                [phi.cos() * ds, phi.sin() * ds, y[0] * phi.sin() * ds]
            };
            let segment = |y0: [f64; 3], t0: f64, t1: f64| {
                let (mut y, dt) = (y0, (t1 - t0) / n as f64);
                let at =
                    |y: [f64; 3], k: [f64; 3], c: f64| [y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2]];
                for i in 0..n {
                    let t = t0 + i as f64 * dt;
                    let k1 = rhs(t, y);
                    let k2 = rhs(t + 0.5 * dt, at(y, k1, 0.5 * dt));
                    let k3 = rhs(t + 0.5 * dt, at(y, k2, 0.5 * dt));
                    let k4 = rhs(t + dt, at(y, k3, dt));
                    y = std::array::from_fn(|c| y[c] + dt / 6.0 * (k1[c] + 2.0 * (k2[c] + k3[c]) + k4[c]));
                }
                y
            };
            let t_end = (theta / b).asinh();
            let t_mid = (theta.min(FRAC_PI_2) / b).asinh();
            let y_mid = segment([0.0; 3], 0.0, t_mid);
            let y = if theta > FRAC_PI_2 { segment(y_mid, t_mid, t_end) } else { y_mid };
            [y[1], y[0], y_mid[0], 2.0 * y[2]]
        };
        let (coarse, fine) = (run(steps), run(2 * steps));
        std::array::from_fn(|i| fine[i] + (fine[i] - coarse[i]) / 15.0)
    }

    #[test]
    fn kronrod_rule_integrates_polynomials_exactly() {
        // Tolerance 1e-15: the 15-point rule is exact to degree 22, the 7-point to 13; only
        // rounding remains, and a mistyped digit of the table shows far above it.
        for degree in 0..=22 {
            let exact = if degree % 2 == 0 { 2.0 / f64::from(degree + 1) } else { 0.0 };
            let (k, g) = kronrod(&|x: f64| [x.powi(degree); 2], -1.0, 1.0);
            assert!((k[0] - exact).abs() < 1e-15, "Kronrod, degree {degree}: {} vs {exact}", k[0]);
            if degree <= 13 {
                assert!((g[1] - exact).abs() < 1e-15, "Gauss, degree {degree}: {} vs {exact}", g[1]);
            }
        }
    }

    #[test]
    fn cap_of_a_half_disc() {
        // Tolerance 1e-15: theta = pi/2 is a half disc, A = pi R^2/2, h = w = R; rounding only.
        let tolerance = 1e-15;
        let drop = cap(PI / 2.0, FRAC_PI_2, 0.0728).unwrap();
        assert!(relative(drop.height, 1.0) < tolerance && relative(drop.base_width, 2.0) < tolerance);
        assert!(
            relative(drop.max_width, 2.0) < tolerance && relative(drop.base_pressure, 0.0728) < tolerance
        );
    }

    #[test]
    fn gentle_gravity_gives_the_cap() {
        // Tolerance 1e-6 at Bo = 1e-7: gravity's first-order change is c Bo with |c| < 3 (the
        // largest, p0 at 30 deg, c = 2.8); the change must also scale as Bo (ratio 10 +- 0.01).
        let tolerance = 1e-6;
        let (rho, sigma, g) = WATER;
        for theta in degrees(&[30.0, 60.0, 90.0, 120.0, 150.0]) {
            let (area, _) = water_area(1e-7);
            let exact = cap(area, theta, sigma).unwrap();
            let drop = sessile(area, theta, rho, sigma, g).unwrap();
            let pairs = [
                (drop.height, exact.height),
                (drop.base_width, exact.base_width),
                (drop.max_width, exact.max_width),
                (drop.apex_curvature, exact.apex_curvature),
                (drop.base_pressure, exact.base_pressure),
            ];
            for (got, want) in pairs {
                assert!(relative(got, want) < tolerance, "theta {theta}: {got} vs cap {want}");
            }
            let stronger = sessile(area, theta, rho, sigma, 10.0 * g).unwrap();
            let ratio = relative(stronger.height, exact.height) / relative(drop.height, exact.height);
            assert!((ratio - 10.0).abs() < 0.01, "theta {theta}: the height's change scales by {ratio}");
        }
    }

    #[test]
    fn wide_puddle_reaches_the_puddle_height() {
        // Tolerance 1e-13 on h at Bo = 1e4: S8's correction b l_c^2 has b l_c ~ e^{-w/l_c}
        // (S7), w > 5000 l_c here, far below rounding. The base must then be S3 with b = 0:
        // w = l_c (A/(2 l_c^2) + sin theta)/(2 sin(theta/2)), to 1e-12 (the quadrature's 1e-14).
        let (rho, sigma, g) = WATER;
        let (area, l_c) = water_area(1e4);
        for theta in degrees(&[30.0, 60.0, 90.0, 120.0, 150.0]) {
            let drop = sessile(area, theta, rho, sigma, g).unwrap();
            let h_inf = puddle_height(theta, l_c);
            assert!(relative(drop.height, h_inf) < 1e-13, "theta {theta}: h {} vs {h_inf}", drop.height);
            let w = l_c * (area / (2.0 * l_c * l_c) + theta.sin()) / (2.0 * (0.5 * theta).sin());
            assert!(
                relative(drop.base_width, 2.0 * w) < 1e-12,
                "theta {theta}: {} vs {}",
                drop.base_width,
                2.0 * w
            );
        }
    }

    #[test]
    fn puddle_apex_curvature_follows_the_matched_meniscus() {
        // Tolerance 1e-9 at Bo = 50 (w = 40 to 150 l_c): S7's relative error is O((b l_c)^2
        // ln(b l_c)) < 1e-30 here, so what remains is the quadrature's error in w/l_c (1e-12 of
        // it) that e^{w/l_c} turns into a relative one.
        let (rho, sigma, g) = WATER;
        let (area, l_c) = water_area(50.0);
        for theta in degrees(&[30.0, 60.0, 90.0, 120.0, 150.0]) {
            let drop = sessile(area, theta, rho, sigma, g).unwrap();
            let reduced = drop.apex_curvature * l_c * (0.5 * drop.base_width / l_c).exp();
            let matched = 8.0 * (0.25 * theta).tan() * (2.0 * (0.5 * theta).cos() - 2.0).exp();
            assert!(relative(reduced, matched) < 1e-9, "theta {theta}: {reduced} vs {matched}");
        }
    }

    #[test]
    fn wall_carries_weight_and_contact_line_pull() {
        // Tolerance 1e-9: S3 holds exactly, and the quadrature gives w and int z dx (S4, S5)
        // independently to about 1e-13, so only their rounding separates the two sides.
        let (rho, sigma, g) = WATER;
        for bond in [0.1, 1.0, 20.0] {
            let (area, _) = water_area(bond);
            for theta in degrees(&[1.0, 30.0, 60.0, 90.0, 120.0, 150.0, 179.0]) {
                let drop = sessile(area, theta, rho, sigma, g).unwrap();
                let load = rho * g * area + 2.0 * sigma * theta.sin();
                assert!(
                    relative(drop.wall_force, load) < 1e-9,
                    "Bo {bond}, theta {theta}: {} vs {load}",
                    drop.wall_force
                );
            }
        }
    }

    #[test]
    fn profile_integrated_from_the_apex_has_the_area() {
        // Tolerance 1e-10: the drop's b, integrated by S1 (RK4 with Richardson, error ~1e-12 at
        // 20000 steps) and measured as 2 int x dz, must enclose A and end at the same h, w, x(pi/2).
        let tolerance = 1e-10;
        let (rho, sigma, g) = WATER;
        for bond in [0.1, 1.0, 20.0] {
            let (area, l_c) = water_area(bond);
            for theta in degrees(&[30.0, 60.0, 90.0, 120.0, 150.0]) {
                let drop = sessile(area, theta, rho, sigma, g).unwrap();
                let [h, w, w_max, a] = ode_drop(drop.apex_curvature * l_c, theta, 20_000);
                let pairs = [
                    (a * l_c * l_c, area),
                    (h * l_c, drop.height),
                    (2.0 * w * l_c, drop.base_width),
                    (2.0 * if theta > FRAC_PI_2 { w_max } else { w } * l_c, drop.max_width),
                ];
                for (ode, got) in pairs {
                    assert!(relative(ode, got) < tolerance, "Bo {bond}, theta {theta}: ODE {ode} vs {got}");
                }
            }
        }
    }

    #[test]
    fn water_drop_of_one_millimetre() {
        // Tolerance 1e-10: independent quadrature (an adaptive ODE shooting on b) gave these for
        // water (rho 1000, sigma 0.0728, g 9.81), A = pi (1 mm)^2, Bo 0.1348, agreeing with this
        // module's S4-S5 and its RK4 integration of S1 to 3e-14. (theta deg, h, w, x(pi/2), b)
        let tolerance = 1e-10;
        let (rho, sigma, g) = WATER;
        let table = [
            (60.0, 1.0873968459684e-3, 2.0216428715255e-3, 2.0216428715255e-3, 386.54887406965),
            (120.0, 1.6058267158087e-3, 1.0339649638826e-3, 1.1652112998543e-3, 825.90351589637),
        ];
        for (angle, h, w, w_max, b) in table {
            let drop = sessile(PI * 1e-6, f64::to_radians(angle), rho, sigma, g).unwrap();
            let pairs = [
                (drop.height, h),
                (drop.base_width, 2.0 * w),
                (drop.max_width, 2.0 * w_max),
                (drop.apex_curvature, b),
            ];
            for (got, want) in pairs {
                assert!(relative(got, want) < tolerance, "theta {angle} deg: {got} vs {want}");
            }
        }
    }

    #[test]
    fn impossible_drops_are_errors() {
        let (rho, sigma, g) = WATER;
        let bad = [
            (0.0, 1.0, rho, sigma, g),
            (-1e-6, 1.0, rho, sigma, g),
            (f64::NAN, 1.0, rho, sigma, g),
            (f64::INFINITY, 1.0, rho, sigma, g),
            (1e-6, 0.0, rho, sigma, g),
            (1e-6, PI, rho, sigma, g),
            (1e-6, -0.5, rho, sigma, g),
            (1e-6, f64::NAN, rho, sigma, g),
            (1e-6, 1.0, 0.0, sigma, g),
            (1e-6, 1.0, f64::NAN, sigma, g),
            (1e-6, 1.0, rho, 0.0, g),
            (1e-6, 1.0, rho, f64::INFINITY, g),
            (1e-6, 1.0, rho, sigma, -g),
            (1e-6, 1.0, rho, sigma, f64::NAN),
            (1e-6, 1.0, rho, sigma, f64::INFINITY),
        ];
        for (area, theta, density, tension, gravity) in bad {
            assert!(
                sessile(area, theta, density, tension, gravity).is_err(),
                "{area} {theta} {density} {tension} {gravity}"
            );
        }
        assert!(cap(1e-6, 1.0, -1.0).is_err() && cap(0.0, 1.0, sigma).is_err());
    }
}
