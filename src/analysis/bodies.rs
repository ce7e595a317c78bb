//! What the bodies' validations measure from a run's drops (drops.csv's rows, [`Drop`]): the
//! swing of a drop's shape mode, its joint area, the speed of a retracting sheet's ends, the
//! centroid's acceleration. The exact values they are held to are in [`super::theory`]
//! and [`super::coalescence`]; docs/theory.md section 10 says how each is read.

use super::drops::Drop;
use super::peaks::{self, Peak, slope};

/// Drop 0's shape mode n = `mode` (2, 3 or 4) over time: |c_n| / r_eq at each sample.
fn mode_series(rows: &[Drop], mode: u32) -> (Vec<f64>, Vec<f64>) {
    rows.iter()
        .filter(|d| d.drop == 0)
        .map(|d| {
            let a = match mode {
                2 => d.a2,
                3 => d.a3,
                _ => d.a4,
            };
            (d.time, a)
        })
        .unzip()
}

/// The maxima of drop 0's |a_n|, each placed by the parabola through its sample and the two
/// beside it. |a_n| peaks twice a period; maxima closer than `gap` (a quarter of the exact
/// period serves) are the samples' noise on one swing, and the largest of them is kept.
pub fn mode_maxima(rows: &[Drop], mode: u32, gap: f64) -> Vec<Peak> {
    let (t, a) = mode_series(rows, mode);
    let mut maxima: Vec<Peak> = Vec::new();
    for i in 1..a.len().saturating_sub(1) {
        if a[i] > a[i - 1] && a[i] >= a[i + 1] {
            let curve = a[i - 1] - 2.0 * a[i] + a[i + 1];
            let offset = 0.5 * (a[i - 1] - a[i + 1]) / curve;
            let peak = Peak {
                time: t[i] + offset * 0.5 * (t[i + 1] - t[i - 1]),
                value: a[i] - 0.25 * (a[i - 1] - a[i + 1]) * offset,
            };
            match maxima.last_mut() {
                Some(last) if peak.time - last.time < gap => {
                    if peak.value > last.value {
                        *last = peak;
                    }
                }
                _ => maxima.push(peak),
            }
        }
    }
    maxima
}

/// A mode's swing once it is small: its period (twice the mean spacing of the maxima of
/// |a_n|) and its decay rate (the least-squares slope of their logarithm), over `maxima` of them.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Swing {
    /// s
    pub period: f64,
    /// 1/s
    pub decay_rate: f64,
    pub maxima: usize,
}

/// Drop 0's mode-n swing over its maxima below `below` (the linear range: 0.05 serves); none
/// with fewer than three of them.
pub fn late_swing(rows: &[Drop], mode: u32, gap: f64, below: f64) -> Option<Swing> {
    let late: Vec<Peak> = mode_maxima(rows, mode, gap).into_iter().filter(|m| m.value < below).collect();
    if late.len() < 3 {
        return None;
    }
    Some(Swing {
        period: 2.0 * peaks::period(&late)?,
        decay_rate: peaks::damping_rate(&late, 0.0)?,
        maxima: late.len(),
    })
}

/// The period of a shape released at a maximum of its mode n (a square's mode 4), at the
/// release's own amplitude: twice the time to its next maximum, the first after |a_n| has
/// fallen below half its start (the shape swinging through round).
pub fn first_swing_period(rows: &[Drop], mode: u32, gap: f64) -> Option<f64> {
    let (t, a) = mode_series(rows, mode);
    let (&start, &a0) = (t.first()?, a.first()?);
    let round = t[a.iter().position(|&x| x < 0.5 * a0)?];
    mode_maxima(rows, mode, gap).iter().find(|m| m.time > round).map(|m| 2.0 * (m.time - start))
}

/// The samples' times and the drops' rows at each, in order.
fn by_sample(rows: &[Drop]) -> Vec<&[Drop]> {
    rows.chunk_by(|a, b| a.time == b.time).collect()
}

/// The largest relative change of the drops' joint area from the first sample's.
pub fn area_drift(rows: &[Drop]) -> f64 {
    let areas: Vec<f64> = by_sample(rows).iter().map(|s| s.iter().map(|d| d.area).sum()).collect();
    let first = areas.first().copied().unwrap_or(f64::NAN);
    areas.iter().map(|a| (a / first - 1.0).abs()).fold(0.0, f64::max)
}

/// Drop 0's centroid acceleration (m/s^2): the slope of its mean velocity.
pub fn acceleration(rows: &[Drop]) -> Option<glam::DVec2> {
    let zero: Vec<&Drop> = rows.iter().filter(|d| d.drop == 0).collect();
    let ax = slope(&zero.iter().map(|d| (d.time, d.vx)).collect::<Vec<_>>())?;
    let ay = slope(&zero.iter().map(|d| (d.time, d.vy)).collect::<Vec<_>>())?;
    Some(glam::DVec2::new(ax, ay))
}

