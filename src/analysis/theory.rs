//! Exact linear theory of a viscous 2D drop (docs/theory.md section 8): the capillary mode n of a
//! liquid cylinder in vacuum, r = R + eta e^{st} cos(n theta), s = -gamma + i omega.
//!
//! Everything is solved in the dimensionless S = s R^2/nu, whose roots depend only on n and
//! the Ohnesorge number. `viscous_mode` returns a `Mode`: oscillatory (omega, gamma) below
//! Oh_c(n), overdamped (the slowest decay rate) from Oh_c(n) up, where the roots are real.
//! What a measured period of a release from rest adds to T: `release_shift` (the maxima's
//! lead on kT) and `MODE2_PERIOD_AMPLITUDE` (the finite amplitude's lengthening).
//! SI units throughout: rad/s, 1/s, s, m.

use anyhow::{Result, bail, ensure};
use droplet_systems::params::Fluid;

/// The least-damped linear mode n of a viscous 2D drop: the capillary one (the other roots
/// of G, vortical modes, decay faster: for n = 2, Oh 0.01 to 0.84, none has Re S > -20).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mode {
    /// Oh < Oh_c(n): eta ~ e^{-damping_rate t} cos(angular_frequency t).
    Oscillatory {
        /// omega (rad/s).
        angular_frequency: f64,
        /// gamma (1/s); 0 for an inviscid liquid.
        damping_rate: f64,
    },
    /// Oh >= Oh_c(n) (0.8451 for n = 2): the capillary pair of roots is real; eta decays
    /// without oscillating, at late times as e^{-decay_rate t} with the slower of the two.
    Overdamped {
        /// The smaller real decay rate (1/s).
        decay_rate: f64,
    },
}

impl Mode {
    /// 2 pi/omega (s); `None` when overdamped.
    pub fn period(&self) -> Option<f64> {
        match *self {
            Mode::Oscillatory { angular_frequency, .. } => Some(std::f64::consts::TAU / angular_frequency),
            Mode::Overdamped { .. } => None,
        }
    }

    /// The amplitude's exponential decay rate (1/s): gamma, or the overdamped decay rate.
    pub fn decay_rate(&self) -> f64 {
        match *self {
            Mode::Oscillatory { damping_rate, .. } => damping_rate,
            Mode::Overdamped { decay_rate } => decay_rate,
        }
    }
}

/// The time (s) by which the maxima of mode n of a drop released from rest at a_n(0), with
/// no velocity, come after kT once its vortical modes have decayed (negative: before). The
/// release's Laplace transform (docs/theory.md section 8's equations with eta(0) = eta0, u(0) = 0)
/// has the residue r at the capillary root s, so eta -> 2 eta0 Re[r e^{st}], whose maxima
/// fall where omega t + arg r + arg s = pi/2 (mod 2 pi): at kT + (pi/2 - arg r - arg s)/omega.
/// -0.43% of T at Oh = 0.26, -3.1e-4 T for glycerol-water, -8e-6 T for water; 0 with no
/// viscosity; None when overdamped; an error where `viscous_mode` gives one.
pub fn release_shift(n: u32, fluid: &Fluid, radius: f64) -> Result<Option<f64>> {
    if fluid.viscosity == 0.0 {
        return Ok(Some(0.0));
    }
    let oh = ohnesorge(fluid, radius);
    let Root::Complex(delta) = dimensionless_root(n, oh)? else { return Ok(None) };
    let (nf, omega) = (f64::from(n), capillary(n).sqrt() / oh);
    let s = C::new(delta.re, omega + delta.im);
    // In units R = nu = rho = 1: eta0/S [1 - n (a + 1) (P/S)/D], w = x I_{n+1}/I_n = S q, the
    // stream function's amplitude B' = B I_n from the tangential condition, A = a B', and D the
    // normal condition's factor of B' (D = 0 is G = 0), P = (n^2 - 1)/Oh^2.
    let (c, p) = (2.0 * nf * (nf - 1.0), (nf * nf - 1.0) / (oh * oh));
    let q = q_of(n, s)?;
    let (w, dw) = (s * q, q + s * dq_of(n, s, q));
    let a = (C::from(c) + s - w * 2.0) * (-1.0 / c);
    let da = (C::ONE - dw * 2.0) * (-1.0 / c);
    let inv_s = s.finv();
    let dd =
        a + (s + C::from(c)) * da + dw * (2.0 * nf) + (da * inv_s - (a + C::ONE) * inv_s * inv_s) * (p * nf);
    let residue = (inv_s * (a + C::ONE) * (inv_s * (-p * nf))).fdiv(dd);
    let arg = |z: C| z.im.atan2(z.re);
    let unit = radius * radius / fluid.kinematic_viscosity();
    Ok(Some((std::f64::consts::FRAC_PI_2 - arg(residue) - arg(s)) / s.im * unit))
}

