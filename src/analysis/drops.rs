//! Drops as the run sees them: the particles' connected components, two particles linked when
//! closer than [`LINK_SPACINGS`] Δs, and each drop's area, centroid, mean velocity,
//! equivalent radius, shape modes and bounding box, and on a wall its contact (one row of
//! drops.csv).

use super::contact;
use droplet_systems::particles::drops::Drops;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

pub use droplet_systems::particles::drops::LINK_SPACINGS;

/// One drop at one sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drop {
    pub time: f64,
    /// Its rank among the sample's drops, largest first (ties by centroid x, then y).
    pub drop: usize,
    pub particles: usize,
    /// sum of m / rho over its particles (m^2).
    pub area: f64,
    /// Centroid (m).
    pub x: f64,
    pub y: f64,
    /// Mean velocity (m/s).
    pub vx: f64,
    pub vy: f64,
    /// sqrt(area / pi) (m).
    pub r_eq: f64,
    /// |c_n| / r_eq of the surface radius about the centroid, r(phi) = sum_n c_n e^(i n phi).
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    /// Bounding box of the particle centres (m).
    pub xmin: f64,
    pub xmax: f64,
    pub ymin: f64,
    pub ymax: f64,
    /// On a wall ([`contact`]): how wide it wets it (m); its contact points (m), base width
    /// (m), height (m) and contact angle (degrees, the mean of its two sides'), where its
    /// surface fits a circle at both contact lines. Empty off every wall.
    pub wetted_width: Option<f64>,
    pub contact_ax: Option<f64>,
    pub contact_ay: Option<f64>,
    pub contact_bx: Option<f64>,
    pub contact_by: Option<f64>,
    pub base_width: Option<f64>,
    pub height: Option<f64>,
    pub contact_angle: Option<f64>,
}

/// The particle state the drops are found from, in the engine's storage order.
pub struct Particles<'a> {
    pub x: &'a [DVec2],
    pub v: &'a [DVec2],
    /// m / rho (m^2)
    pub area: &'a [f64],
    pub surface: &'a [bool],
    /// The wall particles, particle x.len() + k of the candidates being wall particle k.
    pub walls: &'a [DVec2],
    /// Candidate neighbours of each particle (a superset of those within the link distance).
    pub candidates: &'a dyn Fn(usize) -> &'a [u32],
    /// sqrt(sigma / (rho |g|)) (m), infinite without a body force: how far from a contact
    /// line its meniscus is a circle ([`contact::measure`]).
    pub capillary_length: f64,
}

/// The drop label of every particle (0 the largest drop) and the drops, at `time`.
pub fn find(p: &Particles, spacing: f64, time: f64) -> (Vec<usize>, Vec<Drop>) {
    let mut components = Drops::default();
    components.find(p.x.len(), |i| p.x[i], p.candidates, LINK_SPACINGS * spacing);
    let mut members = vec![Vec::new(); components.particles.len()];
    for (i, &label) in components.label.iter().enumerate() {
        members[label as usize].push(i);
    }
    let mut drops: Vec<(Drop, Vec<usize>)> =
        members.into_iter().map(|m| (measure(p, &m, spacing, time), m)).collect();
    drops.sort_by(|(a, _), (b, _)| {
        b.particles.cmp(&a.particles).then(a.x.total_cmp(&b.x)).then(a.y.total_cmp(&b.y))
    });
    let mut label = vec![0; p.x.len()];
    for (k, (drop, m)) in drops.iter_mut().enumerate() {
        drop.drop = k;
        for &i in m.iter() {
            label[i] = k;
        }
    }
    (label, drops.into_iter().map(|(d, _)| d).collect())
}

