//! Scenes: the typed YAML schema and its loading with `--set` overrides ([`overrides`]);
//! the value checks ([`checks`]) and where a rejected value came from ([`positions`]).
//!
//! Sections come in a fixed order: geometry, walls, fluid, numerics, surface_tension, run,
//! output.
//! Unknown keys are errors. All quantities are SI. Every rejection is a [`SceneError`] that
//! names the field, where its value came from (line and column in the text, or the `--set`
//! that gave it), the value and what is allowed.

pub mod bodies;
mod checks;
mod error;
mod limits;
mod overrides;
mod positions;
pub mod walls;

pub use checks::MAX_PARTICLES;
pub use error::{Origin, Problem, SceneError};
pub use limits::{MAX_BYTES, MAX_DEPTH, check_text};

use anyhow::{Context, Result};
use bodies::{Bodies, Body};
use checks::Checker;
use droplet_systems::integrate::time_step;
use droplet_systems::params::{Discretisation, Fluid, Layout, Numerics, Scales, Start};
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing, stretch};
use droplet_systems::surface_tension::SurfaceTension;
use glam::DVec2;
use overrides::apply_overrides;
use positions::Sources;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use walls::Wall;

/// The scene `droplet` runs with no arguments: the paper's oscillating water drop with the
/// engine's default numerics, CSF, N = 1261, five periods.
pub const DEFAULT_SCENE: &str = include_str!("../../scenarios/oscillating_csf_1261.yaml");
/// The paper's oscillating drop with the paper's numerics (leapfrog, Morris viscosity, the
/// surface-spacing delta), N = 1261: the base of the reproduction tests, the bench's `CSF` row
/// and the sweeps.
pub const PAPER_SCENE: &str = include_str!("../../scenarios/paper/oscillating_csf_1261.yaml");

/// A complete scene, with the sound speed and the release's numerics resolved ([`SceneFile`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "SceneFile")]
pub struct Scene {
    pub geometry: Geometry,
    /// Fixed solid walls on the liquid's lattice ([`walls`]); none when absent.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub walls: Vec<Wall>,
    /// A uniform body force per unit mass (m/s^2), gravity say; none when absent.
    pub body_force: Option<DVec2>,
    pub fluid: Fluid,
    pub numerics: Numerics,
    pub surface_tension: SurfaceTension,
    pub run: RunLength,
    pub output: Output,
}

/// A scene as written: the artificial sound speed is numerics, not the liquid's, so a scene
/// may leave it to [`Scales::sound_speed`], and every numerics option it leaves unset to
/// [`Numerics::resolve`], from the geometry's [`Geometry::scales`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    geometry: Geometry,
    #[serde(default)]
    walls: Vec<Wall>,
    #[serde(default)]
    body_force: Option<DVec2>,
    fluid: FluidFile,
    #[serde(default)]
    numerics: Numerics,
    surface_tension: SurfaceTension,
    run: RunLength,
    #[serde(default)]
    output: Output,
}

/// [`Fluid`] with an optional sound speed.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FluidFile {
    density: f64,
    viscosity: f64,
    surface_tension: f64,
    #[serde(default)]
    sound_speed: Option<f64>,
}

impl From<SceneFile> for Scene {
    fn from(s: SceneFile) -> Self {
        let FluidFile { density, viscosity, surface_tension, sound_speed } = s.fluid;
        let g = &s.geometry;
        let mut scales = g.scales();
        if let Some(fall) = walls::fall_speed(g, &s.walls, s.body_force) {
            scales.speed_differences = scales.speed_differences.max(fall);
        }
        let sound_speed =
            sound_speed.unwrap_or_else(|| scales.sound_speed(density, surface_tension, g.spacing()));
        let fluid = Fluid { density, viscosity, surface_tension, sound_speed };
        let mut numerics = s.numerics;
        numerics.resolve(&fluid, &scales, !s.walls.is_empty() && s.surface_tension.has_boundary_polygon());
        Self {
            geometry: s.geometry,
            walls: s.walls,
            body_force: s.body_force,
            fluid,
            numerics,
            surface_tension: s.surface_tension,
            run: s.run,
            output: s.output,
        }
    }
}

