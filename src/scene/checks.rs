//! Value checks of a parsed scene ([`Scene::check`]) and the error that names a rejected
//! field, where its value came from and what is allowed.

use super::bodies::{self, Bodies, Shape};
use super::error::{Problem, SceneError};
use super::positions::Sources;
use super::walls::Wall;
use super::{Geometry, RerunSink, RingDrop, Scene};
use droplet_systems::surface_tension::SurfaceTension;
use glam::DVec2;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::fmt;

impl Scene {
    /// Rejects values the physics cannot run with, before anything runs.
    pub(super) fn check(&self, c: &Checker) -> Result<(), SceneError> {
        let liquid = match &self.geometry {
            Geometry::Ring(g) => check_ring(g, c)?,
            Geometry::Bodies(b) => check_body_fields(b, c)?,
        };
        check_wall_fields(self, liquid, c)?;
        if let Some(g) = self.body_force {
            for (k, v) in [g.x, g.y].into_iter().enumerate() {
                c.number(&format!("body_force[{k}]"), v, Allowed::finite("m/s^2"))?;
            }
        }
        let f = &self.fluid;
        c.number("fluid.density", f.density, Allowed::positive("kg/m^3"))?;
        c.number("fluid.viscosity", f.viscosity, Allowed::non_negative("Pa s"))?;
        // Every liquid has a surface tension; `surface_tension: {model: none}` switches its force off.
        c.number("fluid.surface_tension", f.surface_tension, Allowed::positive("N/m"))?;
        c.number("fluid.sound_speed", f.sound_speed, Allowed::positive("m/s"))?;
        let n = &self.numerics;
        // Below 0.5 the support 3h holds little more than the nearest ring, too few neighbours
        // for the kernel sums; above 3 it holds hundreds, at ten times the cost, and the
        // div r threshold no longer singles out the outer ring (docs/theory.md section 2).
        c.number("numerics.h_over_dx", n.h_over_dx, Allowed::closed(0.5, 3.0, ""))?;
        // After h/Δs, which sets how wide a body must be.
        if let Geometry::Bodies(b) = &self.geometry {
            check_body_layout(b, n.h_over_dx, c)?;
        }
        check_wall_layout(self, c)?;
        // The CSF contact angle is set where the boundary polygon ends at a wall (T35).
        if !self.walls.is_empty() {
            match &self.surface_tension {
                SurfaceTension::Csf(_) if !self.surface_tension.has_boundary_polygon() => {
                    return Err(c.message(
                        "surface_tension.delta",
                        "walls need the CSF delta `tangents`: the contact angle is set where its boundary polygon meets the wall",
                    ));
                }
                SurfaceTension::Iif(_) => {
                    return Err(c.message(
                        "surface_tension.model",
                        "walls take `none` or `csf`: IIF's fluid-solid pair forces are not calibrated to a contact angle yet",
                    ));
                }
                _ => {}
            }
        }
        // div r is about 2 inside the fluid (Eq. 27).
        c.number("numerics.surface_threshold", n.surface_threshold, Allowed::open(0.0, 2.0, ""))?;
        // A factor above 1 exceeds the acoustic limit h/c_s itself.
        c.number("numerics.dt_safety", n.dt_safety, Allowed::upper_closed(0.0, 1.0, ""))?;
        if n.euler_interval == 0 {
            return Err(c.value("numerics.euler_interval", 0, "an integer >= 1 (steps)"));
        }
        c.number("numerics.density_limit", n.density_limit, Allowed::upper_closed(0.0, 1.0, ""))?;
        c.number("numerics.clump_fraction", n.clump_fraction, Allowed::lower_closed(0.0, 1.0, ""))?;
        // The box must hold the droplet (1 R); beyond 10 R it would hardly be a box.
        if let Some(radii) = n.escape_radii {
            c.number("numerics.escape_radii", radii, Allowed::upper_closed(1.0, MAX_ESCAPE_RADII, "R"))?;
        }
        // The literature's delta is 0.1 (Molteni & Colagrossi 2009); above 1 the diffusion
        // outruns the acoustic time step h/c_s.
        if let Some(delta) = n.density_diffusion {
            c.number("numerics.density_diffusion", delta, Allowed::closed(0.0, 1.0, ""))?;
        }
        // Sun et al. (2017) use 1; a step's shift is capped at 0.05 Δs whatever the factor.
        if let Some(factor) = n.shifting {
            c.number("numerics.shifting", factor, Allowed::closed(0.0, 100.0, ""))?;
        }
        if let Some(share) = n.laplace_pressure_in_particles {
            // A share of the Laplace pressure: all of it in the particles at most, none at least.
            c.number("numerics.laplace_pressure_in_particles", share, Allowed::closed(0.0, 1.0, ""))?;
            // Only the tangent delta's polygon can carry the rest; the others would ignore it.
            if !self.surface_tension.has_boundary_polygon() {
                return Err(c.value(
                    "numerics.laplace_pressure_in_particles",
                    share,
                    "set only with the CSF delta `tangents` (surface_tension.delta), whose boundary polygon carries the rest; every other surface force keeps all of the Laplace pressure in the particles",
                ));
            }
        }
        if let (Geometry::Ring(g), Some(theta), Some(box_radii)) =
            (&self.geometry, self.ring().and_then(|g| g.stretch_theta), n.escape_radii)
        {
            let semi_axis = g.semi_axes().0;
            if semi_axis >= box_radii {
                return Err(c.value(
                    "geometry.stretch_theta",
                    theta,
                    format!(
                        "a stretch (Eq. 33) whose longer semi-axis, now {semi_axis:.3} R, lies inside the escape box of numerics.escape_radii = {box_radii} R"
                    ),
                ));
            }
        }
        if let Some(dt) = n.fixed_dt {
            c.number("numerics.fixed_dt", dt, Allowed::positive("s"))?;
            let limit = self.stability_limit();
            if dt > limit && !n.allow_unstable_dt {
                return Err(c.value(
                    "numerics.fixed_dt",
                    dt,
                    format!(
                        "at most the stability limit {limit:.4e} s (Eqs. 21-24 with the capillary and viscous limits), unless numerics.allow_unstable_dt is true"
                    ),
                ));
            }
        }
        for (name, value, unit) in self.surface_tension.model().positive_parameters() {
            c.number(&format!("surface_tension.{name}"), value, Allowed::positive(unit))?;
        }
        match (self.run.end_time, self.run.steps) {
            (Some(t), None) => c.number("run.end_time", t, Allowed::positive("s"))?,
            (None, Some(s)) if s == 0 => return Err(c.value("run.steps", s, "an integer >= 1")),
            (None, Some(_)) => {}
            (Some(_), Some(_)) => {
                return Err(c.message("run", "needs exactly one of end_time (s) and steps, not both"));
            }
            (None, None) => return Err(c.message("run", "needs one of end_time (s) and steps")),
        }
        c.number("output.sample_interval", self.output.sample_interval, Allowed::positive("s"))?;
        for (k, &t) in self.output.snapshot_times.iter().enumerate() {
            c.number(&format!("output.snapshot_times[{k}]"), t, Allowed::non_negative("s"))?;
        }
        if let Some(problem) = self.output.vtk_problem() {
            return Err(c.message("output.vtk", problem));
        }
        if let Some(path) = self.output.rerun.as_ref().and_then(RerunSink::bad_path) {
            return Err(c.value("output.rerun.path", path.display(), "a file name ending in .rrd"));
        }
        Ok(())
    }
}

