//! Running a scene: set up the particles, step until the end, a failure or an interrupt,
//! sample ([`sampling`]), write timeseries.csv, snapshots ([`files`]) and summary.json
//! ([`summary`]). Every file is written whole or not at all; whatever ends the run, its
//! summary and its time series up to then are written.

mod files;
mod sampling;
mod summary;
mod vtk;

pub use sampling::{ParticleState, Snapshot};
pub use summary::{Ending, ExactMode, FailureClass, ModeTwo, Oscillation, Outcome, Summary, TroughPeriod};

use crate::analysis::Sample;
use crate::analysis::drops::Drop;
use crate::output::write_atomic;
use crate::rerun_log::{self, Logger};
use crate::scene::Scene;
use anyhow::{Context, Result};
use droplet_systems::Simulation;
use droplet_systems::integrate::SimClock;
use files::{SeriesWriter, remove_earlier_run, write_snapshot};
use indicatif::{ProgressBar, ProgressStyle};
use sampling::{sample, take_snapshot};
use serde::{Deserialize, Serialize};
use std::fs;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use summary::{End, summarise};

/// Builds the scene's particles, its walls' and the simulation.
pub fn build(scene: &Scene) -> Simulation {
    let (x, v) = scene.geometry.particles_start();
    let (disc, walls) = (scene.discretisation(), scene.wall_particles());
    let rho = scene.start_densities(&x, &walls, &disc);
    Simulation::with_walls(&x, &v, &rho, &walls, disc, &scene.surface_tension)
}

/// What a run leaves in memory beside its files.
#[derive(Serialize, Deserialize)]
pub struct RunRecord {
    pub summary: Summary,
    pub samples: Vec<Sample>,
    /// drops.csv's rows.
    pub drops: Vec<Drop>,
    pub snapshots: Vec<Snapshot>,
}

/// Runs `scene`, writing its outputs to `out`.
pub fn run(scene: &Scene, out: &Path) -> Result<RunRecord> {
    run_until(scene, out, &AtomicBool::new(false), ProgressBar::new(1000))
}

/// Runs `scene` until it ends or `stop` is set (checked before every step; a signal sets it),
/// writing its outputs to `out` and drawing its progress on `progress` (a sweep shows its
/// parallel runs together). The caller has agreed to replace what an earlier run left in
/// `out`: its files are removed first, so that the directory never mixes two runs.
pub fn run_until(scene: &Scene, out: &Path, stop: &AtomicBool, progress: ProgressBar) -> Result<RunRecord> {
    // First, so that a missing feature or an unreachable sink fails before any output.
    let logger = scene.output.rerun.as_ref().map(|sink| Logger::open(sink, scene)).transpose()?;
    fs::create_dir_all(out).with_context(|| format!("cannot create output directory {}", out.display()))?;
    remove_earlier_run(out)?;
    let mut sim = build(scene);
    if let Some(logger) = logger {
        logger.attach(&mut sim);
    }
    let particles = sim.walls().fluid;
    let mut series = SeriesWriter::create(&out.join("timeseries.csv"))?;
    let mut drop_rows = SeriesWriter::create(&out.join("drops.csv"))?;
    let mut drop_counts: Vec<(f64, usize)> = Vec::new();
    let mut all_drops = Vec::new();
    let mut snapshots: Vec<f64> = scene.output.snapshot_times.clone();
    snapshots.sort_by(f64::total_cmp);
    let mut snapshots = snapshots.into_iter().peekable();
    let mut taken = Vec::new();
    let mut vtk = scene.output.vtk.then(|| vtk::Collection::new(out));
    let mut samples = Vec::new();
    let interval = scene.output.sample_interval;
    let fraction = |clock: SimClock| match (scene.run.end_time, scene.run.steps) {
        (Some(t), _) => clock.time / t,
        (_, Some(n)) => clock.step as f64 / n as f64,
        _ => unreachable!("checked when the scene was parsed"),
    };
    let done = |clock: SimClock| fraction(clock) >= 1.0 - 1e-12;

    // Drawn on stderr only when it is a terminal.
    progress.set_length(1000);
    let progress = progress.with_style(
        ProgressStyle::with_template("{bar:40} {percent:>3}% {msg} [{elapsed_precise} < {eta_precise}]")
            .expect("valid template"),
    );
    let started = Instant::now();
    let mut next_sample = 0.0;
    let end = loop {
        let clock = sim.clock();
        // A failed state is not sampled: the time series ends with the last sound one.
        if let Some(f) = sim.diagnostics().failure.clone() {
            break End::Failed(f);
        }
        let finished = done(clock);
        let interrupted = stop.load(Ordering::Relaxed);
        if clock.time >= next_sample || finished || interrupted {
            let (s, drops) = sample(&mut sim);
            rerun_log::take_error(&mut sim)?;
            series.row(&s)?;
            for d in &drops {
                drop_rows.row(d)?;
            }
            if drop_counts.last().is_none_or(|&(_, n)| n != drops.len()) {
                drop_counts.push((s.time, drops.len()));
            }
            all_drops.extend(drops);
            samples.push(s);
            progress.set_position((1000.0 * fraction(clock)) as u64);
            progress.set_message(format!("t = {:.4} s", clock.time));
            next_sample += interval * ((clock.time - next_sample) / interval).floor().max(0.0) + interval;
        }
        while snapshots.peek().is_some_and(|&t| clock.time >= t) {
            let t = snapshots.next().expect("peeked");
            let snapshot = take_snapshot(&mut sim);
            write_snapshot(&snapshot, &out.join(format!("snapshot_t{t:.6}.csv")))?;
            if let Some(vtk) = &mut vtk {
                vtk.add(&snapshot, scene.geometry.length_scale(), &format!("snapshot_t{t:.6}.vtp"))?;
            }
            taken.push(snapshot);
        }
        if finished {
            break End::Completed;
        }
        if interrupted {
            break End::Interrupted;
        }
        sim.step();
    };
    let wall = started.elapsed().as_secs_f64();
    progress.finish_and_clear();
    series.finish()?;
    drop_rows.finish()?;

    let last_time = samples.last().map(|s| s.time);
    let last_drops: Vec<_> = all_drops.iter().filter(|d| Some(d.time) == last_time).cloned().collect();
    let summary = summarise(scene, &sim, &samples, (&drop_counts, &last_drops), particles, wall, end);
    let json = serde_json::to_string_pretty(&summary)?;
    write_atomic(&out.join("summary.json"), (json + "\n").as_bytes())?;
    rerun_log::finish(&mut sim, &summary)?;
    Ok(RunRecord { summary, samples, drops: all_drops, snapshots: taken })
}
