//! `droplet bench`: throughput (fluid particle-steps per second) of the oscillating droplet per
//! model, and of the defaults on two merging drops and on a wall, per size and thread count,
//! with each row's cost against the paper's numerics at the same size, the wall time per stage
//! and the peak heap per particle. Every scene keeps the spacing (Δs = 0.1 mm), so Δt and the
//! work per particle stay those of the paper's N = 1261 case. The heap is counted by [`heap`]'s
//! allocator, which the binary installs. [`compare`] sets two builds against each other.

pub mod compare;
pub mod heap;

use crate::charts::{LineChart, Series, SeriesStyle};
use crate::output::write_atomic;
use crate::run::build;
use crate::scene::{DEFAULT_SCENE, PAPER_SCENE, Scene};
use crate::tables::{header_of, line_of, record_line};
use anyhow::{Context, Result};
use droplet_systems::SphSystems;
use droplet_systems::particles::components::Position;
use droplet_systems::walls::Walls;
use serde::Serialize;
use std::fs;
use std::io::{self, Write as _};
use std::path::Path;
use std::time::Instant;

/// Target sizes of the one-drop rows; each is rounded to the nearest ring packing.
const FULL_SIZES: [usize; 5] = [1261, 4921, 20_000, 100_000, 1_000_000];
const QUICK_SIZES: [usize; 2] = [1261, 4921];
/// Target sizes (fluid particles) of the scenes of several bodies or walls.
const FULL_SCENE_SIZES: [usize; 3] = [4921, 20_000, 100_000];
const QUICK_SCENE_SIZES: [usize; 1] = [4921];
/// Work per measurement, in particle-steps: enough to time, small enough for 1M particles.
const PARTICLE_STEPS: usize = 40_000_000;
const MIN_STEPS: usize = 10;
const WARMUP_STEPS: usize = 3;
const SPACING: f64 = 1.0e-4;

/// The row every other is set against: the paper's numerics on the one drop.
const PAPER_ROW: &str = "CSF";

