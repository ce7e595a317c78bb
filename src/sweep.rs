//! `droplet sweep SWEEP.yaml`: runs a base scene over a grid of overrides, K points at a
//! time, and writes one CSV row per point (its overrides, outcome, cost and every measured
//! error of its summary), appended as each point finishes so that an interrupted sweep
//! resumes where it stopped. Then it draws accuracy against cost, the stability map and the
//! failure onset (PNG and SVG).
//!
//! A point's overrides are `key=value` strings fed to [`Scene::parse`] exactly as `--set`
//! feeds them, so every scene field can be swept and is checked; a point that fails the
//! check gets a row with outcome "invalid" and the message instead of stopping the sweep.

use crate::charts::{
    CategoryCell, CategoryMap, CategoryPanel, FigureGrid, LabelledSeries, LineChart, ParetoChart, Series,
    SeriesStyle,
};
use crate::run::{self, Summary};
use crate::scene::{DEFAULT_SCENE, Scene};
use anyhow::{Context, Result, bail, ensure};
use droplet_systems::csf::CsfDelta;
use droplet_systems::params::SurfaceTension;
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use serde::Deserialize;
use serde_yaml::Value;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};

/// A sweep file (YAML). Unknown keys are errors.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// The base scene: a path relative to the sweep file, or `default` (the default scene).
    pub base: String,
    /// Overrides of every point, before the axes' (dotted key: YAML value), e.g. a shorter run.
    #[serde(default)]
    pub set: serde_yaml::Mapping,
    /// The grid: every combination of one value from each axis, the last axis varying fastest.
    pub axes: Vec<Axis>,
    #[serde(default)]
    pub charts: Charts,
    /// Output directory; `out/sweeps/<sweep file stem>` when absent (`--out` overrides).
    #[serde(default)]
    pub output: Option<PathBuf>,
}

/// One axis of the grid.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// The scene field it sets (dotted), or a list of fields set together, each value then a
    /// list with one entry per field.
    pub key: Keys,
    /// Its name in the charts and in `charts.map`; the key when absent (needed for a list).
    #[serde(default)]
    pub name: Option<String>,
    /// YAML values, as `--set` takes them (a number, a word, a `{model: ...}` block).
    pub values: Vec<Value>,
    /// One label per value for the charts; the values as written when absent.
    #[serde(default)]
    pub labels: Option<Vec<String>>,
}

/// The field or fields an axis sets.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum Keys {
    One(String),
    Several(Vec<String>),
}

/// Which charts to draw.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Charts {
    /// Error columns of the CSV drawn against wall seconds, one panel each.
    #[serde(default = "default_accuracy")]
    pub accuracy: Vec<String>,
    /// The two axes (by name) of the stability map and failure-onset chart; none when absent.
    #[serde(default)]
    pub map: Option<MapAxes>,
}

impl Default for Charts {
    fn default() -> Self {
        Self { accuracy: default_accuracy(), map: None }
    }
}

fn default_accuracy() -> Vec<String> {
    vec!["mode2_period_error_vs_req".into(), "kappa_rc_error".into()]
}

/// The axes of the stability map: x across, y up.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapAxes {
    pub x: String,
    pub y: String,
}

/// A measured column: its CSV name, what it is, which runs measure it, and how a summary
/// gives it.
struct Metric {
    name: &'static str,
    about: &'static str,
    start: Start,
    get: fn(&Summary) -> Option<f64>,
}

/// The runs a metric belongs to (as run.rs analyses them): an oscillation needs a stretched
/// start, a settled surface a circular one.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Start {
    Any,
    Stretched,
    Circular,
}

