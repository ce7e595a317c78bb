//! Measured quantities of docs/theory.md section 4 from a run's samples: the sample itself, the
//! theory it is compared with, the mode-2 Fourier amplitude of the surface; oscillation
//! period and damping from maxima ([`peaks`]); the settled surface ([`settled`]); the exact
//! linear theory of a viscous 2D drop (docs/theory.md section 8, [`theory`]); Hopper's exact
//! coalescence and the neck a run's particles give ([`coalescence`]); what the bodies'
//! validations read from the drops ([`bodies`]); the exact 2D sessile drop ([`sessile`]); a
//! pool's pressure and a drop's impact on a wall ([`walls`]).

pub mod bodies;
pub mod coalescence;
pub mod contact;
pub mod drops;
mod peaks;
#[cfg(test)]
mod potential_drop;
pub mod sessile;
mod settled;
pub mod theory;
pub mod walls;

pub use peaks::{Peak, damping_rate, first_trough, maxima, period, slope, trough_damping_rate};
pub use settled::{SettledSurface, settled_surface};

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One row of timeseries.csv: the state at a sample time.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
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
    /// max |rho/rho0 - 1| over the particles.
    pub max_density_deviation: f64,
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
    /// How many drops the particles form ([`drops`]).
    pub drops: usize,
    /// Total momentum (kg m/s per metre of depth).
    pub momentum_x: f64,
    pub momentum_y: f64,
    /// Angular momentum about the centre of mass (kg m^2/s per metre of depth).
    pub angular_momentum: f64,
    /// The force the walls exert on the liquid in the last step (N per metre of depth); zero
    /// with none.
    pub wall_force_x: f64,
    pub wall_force_y: f64,
    /// The surface tension model's net force on the liquid in the last step (N per metre of
    /// depth): at rest it and the walls' hold the weight; on a free drop, the model's
    /// momentum error.
    pub surface_force_x: f64,
    pub surface_force_y: f64,
}

/// Eq. 34: T = 2 pi sqrt(rho R^3 / (6 sigma)), the 2D mode-2 period (s).
pub fn rayleigh_period(density: f64, sigma: f64, radius: f64) -> f64 {
    2.0 * PI * (density * radius.powi(3) / (6.0 * sigma)).sqrt()
}
/// Viscous decay rate of mode 2 in the weak-viscosity limit, gamma = 2 n (n - 1) nu / R^2
/// = 4 nu / R^2 (docs/theory.md section 3) (1/s), for nu in m^2/s and R in m.
pub fn viscous_damping_rate(kinematic_viscosity: f64, radius: f64) -> f64 {
    4.0 * kinematic_viscosity / (radius * radius)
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
#[cfg(test)]
mod tests {
    use super::*;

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
    fn rayleigh_period_of_the_paper() {
        // docs/theory.md section 3: 0.02689 s for water, R = 2 mm.
        assert!((rayleigh_period(1000.0, 0.0728, 2.0e-3) - 0.02689).abs() < 5e-6);
    }
}
