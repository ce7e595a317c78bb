//! Scenes of bodies: circles, ellipses, rectangles and polygons of liquid, each filled by the
//! scene's one hexagonal lattice, optionally moving (docs/scenes.md, Bodies).
//!
//! Every body samples the same lattice: rows [`ROW`] Δs apart, points [`PITCH`] Δs apart
//! along a row, every other row shifted by half a pitch and no point on either axis
//! ([`lattice_point`]), so that a particle stands for the cell
//! PITCH x ROW = Δs^2 around it and every particle has the one mass rho0 Δs^2. Hexagonal, not
//! square: a square lattice is no state of rest of the pressure forces, and a lattice-filled
//! circle at rest turned into particle noise of 1e-4 J/m and clumped within 3 ms, where the
//! hexagonal fill and the ring packing hold at rest (docs/scenes.md, Bodies). Bodies that touch
//! are never closer than a row where they meet. A body's particles fill its shape's area to
//! within the half row at its edge: |N Δs^2 - A| is at most about P PITCH Δs / 2 for a
//! shape of perimeter P. The walls ([`super::walls`]) take the same shapes and lattice.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Bodies of liquid on one lattice.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bodies {
    /// Lattice spacing Δs (m) of every body.
    pub spacing: f64,
    pub bodies: Vec<Body>,
}

/// One body as written: exactly one shape, and its velocity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Body {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circle: Option<Circle>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ellipse: Option<Ellipse>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rectangle: Option<Rectangle>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon: Option<Polygon>,
    /// Initial velocity of every particle of the body (m/s); at rest when absent.
    #[serde(default)]
    pub velocity: DVec2,
}

/// A disc.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Circle {
    /// m
    pub center: DVec2,
    /// m
    pub radius: f64,
}

/// An ellipse, its first semi-axis along x turned by `angle`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ellipse {
    /// m
    pub center: DVec2,
    /// m
    pub semi_axes: DVec2,
    /// rad, anticlockwise
    #[serde(default)]
    pub angle: f64,
}

/// A rectangle, its first side along x turned by `angle`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rectangle {
    /// m
    pub center: DVec2,
    /// Side lengths (m).
    pub size: DVec2,
    /// rad, anticlockwise
    #[serde(default)]
    pub angle: f64,
}

/// A simple polygon: at least three vertices, in either order, no two edges crossing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Polygon {
    /// m
    pub vertices: Vec<DVec2>,
}