/// The paper's ring-packed drop: a whole number of rings within the particle limit. Returns
/// its particles.
fn check_ring(g: &RingDrop, c: &Checker) -> Result<f64, SceneError> {
    c.number("geometry.radius", g.radius, Allowed::positive("m"))?;
    c.number("geometry.spacing", g.spacing, Allowed::positive("m"))?;
    if g.spacing >= g.radius {
        return Err(c.value(
            "geometry.spacing",
            g.spacing,
            format!("below geometry.radius = {} m", g.radius),
        ));
    }
    let rings = g.radius / g.spacing;
    if (rings - rings.round()).abs() >= 1e-6 * rings {
        return Err(c.value(
            "geometry.spacing",
            g.spacing,
            format!(
                "geometry.radius / k for a whole number k of rings (Eqs. 30, 31); radius / spacing = {rings}"
            ),
        ));
    }
    let particles = g.particles() as f64;
    if particles > MAX_PARTICLES {
        return Err(c.value(
            "geometry.spacing",
            g.spacing,
            format!(
                "at least geometry.radius / {MAX_RINGS} (this spacing gives {particles:.3e} particles, at most {MAX_PARTICLES:.0e} are allowed)"
            ),
        ));
    }
    if let Some(theta) = g.stretch_theta {
        c.number("geometry.stretch_theta", theta, Allowed::open(0.0, PI, "rad"))?;
    }
    Ok(particles)
}

