//! Running a scene: set up the particles, step until the end, a failure or an interrupt,
//! sample, write timeseries.csv, snapshots and summary.json. Every file is written whole or
//! not at all; whatever ends the run, its summary and its time series up to then are written.

use crate::analysis::{self, Peak, Sample, SettledSurface};
use crate::output::{AtomicFile, write_atomic};
use crate::rerun_log::Logger;
use crate::scene::Scene;
use anyhow::{Context, Result};
use bevy_ecs::world::World;
use droplet_systems::Simulation;
use droplet_systems::components::{
    Curvature, Density, Normal, Position, PositionDivergence, SurfaceFlag, Velocity,
};
use droplet_systems::integrate::SimClock;
use droplet_systems::neighbours::Neighbours;
use droplet_systems::packing::{ring_packing, stretch};
use glam::DVec2;
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// How a run ended.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// "completed", "failed" or "interrupted".
    pub status: &'static str,
    /// For a failure: its class (diverged, escaped, clumped) and reason; for an interrupt,
    /// its reason.
    pub class: Option<&'static str>,
    pub reason: Option<String>,
    pub step: u64,
    pub time: f64,
}

/// Period and damping of r_x(t).
#[derive(Clone, Debug, Serialize)]
pub struct Oscillation {
    pub peaks: Vec<Peak>,
    /// Mean spacing of successive maxima (s).
    pub period: f64,
    /// Eq. 34 with the nominal R and with R_eq = R + Δs/2 (s).
    pub theory_period_r: f64,
    pub theory_period_req: f64,
    pub period_error_vs_r: f64,
    pub period_error_vs_req: f64,
    /// Fitted decay rate of r_x peak - R (1/s), against 4 nu / R^2.
    pub damping_rate: Option<f64>,
    pub theory_damping_rate: f64,
    /// Periods until the amplitude falls below 5% of its start, from the fitted rate.
    pub periods_to_5_percent: Option<f64>,
    /// The same from the maxima of the mode-2 Fourier amplitude a_2(t) of the surface, which
    /// the higher modes of the elliptic start do not shift.
    pub mode2: Option<ModeTwo>,
}

/// Period and damping of the mode-2 amplitude a_2(t).
#[derive(Clone, Debug, Serialize)]
pub struct ModeTwo {
    pub peaks: Vec<Peak>,
    pub period: f64,
    pub period_error_vs_r: f64,
    pub period_error_vs_req: f64,
    /// Fitted decay rate of the a_2 maxima (1/s).
    pub damping_rate: Option<f64>,
}

/// A period from the first trough of a_2(t).
#[derive(Clone, Debug, Serialize)]
pub struct TroughPeriod {
    pub trough: Peak,
    pub period: f64,
    pub period_error_vs_req: f64,
}

/// Everything summary.json holds.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub scene: Scene,
    pub particles: usize,
    pub steps: u64,
    pub simulated_time: f64,
    pub wall_seconds: f64,
    pub threads: usize,
    /// N x steps / wall seconds of the stepping loop.
    pub particle_steps_per_second: f64,
    /// Wall milliseconds per step in each stage.
    pub stage_ms_per_step: BTreeMap<&'static str, f64>,
    pub outcome: Outcome,
    /// max |rho/rho0 - 1| over the run, and over the first period (Eq. 34 with R_eq when no
    /// period was measured).
    pub max_density_error: f64,
    pub max_density_error_first_period: f64,
    pub oscillation: Option<Oscillation>,
    /// For a stretched start: twice the time of the first trough of a_2(t), the period of an
    /// oscillation too damped for a second maximum (IIF), against Eq. 34 with R_eq.
    pub mode2_trough_period: Option<TroughPeriod>,
    /// For a droplet started circular: the surface over the second half of the run.
    pub settled: Option<SettledSurface>,
}

impl Summary {
    pub fn completed(&self) -> bool {
        self.outcome.status == "completed"
    }

    pub fn interrupted(&self) -> bool {
        self.outcome.status == "interrupted"
    }
}

/// Builds the scene's particles and simulation.
pub fn build(scene: &Scene) -> Simulation {
    let g = &scene.geometry;
    let mut x = ring_packing(g.radius, g.rings());
    if let Some(theta) = g.stretch_theta {
        stretch(&mut x, theta);
    }
    Simulation::new(&x, scene.discretisation(), &scene.surface_tension)
}

/// What a run leaves in memory beside its files.
pub struct RunRecord {
    pub summary: Summary,
    pub samples: Vec<Sample>,
    pub snapshots: Vec<Snapshot>,
}

