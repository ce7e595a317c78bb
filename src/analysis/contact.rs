//! A drop on a wall as a run measures it (docs/theory.md section 3, Walls): its contact points,
//! base width, height and contact angle, from its particles and the wall particles beside them.
//!
//! The wall's face is taken as flat where the drop touches it: its normal n is across the line
//! that best fits the drop's wetted particles (those within the drop link of a wall
//! particle), and it lies half a row beyond the wall's outer particles, as the
//! liquid's outline lies half a row beyond its own. On each side, a circle fitted to the
//! drop's free-surface particles near the contact line (above the first row, within half the
//! distance from the outermost wetted particle to the drop's top, and within the capillary
//! length under gravity, over which the meniscus bends away from a circle; each point half a
//! spacing or more inside the circle dropped), widened by the half row to the outline,
//! meets the face at the contact point, and its angle there, inside the liquid, is the contact
//! angle: cos(theta) = -d / R for a centre d above the face. The wetted width, the extent of
//! the wetted particles along the face and a half row at each end, needs no circle: it is an
//! impact's spreading diameter while the drop is no cap.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Where and how a drop meets a wall.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// The two contact points on the face (m), in the order of the face's tangent perp(n).
    pub a: DVec2,
    pub b: DVec2,
    /// |b - a| (m).
    pub base_width: f64,
    /// The outline's greatest distance from the face (m).
    pub height: f64,
    /// The contact angle at a and at b (degrees, inside the liquid).
    pub angle_a: f64,
    pub angle_b: f64,
}

impl Contact {
    /// The mean of the two angles (degrees).
    pub fn angle(&self) -> f64 {
        0.5 * (self.angle_a + self.angle_b)
    }
}

/// How a drop touches a wall: how wide it wets it, and its contact where its surface near
/// both contact lines fits a circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Touch {
    /// The wetted particles' extent along the face and a half row at each end (m).
    pub wetted_width: f64,
    pub contact: Option<Contact>,
}

/// The drop of particles `members` of the liquid particles at `x` (surface flags `surface`)
/// on the wall particles at `walls`, particle j >= x.len() of the neighbour `candidates` of
/// each (a superset of those within the drop link) being wall particle j - x.len(), `spacing`
/// apart, under gravity of capillary length `capillary_length` (infinite without): `None` if
/// it touches no wall; its contact `None` if its surface near a contact line has too few
/// particles for a circle.
pub fn measure<'a>(
    members: &[usize],
    x: &[DVec2],
    walls: &[DVec2],
    surface: &[bool],
    candidates: &dyn Fn(usize) -> &'a [u32],
    spacing: f64,
    capillary_length: f64,
) -> Option<Touch> {
    let link = super::drops::LINK_SPACINGS * spacing;
    let n = x.len();
    let near = |i: usize| {
        let walls_of_i = candidates(i).iter().filter_map(move |&j| walls.get((j as usize).checked_sub(n)?));
        walls_of_i.copied().filter(move |w| (x[i] - *w).length() < link)
    };
    let wetted: Vec<usize> = members.iter().copied().filter(|&i| near(i).next().is_some()).collect();
    let normal = face_normal(&wetted.iter().map(|&i| x[i]).collect::<Vec<_>>(), members, x)?;
    let t = normal.perp();
    let outer = wetted.iter().flat_map(|&i| near(i)).map(|w| w.dot(normal)).fold(f64::NEG_INFINITY, f64::max);
    let face = outer + 0.5 * spacing;
    let top = members.iter().map(|&i| x[i].dot(normal)).fold(f64::NEG_INFINITY, f64::max);
    let height = top - face + 0.5 * spacing;
    let along = |i: &usize| x[*i].dot(t);
    let lo = *wetted.iter().min_by(|a, b| along(a).total_cmp(&along(b)))?;
    let hi = *wetted.iter().max_by(|a, b| along(a).total_cmp(&along(b)))?;
    let apex = *members.iter().max_by(|&&a, &&b| x[a].dot(normal).total_cmp(&x[b].dot(normal)))?;
    let side = |edge: usize, outward: f64| -> Option<(DVec2, f64)> {
        let window = (0.5 * (x[apex] - x[edge]).length()).min(capillary_length);
        let mut fit: Vec<DVec2> = members
            .iter()
            .map(|&i| x[i])
            .zip(members.iter().map(|&i| surface[i]))
            .filter(|&(p, s)| s && p.dot(normal) - face > spacing && (p - x[edge]).length() < window)
            .map(|(p, _)| p)
            .collect();
        let (centre, r) = fit_outline(&mut fit, spacing)?;
        let radius = r + 0.5 * spacing;
        let d = centre.dot(normal) - face;
        let half_chord = (radius * radius - d * d).max(0.0).sqrt();
        let point = centre - d * normal + outward * half_chord * t;
        Some((point, (-d / radius).clamp(-1.0, 1.0).acos().to_degrees()))
    };
    let contact = side(lo, -1.0).zip(side(hi, 1.0)).map(|((a, angle_a), (b, angle_b))| Contact {
        a,
        b,
        base_width: (b - a).length(),
        height,
        angle_a,
        angle_b,
    });
    Some(Touch { wetted_width: along(&hi) - along(&lo) + spacing, contact })
}