/// Every number of the summary that measures the physics, flattened (empty when absent).
const METRICS: &[Metric] = &[
    Metric {
        name: "max_density_error",
        about: "max |rho/rho0 - 1|",
        start: Start::Any,
        get: |s| Some(s.max_density_error),
    },
    Metric {
        name: "max_density_error_first_period",
        about: "max |rho/rho0 - 1| in the first period",
        start: Start::Any,
        get: |s| Some(s.max_density_error_first_period),
    },
    Metric {
        name: "period",
        about: "period of r_x (s)",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().map(|o| o.period),
    },
    Metric {
        name: "period_error_vs_r",
        about: "period of r_x vs T(R)",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().map(|o| o.period_error_vs_r),
    },
    Metric {
        name: "period_error_vs_req",
        about: "period of r_x vs T(R_eq)",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().map(|o| o.period_error_vs_req),
    },
    Metric {
        name: "damping_rate",
        about: "decay rate of r_x (1/s)",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().and_then(|o| o.damping_rate),
    },
    Metric {
        name: "damping_error",
        about: "decay rate of r_x vs 4 nu/R^2",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().and_then(|o| o.damping_rate.map(|g| g / o.theory_damping_rate - 1.0)),
    },
    Metric {
        name: "periods_to_5_percent",
        about: "periods until r_x decays to 5%",
        start: Start::Stretched,
        get: |s| s.oscillation.as_ref().and_then(|o| o.periods_to_5_percent),
    },
    Metric {
        name: "mode2_period",
        about: "period of a_2 (s)",
        start: Start::Stretched,
        get: |s| mode2(s).map(|m| m.period),
    },
    Metric {
        name: "mode2_period_error_vs_r",
        about: "mode-2 period vs T(R)",
        start: Start::Stretched,
        get: |s| mode2(s).map(|m| m.period_error_vs_r),
    },
    Metric {
        name: "mode2_period_error_vs_req",
        about: "mode-2 period vs T(R_eq)",
        start: Start::Stretched,
        get: |s| mode2(s).map(|m| m.period_error_vs_req),
    },
    Metric {
        name: "mode2_damping_rate",
        about: "decay rate of a_2 (1/s)",
        start: Start::Stretched,
        get: |s| mode2(s).and_then(|m| m.damping_rate),
    },
    Metric {
        name: "mode2_damping_error",
        about: "decay rate of a_2 vs 4 nu/R^2",
        start: Start::Stretched,
        get: |s| {
            let theory = s.oscillation.as_ref()?.theory_damping_rate;
            mode2(s).and_then(|m| m.damping_rate).map(|g| g / theory - 1.0)
        },
    },
    Metric {
        name: "trough_period",
        about: "2 x first trough of a_2 (s)",
        start: Start::Stretched,
        get: |s| s.mode2_trough_period.as_ref().map(|t| t.period),
    },
    Metric {
        name: "trough_period_error_vs_req",
        about: "2 x first trough of a_2 vs T(R_eq)",
        start: Start::Stretched,
        get: |s| s.mode2_trough_period.as_ref().map(|t| t.period_error_vs_req),
    },
    Metric {
        name: "kappa_rc_mean",
        about: "settled kappa R_c",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.kappa_rc_mean),
    },
    Metric {
        name: "kappa_rc_error",
        about: "settled kappa R_c - 1",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.kappa_rc_mean - 1.0),
    },
    Metric {
        name: "kappa_rc_spread",
        about: "spread of kappa R_c over the surface",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.kappa_rc_spread),
    },
    Metric {
        name: "surface_radius",
        about: "settled R_c (m)",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.surface_radius),
    },
    Metric {
        name: "interior_pressure",
        about: "settled interior pressure (Pa)",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.interior_pressure),
    },
    Metric {
        name: "pressure_error",
        about: "interior pressure vs sigma/R_c",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.pressure_error),
    },
    Metric {
        name: "pressure_error_vs_req",
        about: "interior pressure vs sigma/R_eq",
        start: Start::Circular,
        get: |s| {
            let g = &s.scene.geometry;
            let laplace = s.scene.fluid.surface_tension / (g.radius + 0.5 * g.spacing);
            s.settled.as_ref().map(|t| t.interior_pressure / laplace - 1.0)
        },
    },
    Metric {
        name: "max_speed",
        about: "settled max speed (m/s)",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.max_speed),
    },
    Metric {
        name: "capillary_number",
        about: "spurious capillary number",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.capillary_number),
    },
    Metric {
        name: "close_pair_fraction",
        about: "fraction of particles with a neighbour closer than ds/2",
        start: Start::Circular,
        get: |s| s.settled.as_ref().map(|t| t.close_pair_fraction),
    },
];

fn mode2(s: &Summary) -> Option<&run::ModeTwo> {
    s.oscillation.as_ref().and_then(|o| o.mode2.as_ref())
}

/// The columns before the axes' and after them, up to the metrics.
const HEAD_COLUMNS: [&str; 2] = ["id", "point"];
const RUN_COLUMNS: [&str; 16] = [
    "model",
    "particles",
    "h_over_dx",
    "stretch_theta",
    "status",
    "class",
    "reason",
    "failure_step",
    "failure_time",
    "steps",
    "simulated_time",
    "wall_seconds",
    "particle_steps",
    "particle_steps_per_second",
    "threads",
    "end_time",
];

/// Outcomes as the stability map colours them, in legend order.
const OUTCOMES: [(&str, (u8, u8, u8)); 5] = [
    ("completed", (44, 160, 44)),
    ("diverged", (214, 39, 40)),
    ("clumped", (255, 127, 14)),
    ("escaped", (31, 119, 180)),
    ("invalid", (150, 150, 150)),
];

/// The most kinetic-energy panels of the failure-onset chart.
const MAX_ONSET_PAIRS: usize = 6;

/// One value of an axis: what it sets and how it is shown.
struct Level {
    label: String,
    /// One `key=value` per key of the axis.
    assignments: Vec<String>,
    /// The values as written, one per key, for the CSV.
    cells: Vec<String>,
}

struct AxisLevels {
    name: String,
    keys: Vec<String>,
    levels: Vec<Level>,
}

/// One point of the grid.
pub struct Point {
    /// Stable across runs of the same sweep file: a hash of the base and the overrides.
    pub id: String,
    pub label: String,
    /// The level of each axis.
    levels: Vec<usize>,
    pub overrides: Vec<String>,
}

/// A loaded and checked sweep.
pub struct Sweep {
    base_text: String,
    axes: Vec<AxisLevels>,
    charts: Charts,
    pub points: Vec<Point>,
    /// The CSV's columns.
    header: Vec<String>,
    pub out: PathBuf,
}