/// Bodies: each one shape of positive size (a simple polygon), within the particle limit.
/// Returns the bound on their particles, their bounding boxes' lattice points.
fn check_body_fields(b: &Bodies, c: &Checker) -> Result<f64, SceneError> {
    c.number("geometry.spacing", b.spacing, Allowed::positive("m"))?;
    if b.bodies.is_empty() {
        return Err(c.message("geometry.bodies", "needs at least one body"));
    }
    let mut bound = 0.0;
    for (k, body) in b.bodies.iter().enumerate() {
        let shape = check_shape(&format!("geometry.bodies[{k}]"), body.shapes(), c)?;
        let speed = body.velocity;
        for (i, v) in [speed.x, speed.y].into_iter().enumerate() {
            c.number(&format!("geometry.bodies[{k}].velocity[{i}]"), v, Allowed::finite("m/s"))?;
        }
        bound += shape.lattice_bound(b.spacing);
        if bound > MAX_PARTICLES {
            return Err(c.value(
                "geometry.spacing",
                b.spacing,
                format!("large enough for at most {MAX_PARTICLES:.0e} particles in the bodies' bounding boxes ({bound:.3e} up to body {k})"),
            ));
        }
    }
    Ok(bound)
}

/// The one shape of a body or a wall at `at`, of positive size (a simple polygon), among
/// the `shapes` given.
fn check_shape<'a>(
    at: &str,
    shapes: Vec<(&'static str, Shape<'a>)>,
    c: &Checker,
) -> Result<Shape<'a>, SceneError> {
    let [(name, shape)] = shapes[..] else {
        return Err(c.message(at, "needs exactly one shape: circle, ellipse, rectangle or polygon"));
    };
    let at = format!("{at}.{name}");
    let point = |field: &str, p: DVec2| -> Result<(), SceneError> {
        for (i, v) in [p.x, p.y].into_iter().enumerate() {
            c.number(&format!("{at}.{field}[{i}]"), v, Allowed::finite("m"))?;
        }
        Ok(())
    };
    let size = |field: &str, p: DVec2| -> Result<(), SceneError> {
        for (i, v) in [p.x, p.y].into_iter().enumerate() {
            c.number(&format!("{at}.{field}[{i}]"), v, Allowed::positive("m"))?;
        }
        Ok(())
    };
    match shape {
        Shape::Circle(s) => {
            point("center", s.center)?;
            c.number(&format!("{at}.radius"), s.radius, Allowed::positive("m"))?;
        }
        Shape::Ellipse(s) => {
            point("center", s.center)?;
            size("semi_axes", s.semi_axes)?;
            c.number(&format!("{at}.angle"), s.angle, Allowed::finite("rad"))?;
        }
        Shape::Rectangle(s) => {
            point("center", s.center)?;
            size("size", s.size)?;
            c.number(&format!("{at}.angle"), s.angle, Allowed::finite("rad"))?;
        }
        Shape::Polygon(s) => {
            if s.vertices.len() < 3 {
                return Err(c.value(
                    &format!("{at}.vertices"),
                    format!("{} vertices", s.vertices.len()),
                    "at least 3 vertices",
                ));
            }
            for (i, &v) in s.vertices.iter().enumerate() {
                point(&format!("vertices[{i}]"), v)?;
            }
            if let Some((e, f)) = bodies::crossing_edges(&s.vertices) {
                return Err(c.message(
                    &format!("{at}.vertices"),
                    &format!("must be a simple polygon: its edges from vertex {e} and from vertex {f} cross or overlap"),
                ));
            }
        }
    }
    Ok(shape)
}

