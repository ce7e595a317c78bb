//! Measured quantities of SPEC.md section 4 from a run's samples: oscillation period and
//! damping from r_x(t), and the settled surface (curvature, Laplace pressure, spurious speed).

use serde::Serialize;
use std::f64::consts::PI;

/// One row of timeseries.csv: the state at a sample time.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Sample {
    /// s
    pub time: f64,
    pub step: u64,
    /// s
    pub dt: f64,
    /// Half the x extent of the particle centres (m).
    pub r_x: f64,
    /// Half the y extent (m).
    pub r_y: f64,
    /// J per metre of depth.
    pub kinetic_energy: f64,
    pub max_density_error: f64,
    pub surface_count: usize,
    /// Mean distance of the surface particles from the centre of mass, R_c (m).
    pub surface_radius: f64,
    /// Mean and standard deviation over the surface particles of kappa R_c.
    pub kappa_rc_mean: f64,
    pub kappa_rc_std: f64,
    /// Mean pressure of the particles within R_c/2 of the centre (Pa).
    pub interior_pressure: f64,
    /// m/s
    pub max_speed: f64,
    /// Mode-2 Fourier amplitude of the surface, a_2 = (1/pi) int r(phi) cos(2 phi) dphi (m),
    /// about the centre of mass: the pure mode-2 part of the shape.
    pub mode2_amplitude: f64,
    /// Fraction of particles whose nearest neighbour is closer than half the initial spacing.
    pub close_pair_fraction: f64,
}

/// Eq. 34: T = 2 pi sqrt(rho R^3 / (6 sigma)), the 2D mode-2 period (s).
pub fn rayleigh_period(density: f64, sigma: f64, radius: f64) -> f64 {
    2.0 * PI * (density * radius.powi(3) / (6.0 * sigma)).sqrt()
}

/// a_n = (1/pi) int r(phi) cos(n phi) dphi for a closed curve sampled at (phi, r) points in
/// any order, by the trapezoid rule on the points sorted by angle (they need not be evenly
/// spaced). `points` is sorted in place.
pub fn fourier_cosine(points: &mut [(f64, f64)], n: u32) -> f64 {
    if points.len() < 3 {
        return 0.0;
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let k = points.len();
    let mut sum = 0.0;
    for i in 0..k {
        let (phi, r) = points[i];
        let (next, _) = points[(i + 1) % k];
        let (prev, _) = points[(i + k - 1) % k];
        // Half the angular gap to each neighbour, wrapping through 2 pi at the ends.
        let width = 0.5 * (next - prev).rem_euclid(2.0 * PI);
        sum += r * (f64::from(n) * phi).cos() * width;
    }
    sum / PI
}

/// A maximum of r_x(t).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Peak {
    pub time: f64,
    pub value: f64,
}

/// The maxima of `y(t)`, one per excursion above its mean, found with a hysteresis band of
/// 10% of the half range so that jitter of the extreme particle makes no false peaks. Each
/// maximum is refined by a parabola through it and its two neighbours; a maximum at the first
/// sample (a release from rest) is taken as it is. The last excursion counts only once the
/// signal has come back below the band.
pub fn maxima(t: &[f64], y: &[f64]) -> Vec<Peak> {
    let n = y.len();
    if n < 3 {
        return Vec::new();
    }
    let mean = y.iter().sum::<f64>() / n as f64;
    let (lo, hi) = y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let band = 0.1 * 0.5 * (hi - lo);
    let mut peaks = Vec::new();
    let mut best: Option<usize> = None;
    for k in 0..n {
        if y[k] > mean + band {
            if best.is_none_or(|b| y[k] > y[b]) {
                best = Some(k);
            }
        } else if y[k] < mean - band
            && let Some(b) = best.take()
        {
            peaks.push(refine(t, y, b));
        }
    }
    peaks
}

fn refine(t: &[f64], y: &[f64], k: usize) -> Peak {
    if k == 0 || k + 1 >= y.len() {
        return Peak { time: t[k], value: y[k] };
    }
    let (y0, y1, y2) = (y[k - 1], y[k], y[k + 1]);
    let curvature = y0 - 2.0 * y1 + y2;
    if curvature >= 0.0 {
        return Peak { time: t[k], value: y1 };
    }
    // Vertex of the parabola through three samples, assuming locally even spacing.
    let offset = 0.5 * (y0 - y2) / curvature;
    let h = 0.5 * (t[k + 1] - t[k - 1]);
    Peak { time: t[k] + offset * h, value: y1 - 0.25 * (y0 - y2) * offset }
}

