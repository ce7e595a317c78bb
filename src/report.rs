//! `droplet report`: runs the paper's cases for both models and writes `report.md`, with
//! figures beside it (PNG and SVG), setting every number next to the paper's and theory's.
//!
//! Cases are the shipped scenarios with overrides, so the report and the scenes cannot
//! drift apart. `--quick` runs the same sections on the coarsest cases and shorter times.

use crate::analysis::Sample;
use crate::charts::{LineChart, ParticleMaps, Particles, Series, SeriesStyle};
use crate::output::{note, write_atomic};
use crate::run::{self, RunRecord, Snapshot};
use crate::scene::Scene;
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

const STATIC_BASE: &str = include_str!("../scenarios/static_csf_331.yaml");
const OSCILLATING_BASE: &str = include_str!("../scenarios/oscillating_csf_1261.yaml");

/// The paper's results (SPEC.md section 4).
const PAPER_CSF_KAPPA_ERROR: f64 = 0.004;
const PAPER_IIF_KAPPA_ERROR: f64 = 0.03;
const PAPER_PERIOD_ERROR: f64 = 0.005;
const PAPER_DENSITY_ERROR: f64 = 0.006;
/// "Beyond the paper" targets of issue 3.
const TARGET_KAPPA_ERROR: f64 = 0.001;
const TARGET_PERIOD_ERROR_FINEST: f64 = 0.002;
const TARGET_DAMPING_ERROR: f64 = 0.1;
const TARGET_CAPILLARY_NUMBER: f64 = 1e-4;

/// IIF needs a stiffer equation of state than CSF: at the calibrated strength the bulk
/// virial of the pair force (about 2 kPa) compresses the fluid by several percent and fails
/// the 10% density limit within the first millisecond at c_s = 5 m/s, and at N >= 1261 at
/// c_s = 10 m/s.
const IIF_SOUND_SPEED: f64 = 20.0;
/// Sound speed of the calibration runs: at their small strength 10 m/s keeps the fluid
/// within 1%, at half the cost of IIF_SOUND_SPEED.
const CALIBRATION_SOUND_SPEED: f64 = 10.0;
/// Strength of the calibration runs (N/m): small, so that the response is linear in it.
const IIF_REFERENCE_STRENGTH: f64 = 0.001;
/// The paper's "0.012 for water", evaluated as given (as N/m, with the paper's c_s).
const IIF_PAPER_STRENGTH: f64 = 0.012;
/// Radii of the two-radius Laplace calibration (m).
const CALIBRATION_RADII: [f64; 2] = [1.0e-3, 2.0e-3];
/// Kinematic viscosity of the calibration runs, as a multiple of c_s h (m^2/s). Viscosity
/// does not enter the Laplace pressure; it damps the breathing mode, whose ringing (tens of
/// Pa) would swamp the pressure difference between the radii (a few Pa). The leapfrog update
/// (Eq. 17) is unstable on the viscous term between its Euler steps, so nu is held at
/// lambda dt = 3.1 nu dt / h^2 ~ 0.05 (runs at 0.155 clumped within 300 steps).
const CALIBRATION_NU_OVER_CH: f64 = 0.06;

/// What to run.
struct Plan {
    /// Spacings of the static droplet (R = 1 mm) and the oscillating one (R = 2 mm) (m).
    static_spacings: Vec<f64>,
    oscillating_spacings: Vec<f64>,
    /// Spacings at which IIF is calibrated (m).
    calibration_spacings: Vec<f64>,
    static_end: f64,
    oscillating_end: f64,
    /// Long enough for the 2 mm droplet's breathing mode to die out (s).
    calibration_end: f64,
    /// Snapshot times of the oscillating droplet (s): a period in quarters, and the paper's
    /// time of largest density deviation, 0.015 s.
    snapshot_times: Vec<f64>,
    /// Run the one-factor-at-a-time error budget of the period.
    budget: bool,
}

impl Plan {
    fn new(quick: bool) -> Self {
        if quick {
            Self {
                static_spacings: vec![1.0e-4],
                oscillating_spacings: vec![1.0e-4],
                calibration_spacings: vec![1.0e-4],
                static_end: 0.02,
                oscillating_end: 0.037,
                calibration_end: 0.03,
                snapshot_times: vec![0.0, 0.007, 0.014, 0.015, 0.021, 0.028],
                budget: false,
            }
        } else {
            Self {
                static_spacings: vec![1.0e-4, 5.0e-5, 2.5e-5],
                oscillating_spacings: vec![1.0e-4, 2.0e-3 / 30.0, 5.0e-5],
                calibration_spacings: vec![1.0e-4, 5.0e-5],
                static_end: 0.04,
                oscillating_end: 0.095,
                calibration_end: 0.08,
                snapshot_times: vec![0.0, 0.007, 0.014, 0.015, 0.021, 0.028],
                budget: true,
            }
        }
    }
}

/// One run of the error budget, compared with the CSF case at its spacing.
struct BudgetRow {
    factor: &'static str,
    value: &'static str,
    spacing: f64,
    record: RunRecord,
}

/// One finished case.
struct Case {
    model: &'static str,
    spacing: f64,
    record: RunRecord,
}

impl Case {
    fn particles(&self) -> usize {
        self.record.summary.particles
    }
}

/// Runs cases into `out/cases/<name>` and reports progress on stderr.
struct Runner {
    cases_dir: PathBuf,
}

