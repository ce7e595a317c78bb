//! sweep.csv: one row per point (its id and label, the swept values, outcome and cost, and
//! every measured number of its summary), each appended whole and flushed as its point
//! finishes, and read back to resume a sweep and to draw its charts. A point run alone (a
//! Slurm task, `--point`) writes its row to a file of its own instead, which a later
//! `--collect` or rerun appends to sweep.csv.

use crate::output::write_atomic;
use crate::run::{FailureClass, ModeTwo, Outcome, Summary};
use crate::tables::{Table, header_of, line_of, record_line};
use anyhow::{Context, Result, bail, ensure};
use csv::StringRecord;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

/// A measured column: its CSV name, what it is, which runs measure it, and how a summary
/// gives it.
pub(super) struct Metric {
    pub(super) name: &'static str,
    pub(super) about: &'static str,
    pub(super) start: Start,
    get: fn(&Summary) -> Option<f64>,
}

/// The runs a metric belongs to (as the run's summary analyses them): an oscillation needs a stretched
/// start, a settled surface a circular one.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Start {
    Any,
    Stretched,
    Circular,
}

/// Every number of the summary that measures the physics, flattened (empty when absent).
pub(super) const METRICS: &[Metric] = &[
    Metric {
        name: "max_density_deviation",
        about: "max |rho/rho0 - 1|",
        start: Start::Any,
        get: |s| Some(s.max_density_deviation),
    },
    Metric {
        name: "max_density_deviation_first_period",
        about: "max |rho/rho0 - 1| in the first period",
        start: Start::Any,
        get: |s| Some(s.max_density_deviation_first_period),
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
        name: "mode2_period_error_vs_exact_req",
        about: "mode-2 period vs the exact viscous theory at R_eq",
        start: Start::Stretched,
        get: |s| mode2(s).and_then(|m| m.period_error_vs_exact_req),
    },
    Metric {
        name: "mode2_period_error_vs_exact_req_at_amplitude",
        about: "mode-2 period vs the exact viscous theory at R_eq, lengthened for the amplitude",
        start: Start::Stretched,
        get: |s| mode2(s).and_then(|m| m.period_error_vs_exact_req_at_amplitude),
    },
    Metric {
        name: "mode2_damping_error_vs_exact_req",
        about: "decay rate of a_2 vs the exact viscous theory at R_eq",
        start: Start::Stretched,
        get: |s| mode2(s).and_then(|m| m.damping_error_vs_exact_req),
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
        name: "trough_period_error_vs_exact_req",
        about: "2 x first trough of a_2 vs the exact viscous theory at R_eq",
        start: Start::Stretched,
        get: |s| s.mode2_trough_period.as_ref().and_then(|t| t.period_error_vs_exact_req),
    },
    Metric {
        name: "trough_damping_rate",
        about: "decay rate of a_2 from its first trough (1/s)",
        start: Start::Stretched,
        get: |s| s.mode2_trough_period.as_ref().and_then(|t| t.damping_rate),
    },
    Metric {
        name: "trough_damping_error_vs_exact_req",
        about: "decay rate of a_2 from its first trough vs the exact viscous theory at R_eq",
        start: Start::Stretched,
        get: |s| s.mode2_trough_period.as_ref().and_then(|t| t.damping_error_vs_exact_req),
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
            let laplace = s.scene.fluid.surface_tension / s.scene.geometry.equivalent_radius();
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

fn mode2(s: &Summary) -> Option<&ModeTwo> {
    s.oscillation.as_ref().and_then(|o| o.mode2.as_ref())
}

/// What became of a point: its run's outcome, or a scene the check rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    Completed,
    Failed,
    Interrupted,
    Invalid,
}

impl std::fmt::Display for PointStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Completed => "completed",
            Self::Failed => "failed",
            Self::Interrupted => "interrupted",
            Self::Invalid => "invalid",
        })
    }
}

/// The columns of a row between the swept values and the metrics: the run's scene, outcome
/// and cost (empty for an invalid point).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunColumns {
    pub model: String,
    pub particles: Option<usize>,
    pub h_over_dx: Option<f64>,
    /// rad; empty for a circular start.
    pub stretch_theta: Option<f64>,
    pub status: PointStatus,
    pub class: Option<FailureClass>,
    /// Why it failed, or why the scene was rejected.
    pub reason: String,
    pub failure_step: Option<u64>,
    /// s
    pub failure_time: Option<f64>,
    pub steps: Option<u64>,
    /// s
    pub simulated_time: Option<f64>,
    /// s
    pub wall_seconds: Option<f64>,
    pub particle_steps: Option<u64>,
    /// 1/s
    pub particle_steps_per_second: Option<f64>,
    pub threads: Option<usize>,
    /// s
    pub end_time: Option<f64>,
}