/// The mode-2 period of a drop released from rest at the Eq. 33 ellipse lengthens with its
/// amplitude eps = (a - b)/(a + b) as T = T_lin (1 + MODE2_PERIOD_AMPLITUDE eps^2), the weakly
/// nonlinear inviscid oscillation: +0.49% at the paper's eps = 0.0787 (theta = 0.55 pi).
/// Measured on the potential-flow drop of `potential_drop` as a run's summary measures a
/// period (the mean spacing of the maxima of a_2 over 20 periods): 0.777 at eps = 0.031, 0.783
/// at 0.079, the eps^4 term's difference.
pub const MODE2_PERIOD_AMPLITUDE: f64 = 0.78;

/// eps = (a - b)/(a + b) = (tan(theta/2) - 1)/(tan(theta/2) + 1) of the Eq. 33 stretch: the
/// ellipse's mode-2 amplitude relative to R_eq, to first order.
pub fn stretch_amplitude(theta: f64) -> f64 {
    let t = (0.5 * theta).tan();
    (t - 1.0) / (t + 1.0)
}

/// The lengthening MODE2_PERIOD_AMPLITUDE <eps^2> in the mean spacing of a_2's maxima of a
/// release at eps0 whose maxima (the release's first) have the values `maxima`: eps_k =
/// eps0 A_k/A_0, and each spacing takes the mean of eps^2 decaying exponentially between its
/// ends, the logarithmic mean (a drop at Oh = 0.26 keeps 1.4e-4 of eps^2 over a period, whose
/// mean is then an eighth of the ends' mean). 0 for fewer than two maxima.
pub fn amplitude_period_shift(eps0: f64, maxima: &[f64]) -> f64 {
    if maxima.len() < 2 {
        return 0.0;
    }
    let (a0, spacings) = (maxima[0], maxima.len() - 1);
    let mean_square = |a: f64, b: f64| {
        let (e1, e2) = (a * a, b * b);
        if e1 == e2 { e1 } else { (e1 - e2) / (e1 / e2).ln() }
    };
    let sum: f64 = maxima.windows(2).map(|w| mean_square(w[0], w[1])).sum();
    MODE2_PERIOD_AMPLITUDE * eps0 * eps0 * sum / (a0 * a0 * spacings as f64)
}

/// The interior pressure (Pa) of a drop of radius R swinging in mode 2, over the disc of half
/// its radius and a time in which <a_2^2> is the mean of a_2^2 (T33, to second order in a_2,
/// without viscosity): sigma/R (1 - 21/8 <a_2^2>). A swing reads low: the curvature's mean
/// over the surface is below 1/R, and the swing's own flow lowers the disc's pressure.
pub fn swinging_interior_pressure(surface_tension: f64, radius: f64, mean_a2_squared: f64) -> f64 {
    surface_tension / radius * (1.0 - SWING_PRESSURE * mean_a2_squared)
}

/// T33's coefficient: 9/4 from the mean curvature, 3/8 from the flow over the inner disc.
const SWING_PRESSURE: f64 = 21.0 / 8.0;

/// Oh = mu/sqrt(rho sigma R) (dimensionless); the sound speed plays no part.
pub fn ohnesorge(fluid: &Fluid, radius: f64) -> f64 {
    fluid.viscosity / (fluid.density * fluid.surface_tension * radius).sqrt()
}

/// omega0 = sqrt(n(n^2-1) sigma/(rho R^3)) (rad/s), Rayleigh's inviscid mode n; for n = 2
/// it is 2 pi over Eq. 34's period (`analysis::rayleigh_period`).
pub fn inviscid_frequency(n: u32, fluid: &Fluid, radius: f64) -> f64 {
    (capillary(n) * fluid.surface_tension / (fluid.density * radius.powi(3))).sqrt()
}

/// gamma = 2n(n-1) nu/R^2 (1/s), the weak-viscosity damping of the dissipation method
/// (docs/theory.md sections 3 and 8); the exact rate approaches it only as sqrt(Oh).
pub fn weak_damping(n: u32, fluid: &Fluid, radius: f64) -> f64 {
    let n = f64::from(n);
    2.0 * n * (n - 1.0) * fluid.kinematic_viscosity() / (radius * radius)
}

/// Oh_c(n): mode n is overdamped for Oh >= Oh_c (0.845093 for n = 2).
///
/// An error if n < 2, or where `viscous_mode` gives one.
pub fn critical_ohnesorge(n: u32) -> Result<f64> {
    ensure!(n >= 2, "mode {n}: only n >= 2 is a capillary oscillation");
    Ok((capillary(n) / critical_point(n)?.omega2).sqrt())
}