/// The speed at which a sheet's two ends close in (m/s), from drop 0's width xmax - xmin: the
/// least-squares slope of half of it, over the samples after each end has moved `travel`.
pub fn end_speed(rows: &[Drop], travel: f64) -> Option<f64> {
    let zero: Vec<&Drop> = rows.iter().filter(|d| d.drop == 0).collect();
    let width0 = zero.first().map(|d| d.xmax - d.xmin)?;
    let late: Vec<(f64, f64)> = zero
        .iter()
        .map(|d| (d.time, 0.5 * (d.xmax - d.xmin)))
        .filter(|&(_, half)| 0.5 * width0 - half >= travel)
        .collect();
    slope(&late).map(|s| -s)
}

/// A sheet's middle is at rest while every particle within a thickness of it moves slower than
/// this fraction of the Taylor-Culick speed: the capillary waves ahead of the rims reach it
/// before the rims do (about 4 ms into the shipped sheet's 8).
pub const SHEET_REST: f64 = 0.05;

/// A straight sheet of `thickness` whose middle is at `centre`, its length along the unit
/// vector `along`.
pub struct Sheet {
    pub centre: glam::DVec2,
    pub along: glam::DVec2,
    pub thickness: f64,
}

impl Sheet {
    /// The momentum along the sheet of the particles (position, velocity, mass) on the half
    /// ahead of the middle (kg m/s per m): -2 sigma t while the middle is at rest (T32).
    pub fn half_momentum(&self, particles: impl Iterator<Item = (glam::DVec2, glam::DVec2, f64)>) -> f64 {
        particles
            .filter(|(x, _, _)| (*x - self.centre).dot(self.along) > 0.0)
            .map(|(_, v, m)| m * v.dot(self.along))
            .sum()
    }

    /// Whether every particle within a thickness of the middle moves along the sheet slower than
    /// [`SHEET_REST`] of the Taylor-Culick speed `culick`.
    pub fn middle_at_rest(
        &self,
        mut particles: impl Iterator<Item = (glam::DVec2, glam::DVec2, f64)>,
        culick: f64,
    ) -> bool {
        particles.all(|(x, v, _)| {
            (x - self.centre).dot(self.along).abs() >= self.thickness
                || v.dot(self.along).abs() < SHEET_REST * culick
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Drop 0 at `t` with modes a_2 = a_4 = `a`, centred at (x, 0) moving at (vx, 0) with width `w`.
    fn row(t: f64, a: f64, x: f64, vx: f64, w: f64) -> Drop {
        Drop {
            time: t,
            drop: 0,
            particles: 100,
            area: 1e-6,
            x,
            y: 0.0,
            vx,
            vy: -9.81 * t,
            r_eq: (1e-6 / std::f64::consts::PI).sqrt(),
            a2: a,
            a3: 0.0,
            a4: a,
            xmin: x - 0.5 * w,
            xmax: x + 0.5 * w,
            ymin: -1e-4,
            ymax: 1e-4,
            wetted_width: None,
            contact_ax: None,
            contact_ay: None,
            contact_bx: None,
            contact_by: None,
            base_width: None,
            height: None,
            contact_angle: None,
        }
    }

    /// A mode swinging as |A e^(-gamma t) cos(2 pi t / T)|, sampled 200 times a period, gives back
    /// T and gamma to the parabola's placement of its maxima (1e-3).
    #[test]
    fn a_damped_swing_gives_back_its_period_and_decay() {
        let (period, gamma) = (4e-3, 50.0);
        let rows: Vec<Drop> = (0..2000)
            .map(|k| {
                let t = k as f64 * period / 200.0;
                let a = 0.2 * (-gamma * t).exp() * (2.0 * std::f64::consts::PI * t / period).cos().abs();
                row(t, a, 0.0, 0.0, 1e-3)
            })
            .collect();
        let s = late_swing(&rows, 4, 0.25 * period, 0.05).unwrap();
        assert!((s.period / period - 1.0).abs() < 1e-3, "{s:?}");
        assert!((s.decay_rate / gamma - 1.0).abs() < 1e-3, "{s:?}");
        assert!(late_swing(&rows, 4, 0.25 * period, 1e-9).is_none(), "no maxima below 1e-9");
        // Damping brings each maximum of e^(-gamma t) |cos(w t)| forward by atan(gamma / w) / w.
        let w = 2.0 * std::f64::consts::PI / period;
        let expected = period - 2.0 * (gamma / w).atan() / w;
        let first = first_swing_period(&rows, 4, 0.25 * period).unwrap();
        assert!((first / expected - 1.0).abs() < 1e-3, "first swing {first}, expected {expected}");
    }

    /// A drop of constant area has no area drift; free fall's vy = -g t gives g; a width closing
    /// at 2V gives V once each end has moved the travel.
    #[test]
    fn area_acceleration_and_end_speed() {
        let rows: Vec<Drop> = (0..100)
            .map(|k| {
                row(k as f64 * 1e-4, 0.0, 0.3 * k as f64 * 1e-4, 0.3, 1e-2 - 2.0 * 0.5 * k as f64 * 1e-4)
            })
            .collect();
        assert_eq!(area_drift(&rows), 0.0);
        assert!((acceleration(&rows).unwrap().y / -9.81 - 1.0).abs() < 1e-12);
        assert!((end_speed(&rows, 1e-3).unwrap() / 0.5 - 1.0).abs() < 1e-9);
        assert!(end_speed(&rows, 1.0).is_none(), "the ends never moved 1 m");
    }
}