/// The first minimum of `y(t)` after it first turns negative, for a signal that starts
/// positive: the first trough of a released oscillation, at half its damped period even when
/// the damping leaves no second maximum. Refined by a parabola; None while still falling.
pub fn first_trough(t: &[f64], y: &[f64]) -> Option<Peak> {
    if y.first().is_none_or(|&y0| y0 <= 0.0) {
        return None;
    }
    let start = y.iter().position(|&v| v < 0.0)?;
    let end = y[start..].iter().position(|&v| v > 0.0).map_or(y.len(), |k| start + k);
    let k = (start..end).min_by(|&a, &b| y[a].total_cmp(&y[b]))?;
    if k + 1 >= y.len() {
        return None;
    }
    let negated: Vec<f64> = y[k - 1..=k + 1].iter().map(|v| -v).collect();
    let p = refine(&t[k - 1..=k + 1], &negated, 1);
    Some(Peak { time: p.time, value: -p.value })
}

/// Mean spacing of successive maxima (s).
pub fn period(peaks: &[Peak]) -> Option<f64> {
    (peaks.len() >= 2).then(|| (peaks[peaks.len() - 1].time - peaks[0].time) / (peaks.len() - 1) as f64)
}

/// Decay rate gamma (1/s) from a least-squares fit of ln(A_k) against t, A_k = peak - baseline.
pub fn damping_rate(peaks: &[Peak], baseline: f64) -> Option<f64> {
    let pts: Vec<(f64, f64)> =
        peaks.iter().filter(|p| p.value > baseline).map(|p| (p.time, (p.value - baseline).ln())).collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, ml) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    let (sxy, sxx) =
        pts.iter().fold((0.0, 0.0), |(a, b), p| (a + (p.0 - mt) * (p.1 - ml), b + (p.0 - mt).powi(2)));
    Some(-sxy / sxx)
}

/// Time averages over the samples from `start` on, of the settled surface.
#[derive(Clone, Debug, Serialize)]
pub struct SettledSurface {
    /// Start of the averaging window (s).
    pub window_start: f64,
    pub samples: usize,
    /// kappa R_c averaged over surface particles and samples; R_c the circle through the
    /// surface particle centres.
    pub kappa_rc_mean: f64,
    /// Standard deviation of kappa R_c over the surface particles, averaged over samples.
    pub kappa_rc_spread: f64,
    /// R_c (m).
    pub surface_radius: f64,
    /// Mean interior pressure (Pa) against the Laplace jump sigma/R_c.
    pub interior_pressure: f64,
    pub laplace_pressure: f64,
    pub pressure_error: f64,
    /// Largest particle speed in the window (m/s), and as a capillary number mu |v|/sigma.
    pub max_speed: f64,
    pub capillary_number: f64,
    /// Mean fraction of particles with a neighbour closer than Δs/2 (clumping).
    pub close_pair_fraction: f64,
}