/// Walls: each one shape as a body's and a contact angle strictly between 0 and 180 degrees,
/// their bounding boxes' lattice points within the particle limit together with the
/// `liquid`'s bound.
fn check_wall_fields(s: &Scene, liquid: f64, c: &Checker) -> Result<(), SceneError> {
    let spacing = s.geometry.spacing();
    let mut bound = liquid;
    for (k, wall) in s.walls.iter().enumerate() {
        let shape = check_shape(&format!("walls[{k}]"), wall.shapes(), c)?;
        c.number(
            &format!("walls[{k}].contact_angle"),
            wall.contact_angle,
            Allowed::open(0.0, 180.0, "degrees"),
        )?;
        bound += shape.lattice_bound(spacing);
        if bound > MAX_PARTICLES {
            return Err(c.value(
                "geometry.spacing",
                spacing,
                format!("large enough for at most {MAX_PARTICLES:.0e} particles in the liquid and in the walls' bounding boxes ({bound:.3e} up to walls[{k}])"),
            ));
        }
    }
    Ok(())
}

/// Walls against the kernel and the liquid. A wall thinner than the support 3h has all its
/// particles within the support of its boundary and a liquid particle at it sees too few of
/// them to be held off, so each wall's 2 A / P (a long rectangle's thickness, a circle's
/// radius) must be at least 3h. No liquid particle may lie inside a wall; a liquid touching
/// one (a tank's liquid filling it) shares no lattice point with it.
fn check_wall_layout(s: &Scene, c: &Checker) -> Result<(), SceneError> {
    if s.walls.is_empty() {
        return Ok(());
    }
    let support = s.kernel_support();
    let (liquid, _) = s.geometry.particles_start();
    // Each wall has its one shape, checked by check_wall_fields.
    for (k, shape) in s.walls.iter().flat_map(Wall::shape).enumerate() {
        let at = format!("walls[{k}]");
        let thickness = shape.length_scale();
        if thickness < support {
            return Err(c.message(
                &at,
                &format!(
                    "is thinner than the kernel's support: its 2 A / P (a long wall's thickness) is {thickness:.3e} m, and a liquid particle at it would see too few wall particles to be held off; make it thicker, 2 A / P at least the support 3h = {support:.3e} m (a long wall about that thick), or the spacing smaller"
                ),
            ));
        }
        if let Some(x) = liquid.iter().find(|&&x| shape.contains(x)) {
            return Err(c.message(
                &at,
                &format!("overlaps the liquid: the liquid's particle at {:?} m lies inside it", x.to_array()),
            ));
        }
    }
    Ok(())
}

/// Bodies on the lattice: no two sharing a lattice point, each wider than the kernel's support.
fn check_body_layout(b: &Bodies, h_over_dx: f64, c: &Checker) -> Result<(), SceneError> {
    // Every lattice point belongs to one body at most; each body holds a particle whose whole
    // kernel support lies in it, so that it has an interior (div r = 2) for the free surface
    // to be told from.
    // Lattice offsets within the support, in rows (the rows are closer than the pitch).
    let support = 3.0 * h_over_dx * b.spacing;
    let reach = (3.0 * h_over_dx / bodies::ROW).ceil() as i64;
    let mut owner: HashMap<(i64, i64), usize> = HashMap::new();
    for (k, body) in b.bodies.iter().enumerate() {
        let points = body.shape().map_or_else(Vec::new, |shape| shape.lattice(b.spacing));
        for &ij in &points {
            if let Some(other) = owner.insert(ij, k) {
                return Err(c.message(
                    &format!("geometry.bodies[{k}]"),
                    &format!(
                        "overlaps geometry.bodies[{other}]: they share the lattice point at {:?} m",
                        bodies::lattice_point(ij, b.spacing).to_array()
                    ),
                ));
            }
        }
        let inside = |&(i, j): &(i64, i64)| {
            let x = bodies::lattice_point((i, j), b.spacing);
            (-reach..=reach).all(|di| {
                (-reach..=reach).all(|dj| {
                    let other = (i + di, j + dj);
                    (bodies::lattice_point(other, b.spacing) - x).length() >= support
                        || owner.get(&other) == Some(&k)
                })
            })
        };
        if !points.iter().any(inside) {
            return Err(c.message(
                &format!("geometry.bodies[{k}]"),
                &format!(
                    "is thinner than the kernel needs: none of its {} particles has its whole support (radius 3h = {:.3e} m) inside it; make it wider than about {:.3e} m or the spacing smaller",
                    points.len(),
                    3.0 * h_over_dx * b.spacing,
                    (6.0 * h_over_dx + 1.0) * b.spacing
                ),
            ));
        }
    }
    Ok(())
}