/// What a scene starts from: the paper's ring-packed drop (`radius`, `stretch_theta`,
/// `laplace_start`) or bodies of any shape (`bodies`), at one spacing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged, try_from = "GeometryFile")]
pub enum Geometry {
    Ring(RingDrop),
    Bodies(Bodies),
}

/// [`Geometry`] as written: either form's fields, checked to be one form.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GeometryFile {
    #[serde(default)]
    radius: Option<f64>,
    spacing: f64,
    #[serde(default)]
    stretch_theta: Option<f64>,
    #[serde(default)]
    laplace_start: Option<bool>,
    #[serde(default)]
    bodies: Option<Vec<Body>>,
}

impl TryFrom<GeometryFile> for Geometry {
    type Error = String;
    fn try_from(g: GeometryFile) -> Result<Self, String> {
        match (g.radius, g.bodies) {
            (Some(radius), None) => Ok(Self::Ring(RingDrop {
                radius,
                spacing: g.spacing,
                stretch_theta: g.stretch_theta,
                laplace_start: g.laplace_start.unwrap_or(false),
            })),
            (None, Some(bodies)) if g.stretch_theta.is_none() && g.laplace_start.is_none() => {
                Ok(Self::Bodies(Bodies { spacing: g.spacing, bodies }))
            }
            (None, Some(_)) => Err(
                "stretch_theta and laplace_start belong to the ring-packed drop of `radius`, not to `bodies`"
                    .into(),
            ),
            (Some(_), Some(_)) => {
                Err("needs one of radius (the paper's ring-packed drop) and bodies, not both".into())
            }
            (None, None) => Err("needs radius (the paper's ring-packed drop) or bodies".into()),
        }
    }
}

impl Geometry {
    /// The paper's drop, when the scene is one.
    pub fn ring(&self) -> Option<&RingDrop> {
        match self {
            Self::Ring(ring) => Some(ring),
            Self::Bodies(_) => None,
        }
    }

    /// The particle spacing Δs (m).
    pub fn spacing(&self) -> f64 {
        match self {
            Self::Ring(ring) => ring.spacing,
            Self::Bodies(b) => b.spacing,
        }
    }

    /// The number of particles.
    pub fn particles(&self) -> usize {
        match self {
            Self::Ring(ring) => ring.particles(),
            Self::Bodies(b) => {
                b.bodies.iter().flat_map(Body::shape).map(|shape| shape.lattice(b.spacing).len()).sum()
            }
        }
    }