/// A finite value, else none (an empty cell).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// One line per cell: a row is found again by lines (see [`Results::open`]).
fn one_line(text: &str) -> String {
    text.replace(['\n', '\r'], " ")
}

impl RunColumns {
    /// The columns of a point whose scene was rejected with `message`.
    pub fn invalid(message: &str) -> Self {
        Self {
            model: String::new(),
            particles: None,
            h_over_dx: None,
            stretch_theta: None,
            status: PointStatus::Invalid,
            class: None,
            reason: one_line(message),
            failure_step: None,
            failure_time: None,
            steps: None,
            simulated_time: None,
            wall_seconds: None,
            particle_steps: None,
            particle_steps_per_second: None,
            threads: None,
            end_time: None,
        }
    }

    /// The columns of a point that ran.
    pub fn ran(s: &Summary) -> Self {
        let e = &s.ending;
        let (status, class, failed) = match &e.outcome {
            Outcome::Completed => (PointStatus::Completed, None, false),
            Outcome::Failed { class, .. } => (PointStatus::Failed, Some(*class), true),
            Outcome::Interrupted => (PointStatus::Interrupted, None, false),
        };
        Self {
            model: s.scene.model().to_owned(),
            particles: Some(s.particles),
            h_over_dx: finite(s.scene.numerics.h_over_dx),
            stretch_theta: s.scene.ring().and_then(|g| g.stretch_theta).and_then(finite),
            status,
            class,
            reason: one_line(e.outcome.reason().unwrap_or_default()),
            failure_step: failed.then_some(e.step),
            failure_time: failed.then_some(e.time).and_then(finite),
            steps: Some(s.steps),
            simulated_time: finite(s.simulated_time),
            wall_seconds: finite(s.wall_seconds),
            particle_steps: Some(s.particles as u64 * s.steps),
            particle_steps_per_second: finite(s.particle_steps_per_second),
            threads: Some(s.threads),
            end_time: s.scene.run.end_time.and_then(finite),
        }
    }
}

/// The metrics of a summary, in [`METRICS`] order (none for an invalid point).
pub(super) fn metric_values(summary: Option<&Summary>) -> Vec<Option<f64>> {
    METRICS.iter().map(|m| summary.and_then(|s| (m.get)(s)).and_then(finite)).collect()
}

/// The columns of a sweep whose axes set `axis_keys`.
pub(super) fn columns(axis_keys: impl Iterator<Item = String>) -> Result<Vec<String>> {
    let run = header_of(&RunColumns::invalid(""))?;
    Ok(["id".to_owned(), "point".to_owned()]
        .into_iter()
        .chain(axis_keys)
        .chain(run)
        .chain(METRICS.iter().map(|m| m.name.to_owned()))
        .collect())
}

/// One row: id, label, the swept values, the run's columns, the metrics.
pub(super) type Row<'a> = (&'a str, &'a str, Vec<&'a str>, RunColumns, Vec<Option<f64>>);

/// The ids of the rows in the CSV `bytes` (cut at its last newline), or none when it is empty;
/// an error when its header is not `columns`.
fn ids_in(bytes: &[u8], columns: &[String], path: &Path) -> Result<Option<HashSet<String>>> {
    let mut reader = csv::ReaderBuilder::new().has_headers(false).from_reader(bytes);
    let mut records = reader.records();
    match records.next().transpose().with_context(|| format!("cannot read {}", path.display()))? {
        None => return Ok(None),
        Some(first) if first.iter().eq(columns.iter()) => {}
        Some(_) => {
            bail!("{} holds another sweep's columns; remove it or choose another --out", path.display())
        }
    }
    let mut done = HashSet::new();
    for record in records {
        let record = record.with_context(|| format!("cannot read {}", path.display()))?;
        done.extend(record.get(0).map(str::to_owned));
    }
    Ok(Some(done))
}

/// The file's bytes up to its last newline (a last line without one was cut short by a kill);
/// nothing when it does not exist.
fn whole_lines(path: &Path) -> Result<Vec<u8>> {
    let mut bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
    };
    bytes.truncate(bytes.iter().rposition(|&b| b == b'\n').map_or(0, |k| k + 1));
    Ok(bytes)
}