/// The measures of the drop of particles `m`.
fn measure(p: &Particles, m: &[usize], spacing: f64, time: f64) -> Drop {
    let area: f64 = m.iter().map(|&i| p.area[i]).sum();
    let centroid = m.iter().map(|&i| p.area[i] * p.x[i]).sum::<DVec2>() / area;
    let velocity = m.iter().map(|&i| p.v[i]).sum::<DVec2>() / m.len() as f64;
    let (lo, hi) = m
        .iter()
        .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &i| (lo.min(p.x[i]), hi.max(p.x[i])));
    let r_eq = (area / PI).sqrt();
    let mut polar: Vec<(f64, f64)> = m
        .iter()
        .filter(|&&i| p.surface[i])
        .map(|&i| {
            let d = p.x[i] - centroid;
            (d.y.atan2(d.x), d.length())
        })
        .collect();
    polar.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mode = |n: u32| fourier_magnitude(&polar, n) / r_eq;
    let touch = contact::measure(m, p.x, p.walls, p.surface, p.candidates, spacing, p.capillary_length);
    let contact = touch.and_then(|t| t.contact);
    Drop {
        time,
        drop: 0,
        particles: m.len(),
        area,
        x: centroid.x,
        y: centroid.y,
        vx: velocity.x,
        vy: velocity.y,
        r_eq,
        a2: mode(2),
        a3: mode(3),
        a4: mode(4),
        xmin: lo.x,
        xmax: hi.x,
        ymin: lo.y,
        ymax: hi.y,
        wetted_width: touch.map(|t| t.wetted_width),
        contact_ax: contact.map(|c| c.a.x),
        contact_ay: contact.map(|c| c.a.y),
        contact_bx: contact.map(|c| c.b.x),
        contact_by: contact.map(|c| c.b.y),
        base_width: contact.map(|c| c.base_width),
        height: contact.map(|c| c.height),
        contact_angle: contact.map(|c| c.angle()),
    }
}

/// |c_n| = |(1/pi) int r(phi) e^(-i n phi) dphi| of a closed curve sampled at (phi, r) points
/// sorted by angle, by the trapezoid rule (the points need not be evenly spaced); zero for
/// fewer than three points.
pub fn fourier_magnitude(sorted: &[(f64, f64)], n: u32) -> f64 {
    let k = sorted.len();
    if k < 3 {
        return 0.0;
    }
    let (mut re, mut im) = (0.0, 0.0);
    for i in 0..k {
        let (phi, r) = sorted[i];
        let width = 0.5 * (sorted[(i + 1) % k].0 - sorted[(i + k - 1) % k].0).rem_euclid(2.0 * PI);
        let (s, c) = (f64::from(n) * phi).sin_cos();
        re += r * c * width;
        im += r * s * width;
    }
    re.hypot(im) / PI
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two lattice squares a row apart are two drops; touching, one. Their areas, centroids and
    /// velocities are the members'.
    #[test]
    fn components_split_at_a_row_of_air() {
        let dx = 1.0;
        let square = |x0: f64, n: usize| -> Vec<DVec2> {
            (0..n * n).map(|k| DVec2::new(x0 + (k % n) as f64 * dx, (k / n) as f64 * dx)).collect()
        };
        for (gap, count) in [(2.0, 2), (1.0, 1)] {
            let mut x = square(0.0, 6);
            x.extend(square(5.0 + gap, 4));
            let v: Vec<DVec2> = (0..x.len()).map(|i| if i < 36 { DVec2::X } else { -DVec2::Y }).collect();
            let area = vec![1.0; x.len()];
            let surface = vec![true; x.len()];
            let all: Vec<u32> = (0..x.len() as u32).collect();
            let candidates = |_: usize| all.as_slice();
            let p = Particles {
                x: &x,
                v: &v,
                area: &area,
                surface: &surface,
                walls: &[],
                candidates: &candidates,
                capillary_length: f64::INFINITY,
            };
            let (label, drops) = find(&p, dx, 0.5);
            assert_eq!(drops.len(), count, "gap {gap}");
            if count == 2 {
                assert_eq!((drops[0].particles, drops[1].particles), (36, 16));
                assert_eq!((drops[0].x, drops[0].y, drops[0].vx), (2.5, 2.5, 1.0));
                assert_eq!((drops[1].x, drops[1].vy), (5.0 + gap + 1.5, -1.0));
                assert_eq!((label[0], label[40]), (0, 1));
                assert_eq!(drops[1].area, 16.0);
            }
        }
    }

    /// The magnitude of r = R (1 + e cos 3(phi - 0.4)) sampled unevenly is e R in mode 3 and
    /// nothing in modes 2 and 4.
    #[test]
    fn fourier_magnitude_reads_a_turned_mode() {
        let (r0, e) = (2.0, 0.05);
        let pts: Vec<(f64, f64)> = (0..500)
            .map(|i| {
                let phi = -PI + 2.0 * PI * (i as f64 + 0.3 * (0.7 * i as f64).sin()) / 500.0;
                (phi, r0 * (1.0 + e * (3.0 * (phi - 0.4)).cos()))
            })
            .collect();
        // Trapezoid rule on 500 uneven points: within 1e-4 of e R.
        assert!((fourier_magnitude(&pts, 3) - e * r0).abs() < 1e-4 * r0);
        assert!(fourier_magnitude(&pts, 2) < 1e-4 * r0 && fourier_magnitude(&pts, 4) < 1e-4 * r0);
    }
}