/// The unit normal of the face under the wetted particles at `p`, towards the drop's particles
/// `members`: across the line that fits them best (their principal axis), since the liquid's
/// row along a flat face lies on a line; `None` for fewer than two. The mean direction from
/// the wall particles to them tilts by as much as 3 degrees where the links at the base's two
/// ends differ, which a 3 mm base turns into a 0.15 mm error in the height.
fn face_normal(p: &[DVec2], members: &[usize], x: &[DVec2]) -> Option<DVec2> {
    if p.len() < 2 {
        return None;
    }
    let mean = p.iter().sum::<DVec2>() / p.len() as f64;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for q in p {
        let d = *q - mean;
        (sxx, sxy, syy) = (sxx + d.x * d.x, sxy + d.x * d.y, syy + d.y * d.y);
    }
    // The principal axis of the scatter [[sxx, sxy], [sxy, syy]] is at half the angle atan2(2 sxy, sxx - syy).
    let along = DVec2::from_angle(0.5 * (2.0 * sxy).atan2(sxx - syy));
    let centroid = members.iter().map(|&i| x[i]).sum::<DVec2>() / members.len() as f64;
    let normal = along.perp();
    Some(if (centroid - mean).dot(normal) >= 0.0 { normal } else { -normal })
}

/// The circle of the outline through points `p`: [`fit_circle`], refitted without the point
/// furthest inside it while one lies half a spacing or more inside. A particle flagged as
/// surface under the outermost row, on the flat arc of a 30 degree drop, turned its angle to
/// 88 degrees.
fn fit_outline(p: &mut Vec<DVec2>, spacing: f64) -> Option<(DVec2, f64)> {
    loop {
        let (centre, r) = fit_circle(p)?;
        let inside = |q: &DVec2| r - (*q - centre).length();
        let (k, depth) =
            p.iter().map(inside).enumerate().max_by(|a, b| a.1.total_cmp(&b.1)).expect("three points");
        if depth < 0.5 * spacing || p.len() == 3 {
            return Some((centre, r));
        }
        p.swap_remove(k);
    }
}