/// The settled surface over the second half of the run.
pub fn settled_surface(samples: &[Sample], sigma: f64, viscosity: f64) -> Option<SettledSurface> {
    let end = samples.last()?.time;
    let window: Vec<&Sample> =
        samples.iter().filter(|s| s.time >= 0.5 * end && s.surface_count > 0).collect();
    if window.is_empty() {
        return None;
    }
    let n = window.len() as f64;
    let mean = |f: fn(&Sample) -> f64| window.iter().map(|s| f(s)).sum::<f64>() / n;
    let surface_radius = mean(|s| s.surface_radius);
    let interior_pressure = mean(|s| s.interior_pressure);
    let laplace_pressure = sigma / surface_radius;
    let max_speed = window.iter().map(|s| s.max_speed).fold(0.0, f64::max);
    Some(SettledSurface {
        window_start: window[0].time,
        samples: window.len(),
        kappa_rc_mean: mean(|s| s.kappa_rc_mean),
        kappa_rc_spread: mean(|s| s.kappa_rc_std),
        surface_radius,
        interior_pressure,
        laplace_pressure,
        pressure_error: interior_pressure / laplace_pressure - 1.0,
        max_speed,
        capillary_number: viscosity * max_speed / sigma,
        close_pair_fraction: mean(|s| s.close_pair_fraction),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn period_and_damping_of_a_damped_cosine() {
        let (period_true, gamma_true, base) = (0.027, 1.3, 2.0e-3);
        let t: Vec<f64> = (0..1000).map(|k| k as f64 * 1.0e-4).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| base + 1.6e-4 * (-gamma_true * t).exp() * (2.0 * PI * t / period_true).cos())
            .collect();
        let peaks = maxima(&t, &y);
        assert_eq!(peaks.len(), 4, "{peaks:?}");
        let p = period(&peaks).unwrap();
        // The damping shifts maxima of e^{-gt} cos(wt) early by atan(g/w)/w, the same for
        // every peak after the first (which sits at t = 0): a 1e-3 relative effect here.
        let shift = (gamma_true / (2.0 * PI / period_true)).atan() / (2.0 * PI / period_true);
        let expected = period_true - shift / 3.0;
        assert!((p / expected - 1.0).abs() < 1e-4, "period {p} vs {expected}");
        let g = damping_rate(&peaks, base).unwrap();
        assert!((g / gamma_true - 1.0).abs() < 0.05, "gamma {g}");
    }

    #[test]
    fn mode_two_amplitude_of_the_paper_ellipse() {
        // The Eq. 33 ellipse (k = 1.0820, semi-axes kR, R/k) has r = R (A + B cos 2phi)^(-1/2);
        // its mode-2 coefficient is 0.0782 R to second order in B/A (computed to 1e-4 R here by
        // a fine, uneven sampling).
        let (radius, k) = (2.0e-3, (2.0 / (0.55 * PI).sin()).sqrt() * (0.275 * PI).sin());
        let mut pts: Vec<(f64, f64)> = (0..400)
            .map(|i| {
                let phi = 2.0 * PI * (i as f64 + 0.3 * (i as f64 * 0.7).sin()) / 400.0 - PI;
                let r = radius / ((phi.cos() / k).powi(2) + (k * phi.sin()).powi(2)).sqrt();
                (phi, r)
            })
            .collect();
        let a2 = fourier_cosine(&mut pts, 2);
        let exact = exact_ellipse_mode(radius, k, 2);
        assert!((a2 - exact).abs() < 1e-6 * radius, "a2 {a2} vs {exact}");
        assert!((a2 / radius - 0.0782).abs() < 1e-3, "a2/R = {}", a2 / radius);
        let a0 = fourier_cosine(&mut pts, 0) / 2.0;
        assert!((a0 / radius - 1.0).abs() < 0.01);
    }

    /// The same coefficient by a very fine even midpoint rule.
    fn exact_ellipse_mode(radius: f64, k: f64, n: i32) -> f64 {
        let m = 200_000;
        (0..m)
            .map(|i| {
                let phi = 2.0 * PI * (i as f64 + 0.5) / m as f64;
                radius / ((phi.cos() / k).powi(2) + (k * phi.sin()).powi(2)).sqrt()
                    * (f64::from(n) * phi).cos()
            })
            .sum::<f64>()
            * (2.0 / m as f64)
    }

    #[test]
    fn first_trough_of_an_overdamped_looking_oscillation() {
        // A strongly damped cosine: no second maximum above the band, one clear trough.
        let (period_true, gamma) = (0.026, 150.0);
        let t: Vec<f64> = (0..300).map(|k| k as f64 * 1.0e-4).collect();
        let y: Vec<f64> =
            t.iter().map(|&t| (-gamma * t).exp() * (2.0 * PI * t / period_true).cos()).collect();
        let trough = first_trough(&t, &y).unwrap();
        // d/dt [e^{-gt} cos(wt)] = 0 gives tan(wt) = -g/w: the trough is at (pi - atan(g/w))/w.
        let w = 2.0 * PI / period_true;
        let expected = (PI - (gamma / w).atan()) / w;
        assert!((trough.time / expected - 1.0).abs() < 1e-3, "{} vs {expected}", trough.time);
        assert!(trough.value < 0.0);
    }

    #[test]
    fn rayleigh_period_of_the_paper() {
        // SPEC.md section 3: 0.02689 s for water, R = 2 mm.
        assert!((rayleigh_period(1000.0, 0.0728, 2.0e-3) - 0.02689).abs() < 5e-6);
    }
}