/// The exact least-damped mode n (docs/theory.md section 8): the root of G(S) = 0 that continues
/// s0 = -2n(n-1) nu/R^2 + i omega0, or, for Oh >= Oh_c(n), the slower real root. An
/// inviscid liquid (mu = 0) gives omega0 and gamma = 0.
///
/// An error if n < 2, unless rho, sigma and R are positive and finite and mu >= 0 is finite,
/// or if the root is not found (a continued fraction or Newton's method that does not converge).
pub fn viscous_mode(n: u32, fluid: &Fluid, radius: f64) -> Result<Mode> {
    ensure!(n >= 2, "mode {n}: only n >= 2 is a capillary oscillation");
    let positive = |v: f64| v.is_finite() && v > 0.0;
    ensure!(
        positive(fluid.density) && positive(fluid.surface_tension) && positive(radius),
        "density, surface tension and radius must be positive: {fluid:?}, R = {radius}"
    );
    ensure!(fluid.viscosity.is_finite() && fluid.viscosity >= 0.0, "viscosity {}", fluid.viscosity);
    let omega0 = inviscid_frequency(n, fluid, radius);
    if fluid.viscosity == 0.0 {
        return Ok(Mode::Oscillatory { angular_frequency: omega0, damping_rate: 0.0 });
    }
    // s = S nu/R^2: the unit of S in 1/s.
    let unit = fluid.kinematic_viscosity() / (radius * radius);
    Ok(match dimensionless_root(n, ohnesorge(fluid, radius))? {
        // omega0 + Im(delta) unit rather than Im(S) unit: no digits lost as Oh -> 0 (huge Omega).
        Root::Complex(delta) => {
            Mode::Oscillatory { angular_frequency: omega0 + delta.im * unit, damping_rate: -delta.re * unit }
        }
        Root::Real(s) => Mode::Overdamped { decay_rate: -s * unit },
    })
}

/// n(n^2 - 1), the capillary stiffness of mode n: Omega^2 = n(n^2-1)/Oh^2.
fn capillary(n: u32) -> f64 {
    let n = f64::from(n);
    n * (n * n - 1.0)
}

/// A root of G in S = s R^2/nu.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Root {
    /// delta = S - i Omega, the shift from the inviscid root (Im S > 0).
    Complex(C),
    /// A real S < 0.
    Real(f64),
}

/// The least-damped root of mode n at Ohnesorge number oh > 0.
fn dimensionless_root(n: u32, oh: f64) -> Result<Root> {
    let crit = critical_point(n)?;
    let omega2 = capillary(n) / (oh * oh);
    if omega2 <= crit.omega2 {
        return Ok(Root::Real(slow_real_root(n, omega2, crit.s)?));
    }
    let omega = capillary(n).sqrt() / oh;
    Ok(Root::Complex(newton(n, omega, start(n, omega, &crit))?))
}

// ---------------------------------------------------------------------------------------------
// w(S) = x I_{n+1}(x)/I_n(x), x = sqrt(S), through q(S) = w(S)/S.

/// Relative tolerance of the continued fraction (the brief's 1e-15, about 4.5 ulp).
const CF_TOL: f64 = 1e-15;
/// A guard against a fraction that never converges (a non-finite S): below
/// `ASYMPTOTIC_MIN_ABS_X` it takes at most ~150 terms, and about |x| near the negative axis.
const CF_MAX_TERMS: usize = 100_000;
/// |x| above which w comes from Hankel's expansion when |arg x| <= pi/3, where both the
/// truncation (about 10 terms to 1e-17) and the neglected e^{-2x} (e^{-100}) are negligible.
const ASYMPTOTIC_MIN_ABS_X: f64 = 100.0;

/// q(S) = w(S)/S = 1/(2(n+1) + S/(2(n+2) + S/(2(n+3) + ...))) (Gauss's continued fraction
/// for the I_{n+1}/I_n recurrence): finite at S = 0, where q = 1/(2(n+1)), and single-valued
/// in S, so no branch of k = sqrt(s/nu) has to be chosen.
fn q_of(n: u32, s: C) -> Result<C> {
    let x = s.sqrt();
    if x.norm() >= ASYMPTOTIC_MIN_ABS_X && x.re >= 0.5 * x.norm() {
        Ok(q_asymptotic(n, x))
    } else {
        Ok(q_continued_fraction(n, s)?.0)
    }
}

/// q(S) by the modified Lentz algorithm to `CF_TOL`, with the number of terms it took.
fn q_continued_fraction(n: u32, s: C) -> Result<(C, usize)> {
    // Stands in for an exact zero of a partial denominator (Lentz's device).
    const TINY: f64 = 1e-300;
    let nonzero = |z: C| if z.norm() == 0.0 { C::from(TINY) } else { z };
    let b = |j: usize| C::from(2.0 * (f64::from(n) + 1.0 + j as f64));
    // f = b_0 + S/(b_1 + S/(b_2 + ...)), b_j = 2(n+1+j), and q = 1/f.
    let mut f = b(0);
    let (mut c, mut d) = (f, C::ZERO);
    for j in 1..=CF_MAX_TERMS {
        d = nonzero(b(j) + s * d).finv();
        c = nonzero(b(j) + s.fdiv(c));
        let delta = c * d;
        f *= delta;
        if (delta - C::ONE).norm() < CF_TOL {
            return Ok((f.finv(), j));
        }
    }
    bail!("continued fraction for q(S) did not converge in {CF_MAX_TERMS} terms at S = {s:?}")
}