impl Runner {
    fn run(&self, name: &str, base: &str, overrides: &[String]) -> Result<RunRecord> {
        let scene = Scene::parse(base, overrides).with_context(|| format!("case {name}"))?;
        let started = Instant::now();
        let record = run::run(&scene, &self.cases_dir.join(name)).with_context(|| format!("case {name}"))?;
        note(format_args!(
            "  {name}: {} after {} steps, {:.1} s",
            record.summary.outcome.status,
            record.summary.steps,
            started.elapsed().as_secs_f64()
        ));
        Ok(record)
    }

    fn case(
        &self,
        name: String,
        model: &'static str,
        spacing: f64,
        base: &str,
        overrides: &[String],
    ) -> Result<Case> {
        let record = self.run(&name, base, overrides)?;
        Ok(Case { model, spacing, record })
    }
}

/// IIF strength from the Laplace pressure at two radii: p(R) = sigma_eff / R + P_v, where the
/// bulk virial P_v of the pair force does not depend on R, so sigma_eff = (p_1 - p_2) /
/// (1/R_1 - 1/R_2) with R the area-equivalent radius R + Δs/2. sigma_eff is linear in s.
struct Calibration {
    spacing: f64,
    pressures: [f64; 2],
    sigma_eff: f64,
    strength: f64,
}

fn calibrate(runner: &Runner, plan: &Plan, spacing: f64, sigma: f64) -> Result<Calibration> {
    let mut pressures = [0.0; 2];
    for (k, radius) in CALIBRATION_RADII.into_iter().enumerate() {
        let name = format!("calibrate_iif_dx{:.0}um_R{:.0}mm", spacing * 1e6, radius * 1e3);
        let record = runner.run(
            &name,
            STATIC_BASE,
            &[
                format!("geometry.radius={radius:e}"),
                format!("geometry.spacing={spacing:e}"),
                "geometry.laplace_start=false".into(),
                format!("fluid.viscosity={:e}", calibration_viscosity(spacing)),
                format!("fluid.sound_speed={CALIBRATION_SOUND_SPEED}"),
                format!("surface_tension={{model: iif, strength: {IIF_REFERENCE_STRENGTH}}}"),
                format!("run.end_time={}", plan.calibration_end),
            ],
        )?;
        anyhow::ensure!(
            record.summary.completed(),
            "calibration run {name} failed: {}",
            record.summary.outcome.reason.clone().unwrap_or_default()
        );
        pressures[k] = record.summary.settled.as_ref().map_or(f64::NAN, |s| s.interior_pressure);
    }
    let r_eq = CALIBRATION_RADII.map(|r| r + 0.5 * spacing);
    let sigma_eff = (pressures[0] - pressures[1]) / (1.0 / r_eq[0] - 1.0 / r_eq[1]);
    Ok(Calibration { spacing, pressures, sigma_eff, strength: IIF_REFERENCE_STRENGTH * sigma / sigma_eff })
}

/// Dynamic viscosity of the calibration runs at `spacing` (Pa s), for h = Δs.
fn calibration_viscosity(spacing: f64) -> f64 {
    1000.0 * CALIBRATION_NU_OVER_CH * CALIBRATION_SOUND_SPEED * spacing
}

