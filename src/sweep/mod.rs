//! `droplet sweep SWEEP.yaml`: runs a base scene over a grid of overrides, K points at a
//! time, and writes one CSV row per point (its overrides, outcome, cost and every measured
//! error of its summary), appended as each point finishes so that an interrupted sweep
//! resumes where it stopped. Then it draws accuracy against cost, the stability map and the
//! failure onset (PNG and SVG).
//!
//! A point's overrides are `key=value` strings fed to [`Scene::parse`] exactly as `--set`
//! feeds them, so every scene field can be swept and is checked; a point that fails the
//! check gets a row with status `invalid` and the message instead of stopping the sweep. The
//! file and its grid are [`file`], the rows [`results`], the charts [`charts`]; points run
//! through the one job runner of [`crate::jobs`].
//!
//! On a cluster ([`slurm`]) every point is a task of a job array that runs [`point`]: it
//! writes its row to `points/<id>/row.csv` (no file shared between tasks), and [`collect`],
//! or any later run of the sweep, appends those rows to sweep.csv before it runs anything.

pub(crate) mod charts;
pub mod file;
mod results;
pub mod slurm;

pub use results::{PointStatus, RunColumns};

use crate::jobs::Runner;
use crate::run;
use crate::scene::{DEFAULT_SCENE, Scene};
use crate::tables::Table;
use anyhow::{Context, Result, ensure};
use file::{AxisLevels, SweepFile, flow, fnv1a, grid, levels};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use results::{METRICS, Results, Row, columns, finished, metric_values, read_point_row, write_point_row};
use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::{Mutex, PoisonError};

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
    charts: file::Charts,
    pub points: Vec<Point>,
    /// The CSV's columns.
    columns: Vec<String>,
    pub out: PathBuf,
}

/// The file in a point's directory that holds its row when the point ran alone (`--point`).
const POINT_ROW: &str = "row.csv";

/// What a sweep did.
#[derive(Debug)]
pub struct SweepReport {
    pub points: usize,
    /// Points run now; the others were in the CSV already, or in their row files.
    pub ran: usize,
    pub skipped: usize,
    /// Rows appended to the CSV from the points' row files.
    pub merged: usize,
    /// Indices of the points that have no row yet (only `--collect` leaves any).
    pub missing: Vec<usize>,
    pub csv: PathBuf,
    /// Stems of the charts written (each as .png and .svg).
    pub charts: Vec<PathBuf>,
}

/// What `--point` did.
#[derive(Debug)]
pub struct PointReport {
    pub id: String,
    pub label: String,
    /// False when the point had a row already and did not run again.
    pub ran: bool,
    /// Where its row is: its row file, or sweep.csv.
    pub row: PathBuf,
}

impl Sweep {
    /// Reads and checks a sweep file; `out` replaces its output directory.
    pub fn load(path: &Path, out: Option<&Path>) -> Result<Self> {
        let text =
            fs::read_to_string(path).with_context(|| format!("cannot read sweep {}", path.display()))?;
        crate::scene::check_text(&text).with_context(|| format!("invalid sweep {}", path.display()))?;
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
        let columns = columns(axes.iter().flat_map(|a| a.keys.iter().cloned()))?;
        Ok(Self { base_text, axes, charts: file.charts, points, columns, out })
    }

    /// The scene of a point: the base with its overrides, checked.
    pub fn scene(&self, point: &Point) -> Result<Scene> {
        Scene::parse(&self.base_text, &point.overrides)
    }

    /// Runs one point: its run's columns and metrics, or an error when its outputs cannot
    /// be written.
    fn run_point(&self, point: &Point, progress: ProgressBar) -> Result<(RunColumns, Vec<Option<f64>>)> {
        match self.scene(point) {
            Err(e) => Ok((RunColumns::invalid(&format!("{e:#}")), metric_values(None))),
            Ok(scene) => {
                let dir = self.point_dir(point);
                let record = run::run_until(&scene, &dir, &AtomicBool::new(false), progress)
                    .with_context(|| format!("point {} ({})", point.id, point.label))?;
                Ok((RunColumns::ran(&record.summary), metric_values(Some(&record.summary))))
            }
        }
    }

    fn point_dir(&self, point: &Point) -> PathBuf {
        self.out.join("points").join(&point.id)
    }

    /// Appends to sweep.csv the rows of point tasks (their row files) for the points not
    /// `done`, in grid order, adding them to `done`; returns how many.
    fn merge_point_rows(&self, results: &mut Results, done: &mut HashSet<String>) -> Result<usize> {
        let mut merged = 0;
        for point in &self.points {
            if done.contains(&point.id) {
                continue;
            }
            let path = self.point_dir(point).join(POINT_ROW);
            if let Some(record) = read_point_row(&path, &self.columns, &point.id)? {
                results.append_record(&record)?;
                done.insert(point.id.clone());
                merged += 1;
            }
        }
        Ok(merged)
    }

    /// Opens sweep.csv (creating the output directory) and merges the point tasks' rows into
    /// it: the CSV, the ids it holds, and how many were merged.
    fn open_results(&self) -> Result<(Results, HashSet<String>, usize)> {
        fs::create_dir_all(&self.out).with_context(|| format!("cannot create {}", self.out.display()))?;
        let (mut results, mut done) = Results::open(&self.out.join("sweep.csv"), &self.columns)?;
        let merged = self.merge_point_rows(&mut results, &mut done)?;
        Ok((results, done, merged))
    }