/// What a sweep did.
#[derive(Debug)]
pub struct SweepReport {
    pub points: usize,
    /// Points run now; the others were in the CSV already.
    pub ran: usize,
    pub skipped: usize,
    pub csv: PathBuf,
    /// Stems of the charts written (each as .png and .svg).
    pub charts: Vec<PathBuf>,
}

impl Sweep {
    /// Reads and checks a sweep file; `out` replaces its output directory.
    pub fn load(path: &Path, out: Option<&Path>) -> Result<Self> {
        let text =
            fs::read_to_string(path).with_context(|| format!("cannot read sweep {}", path.display()))?;
        let file: SweepFile = serde_yaml::from_str(&text)
            .map_err(|e| anyhow::anyhow!("invalid sweep {}: {e}", path.display()))?;
        let stem = path.file_stem().map_or_else(|| "sweep".into(), |s| s.to_string_lossy().into_owned());
        let out = out
            .map(Path::to_path_buf)
            .or_else(|| file.output.clone())
            .unwrap_or_else(|| Path::new("out/sweeps").join(stem));
        let dir = path.parent().unwrap_or(Path::new("."));
        Self::new(file, dir, out).with_context(|| format!("invalid sweep {}", path.display()))
    }

    fn new(file: SweepFile, dir: &Path, out: PathBuf) -> Result<Self> {
        let base_text = if file.base == "default" {
            DEFAULT_SCENE.to_owned()
        } else {
            let path = dir.join(&file.base);
            fs::read_to_string(&path)
                .with_context(|| format!("base: cannot read scene {}", path.display()))?
        };
        let mut common = Vec::new();
        for (key, value) in &file.set {
            let key =
                key.as_str().with_context(|| format!("set: key {} is not a dotted field name", flow(key)))?;
            common.push(format!("{key}={}", flow(value)));
        }
        Scene::parse(&base_text, &common).context("base with `set`")?;
        ensure!(!file.axes.is_empty(), "axes: at least one axis is needed");
        let axes = file.axes.iter().enumerate().map(|(i, a)| levels(i, a)).collect::<Result<Vec<_>>>()?;
        let mut names = HashSet::new();
        for axis in &axes {
            ensure!(
                names.insert(axis.name.as_str()),
                "axes: two axes are named `{}`; give one a `name`",
                axis.name
            );
        }
        let mut keys = HashSet::new();
        for key in axes.iter().flat_map(|a| &a.keys) {
            ensure!(keys.insert(key.as_str()), "axes: `{key}` is swept by two axes");
        }
        for column in &file.charts.accuracy {
            ensure!(
                METRICS.iter().any(|m| m.name == column),
                "charts.accuracy: no error column `{column}`; the columns are {}",
                METRICS.iter().map(|m| m.name).collect::<Vec<_>>().join(", ")
            );
        }
        if let Some(map) = &file.charts.map {
            for (field, name) in [("x", &map.x), ("y", &map.y)] {
                ensure!(
                    axes.iter().any(|a| &a.name == name),
                    "charts.map.{field}: no axis named `{name}`; the axes are {}",
                    axes.iter().map(|a| a.name.as_str()).collect::<Vec<_>>().join(", ")
                );
            }
            ensure!(map.x != map.y, "charts.map: x and y are both `{}`", map.x);
        }
        let points = grid(&axes)
            .into_iter()
            .map(|levels| {
                let mut overrides = common.clone();
                let mut labels = Vec::new();
                for (axis, &l) in axes.iter().zip(&levels) {
                    overrides.extend(axis.levels[l].assignments.iter().cloned());
                    labels.push(axis.levels[l].label.as_str());
                }
                let key = std::iter::once(file.base.as_str()).chain(overrides.iter().map(String::as_str));
                Point { id: format!("{:016x}", fnv1a(key)), label: labels.join(", "), levels, overrides }
            })
            .collect();
        let header = HEAD_COLUMNS
            .iter()
            .map(|c| c.to_string())
            .chain(axes.iter().flat_map(|a| a.keys.iter().cloned()))
            .chain(RUN_COLUMNS.iter().map(|c| c.to_string()))
            .chain(METRICS.iter().map(|m| m.name.to_string()))
            .collect();
        Ok(Self { base_text, axes, charts: file.charts, points, header, out })
    }