/// Runs everything and writes the report into `out`.
pub fn report(quick: bool, out: &Path) -> Result<()> {
    let started = Instant::now();
    let plan = Plan::new(quick);
    let runner = Runner { cases_dir: out.join("cases") };
    fs::create_dir_all(&runner.cases_dir).with_context(|| format!("cannot create {}", out.display()))?;
    let sigma = Scene::parse(STATIC_BASE, &[])?.fluid.surface_tension;

    note(format_args!("IIF calibration"));
    // A calibration that fails is reported, and the others serve.
    let attempts: Vec<(f64, Result<Calibration>)> =
        plan.calibration_spacings.iter().map(|&dx| (dx, calibrate(&runner, &plan, dx, sigma))).collect();
    let failed: Vec<String> = attempts
        .iter()
        .filter_map(|(dx, r)| r.as_ref().err().map(|e| format!("Δs = {:.4} mm: {e:#}", dx * 1e3)))
        .collect();
    let calibrations: Vec<Calibration> = attempts.into_iter().filter_map(|(_, r)| r.ok()).collect();
    anyhow::ensure!(!calibrations.is_empty(), "every IIF calibration failed: {}", failed.join("; "));
    let strength_for = |dx: f64| {
        calibrations
            .iter()
            .min_by(|a, b| (a.spacing - dx).abs().total_cmp(&(b.spacing - dx).abs()))
            .expect("at least one calibration")
            .strength
    };
    let iif = |dx: f64| {
        vec![
            format!("geometry.spacing={dx:e}"),
            // IIF's interior pressure is not sigma/R_eq (see the calibration), so it starts at 0.
            "geometry.laplace_start=false".into(),
            format!("fluid.sound_speed={IIF_SOUND_SPEED}"),
            format!("surface_tension={{model: iif, strength: {:.6}}}", strength_for(dx)),
        ]
    };
    let paper_iif = runner.run(
        "static_iif_paper_strength",
        STATIC_BASE,
        &[
            "geometry.laplace_start=false".into(),
            format!("surface_tension={{model: iif, strength: {IIF_PAPER_STRENGTH}}}"),
            format!("run.end_time={}", plan.static_end),
        ],
    )?;

    note(format_args!("static droplet"));
    let mut statics = Vec::new();
    for &dx in &plan.static_spacings {
        let end = format!("run.end_time={}", plan.static_end);
        let snap = format!("output.snapshot_times=[{}]", plan.static_end);
        let n = static_count(dx);
        let csf = vec![format!("geometry.spacing={dx:e}"), end.clone(), snap.clone()];
        statics.push(runner.case(format!("static_csf_{n}"), "CSF", dx, STATIC_BASE, &csf)?);
        let mut o = iif(dx);
        o.extend([end, snap]);
        statics.push(runner.case(format!("static_iif_{n}"), "IIF", dx, STATIC_BASE, &o)?);
    }

    note(format_args!("oscillating droplet"));
    let snapshots = format!(
        "output.snapshot_times=[{}]",
        plan.snapshot_times.iter().map(|t| t.to_string()).collect::<Vec<_>>().join(", ")
    );
    let end = format!("run.end_time={}", plan.oscillating_end);
    let mut oscillating = Vec::new();
    for &dx in &plan.oscillating_spacings {
        let n = oscillating_count(dx);
        let csf = vec![format!("geometry.spacing={dx:e}"), end.clone(), snapshots.clone()];
        oscillating.push(runner.case(format!("oscillating_csf_{n}"), "CSF", dx, OSCILLATING_BASE, &csf)?);
        let mut o = iif(dx);
        o.extend([end.clone(), snapshots.clone()]);
        oscillating.push(runner.case(format!("oscillating_iif_{n}"), "IIF", dx, OSCILLATING_BASE, &o)?);
    }
    let literal = runner.case(
        "oscillating_csf_literal_1261".into(),
        "CSF literal",
        1.0e-4,
        OSCILLATING_BASE,
        &["surface_tension={model: csf, delta: literal}".into(), end.clone()],
    )?;

    let budget = if plan.budget {
        note(format_args!("error budget of the period"));
        let coarse = 1.0e-4;
        // The smoothing length twice: whether its effect shrinks with Δs tells a
        // discretisation error at fixed h/Δs from one that converges.
        let factors: [(&str, &str, f64, String); 6] = [
            (
                "start",
                "p = 0, the paper's (instead of sigma/R_eq)",
                coarse,
                "geometry.laplace_start=false".into(),
            ),
            ("sound speed", "c_s = 10 m/s", coarse, "fluid.sound_speed=10".into()),
            ("time step", "dt safety 0.125", coarse, "numerics.dt_safety=0.125".into()),
            (
                "amplitude",
                "theta = 0.525 pi (a_2 x 0.55)",
                coarse,
                format!("geometry.stretch_theta={}", 0.525 * std::f64::consts::PI),
            ),
            ("smoothing length", "h/Δs = 1.2", coarse, "numerics.h_over_dx=1.2".into()),
            ("smoothing length", "h/Δs = 1.2", 2.0e-3 / 30.0, "numerics.h_over_dx=1.2".into()),
        ];
        let mut rows = Vec::new();
        for (i, (factor, value, dx, o)) in factors.into_iter().enumerate() {
            let overrides = [format!("geometry.spacing={dx:e}"), o, end.clone()];
            let record = runner.run(&format!("budget_{i}"), OSCILLATING_BASE, &overrides)?;
            rows.push(BudgetRow { factor, value, spacing: dx, record });
        }
        rows
    } else {
        Vec::new()
    };

    note(format_args!("figures"));
    let wall = started.elapsed().as_secs_f64();
    let ctx = ReportWriter { out, sigma };
    let mut md = String::new();
    ctx.header(&mut md, quick, wall);
    ctx.summary_table(&mut md, &statics, &oscillating);
    ctx.static_section(&mut md, &statics)?;
    ctx.oscillating_section(&mut md, &oscillating, &literal)?;
    ctx.clumping_section(&mut md, &statics, &oscillating)?;
    ctx.calibration_section(&mut md, &calibrations, &failed, &paper_iif, &oscillating);
    ctx.convergence_section(&mut md, &statics, &oscillating)?;
    ctx.budget_section(&mut md, &oscillating, &literal, &budget);
    write_atomic(&out.join("report.md"), md.as_bytes())?;
    note(format_args!("report written to {} in {:.0} s", out.join("report.md").display(), wall));
    Ok(())
}

/// N of the ring packing of radius R with spacing Δs: 1 + 3 Nc (Nc - 1), Nc = R/Δs + 1.
fn ring_count(radius: f64, spacing: f64) -> usize {
    let rings = (radius / spacing).round() as usize + 1;
    1 + 3 * rings * (rings - 1)
}

fn static_count(spacing: f64) -> usize {
    ring_count(1.0e-3, spacing)
}

fn oscillating_count(spacing: f64) -> usize {
    ring_count(2.0e-3, spacing)
}

fn pct(x: f64) -> String {
    if x.is_finite() { format!("{:+.2}%", 100.0 * x) } else { "—".into() }
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "**no**" }
}

/// Where the report goes, and the fluid it compares with.
struct ReportWriter<'a> {
    out: &'a Path,
    sigma: f64,
}