/// q(S) from Hankel's expansion I_nu(x) ~ e^x/sqrt(2 pi x) sum_k (-1)^k a_k(nu)/x^k,
/// a_k = prod_{j<=k} (4nu^2 - (2j-1)^2)/(k! 8^k), for large |x| with Re x > 0: the factors
/// e^x/sqrt(2 pi x) cancel in I_{n+1}/I_n, so nothing overflows.
fn q_asymptotic(n: u32, x: C) -> C {
    let series = |nu: f64| {
        let mut term = C::ONE;
        let mut sum = C::ONE;
        let inv_x = x.finv();
        for k in 1..200 {
            let odd = f64::from(2 * k - 1);
            let prev = term.norm();
            term = term * inv_x * (-(4.0 * nu * nu - odd * odd) / (8.0 * f64::from(k)));
            // An asymptotic series: stop at its smallest term, long before it would grow.
            if term.norm() > prev {
                break;
            }
            sum += term;
            if term.norm() < 0.25 * f64::EPSILON * sum.norm() {
                break;
            }
        }
        sum
    };
    let nu = f64::from(n);
    // q = w/S = x (I_{n+1}/I_n)/x^2.
    series(nu + 1.0).fdiv(series(nu) * x)
}

/// dq/dS = (1 - S q^2 - 2(n+1) q)/(2S), from w'(S) = (S - w^2 - 2n w)/(2S), itself from the
/// recurrences I_n' = I_{n+1} + (n/x) I_n and I_{n+1}' = I_n - ((n+1)/x) I_{n+1}.
fn dq_of(n: u32, s: C, q: C) -> C {
    (C::ONE - s * q * q - q * (2.0 * (f64::from(n) + 1.0))).fdiv(s * 2.0)
}

// ---------------------------------------------------------------------------------------------
// The dispersion function.

/// G and dG/dS at S = i Omega + delta (docs/theory.md section 8), written without Omega^2/S:
/// G = A - 2 q B with A = S^2 + 4n(n-1) S + Omega^2, B = S^2 + 2n(n^2-1) S + Omega^2, and
/// S^2 + Omega^2 = delta (delta + 2 i Omega) exactly, so that the cancellation of S^2 against
/// Omega^2 at small Oh, where Omega is large, happens in exact algebra rather than rounding.
fn dispersion(n: u32, omega: f64, delta: C) -> Result<(C, C)> {
    let nf = f64::from(n);
    let (a_lin, b_lin) = (4.0 * nf * (nf - 1.0), 2.0 * capillary(n));
    let s = C::new(delta.re, delta.im + omega);
    let p = delta * C::new(delta.re, delta.im + 2.0 * omega);
    let (a, b) = (p + s * a_lin, p + s * b_lin);
    let q = q_of(n, s)?;
    let dq = dq_of(n, s, q);
    let g = a - q * b * 2.0;
    let dg = s * 2.0 + C::from(a_lin) - (dq * b + q * (s * 2.0 + C::from(b_lin))) * 2.0;
    Ok((g, dg))
}

/// G(S) for a real S, given Omega^2: G = A - 2 q B as in `dispersion`, real on the real axis.
fn dispersion_real(n: u32, omega2: f64, s: f64) -> Result<f64> {
    let nf = f64::from(n);
    let q = q_of(n, C::from(s))?.re;
    Ok(s * s + 4.0 * nf * (nf - 1.0) * s + omega2 - 2.0 * q * (s * s + 2.0 * capillary(n) * s + omega2))
}

/// G(S) = 0 solved for Omega^2 at a real S in (S_pole, 0): the stiffness for which S is a
/// root, Omega^2(S) = [2q (S^2 + 2n(n^2-1) S) - S^2 - 4n(n-1) S]/(1 - 2q).
fn omega2_of_real_root(n: u32, s: f64) -> Result<f64> {
    let nf = f64::from(n);
    let q = q_of(n, C::from(s))?.re;
    Ok((2.0 * q * (s * s + 2.0 * capillary(n) * s) - s * s - 4.0 * nf * (nf - 1.0) * s) / (1.0 - 2.0 * q))
}

// ---------------------------------------------------------------------------------------------
// Overdamping.

/// Where the capillary pair of roots meets on the negative real axis.
#[derive(Clone, Copy, Debug)]
struct CriticalPoint {
    /// S_c: the maximum of Omega^2(S) on the real axis (-2.7874 for n = 2).
    s: f64,
    /// Omega_c^2 = Omega^2(S_c) = n(n^2-1)/Oh_c^2.
    omega2: f64,
    /// d^2 Omega^2/dS^2 at S_c (< 0).
    curvature: f64,
}

