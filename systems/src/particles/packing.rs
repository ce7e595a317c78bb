//! Initial particle layouts of the paper: the ring packing (Eqs. 30, 31) and the
//! area-preserving stretch of the oscillating droplet (Eq. 33).

use glam::DVec2;
use std::f64::consts::PI;

/// Rings b = 0..rings-1 at radius b Δs with Δs = radius/(rings - 1); ring 0 is one particle,
/// ring b > 0 holds 6b evenly spaced from angle 0 (Eqs. 30, 31). N = 1 + 3 rings (rings - 1).
pub fn ring_packing(radius: f64, rings: usize) -> Vec<DVec2> {
    let spacing = radius / (rings - 1) as f64;
    let mut x = vec![DVec2::ZERO];
    for b in 1..rings {
        let count = 6 * b;
        let r = b as f64 * spacing;
        x.extend((0..count).map(|k| r * DVec2::from_angle(2.0 * PI * k as f64 / count as f64)));
    }
    x
}

/// Area per particle of the ring packing, V0 = pi (R + Δs/2)^2 / N (docs/theory.md section 2):
/// the outer ring's particles fill out to half a spacing beyond their centres.
pub fn ring_area_per_particle(radius: f64, spacing: f64, count: usize) -> f64 {
    PI * (radius + 0.5 * spacing).powi(2) / count as f64
}

/// Eq. 33: x* = sqrt(2/sin theta) x sin(theta/2), y* = sqrt(2/sin theta) y cos(theta/2).
/// The map has determinant 1, so it preserves area.
pub fn stretch(points: &mut [DVec2], theta: f64) {
    let scale = (2.0 / theta.sin()).sqrt();
    let factor = DVec2::new(scale * (0.5 * theta).sin(), scale * (0.5 * theta).cos());
    for p in points {
        *p *= factor;
    }
}

/// The order that visits `points` along a Z-order (Morton) curve through cells of size
/// `cell`: neighbours in space become neighbours in memory.
pub fn spatial_order(points: &[DVec2], cell: f64) -> Vec<usize> {
    let lo = points.iter().fold(DVec2::splat(f64::INFINITY), |a, p| a.min(*p));
    let key = |p: DVec2| {
        let c = ((p - lo) / cell).as_uvec2();
        spread_bits(c.x) | (spread_bits(c.y) << 1)
    };
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by_key(|&i| (key(points[i]), i));
    order
}

/// The bits of `v` at the even positions of a u64.
fn spread_bits(v: u32) -> u64 {
    let mut x = u64::from(v);
    x = (x | (x << 16)) & 0x0000_ffff_0000_ffff;
    x = (x | (x << 8)) & 0x00ff_00ff_00ff_00ff;
    x = (x | (x << 4)) & 0x0f0f_0f0f_0f0f_0f0f;
    x = (x | (x << 2)) & 0x3333_3333_3333_3333;
    (x | (x << 1)) & 0x5555_5555_5555_5555
}