/// Runs `scene`, writing its outputs to `out`.
pub fn run(scene: &Scene, out: &Path) -> Result<RunRecord> {
    run_until(scene, out, &AtomicBool::new(false), ProgressBar::new(1000))
}

/// Files a run writes, besides `snapshot_t*.csv`.
const RUN_FILES: [&str; 2] = ["timeseries.csv", "summary.json"];

/// Runs `scene` until it ends or `stop` is set (checked before every step; a signal sets it),
/// writing its outputs to `out` and drawing its progress on `progress` (a sweep shows its
/// parallel runs together). The caller has agreed to replace what an earlier run left in
/// `out`: its files are removed first, so that the directory never mixes two runs.
pub fn run_until(scene: &Scene, out: &Path, stop: &AtomicBool, progress: ProgressBar) -> Result<RunRecord> {
    // First, so that a missing feature or an unreachable sink fails before any output.
    let mut logger = scene.output.rerun.as_ref().map(|sink| Logger::open(sink, scene)).transpose()?;
    fs::create_dir_all(out).with_context(|| format!("cannot create output directory {}", out.display()))?;
    remove_earlier_run(out)?;
    let mut sim = build(scene);
    let particles = sim.world.query::<&Position>().iter(&sim.world).len();
    let mut series = CsvWriter::create(&out.join("timeseries.csv"))?;
    let mut snapshots: Vec<f64> = scene.output.snapshot_times.clone();
    snapshots.sort_by(f64::total_cmp);
    let mut snapshots = snapshots.into_iter().peekable();
    let mut taken = Vec::new();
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
            let s = sample(&mut sim);
            series.row(&s)?;
            if let Some(logger) = &mut logger {
                logger.frame(&sim)?;
            }
            samples.push(s);
            progress.set_position((1000.0 * fraction(clock)) as u64);
            progress.set_message(format!("t = {:.4} s", clock.time));
            next_sample += interval * ((clock.time - next_sample) / interval).floor().max(0.0) + interval;
        }
        while snapshots.peek().is_some_and(|&t| clock.time >= t) {
            let t = snapshots.next().expect("peeked");
            let snapshot = take_snapshot(&mut sim);
            write_snapshot(&snapshot, &out.join(format!("snapshot_t{t:.6}.csv")))?;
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

    let summary = summarise(scene, &sim, &samples, particles, wall, end);
    let json = serde_json::to_string_pretty(&summary)?;
    write_atomic(&out.join("summary.json"), (json + "\n").as_bytes())?;
    if let Some(logger) = logger {
        logger.finish(&summary)?;
    }
    Ok(RunRecord { summary, samples, snapshots: taken })
}

/// Removes the files an earlier run left in `out`, and nothing else.
fn remove_earlier_run(out: &Path) -> Result<()> {
    for entry in fs::read_dir(out).with_context(|| format!("cannot read {}", out.display()))? {
        let path = entry.with_context(|| format!("cannot read {}", out.display()))?.path();
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let snapshot = name.starts_with("snapshot_t") && name.ends_with(".csv");
        if (snapshot || RUN_FILES.contains(&name.as_str())) && path.is_file() {
            fs::remove_file(&path).with_context(|| format!("cannot remove {}", path.display()))?;
        }
    }
    Ok(())
}

/// Why the stepping loop stopped.
enum End {
    Completed,
    Failed(droplet_systems::diagnostics::Failure),
    Interrupted,
}