/// The critical point of mode n: the real roots of G for a given Omega^2 are where the
/// horizontal line Omega^2 meets the curve Omega^2(S), which rises from 0 at S = 0 to a
/// maximum at S_c and falls again towards the pole of 1/(1 - 2q); above the maximum the
/// pair is complex.
fn critical_point(n: u32) -> Result<CriticalPoint> {
    // Omega^2(S) rises from 0 at S = 0 to its maximum; march out in steps of 1/4 until it
    // falls, which brackets the maximum in [S_{k+1}, S_{k-1}].
    let step = 0.25;
    let (mut prev, mut here) = (0.0_f64, -step);
    let mut f_here = omega2_of_real_root(n, here)?;
    loop {
        let next = here - step;
        // Past q = 1/2 the curve has crossed its pole: the maximum was missed.
        ensure!(q_of(n, C::from(next))?.re < 0.5, "no maximum of Omega^2(S) for mode {n}");
        let f_next = omega2_of_real_root(n, next)?;
        if f_next < f_here {
            break;
        }
        (prev, here, f_here) = (here, next, f_next);
    }
    let (lo, hi_end) = (here - step, prev);
    // Golden-section search on [lo, hi_end]: the maximum's value, which is what sets Oh_c,
    // is accurate to rounding although its place is known only to sqrt(eps).
    let invphi = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi_end);
    let mut x1 = b - invphi * (b - a);
    let mut x2 = a + invphi * (b - a);
    let (mut f1, mut f2) = (omega2_of_real_root(n, x1)?, omega2_of_real_root(n, x2)?);
    while b - a > 1e-9 {
        if f1 > f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - invphi * (b - a);
            f1 = omega2_of_real_root(n, x1)?;
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + invphi * (b - a);
            f2 = omega2_of_real_root(n, x2)?;
        }
    }
    let (s, omega2) = if f1 > f2 { (x1, f1) } else { (x2, f2) };
    let h = 1e-3;
    let curvature =
        (omega2_of_real_root(n, s + h)? - 2.0 * omega2 + omega2_of_real_root(n, s - h)?) / (h * h);
    Ok(CriticalPoint { s, omega2, curvature })
}