    /// The length scale R (m) of the default sound speed, of kappa R in the outputs and of the
    /// escape box: the ring's radius, or the smallest body's 2 A / P (a circle's radius, half
    /// a square's side, a sheet's thickness).
    pub fn length_scale(&self) -> f64 {
        match self {
            Self::Ring(ring) => ring.radius,
            Self::Bodies(b) => b
                .bodies
                .iter()
                .flat_map(Body::shape)
                .map(|shape| shape.length_scale())
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// The radius of the circle of the liquid's area (m): the ring's R_eq, or for bodies the
    /// smallest body's, which sets the Ohnesorge number of the defaults.
    pub fn equivalent_radius(&self) -> f64 {
        match self {
            Self::Ring(ring) => ring.equivalent_radius(),
            Self::Bodies(b) => b
                .bodies
                .iter()
                .flat_map(Body::shape)
                .map(|shape| (shape.area() / std::f64::consts::PI).sqrt())
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// What the defaults are chosen from: the length, Oh's radius, the speed differences,
    /// whether bodies may meet, and whether the liquid is the ring or bodies.
    pub fn scales(&self) -> Scales {
        let start = match self {
            Self::Ring(_) => Start::Ring,
            Self::Bodies(_) => Start::Bodies,
        };
        Scales {
            length: self.length_scale(),
            equivalent_radius: self.equivalent_radius(),
            speed_differences: self.speed_differences(),
            contacts: matches!(self, Self::Bodies(b) if b.bodies.len() > 1),
            start,
        }
    }

    /// The largest speed difference between two bodies, or a body and rest (m/s).
    pub fn speed_differences(&self) -> f64 {
        let Self::Bodies(b) = self else { return 0.0 };
        let v: Vec<DVec2> = b.bodies.iter().map(|body| body.velocity).collect();
        let against_rest = v.iter().map(|v| v.length()).fold(0.0, f64::max);
        v.iter().flat_map(|a| v.iter().map(move |b| (*a - *b).length())).fold(against_rest, f64::max)
    }

    /// How many of [`Geometry::particles_start`]'s particles each body holds, in its order: the
    /// ring drop is one body.
    pub fn body_particle_counts(&self) -> Vec<usize> {
        match self {
            Self::Ring(ring) => vec![ring.particles()],
            Self::Bodies(b) => b
                .bodies
                .iter()
                .map(|body| body.shape().map_or(0, |shape| shape.lattice(b.spacing).len()))
                .collect(),
        }
    }

    /// The particles' positions and velocities.
    pub fn particles_start(&self) -> (Vec<DVec2>, Vec<DVec2>) {
        match self {
            Self::Ring(ring) => {
                let mut x = ring_packing(ring.radius, ring.rings());
                if let Some(theta) = ring.stretch_theta {
                    stretch(&mut x, theta);
                }
                let v = vec![DVec2::ZERO; x.len()];
                (x, v)
            }
            Self::Bodies(b) => {
                let (mut x, mut v) = (Vec::new(), Vec::new());
                for body in &b.bodies {
                    let points = body.shape().map_or_else(Vec::new, |shape| shape.lattice(b.spacing));
                    v.extend(std::iter::repeat_n(body.velocity, points.len()));
                    x.extend(points.into_iter().map(|ij| bodies::lattice_point(ij, b.spacing)));
                }
                (x, v)
            }
        }
    }
}

/// A ring-packed droplet (Eqs. 30, 31), optionally stretched by Eq. 33.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingDrop {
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

impl RingDrop {
    /// Number of rings Nc = R/Δs + 1 (saturating for a spacing too small to count).
    pub fn rings(&self) -> usize {
        ((self.radius / self.spacing).round() as usize).saturating_add(1)
    }

    /// Number of particles of the ring packing.
    pub fn particles(&self) -> usize {
        ring_particles(self.rings())
    }

    /// The area-equivalent radius R_eq = R + Δs/2 (m): the particles fill pi R_eq^2
    /// (docs/theory.md section 7), so the Laplace pressure and Eq. 34 read it.
    pub fn equivalent_radius(&self) -> f64 {
        self.radius + 0.5 * self.spacing
    }

    /// The released shape's semi-axes over R, longer first: the Eq. 33 ellipse's, (1, 1) for a
    /// circle.
    pub fn semi_axes(&self) -> (f64, f64) {
        let mut axes = [DVec2::X, DVec2::Y];
        if let Some(theta) = self.stretch_theta {
            stretch(&mut axes, theta);
        }
        (axes[0].x.max(axes[1].y), axes[0].x.min(axes[1].y))
    }
}

/// Particles of a ring packing of `rings` rings, N = 1 + 3 Nc (Nc - 1) (Eqs. 30, 31),
/// saturating where it would overflow.
pub fn ring_particles(rings: usize) -> usize {
    rings.saturating_mul(rings.saturating_sub(1)).saturating_mul(3).saturating_add(1)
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
    /// Also write each snapshot as a VTK file for ParaView, listed in `snapshots.pvd`;
    /// `--vtk` sets it from the command line.
    pub vtk: bool,
    /// Log every sample to Rerun (needs the `rerun` feature); `--rerun` and
    /// `--rerun-connect` set it from the command line.
    pub rerun: Option<RerunSink>,
}

impl Default for Output {
    fn default() -> Self {
        Self { directory: None, sample_interval: 1.0e-4, snapshot_times: Vec::new(), vtk: false, rerun: None }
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

impl Output {
    /// Why VTK output cannot be written: it needs snapshot times, when the VTK files are taken.
    fn vtk_problem(&self) -> Option<&'static str> {
        (self.vtk && self.snapshot_times.is_empty()).then_some(
            "needs output.snapshot_times, the times at which the VTK files are written (e.g. --set 'output.snapshot_times=[0.0, 0.01]')",
        )
    }

    /// Turns VTK output on from the command line (`--vtk`), with the scene check's rule.
    pub fn enable_vtk(&mut self) -> Result<()> {
        self.vtk = true;
        if let Some(problem) = self.vtk_problem() {
            anyhow::bail!("--vtk {problem}");
        }
        Ok(())
    }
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
        check_text(text)?;
        let sources = Sources { text, overrides };
        let scene: Scene = if overrides.is_empty() {
            // Straight from the text, so that errors carry their position.
            serde_path_to_error::deserialize(serde_yaml::Deserializer::from_str(text))
                .map_err(|e| sources.serde_error(e))?
        } else {
            let mut value: serde_yaml::Value =
                serde_yaml::from_str(text).map_err(|e| sources.yaml_error(String::new(), e))?;
            apply_overrides(&mut value, overrides)?;
            serde_path_to_error::deserialize(value).map_err(|e| sources.serde_error(e))?
        };
        scene.check(&Checker { sources })?;
        Ok(scene)
    }

    /// Reads and parses a scene file; one above [`MAX_BYTES`] is refused unread.
    pub fn load(path: &Path, overrides: &[String]) -> Result<(Self, String)> {
        let bytes =
            std::fs::metadata(path).with_context(|| format!("cannot read scene {}", path.display()))?.len();
        limits::check_size(bytes).with_context(|| format!("invalid scene {}", path.display()))?;
        let text =
            std::fs::read_to_string(path).with_context(|| format!("cannot read scene {}", path.display()))?;
        let scene =
            Self::parse(&text, overrides).with_context(|| format!("invalid scene {}", path.display()))?;
        Ok((scene, text))
    }

    /// The model's label in tables, charts and CSV rows ([`SurfaceTension::label`]).
    pub fn model(&self) -> &'static str {
        self.surface_tension.label()
    }

    /// The paper's drop, when the scene is one.
    pub fn ring(&self) -> Option<&RingDrop> {
        self.geometry.ring()
    }

    /// The engine's constants for this scene.
    pub fn discretisation(&self) -> Discretisation {
        let g = &self.geometry;
        let layout = match g {
            Geometry::Ring(ring) => Layout {
                spacing: ring.spacing,
                area_per_particle: ring_area_per_particle(ring.radius, ring.spacing, ring.particles()),
                scales: g.scales(),
                // The Laplace start holds the interior at sigma / R_eq from the first step, so
                // that no breathing mode is excited by the surface force switching on.
                initial_pressure: if ring.laplace_start {
                    self.fluid.surface_tension / ring.equivalent_radius()
                } else {
                    0.0
                },
            },
            // Each particle stands for its lattice cell.
            Geometry::Bodies(b) => Layout {
                spacing: b.spacing,
                area_per_particle: b.spacing * b.spacing,
                initial_pressure: 0.0,
                scales: g.scales(),
            },
        };
        let mut disc = Discretisation::new(self.fluid.clone(), self.numerics.clone(), layout);
        disc.body_force = self.body_force.unwrap_or(DVec2::ZERO);
        disc
    }

    /// The engine's time step at rest without `fixed_dt`: the acoustic, capillary and
    /// viscous limits (s). The force limit of Eq. 23 needs accelerations, so it is left out.
    pub fn stability_limit(&self) -> f64 {
        let mut disc = self.discretisation();
        disc.numerics.fixed_dt = None;
        time_step(&disc, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ring_counts_of_the_paper() {
        // docs/theory.md section 4: 331, 1261, 2791, 4921 particles for Nc = 11, 21, 31, 41.
        assert_eq!([11, 21, 31, 41].map(ring_particles), [331, 1261, 2791, 4921]);
        assert_eq!(ring_particles(usize::MAX), usize::MAX);
    }

    #[test]
    fn default_scene_parses() {
        let scene = Scene::parse(DEFAULT_SCENE, &[]).unwrap();
        assert_eq!(scene.ring().unwrap().rings(), 21);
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