    /// The cell of `row` (one of this sweep's) in `column`.
    fn cell<'a>(&self, row: &'a [String], column: &str) -> &'a str {
        self.header.iter().position(|h| h == column).and_then(|k| row.get(k)).map_or("", String::as_str)
    }

    /// The scene of a point: the base with its overrides, checked.
    pub fn scene(&self, point: &Point) -> Result<Scene> {
        Scene::parse(&self.base_text, &point.overrides)
    }

    /// Runs one point: its row, or an error when its outputs cannot be written.
    fn run_point(&self, point: &Point, progress: ProgressBar) -> Result<Vec<String>> {
        match self.scene(point) {
            Err(e) => Ok(self.row(point, Err(&format!("{e:#}")))),
            Ok(scene) => {
                let dir = self.out.join("points").join(&point.id);
                let record = run::run_until(&scene, &dir, &AtomicBool::new(false), progress)
                    .with_context(|| format!("point {} ({})", point.id, point.label))?;
                Ok(self.row(point, Ok(&record.summary)))
            }
        }
    }

    /// The CSV row of a point that ran, or that was invalid with the message.
    fn row(&self, point: &Point, result: Result<&Summary, &str>) -> Vec<String> {
        let mut cells = vec![point.id.clone(), point.label.clone()];
        for (axis, &l) in self.axes.iter().zip(&point.levels) {
            cells.extend(axis.levels[l].cells.iter().cloned());
        }
        let number =
            |v: Option<f64>| v.filter(|v| v.is_finite()).map_or_else(String::new, |v| format!("{v:e}"));
        match result {
            Err(message) => {
                cells.extend(RUN_COLUMNS.iter().map(|&c| match c {
                    "status" => "invalid".to_owned(),
                    "reason" => message.to_owned(),
                    _ => String::new(),
                }));
                cells.extend(METRICS.iter().map(|_| String::new()));
            }
            Ok(s) => {
                let o = &s.outcome;
                let failed = o.class.is_some();
                cells.extend(RUN_COLUMNS.iter().map(|&c| match c {
                    "model" => model_name(&s.scene.surface_tension).to_owned(),
                    "particles" => s.particles.to_string(),
                    "h_over_dx" => number(Some(s.scene.numerics.h_over_dx)),
                    "stretch_theta" => number(s.scene.geometry.stretch_theta),
                    "status" => o.status.to_owned(),
                    "class" => o.class.unwrap_or_default().to_owned(),
                    "reason" => o.reason.clone().unwrap_or_default(),
                    "failure_step" => {
                        if failed {
                            o.step.to_string()
                        } else {
                            String::new()
                        }
                    }
                    "failure_time" => number(failed.then_some(o.time)),
                    "steps" => s.steps.to_string(),
                    "simulated_time" => number(Some(s.simulated_time)),
                    "wall_seconds" => number(Some(s.wall_seconds)),
                    "particle_steps" => (s.particles as u64 * s.steps).to_string(),
                    "particle_steps_per_second" => number(Some(s.particle_steps_per_second)),
                    "threads" => s.threads.to_string(),
                    "end_time" => number(s.scene.run.end_time),
                    other => unreachable!("run column {other} has no value"),
                }));
                cells.extend(METRICS.iter().map(|m| number((m.get)(s))));
            }
        }
        cells
    }
}

/// The name a chart groups by: the model, with the delta form for the paper's literal CSF.
fn model_name(model: &SurfaceTension) -> &'static str {
    match model {
        SurfaceTension::None => "none",
        SurfaceTension::Csf(p) if p.delta == CsfDelta::Literal => "csf-literal",
        SurfaceTension::Csf(_) => "csf",
        SurfaceTension::Iif(_) => "iif",
    }
}

/// Checks axis `i` and spells out its levels.
fn levels(i: usize, axis: &Axis) -> Result<AxisLevels> {
    let at = format!("axes[{i}]");
    let keys = match &axis.key {
        Keys::One(k) => vec![k.clone()],
        Keys::Several(ks) => ks.clone(),
    };
    ensure!(!keys.is_empty(), "{at}.key: no field named");
    for k in &keys {
        ensure!(
            !k.is_empty() && !k.contains('=') && k.split('.').all(|part| !part.is_empty()),
            "{at}.key: `{k}` is not a dotted field name"
        );
    }
    let name = match (&axis.name, &axis.key) {
        (Some(n), _) => n.clone(),
        (None, Keys::One(k)) => k.clone(),
        (None, Keys::Several(_)) => bail!("{at}.name: an axis that sets several fields needs a name"),
    };
    ensure!(!axis.values.is_empty(), "{at}.values: no values");
    if let Some(labels) = &axis.labels {
        ensure!(
            labels.len() == axis.values.len(),
            "{at}.labels: {} labels for {} values",
            labels.len(),
            axis.values.len()
        );
    }
    let mut levels = Vec::new();
    for (j, value) in axis.values.iter().enumerate() {
        let parts: Vec<&Value> = match (&axis.key, value) {
            (Keys::One(_), v) => vec![v],
            (Keys::Several(_), Value::Sequence(items)) if items.len() == keys.len() => items.iter().collect(),
            (Keys::Several(_), _) => {
                bail!("{at}.values[{j}]: a list of {} values (one per key) is expected", keys.len())
            }
        };
        let cells: Vec<String> = parts.iter().map(|v| flow(v)).collect();
        let label = axis.labels.as_ref().map_or_else(|| cells.join(", "), |l| l[j].clone());
        let assignments = keys.iter().zip(&cells).map(|(k, v)| format!("{k}={v}")).collect();
        levels.push(Level { label, assignments, cells });
    }
    Ok(AxisLevels { name, keys, levels })
}

/// Every combination of levels, the last axis varying fastest.
fn grid(axes: &[AxisLevels]) -> Vec<Vec<usize>> {
    let mut combos = vec![Vec::new()];
    for axis in axes {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                (0..axis.levels.len()).map(move |l| {
                    let mut c = c.clone();
                    c.push(l);
                    c
                })
            })
            .collect();
    }
    combos
}

