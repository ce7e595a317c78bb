//! `droplet report`: runs the paper's cases for both models, the liquids matrix, the scenes of
//! bodies and of walls, and writes `report.md`, with figures beside it (PNG and SVG), setting
//! every number next to the paper's and theory's.
//!
//! Computing comes before rendering: [`plan`] says what runs ([`liquids`], [`bodies`] and
//! [`walls`] their sections' cases), the cases run through the one job runner ([`crate::jobs`]), [`results`]
//! and [`liquids`] turn their records into typed numbers and claims, and only then
//! [`figures`] and [`markdown`] write them out.

pub mod bodies;
mod cache;
pub mod case;
mod figures;
pub mod liquids;
mod markdown;
pub mod plan;
pub mod results;
pub mod walls;

pub use case::CaseResult;
pub use results::{Calibration, ClaimRow, Claims, Results};

use crate::jobs::Runner;
use crate::output::{note, write_atomic};
use crate::run::{self, RunRecord};
use anyhow::{Context, Result, ensure};
use bodies::BodiesResults;
use case::{Case, Depth, Role};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use liquids::LiquidsResults;
use plan::Plan;
use std::fs;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use walls::WallsResults;

/// What a report run found, and how it ran.
pub struct Report {
    pub depth: Depth,
    /// Jobs at once and threads each, of the larger batch.
    pub runner: Runner,
    /// s
    pub wall_seconds: f64,
    /// Cases taken from an earlier run's cache, of all the cases.
    pub cached: usize,
    pub cases: usize,
    pub results: Results,
}

/// Jobs the report runs at once by default: one per core. The cases start longest first
/// (see [`run_cases`]), and most of them are too small to gain from a second thread.
pub fn default_jobs() -> usize {
    crate::jobs::cores()
}

/// A case that ran, or came from the cache: its typed result, and its record for the figures.
pub struct CaseRun {
    pub result: CaseResult,
    pub record: RunRecord,
    pub cached: bool,
}

/// The report's progress on stderr: one bar over every case, weighted by their estimated cost,
/// with the elapsed time and an estimate of the rest, and a bar for each running case below it.
pub struct Progress {
    multi: MultiProgress,
    total: ProgressBar,
}

impl Progress {
    /// A bar over `cost` particle-steps (millions, as the bar counts them).
    pub fn new(cost: f64) -> Self {
        let multi = MultiProgress::new();
        let total = multi.add(ProgressBar::new(units(cost))).with_style(
            ProgressStyle::with_template(
                "{bar:40} {percent:>3}% of the report [{elapsed_precise} < {eta_precise}] {msg}",
            )
            .expect("valid template"),
        );
        Self { multi, total }
    }

    fn say(&self, line: String) {
        crate::output::note_above(&self.multi, &line);
    }

    pub fn finish(&self) {
        self.total.finish_and_clear();
    }
}

/// Millions of particle-steps, the bar's unit.
fn units(cost: f64) -> u64 {
    (cost / 1e6).ceil() as u64
}

