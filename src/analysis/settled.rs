//! The settled surface of a droplet started circular: time averages over the second half
//! of the run of curvature, radius, interior pressure and spurious speed.

use super::Sample;
use serde::{Deserialize, Serialize};

/// Time averages over the samples from `start` on, of the settled surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
