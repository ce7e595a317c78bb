//! Command line: `droplet` runs the embedded default scene; `droplet run SCENE.yaml` runs a
//! scene file. Exit codes: 0 completed, 1 the run failed (unstable), 2 bad input.

use anyhow::Result;
use clap::{Parser, Subcommand};
use droplet::run::{self, Summary};
use droplet::scene::{DEFAULT_SCENE, RerunSink, Scene};
use std::path::PathBuf;
use std::process::ExitCode;

#[global_allocator]
static HEAP: droplet::heap::CountingAllocator = droplet::heap::CountingAllocator;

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
        /// Save a Rerun recording of every sample to FILE.rrd (needs the `rerun` feature).
        #[arg(long, value_name = "FILE.rrd", conflicts_with = "rerun_connect")]
        rerun: Option<PathBuf>,
        /// Stream every sample to a running Rerun viewer at ADDR, by default
        /// rerun+http://127.0.0.1:9876/proxy (needs the `rerun` feature).
        #[arg(long, value_name = "ADDR", num_args = 0..=1)]
        rerun_connect: Option<Option<String>>,
    },
    /// Measure particle-steps per second by model, size and thread count.
    Bench {
        /// Only N = 1261 and 4921.
        #[arg(long)]
        quick: bool,
        /// Output directory for bench.csv and the charts.
        #[arg(long, default_value = "out/bench")]
        out: PathBuf,
    },
    /// Run the paper's cases for both models and write report.md with figures.
    Report {
        /// The reduced version: coarsest cases, shorter runs (a few minutes).
        #[arg(long)]
        quick: bool,
        /// Output directory.
        #[arg(long, default_value = "out/report")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    match execute(Cli::parse().command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn execute(command: Option<Command>) -> Result<ExitCode> {
    match command {
        None => {
            let scene = Scene::parse(DEFAULT_SCENE, &[])?;
            let out = scene.output.directory.clone().unwrap_or_else(|| PathBuf::from("out/default"));
            run_scene(&scene, &out)
        }
        Some(Command::Run { scene, out, overrides, rerun, rerun_connect }) => {
            let (mut parsed, _) = Scene::load(&scene, &overrides)?;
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
            run_scene(&parsed, &out)
        }
        Some(Command::Bench { quick, out }) => {
            droplet::bench::bench(quick, &out)?;
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Report { quick, out }) => {
            droplet::report::report(quick, &out)?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn run_scene(scene: &Scene, out: &std::path::Path) -> Result<ExitCode> {
    let summary = run::run(scene, out)?.summary;
    print_summary(&summary, out);
    Ok(if summary.completed() { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

fn print_summary(s: &Summary, out: &std::path::Path) {
    let o = &s.outcome;
    println!(
        "outcome           {} at step {} (t = {:.6} s){}",
        o.status,
        o.step,
        o.time,
        o.reason.as_ref().map_or(String::new(), |r| format!(": {r}"))
    );
    println!("particles         {}", s.particles);
    println!("steps             {}  (simulated {:.6} s)", s.steps, s.simulated_time);
    println!(
        "wall time         {:.2} s, {:.3e} particle-steps/s on {} threads",
        s.wall_seconds, s.particle_steps_per_second, s.threads
    );
    let stages: Vec<String> = s.stage_ms_per_step.iter().map(|(k, v)| format!("{k} {:.3}", v)).collect();
    println!("ms per step       {}", stages.join(", "));
    println!(
        "max |rho/rho0-1|  {:.4}% (first period {:.4}%)",
        100.0 * s.max_density_error,
        100.0 * s.max_density_error_first_period
    );
    if let Some(osc) = &s.oscillation {
        println!(
            "period            {:.5} s over {} maxima: {:+.2}% vs Eq. 34 with R_eq ({:.5} s), {:+.2}% with R ({:.5} s)",
            osc.period,
            osc.peaks.len(),
            100.0 * osc.period_error_vs_req,
            osc.theory_period_req,
            100.0 * osc.period_error_vs_r,
            osc.theory_period_r
        );
        if let Some(m) = &osc.mode2 {
            println!(
                "mode-2 period     {:.5} s over {} maxima of a_2: {:+.2}% vs R_eq, {:+.2}% vs R; damping {:.3} 1/s",
                m.period,
                m.peaks.len(),
                100.0 * m.period_error_vs_req,
                100.0 * m.period_error_vs_r,
                m.damping_rate.unwrap_or(f64::NAN)
            );
        }
        if let Some(g) = osc.damping_rate {
            println!(
                "damping rate      {:.3} 1/s (viscous theory 4 nu/R^2 = {:.3} 1/s)",
                g, osc.theory_damping_rate
            );
        }
    }
    if let Some(st) = &s.settled {
        println!(
            "settled surface   kappa R_c {:.4} +- {:.4}; R_c {:.4e} m; interior p {:.2} Pa vs sigma/R_c {:.2} Pa ({:+.2}%); max speed {:.3e} m/s (Ca {:.2e})",
            st.kappa_rc_mean,
            st.kappa_rc_spread,
            st.surface_radius,
            st.interior_pressure,
            st.laplace_pressure,
            100.0 * st.pressure_error,
            st.max_speed,
            st.capillary_number
        );
    }
    println!("outputs           {}", out.display());
}