    /// Draws the charts of sweep.csv as it stands: its path and the charts' stems.
    fn draw_csv(&self) -> Result<(PathBuf, Vec<PathBuf>)> {
        let csv = self.out.join("sweep.csv");
        let charts = self.draw(&Table::read(&csv)?)?;
        Ok((csv, charts))
    }

    /// The values a point's row gives its swept keys, as written in the sweep file.
    fn swept_values(&self, point: &Point) -> Vec<&str> {
        self.axes
            .iter()
            .zip(&point.levels)
            .flat_map(|(axis, &l)| axis.levels[l].cells.iter().map(String::as_str))
            .collect()
    }
}

/// Runs the sweep in `path` with up to `jobs` points at a time; see the module doc.
pub fn sweep(path: &Path, jobs: usize, out: Option<&Path>) -> Result<SweepReport> {
    let sweep = Sweep::load(path, out)?;
    let (results, done, merged) = sweep.open_results()?;
    let pending: Vec<&Point> = sweep.points.iter().filter(|p| !done.contains(&p.id)).collect();
    let skipped = sweep.points.len() - pending.len();
    let results = Mutex::new(results);
    run_points(&sweep, &pending, jobs, |row| {
        results.lock().unwrap_or_else(PoisonError::into_inner).append(row)
    })?;
    let (csv, charts) = sweep.draw_csv()?;
    Ok(SweepReport {
        points: sweep.points.len(),
        ran: pending.len(),
        skipped,
        merged,
        missing: Vec::new(),
        csv,
        charts,
    })
}

/// Appends the point tasks' rows to sweep.csv and draws the charts, running nothing; the
/// report names the points that still have no row.
pub fn collect(path: &Path, out: Option<&Path>) -> Result<SweepReport> {
    let sweep = Sweep::load(path, out)?;
    let (_, done, merged) = sweep.open_results()?;
    let missing: Vec<usize> =
        (0..sweep.points.len()).filter(|&k| !done.contains(&sweep.points[k].id)).collect();
    let (csv, charts) = sweep.draw_csv()?;
    let skipped = sweep.points.len() - missing.len();
    Ok(SweepReport { points: sweep.points.len(), ran: 0, skipped, merged, missing, csv, charts })
}

/// Runs point `index` (counted from 0 in grid order) alone and writes its row to its row
/// file, unless sweep.csv or its row file holds its row already. It writes nothing outside
/// the point's directory, so that the tasks of a job array never share a file.
pub fn point(path: &Path, out: Option<&Path>, index: usize) -> Result<PointReport> {
    let sweep = Sweep::load(path, out)?;
    let n = sweep.points.len();
    let point = sweep
        .points
        .get(index)
        .with_context(|| format!("--point {index}: the sweep has {n} points, numbered 0 to {}", n - 1))?;
    let report = |ran, row| PointReport { id: point.id.clone(), label: point.label.clone(), ran, row };
    let csv = sweep.out.join("sweep.csv");
    if finished(&csv, &sweep.columns)?.contains(&point.id) {
        return Ok(report(false, csv));
    }
    let dir = sweep.point_dir(point);
    let row_file = dir.join(POINT_ROW);
    if read_point_row(&row_file, &sweep.columns, &point.id)?.is_some() {
        return Ok(report(false, row_file));
    }
    // An invalid point runs nothing but still needs the directory of its row.
    fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    run_points(&sweep, &[point], 1, |row| write_point_row(&row_file, &sweep.columns, row))?;
    Ok(report(true, row_file))
}

/// Runs `pending` through the job runner, handing each row to `record` as its point
/// finishes. The first error stops the sweep.
fn run_points(
    sweep: &Sweep,
    pending: &[&Point],
    jobs: usize,
    record: impl Fn(&Row) -> Result<()> + Sync,
) -> Result<()> {
    let runner = Runner::new(jobs, pending.len());
    let multi = MultiProgress::new();
    let total = multi.add(ProgressBar::new(pending.len() as u64)).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} points [{elapsed_precise} < {eta_precise}] {msg}")
            .expect("valid template"),
    );
    // Above the bars on a terminal; straight to stderr (a log) when the bars are hidden.
    let say = |line: String| crate::output::note_above(&multi, &line);
    say(format!(
        "sweep: {} points, {} to run, {} at a time on {} threads each; {}",
        sweep.points.len(),
        pending.len(),
        runner.jobs,
        runner.threads,
        sweep.out.display()
    ));
    runner.run(
        pending,
        |point| {
            let bar = multi.add(ProgressBar::new(1000));
            let columns = sweep.run_point(point, bar.clone());
            multi.remove(&bar);
            columns
        },
        |point, (run, metrics)| {
            let wall = run.wall_seconds.map_or(String::new(), |w| format!(" in {w:.1} s"));
            let line = format!("{} ({}): {} {}{wall}", point.label, point.id, run.status, run.reason);
            let row: Row = (&point.id, &point.label, sweep.swept_values(point), run, metrics);
            record(&row)?;
            total.inc(1);
            say(format!("  {}/{} {line}", total.position(), pending.len()));
            Ok(())
        },
    )?;
    total.finish_and_clear();
    Ok(())
}