fn summarise(
    scene: &Scene,
    sim: &Simulation,
    samples: &[Sample],
    particles: usize,
    wall: f64,
    end: End,
) -> Summary {
    let clock = sim.clock();
    let fluid = &scene.fluid;
    let g = &scene.geometry;
    let r_eq = g.radius + 0.5 * g.spacing;
    let t_r = analysis::rayleigh_period(fluid.density, fluid.surface_tension, g.radius);
    let t_req = analysis::rayleigh_period(fluid.density, fluid.surface_tension, r_eq);
    let times: Vec<f64> = samples.iter().map(|s| s.time).collect();
    let r_x: Vec<f64> = samples.iter().map(|s| s.r_x).collect();
    // Mode-2 analysis only for a stretched start: a static droplet's r_x rings acoustically.
    let peaks = if g.stretch_theta.is_some() { analysis::maxima(&times, &r_x) } else { Vec::new() };
    let a2: Vec<f64> = samples.iter().map(|s| s.mode2_amplitude).collect();
    let mode2_peaks = if g.stretch_theta.is_some() { analysis::maxima(&times, &a2) } else { Vec::new() };
    let mode2 = analysis::period(&mode2_peaks).map(|period| ModeTwo {
        period,
        period_error_vs_r: period / t_r - 1.0,
        period_error_vs_req: period / t_req - 1.0,
        damping_rate: analysis::damping_rate(&mode2_peaks, 0.0),
        peaks: mode2_peaks.clone(),
    });
    let oscillation = analysis::period(&peaks).map(|period| {
        let gamma = analysis::damping_rate(&peaks, g.radius);
        Oscillation {
            period,
            theory_period_r: t_r,
            theory_period_req: t_req,
            period_error_vs_r: period / t_r - 1.0,
            period_error_vs_req: period / t_req - 1.0,
            damping_rate: gamma,
            theory_damping_rate: 4.0 * fluid.kinematic_viscosity() / (g.radius * g.radius),
            periods_to_5_percent: gamma.filter(|&g| g > 0.0).map(|g| 20f64.ln() / g / period),
            peaks: peaks.clone(),
            mode2,
        }
    });
    let mode2_trough_period =
        g.stretch_theta.and_then(|_| analysis::first_trough(&times, &a2)).map(|trough| TroughPeriod {
            trough,
            period: 2.0 * trough.time,
            period_error_vs_req: 2.0 * trough.time / t_req - 1.0,
        });
    let first_period = oscillation.as_ref().map_or(t_req, |o| o.period);
    let max_over = |until: f64| {
        samples.iter().filter(|s| s.time <= until).map(|s| s.max_density_error).fold(0.0, f64::max)
    };
    let steps = clock.step;
    let stage_ms_per_step = sim
        .timings()
        .per_stage()
        .map(|(stage, t)| (stage.name(), 1e3 * t.as_secs_f64() / steps.max(1) as f64))
        .collect();
    let outcome = match end {
        End::Completed => {
            Outcome { status: "completed", class: None, reason: None, step: steps, time: clock.time }
        }
        End::Failed(f) => Outcome {
            status: "failed",
            class: Some(f.reason.class()),
            reason: Some(f.reason.to_string()),
            step: f.step,
            time: f.time,
        },
        End::Interrupted => Outcome {
            status: "interrupted",
            class: None,
            reason: Some("stopped on request (Ctrl-C or a termination signal) before the end".into()),
            step: steps,
            time: clock.time,
        },
    };
    Summary {
        scene: scene.clone(),
        particles,
        steps,
        simulated_time: clock.time,
        wall_seconds: wall,
        threads: rayon::current_num_threads(),
        particle_steps_per_second: particles as f64 * steps as f64 / wall,
        stage_ms_per_step,
        outcome,
        max_density_error: max_over(f64::INFINITY),
        max_density_error_first_period: max_over(first_period),
        oscillation,
        mode2_trough_period,
        // Only a droplet started at rest in its equilibrium shape settles.
        settled: if g.stretch_theta.is_none() {
            analysis::settled_surface(samples, fluid.surface_tension, fluid.viscosity)
        } else {
            None
        },
    }
}

/// Measures the state now, probing the free surface for every model.
fn sample(sim: &mut Simulation) -> Sample {
    sim.probe_surface();
    let clock = sim.clock();
    let d = sim.diagnostics().clone();
    let fluid = sim.discretisation().fluid.clone();
    let centre = d.centre;
    let half_spacing = 0.5 * sim.discretisation().spacing;
    let world = &mut sim.world;
    let mut surface = Vec::new();
    let mut polar = Vec::new();
    for (x, flag, kappa) in world.query::<(&Position, &SurfaceFlag, &Curvature)>().iter(world) {
        if flag.0 {
            let d = x.0 - centre;
            surface.push((d.length(), kappa.0));
            polar.push((d.y.atan2(d.x), d.length()));
        }
    }
    let close_pair_fraction = close_pair_fraction(world, half_spacing);
    let n_s = surface.len().max(1) as f64;
    let surface_radius = surface.iter().map(|s| s.0).sum::<f64>() / n_s;
    let kappa_rc: Vec<f64> = surface.iter().map(|s| s.1 * surface_radius).collect();
    let kappa_rc_mean = kappa_rc.iter().sum::<f64>() / n_s;
    let kappa_rc_std = (kappa_rc.iter().map(|k| (k - kappa_rc_mean).powi(2)).sum::<f64>() / n_s).sqrt();
    let (mut p_sum, mut p_count) = (0.0, 0usize);
    for (x, rho) in world.query::<(&Position, &Density)>().iter(world) {
        if (x.0 - centre).length() < 0.5 * surface_radius {
            p_sum += fluid.pressure(rho.0);
            p_count += 1;
        }
    }
    Sample {
        time: clock.time,
        step: clock.step,
        dt: clock.dt,
        r_x: d.r_x,
        r_y: d.r_y,
        kinetic_energy: d.kinetic_energy,
        max_density_error: d.max_density_error,
        surface_count: surface.len(),
        surface_radius,
        kappa_rc_mean,
        kappa_rc_std,
        interior_pressure: p_sum / p_count.max(1) as f64,
        max_speed: d.max_speed,
        mode2_amplitude: analysis::fourier_cosine(&mut polar, 2),
        close_pair_fraction,
    }
}