/// The ids of the rows in sweep.csv at `path`, read only: a point task reads it while another
/// process may be appending.
pub(super) fn finished(path: &Path, columns: &[String]) -> Result<HashSet<String>> {
    Ok(ids_in(&whole_lines(path)?, columns, path)?.unwrap_or_default())
}

/// Writes a point task's row file: the header and its one row, atomically, so that a reader
/// finds the whole row or none.
pub(super) fn write_point_row(path: &Path, columns: &[String], row: &Row) -> Result<()> {
    let mut bytes = record_line(columns)?;
    bytes.extend(line_of(row)?);
    write_atomic(path, &bytes)
}

/// The row of point `id` in its row file, none when the file does not exist.
pub(super) fn read_point_row(path: &Path, columns: &[String], id: &str) -> Result<Option<StringRecord>> {
    if !path.exists() {
        return Ok(None);
    }
    let table = Table::read(path)?;
    ensure!(
        table.header().iter().eq(columns.iter()),
        "{} holds another sweep's columns; remove it or choose another --out",
        path.display()
    );
    match table.rows() {
        [row] if row.get(0) == Some(id) => Ok(Some(row.clone())),
        _ => bail!(
            "{} does not hold the one row of point {id}; remove it to run the point again",
            path.display()
        ),
    }
}

/// sweep.csv, open for appending whole rows.
pub(super) struct Results {
    file: File,
    path: PathBuf,
}

impl Results {
    /// Opens (or starts) `path` with `columns`, and returns the ids of the rows already in it.
    /// A last line without its newline (the sweep was killed while writing it) is dropped.
    pub(super) fn open(path: &Path, columns: &[String]) -> Result<(Self, HashSet<String>)> {
        let bytes = whole_lines(path)?;
        let done = ids_in(&bytes, columns, path)?;
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        file.set_len(bytes.len() as u64).with_context(|| format!("cannot truncate {}", path.display()))?;
        let mut results = Self { file, path: path.to_owned() };
        if done.is_none() {
            results.write(&record_line(columns)?)?;
        }
        Ok((results, done.unwrap_or_default()))
    }

    pub(super) fn append(&mut self, row: &Row) -> Result<()> {
        self.write(&line_of(row)?)
    }

    /// Appends a row read back from a point's row file, cell for cell.
    pub(super) fn append_record(&mut self, record: &StringRecord) -> Result<()> {
        self.write(&record_line(record)?)
    }

    /// One write of one whole line, flushed to disk: a kill leaves whole rows, or one cut
    /// short that the next start drops.
    fn write(&mut self, line: &[u8]) -> Result<()> {
        self.file.write_all(line).with_context(|| format!("cannot write {}", self.path.display()))?;
        self.file.sync_data().with_context(|| format!("cannot write {}", self.path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_row_reads_back_only_for_its_point_and_columns() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("row.csv");
        let cols = columns(["fluid.sound_speed".to_owned()].into_iter()).unwrap();
        assert!(read_point_row(&path, &cols, "abc").unwrap().is_none(), "no file, no row");
        let row: Row = ("abc", "CSF, 5", vec!["5"], RunColumns::invalid("bad"), metric_values(None));
        write_point_row(&path, &cols, &row).unwrap();
        let record = read_point_row(&path, &cols, "abc").unwrap().unwrap();
        assert_eq!(record_line(&record).unwrap(), line_of(&row).unwrap(), "the same line as sweep.csv's");
        assert!(read_point_row(&path, &cols, "abd").is_err(), "another point's row");
        let other = columns(["fluid.viscosity".to_owned()].into_iter()).unwrap();
        assert!(format!("{:#}", read_point_row(&path, &other, "abc").unwrap_err()).contains("another sweep"));
    }

    #[test]
    fn finished_reads_whole_rows_and_changes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sweep.csv");
        let cols: Vec<String> = ["id", "point"].map(String::from).to_vec();
        assert!(finished(&path, &cols).unwrap().is_empty());
        let text = "id,point\na,x\nb,y\nc,";
        std::fs::write(&path, text).unwrap();
        assert_eq!(finished(&path, &cols).unwrap(), HashSet::from(["a".to_owned(), "b".to_owned()]));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), text, "a reader does not truncate");
    }
}