/// The larger (slower-decaying) real root of G for Omega^2 <= Omega_c^2, by bisection on
/// (S_c, 0): G(0) = Omega^2 n/(n+1) > 0 and G(S_c) = (1 - 2q)(Omega^2 - Omega_c^2) <= 0.
fn slow_real_root(n: u32, omega2: f64, s_c: f64) -> Result<f64> {
    let (mut lo, mut hi) = (s_c, 0.0);
    // Until lo and hi are adjacent floats: at most ~1100 halvings, the root at large Oh
    // (-Omega^2/(2(n^2-1)), the Stokes limit) being as small as Omega^2 makes it.
    for _ in 0..1200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if dispersion_real(n, omega2, mid)? > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

// ---------------------------------------------------------------------------------------------
// The oscillatory root.

/// Newton's starting delta = S - i Omega. Far from overdamping, s0 of docs/theory.md section 8
/// (delta = -2n(n-1)); closer, where the pair approaches its double root at S_c, the
/// quadratic model G ~ (1 - 2q) [Omega^2 - Omega_c^2 - (curvature/2) (S - S_c)^2], whose
/// root S_c + i sqrt(2 (Omega^2 - Omega_c^2)/|curvature|) lies in the upper root's basin.
fn start(n: u32, omega: f64, crit: &CriticalPoint) -> C {
    let omega2 = omega * omega;
    if omega2 > NEAR_CRITICAL * crit.omega2 {
        let nf = f64::from(n);
        C::from(-2.0 * nf * (nf - 1.0))
    } else {
        let im = (2.0 * (omega2 - crit.omega2) / -crit.curvature).sqrt();
        C::new(crit.s, im - omega)
    }
}

/// Omega^2/Omega_c^2 below which Newton starts from the quadratic model about S_c, i.e.
/// Oh > Oh_c/2: both starts find the same root over 0.1 < Oh/Oh_c < 0.99 (tested), but near
/// Oh_c only the model's start is sure to be nearer the upper root than the lower one.
const NEAR_CRITICAL: f64 = 4.0;

/// Newton's method on delta = S - i Omega, with steps limited to half of max(|S|, 1). It
/// stops at a relative step of 4 ulp, or, near the double root at Oh_c where rounding in G
/// limits the attainable accuracy, when a small step no longer halves (quadratic
/// convergence has reached the rounding floor). The root is returned with Im S > 0.
fn newton(n: u32, omega: f64, mut delta: C) -> Result<C> {
    // Relative step below which only rounding moves the iterate.
    const FLOOR: f64 = 1e-8;
    let mut last = f64::INFINITY;
    for _ in 0..100 {
        let (g, dg) = dispersion(n, omega, delta)?;
        let mut step = g.fdiv(dg);
        let limit = 0.5 * C::new(delta.re, delta.im + omega).norm().max(1.0);
        if step.norm() > limit {
            step = step * (limit / step.norm());
        }
        let (size, scale) = (step.norm(), delta.norm().max(1.0));
        if size < FLOOR * scale && size >= 0.5 * last {
            break;
        }
        delta -= step;
        ensure!(size.is_finite(), "Newton diverged for mode {n} at Omega = {omega}");
        last = size;
        if size <= 4.0 * f64::EPSILON * scale {
            break;
        }
    }
    ensure!(
        last < FLOOR * delta.norm().max(1.0),
        "Newton did not converge for mode {n} at Omega = {omega}: delta = {delta:?}"
    );
    // G is real on the real axis, so roots come in conjugate pairs: take the upper one.
    let s = C::new(delta.re, delta.im + omega);
    Ok(if s.im < 0.0 { C::new(s.re, -s.im - omega) } else { delta })
}

/// The complex numbers of the dispersion function.
///
/// Quotients go through `finv` and `fdiv` (conj z / |z| / |z|), not `/` and `inv`, which
/// square |z| and overflow or underflow where the continued fraction's 1e-300 is.
pub(super) type C = num_complex::Complex64;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// T33's curvature part: over the surface r = R (1 + a cos 2 theta - a^2/4) of the circle's
    /// area, the mean of kappa R over theta is 1 - 9/4 a^2: at a = 0.05 the coefficient within
    /// 0.01 of 9/4 (0.0018 off, the next order's a^2 share).
    #[test]
    fn a_swinging_surface_has_the_mean_curvature_of_t33() {
        let a: f64 = 0.05;
        let n = 4096;
        let mean = (0..n)
            .map(|k| {
                let t = 2.0 * PI * k as f64 / n as f64;
                let (r, r1, r2) = (
                    1.0 + a * (2.0 * t).cos() - 0.25 * a * a,
                    -2.0 * a * (2.0 * t).sin(),
                    -4.0 * a * (2.0 * t).cos(),
                );
                (r * r + 2.0 * r1 * r1 - r * r2) / (r * r + r1 * r1).powf(1.5)
            })
            .sum::<f64>()
            / n as f64;
        let curvature_part = SWING_PRESSURE - 3.0 / 8.0;
        assert!(((1.0 - mean) / (a * a) - curvature_part).abs() < 1e-2, "mean kappa R {mean}");
    }

    #[test]
    fn a_theory_that_cannot_be_evaluated_is_an_error_not_a_panic() {
        let water = Fluid { density: 1000.0, viscosity: 1e-3, surface_tension: 0.0728, sound_speed: 5.0 };
        assert!(viscous_mode(1, &water, 2e-3).is_err(), "mode 1 is no capillary oscillation");
        assert!(viscous_mode(2, &water, -2e-3).is_err());
        assert!(viscous_mode(2, &Fluid { viscosity: f64::NAN, ..water }, 2e-3).is_err());
        let e = q_continued_fraction(2, C::new(f64::NAN, 0.0)).unwrap_err();
        assert!(e.to_string().contains("did not converge"), "{e}");
    }

    /// Relative agreement of the fraction and Hankel's expansion: ~100 ulp, as the fraction's
    /// rounding grows with its terms (385 at |x| = 3000; worst measured 6.1e-15).
    const Q_AGREEMENT: f64 = 2e-14;
    /// Relative error of q against mpmath's Bessel functions at 30 digits: a few ulp.
    const Q_VS_BESSEL: f64 = 1e-14;
    /// Terms the fraction may take for |S| <= 5000 (the reference drops reach |S| = 2900);
    /// measured at most 96, near the negative real axis, so a slowdown would fail this.
    const CF_TERMS_UP_TO_5000: usize = 100;

    fn polar(modulus: f64, arg: f64) -> C {
        C::new(modulus * arg.cos(), modulus * arg.sin())
    }

    fn rel(a: C, b: C) -> f64 {
        (a - b).norm() / b.norm()
    }

    /// Against the release's Laplace transform inverted on Talbot's contour (mpmath, 30
    /// digits; scratch): the first maximum after release at T (1 - 0.0042600279), Oh = 0.26
    /// (100 times water's viscosity, R = 2.025 mm), where the vortical modes have decayed by
    /// e^-18. 1e-6 of T: the inversion and this residue agree to 1e-8 (both in Python).
    #[test]
    fn a_release_from_rest_peaks_early_as_the_inverted_transform() {
        let fluid = Fluid { density: 1000.0, viscosity: 0.1, surface_tension: 0.0728, sound_speed: 5.0 };
        let period = viscous_mode(2, &fluid, 2.025e-3).unwrap().period().unwrap();
        let shift = release_shift(2, &fluid, 2.025e-3).unwrap().unwrap() / period;
        assert!((shift + 0.0042600279).abs() < 1e-6, "{shift:e}");
        let water = Fluid { viscosity: 1e-3, ..fluid };
        let shift = release_shift(2, &water, 2.025e-3).unwrap().unwrap()
            / viscous_mode(2, &water, 2.025e-3).unwrap().period().unwrap();
        assert!(shift < 0.0 && shift > -2e-5, "{shift:e}");
        assert_eq!(release_shift(2, &Fluid { viscosity: 0.0, ..fluid }, 2e-3).unwrap(), Some(0.0));
        assert_eq!(release_shift(2, &Fluid { viscosity: 1.0, ..fluid }, 2e-3).unwrap(), None);
    }

    #[test]
    fn the_amplitude_shift_follows_the_maxima() {
        let eps0 = stretch_amplitude(0.55 * PI);
        // docs/theory.md section 4's semi-axes 2.164 and 1.848 mm: eps = 0.0787.
        assert!((eps0 - 0.316 / 4.012).abs() < 1e-4, "{eps0}");
        let steady = amplitude_period_shift(eps0, &[2.0, 2.0, 2.0]);
        assert!((steady / (MODE2_PERIOD_AMPLITUDE * eps0 * eps0) - 1.0).abs() < 1e-15);
        // Halved at the second maximum, quartered at the third: eps^2 falls from 1 to 1/4 to 1/16
        // of eps0^2, with the logarithmic means (3/4)/ln 4 and (3/16)/ln 4.
        let decaying = amplitude_period_shift(eps0, &[4.0, 2.0, 1.0]);
        let expected = MODE2_PERIOD_AMPLITUDE * eps0 * eps0 * (0.75 + 0.1875) / 4f64.ln() / 2.0;
        assert!((decaying / expected - 1.0).abs() < 1e-15, "{decaying} vs {expected}");
        assert_eq!(amplitude_period_shift(eps0, &[1.0]), 0.0);
    }

    #[test]
    fn q_matches_bessel_functions() {
        // mpmath 1.3, x I_{n+1}(x)/(S I_n(x)) at 30 or 40 digits; S = -28 is past the pole at
        // -j_{2,1}^2 = -26.37 (not nearer: there q's condition number |S|/|S - pole| grows),
        // S = 10i and 100 + 50i are off the axis.
        let cases = [
            (2, C::from(1.0), C::from(0.16330611761053414)),
            (2, C::from(-1.0), C::from(0.17025901341689473)),
            (2, C::new(0.0, 10.0), C::new(0.15647420906498735, -0.031023585635045458)),
            (3, C::from(-20.0), C::from(0.1809992093086189)),
            (2, C::from(-28.0), C::from(-1.114572397587384)),
            (3, C::new(100.0, 50.0), C::new(0.06708335836071984, -0.010337210072301449)),
            // |x| = 1e4, Hankel's expansion (the fraction, after 763 terms, is 1.1e-14 off).
            (
                3,
                C::new(-25881904.510252062, 96592582.62890683),
                C::new(6.088519752509882e-5, -7.930152829922469e-5),
            ),
        ];
        for (n, s, expected) in cases {
            let q = q_of(n, s).unwrap();
            assert!(rel(q, expected) < Q_VS_BESSEL, "n {n}, S {s:?}: {q:?} vs {expected:?}");
        }
        // S = 0 is removable: q = 1/(2(n+1)) exactly, after one term.
        assert_eq!(q_continued_fraction(2, C::ZERO).unwrap(), (C::from(1.0 / 6.0), 1));
    }

    #[test]
    fn continued_fraction_converges_fast_up_to_a_few_thousand() {
        let mut worst = 0;
        for n in [2, 3] {
            for modulus in [1.0, 10.0, 100.0, 1000.0, 2900.0, 5000.0] {
                for k in 0..=20 {
                    // Up to arg S = 0.99 pi, just short of the poles on the negative axis.
                    let s = polar(modulus, 0.99 * PI * f64::from(k) / 20.0);
                    worst = worst.max(q_continued_fraction(n, s).unwrap().1);
                }
            }
        }
        println!("continued fraction: at most {worst} terms for |S| <= 5000");
        assert!(worst <= CF_TERMS_UP_TO_5000, "{worst} terms");
    }

    #[test]
    fn continued_fraction_matches_hankel_expansion_where_both_hold() {
        // |x| >= 40 and arg S <= 2 pi/3 (Re x >= |x|/2): the neglected e^{-2x} is below
        // e^{-40} = 4e-18; up to |x| = 3000, where the fraction still takes only 385 terms.
        let mut worst: f64 = 0.0;
        for n in [2, 3, 5] {
            for abs_x in [40.0, 70.0, 100.0, 300.0, 1000.0, 3000.0] {
                for k in 0..=8 {
                    let s = polar(abs_x * abs_x, 2.0 * PI / 3.0 * f64::from(k) / 8.0);
                    let (cf, _) = q_continued_fraction(n, s).unwrap();
                    worst = worst.max(rel(q_asymptotic(n, s.sqrt()), cf));
                }
            }
        }
        println!("continued fraction vs Hankel expansion: worst relative difference {worst:.2e}");
        assert!(worst < Q_AGREEMENT, "{worst:e}");
    }

    #[test]
    fn derivative_of_q_matches_a_central_difference() {
        // h = 1e-5 |S|: truncation h^2 q''' ~ 1e-10 and rounding eps/h ~ 1e-11, relative.
        for (n, s) in [(2, C::new(-4.0, 24.0)), (3, C::new(-2.8, 0.5)), (2, C::new(-10.0, 2000.0))] {
            let h = s * 1e-5;
            let fd = (q_of(n, s + h).unwrap() - q_of(n, s - h).unwrap()) / (h * 2.0);
            let exact = dq_of(n, s, q_of(n, s).unwrap());
            assert!(rel(exact, fd) < 1e-8, "n {n}, S {s:?}: {exact:?} vs {fd:?}");
        }
    }

    #[test]
    fn terms_the_reference_drops_need() {
        // The widest |S| of the reference table is mercury's (Oh = 8.4e-4, |S| = 2900),
        // then the Apfel drop's (water, R = 11.6 mm, |S| = 2250). Terms are counted at the root.
        let table = include_str!("../../tests/fixtures/viscous_drop_2d.csv");
        let mut worst = (0, 0.0);
        for line in table.lines().skip(1) {
            let oh: f64 = line.split(',').nth(5).unwrap().parse().unwrap();
            let Root::Complex(delta) = dimensionless_root(2, oh).unwrap() else {
                panic!("Oh {oh} overdamped")
            };
            let s = C::new(delta.re, delta.im + capillary(2).sqrt() / oh);
            assert!(s.sqrt().norm() < ASYMPTOTIC_MIN_ABS_X, "the table is the fraction's, not Hankel's");
            let (_, terms) = q_continued_fraction(2, s).unwrap();
            if terms > worst.0 {
                worst = (terms, oh);
            }
        }
        println!("reference table: at most {} continued-fraction terms (Oh = {})", worst.0, worst.1);
        assert!(worst.0 <= CF_TERMS_UP_TO_5000);
    }

    #[test]
    fn critical_points_match_mpmath() {
        // mpmath 1.3 at 40 digits: the maximum of Omega^2(S) on the real axis, from J_n.
        let cases = [
            (2, -2.787401640630025, 8.401226911075647, -2.185657624),
            (3, -6.790649010610664, 55.10981993620637, -2.473767513),
            (5, -18.0164980139304, 445.7079394608388, -2.961931241),
        ];
        for (n, s, omega2, curvature) in cases {
            let c = critical_point(n).unwrap();
            // The maximum's value to rounding; its place only to sqrt(eps), the maximum is flat.
            assert!((c.omega2 / omega2 - 1.0).abs() < 1e-13, "n {n}: {c:?}");
            assert!((c.s - s).abs() < 1e-6, "n {n}: {c:?}");
            // Second difference with h = 1e-3: truncation ~ h^2 = 1e-6.
            assert!((c.curvature / curvature - 1.0).abs() < 1e-6, "n {n}: {c:?}");
        }
    }

    #[test]
    fn both_newton_starts_find_the_same_root() {
        // s0 and the quadratic model about S_c agree over the range where either could be
        // used, so the switch at Oh = Oh_c/2 changes nothing. Tolerance 1e-9 |S|: the double
        // root's ill-conditioning at 0.99 Oh_c (measured 1e-14 there).
        for n in [2, 3] {
            let crit = critical_point(n).unwrap();
            let oh_c = critical_ohnesorge(n).unwrap();
            let nf = f64::from(n);
            for frac in [0.1, 0.3, 0.5, 0.7, 0.9, 0.99] {
                let omega = capillary(n).sqrt() / (frac * oh_c);
                let from_s0 = newton(n, omega, C::from(-2.0 * nf * (nf - 1.0))).unwrap();
                let im = (2.0 * (omega * omega - crit.omega2) / -crit.curvature).sqrt();
                let from_quadratic = newton(n, omega, C::new(crit.s, im - omega)).unwrap();
                let s = C::new(from_s0.re, from_s0.im + omega);
                assert!(
                    (from_s0 - from_quadratic).norm() < 1e-9 * s.norm(),
                    "n {n}, Oh/Oh_c {frac}: {from_s0:?} vs {from_quadratic:?}"
                );
            }
        }
    }

    #[test]
    fn newton_converges_up_to_the_critical_point() {
        // Down to 1e-12 below Oh_c the root stays oscillatory, on the upper branch, and
        // approaches S_c as the quadratic model says: Im S = sqrt(2 (Omega^2 - Omega_c^2)/|c|)
        // (5%: the model's own error, O(Im S), and the double root's rounding at 1e-12).
        for n in [2, 3] {
            let crit = critical_point(n).unwrap();
            for eps in [1e-3, 1e-6, 1e-9, 1e-12] {
                let oh = critical_ohnesorge(n).unwrap() * (1.0 - eps);
                let Root::Complex(delta) = dimensionless_root(n, oh).unwrap() else {
                    panic!("n {n}, eps {eps}")
                };
                let s = C::new(delta.re, delta.im + capillary(n).sqrt() / oh);
                let model = (2.0 * (capillary(n) / (oh * oh) - crit.omega2) / -crit.curvature).sqrt();
                assert!(s.im > 0.0 && (s.im / model - 1.0).abs() < 0.05, "n {n}, eps {eps}: {s:?}");
                assert!((s.re - crit.s).abs() < 0.05 * s.re.abs(), "n {n}, eps {eps}: {s:?}");
            }
        }
    }

    #[test]
    fn complex_square_root_and_reciprocal() {
        assert_eq!(C::from(-4.0).sqrt(), C::new(0.0, 2.0));
        assert_eq!(C::new(-4.0, -0.0).sqrt(), C::new(0.0, -2.0));
        assert_eq!(C::new(0.0, 2.0).sqrt(), C::new(1.0, 1.0));
        let z = C::new(3.0, -4.0);
        assert!(rel(z.sqrt() * z.sqrt(), z) < 4.0 * f64::EPSILON);
        assert!(rel(z * z.finv(), C::ONE) < 4.0 * f64::EPSILON);
        // finv (conj z / |z| / |z|) does not overflow where re^2 + im^2 would, nor underflow for
        // the continued fraction's 1e-300.
        assert!(rel(C::from(1e-300).finv(), C::from(1e300)) < 4.0 * f64::EPSILON);
        assert!(rel(C::new(1e200, 1e200).finv(), C::new(0.5e-200, -0.5e-200)) < 4.0 * f64::EPSILON);
    }
}