/// Runs `cases` `jobs` at a time into `cases_dir/<name>`, the longest first (so that no long
/// case starts last while the other workers idle), noting each on stderr as it finishes; the
/// runs come back in the cases' order. A case whose directory holds the record of a run of
/// the same scene by a build of the same physics is read back instead of run, unless `rerun`.
pub fn run_cases(
    cases: &[Case],
    jobs: usize,
    cases_dir: &Path,
    rerun: bool,
    progress: &Progress,
) -> Result<(Runner, Vec<CaseRun>)> {
    let runner = Runner::new(jobs, cases.len());
    let planned: f64 = cases.iter().map(cost).sum();
    progress.say(format!(
        "  {} cases, {planned:.2e} particle-steps at their stability limits at rest",
        cases.len()
    ));
    let mut order: Vec<usize> = (0..cases.len()).collect();
    order.sort_by(|&a, &b| cost(&cases[b]).total_cmp(&cost(&cases[a])));
    let runs: Vec<(usize, CaseRun)> = runner.map(&order, |&k| {
        let case = &cases[k];
        let dir = cases_dir.join(&case.name);
        let key = cache::key(&case.scene)?;
        let started = Instant::now();
        let (record, cached) = match (!rerun).then(|| cache::read(&dir, &key)).flatten() {
            Some(record) => (record, true),
            None => {
                // A run stopped half way must not leave an earlier run's key beside its files.
                cache::forget(&dir)?;
                let bar = progress.multi.add(ProgressBar::new(1000));
                let record = run::run_until(&case.scene, &dir, &AtomicBool::new(false), bar.clone())
                    .with_context(|| format!("case {}", case.name));
                progress.multi.remove(&bar);
                let record = record?;
                cache::write(&dir, &key, &record)?;
                (record, false)
            }
        };
        progress.total.inc(units(cost(case)));
        progress.say(format!(
            "  {}: {} after {} steps, {}",
            case.name,
            record.summary.ending.outcome.status(),
            record.summary.steps,
            if cached {
                "from the cache".to_string()
            } else {
                format!("{:.1} s", started.elapsed().as_secs_f64())
            }
        ));
        Ok((k, CaseRun { result: CaseResult::new(case, &record), record, cached }))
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

/// Runs everything `jobs` cases at a time and writes the report into `out`, reusing the cases
/// an earlier report left in `out/cases` unless `rerun`.
pub fn report(depth: Depth, jobs: usize, out: &Path, rerun: bool) -> Result<Report> {
    let started = Instant::now();
    let plan = Plan::new(depth);
    let cases_dir = out.join("cases");
    fs::create_dir_all(&cases_dir).with_context(|| format!("cannot create {}", out.display()))?;
    let sigma = Plan::static_scene()?.fluid.surface_tension;
    let mut independent = plan.independent_cases()?;
    independent.extend(plan.bodies.csf_cases()?);
    independent.extend(plan.walls.cases()?);
    // The IIF cases cost the same at any strength: the bar knows them before the calibration.
    let mut dependent = plan.iif_cases(|_| plan::IIF_REFERENCE_STRENGTH)?;
    dependent.extend(plan.liquids.cases()?);
    dependent.extend(plan.bodies.iif_cases(|_| plan::IIF_REFERENCE_STRENGTH)?);
    let progress = Progress::new(independent.iter().chain(&dependent).map(cost).sum());

    progress.say("calibration and the cases that need none".into());
    let (runner, first) = run_cases(&independent, jobs, &cases_dir, rerun, &progress)?;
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
    progress.say("IIF at the calibrated strengths, and the liquids".into());
    let mut cases = plan.iif_cases(strength_for)?;
    cases.extend(plan.liquids.cases()?);
    cases.extend(plan.bodies.iif_cases(strength_for)?);
    let (_, second) = run_cases(&cases, jobs, &cases_dir, rerun, &progress)?;
    progress.finish();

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
    let bodies = BodiesResults::new(&first.iter().chain(&second).collect::<Vec<_>>());
    let walls = WallsResults::new(&first.iter().collect::<Vec<_>>());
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
        bodies,
        walls,
    };

    note(format_args!("figures"));
    let wall_seconds = started.elapsed().as_secs_f64();
    let cached = first.iter().chain(&second).filter(|r| r.cached).count();
    let report = Report { depth, runner, wall_seconds, cached, cases: first.len() + second.len(), results };
    let body_runs: Vec<&CaseRun> =
        first.iter().chain(&second).filter(|r| matches!(r.result.role, Role::Body { .. })).collect();
    let wall_runs: Vec<&CaseRun> = first.iter().filter(|r| matches!(r.result.role, Role::Wall(_))).collect();
    let figures = figures::draw(out, &report.results, &statics, &oscillating, &body_runs, &wall_runs)?;
    let md = markdown::render(&report, &figures);
    write_atomic(&out.join("report.md"), md.as_bytes())?;
    note(format_args!("report written to {} in {:.0} s", out.join("report.md").display(), wall_seconds));
    Ok(report)
}