/// A YAML value on one line, in the flow form that `--set` reads back as the same value.
fn flow(value: &Value) -> String {
    match value {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => {
            let plain = !s.is_empty()
                && s.chars().all(|c| c.is_alphanumeric() || "_.-+/ ".contains(c))
                && serde_yaml::from_str::<Value>(s).is_ok_and(|v| &v == value);
            if plain { s.clone() } else { serde_json::to_string(s).unwrap_or_else(|_| s.clone()) }
        }
        Value::Sequence(items) => format!("[{}]", items.iter().map(flow).collect::<Vec<_>>().join(", ")),
        Value::Mapping(map) => format!(
            "{{{}}}",
            map.iter().map(|(k, v)| format!("{}: {}", flow(k), flow(v))).collect::<Vec<_>>().join(", ")
        ),
        Value::Tagged(t) => format!("{} {}", t.tag, flow(&t.value)),
    }
}

/// 64-bit FNV-1a over the parts, each ended by a newline: the same on every platform and
/// Rust version (std's hasher promises neither), so ids survive a rebuild.
fn fnv1a<'a>(parts: impl Iterator<Item = &'a str>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in parts.flat_map(|p| p.bytes().chain(std::iter::once(b'\n'))) {
        h ^= u64::from(byte);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// Runs the sweep in `path` with up to `jobs` points at a time; see the module doc.
pub fn sweep(path: &Path, jobs: usize, out: Option<&Path>) -> Result<SweepReport> {
    let sweep = Sweep::load(path, out)?;
    fs::create_dir_all(&sweep.out).with_context(|| format!("cannot create {}", sweep.out.display()))?;
    let csv = sweep.out.join("sweep.csv");
    let (results, done) = Results::open(&csv, &sweep.header)?;
    let pending: Vec<&Point> = sweep.points.iter().filter(|p| !done.contains(&p.id)).collect();
    let skipped = sweep.points.len() - pending.len();
    run_points(&sweep, &pending, jobs, &Mutex::new(results))?;
    let table = Table::read(&csv)?;
    let charts = sweep.draw(&table)?;
    Ok(SweepReport { points: sweep.points.len(), ran: pending.len(), skipped, csv, charts })
}

/// Runs `pending` on `jobs` workers, each with its own rayon pool of max(1, cores/jobs)
/// threads, appending each row as its point finishes. The first error stops the sweep.
fn run_points(sweep: &Sweep, pending: &[&Point], jobs: usize, results: &Mutex<Results>) -> Result<()> {
    let jobs = jobs.clamp(1, pending.len().max(1));
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = (cores / jobs).max(1);
    let multi = MultiProgress::new();
    let total = multi.add(ProgressBar::new(pending.len() as u64)).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} points [{elapsed_precise} < {eta_precise}] {msg}")
            .expect("valid template"),
    );
    // Above the bars on a terminal; straight to stderr (a log) when the bars are hidden.
    let say = |line: String| {
        if multi.is_hidden() { eprintln!("{line}") } else { multi.suspend(|| eprintln!("{line}")) }
    };
    say(format!(
        "sweep: {} points, {} to run, {jobs} at a time on {threads} threads each; {}",
        sweep.points.len(),
        pending.len(),
        sweep.out.display()
    ));
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let work = || -> Result<()> {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().context("thread pool")?;
        while !stop.load(Ordering::Relaxed) {
            let Some(point) = pending.get(next.fetch_add(1, Ordering::Relaxed)) else { break };
            let bar = multi.add(ProgressBar::new(1000));
            let row = pool.install(|| sweep.run_point(point, bar.clone()));
            multi.remove(&bar);
            let row = row.inspect_err(|_| stop.store(true, Ordering::Relaxed))?;
            results.lock().unwrap_or_else(PoisonError::into_inner).append(&row)?;
            total.inc(1);
            let wall = sweep
                .cell(&row, "wall_seconds")
                .parse::<f64>()
                .map_or(String::new(), |w| format!(" in {w:.1} s"));
            say(format!(
                "  {}/{} {} ({}): {} {}{wall}",
                total.position(),
                pending.len(),
                point.label,
                point.id,
                sweep.cell(&row, "status"),
                sweep.cell(&row, "reason"),
            ));
        }
        Ok(())
    };
    let outcomes: Vec<Result<()>> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..jobs).map(|_| s.spawn(work)).collect();
        workers.into_iter().map(|w| w.join().unwrap_or_else(|e| std::panic::resume_unwind(e))).collect()
    });
    total.finish_and_clear();
    outcomes.into_iter().collect()
}

/// sweep.csv, open for appending whole rows.
struct Results {
    file: File,
    path: PathBuf,
}

