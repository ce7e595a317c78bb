//! Scenes: the typed YAML schema, loading with `--set` overrides, and value checks.
//!
//! Sections come in a fixed order: geometry, fluid, numerics, surface_tension, run, output.
//! Unknown keys are errors. All quantities are SI. Every rejection is a [`SceneError`] that
//! names the field, where its value came from (line and column in the text, or the `--set`
//! that gave it), the value and what is allowed.

use anyhow::{Context, Result};
use droplet_systems::integrate::time_step;
use droplet_systems::packing::{ring_area_per_particle, stretch};
use droplet_systems::params::{Discretisation, Fluid, Layout, Numerics, SurfaceTension};
use glam::DVec2;
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use std::cell::Cell;
use std::f64::consts::PI;
use std::fmt;
use std::path::{Path, PathBuf};

/// The scene `droplet` runs with no arguments: the paper's oscillating water droplet, CSF,
/// N = 1261, three periods.
pub const DEFAULT_SCENE: &str = include_str!("../scenarios/oscillating_csf_1261.yaml");

/// A complete scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    pub geometry: Geometry,
    pub fluid: Fluid,
    #[serde(default)]
    pub numerics: Numerics,
    pub surface_tension: SurfaceTension,
    pub run: RunLength,
    #[serde(default)]
    pub output: Output,
}

/// A ring-packed droplet (Eqs. 30, 31), optionally stretched by Eq. 33.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Droplet radius R (m): the radius of the outer ring of particle centres.
    pub radius: f64,
    /// Initial particle spacing Δs (m); R/Δs must be a whole number of rings.
    pub spacing: f64,
    /// Eccentricity theta of Eq. 33 (rad, in (0, pi)); pi/2 or absent is a circle.
    #[serde(default)]
    pub stretch_theta: Option<f64>,
    /// Start at the Laplace pressure sigma/R_eq (R_eq = R + Δs/2) instead of at zero: the
    /// weakly compressible fluid then does not ring acoustically as the surface force
    /// switches on.
    #[serde(default)]
    pub laplace_start: bool,
}

impl Geometry {
    /// Number of rings Nc = R/Δs + 1.
    pub fn rings(&self) -> usize {
        (self.radius / self.spacing).round() as usize + 1
    }

    /// Number of particles of the ring packing, N = 1 + 3 Nc (Nc - 1).
    pub fn particles(&self) -> usize {
        let rings = self.rings();
        1 + 3 * rings * (rings - 1)
    }
}

/// How long to run: exactly one of the two.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunLength {
    /// Simulated end time (s).
    #[serde(default)]
    pub end_time: Option<f64>,
    /// Number of steps.
    #[serde(default)]
    pub steps: Option<u64>,
}

/// What a run writes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Output {
    /// Output directory; `out/<scene file stem>` when absent.
    pub directory: Option<PathBuf>,
    /// Time between rows of timeseries.csv (s); also the sampling of the analysis.
    pub sample_interval: f64,
    /// Times (s) at which to write particle snapshots.
    pub snapshot_times: Vec<f64>,
    /// Log every sample to Rerun (needs the `rerun` feature); `--rerun` and
    /// `--rerun-connect` set it from the command line.
    pub rerun: Option<RerunSink>,
}

impl Default for Output {
    fn default() -> Self {
        Self { directory: None, sample_interval: 1.0e-4, snapshot_times: Vec::new(), rerun: None }
    }
}

/// Where the Rerun recording goes: `{sink: save, path: FILE.rrd}` or `{sink: connect}`
/// (`url:` to name a viewer other than the default).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "sink", rename_all = "snake_case", deny_unknown_fields)]
pub enum RerunSink {
    /// Save the recording to this `.rrd` file (relative to the working directory).
    Save { path: PathBuf },
    /// Stream to a running viewer at this gRPC URL; absent is the viewer's default,
    /// `rerun+http://127.0.0.1:9876/proxy`.
    Connect {
        #[serde(default)]
        url: Option<String>,
    },
}

impl RerunSink {
    /// The file to save to, when it does not end in .rrd (the viewer goes by the extension).
    fn bad_path(&self) -> Option<&Path> {
        match self {
            Self::Save { path } if path.extension().is_none_or(|e| e != "rrd") => Some(path),
            _ => None,
        }
    }

