//! The reference for [`theory::MODE2_PERIOD_AMPLITUDE`]: the inviscid 2D drop released from
//! rest at the Eq. 33 ellipse, in potential flow, integrated in time on its boundary, with
//! R = rho = sigma = 1 (Rayleigh's period T0 = 2 pi/sqrt 6).
//!
//! Markers z_j on the boundary carry the velocity potential phi_j. The stream function psi on
//! the boundary follows from Cauchy's formula for the interior limit,
//! W(z0) = (1/(pi i)) PV∮ W(ζ) dζ/(ζ - z0) with W = phi + i psi, by the alternating-point
//! trapezoidal rule (weight 2h on the points an odd number of steps away: spectral for the
//! principal value, Sidi & Israeli 1988), solved for psi in least squares with psi's mean zero.
//! Then u + iv = conj(W_α/z_α), and on a marker moving with the liquid Bernoulli's equation with
//! p = sigma kappa gives Dphi/Dt = |u|^2/2 - kappa. RK4 in time; after each step the Fourier
//! filter exp(-36 (|k|/(N/2))^36) (Hou, Lowengrub & Shelley 1994) removes the sawtooth that
//! the alternating rule leaves undamped.
//!
//! [`theory::MODE2_PERIOD_AMPLITUDE`]: super::theory::MODE2_PERIOD_AMPLITUDE

use super::theory::C;
use super::{maxima, period};
use droplet_systems::particles::packing::stretch;
use glam::DVec2;
use std::f64::consts::{PI, TAU};

/// Markers: 32 resolve the drop to the measured digits (64 give the same period to 1e-7).
const MARKERS: usize = 32;
/// Time step in units of sqrt(rho R^3/sigma): 320 a period (half of it gives the same period).
const DT: f64 = 8e-3;

/// Spectral operations on the markers' periodic data.
struct Boundary {
    /// e^{-2 pi i m/N}
    twiddle: Vec<C>,
}

impl Boundary {
    fn new() -> Self {
        let twiddle = (0..MARKERS)
            .map(|m| {
                let a = -TAU * m as f64 / MARKERS as f64;
                C::new(a.cos(), a.sin())
            })
            .collect();
        Self { twiddle }
    }

    /// f with its Fourier coefficient of wavenumber k (-N/2 <= k < N/2) multiplied by factor(k).
    fn spectral(&self, f: &[C], factor: impl Fn(f64) -> C) -> Vec<C> {
        let n = MARKERS;
        let sum = |k: usize, g: &dyn Fn(usize) -> C| {
            (0..n).fold(C::new(0.0, 0.0), |acc, j| acc + g(j) * self.twiddle[(j * k) % n])
        };
        let coefficients: Vec<C> = (0..n)
            .map(|k| {
                let wavenumber = if 2 * k < n { k as f64 } else { k as f64 - n as f64 };
                sum(k, &|j| f[j]) * factor(wavenumber)
            })
            .collect();
        (0..n).map(|j| sum(j, &|k| coefficients[k].conj()).conj() * (1.0 / n as f64)).collect()
    }

    /// d/dalpha, the Nyquist wavenumber dropped.
    fn derivative(&self, f: &[C]) -> Vec<C> {
        let nyquist = (MARKERS / 2) as f64;
        self.spectral(f, |k| if k.abs() == nyquist { C::new(0.0, 0.0) } else { C::new(0.0, k) })
    }

    fn filter(&self, f: &[C]) -> Vec<C> {
        let half = (MARKERS / 2) as f64;
        self.spectral(f, |k| C::new((-36.0 * (k.abs() / half).powi(36)).exp(), 0.0))
    }

