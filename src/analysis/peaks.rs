//! Maxima and troughs of a sampled signal, and the period and decay rate they give.

use serde::{Deserialize, Serialize};

/// A maximum of r_x(t).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

/// Decay rate gamma (1/s) from the first trough of a signal released from rest at `y0`: the
/// linear oscillator y0 e^(-gamma t) (cos wt + (gamma/w) sin wt) has its trough at t = pi/w with
/// the value -y0 e^(-gamma pi/w), so gamma = ln(y0 / -trough) / t_trough.
pub fn trough_damping_rate(y0: f64, trough: Peak) -> Option<f64> {
    (y0 > 0.0 && trough.value < 0.0 && trough.time > 0.0).then(|| (y0 / -trough.value).ln() / trough.time)
}

/// Mean spacing of successive maxima (s).
pub fn period(peaks: &[Peak]) -> Option<f64> {
    (peaks.len() >= 2).then(|| (peaks[peaks.len() - 1].time - peaks[0].time) / (peaks.len() - 1) as f64)
}

/// Decay rate gamma (1/s) from a least-squares fit of ln(A_k) against t, A_k = peak - baseline.
pub fn damping_rate(peaks: &[Peak], baseline: f64) -> Option<f64> {
    let pts: Vec<(f64, f64)> =
        peaks.iter().filter(|p| p.value > baseline).map(|p| (p.time, (p.value - baseline).ln())).collect();
    slope(&pts).map(|s| -s)
}

/// Least-squares slope of y against t over (t, y) points; none for fewer than two times.
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mt, my) = (points.iter().map(|p| p.0).sum::<f64>() / n, points.iter().map(|p| p.1).sum::<f64>() / n);
    let (sxy, sxx) =
        points.iter().fold((0.0, 0.0), |(a, b), p| (a + (p.0 - mt) * (p.1 - my), b + (p.0 - mt).powi(2)));
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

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

    /// An oscillation released from rest that loses 90% of its amplitude a period (Oh about
    /// 0.3) has no second maximum above the band of [`maxima`], and its first trough gives
    /// its period and decay rate.
    #[test]
    fn the_first_trough_gives_period_and_damping_of_a_heavily_damped_release() {
        let period_true = 0.08;
        let (w, gamma) = (2.0 * PI / period_true, 10f64.ln() / period_true);
        let t: Vec<f64> = (0..1600).map(|k| k as f64 * 1.0e-4).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 2.4e-4 * (-gamma * t).exp() * ((w * t).cos() + gamma / w * (w * t).sin()))
            .collect();
        assert!(maxima(&t, &y).len() < 2, "the band hides the second maximum");
        let trough = first_trough(&t, &y).unwrap();
        // The parabola through samples 1/800 of a period apart: a relative error of order 1e-5.
        assert!((2.0 * trough.time / period_true - 1.0).abs() < 1e-4, "trough at {}", trough.time);
        let g = trough_damping_rate(y[0], trough).unwrap();
        assert!((g / gamma - 1.0).abs() < 1e-4, "gamma {g} vs {gamma}");
    }
}