    /// Rejects a sink given on the command line as the scene check rejects one in a scene.
    pub fn check(&self) -> Result<()> {
        if let Some(path) = self.bad_path() {
            anyhow::bail!("--rerun {}: must name a .rrd file", path.display());
        }
        Ok(())
    }
}

impl Scene {
    /// Parses `text` and applies `overrides` (`dotted.key=yaml value`), then checks values.
    /// An error is a [`SceneError`] (`downcast_ref` finds it).
    pub fn parse(text: &str, overrides: &[String]) -> Result<Self> {
        Ok(Self::parse_checked(text, overrides)?)
    }

    fn parse_checked(text: &str, overrides: &[String]) -> Result<Self, SceneError> {
        let sources = Sources { text, overrides };
        let scene: Scene = if overrides.is_empty() {
            // Straight from the text, so that errors carry their position.
            serde_path_to_error::deserialize(serde_yaml::Deserializer::from_str(text))
                .map_err(|e| sources.serde_error(e))?
        } else {
            let mut value: serde_yaml::Value =
                serde_yaml::from_str(text).map_err(|e| sources.yaml_error(String::new(), e))?;
            for o in overrides {
                apply_override(&mut value, o)?;
            }
            serde_path_to_error::deserialize(value).map_err(|e| sources.serde_error(e))?
        };
        scene.check(&Checker { sources })?;
        Ok(scene)
    }

    /// Reads and parses a scene file.
    pub fn load(path: &Path, overrides: &[String]) -> Result<(Self, String)> {
        let text =
            std::fs::read_to_string(path).with_context(|| format!("cannot read scene {}", path.display()))?;
        let scene =
            Self::parse(&text, overrides).with_context(|| format!("invalid scene {}", path.display()))?;
        Ok((scene, text))
    }

    /// The engine's constants for this scene.
    pub fn discretisation(&self) -> Discretisation {
        let g = &self.geometry;
        // The Laplace start holds the interior at sigma / R_eq from the first step, so that
        // no breathing mode is excited by the surface force switching on.
        let initial_pressure =
            if g.laplace_start { self.fluid.surface_tension / (g.radius + 0.5 * g.spacing) } else { 0.0 };
        let layout = Layout {
            spacing: g.spacing,
            area_per_particle: ring_area_per_particle(g.radius, g.spacing, g.particles()),
            radius: g.radius,
            initial_pressure,
        };
        Discretisation::new(self.fluid.clone(), self.numerics.clone(), layout)
    }

    /// The engine's time step at rest without `fixed_dt`: the acoustic, capillary and
    /// viscous limits (s). The force limit of Eq. 23 needs accelerations, so it is left out.
    pub fn stability_limit(&self) -> f64 {
        let mut disc = self.discretisation();
        disc.numerics.fixed_dt = None;
        time_step(&disc, 0.0)
    }

