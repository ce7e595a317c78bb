//! The files of a run: timeseries.csv (streamed, committed whatever ends the run), the CSV
//! snapshots (the VTK ones are in `vtk`), and the removal of an earlier run's files from a
//! reused directory.

use super::sampling::{ParticleState, Snapshot};
use crate::output::AtomicFile;
use anyhow::{Context, Result};
use serde::Serialize;
use std::fs;
use std::path::{Path, PathBuf};

/// Files a run writes, besides `snapshot_t*.csv` and `snapshot_t*.vtp`.
const RUN_FILES: [&str; 4] = ["timeseries.csv", "drops.csv", "summary.json", super::vtk::COLLECTION];

/// Removes the files an earlier run left in `out`, and nothing else.
pub(super) fn remove_earlier_run(out: &Path) -> Result<()> {
    for entry in fs::read_dir(out).with_context(|| format!("cannot read {}", out.display()))? {
        let path = entry.with_context(|| format!("cannot read {}", out.display()))?.path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let snapshot = name.starts_with("snapshot_t") && (name.ends_with(".csv") || name.ends_with(".vtp"));
        if (snapshot || RUN_FILES.contains(&name.as_str())) && path.is_file() {
            fs::remove_file(&path).with_context(|| format!("cannot remove {}", path.display()))?;
        }
    }
    Ok(())
}

/// One particle's row of a snapshot.
#[derive(Serialize)]
struct SnapshotRow {
    /// m
    x: f64,
    y: f64,
    /// m/s
    vx: f64,
    vy: f64,
    /// kg per metre of depth
    mass: f64,
    /// kg/m^3
    density: f64,
    /// Pa
    pressure: f64,
    div_r: f64,
    /// 1 on the free surface, else 0.
    surface: u8,
    nx: f64,
    ny: f64,
    /// 1/m
    curvature: f64,
    /// The particle's drop (drops.csv's `drop`).
    drop: usize,
}

impl From<&ParticleState> for SnapshotRow {
    fn from(p: &ParticleState) -> Self {
        Self {
            x: p.x.x,
            y: p.x.y,
            vx: p.v.x,
            vy: p.v.y,
            mass: p.mass,
            density: p.density,
            pressure: p.pressure,
            div_r: p.div_r,
            surface: u8::from(p.surface),
            nx: p.normal.x,
            ny: p.normal.y,
            curvature: p.curvature,
            drop: p.drop,
        }
    }
}

/// One CSV row per particle: position, velocity, mass, density, pressure, div r, surface flag,
/// normal, curvature, drop.
pub(super) fn write_snapshot(snapshot: &Snapshot, path: &Path) -> Result<()> {
    let mut w = csv::Writer::from_writer(AtomicFile::create(path)?);
    for p in &snapshot.particles {
        w.serialize(SnapshotRow::from(p)).with_context(|| format!("cannot write {}", path.display()))?;
    }
    w.into_inner()
        .map_err(|e| e.into_error())
        .with_context(|| format!("cannot write {}", path.display()))?
        .commit()
}

/// timeseries.csv, finished on every outcome so that a failed or interrupted run keeps what
/// it sampled. Rows stream into a temporary file beside it, renamed at the end.
pub(super) struct SeriesWriter<T> {
    w: csv::Writer<AtomicFile>,
    path: PathBuf,
    row: std::marker::PhantomData<T>,
}

impl<T: Serialize> SeriesWriter<T> {
    pub(super) fn create(path: &Path) -> Result<Self> {
        Ok(Self {
            w: csv::Writer::from_writer(AtomicFile::create(path)?),
            path: path.to_owned(),
            row: std::marker::PhantomData,
        })
    }

    /// Appends a row; the header, from the row type's fields, goes before the first.
    pub(super) fn row(&mut self, s: &T) -> Result<()> {
        self.w.serialize(s).with_context(|| format!("cannot write {}", self.path.display()))
    }

    pub(super) fn finish(self) -> Result<()> {
        let path = self.path;
        self.w
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?
            .commit()
    }
}
