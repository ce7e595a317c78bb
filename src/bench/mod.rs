//! `droplet bench`: throughput of the oscillating droplet (particle-steps per second), per
//! model, size and thread count, with the wall time per stage and the peak heap per
//! particle. Larger droplets keep the spacing (Δs = 0.1 mm), so Δt and the work per particle
//! stay those of the paper's N = 1261 case. The heap is counted by [`heap`]'s allocator,
//! which the binary installs.

pub mod heap;

use crate::charts::{LineChart, Series, SeriesStyle};
use crate::output::write_atomic;
use crate::run::build;
use crate::scene::{PAPER_SCENE, Scene};
use crate::tables::{header_of, line_of, record_line};
use anyhow::{Context, Result};
use droplet_systems::SphSystems;
use droplet_systems::particles::components::Position;
use serde::Serialize;
use std::fs;
use std::io::{self, Write as _};
use std::path::Path;
use std::time::Instant;

/// Target sizes; each is rounded to the nearest ring packing.
const FULL_SIZES: [usize; 5] = [1261, 4921, 20_000, 100_000, 1_000_000];
const QUICK_SIZES: [usize; 2] = [1261, 4921];
/// Work per measurement, in particle-steps: enough to time, small enough for 1M particles.
const PARTICLE_STEPS: usize = 40_000_000;
const MIN_STEPS: usize = 10;
const WARMUP_STEPS: usize = 3;
const SPACING: f64 = 1.0e-4;

/// The models measured, each a label and its overrides of the paper's scene: the paper's
/// CSF (leapfrog, Morris viscosity, surface spacing, no shifting), CSF with
/// the engine's defaults for a physics-only scene (Verlet, Monaghan-Cleary, tangents,
/// shifting), and IIF at a strength that keeps the
/// larger droplets stable (the cost does not depend on the strength; at the calibrated one
/// they clump within a few thousand steps).
const MODELS: [(&str, &[&str]); 3] = [
    ("CSF", &[]),
    (
        "CSF-V",
        &[
            "numerics.integrator=verlet",
            "numerics.viscous_operator=monaghan_cleary",
            "surface_tension.delta=tangents",
            "numerics.shifting=1",
        ],
    ),
    (
        "IIF",
        &[
            "geometry.laplace_start=false",
            "fluid.sound_speed=10",
            "surface_tension={model: iif, strength: 0.001}",
        ],
    ),
];

/// One measurement.
struct Row {
    model: &'static str,
    threads: usize,
    particles: usize,
    steps: usize,
    wall: f64,
    peak_heap: usize,
    stage_ms: Vec<(SphSystems, f64)>,
}

impl Row {
    fn throughput(&self) -> f64 {
        (self.particles * self.steps) as f64 / self.wall
    }
}

/// Rings of the packing whose N = 1 + 3 Nc (Nc - 1) is nearest `target`.
fn rings_for(target: usize) -> usize {
    let nc = (3.0 + (9.0 + 12.0 * (target as f64 - 1.0)).sqrt()) / 6.0;
    (nc.round() as usize).max(2)
}

/// The oscillating droplet of about `target` particles with the `model` overrides.
fn scene(model: &[&str], target: usize) -> Result<Scene> {
    let radius = SPACING * (rings_for(target) - 1) as f64;
    let mut overrides = vec![format!("geometry.radius={radius:e}"), format!("geometry.spacing={SPACING:e}")];
    overrides.extend(model.iter().map(|o| o.to_string()));
    Scene::parse(PAPER_SCENE, &overrides)
}

/// Timed repetitions per size, alternating the thread counts. This machine's speed drifts by
/// tens of percent within minutes, so each thread count keeps its fastest repetition: the
/// one least slowed by whatever else the host ran.
const REPEATS: usize = 5;