    /// Rejects values the physics cannot run with, before anything runs.
    fn check(&self, c: &Checker) -> Result<(), SceneError> {
        let g = &self.geometry;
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
                format!("geometry.radius / k for a whole number k of rings (Eqs. 30, 31); radius / spacing = {rings}"),
            ));
        }
        // N = 1 + 3 Nc (Nc - 1) with Nc = R/Δs + 1.
        let particles = 1.0 + 3.0 * rings.round() * (rings.round() + 1.0);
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
        let f = &self.fluid;
        c.number("fluid.density", f.density, Allowed::positive("kg/m^3"))?;
        c.number("fluid.viscosity", f.viscosity, Allowed::non_negative("Pa s"))?;
        // Every liquid has a surface tension; `surface_tension: {model: none}` switches its force off.
        c.number("fluid.surface_tension", f.surface_tension, Allowed::positive("N/m"))?;
        c.number("fluid.sound_speed", f.sound_speed, Allowed::positive("m/s"))?;
        let n = &self.numerics;
        // Below 0.5 the support 3h holds little more than the nearest ring, too few neighbours
        // for the kernel sums; above 3 it holds hundreds, at ten times the cost, and the
        // div r threshold no longer singles out the outer ring (SPEC.md section 2).
        c.number("numerics.h_over_dx", n.h_over_dx, Allowed::closed(0.5, 3.0, ""))?;
        // div r is about 2 inside the fluid (Eq. 27).
        c.number("numerics.surface_threshold", n.surface_threshold, Allowed::open(0.0, 2.0, ""))?;
        // A factor above 1 exceeds the acoustic limit h/c_s itself.
        c.number("numerics.dt_safety", n.dt_safety, Allowed::upper_closed(0.0, 1.0, ""))?;
        if n.euler_interval == 0 {
            return Err(c.value("numerics.euler_interval", 0, "an integer >= 1 (steps)"));
        }
        c.number("numerics.density_limit", n.density_limit, Allowed::upper_closed(0.0, 1.0, ""))?;
        c.number("numerics.clump_fraction", n.clump_fraction, Allowed::lower_closed(0.0, 1.0, ""))?;
        // The box must hold the droplet (1 R), and it bounds the neighbour grid, which spans
        // every particle that has not yet failed the run.
        c.number("numerics.escape_radii", n.escape_radii, Allowed::upper_closed(1.0, MAX_ESCAPE_RADII, "R"))?;
        if let Some(theta) = g.stretch_theta {
            let mut axes = [DVec2::X, DVec2::Y];
            stretch(&mut axes, theta);
            let semi_axis = axes[0].x.max(axes[1].y);
            if semi_axis >= n.escape_radii {
                return Err(c.value(
                    "geometry.stretch_theta",
                    theta,
                    format!(
                        "a stretch (Eq. 33) whose longer semi-axis, now {semi_axis:.3} R, lies inside the escape box of numerics.escape_radii = {} R",
                        n.escape_radii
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
        match &self.surface_tension {
            SurfaceTension::Iif(p) => {
                // `model: none` is the way to no surface force; a negative s_ij pushes apart.
                c.number("surface_tension.strength", p.strength, Allowed::positive("N/m"))?
            }
            SurfaceTension::None | SurfaceTension::Csf(_) => {}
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
        if let Some(path) = self.output.rerun.as_ref().and_then(RerunSink::bad_path) {
            return Err(c.value("output.rerun.path", path.display(), "a file name ending in .rrd"));
        }
        Ok(())
    }
}

/// The most particles a scene may ask for: about 12 GB of neighbour rows.
pub const MAX_PARTICLES: f64 = 1.0e7;
/// The most rings R/Δs + 1 - 1 with N = 1 + 3 Nc (Nc - 1) <= MAX_PARTICLES.
const MAX_RINGS: usize = 1825;
/// Largest escape box (in R): the neighbour grid may span it, in cells of about 3h.
const MAX_ESCAPE_RADII: f64 = 10.0;

/// Where a scene value came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// Line and column (from 1) of the value in the scene text.
    Text { line: usize, column: usize },
    /// A `--set KEY=VALUE` override, as given.
    Set(String),
    /// Not written in the scene: the field's default.
    Default,
    /// The parser gave no position.
    Unplaced,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Text { line, column } => write!(f, "at line {line}, column {column}"),
            Self::Set(assignment) => write!(f, "from --set {assignment}"),
            Self::Default => write!(f, "(its default: not in the scene)"),
            Self::Unplaced => write!(f, "(no position)"),
        }
    }
}

/// What is wrong with a field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Problem {
    /// A value outside what is allowed.
    Value { value: String, allowed: String },
    /// Anything else: a syntax error, a wrong type, an unknown or missing key.
    Message(String),
}

/// A scene rejected before anything runs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// Dotted path of the field, e.g. `fluid.surface_tension`; empty for the whole scene.
    pub field: String,
    pub origin: Origin,
    pub problem: Problem,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let field = if self.field.is_empty() { "scene" } else { &self.field };
        match &self.problem {
            Problem::Value { value, allowed } => {
                write!(f, "{field} = {value} {}: must be {allowed}", self.origin)
            }
            Problem::Message(message) => write!(f, "{field} {}: {message}", self.origin),
        }
    }
}

impl std::error::Error for SceneError {}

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

/// The text of a scene and the overrides applied to it: where each value came from.
struct Sources<'a> {
    text: &'a str,
    overrides: &'a [String],
}

