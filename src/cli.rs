//! The command line: `droplet` runs the embedded default scene; `droplet run SCENE.yaml` runs a
//! scene file; `bench`, `report` and `sweep` as their modules say. Exit codes: 0 completed,
//! 1 the run failed (unstable), 2 bad input (a scene rejected, an output directory that holds
//! results without `--force`), 130 interrupted (Ctrl-C, SIGTERM or SIGHUP). Output to a closed
//! pipe (`droplet ... | head`) ends the printing quietly.

use crate::output::{claim_directory, is_broken_pipe};
use crate::report::case::Depth;
use crate::run::{self, ExactMode, Outcome, Summary};
use crate::scene::{DEFAULT_SCENE, RerunSink, Scene};
use crate::sweep::slurm;
use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use droplet_systems::params::capillary_velocity;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set by Ctrl-C (SIGINT), SIGTERM or SIGHUP: the run stops before its next step and writes
/// what it has.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Exit code of an interrupted run: 128 + SIGINT, as shells report it.
const EXIT_INTERRUPTED: u8 = 130;

/// Where `droplet` with no arguments writes. It is the demo's own directory: each such run
/// replaces it, so that the README's first command works on a fresh clone and when re-run.
const DEFAULT_OUT: &str = "out/default";

#[derive(Parser)]
#[command(version, about = "2D SPH droplet with CSF or IIF surface tension (Ehigiamusoe et al. 2018)")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scene file.
    Run {
        /// The scene (YAML).
        scene: PathBuf,
        /// Output directory (default: the scene's output.directory, else out/<scene name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override a scene field, e.g. --set numerics.h_over_dx=1.2 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// Replace the results an earlier run left in the output directory.
        #[arg(long)]
        force: bool,
        /// Also write each snapshot as a VTK file for ParaView, listed in snapshots.pvd
        /// (needs output.snapshot_times).
        #[arg(long)]
        vtk: bool,
        /// Save a Rerun recording of every sample to FILE.rrd (needs the `rerun` feature).
        #[arg(long, value_name = "FILE.rrd", conflicts_with = "rerun_connect")]
        rerun: Option<PathBuf>,
        /// Stream every sample to a running Rerun viewer at ADDR, by default
        /// rerun+http://127.0.0.1:9876/proxy (needs the `rerun` feature).
        #[arg(long, value_name = "ADDR", num_args = 0..=1)]
        rerun_connect: Option<Option<String>>,
    },
    /// Measure particle-steps per second by model, scene, size and thread count.
    Bench {
        /// Only N = 1261 and 4921 for the drop, 4921 for the other scenes.
        #[arg(long)]
        quick: bool,
        /// Only the rows of this label (CSF, CSF-V, IIF, coalescence, wall); repeatable.
        #[arg(long, value_name = "LABEL")]
        only: Vec<String>,
        /// Alternate this build's benchmark with OTHER's (another droplet binary) and print
        /// the ratios of their throughputs pair by pair.
        #[arg(long, value_name = "OTHER")]
        compare: Option<PathBuf>,
        /// Pairs of runs for --compare.
        #[arg(long, default_value_t = 3, requires = "compare")]
        pairs: usize,
        /// Output directory for bench.csv and the charts.
        #[arg(long, default_value = "out/bench")]
        out: PathBuf,
        /// Replace the results of an earlier benchmark in the output directory.
        #[arg(long)]
        force: bool,
    },
    /// Run a scene over a grid of overrides; one CSV row per point, resumable, and charts.
    Sweep {
        /// The sweep file (YAML).
        sweep: PathBuf,
        /// Points run at once, each on max(1, cores/K) threads.
        #[arg(long, default_value_t = 1, conflicts_with_all = ["slurm", "point", "collect"])]
        jobs: usize,
        /// Output directory (default: the sweep's output, else out/sweeps/<sweep name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Write DIR/<sweep name>.sbatch, a Slurm job array with one task per point, instead
        /// of running the sweep.
        #[arg(long, value_name = "DIR", conflicts_with_all = ["point", "collect"])]
        slurm: Option<PathBuf>,
        /// The script's Slurm partition.
        #[arg(long, requires = "slurm")]
        partition: Option<String>,
        /// The script's time limit per task, e.g. 30:00 or 1-00:00:00.
        #[arg(long, requires = "slurm")]
        time: Option<String>,
        /// CPUs (and threads) of each task.
        #[arg(long, requires = "slurm", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
        cpus_per_task: u32,
        /// Submit the script with sbatch and print the job id.
        #[arg(long, requires = "slurm")]
        submit: bool,
        /// Run only point K (0 to points-1, in grid order) and write its row to
        /// points/<id>/row.csv: a task of the job array.
        #[arg(long, value_name = "K", conflicts_with = "collect")]
        point: Option<usize>,
        /// Append the points' row files to sweep.csv and draw the charts, running nothing.
        #[arg(long)]
        collect: bool,
    },
    /// Run the paper's cases for both models and the liquids, and write report.md with figures;
    /// a case an earlier report left in the directory is reused while its scene and the
    /// build's physics are the same.
    Report {
        /// The smoke run: every section on the coarsest cases, shorter runs (under a minute).
        #[arg(long, conflicts_with = "full")]
        quick: bool,
        /// Everything: N = 4921, the liquids at N = 4921, their ablation and stability map.
        #[arg(long)]
        full: bool,
        /// Cases run at once, longest first, each on max(1, cores/K) threads (default: one
        /// per core).
        #[arg(long)]
        jobs: Option<usize>,
        /// Output directory.
        #[arg(long, default_value = "out/report")]
        out: PathBuf,
        /// Run every case again, and write into a directory that holds other results.
        #[arg(long)]
        force: bool,
    },
}