impl Results {
    /// Opens (or starts) `path` with `header`, and returns the ids of the rows already in it.
    /// A last line without its newline (the sweep was killed while writing it) is dropped.
    fn open(path: &Path, header: &[String]) -> Result<(Self, HashSet<String>)> {
        let text = match fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
        };
        let whole = text.rfind('\n').map_or(0, |k| k + 1);
        let mut lines = text[..whole].lines();
        let expected = csv_line(header);
        let fresh = match lines.next() {
            None => true,
            Some(first) if first == expected.trim_end() => false,
            Some(_) => {
                bail!("{} holds another sweep's columns; remove it or choose another --out", path.display())
            }
        };
        let done = lines.filter_map(|l| parse_csv_line(l).into_iter().next()).collect();
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        file.set_len(whole as u64).with_context(|| format!("cannot truncate {}", path.display()))?;
        let mut results = Self { file, path: path.to_owned() };
        if fresh {
            results.write(&expected)?;
        }
        Ok((results, done))
    }

    fn append(&mut self, cells: &[String]) -> Result<()> {
        self.write(&csv_line(cells))
    }

    /// One write of one whole line, flushed to disk: a kill leaves whole rows, or one cut
    /// short that the next start drops.
    fn write(&mut self, line: &str) -> Result<()> {
        self.file
            .write_all(line.as_bytes())
            .with_context(|| format!("cannot write {}", self.path.display()))?;
        self.file.sync_data().with_context(|| format!("cannot write {}", self.path.display()))
    }
}

/// One CSV line with its newline; cells with a comma or a quote are quoted, newlines dropped.
fn csv_line(cells: &[String]) -> String {
    let quoted: Vec<String> = cells
        .iter()
        .map(|c| {
            let c = c.replace(['\n', '\r'], " ");
            if c.contains([',', '"']) { format!("\"{}\"", c.replace('"', "\"\"")) } else { c }
        })
        .collect();
    quoted.join(",") + "\n"
}

/// The cells of one CSV line (quotes as [`csv_line`] writes them).
fn parse_csv_line(line: &str) -> Vec<String> {
    let mut cells = Vec::new();
    let mut cell = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => cells.push(std::mem::take(&mut cell)),
            _ => cell.push(c),
        }
    }
    cells.push(cell);
    cells
}

/// A CSV file in memory: its header and rows.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    pub fn read(path: &Path) -> Result<Self> {
        let text = fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let mut lines = text.lines().map(parse_csv_line);
        let header = lines.next().with_context(|| format!("{} is empty", path.display()))?;
        Ok(Self { header, rows: lines.collect() })
    }

    pub fn rows(&self) -> &[Vec<String>] {
        &self.rows
    }

    /// The cell of `row` in `column`, empty when either is absent.
    pub fn cell<'a>(&'a self, row: &'a [String], column: &str) -> &'a str {
        self.header.iter().position(|h| h == column).and_then(|k| row.get(k)).map_or("", String::as_str)
    }

    fn number(&self, row: &[String], column: &str) -> Option<f64> {
        self.cell(row, column).parse().ok().filter(|v: &f64| v.is_finite())
    }

    /// The last row of each id.
    fn by_id(&self) -> HashMap<&str, &[String]> {
        self.rows.iter().filter_map(|r| Some((r.first()?.as_str(), r.as_slice()))).collect()
    }
}

impl Sweep {
    /// Draws the charts the sweep file asks for from the rows of its points.
    fn draw(&self, table: &Table) -> Result<Vec<PathBuf>> {
        let rows = table.by_id();
        let mut written = Vec::new();
        if !self.charts.accuracy.is_empty() {
            let stem = self.out.join("accuracy_vs_cost");
            let panels = self.accuracy_panels(table, &rows);
            FigureGrid { title: "Accuracy against cost (completed runs)", panels: &panels, columns: 2 }
                .write(&stem)?;
            written.push(stem);
        }
        if let Some(map) = &self.charts.map {
            let x = self.axes.iter().position(|a| a.name == map.x).expect("checked on load");
            let y = self.axes.iter().position(|a| a.name == map.y).expect("checked on load");
            let panels = self.map_panels(x, y);
            let stem = self.out.join("stability_map");
            self.stability_map(table, &rows, (x, y), &panels, &stem)?;
            written.push(stem);
            let stem = self.out.join("failure_onset");
            self.failure_onset(table, &rows, (x, y), &panels, &stem)?;
            written.push(stem);
        }
        Ok(written)
    }

    /// One panel per error column: |error| against wall seconds, a series per model.
    fn accuracy_panels(&self, table: &Table, rows: &HashMap<&str, &[String]>) -> Vec<ParetoChart> {
        self.charts
            .accuracy
            .iter()
            .map(|column| {
                let metric = METRICS.iter().find(|m| m.name == column).expect("checked on load");
                // Per model: the points, and the runs of its kind that gave no value.
                #[derive(Default)]
                struct ModelPoints {
                    points: Vec<(f64, f64, String)>,
                    missing: Vec<String>,
                }
                let mut series: BTreeMap<String, ModelPoints> = BTreeMap::new();
                for point in &self.points {
                    let Some(row) = rows.get(point.id.as_str()) else { continue };
                    let stretched = !table.cell(row, "stretch_theta").is_empty();
                    let measured_here = match metric.start {
                        Start::Any => true,
                        Start::Stretched => stretched,
                        Start::Circular => !stretched,
                    };
                    if table.cell(row, "status") != "completed" || !measured_here {
                        continue;
                    }
                    // Labelled by resolution: N, and h/Δs where it is not the default 1.
                    let h = table.number(row, "h_over_dx").filter(|&h| h != 1.0);
                    let label = format!(
                        "N={}{}",
                        table.cell(row, "particles"),
                        h.map_or(String::new(), |h| format!(" h={h}ds"))
                    );
                    let entry = series.entry(table.cell(row, "model").to_uppercase()).or_default();
                    match (table.number(row, "wall_seconds"), table.number(row, column)) {
                        (Some(wall), Some(error)) => entry.points.push((wall, 100.0 * error.abs(), label)),
                        _ => entry.missing.push(label),
                    }
                }
                ParetoChart {
                    title: format!("{} ({column})", metric.about),
                    x_label: "wall time (s)".into(),
                    y_label: "|error| (%)".into(),
                    series: series
                        .into_iter()
                        .map(|(model, ModelPoints { points, missing })| LabelledSeries {
                            label: if missing.is_empty() {
                                model
                            } else {
                                format!("{model} (no value at {})", missing.join(", "))
                            },
                            points,
                        })
                        .collect(),
                }
            })
            .collect()
    }