impl Sources<'_> {
    /// The `--set` that gave `field` (the last one that set it, a section holding it or a
    /// field inside it), else its position in the text, else its default.
    fn origin(&self, field: &str) -> Origin {
        let within = |inner: &str, outer: &str| {
            inner == outer
                || inner
                    .strip_prefix(outer)
                    .is_some_and(|rest| rest.starts_with('.') || rest.starts_with('['))
        };
        let set = self.overrides.iter().rev().find(|o| {
            let key = o.split_once('=').map_or(o.as_str(), |(k, _)| k);
            !field.is_empty() && (within(field, key) || within(key, field))
        });
        match set {
            Some(o) => Origin::Set(o.clone()),
            None if field.is_empty() => Origin::Default,
            None => locate(self.text, field)
                .map_or(Origin::Default, |(line, column)| Origin::Text { line, column }),
        }
    }

    /// A deserialisation error: its field from the tracked path, its position from the
    /// parser (text) or from [`Self::origin`] (after overrides).
    fn serde_error(&self, e: serde_path_to_error::Error<serde_yaml::Error>) -> SceneError {
        let path = e.path().to_string();
        let field = if path == "." { String::new() } else { path };
        self.yaml_error(field, e.into_inner())
    }

    fn yaml_error(&self, field: String, e: serde_yaml::Error) -> SceneError {
        let location = e.location().filter(|l| l.line() > 0);
        let mut message = e.to_string();
        // The parser's text repeats the path and the position, which the error shows itself.
        if let Some(l) = &location
            && let Some(m) = message.strip_suffix(&format!(" at line {} column {}", l.line(), l.column()))
        {
            message = m.to_owned();
        }
        // The parser's own path is the field's or a section holding it.
        if let Some((path, rest)) = message.split_once(": ")
            && (path == "." || field == path || field.starts_with(&format!("{path}.")))
        {
            message = rest.to_owned();
        }
        // The field's origin first: after overrides the tree has no positions, and inside a
        // model section the parser places errors at the section or the document.
        let origin = match (self.origin(&field), location) {
            (Origin::Default, Some(l)) => Origin::Text { line: l.line(), column: l.column() },
            (Origin::Default, None) => Origin::Unplaced,
            (origin, _) => origin,
        };
        SceneError { field, origin, problem: Problem::Message(message) }
    }
}

/// Builds the errors of [`Scene::check`] with their origins.
struct Checker<'a> {
    sources: Sources<'a>,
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

/// Sets `a.b.c=value` in a YAML tree; the value is parsed as YAML (a number, a word, a list).
fn apply_override(root: &mut serde_yaml::Value, assignment: &str) -> Result<(), SceneError> {
    let error = |field: &str, message: String| SceneError {
        field: field.to_owned(),
        origin: Origin::Set(assignment.to_owned()),
        problem: Problem::Message(message),
    };
    let (path, raw) = assignment.split_once('=').ok_or_else(|| error("", "expected KEY=VALUE".into()))?;
    let value: serde_yaml::Value =
        serde_yaml::from_str(raw).map_err(|e| error(path, format!("the value is not YAML: {e}")))?;
    let mut node = root;
    for key in path.split('.') {
        if key.is_empty() {
            return Err(error(path, "empty key in the path".into()));
        }
        if node.is_null() {
            // An absent section (its defaults) becomes an explicit one.
            *node = serde_yaml::Value::Mapping(serde_yaml::Mapping::new());
        }
        let map =
            node.as_mapping_mut().ok_or_else(|| error(path, format!("`{key}` is not inside a section")))?;
        node = map.entry(serde_yaml::Value::String(key.to_owned())).or_insert(serde_yaml::Value::Null);
    }
    *node = value;
    Ok(())
}

/// Line and column (from 1) of the value at `field` (`a.b[2].c`) in `text`, if it is there.
///
/// The YAML parser keeps positions to itself but attaches the position of the node being
/// read to any error raised while reading it; so the text is read again with a seed that
/// walks down the path, and fails on arrival.
fn locate(text: &str, field: &str) -> Option<(usize, usize)> {
    let steps = steps(field);
    let arrived = Cell::new(false);
    let error =
        Probe::new(Some(&steps), &arrived).deserialize(serde_yaml::Deserializer::from_str(text)).err()?;
    let location = error.location().filter(|_| arrived.get())?;
    Some((location.line(), location.column()))
}

/// One step of a field path.
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

/// `a.b[2].c` as steps; a malformed index is kept as a key, which matches nothing.
fn steps(field: &str) -> Vec<Step<'_>> {
    let mut steps = Vec::new();
    for part in field.split('.') {
        let mut pieces = part.split('[');
        if let Some(key) = pieces.next().filter(|k| !k.is_empty()) {
            steps.push(Step::Key(key));
        }
        for index in pieces {
            steps.push(
                index.strip_suffix(']').and_then(|i| i.parse().ok()).map_or(Step::Key(index), Step::Index),
            );
        }
    }
    steps
}