/// A body's shape, once its one shape key is known.
#[derive(Clone, Copy, Debug)]
pub enum Shape<'a> {
    Circle(&'a Circle),
    Ellipse(&'a Ellipse),
    Rectangle(&'a Rectangle),
    Polygon(&'a Polygon),
}

impl Body {
    /// The shape keys given: exactly one for a valid body.
    pub fn shapes(&self) -> Vec<(&'static str, Shape<'_>)> {
        shape_keys(
            self.circle.as_ref(),
            self.ellipse.as_ref(),
            self.rectangle.as_ref(),
            self.polygon.as_ref(),
        )
    }

    /// The body's first shape: its one shape once the scene is checked.
    pub fn shape(&self) -> Option<Shape<'_>> {
        self.shapes().first().map(|&(_, shape)| shape)
    }
}

/// The shape keys of a body or a wall that are given, in the schema's order, each with its
/// key: the one list that "exactly one shape" is checked on.
pub fn shape_keys<'a>(
    circle: Option<&'a Circle>,
    ellipse: Option<&'a Ellipse>,
    rectangle: Option<&'a Rectangle>,
    polygon: Option<&'a Polygon>,
) -> Vec<(&'static str, Shape<'a>)> {
    let keys = [
        circle.map(|s| ("circle", Shape::Circle(s))),
        ellipse.map(|s| ("ellipse", Shape::Ellipse(s))),
        rectangle.map(|s| ("rectangle", Shape::Rectangle(s))),
        polygon.map(|s| ("polygon", Shape::Polygon(s))),
    ];
    keys.into_iter().flatten().collect()
}

/// `p` turned by `-angle` about `center`: the shape's own frame.
fn local(p: DVec2, center: DVec2, angle: f64) -> DVec2 {
    DVec2::from_angle(-angle).rotate(p - center)
}

impl Shape<'_> {
    /// Whether `p` lies inside (the boundary itself is outside, so that a lattice point on
    /// the edge of two touching bodies belongs to neither).
    pub fn contains(&self, p: DVec2) -> bool {
        match *self {
            Self::Circle(c) => (p - c.center).length_squared() < c.radius * c.radius,
            Self::Ellipse(e) => {
                let q = local(p, e.center, e.angle) / e.semi_axes;
                q.length_squared() < 1.0
            }
            Self::Rectangle(r) => {
                let q = local(p, r.center, r.angle).abs();
                q.x < 0.5 * r.size.x && q.y < 0.5 * r.size.y
            }
            Self::Polygon(poly) => {
                // Even-odd rule: a ray towards +x crosses the boundary an odd number of times.
                let v = &poly.vertices;
                let mut inside = false;
                for (k, &a) in v.iter().enumerate() {
                    let b = v[(k + 1) % v.len()];
                    if (a.y > p.y) != (b.y > p.y) {
                        let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                        inside ^= p.x < x;
                    }
                }
                inside
            }
        }
    }

    /// The smallest box (m) that holds the shape: low and high corners.
    pub fn bounds(&self) -> (DVec2, DVec2) {
        let turned = |center: DVec2, half: DVec2, angle: f64| {
            let (c, s) = (angle.cos().abs(), angle.sin().abs());
            let extent = DVec2::new(c * half.x + s * half.y, s * half.x + c * half.y);
            (center - extent, center + extent)
        };
        match *self {
            Self::Circle(c) => (c.center - c.radius, c.center + c.radius),
            Self::Ellipse(e) => {
                // The turned ellipse's half-widths: sqrt(a^2 cos^2 + b^2 sin^2) and so on.
                let (c, s) = (e.angle.cos(), e.angle.sin());
                let (a, b) = (e.semi_axes.x, e.semi_axes.y);
                let extent = DVec2::new(
                    (a * a * c * c + b * b * s * s).sqrt(),
                    (a * a * s * s + b * b * c * c).sqrt(),
                );
                (e.center - extent, e.center + extent)
            }
            Self::Rectangle(r) => turned(r.center, 0.5 * r.size, r.angle),
            Self::Polygon(p) => p
                .vertices
                .iter()
                .fold((DVec2::INFINITY, DVec2::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v))),
        }
    }

    /// The shape's area (m^2).
    pub fn area(&self) -> f64 {
        use std::f64::consts::PI;
        match *self {
            Self::Circle(c) => PI * c.radius * c.radius,
            Self::Ellipse(e) => PI * e.semi_axes.x * e.semi_axes.y,
            Self::Rectangle(r) => r.size.x * r.size.y,
            Self::Polygon(p) => polygon_area(&p.vertices).abs(),
        }
    }

    /// The shape's 2 A / P (m): a circle's radius, half a square's side, about a long
    /// rectangle's thickness.
    pub fn length_scale(&self) -> f64 {
        2.0 * self.area() / self.perimeter()
    }

    /// The shape's perimeter (m); an ellipse's by Ramanujan's second formula (relative error
    /// below 1e-9 up to a/b = 5, enough for a tolerance).
    pub fn perimeter(&self) -> f64 {
        use std::f64::consts::PI;
        match *self {
            Self::Circle(c) => 2.0 * PI * c.radius,
            Self::Ellipse(e) => {
                let (a, b) = (e.semi_axes.x, e.semi_axes.y);
                let h = ((a - b) / (a + b)).powi(2);
                PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()))
            }
            Self::Rectangle(r) => 2.0 * (r.size.x + r.size.y),
            Self::Polygon(p) => {
                let v = &p.vertices;
                (0..v.len()).map(|k| (v[(k + 1) % v.len()] - v[k]).length()).sum()
            }
        }
    }

    /// The distance (m) from `p`, inside the shape, to its boundary: how deep a wall's point
    /// lies. An ellipse's by Eberly's bisection for the nearest boundary point ("Distance
    /// from a point to an ellipse, an ellipsoid, or a hyperellipsoid", Geometric Tools), in
    /// the quadrant of `p` with the longer axis first.
    pub fn depth(&self, p: DVec2) -> f64 {
        match *self {
            Self::Circle(c) => c.radius - (p - c.center).length(),
            Self::Ellipse(e) => {
                let q = local(p, e.center, e.angle).abs();
                let (a, b) = (e.semi_axes.x, e.semi_axes.y);
                let (e0, e1, y0, y1) = if a >= b { (a, b, q.x, q.y) } else { (b, a, q.y, q.x) };
                if y1 > 0.0 {
                    // The nearest point is (r0 y0 / (u - 1 + r0), y1 / u) for the root u in
                    // [z1, 1] of G(u) = (r0 z0 / (u - 1 + r0))^2 + (z1 / u)^2 - 1, which
                    // falls through it: halved until its ends are neighbouring numbers (in u,
                    // not s = u - 1, so that a point near the major axis keeps its digits).
                    let (z0, z1, r0) = (y0 / e0, y1 / e1, (e0 / e1).powi(2));
                    let (mut lo, mut hi) = (z1, 1.0);
                    let mut u = 0.5 * (lo + hi);
                    while u != lo && u != hi {
                        let g = (r0 * z0 / (u - 1.0 + r0)).powi(2) + (z1 / u).powi(2) - 1.0;
                        if g > 0.0 {
                            lo = u
                        } else {
                            hi = u
                        }
                        u = 0.5 * (lo + hi);
                    }
                    (DVec2::new(r0 * y0 / (u - 1.0 + r0), y1 / u) - DVec2::new(y0, y1)).length()
                } else if e0 * y0 < e0 * e0 - e1 * e1 {
                    // On the major axis, within the evolute: off the axis to either side.
                    let x0 = e0 * e0 * y0 / (e0 * e0 - e1 * e1);
                    (DVec2::new(x0 - y0, e1 * (1.0 - (x0 / e0).powi(2)).sqrt())).length()
                } else {
                    e0 - y0
                }
            }
            Self::Rectangle(r) => {
                let q = 0.5 * r.size - local(p, r.center, r.angle).abs();
                q.x.min(q.y)
            }
            Self::Polygon(poly) => {
                let v = &poly.vertices;
                (0..v.len())
                    .map(|k| {
                        let (a, b) = (v[k], v[(k + 1) % v.len()]);
                        let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
                        (p - (a + t * (b - a))).length()
                    })
                    .fold(f64::INFINITY, f64::min)
            }
        }
    }

    /// The lattice points inside the shape, as indices (i, j) of [`lattice_point`], row by row.
    pub fn lattice(&self, spacing: f64) -> Vec<(i64, i64)> {
        let (lo, hi) = self.bounds();
        let (pitch, row) = (PITCH * spacing, ROW * spacing);
        let mut points = Vec::new();
        for j in (lo.y / row - 0.5).ceil() as i64..=(hi.y / row - 0.5).floor() as i64 {
            let shift = row_shift(j);
            for i in (lo.x / pitch - shift).ceil() as i64..=(hi.x / pitch - shift).floor() as i64 {
                if self.contains(lattice_point((i, j), spacing)) {
                    points.push((i, j));
                }
            }
        }
        points
    }

    /// An upper bound on the lattice points inside (those of the bounding box), known before
    /// filling, for the particle limit.
    pub fn lattice_bound(&self, spacing: f64) -> f64 {
        let (lo, hi) = self.bounds();
        ((hi.x - lo.x) / (PITCH * spacing) + 1.0) * ((hi.y - lo.y) / (ROW * spacing) + 1.0)
    }
}