    /// (dz/dt, dphi/dt) on the markers.
    fn rates(&self, z: &[C], phi: &[f64]) -> (Vec<C>, Vec<f64>) {
        let n = MARKERS;
        let za = self.derivative(z);
        let zaa = self.derivative(&za);
        // K_jk = za_k/(z_k - z_j) 2h/(pi i) for k - j odd, zero otherwise.
        let weight = C::new(0.0, -2.0 * (TAU / n as f64) / PI);
        let kernel = |j: usize, k: usize| {
            if (j + n - k) % 2 == 1 { za[k] / (z[k] - z[j]) * weight } else { C::new(0.0, 0.0) }
        };
        // (I - K)(phi + i psi) = 0: i (I - K) psi = K phi - phi, real and imaginary rows, and
        // a last row for mean(psi) = 0 (psi's constant is free).
        let (rows, width) = (2 * n + 1, n + 1);
        let mut a = vec![0.0; rows * width];
        for j in 0..n {
            let mut r = C::new(-phi[j], 0.0);
            for k in 0..n {
                let kjk = kernel(j, k);
                r += kjk * phi[k];
                let delta = if j == k { 1.0 } else { 0.0 };
                let entry = C::new(0.0, 1.0) * (C::new(delta, 0.0) - kjk);
                a[j * width + k] = entry.re;
                a[(n + j) * width + k] = entry.im;
            }
            a[j * width + n] = r.re;
            a[(n + j) * width + n] = r.im;
        }
        a[2 * n * width..2 * n * width + n].fill(1.0);
        let psi = least_squares(&mut a, rows, n);
        let w: Vec<C> = phi.iter().zip(&psi).map(|(&p, &q)| C::new(p, q)).collect();
        let wa = self.derivative(&w);
        let u: Vec<C> = wa.iter().zip(&za).map(|(&wa, &za)| (wa / za).conj()).collect();
        let dphi = (0..n)
            .map(|j| {
                let kappa = (za[j].conj() * zaa[j]).im / za[j].norm().powi(3);
                0.5 * u[j].norm().powi(2) - kappa
            })
            .collect();
        (u, dphi)
    }

    /// a_2 = (1/pi) ∮ r cos(2 theta) dtheta over the boundary.
    fn mode2(&self, z: &[C]) -> f64 {
        let za = self.derivative(z);
        let h = TAU / MARKERS as f64;
        z.iter()
            .zip(&za)
            .map(|(&z, &za)| z.norm() * (2.0 * z.im.atan2(z.re)).cos() * (za / z).im)
            .sum::<f64>()
            * h
            / PI
    }
}

/// Householder least squares of rows x cols equations: `augmented` is row-major with the
/// right-hand side as its last column (overwritten).
fn least_squares(augmented: &mut [f64], rows: usize, cols: usize) -> Vec<f64> {
    let width = cols + 1;
    let a = augmented;
    for j in 0..cols {
        let norm = (j..rows).map(|i| a[i * width + j].powi(2)).sum::<f64>().sqrt();
        let alpha = if a[j * width + j] > 0.0 { -norm } else { norm };
        let mut v: Vec<f64> = (j..rows).map(|i| a[i * width + j]).collect();
        v[0] -= alpha;
        let vv: f64 = v.iter().map(|x| x * x).sum();
        for col in j..width {
            let dot: f64 = (j..rows).map(|i| v[i - j] * a[i * width + col]).sum();
            for i in j..rows {
                a[i * width + col] -= 2.0 * dot / vv * v[i - j];
            }
        }
    }
    let mut x = vec![0.0; cols];
    for j in (0..cols).rev() {
        let s: f64 = (j + 1..cols).map(|k| a[j * width + k] * x[k]).sum();
        x[j] = (a[j * width + cols] - s) / a[j * width + j];
    }
    x
}

