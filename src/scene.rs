//! Scenes: the typed YAML schema, loading with `--set` overrides, and value checks.
//!
//! Sections come in a fixed order: geometry, fluid, numerics, surface_tension, run, output.
//! Unknown keys are errors. All quantities are SI.

use anyhow::{Context, Result, bail, ensure};
use droplet_systems::params::{Fluid, Numerics, SurfaceTension};
use serde::{Deserialize, Serialize};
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
    /// Rejects a file the viewer would not recognise by its extension.
    pub fn check(&self) -> Result<()> {
        if let Self::Save { path } = self {
            ensure!(
                path.extension().is_some_and(|e| e == "rrd"),
                "output.rerun.path = {} must name a .rrd file",
                path.display()
            );
        }
        Ok(())
    }
}

impl Scene {
    /// Parses `text` and applies `overrides` (`dotted.key=yaml value`), then checks values.
    pub fn parse(text: &str, overrides: &[String]) -> Result<Self> {
        let scene: Scene = if overrides.is_empty() {
            // Straight from the text, so that errors carry line and column.
            serde_yaml::from_str(text).map_err(|e| anyhow::anyhow!("{e}"))?
        } else {
            let mut value: serde_yaml::Value = serde_yaml::from_str(text)?;
            for o in overrides {
                apply_override(&mut value, o)?;
            }
            serde_yaml::from_value(value).map_err(|e| anyhow::anyhow!("after --set: {e}"))?
        };
        scene.check()?;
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

    /// Rejects values the physics cannot run with.
    fn check(&self) -> Result<()> {
        let g = &self.geometry;
        positive("geometry.radius", g.radius)?;
        positive("geometry.spacing", g.spacing)?;
        ensure!(
            g.spacing < g.radius,
            "geometry.spacing = {} must be smaller than geometry.radius = {}",
            g.spacing,
            g.radius
        );
        let rings = g.radius / g.spacing;
        ensure!(
            (rings - rings.round()).abs() < 1e-6 * rings,
            "geometry.radius / geometry.spacing = {rings} must be a whole number of rings"
        );
        if let Some(theta) = g.stretch_theta {
            ensure!(
                theta > 0.0 && theta < std::f64::consts::PI,
                "geometry.stretch_theta = {theta} must lie in (0, pi)"
            );
        }
        let f = &self.fluid;
        positive("fluid.density", f.density)?;
        positive("fluid.sound_speed", f.sound_speed)?;
        non_negative("fluid.viscosity", f.viscosity)?;
        non_negative("fluid.surface_tension", f.surface_tension)?;
        let n = &self.numerics;
        ensure!(
            (0.5..=3.0).contains(&n.h_over_dx),
            "numerics.h_over_dx = {} must lie in [0.5, 3]",
            n.h_over_dx
        );
        ensure!(
            n.surface_threshold > 0.0 && n.surface_threshold < 2.0,
            "numerics.surface_threshold = {} must lie in (0, 2): div r is about 2 inside",
            n.surface_threshold
        );
        positive("numerics.dt_safety", n.dt_safety)?;
        if let Some(dt) = n.fixed_dt {
            positive("numerics.fixed_dt", dt)?;
        }
        ensure!(n.euler_interval >= 1, "numerics.euler_interval must be at least 1");
        positive("numerics.density_limit", n.density_limit)?;
        non_negative("numerics.clump_fraction", n.clump_fraction)?;
        positive("numerics.escape_radii", n.escape_radii)?;
        if let SurfaceTension::Iif(p) = &self.surface_tension {
            ensure!(p.strength.is_finite(), "surface_tension.strength = {} must be finite", p.strength);
        }
        match (self.run.end_time, self.run.steps) {
            (Some(t), None) => positive("run.end_time", t)?,
            (None, Some(s)) => ensure!(s > 0, "run.steps must be at least 1"),
            _ => bail!("run needs exactly one of end_time (s) and steps"),
        }
        positive("output.sample_interval", self.output.sample_interval)?;
        for &t in &self.output.snapshot_times {
            non_negative("output.snapshot_times[..]", t)?;
        }
        if let Some(sink) = &self.output.rerun {
            sink.check()?;
        }
        Ok(())
    }
}

fn positive(name: &str, v: f64) -> Result<()> {
    ensure!(v.is_finite() && v > 0.0, "{name} = {v} must be a positive finite number");
    Ok(())
}

fn non_negative(name: &str, v: f64) -> Result<()> {
    ensure!(v.is_finite() && v >= 0.0, "{name} = {v} must be a finite number >= 0");
    Ok(())
}

/// Sets `a.b.c=value` in a YAML tree; the value is parsed as YAML (a number, a word, a list).
fn apply_override(root: &mut serde_yaml::Value, assignment: &str) -> Result<()> {
    let (path, raw) =
        assignment.split_once('=').with_context(|| format!("--set {assignment}: expected key=value"))?;
    let value: serde_yaml::Value =
        serde_yaml::from_str(raw).with_context(|| format!("--set {assignment}: value is not YAML"))?;
    let mut node = root;
    for key in path.split('.') {
        ensure!(!key.is_empty(), "--set {assignment}: empty key");
        if node.is_null() {
            // An absent section (its defaults) becomes an explicit one.
            *node = serde_yaml::Value::Mapping(serde_yaml::Mapping::new());
        }
        let map = node
            .as_mapping_mut()
            .with_context(|| format!("--set {assignment}: `{key}` is not inside a section"))?;
        node = map.entry(serde_yaml::Value::String(key.to_owned())).or_insert(serde_yaml::Value::Null);
    }
    *node = value;
    Ok(())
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
