//! `droplet report`: runs the paper's cases for both models and the liquids matrix, and
//! writes `report.md`, with figures beside it (PNG and SVG), setting every number next to the
//! paper's and theory's.
//!
//! Computing comes before rendering: [`plan`] says what runs ([`liquids`] the Liquids
//! section's cases), the cases run through the one job runner ([`crate::jobs`]), [`results`]
//! and [`liquids`] turn their records into typed numbers and claims, and only then
//! [`figures`] and [`markdown`] write them out.

mod figures;
pub mod liquids;
mod markdown;
pub mod plan;
pub mod results;

pub use results::{Calibration, CaseResult, ClaimRow, Claims, Results};

use crate::jobs::Runner;
use crate::output::{note, write_atomic};
use crate::run::{self, RunRecord};
use anyhow::{Context, Result, ensure};
use liquids::LiquidsResults;
use plan::{Case, Plan, Role};
use std::fs;
use std::path::Path;
use std::time::Instant;

/// What a report run found, and how it ran.
pub struct Report {
    pub quick: bool,
    /// Jobs at once and threads each, of the larger batch.
    pub runner: Runner,
    /// s
    pub wall_seconds: f64,
    pub results: Results,
}

/// Jobs the report runs at once by default: one per core. The cases start longest first
/// (see [`run_cases`]), and most of them are too small to gain from a second thread: on 2
/// idle cores the report before its Liquids section took 405 s with 2 jobs; `--quick`
/// 14.5-15.0 s with 1 job or 2.
pub fn default_jobs() -> usize {
    crate::jobs::cores()
}

/// A case that ran: its typed result, and its record for the figures.
pub struct CaseRun {
    pub result: CaseResult,
    pub record: RunRecord,
}

/// Runs `cases` `jobs` at a time into `cases_dir/<name>`, the longest first (so that no long
/// case starts last while the other workers idle), noting each on stderr as it finishes; the
/// runs come back in the cases' order.
pub fn run_cases(cases: &[Case], jobs: usize, cases_dir: &Path) -> Result<(Runner, Vec<CaseRun>)> {
    let runner = Runner::new(jobs, cases.len());
    let planned: f64 = cases.iter().map(cost).sum();
    note(format_args!(
        "  {} cases, {planned:.2e} particle-steps at their stability limits at rest",
        cases.len()
    ));
    let mut order: Vec<usize> = (0..cases.len()).collect();
    order.sort_by(|&a, &b| cost(&cases[b]).total_cmp(&cost(&cases[a])));
    let runs: Vec<(usize, CaseRun)> = runner.map(&order, |&k| {
        let case = &cases[k];
        let started = Instant::now();
        let record = run::run(&case.scene, &cases_dir.join(&case.name))
            .with_context(|| format!("case {}", case.name))?;
        note(format_args!(
            "  {}: {} after {} steps, {:.1} s",
            case.name,
            record.summary.ending.outcome.status(),
            record.summary.steps,
            started.elapsed().as_secs_f64()
        ));
        Ok((k, CaseRun { result: CaseResult::new(case, &record), record }))
    })?;
    let mut runs = runs;
    runs.sort_by_key(|(k, _)| *k);
    Ok((runner, runs.into_iter().map(|(_, run)| run).collect()))
}

/// A case's cost estimate: particles times steps at its stability limit at rest.
fn cost(case: &Case) -> f64 {
    let scene = &case.scene;
    let steps = match (scene.run.steps, scene.run.end_time) {
        (Some(steps), _) => steps as f64,
        (None, Some(end)) => end / scene.stability_limit(),
        (None, None) => 0.0,
    };
    scene.geometry.particles() as f64 * steps
}

/// Runs everything `jobs` cases at a time and writes the report into `out`.
pub fn report(quick: bool, jobs: usize, out: &Path) -> Result<Report> {
    let started = Instant::now();
    let plan = Plan::new(quick);
    let cases_dir = out.join("cases");
    fs::create_dir_all(&cases_dir).with_context(|| format!("cannot create {}", out.display()))?;
    let sigma = Plan::static_scene()?.fluid.surface_tension;

    note(format_args!("calibration and the cases that need none"));
    let (runner, first) = run_cases(&plan.independent_cases()?, jobs, &cases_dir)?;
    // A calibration that fails is reported, and the others serve.
    let calibration_runs: Vec<&CaseResult> =
        first.iter().map(|r| &r.result).filter(|r| r.role == Role::Calibration).collect();
    let (mut calibrations, mut failed_calibrations) = (Vec::new(), Vec::new());
    for pair in calibration_runs.chunks(2) {
        let [a, b] = pair else { unreachable!("two radii per calibration spacing") };
        match Calibration::new([a, b], sigma) {
            Ok(c) => calibrations.push(c),
            Err(e) => failed_calibrations.push(format!("Δs = {:.4} mm: {e:#}", a.spacing() * 1e3)),
        }
    }
    ensure!(!calibrations.is_empty(), "every IIF calibration failed: {}", failed_calibrations.join("; "));
    let strength_for = |dx: f64| {
        calibrations
            .iter()
            .min_by(|a, b| (a.spacing - dx).abs().total_cmp(&(b.spacing - dx).abs()))
            .expect("at least one calibration")
            .strength
    };
    // The liquids fill the cores while the long IIF oscillation runs.
    note(format_args!("IIF at the calibrated strengths, and the liquids"));
    let mut cases = plan.iif_cases(strength_for)?;
    cases.extend(plan.liquids.cases()?);
    let (_, second) = run_cases(&cases, jobs, &cases_dir)?;

    fn take(runs: &[CaseRun], role: Role) -> Vec<&CaseRun> {
        runs.iter().filter(|r| r.result.role == role).collect()
    }
    // By spacing, CSF then IIF, as the tables list them.
    let interleave = |role: Role| -> Vec<&CaseRun> {
        let (csf, iif) = (take(&first, role.clone()), take(&second, role));
        csf.into_iter().zip(iif).flat_map(|(a, b)| [a, b]).collect()
    };
    let statics = interleave(Role::Static);
    let oscillating = interleave(Role::Oscillating);
    let one = |role: Role| take(&first, role).into_iter().next().context("a case of the plan did not run");
    let (paper_iif, literal) = (one(Role::PaperIif)?, one(Role::Literal)?);
    let budget: Vec<CaseResult> = first
        .iter()
        .filter(|r| matches!(r.result.role, Role::Budget { .. }))
        .map(|r| r.result.clone())
        .collect();
    let results_of =
        |runs: &[&CaseRun]| -> Vec<CaseResult> { runs.iter().map(|r| r.result.clone()).collect() };
    let claims = Claims::new(&results_of(&statics), &results_of(&oscillating));
    let liquids = LiquidsResults::new(&plan.liquids, &second.iter().map(|r| &r.result).collect::<Vec<_>>());
    let results = Results {
        calibrations,
        failed_calibrations,
        paper_iif: paper_iif.result.clone(),
        statics: results_of(&statics),
        oscillating: results_of(&oscillating),
        literal: literal.result.clone(),
        budget,
        claims,
        liquids,
    };

    note(format_args!("figures"));
    let wall_seconds = started.elapsed().as_secs_f64();
    let report = Report { quick, runner, wall_seconds, results };
    let figures = figures::draw(out, &report.results, &statics, &oscillating)?;
    let md = markdown::render(&report, &figures);
    write_atomic(&out.join("report.md"), md.as_bytes())?;
    note(format_args!("report written to {} in {:.0} s", out.join("report.md").display(), wall_seconds));
    Ok(report)
}