/// Times `model` at about `target` particles on each of `threads`: one simulation per thread
/// count, stepped in turn for REPEATS repetitions of `work / REPEATS` particle-steps (at
/// least MIN_STEPS steps); a row per thread count from its fastest repetition.
fn measure(
    (model, overrides): (&'static str, &[&str]),
    target: usize,
    threads: &[usize],
    work: usize,
) -> Result<Vec<Row>> {
    let scene = scene(overrides, target)?;
    let pools = threads
        .iter()
        .map(|&t| rayon::ThreadPoolBuilder::new().num_threads(t).build().context("thread pool"))
        .collect::<Result<Vec<_>>>()?;
    // No step allocates, so the peak with one simulation built and stepped is its footprint.
    heap::reset_peak();
    let mut peak_heap = 0;
    let mut sims = Vec::new();
    for pool in &pools {
        sims.push(pool.install(|| {
            let mut sim = build(&scene);
            for _ in 0..WARMUP_STEPS {
                sim.step();
            }
            sim
        }));
        if sims.len() == 1 {
            peak_heap = heap::peak();
        }
    }
    let particles = sims[0].world.query::<&Position>().iter(&sims[0].world).count();
    let steps = (work / REPEATS / particles.max(1)).max(MIN_STEPS);
    let mut best: Vec<Option<Row>> = threads.iter().map(|_| None).collect();
    for _ in 0..REPEATS {
        for ((pool, sim), (best, &threads)) in pools.iter().zip(&mut sims).zip(best.iter_mut().zip(threads)) {
            let before = sim.timings().total;
            let started = Instant::now();
            pool.install(|| {
                for _ in 0..steps {
                    sim.step();
                }
            });
            let wall = started.elapsed().as_secs_f64();
            anyhow::ensure!(
                sim.diagnostics().failure.is_none(),
                "{model} N = {particles} failed while timed"
            );
            let after = sim.timings().total;
            let stage_ms = SphSystems::ALL
                .into_iter()
                .map(|s| (s, 1e3 * (after[s as usize] - before[s as usize]).as_secs_f64() / steps as f64))
                .filter(|(_, ms)| *ms > 0.0)
                .collect();
            if best.as_ref().is_none_or(|b| wall < b.wall) {
                *best = Some(Row { model, threads, particles, steps, wall, peak_heap, stage_ms });
            }
        }
    }
    Ok(best.into_iter().flatten().collect())
}

/// Runs the benchmark and writes bench.csv and the charts into `out`.
pub fn bench(quick: bool, out: &Path) -> Result<()> {
    fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let all = rayon::current_num_threads();
    let mut threads = vec![1, all];
    threads.dedup();
    let sizes: &[usize] = if quick { &QUICK_SIZES } else { &FULL_SIZES };
    let mut rows = Vec::new();
    // Rows print as they are measured; a closed stdout ends the benchmark, as it would a pipe.
    let mut stdout = io::stdout().lock();
    writeln!(
        stdout,
        "model threads        N  steps  particle-steps/s  ns/particle-step  heap B/particle  ms per step by stage"
    )?;
    for model in MODELS {
        for &target in sizes {
            for row in measure(model, target, &threads, PARTICLE_STEPS)? {
                let stages: Vec<String> =
                    row.stage_ms.iter().map(|(s, ms)| format!("{} {ms:.3}", s.name())).collect();
                writeln!(
                    stdout,
                    "{:5} {:7} {:8} {:6} {:17.3e} {:17.1} {:16.0}  {}",
                    row.model,
                    row.threads,
                    row.particles,
                    row.steps,
                    row.throughput(),
                    1e9 / row.throughput(),
                    row.peak_heap as f64 / row.particles as f64,
                    stages.join(", ")
                )?;
                rows.push(row);
            }
        }
    }
    write_csv(&rows, &out.join("bench.csv"))?;
    let series = |f: fn(&Row) -> f64| -> Vec<Series> {
        let mut out = Vec::new();
        let mut models: Vec<&str> = rows.iter().map(|r| r.model).collect();
        models.dedup();
        for model in models {
            for &t in &threads {
                let points = rows
                    .iter()
                    .filter(|r| r.model == model && r.threads == t)
                    .map(|r| (r.particles as f64, f(r)))
                    .collect();
                out.push(Series {
                    label: format!("{model} {t} thread{}", if t == 1 { "" } else { "s" }),
                    points,
                    style: SeriesStyle::LineAndMarkers,
                });
            }
        }
        out
    };
    let throughput = series(Row::throughput);
    LineChart {
        title: "Throughput, oscillating droplet",
        x_label: "N",
        y_label: "particle-steps per second",
        series: &throughput,
        log_x: true,
        log_y: true,
    }
    .write(&out.join("throughput"))?;
    let per_step = series(|r| 1e3 * r.wall / r.steps as f64);
    LineChart {
        title: "Wall time per step",
        x_label: "N",
        y_label: "ms per step",
        series: &per_step,
        log_x: true,
        log_y: true,
    }
    .write(&out.join("time_per_step"))?;
    writeln!(stdout, "written {}", out.join("bench.csv").display())?;
    Ok(())
}

/// The columns of bench.csv before the stages' ms per step.
#[derive(Serialize)]
struct CsvRow {
    model: &'static str,
    threads: usize,
    particles: usize,
    steps: usize,
    /// s
    wall_seconds: f64,
    /// 1/s
    particle_steps_per_second: f64,
    peak_heap_bytes_per_particle: f64,
}

impl From<&Row> for CsvRow {
    fn from(r: &Row) -> Self {
        Self {
            model: r.model,
            threads: r.threads,
            particles: r.particles,
            steps: r.steps,
            wall_seconds: r.wall,
            particle_steps_per_second: r.throughput(),
            peak_heap_bytes_per_particle: r.peak_heap as f64 / r.particles as f64,
        }
    }
}

/// bench.csv: a row per measurement, then one column of ms per step for every stage.
fn write_csv(rows: &[Row], path: &Path) -> Result<()> {
    let Some(first) = rows.first() else { return write_atomic(path, b"") };
    let mut columns = header_of(&CsvRow::from(first))?;
    columns.extend(SphSystems::ALL.iter().map(|s| format!("{}_ms_per_step", s.name())));
    let mut bytes = record_line(&columns)?;
    for r in rows {
        let stages: Vec<f64> = SphSystems::ALL
            .into_iter()
            .map(|s| r.stage_ms.iter().find(|(x, _)| *x == s).map_or(0.0, |x| x.1))
            .collect();
        bytes.extend(line_of(&(CsvRow::from(r), stages))?);
    }
    write_atomic(path, &bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ring_particles;

    #[test]
    fn a_measurement_times_every_stage_of_each_model() {
        for model in MODELS {
            let rows = measure(model, 331, &[1, 2], 0).unwrap();
            assert_eq!(rows.iter().map(|r| r.threads).collect::<Vec<_>>(), [1, 2]);
            let row = &rows[0];
            let model = row.model;
            assert_eq!(row.particles, 331);
            assert!(row.steps == MIN_STEPS && row.throughput() > 0.0);
            let stages: Vec<&str> = row.stage_ms.iter().map(|(s, _)| s.name()).collect();
            for stage in ["neighbour_grid", "interactions", "integrate", "diagnostics"] {
                assert!(stages.contains(&stage), "{model}: {stage} not timed in {stages:?}");
            }
            // IIF is a term of the interactions pass; only CSF has a surface pass.
            assert_eq!(stages.contains(&"surface_tension"), model.starts_with("CSF"));
            // Only Verlet sums the density in a stage of its own.
            assert_eq!(stages.contains(&"density"), model == "CSF-V");
        }
    }

    #[test]
    fn ring_counts_round_to_the_packing() {
        for (target, n) in [(1261, 1261), (4921, 4921), (20_000, 19_927), (1_000_000, 1_000_519)] {
            assert_eq!(ring_particles(rings_for(target)), n, "target {target}");
        }
    }
}