/// The circle through points `p` in the least-squares sense of x^2 + y^2 = 2 c.x + k (Kasa's
/// algebraic fit: exact for points on a circle): its centre and radius; `None` for fewer than
/// three points or points on a line.
fn fit_circle(p: &[DVec2]) -> Option<(DVec2, f64)> {
    if p.len() < 3 {
        return None;
    }
    // Centred on the points' mean, for the conditioning of the normal equations.
    let mean = p.iter().sum::<DVec2>() / p.len() as f64;
    let (mut sxx, mut sxy, mut syy, mut sxz, mut syz) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for q in p {
        let d = *q - mean;
        let z = d.length_squared();
        (sxx, sxy, syy, sxz, syz) =
            (sxx + d.x * d.x, sxy + d.x * d.y, syy + d.y * d.y, sxz + d.x * z, syz + d.y * z);
    }
    let det = sxx * syy - sxy * sxy;
    if det.abs() <= 1e-12 * (sxx * syy).max(f64::MIN_POSITIVE) {
        return None;
    }
    let c = DVec2::new(syy * sxz - sxy * syz, sxx * syz - sxy * sxz) / (2.0 * det);
    let r2 =
        c.length_squared() + p.iter().map(|q| (*q - mean).length_squared()).sum::<f64>() / p.len() as f64;
    Some((mean + c, r2.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DX: f64 = 1.0e-5;
    const RADIUS: f64 = 1.0e-3;

    /// A cap of radius RADIUS at angle theta on a floor of three lattice rows, its particles in
    /// rows DX apart with the outermost of each on the arc of RADIUS - DX/2, flagged as surface:
    /// the particles, their flags and the wall particles.
    fn cap(theta: f64) -> (Vec<DVec2>, Vec<bool>, Vec<DVec2>) {
        let centre = DVec2::new(0.0, -RADIUS * theta.cos());
        let walls = (-400..=400)
            .flat_map(|i| (0..3).map(move |j| DVec2::new(i as f64 * DX, -(j as f64 + 0.5) * DX)))
            .collect();
        let (mut x, mut surface) = (Vec::new(), Vec::new());
        for row in 0.. {
            let y = (row as f64 + 0.5) * DX;
            if y > RADIUS * (1.0 - theta.cos()) {
                break;
            }
            let half = ((RADIUS - 0.5 * DX).powi(2) - (y - centre.y).powi(2)).max(0.0).sqrt();
            let count = (2.0 * half / DX).floor() as i64;
            for k in 0..=count {
                x.push(DVec2::new(-half + k as f64 * 2.0 * half / count.max(1) as f64, y));
                surface.push(k == 0 || k == count);
            }
        }
        (x, surface, walls)
    }

    fn measure_all(x: &[DVec2], surface: &[bool], walls: &[DVec2]) -> Contact {
        let all: Vec<u32> = (0..(x.len() + walls.len()) as u32).collect();
        let members: Vec<usize> = (0..x.len()).collect();
        let touch = measure(&members, x, walls, surface, &|_| all.as_slice(), DX, f64::INFINITY);
        touch.and_then(|t| t.contact).expect("a contact")
    }

    /// The cap reads back theta, the base 2 R sin(theta) and the height R (1 - cos theta).
    #[test]
    fn a_cap_on_a_floor_reads_back_its_angle_base_and_height() {
        for theta_deg in [30.0_f64, 60.0, 90.0, 120.0, 150.0] {
            let theta = theta_deg.to_radians();
            let (x, surface, walls) = cap(theta);
            let c = measure_all(&x, &surface, &walls);
            // The rows quantise the outline's height to a row and the fit's points lie on the arc to 1e-9.
            assert!((c.angle() - theta_deg).abs() < 1.0, "theta {theta_deg}: {}", c.angle());
            let base = 2.0 * RADIUS * theta.sin();
            assert!(
                (c.base_width - base).abs() < 2.0 * DX,
                "theta {theta_deg}: base {} against {base}",
                c.base_width
            );
            let height = RADIUS * (1.0 - theta.cos());
            assert!(
                (c.height - height).abs() < DX,
                "theta {theta_deg}: height {} against {height}",
                c.height
            );
        }
    }

    /// The wetted width is the cap's base to the bottom row's offset: that row sits half a row
    /// above the face, where the outline's chord is DX cot(theta/2) - DX shorter (longer above
    /// 90 degrees), within the row's DX quantisation.
    #[test]
    fn the_wetted_width_is_the_base_of_the_bottom_row() {
        for theta_deg in [30.0_f64, 60.0, 90.0, 120.0, 150.0] {
            let theta = theta_deg.to_radians();
            let (x, surface, walls) = cap(theta);
            let all: Vec<u32> = (0..(x.len() + walls.len()) as u32).collect();
            let members: Vec<usize> = (0..x.len()).collect();
            let touch = measure(&members, &x, &walls, &surface, &|_| all.as_slice(), DX, f64::INFINITY);
            let width = touch.expect("a touch").wetted_width;
            let expected = 2.0 * RADIUS * theta.sin() - DX * (1.0 / (0.5 * theta).tan() - 1.0);
            assert!((width - expected).abs() < 0.1 * DX, "theta {theta_deg}: {width} against {expected}");
        }
    }

    /// A particle flagged as surface 0.8 DX inside the outline, four rows up near each contact
    /// line, leaves the angle within a degree: the fit drops it.
    #[test]
    fn a_surface_particle_under_the_outline_does_not_move_the_angle() {
        for theta_deg in [30.0_f64, 60.0, 120.0, 150.0] {
            let theta = theta_deg.to_radians();
            let (mut x, mut surface, walls) = cap(theta);
            let centre = DVec2::new(0.0, -RADIUS * theta.cos());
            let y = 4.5 * DX;
            let half = ((RADIUS - 0.5 * DX).powi(2) - (y - centre.y).powi(2)).sqrt();
            for side in [-1.0, 1.0] {
                let outline = DVec2::new(side * half, y);
                x.push(outline - 0.8 * DX * (outline - centre).normalize());
                surface.push(true);
            }
            let c = measure_all(&x, &surface, &walls);
            assert!((c.angle() - theta_deg).abs() < 1.0, "theta {theta_deg}: {}", c.angle());
        }
    }

    /// A drop away from every wall has no contact.
    #[test]
    fn a_free_drop_has_none() {
        let x = vec![DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0), DVec2::new(0.5, 2.0)];
        let all = [0, 1, 2, 3];
        assert_eq!(
            measure(&[0, 1, 2], &x, &[DVec2::ZERO], &[true; 3], &|_| all.as_slice(), 0.1, f64::INFINITY),
            None
        );
    }
}