    /// The points of each map panel (one per combination of the other axes' levels), with its title.
    fn map_panels(&self, x: usize, y: usize) -> Vec<(String, Vec<&Point>)> {
        let others: Vec<usize> = (0..self.axes.len()).filter(|&k| k != x && k != y).collect();
        let mut panels: Vec<(Vec<usize>, String, Vec<&Point>)> = Vec::new();
        for point in &self.points {
            let key: Vec<usize> = others.iter().map(|&k| point.levels[k]).collect();
            match panels.iter_mut().find(|p| p.0 == key) {
                Some(p) => p.2.push(point),
                None => {
                    let title =
                        others.iter().map(|&k| self.level_text(k, point)).collect::<Vec<_>>().join(", ");
                    panels.push((key, title, vec![point]));
                }
            }
        }
        panels.into_iter().map(|(_, title, points)| (title, points)).collect()
    }

    fn stability_map(
        &self,
        table: &Table,
        rows: &HashMap<&str, &[String]>,
        (x, y): (usize, usize),
        panels: &[(String, Vec<&Point>)],
        stem: &Path,
    ) -> Result<()> {
        let longest =
            table.rows().iter().filter_map(|r| table.number(r, "simulated_time")).fold(0.0, f64::max);
        let panels: Vec<CategoryPanel> = panels
            .iter()
            .map(|(title, points)| CategoryPanel {
                title: title.clone(),
                cells: points
                    .iter()
                    .filter_map(|p| {
                        let row = rows.get(p.id.as_str())?;
                        let (category, failed_at) = outcome_of(table, row);
                        Some(CategoryCell {
                            column: p.levels[x],
                            row: p.levels[y],
                            category,
                            // Earlier failures darker: the shade is the time the run lasted.
                            intensity: failed_at.map_or(1.0, |t| 1.0 - 0.7 * t / longest.max(t)),
                            text: failed_at.map_or_else(String::new, milliseconds),
                        })
                    })
                    .collect(),
            })
            .collect();
        let ticks = |k: usize| self.axes[k].levels.iter().map(|l| l.label.clone()).collect::<Vec<_>>();
        let categories: Vec<(&str, (u8, u8, u8))> = OUTCOMES.to_vec();
        CategoryMap {
            title: "Stability map: outcome of each run",
            x_label: &self.axes[x].name,
            y_label: &self.axes[y].name,
            x_ticks: &ticks(x),
            y_ticks: &ticks(y),
            categories: &categories,
            note: &["text: failure time", "lighter: failed later"],
            panels: &panels,
            columns: 2,
        }
        .write(stem)
    }