/// Parses the command line, runs the command and says how it ended.
pub fn main() -> ExitCode {
    match execute(Cli::parse().command) {
        Ok(code) => code,
        // The reader of the output has gone: nothing left to say.
        Err(e) if is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            let _ = writeln!(io::stderr(), "error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn execute(command: Option<Command>) -> Result<ExitCode> {
    match command {
        None => {
            let scene = Scene::parse(DEFAULT_SCENE, &[])?;
            let out = scene.output.directory.clone().unwrap_or_else(|| PathBuf::from(DEFAULT_OUT));
            run_scene(&scene, &out, true)
        }
        Some(Command::Run { scene, out, overrides, force, vtk, rerun, rerun_connect }) => {
            let (mut parsed, _) = Scene::load(&scene, &overrides)?;
            if vtk {
                parsed.output.enable_vtk()?;
            }
            // The flags replace the scene's own output.rerun.
            if let Some(sink) = rerun
                .map(|path| RerunSink::Save { path })
                .or(rerun_connect.map(|url| RerunSink::Connect { url }))
            {
                sink.check()?;
                parsed.output.rerun = Some(sink);
            }
            let stem = scene.file_stem().map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
            let out = out
                .or_else(|| parsed.output.directory.clone())
                .unwrap_or_else(|| PathBuf::from("out").join(stem));
            run_scene(&parsed, &out, force)
        }
        Some(Command::Bench { quick, only, compare, pairs, out, force }) => {
            claim_directory(&out, force)?;
            let selection = crate::bench::Selection { quick, only };
            match compare {
                Some(other) => crate::bench::compare::compare(&other, &selection, pairs, &out)?,
                None => crate::bench::bench(&selection, &out)?,
            }
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Sweep {
            sweep,
            jobs,
            out,
            slurm,
            partition,
            time,
            cpus_per_task,
            submit,
            point,
            collect,
        }) => {
            let out = out.as_deref();
            if let Some(dir) = slurm {
                let options = slurm::Options { partition, time, cpus_per_task };
                let script = slurm::write_script(&sweep, out, &dir, &options)?;
                println!("{} tasks: {}", script.tasks, script.path.display());
                if submit {
                    println!("submitted job {}", slurm::submit(&script.path)?);
                }
            } else if let Some(k) = point {
                let r = crate::sweep::point(&sweep, out, k)?;
                let did = if r.ran { "ran" } else { "already done" };
                println!("point {k} ({}, {}): {did}; row in {}", r.label, r.id, r.row.display());
            } else {
                let r = if collect {
                    crate::sweep::collect(&sweep, out)?
                } else {
                    crate::sweep::sweep(&sweep, jobs, out)?
                };
                let merged = if r.merged > 0 {
                    format!(" ({} from points/*/row.csv)", r.merged)
                } else {
                    String::new()
                };
                println!(
                    "{} points: {} run, {} already done{merged}; {}",
                    r.points,
                    r.ran,
                    r.skipped,
                    r.csv.display()
                );
                if !r.missing.is_empty() {
                    let list = slurm::array_list(&r.missing);
                    let stem = sweep.file_stem().unwrap_or_default().to_string_lossy();
                    let out = r.csv.parent().unwrap_or(Path::new("."));
                    println!(
                        "no row yet for {} of {} points: {list}; rerun them with `sbatch --array={list} DIR/{stem}.sbatch` or `droplet sweep {} --out {} --point K`",
                        r.missing.len(),
                        r.points,
                        sweep.display(),
                        out.display()
                    );
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Report { quick, full, jobs, out, force }) => {
            // A report's own directory is its cache; any other that holds files is refused.
            if !out.join("cases").is_dir() {
                claim_directory(&out, force)?;
            }
            let depth = match (quick, full) {
                (true, _) => Depth::Quick,
                (_, true) => Depth::Full,
                _ => Depth::Default,
            };
            crate::report::report(depth, jobs.unwrap_or_else(crate::report::default_jobs), &out, force)?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn run_scene(scene: &Scene, out: &Path, force: bool) -> Result<ExitCode> {
    claim_directory(out, force)?;
    // Not a second-press exit: `timeout` and process-group signals deliver SIGINT twice,
    // and the outputs take only the rest of one step to write.
    ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed))
        .context("cannot install the Ctrl-C handler")?;
    let summary = run::run_until(scene, out, &INTERRUPTED, indicatif::ProgressBar::new(1000))?.summary;
    let code = match summary.ending.outcome {
        Outcome::Completed => ExitCode::SUCCESS,
        Outcome::Interrupted => ExitCode::from(EXIT_INTERRUPTED),
        Outcome::Failed { .. } => ExitCode::from(1),
    };
    match print_summary(&mut io::stdout().lock(), &summary, out) {
        // The outputs are written; a reader that stopped early changes nothing.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(code),
        Err(e) => Err(e).context("cannot print the summary"),
        Ok(()) => Ok(code),
    }
}

/// The run in at most 15 lines: what ran, how it ended, its cost, and its numbers against the
/// theory; everything else is in summary.json.
fn print_summary(w: &mut impl Write, s: &Summary, out: &Path) -> io::Result<()> {
    let percent = |e: Option<f64>| e.map_or("-".to_string(), |e| format!("{:+.2}%", 100.0 * e));
    let (f, g, n) = (&s.scene.fluid, &s.scene.geometry, &s.scene.numerics);
    writeln!(w, "outcome    {}", s.ending.describe())?;
    writeln!(
        w,
        "scene      {}, N = {}, R_eq {:.4} mm, Oh {:.2e}",
        s.scene.model(),
        s.particles,
        1e3 * g.equivalent_radius(),
        f.viscosity / (f.density * f.surface_tension * g.equivalent_radius()).sqrt()
    )?;
    let capillary_mach = capillary_velocity(f.density, f.surface_tension, g.length_scale()) / f.sound_speed;
    let polygon = s.scene.surface_tension.has_boundary_polygon();
    let mut share = match n.laplace_pressure_in_particles {
        Some(share) => format!(", Laplace share {share:.3} in the particles"),
        None if polygon => ", Laplace share in the particles each drop's own (T27)".to_owned(),
        None => String::new(),
    };
    share += &match n.density_diffusion {
        Some(delta) if delta > 0.0 => format!(", density diffusion {delta}"),
        None if polygon => ", density diffusion each drop's own (T28)".to_owned(),
        _ => String::new(),
    };
    writeln!(
        w,
        "numerics   {:?}, sound speed {:.3} m/s (capillary Mach {capillary_mach:.3}){share}",
        n.integrator, f.sound_speed
    )?;
    writeln!(w, "terms      {}", s.terms.join(", "))?;
    writeln!(
        w,
        "run time   {:.1} s for {} steps ({:.6} s simulated), {:.3e} particle-steps/s on {} threads",
        s.wall_seconds, s.steps, s.simulated_time, s.particle_steps_per_second, s.threads
    )?;
    writeln!(
        w,
        "density    max |rho/rho0 - 1| {:.3}% ({:.3}% in the first period)",
        100.0 * s.max_density_deviation,
        100.0 * s.max_density_deviation_first_period
    )?;
    if let Some(osc) = &s.oscillation {
        let exact = |m: &ExactMode| {
            let period = m.period.map_or("none (overdamped)".to_string(), |t| format!("{t:.5} s"));
            format!("T {period}, gamma {:.4} 1/s", m.damping_rate)
        };
        writeln!(w, "exact      mode 2 at R_eq: {}", exact(&osc.exact_req))?;
        if let Some(m) = &osc.mode2 {
            let at_amplitude = s.scene.ring().and_then(|g| g.stretch_theta).map_or(String::new(), |theta| {
                format!(
                    "; {} at its amplitude (eps {:.3})",
                    percent(m.period_error_vs_exact_req_at_amplitude),
                    crate::analysis::theory::stretch_amplitude(theta)
                )
            });
            writeln!(
                w,
                "period     {:.5} s over {} maxima of a_2: {} vs exact{at_amplitude}",
                m.period,
                m.peaks.len(),
                percent(m.period_error_vs_exact_req)
            )?;
            let rate = m.damping_rate.map_or("-".to_string(), |g| format!("{g:.4} 1/s"));
            writeln!(
                w,
                "damping    {rate} from the maxima of a_2: {} vs exact",
                percent(m.damping_error_vs_exact_req)
            )?;
        }
    }
    if let Some(e) = &s.theory_error {
        writeln!(w, "theory     not evaluated: {e}")?;
    }
    if let (None, Some(t)) = (&s.oscillation, &s.mode2_trough_period) {
        // No rate where the trough does not fall below zero.
        let rate = t.damping_rate.map_or("-".to_string(), |g| format!("{g:.3}"));
        writeln!(
            w,
            "trough     {:.5} s: period {:.5} s ({} vs exact), damping {rate} 1/s ({} vs exact)",
            t.trough.time,
            t.period,
            percent(t.period_error_vs_exact_req),
            percent(t.damping_error_vs_exact_req)
        )?;
    }
    if let Some(st) = &s.settled {
        writeln!(
            w,
            "settled    kappa R_c {:.4} +- {:.4}; interior p {:.2} Pa vs sigma/R_c {:.2} Pa ({:+.2}%)",
            st.kappa_rc_mean,
            st.kappa_rc_spread,
            st.interior_pressure,
            st.laplace_pressure,
            100.0 * st.pressure_error,
        )?;
    }
    if s.scene.ring().is_none() {
        let c = &s.drops.changes;
        let mut changes: Vec<String> =
            c.iter().take(3).map(|(t, n)| format!("{n} at {:.3} ms", 1e3 * t)).collect();
        if c.len() > 3 {
            changes.push(format!("{} changes in all: drops.csv", c.len()));
        }
        let changes = if changes.is_empty() { String::new() } else { format!(" ({})", changes.join(", ")) };
        writeln!(w, "drops      {} at the start, {} at the end{changes}", s.drops.start, s.drops.end)?;
    }
    writeln!(w, "outputs    {} (summary.json, timeseries.csv, drops.csv)", out.display())
}