/// What a row runs: the oscillating drop of a scene with overrides, or a scene of bodies or
/// walls with only its geometry set (its numerics are the defaults).
#[derive(Clone, Copy)]
enum Setup {
    /// The ring-packed drop of a scene, with overrides.
    Drop(&'static str, &'static [&'static str]),
    /// Two drops of equal radius touching at the origin, ten times as viscous as water (water
    /// drops this large clump at their neck within 3 ms: docs/performance.md).
    Coalescence,
    /// A block of liquid twice as wide as high released on a 60 degree floor.
    Wall,
}

/// The rows measured, each a label and its setup: the paper's CSF (its scene: leapfrog, Morris
/// viscosity, surface spacing, no shifting), the defaults (the scene `droplet` runs with no
/// arguments, whose numerics are all defaults: Verlet, Monaghan-Cleary, shifting, each drop's
/// own Laplace share and density diffusion), IIF at a strength that keeps the larger droplets
/// stable (the cost does not depend on the strength; at the calibrated one they clump within a
/// few thousand steps), and the defaults on two merging drops and on a wall.
const CASES: [(&str, Setup); 5] = [
    (PAPER_ROW, Setup::Drop(PAPER_SCENE, &[])),
    ("CSF-V", Setup::Drop(DEFAULT_SCENE, &[])),
    (
        "IIF",
        Setup::Drop(
            PAPER_SCENE,
            &[
                "geometry.laplace_start=false",
                "fluid.sound_speed=10",
                "surface_tension={model: iif, strength: 0.001}",
            ],
        ),
    ),
    ("coalescence", Setup::Coalescence),
    ("wall", Setup::Wall),
];

/// The scenes of the bodies and walls rows, whose geometry the bench sets.
const COALESCENCE_SCENE: &str = include_str!("../../scenarios/bodies/coalescence_equal_viscous.yaml");
const WALL_SCENE: &str = include_str!("../../scenarios/walls/sessile_drop.yaml");

/// One measurement.
struct Row {
    model: &'static str,
    /// The size asked for; `particles` is the packing's nearest.
    target: usize,
    threads: usize,
    particles: usize,
    wall_particles: usize,
    steps: usize,
    wall: f64,
    peak_heap: usize,
    stage_ms: Vec<(SphSystems, f64)>,
    /// This row's cost per particle-step over the paper's row's, at the same size and threads.
    cost_vs_paper: Option<f64>,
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

/// The scene of `setup` with about `target` fluid particles at the spacing [`SPACING`].
fn scene(setup: Setup, target: usize) -> Result<Scene> {
    let area = target as f64 * SPACING * SPACING;
    let (text, overrides) = match setup {
        Setup::Drop(text, model) => {
            let radius = SPACING * (rings_for(target) - 1) as f64;
            let mut overrides =
                vec![format!("geometry.radius={radius:e}"), format!("geometry.spacing={SPACING:e}")];
            overrides.extend(model.iter().map(|o| o.to_string()));
            (text, overrides)
        }
        Setup::Coalescence => {
            let r = (0.5 * area / std::f64::consts::PI).sqrt();
            let circle = |x: f64| format!("{{circle: {{center: [{x:e}, 0.0], radius: {r:e}}}}}");
            let bodies = format!("[{}, {}]", circle(-r), circle(r));
            (COALESCENCE_SCENE, vec![format!("geometry={{spacing: {SPACING:e}, bodies: {bodies}}}")])
        }
        Setup::Wall => {
            let h = (0.5 * area).sqrt();
            let block =
                format!("{{rectangle: {{center: [0.0, {:e}], size: [{:e}, {h:e}]}}}}", 0.5 * h, 2.0 * h);
            let floor = format!(
                "[{{rectangle: {{center: [0.0, {:e}], size: [{:e}, {:e}]}}, contact_angle: 60}}]",
                -2.0 * SPACING,
                4.0 * h,
                4.0 * SPACING
            );
            let geometry = format!("geometry={{spacing: {SPACING:e}, bodies: [{block}]}}");
            (WALL_SCENE, vec![geometry, format!("walls={floor}")])
        }
    };
    Scene::parse(text, &overrides)
}

/// Timed repetitions per size, alternating the thread counts. This machine's speed drifts by
/// tens of percent within minutes, so each thread count keeps its fastest repetition: the
/// one least slowed by whatever else the host ran.
const REPEATS: usize = 5;

/// Times `model` at about `target` particles on each of `threads`: one simulation per thread
/// count, stepped in turn for REPEATS repetitions of `work / REPEATS` particle-steps (at
/// least MIN_STEPS steps); a row per thread count from its fastest repetition.
fn measure(
    (model, setup): (&'static str, Setup),
    target: usize,
    threads: &[usize],
    work: usize,
) -> Result<Vec<Row>> {
    let scene = scene(setup, target)?;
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
    let all = sims[0].world.query::<&Position>().iter(&sims[0].world).count();
    let particles = sims[0].world.resource::<Walls>().fluid;
    let wall_particles = all - particles;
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
                *best = Some(Row {
                    model,
                    target,
                    threads,
                    particles,
                    wall_particles,
                    steps,
                    wall,
                    peak_heap,
                    stage_ms,
                    cost_vs_paper: None,
                });
            }
        }
    }
    Ok(best.into_iter().flatten().collect())
}

/// Which rows a benchmark measures.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// Only N = 1261 and 4921 for the drop, 4921 for the other scenes.
    pub quick: bool,
    /// Only the rows of these labels (all when empty).
    pub only: Vec<String>,
}

impl Selection {
    /// An error naming an `--only` label that no row has.
    pub fn check(&self) -> Result<()> {
        match self.only.iter().find(|l| !labels().contains(&l.as_str())) {
            Some(bad) => anyhow::bail!("--only {bad}: no such row (the rows are {})", labels().join(", ")),
            None => Ok(()),
        }
    }

    /// The command-line flags that select the same rows.
    fn args(&self) -> Vec<String> {
        let mut args: Vec<String> = self.quick.then(|| "--quick".to_string()).into_iter().collect();
        for label in &self.only {
            args.extend(["--only".to_string(), label.clone()]);
        }
        args
    }
}

/// The labels of the rows, for the command line's check of `--only`.
pub fn labels() -> Vec<&'static str> {
    CASES.iter().map(|c| c.0).collect()
}