/// T/T0 - 1 of the drop released from rest at the Eq. 33 stretch theta: the mean spacing of
/// the maxima of a_2 over `periods` periods, as a run's summary measures it.
pub(super) fn released_period_shift(theta: f64, periods: f64) -> f64 {
    let boundary = Boundary::new();
    let mut circle: Vec<DVec2> =
        (0..MARKERS).map(|j| DVec2::from_angle(TAU * j as f64 / MARKERS as f64)).collect();
    stretch(&mut circle, theta);
    let mut z: Vec<C> = circle.iter().map(|p| C::new(p.x, p.y)).collect();
    let mut phi = vec![0.0; MARKERS];
    let t0 = TAU / 6f64.sqrt();
    let steps = (periods * t0 / DT) as usize;
    let (mut times, mut a2) = (Vec::with_capacity(steps + 1), Vec::with_capacity(steps + 1));
    let shifted = |z: &[C], phi: &[f64], rate: &(Vec<C>, Vec<f64>), tau: f64| -> (Vec<C>, Vec<f64>) {
        (
            z.iter().zip(&rate.0).map(|(&z, &u)| z + u * tau).collect(),
            phi.iter().zip(&rate.1).map(|(&p, &f)| p + f * tau).collect(),
        )
    };
    for step in 0..=steps {
        times.push(step as f64 * DT);
        a2.push(boundary.mode2(&z));
        let k1 = boundary.rates(&z, &phi);
        let (z2, p2) = shifted(&z, &phi, &k1, 0.5 * DT);
        let k2 = boundary.rates(&z2, &p2);
        let (z3, p3) = shifted(&z, &phi, &k2, 0.5 * DT);
        let k3 = boundary.rates(&z3, &p3);
        let (z4, p4) = shifted(&z, &phi, &k3, DT);
        let k4 = boundary.rates(&z4, &p4);
        let mean_rate = (
            (0..MARKERS).map(|j| (k1.0[j] + (k2.0[j] + k3.0[j]) * 2.0 + k4.0[j]) * (1.0 / 6.0)).collect(),
            (0..MARKERS).map(|j| (k1.1[j] + 2.0 * (k2.1[j] + k3.1[j]) + k4.1[j]) / 6.0).collect(),
        );
        let (zn, pn) = shifted(&z, &phi, &mean_rate, DT);
        z = boundary.filter(&zn);
        phi = boundary
            .filter(&pn.iter().map(|&p| C::new(p, 0.0)).collect::<Vec<_>>())
            .iter()
            .map(|c| c.re)
            .collect();
    }
    period(&maxima(&times, &a2)).expect("a released drop oscillates") / t0 - 1.0
}

#[cfg(test)]
mod tests {
    use super::super::theory::{MODE2_PERIOD_AMPLITUDE, stretch_amplitude};
    use super::*;

    /// Releases at theta = 0.51, 0.52 and 0.55 pi (eps = 0.016, 0.031, 0.079) over 20 periods.
    #[test]
    fn the_mode2_period_lengthens_with_the_square_of_the_release_amplitude() {
        let runs: Vec<(f64, f64)> = [0.51, 0.52, 0.55]
            .iter()
            .map(|&fraction| {
                let eps = stretch_amplitude(fraction * PI);
                (eps * eps, released_period_shift(fraction * PI, 20.0))
            })
            .collect();
        // The two smallest releases extrapolated to eps = 0: Rayleigh's period. 1e-5: the eps^4
        // term is 3e-7 there, and a wrong operator or time step shifts it by far more.
        let ((e1, s1), (e2, s2)) = (runs[0], runs[1]);
        let linear_limit = s1 - e1 * (s2 - s1) / (e2 - e1);
        assert!(linear_limit.abs() < 1e-5, "T(eps -> 0)/T0 - 1 = {linear_limit:e}");
        // 1%: the constant is one number for all three; the eps^4 term moves it by 0.8%.
        for (e, shift) in runs {
            let c = shift / e;
            assert!(
                (c / MODE2_PERIOD_AMPLITUDE - 1.0).abs() < 0.01,
                "eps^2 {e:.3e}: T/T0 - 1 = {shift:.4e}, c {c:.4}"
            );
        }
    }
}