/// The most particles a scene may ask for: about 12 GB of neighbour rows.
pub const MAX_PARTICLES: f64 = 1.0e7;
/// The most rings R/Δs + 1 - 1 with N = 1 + 3 Nc (Nc - 1) <= MAX_PARTICLES.
const MAX_RINGS: usize = 1825;
/// Largest escape box (in R): the neighbour grid may span it, in cells of about 3h.
const MAX_ESCAPE_RADII: f64 = 10.0;

/// The allowed values of a number: a finite number in an interval, each end open or closed.
#[derive(Clone, Copy, Debug)]
struct Allowed {
    lo: f64,
    lo_closed: bool,
    hi: f64,
    hi_closed: bool,
    unit: &'static str,
}

impl Allowed {
    const fn new(lo: f64, lo_closed: bool, hi: f64, hi_closed: bool, unit: &'static str) -> Self {
        Self { lo, lo_closed, hi, hi_closed, unit }
    }
    const fn positive(unit: &'static str) -> Self {
        Self::new(0.0, false, f64::INFINITY, false, unit)
    }
    const fn finite(unit: &'static str) -> Self {
        Self::new(f64::NEG_INFINITY, false, f64::INFINITY, false, unit)
    }
    const fn non_negative(unit: &'static str) -> Self {
        Self::new(0.0, true, f64::INFINITY, false, unit)
    }
    const fn open(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self::new(lo, false, hi, false, unit)
    }
    const fn closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self::new(lo, true, hi, true, unit)
    }
    const fn upper_closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self::new(lo, false, hi, true, unit)
    }
    const fn lower_closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self::new(lo, true, hi, false, unit)
    }

    fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.lo_closed { v >= self.lo } else { v > self.lo })
            && (if self.hi_closed { v <= self.hi } else { v < self.hi })
    }
}

impl fmt::Display for Allowed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let bound = |v: f64| {
            if v == PI {
                "pi".to_owned()
            } else if v == f64::INFINITY {
                "inf".to_owned()
            } else {
                v.to_string()
            }
        };
        write!(
            f,
            "a finite number in {}{}, {}{}",
            if self.lo_closed { '[' } else { '(' },
            bound(self.lo),
            bound(self.hi),
            if self.hi_closed { ']' } else { ')' }
        )?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// Builds the errors of [`Scene::check`] with their origins.
pub(super) struct Checker<'a> {
    pub(super) sources: Sources<'a>,
}

impl Checker<'_> {
    fn number(&self, field: &str, v: f64, allowed: Allowed) -> Result<(), SceneError> {
        if allowed.contains(v) { Ok(()) } else { Err(self.value(field, v, allowed)) }
    }

    fn value(&self, field: &str, value: impl fmt::Display, allowed: impl fmt::Display) -> SceneError {
        SceneError {
            field: field.to_owned(),
            origin: self.sources.origin(field),
            problem: Problem::Value { value: value.to_string(), allowed: allowed.to_string() },
        }
    }

    fn message(&self, field: &str, message: &str) -> SceneError {
        SceneError {
            field: field.to_owned(),
            origin: self.sources.origin(field),
            problem: Problem::Message(message.to_owned()),
        }
    }
}