    /// Kinetic energy against time for neighbouring map cells whose outcome flips from
    /// completed to failed, one panel per pair.
    fn failure_onset(
        &self,
        table: &Table,
        rows: &HashMap<&str, &[String]>,
        (x, y): (usize, usize),
        panels: &[(String, Vec<&Point>)],
        stem: &Path,
    ) -> Result<()> {
        let status = |p: &Point| rows.get(p.id.as_str()).map_or("", |r| table.cell(r, "status"));
        let label = |k: usize, p: &Point| self.axes[k].levels[p.levels[k]].label.clone();
        let others: Vec<usize> = (0..self.axes.len()).filter(|&k| k != x && k != y).collect();
        let mut per_panel: Vec<Vec<(String, Vec<Series>)>> = panels
            .iter()
            .map(|(_, points)| {
                let mut flips = [Vec::new(), Vec::new()];
                for (slot, (k, other)) in [(x, y), (y, x)].into_iter().enumerate() {
                    for a in points {
                        let next = points
                            .iter()
                            .find(|b| b.levels[k] == a.levels[k] + 1 && b.levels[other] == a.levels[other]);
                        let Some(b) = next else { continue };
                        let pair = match (status(a), status(b)) {
                            ("completed", "failed") => [*a, *b],
                            ("failed", "completed") => [*b, *a],
                            _ => continue,
                        };
                        let series: Vec<Series> = pair
                            .iter()
                            .zip([SeriesStyle::Line, SeriesStyle::Dashed])
                            .map(|(p, style)| Series {
                                label: format!(
                                    "{} = {}: {}",
                                    self.axes[k].name,
                                    label(k, p),
                                    outcome_text(table, rows, p)
                                ),
                                points: self.kinetic_energy(p),
                                style,
                            })
                            .collect();
                        // A run that failed before its second sample shows nothing.
                        if series[1].points.iter().filter(|q| q.1 > 0.0).count() < 2 {
                            continue;
                        }
                        // Labels only (the figure title names the axes), to fit the panel.
                        let fixed: Vec<String> =
                            others.iter().chain([&other]).map(|&o| label(o, a)).collect();
                        let name = format!("{}: {} -> {}", fixed.join(", "), label(k, a), label(k, b));
                        flips[slot].push((name, series));
                    }
                }
                // Both axes' edges in turn, taken from the back.
                let [mut along_x, mut along_y] = flips;
                let mut mixed = Vec::new();
                while !along_x.is_empty() || !along_y.is_empty() {
                    mixed.extend(along_y.pop());
                    mixed.extend(along_x.pop());
                }
                mixed
            })
            .collect();
        // Pairs from every panel in turn, so that each shows its edge.
        let mut chosen = Vec::new();
        while chosen.len() < MAX_ONSET_PAIRS && per_panel.iter().any(|p| !p.is_empty()) {
            for pairs in &mut per_panel {
                if chosen.len() < MAX_ONSET_PAIRS
                    && let Some(pair) = pairs.pop()
                {
                    chosen.push(pair);
                }
            }
        }
        let charts: Vec<LineChart> = chosen
            .iter()
            .map(|(name, series)| LineChart {
                title: name,
                x_label: "t (s)",
                y_label: "kinetic energy (J/m)",
                series,
                log_x: false,
                log_y: true,
            })
            .collect();
        let title = format!(
            "Failure onset: kinetic energy either side of the stable edge (x: {}, y: {})",
            self.axes[x].name, self.axes[y].name
        );
        FigureGrid { title: &title, panels: &charts, columns: 2 }.write(stem)
    }

    /// "name = label" of axis `k` at `point`.
    fn level_text(&self, k: usize, point: &Point) -> String {
        format!("{} = {}", self.axes[k].name, self.axes[k].levels[point.levels[k]].label)
    }

    /// (t, kinetic energy) from the point's timeseries.csv; empty when it has none.
    fn kinetic_energy(&self, point: &Point) -> Vec<(f64, f64)> {
        let Ok(table) = Table::read(&self.out.join("points").join(&point.id).join("timeseries.csv")) else {
            return Vec::new();
        };
        table
            .rows()
            .iter()
            .filter_map(|r| Some((table.number(r, "time")?, table.number(r, "kinetic_energy")?)))
            .collect()
    }
}

/// "completed", or the failure class and time, of a point's row.
fn outcome_text(table: &Table, rows: &HashMap<&str, &[String]>, point: &Point) -> String {
    let row = rows.get(point.id.as_str()).copied().unwrap_or_default();
    match table.cell(row, "class") {
        "" => table.cell(row, "status").to_owned(),
        class => {
            format!("{class} at {}", milliseconds(table.number(row, "failure_time").unwrap_or(f64::NAN)))
        }
    }
}

/// A time in ms with two significant digits below 1 ms.
fn milliseconds(t: f64) -> String {
    let ms = 1e3 * t;
    if ms < 1.0 { format!("{ms:.2} ms") } else { format!("{ms:.1} ms") }
}

/// The map category of a row and, for a failed run, the time it failed.
fn outcome_of(table: &Table, row: &[String]) -> (usize, Option<f64>) {
    let by_name = |name: &str| OUTCOMES.iter().position(|o| o.0 == name);
    match table.cell(row, "status") {
        "failed" => (by_name(table.cell(row, "class")).unwrap_or(1), table.number(row, "failure_time")),
        status => (by_name(status).unwrap_or(OUTCOMES.len() - 1), None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_lines_round_trip_quotes_and_commas() {
        let cells: Vec<String> = ["a", "b,c", "say \"hi\"", "", "x\ny"].map(String::from).to_vec();
        let line = csv_line(&cells);
        assert!(line.ends_with('\n') && line.matches('\n').count() == 1, "{line:?}");
        let back = parse_csv_line(line.trim_end());
        assert_eq!(back, ["a", "b,c", "say \"hi\"", "", "x y"]);
    }

    #[test]
    fn flow_values_read_back_as_the_same_yaml() {
        for text in [
            "5",
            "6.666666666666667e-5",
            "{model: iif, strength: 0.0274}",
            "[1, two, null]",
            "\"a: b\"",
            "yes",
        ] {
            let value: Value = serde_yaml::from_str(text).unwrap();
            let back: Value = serde_yaml::from_str(&flow(&value)).unwrap();
            assert_eq!(back, value, "{text} -> {}", flow(&value));
        }
    }

    #[test]
    fn ids_are_stable_and_distinct() {
        // Fixed forever: a changed hash would re-run every finished sweep.
        assert_eq!(fnv1a(["a"].into_iter()), 0x089b_dc07_b544_e7b2);
        assert_ne!(fnv1a(["ab", "c"].into_iter()), fnv1a(["a", "bc"].into_iter()));
    }
}