/// Runs the benchmark and writes bench.csv and the charts into `out`.
pub fn bench(selection: &Selection, out: &Path) -> Result<()> {
    selection.check()?;
    fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let all = rayon::current_num_threads();
    let mut threads = vec![1, all];
    threads.dedup();
    let mut rows: Vec<Row> = Vec::new();
    // Rows print as they are measured; a closed stdout ends the benchmark, as it would a pipe.
    let mut stdout = io::stdout().lock();
    writeln!(
        stdout,
        "model       threads        N  walls  steps  particle-steps/s  ns/particle-step  x {PAPER_ROW}  heap B/particle  ms per step by stage"
    )?;
    let chosen =
        CASES.into_iter().filter(|c| selection.only.is_empty() || selection.only.iter().any(|l| l == c.0));
    for case in chosen {
        let sizes: &[usize] = match (case.1, selection.quick) {
            (Setup::Drop(..), true) => &QUICK_SIZES,
            (Setup::Drop(..), false) => &FULL_SIZES,
            (_, true) => &QUICK_SCENE_SIZES,
            (_, false) => &FULL_SCENE_SIZES,
        };
        for &target in sizes {
            for mut row in measure(case, target, &threads, PARTICLE_STEPS)? {
                row.cost_vs_paper = rows
                    .iter()
                    .find(|r| r.model == PAPER_ROW && r.target == row.target && r.threads == row.threads)
                    .map(|paper| paper.throughput() / row.throughput());
                let stages: Vec<String> =
                    row.stage_ms.iter().map(|(s, ms)| format!("{} {ms:.3}", s.name())).collect();
                let ratio = row.cost_vs_paper.map_or("-".to_string(), |r| format!("{r:.2}"));
                writeln!(
                    stdout,
                    "{:11} {:7} {:8} {:6} {:6} {:17.3e} {:17.1} {:>6} {:16.0}  {}",
                    row.model,
                    row.threads,
                    row.particles,
                    row.wall_particles,
                    row.steps,
                    row.throughput(),
                    1e9 / row.throughput(),
                    ratio,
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
        title: "Throughput",
        x_label: "N (fluid particles)",
        y_label: "particle-steps per second",
        series: &throughput,
        log_x: true,
        log_y: true,
    }
    .write(&out.join("throughput"))?;
    let per_step = series(|r| 1e3 * r.wall / r.steps as f64);
    LineChart {
        title: "Wall time per step",
        x_label: "N (fluid particles)",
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
    /// Fluid particles.
    particles: usize,
    wall_particles: usize,
    steps: usize,
    /// s
    wall_seconds: f64,
    /// 1/s
    particle_steps_per_second: f64,
    peak_heap_bytes_per_particle: f64,
    /// The paper's numerics' particle-steps per second over this row's (empty on its own).
    cost_vs_paper: Option<f64>,
}

impl From<&Row> for CsvRow {
    fn from(r: &Row) -> Self {
        Self {
            model: r.model,
            threads: r.threads,
            particles: r.particles,
            wall_particles: r.wall_particles,
            steps: r.steps,
            wall_seconds: r.wall,
            particle_steps_per_second: r.throughput(),
            peak_heap_bytes_per_particle: r.peak_heap as f64 / r.particles as f64,
            cost_vs_paper: r.cost_vs_paper,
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
    fn a_measurement_times_every_stage_of_each_row() {
        for case in CASES {
            let rows = measure(case, 331, &[1, 2], 0).unwrap();
            assert_eq!(rows.iter().map(|r| r.threads).collect::<Vec<_>>(), [1, 2]);
            let row = &rows[0];
            let model = row.model;
            // The drop's packing has exactly 331; the other bodies' fill their area to a few %.
            let size = row.particles as f64 / 331.0;
            assert!((0.9..1.1).contains(&size), "{model}: {} particles for 331", row.particles);
            assert_eq!(row.wall_particles > 0, model == "wall", "{model}");
            assert!(row.steps == MIN_STEPS && row.throughput() > 0.0);
            let stages: Vec<&str> = row.stage_ms.iter().map(|(s, _)| s.name()).collect();
            for stage in ["neighbour_grid", "interactions", "integrate", "diagnostics"] {
                assert!(stages.contains(&stage), "{model}: {stage} not timed in {stages:?}");
            }
            // IIF is a term of the interactions pass; only CSF has a surface pass.
            assert_eq!(stages.contains(&"surface_tension"), model != "IIF", "{model}");
            // Only Verlet (the defaults) sums the density in a stage of its own.
            assert_eq!(stages.contains(&"density"), !matches!(model, "CSF" | "IIF"), "{model}");
        }
    }

    #[test]
    fn ring_counts_round_to_the_packing() {
        for (target, n) in [(1261, 1261), (4921, 4921), (20_000, 19_927), (1_000_000, 1_000_519)] {
            assert_eq!(ring_particles(rings_for(target)), n, "target {target}");
        }
    }
}