/// The lattice's pitch along a row, in Δs: sqrt(2 / sqrt 3), so that a point's cell
/// PITCH x ROW is Δs^2.
pub const PITCH: f64 = 1.074_569_931_823_542;
/// The lattice's row spacing, in Δs: sqrt(3)/2 of the pitch.
pub const ROW: f64 = 0.930_604_859_102_099_6;

/// The shift of row j along x, in pitches: a quarter on even rows, three quarters on odd ones,
/// with the rows half a row off the x axis, so that no point lies on either axis (two bodies
/// that touch on an axis meet between points, not at a row of points that neither holds) and
/// the lattice is its own turn by half a turn about the origin.
fn row_shift(j: i64) -> f64 {
    if j.rem_euclid(2) == 0 { 0.25 } else { 0.75 }
}

/// The position of lattice point (i, j) (m): ((i + shift) PITCH Δs, (j + 1/2) ROW Δs).
pub fn lattice_point((i, j): (i64, i64), spacing: f64) -> DVec2 {
    DVec2::new((i as f64 + row_shift(j)) * PITCH * spacing, (j as f64 + 0.5) * ROW * spacing)
}

/// The signed area of a polygon (m^2): positive when its vertices run anticlockwise.
pub fn polygon_area(v: &[DVec2]) -> f64 {
    0.5 * (0..v.len()).map(|k| v[k].perp_dot(v[(k + 1) % v.len()])).sum::<f64>()
}