/// Fraction of particles with a neighbour closer than `limit`, from the probe's neighbour lists.
fn close_pair_fraction(world: &mut World, limit: f64) -> f64 {
    let x: Vec<DVec2> = world.query::<&Position>().iter(world).map(|p| p.0).collect();
    let nb = world.resource::<Neighbours>();
    let close =
        (0..x.len()).filter(|&i| nb.of(i).iter().any(|&j| (x[i] - x[j as usize]).length() < limit)).count();
    close as f64 / x.len().max(1) as f64
}

/// The state of one particle in a snapshot.
#[derive(Clone, Copy, Debug)]
pub struct ParticleState {
    pub x: DVec2,
    pub v: DVec2,
    pub density: f64,
    pub pressure: f64,
    pub div_r: f64,
    pub surface: bool,
    pub normal: DVec2,
    pub curvature: f64,
}

/// All particles at one time, with the free surface probed.
#[derive(Clone, Debug)]
pub struct Snapshot {
    pub time: f64,
    pub particles: Vec<ParticleState>,
}

fn take_snapshot(sim: &mut Simulation) -> Snapshot {
    sim.probe_surface();
    let time = sim.clock().time;
    let fluid = sim.discretisation().fluid.clone();
    let world = &mut sim.world;
    let mut q = world
        .query::<(&Position, &Velocity, &Density, &PositionDivergence, &SurfaceFlag, &Normal, &Curvature)>();
    let particles = q
        .iter(world)
        .map(|(x, v, rho, div, s, n, k)| ParticleState {
            x: x.0,
            v: v.0,
            density: rho.0,
            pressure: fluid.pressure(rho.0),
            div_r: div.0,
            surface: s.0,
            normal: n.0,
            curvature: k.0,
        })
        .collect();
    Snapshot { time, particles }
}

/// One CSV row per particle: position, velocity, density, pressure, div r, surface flag,
/// normal, curvature.
fn write_snapshot(snapshot: &Snapshot, path: &Path) -> Result<()> {
    let mut w = AtomicFile::create(path)?;
    writeln!(w, "x,y,vx,vy,density,pressure,div_r,surface,nx,ny,curvature")?;
    for p in &snapshot.particles {
        writeln!(
            w,
            "{:e},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e},{:e}",
            p.x.x,
            p.x.y,
            p.v.x,
            p.v.y,
            p.density,
            p.pressure,
            p.div_r,
            u8::from(p.surface),
            p.normal.x,
            p.normal.y,
            p.curvature
        )?;
    }
    w.commit()
}

/// timeseries.csv, finished on every outcome so that a failed or interrupted run keeps what
/// it sampled. Rows stream into a temporary file beside it, renamed at the end.
struct CsvWriter {
    w: AtomicFile,
    path: PathBuf,
}

impl CsvWriter {
    fn create(path: &Path) -> Result<Self> {
        let mut w = AtomicFile::create(path)?;
        writeln!(
            w,
            "time,step,dt,r_x,r_y,kinetic_energy,max_density_error,surface_count,surface_radius,kappa_rc_mean,kappa_rc_std,interior_pressure,max_speed,mode2_amplitude,close_pair_fraction"
        )?;
        Ok(Self { w, path: path.to_owned() })
    }

    fn row(&mut self, s: &Sample) -> Result<()> {
        writeln!(
            self.w,
            "{:e},{},{:e},{:e},{:e},{:e},{:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            s.time,
            s.step,
            s.dt,
            s.r_x,
            s.r_y,
            s.kinetic_energy,
            s.max_density_error,
            s.surface_count,
            s.surface_radius,
            s.kappa_rc_mean,
            s.kappa_rc_std,
            s.interior_pressure,
            s.max_speed,
            s.mode2_amplitude,
            s.close_pair_fraction
        )
        .with_context(|| format!("cannot write {}", self.path.display()))
    }

    fn finish(self) -> Result<()> {
        self.w.commit()
    }
}