impl ReportWriter<'_> {
    /// Writes a figure and returns its markdown image line.
    fn figure(&self, stem: &str, caption: &str, draw: impl FnOnce(&Path) -> Result<()>) -> Result<String> {
        draw(&self.out.join(stem))?;
        Ok(format!("![{caption}]({stem}.png)\n\n*{caption}* ([SVG]({stem}.svg))\n\n"))
    }

    fn header(&self, md: &mut String, quick: bool, wall: f64) {
        let _ = writeln!(
            md,
            "# Validation report: 2D droplet surface tension in SPH\n\n\
             Reproduces Ehigiamusoe, Maxutov & Lee (2018), doi:10.1002/fld.4663, for CSF (surface-spacing \
             delta unless named) and IIF. Written by `droplet report{}` in {:.0} s of wall time on {} threads. \
             Every case's scene, time series and summary are under `cases/`. CSF droplets start at the \
             Laplace pressure σ/R_eq (no acoustic ringing as the surface force switches on); IIF droplets \
             start at zero pressure, since their equilibrium pressure is not σ/R_eq.\n\n\
             Periods are stated against Eq. 34 with the nominal R = 2 mm and with the area-equivalent \
             R_eq = R + Δs/2 (the particles fill π R_eq²). The period is measured two ways: from the maxima of \
             r_x(t) as the paper does, and from the maxima of the surface's mode-2 Fourier amplitude a_2(t), \
             which the higher modes of the elliptic start and the jitter of the extreme particle do not shift.\n",
            if quick { " --quick" } else { "" },
            wall,
            rayon::current_num_threads()
        );
    }

    fn summary_table(&self, md: &mut String, statics: &[Case], oscillating: &[Case]) {
        let csf_static: Vec<&Case> = statics.iter().filter(|c| c.model == "CSF").collect();
        let csf_osc: Vec<&Case> = oscillating.iter().filter(|c| c.model == "CSF").collect();
        let kappa_err = csf_static
            .iter()
            .filter_map(|c| c.record.summary.settled.as_ref())
            .map(|s| (s.kappa_rc_mean - 1.0).abs())
            .fold(0.0, f64::max);
        let iif_kappa_err = statics
            .iter()
            .filter(|c| c.model == "IIF" && c.record.summary.completed())
            .filter_map(|c| c.record.summary.settled.as_ref())
            .map(|s| (s.kappa_rc_mean - 1.0).abs())
            .fold(0.0, f64::max);
        let mode2 = |c: &Case| c.record.summary.oscillation.as_ref().and_then(|o| o.mode2.clone());
        let worst = |f: fn(&crate::run::ModeTwo) -> f64| {
            csf_osc.iter().filter_map(|c| mode2(c)).map(|m| f(&m).abs()).fold(0.0, f64::max)
        };
        let finest = csf_osc.last().and_then(|c| mode2(c));
        let density =
            csf_osc.iter().map(|c| c.record.summary.max_density_error_first_period).fold(0.0, f64::max);
        let damping = csf_osc
            .iter()
            .filter_map(|c| c.record.summary.oscillation.as_ref())
            .filter_map(|o| {
                o.mode2.as_ref().and_then(|m| m.damping_rate).map(|g| g / o.theory_damping_rate - 1.0)
            })
            .map(f64::abs)
            .fold(0.0, f64::max);
        let periods = csf_osc
            .last()
            .and_then(|c| c.record.summary.oscillation.as_ref())
            .and_then(|o| o.periods_to_5_percent)
            .unwrap_or(f64::NAN);
        let iif_periods = oscillating
            .iter()
            .rfind(|c| c.model == "IIF")
            .and_then(|c| c.record.summary.oscillation.as_ref())
            .and_then(|o| o.periods_to_5_percent)
            .unwrap_or(f64::NAN);
        let ca = csf_static
            .iter()
            .filter_map(|c| c.record.summary.settled.as_ref())
            .map(|s| s.capillary_number)
            .fold(0.0, f64::max);
        let _ = writeln!(md, "## Against the paper and the targets\n");
        let _ = writeln!(md, "Worst case over the resolutions run, CSF unless stated.\n");
        let _ = writeln!(md, "| quantity | paper | ours | parity target | met | beyond-paper target | met |");
        let _ = writeln!(md, "|---|---|---|---|---|---|---|");
        let _ = writeln!(
            md,
            "| static κ R_c error | {:.1}% | {:.3}% | ≤ 0.4% | {} | ≤ 0.1% | {} |",
            100.0 * PAPER_CSF_KAPPA_ERROR,
            100.0 * kappa_err,
            yes_no(kappa_err <= PAPER_CSF_KAPPA_ERROR),
            yes_no(kappa_err <= TARGET_KAPPA_ERROR)
        );
        let _ = writeln!(
            md,
            "| static κ R_c error, IIF | ~{:.0}% | {:.2}% | — | — | — | — |",
            100.0 * PAPER_IIF_KAPPA_ERROR,
            100.0 * iif_kappa_err
        );
        let fin_req = finest.as_ref().map_or(f64::NAN, |m| m.period_error_vs_req);
        let fin_r = finest.as_ref().map_or(f64::NAN, |m| m.period_error_vs_r);
        let worst_req = worst(|m| m.period_error_vs_req);
        let worst_r = worst(|m| m.period_error_vs_r);
        let _ = writeln!(
            md,
            "| period error (mode 2), vs T(R_eq) | ~{:.1}% | worst {:.2}%, finest {} | ≤ 0.5% | {} | ≤ 0.2% at finest | {} |",
            100.0 * PAPER_PERIOD_ERROR,
            100.0 * worst_req,
            pct(fin_req),
            yes_no(worst_req <= PAPER_PERIOD_ERROR),
            yes_no(fin_req.abs() <= TARGET_PERIOD_ERROR_FINEST)
        );
        let _ = writeln!(
            md,
            "| period error (mode 2), vs T(R) | ~{:.1}% | worst {:.2}%, finest {} | ≤ 0.5% | {} | ≤ 0.2% at finest | {} |",
            100.0 * PAPER_PERIOD_ERROR,
            100.0 * worst_r,
            pct(fin_r),
            yes_no(worst_r <= PAPER_PERIOD_ERROR),
            yes_no(fin_r.abs() <= TARGET_PERIOD_ERROR_FINEST)
        );
        let _ = writeln!(
            md,
            "| max density deviation, first period | {:.1}% | {:.2}% | ≤ 0.6% | {} | — | — |",
            100.0 * PAPER_DENSITY_ERROR,
            100.0 * density,
            yes_no(density <= PAPER_DENSITY_ERROR)
        );
        let _ = writeln!(
            md,
            "| damping rate vs 4ν/R² | not compared | worst {:.0}% off | — | — | within 10% | {} |",
            100.0 * damping,
            yes_no(damping <= TARGET_DAMPING_ERROR)
        );
        let _ = writeln!(
            md,
            "| oscillations until damped to 5% | ~60 (CSF), 4 (IIF) | {periods:.0} (CSF, finest), {iif_periods:.0} (IIF) | — | — | — | — |"
        );
        let _ = writeln!(
            md,
            "| spurious capillary number μ v_max / σ, static | — | {ca:.1e} | — | — | < 1e-4 | {} |\n",
            yes_no(ca < TARGET_CAPILLARY_NUMBER)
        );
    }

    fn static_section(&self, md: &mut String, statics: &[Case]) -> Result<()> {
        let _ = writeln!(md, "## Static droplet (paper section 4.1)\n");
        let _ = writeln!(
            md,
            "R = 1 mm, μ = 0.01 Pa s, c_s = 5 m/s (IIF: {IIF_SOUND_SPEED} m/s, calibrated strength), averaged over the \
             second half of the run. R_c is the circle through the surface particle centres; the Laplace jump is \
             compared with σ/R_c and σ/R_eq.\n"
        );
        let _ = writeln!(
            md,
            "| model | N | κ R_c mean | spread (std) | R_c (mm) | interior p (Pa) | vs σ/R_c | vs σ/R_eq | max speed (m/s) | Ca | outcome |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|");
        for c in statics {
            if let Some(s) = c.record.summary.settled.as_ref().filter(|_| c.record.summary.completed()) {
                let r_eq = 1.0e-3 + 0.5 * c.spacing;
                let _ = writeln!(
                    md,
                    "| {} | {} | {:.4} | {:.2}% | {:.4} | {:.2} | {} | {} | {:.2e} | {:.1e} | {} |",
                    c.model,
                    c.particles(),
                    s.kappa_rc_mean,
                    100.0 * s.kappa_rc_spread,
                    1e3 * s.surface_radius,
                    s.interior_pressure,
                    pct(s.pressure_error),
                    pct(s.interior_pressure / (self.sigma / r_eq) - 1.0),
                    s.max_speed,
                    s.capillary_number,
                    outcome(c)
                );
            } else {
                let _ = writeln!(md, "| {} | {} | | | | | | | | | {} |", c.model, c.particles(), outcome(c));
            }
        }
        md.push('\n');
        let panels: Vec<Particles> = statics
            .iter()
            .filter_map(|c| {
                let snap = c.record.snapshots.last()?;
                let radius = c.record.summary.scene.geometry.radius;
                Some(Particles {
                    title: format!("{} N = {}", c.model, c.particles()),
                    points: snap.particles.iter().map(|p| (p.x.x, p.x.y, p.curvature * radius)).collect(),
                })
            })
            .collect();
        let columns = panels.len().div_ceil(2).max(1);
        let fig = self.figure(
            "fig2_static_curvature",
            "Figure 2: settled static droplets, surface particles coloured by κR (interior particles carry no curvature: 0)",
            |stem| {
                ParticleMaps {
                    title: "Static droplet: curvature kappa R",
                    panels: &panels,
                    columns,
                    range: (0.0, 2.0),
                    value_label: "kappa R",
                    marker_px: 4,
                }
                .write(stem)
            },
        )?;
        md.push_str(&fig);
        Ok(())
    }

    fn oscillating_section(&self, md: &mut String, oscillating: &[Case], literal: &Case) -> Result<()> {
        let _ = writeln!(md, "## Oscillating droplet (paper section 4.2)\n");
        let _ = writeln!(
            md,
            "R = 2 mm water (μ = 1e-3 Pa s, c_s = 5 m/s; IIF: {IIF_SOUND_SPEED} m/s), released from the Eq. 33 ellipse, \
             θ = 0.55π. γ is fitted to the maxima of a_2(t); theory 4ν/R² = 1.0 1/s.\n"
        );
        let _ = writeln!(
            md,
            "| model | N | T from r_x (s) | vs T(R) | vs T(R_eq) | T from a_2 (s) | vs T(R) | vs T(R_eq) | 2 × first trough of a_2 (s) | vs T(R_eq) | γ (1/s) | periods to 5% | max δρ/ρ0, 1st period | outcome |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for c in oscillating.iter().chain(std::iter::once(literal)) {
            let s = &c.record.summary;
            let (t, er, ereq) = s.oscillation.as_ref().map_or((f64::NAN, f64::NAN, f64::NAN), |o| {
                (o.period, o.period_error_vs_r, o.period_error_vs_req)
            });
            let m = s.oscillation.as_ref().and_then(|o| o.mode2.clone());
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2}% | {} |",
                c.model,
                c.particles(),
                num(t, 5),
                pct(er),
                pct(ereq),
                num(m.as_ref().map_or(f64::NAN, |m| m.period), 5),
                pct(m.as_ref().map_or(f64::NAN, |m| m.period_error_vs_r)),
                pct(m.as_ref().map_or(f64::NAN, |m| m.period_error_vs_req)),
                num(s.mode2_trough_period.as_ref().map_or(f64::NAN, |t| t.period), 5),
                pct(s.mode2_trough_period.as_ref().map_or(f64::NAN, |t| t.period_error_vs_req)),
                num(m.as_ref().and_then(|m| m.damping_rate).unwrap_or(f64::NAN), 2),
                num(s.oscillation.as_ref().and_then(|o| o.periods_to_5_percent).unwrap_or(f64::NAN), 0),
                100.0 * s.max_density_error_first_period,
                outcome(c)
            );
        }
        md.push('\n');
        let series = |f: fn(&Sample) -> f64, scale: f64| -> Vec<Series> {
            oscillating
                .iter()
                .map(|c| Series {
                    label: format!("{} N={}", c.model, c.particles()),
                    points: c.record.samples.iter().map(|s| (s.time, scale * f(s))).collect(),
                    style: SeriesStyle::Line,
                })
                .collect()
        };
        let rx = series(|s| s.r_x, 1e3);
        md.push_str(&self.figure("fig3_rx", "Figure 3: equatorial radius r_x(t)", |stem| {
            LineChart {
                title: "Equatorial radius r_x",
                x_label: "t (s)",
                y_label: "r_x (mm)",
                series: &rx,
                log_x: false,
                log_y: false,
            }
            .write(stem)
        })?);

        // Figure 6: decay of the mode-2 maxima on a log scale, ln(A_k / A_0), against the
        // viscous rate; slopes are the decay rates.
        let mut decay = Vec::new();
        let mut theory_rate = f64::NAN;
        for c in oscillating.iter().filter(|c| c.model == "CSF") {
            let Some(o) = c.record.summary.oscillation.as_ref() else { continue };
            let Some(m) = o.mode2.as_ref() else { continue };
            let a0 = m.peaks[0].value;
            theory_rate = o.theory_damping_rate;
            decay.push(Series {
                label: format!("a_2 maxima N={}", c.particles()),
                points: m.peaks.iter().map(|p| (p.time, (p.value / a0).ln())).collect(),
                style: SeriesStyle::LineAndMarkers,
            });
        }
        let end = oscillating.first().map_or(0.1, |c| c.record.summary.simulated_time);
        decay.push(Series {
            label: "viscous theory -4 nu t / R^2".into(),
            points: vec![(0.0, 0.0), (end, -theory_rate * end)],
            style: SeriesStyle::Dashed,
        });
        md.push_str(&self.figure(
            "fig6_decay",
            "Figure 6: decay of the mode-2 amplitude maxima (CSF), ln(A_k/A_0), against viscous theory",
            |stem| {
                LineChart {
                    title: "Mode-2 amplitude decay",
                    x_label: "t (s)",
                    y_label: "ln(A_k / A_0)",
                    series: &decay,
                    log_x: false,
                    log_y: false,
                }
                .write(stem)
            },
        )?);

        // Figures 4 and 5: snapshots at a quarter period apart, coarsest and finest N.
        let quarter_times = [0.0, 0.007, 0.014, 0.021, 0.028];
        for (fig, pick) in [
            ("fig4", oscillating.first().map(|c| c.spacing)),
            ("fig5", oscillating.last().map(|c| c.spacing)),
        ] {
            let Some(dx) = pick else { continue };
            if fig == "fig5" && oscillating.len() <= 2 {
                continue;
            }
            let mut panels = Vec::new();
            for c in oscillating.iter().filter(|c| c.spacing == dx) {
                for snap in c
                    .record
                    .snapshots
                    .iter()
                    .filter(|s| quarter_times.iter().any(|t| (s.time - t).abs() < 1e-4))
                {
                    panels.push(Particles {
                        title: format!("{} N={} t={:.3} s", c.model, c.particles(), snap.time),
                        points: snap.particles.iter().map(|p| (p.x.x, p.x.y, 1e3 * p.v.length())).collect(),
                    });
                }
            }
            let columns = quarter_times.len();
            let caption = format!(
                "Figure {}: particles at quarter periods, N = {}, CSF (top) and IIF (bottom), coloured by speed",
                &fig[3..],
                oscillating.iter().find(|c| c.spacing == dx).map_or(0, |c| c.particles())
            );
            md.push_str(&self.figure(&format!("{fig}_snapshots"), &caption, |stem| {
                ParticleMaps {
                    title: "Oscillating droplet: speed",
                    panels: &panels,
                    columns,
                    range: (0.0, 40.0),
                    value_label: "|v| (mm/s)",
                    marker_px: 3,
                }
                .write(stem)
            })?);
        }

        // Figure 7: density deviation over the first period and its field at 0.015 s.
        let first_period: Vec<Series> = oscillating
            .iter()
            .map(|c| Series {
                label: format!("{} N={}", c.model, c.particles()),
                points: c
                    .record
                    .samples
                    .iter()
                    .filter(|s| s.time <= 0.028)
                    .map(|s| (s.time, 100.0 * s.max_density_error))
                    .collect(),
                style: SeriesStyle::Line,
            })
            .collect();
        md.push_str(&self.figure(
            "fig7_density_history",
            "Figure 7a: max |ρ/ρ0 − 1| over the first period",
            |stem| {
                LineChart {
                    title: "Largest density deviation",
                    x_label: "t (s)",
                    y_label: "max |rho/rho0 - 1| (%)",
                    series: &first_period,
                    log_x: false,
                    log_y: false,
                }
                .write(stem)
            },
        )?);
        let panels: Vec<Particles> = oscillating
            .iter()
            .filter_map(|c| {
                let snap = c.record.snapshots.iter().find(|s| (s.time - 0.015).abs() < 1e-4)?;
                Some(density_panel(c, snap))
            })
            .collect();
        let columns = panels.len().div_ceil(2).max(1);
        md.push_str(&self.figure(
            "fig7_density_field",
            "Figure 7b: density deviation ρ/ρ0 − 1 at t = 0.015 s (the paper's worst time)",
            |stem| {
                ParticleMaps {
                    title: "Density deviation at t = 0.015 s",
                    panels: &panels,
                    columns,
                    range: (-0.01, 0.01),
                    value_label: "rho/rho0 - 1",
                    marker_px: 3,
                }
                .write(stem)
            },
        )?);
        Ok(())
    }

    fn clumping_section(&self, md: &mut String, statics: &[Case], oscillating: &[Case]) -> Result<()> {
        let _ = writeln!(md, "## Clumping\n");
        let _ = writeln!(
            md,
            "Fraction of particles whose nearest neighbour is closer than Δs/2, averaged over the samples \
             (static: second half; oscillating: whole run).\n"
        );
        let _ = writeln!(md, "| case | model | N | close-pair fraction |");
        let _ = writeln!(md, "|---|---|---|---|");
        let mut series: Vec<Series> = Vec::new();
        for (label, cases) in [("static", statics), ("oscillating", oscillating)] {
            for model in ["CSF", "IIF"] {
                let mut points = Vec::new();
                for c in cases.iter().filter(|c| c.model == model) {
                    let s = &c.record.samples;
                    let window: Vec<&Sample> = if label == "static" {
                        let end = s.last().map_or(0.0, |x| x.time);
                        s.iter().filter(|x| x.time >= 0.5 * end).collect()
                    } else {
                        s.iter().collect()
                    };
                    let f = window.iter().map(|x| x.close_pair_fraction).sum::<f64>()
                        / window.len().max(1) as f64;
                    let _ = writeln!(md, "| {label} | {model} | {} | {:.4} |", c.particles(), f);
                    points.push((c.particles() as f64, f.max(1e-5)));
                }
                series.push(Series {
                    label: format!("{label} {model}"),
                    points,
                    style: SeriesStyle::LineAndMarkers,
                });
            }
        }
        md.push('\n');
        md.push_str(&self.figure(
            "fig8_clumping",
            "Figure 8: clumping against resolution (floored at 1e-5 for the log axis)",
            |stem| {
                LineChart {
                    title: "Particles with a neighbour closer than ds/2",
                    x_label: "N",
                    y_label: "fraction",
                    series: &series,
                    log_x: true,
                    log_y: true,
                }
                .write(stem)
            },
        )?);
        Ok(())
    }

    fn calibration_section(
        &self,
        md: &mut String,
        calibrations: &[Calibration],
        failed: &[String],
        paper: &RunRecord,
        oscillating: &[Case],
    ) {
        let _ = writeln!(md, "## IIF calibration\n");
        let _ = writeln!(
            md,
            "Eq. 35's strength s_ij has no unit or rule in the paper. A static droplet's interior pressure under IIF is \
             p(R) = σ_eff/R + P_v, where P_v, the bulk virial of the pair force, does not depend on R and dominates: a \
             single radius cannot measure σ. Two radii at the same spacing (R = 1 and 2 mm, R_eq = R + Δs/2, \
             s = {IIF_REFERENCE_STRENGTH} N/m, c_s = {CALIBRATION_SOUND_SPEED} m/s, ν = {CALIBRATION_NU_OVER_CH} c_s h to damp the \
             breathing mode) give σ_eff = (p_1 − p_2)/(1/R_1 − 1/R_2); \
             σ_eff is linear in s, so s_water = s σ/σ_eff.\n"
        );
        let _ = writeln!(
            md,
            "| Δs (mm) | p(1 mm) (Pa) | p(2 mm) (Pa) | σ_eff at s = {IIF_REFERENCE_STRENGTH} (N/m) | s for σ = {} N/m |",
            self.sigma
        );
        let _ = writeln!(md, "|---|---|---|---|---|");
        for c in calibrations {
            let _ = writeln!(
                md,
                "| {:.4} | {:.2} | {:.2} | {:.5} | {:.5} |",
                1e3 * c.spacing,
                c.pressures[0],
                c.pressures[1],
                c.sigma_eff,
                c.strength
            );
        }
        for f in failed {
            let _ = writeln!(md, "\nCalibration failed at {f}; the nearest calibrated spacing serves there.");
        }
        let check: Vec<String> = oscillating
            .iter()
            .filter(|c| c.model == "IIF")
            .map(|c| {
                let t = c.record.summary.mode2_trough_period.as_ref();
                format!(
                    "N = {}: 2 × first trough of a_2 = {} s, {} vs T(R_eq) ({})",
                    c.particles(),
                    num(t.map_or(f64::NAN, |t| t.period), 5),
                    pct(t.map_or(f64::NAN, |t| t.period_error_vs_req)),
                    outcome(c)
                )
            })
            .collect();
        let _ = writeln!(
            md,
            "\nCheck by the period of the oscillating IIF droplet at the calibrated strength: {}.\n",
            check.join("; ")
        );
        let o = &paper.summary.outcome;
        let _ = writeln!(
            md,
            "The paper's s_ij = {IIF_PAPER_STRENGTH}, as given (N/m, static droplet N = 331, c_s = 5 m/s): {} at t = {:.4} s{}.\n",
            o.status,
            o.time,
            o.reason.as_ref().map_or(String::new(), |r| format!(" ({r})"))
        );
    }

    fn convergence_section(&self, md: &mut String, statics: &[Case], oscillating: &[Case]) -> Result<()> {
        let _ = writeln!(md, "## Convergence (CSF)\n");
        let mut rows: Vec<(&str, Vec<(f64, f64)>)> = Vec::new();
        let static_csf: Vec<&Case> = statics.iter().filter(|c| c.model == "CSF").collect();
        let osc_csf: Vec<&Case> = oscillating.iter().filter(|c| c.model == "CSF").collect();
        let settled = |c: &&Case| c.record.summary.settled.clone().map(|s| (c.spacing / 1.0e-3, s));
        rows.push((
            "static κR_c error",
            static_csf.iter().filter_map(settled).map(|(x, s)| (x, (s.kappa_rc_mean - 1.0).abs())).collect(),
        ));
        rows.push((
            "static p error vs σ/R_eq",
            static_csf
                .iter()
                .filter_map(|c| {
                    let s = c.record.summary.settled.as_ref()?;
                    Some((
                        c.spacing / 1.0e-3,
                        (s.interior_pressure / (self.sigma / (1.0e-3 + 0.5 * c.spacing)) - 1.0).abs(),
                    ))
                })
                .collect(),
        ));
        let mode2 = |c: &&Case| {
            c.record
                .summary
                .oscillation
                .as_ref()
                .and_then(|o| o.mode2.clone())
                .map(|m| (c.spacing / 2.0e-3, m))
        };
        rows.push((
            "period (a_2) error vs T(R)",
            osc_csf.iter().filter_map(mode2).map(|(x, m)| (x, m.period_error_vs_r.abs())).collect(),
        ));
        rows.push((
            "period (a_2) error vs T(R_eq)",
            osc_csf.iter().filter_map(mode2).map(|(x, m)| (x, m.period_error_vs_req.abs())).collect(),
        ));
        let _ = writeln!(
            md,
            "Absolute errors against Δs/R; the observed order between successive resolutions is log(e_1/e_2)/log(Δs_1/Δs_2).\n"
        );
        let _ = writeln!(md, "| quantity | Δs/R: error | observed orders |");
        let _ = writeln!(md, "|---|---|---|");
        for (name, pts) in &rows {
            let values: Vec<String> = pts.iter().map(|(x, e)| format!("{x:.4}: {:.3}%", 100.0 * e)).collect();
            let orders: Vec<String> = pts
                .windows(2)
                .map(|w| format!("{:.2}", (w[0].1 / w[1].1).ln() / (w[0].0 / w[1].0).ln()))
                .collect();
            let _ = writeln!(md, "| {name} | {} | {} |", values.join(", "), orders.join(", "));
        }
        md.push('\n');
        let series: Vec<Series> = rows
            .iter()
            .map(|(name, pts)| Series {
                label: name.to_string(),
                points: pts.iter().map(|&(x, e)| (x, e.max(1e-6))).collect(),
                style: SeriesStyle::LineAndMarkers,
            })
            .collect();
        md.push_str(&self.figure("fig9_convergence", "Figure 9: CSF errors against resolution", |stem| {
            LineChart {
                title: "Convergence",
                x_label: "ds / R",
                y_label: "relative error",
                series: &series,
                log_x: true,
                log_y: true,
            }
            .write(stem)
        })?);
        Ok(())
    }

    fn budget_section(&self, md: &mut String, oscillating: &[Case], literal: &Case, budget: &[BudgetRow]) {
        let Some(base) = oscillating.iter().find(|c| c.model == "CSF") else { return };
        let _ = writeln!(md, "## Error budget of the period (CSF, one factor at a time)\n");
        let _ = writeln!(md, "Each change is against the CSF case at the same N.\n");
        let period = |r: &RunRecord| {
            let o = r.summary.oscillation.as_ref();
            (
                o.map_or(f64::NAN, |o| o.period),
                o.and_then(|o| o.mode2.as_ref()).map_or(f64::NAN, |m| m.period),
            )
        };
        let _ = writeln!(
            md,
            "| factor | change | N | T from a_2 (s) | change of T | T from r_x (s) | change of T | outcome |"
        );
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
        let literal_row = ("surface delta", "literal 1/Δs", literal.spacing, &literal.record);
        for (factor, value, dx, r) in budget
            .iter()
            .map(|b| (b.factor, b.value, b.spacing, &b.record))
            .chain(std::iter::once(literal_row))
        {
            let Some(base) = oscillating.iter().find(|c| c.model == "CSF" && c.spacing == dx) else {
                continue;
            };
            let (b_rx, b_a2) = period(&base.record);
            let (rx, a2) = period(r);
            let o = &r.summary.outcome;
            let _ = writeln!(
                md,
                "| {factor} | {value} | {} | {} | {} | {} | {} | {}{} |",
                base.particles(),
                num(a2, 5),
                pct(a2 / b_a2 - 1.0),
                num(rx, 5),
                pct(rx / b_rx - 1.0),
                o.status,
                o.reason.as_ref().map_or(String::new(), |r| format!(": {r} at t = {:.4} s", o.time))
            );
        }
        let r_def = base
            .record
            .summary
            .oscillation
            .as_ref()
            .map_or(f64::NAN, |o| o.theory_period_req / o.theory_period_r - 1.0);
        let _ = writeln!(
            md,
            "| radius definition | R_eq = R + Δs/2 instead of R in Eq. 34 | {} | — | theory {} | — | — | — |",
            base.particles(),
            pct(r_def)
        );
        let _ = writeln!(md, "| resolution | see the convergence table | | | | | | |\n");
    }
}

fn density_panel(c: &Case, snap: &Snapshot) -> Particles {
    let rho0 = c.record.summary.scene.fluid.density;
    Particles {
        title: format!("{} N={} t={:.3} s", c.model, c.particles(), snap.time),
        points: snap.particles.iter().map(|p| (p.x.x, p.x.y, p.density / rho0 - 1.0)).collect(),
    }
}

fn outcome(c: &Case) -> String {
    let o = &c.record.summary.outcome;
    match &o.class {
        None => o.status.to_string(),
        Some(class) => format!("{} ({class}) at t = {:.4} s", o.status, o.time),
    }
}

fn num(x: f64, digits: usize) -> String {
    if x.is_finite() { format!("{x:.digits$}") } else { "—".into() }
}