/// The first pair of edges (k, l) of a polygon that cross or touch, other than neighbours at
/// their shared vertex.
pub fn crossing_edges(v: &[DVec2]) -> Option<(usize, usize)> {
    let n = v.len();
    let edge = |k: usize| (v[k], v[(k + 1) % n]);
    let orient = |a: DVec2, b: DVec2, c: DVec2| (b - a).perp_dot(c - a);
    let on = |a: DVec2, b: DVec2, c: DVec2| c.cmpge(a.min(b)).all() && c.cmple(a.max(b)).all();
    let meet = |(a, b): (DVec2, DVec2), (c, d): (DVec2, DVec2)| {
        let (d1, d2, d3, d4) = (orient(c, d, a), orient(c, d, b), orient(a, b, c), orient(a, b, d));
        if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
            && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
        {
            return true;
        }
        (d1 == 0.0 && on(c, d, a))
            || (d2 == 0.0 && on(c, d, b))
            || (d3 == 0.0 && on(a, b, c))
            || (d4 == 0.0 && on(a, b, d))
    };
    for k in 0..n {
        for l in k + 1..n {
            let neighbours = l == k + 1 || (k == 0 && l == n - 1);
            if neighbours {
                // Adjacent edges share a vertex; they overlap when they leave it the same way.
                let (shared, p, q) =
                    if l == k + 1 { (v[l], v[k], v[(l + 1) % n]) } else { (v[0], v[1], v[n - 1]) };
                if orient(shared, p, q) == 0.0 && (p - shared).dot(q - shared) > 0.0 {
                    return Some((k, l));
                }
            } else if meet(edge(k), edge(l)) {
                return Some((k, l));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn circle(r: f64) -> Circle {
        Circle { center: DVec2::ZERO, radius: r }
    }

    /// Every shape's fill has its area to within the half row at its edge, P PITCH Δs / 2, and
    /// the lattice's cells are Δs^2 with nearest neighbours a pitch apart.
    #[test]
    fn fills_hold_their_area_to_the_half_row() {
        let dx = 1e-4;
        let (c, e, r, p) = (
            circle(1.03e-3),
            Ellipse { center: DVec2::new(3e-4, -2e-4), semi_axes: DVec2::new(1.5e-3, 0.7e-3), angle: 0.4 },
            Rectangle { center: DVec2::ZERO, size: DVec2::new(4e-3, 1e-3), angle: 0.3 },
            Polygon { vertices: vec![DVec2::ZERO, DVec2::new(2e-3, 0.0), DVec2::new(1e-3, 1.5e-3)] },
        );
        for shape in [Shape::Circle(&c), Shape::Ellipse(&e), Shape::Rectangle(&r), Shape::Polygon(&p)] {
            let filled = shape.lattice(dx).len() as f64 * dx * dx;
            assert!(
                (filled - shape.area()).abs() <= 0.5 * shape.perimeter() * PITCH * dx,
                "{shape:?}: {filled} vs {}",
                shape.area()
            );
        }
        assert!((PITCH * ROW - 1.0).abs() < 1e-15 && (ROW / PITCH - 0.75f64.sqrt()).abs() < 1e-15);
        let x = |i, j| lattice_point((i, j), dx);
        for (a, b) in
            [((0, 0), (1, 0)), ((0, 0), (0, 1)), ((0, 0), (-1, 1)), ((0, 1), (0, 2)), ((0, 1), (1, 2))]
        {
            assert!(((x(a.0, a.1) - x(b.0, b.1)).length() - PITCH * dx).abs() < 1e-15, "{a:?} {b:?}");
        }
        assert!((Shape::Circle(&circle(1.0)).perimeter() - 2.0 * PI).abs() < 1e-12);
    }

    /// A point's depth is its distance to the nearest of many points along the boundary, for
    /// every shape and for points on an ellipse's axes.
    #[test]
    fn depth_is_the_distance_to_the_boundary() {
        let (c, e, tall, r, p) = (
            Circle { center: DVec2::new(1e-4, 0.0), radius: 1.0e-3 },
            Ellipse { center: DVec2::new(3e-4, -2e-4), semi_axes: DVec2::new(1.5e-3, 0.7e-3), angle: 0.4 },
            Ellipse { center: DVec2::ZERO, semi_axes: DVec2::new(0.5e-3, 1.2e-3), angle: 0.0 },
            Rectangle { center: DVec2::ZERO, size: DVec2::new(4e-3, 1e-3), angle: 0.3 },
            Polygon { vertices: vec![DVec2::ZERO, DVec2::new(2e-3, 0.0), DVec2::new(1e-3, 1.5e-3)] },
        );
        let n = 100_000;
        let along = |a: DVec2, b: DVec2| (0..n).map(move |k| a + (b - a) * (k as f64 / n as f64));
        let around = |center: DVec2, axes: DVec2, angle: f64| {
            (0..n).map(move |k| {
                let t = 2.0 * PI * k as f64 / n as f64;
                center + DVec2::from_angle(angle).rotate(axes * DVec2::new(t.cos(), t.sin()))
            })
        };
        let corners = |r: &Rectangle| {
            [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .map(|(x, y)| r.center + DVec2::from_angle(r.angle).rotate(0.5 * r.size * DVec2::new(x, y)))
                .to_vec()
        };
        let edges =
            |v: Vec<DVec2>| (0..v.len()).flat_map(|k| along(v[k], v[(k + 1) % v.len()])).collect::<Vec<_>>();
        let cases: [(Shape, Vec<DVec2>); 5] = [
            (Shape::Circle(&c), around(c.center, DVec2::splat(c.radius), 0.0).collect()),
            (Shape::Ellipse(&e), around(e.center, e.semi_axes, e.angle).collect()),
            (Shape::Ellipse(&tall), around(tall.center, tall.semi_axes, tall.angle).collect()),
            (Shape::Rectangle(&r), edges(corners(&r))),
            (Shape::Polygon(&p), edges(p.vertices.clone())),
        ];
        let dx = 1e-4;
        for (shape, boundary) in &cases {
            let mut points: Vec<DVec2> =
                shape.lattice(dx).into_iter().map(|ij| lattice_point(ij, dx)).collect();
            if let Shape::Ellipse(e) = shape {
                // The axes, the centre and a hair off an axis, where the general formula
                // divides by zero or nearly.
                let axis = |x: f64, y: f64| e.center + DVec2::from_angle(e.angle).rotate(DVec2::new(x, y));
                let (a, b) = (e.semi_axes.x, e.semi_axes.y);
                points.extend([axis(0.0, 0.0), axis(0.3 * a, 0.0), axis(0.9 * a, 0.0), axis(0.0, 0.5 * b)]);
                points.extend([axis(0.3 * a, 1e-15 * b), axis(0.3 * b, 1e-15 * a), axis(1e-15 * a, 0.3 * b)]);
            }
            for &x in &points {
                let nearest = boundary.iter().map(|&b| (b - x).length()).fold(f64::INFINITY, f64::min);
                assert!(
                    (shape.depth(x) - nearest).abs() < 1e-7,
                    "{shape:?} at {x}: {} vs {nearest}",
                    shape.depth(x)
                );
            }
        }
    }

    #[test]
    fn crossing_edges_find_a_bow_tie_and_pass_a_simple_polygon() {
        let v = |p: &[(f64, f64)]| p.iter().map(|&(x, y)| DVec2::new(x, y)).collect::<Vec<_>>();
        assert_eq!(crossing_edges(&v(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)])), Some((1, 3)));
        assert_eq!(crossing_edges(&v(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])), None);
        // A spike that folds back along its own edge.
        assert!(crossing_edges(&v(&[(0.0, 0.0), (2.0, 0.0), (1.0, 0.0), (1.0, 1.0)])).is_some());
        assert!((polygon_area(&v(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])) - 1.0).abs() < 1e-15);
    }
}