/// Reads one node: skips it, fails on it (the end of the path), or walks into it.
enum Probe<'p, 's> {
    Skip,
    Arrive(&'p Cell<bool>),
    Descend(Descend<'p, 's>),
}

/// The rest of a path, at least one step.
struct Descend<'p, 's> {
    first: &'p Step<'s>,
    rest: &'p [Step<'s>],
    arrived: &'p Cell<bool>,
}

impl<'p, 's> Probe<'p, 's> {
    fn new(path: Option<&'p [Step<'s>]>, arrived: &'p Cell<bool>) -> Self {
        match path {
            None => Self::Skip,
            Some([]) => Self::Arrive(arrived),
            Some([first, rest @ ..]) => Self::Descend(Descend { first, rest, arrived }),
        }
    }
}

impl<'de> DeserializeSeed<'de> for Probe<'_, '_> {
    type Value = ();

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        match self {
            Self::Skip => IgnoredAny::deserialize(d).map(|_| ()),
            Self::Arrive(arrived) => {
                arrived.set(true);
                // Arrival rejects any node: the error carries the node's position.
                d.deserialize_any(Arrival)
            }
            Self::Descend(descend) => d.deserialize_any(descend),
        }
    }
}

impl<'de> Visitor<'de> for Descend<'_, '_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a section holding the field")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        while let Some(key) = map.next_key::<serde_yaml::Value>()? {
            let hit = matches!(self.first, Step::Key(k) if key.as_str() == Some(k));
            map.next_value_seed(Probe::new(hit.then_some(self.rest), self.arrived))?;
        }
        Ok(())
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        for index in 0.. {
            let hit = matches!(self.first, Step::Index(i) if *i == index);
            if seq.next_element_seed(Probe::new(hit.then_some(self.rest), self.arrived))?.is_none() {
                break;
            }
        }
        Ok(())
    }
}

/// A visitor that accepts nothing.
struct Arrival;

impl<'de> Visitor<'de> for Arrival {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("nothing: the probe has arrived")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_parses() {
        let scene = Scene::parse(DEFAULT_SCENE, &[]).unwrap();
        assert_eq!(scene.geometry.rings(), 21);
    }

    #[test]
    fn overrides_reach_nested_fields_and_are_checked() {
        let scene = Scene::parse(
            DEFAULT_SCENE,
            &["numerics.h_over_dx=1.2".into(), "surface_tension={model: iif, strength: 0.02}".into()],
        )
        .unwrap();
        assert_eq!(scene.numerics.h_over_dx, 1.2);
        assert!(matches!(scene.surface_tension, SurfaceTension::Iif(_)));
        let err = Scene::parse(DEFAULT_SCENE, &["fluid.density=-1".into()]).unwrap_err();
        assert!(format!("{err:#}").contains("fluid.density"), "{err:#}");
        let err = Scene::parse(DEFAULT_SCENE, &["fluid.colour=3".into()]).unwrap_err();
        assert!(format!("{err:#}").contains("colour"), "{err:#}");
    }

    #[test]
    fn rerun_sink_reads_as_save_or_connect_and_wants_an_rrd_file() {
        let save = |path: &str| Some(RerunSink::Save { path: path.into() });
        let scene =
            Scene::parse(DEFAULT_SCENE, &["output.rerun={sink: save, path: out/a.rrd}".into()]).unwrap();
        assert_eq!(scene.output.rerun, save("out/a.rrd"));
        let text = DEFAULT_SCENE.replace("output:\n", "output:\n  rerun: {sink: save, path: out/b.rrd}\n");
        assert_eq!(Scene::parse(&text, &[]).unwrap().output.rerun, save("out/b.rrd"));
        let scene = Scene::parse(DEFAULT_SCENE, &["output.rerun={sink: connect}".into()]).unwrap();
        assert_eq!(scene.output.rerun, Some(RerunSink::Connect { url: None }));
        let err =
            Scene::parse(DEFAULT_SCENE, &["output.rerun={sink: save, path: out/a.csv}".into()]).unwrap_err();
        assert!(format!("{err:#}").contains(".rrd"), "{err:#}");
        let err = Scene::parse(DEFAULT_SCENE, &["output.rerun={sink: stream}".into()]).unwrap_err();
        assert!(format!("{err:#}").contains("stream"), "{err:#}");
        let err = Scene::parse(DEFAULT_SCENE, &["output.rerun={sink: connect, port: 1}".into()]).unwrap_err();
        assert!(format!("{err:#}").contains("port"), "{err:#}");
    }
}
