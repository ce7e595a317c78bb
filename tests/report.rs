//! `droplet report --quick`: its numbers meet the targets the report claims as met (static
//! curvature and Laplace pressure, the mode-2 period against T(R_eq), the density deviation),
//! it writes every figure it names, and its results do not depend on the number of jobs.

use droplet::report::plan::{Plan, Role};
use droplet::report::{self, Report};
use droplet::targets;
use std::sync::OnceLock;

/// Jobs of the shared quick report: more than one, so that the runner's parallel path runs.
const JOBS: usize = 2;

/// The quick report, run once for all tests, and the directory it wrote.
fn quick() -> &'static (tempfile::TempDir, Report) {
    static QUICK: OnceLock<(tempfile::TempDir, Report)> = OnceLock::new();
    QUICK.get_or_init(|| {
        let out = tempfile::tempdir().unwrap();
        let report = report::report(true, JOBS, out.path()).unwrap();
        (out, report)
    })
}

#[test]
fn quick_report_meets_the_targets_it_claims() {
    let c = &quick().1.results.claims;
    println!("{c:#?}");
    // The static CSF droplet (N = 331): the beyond-paper curvature target, and the Laplace
    // pressure over the equivalent radius.
    assert!(c.kappa_error <= targets::KAPPA_ERROR, "kappa R_c error {:.4}%", 100.0 * c.kappa_error);
    assert!(
        c.laplace_pressure_error <= targets::LAPLACE_PRESSURE_ERROR,
        "Laplace pressure error {:.3}%",
        100.0 * c.laplace_pressure_error
    );
    // The oscillating CSF droplet (N = 1261): the paper's period accuracy against T(R_eq), and
    // the beyond-paper one at the finest (here the only) resolution.
    assert!(c.period_error_vs_req <= targets::PAPER_PERIOD_ERROR, "{:+.3}%", 100.0 * c.period_error_vs_req);
    assert!(
        c.period_error_vs_req_finest.abs() <= targets::PERIOD_ERROR_FINEST,
        "{:+.3}%",
        100.0 * c.period_error_vs_req_finest
    );
    assert!(c.density_deviation <= targets::PAPER_DENSITY_DEVIATION, "{:.3}%", 100.0 * c.density_deviation);
    // The table says so for each of them, and report.md prints what the table says.
    let md = std::fs::read_to_string(quick().0.path().join("report.md")).unwrap();
    let rows = c.rows();
    for quantity in [
        "static κ R_c error",
        "static Laplace pressure error vs σ/R_eq",
        "period error (mode 2), vs T(R_eq)",
        "max density deviation, first period",
    ] {
        let row = rows.iter().find(|r| r.quantity == quantity).unwrap_or_else(|| panic!("no row {quantity}"));
        for target in row.parity.iter().chain(&row.beyond) {
            assert!(target.met, "{quantity}: {} not met", target.text);
        }
        let line =
            md.lines().find(|l| l.starts_with(&format!("| {quantity} |"))).expect("the row in report.md");
        assert!(line.contains(&row.ours) && !line.contains("**no**"), "{line}");
    }
}

#[test]
fn quick_report_writes_every_figure_it_names() {
    let out = quick().0.path();
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    for section in [
        "## Against the paper",
        "## Static droplet",
        "## Oscillating droplet",
        "## Clumping",
        "## IIF calibration",
        "## Convergence",
    ] {
        assert!(md.contains(section), "missing {section}");
    }
    let mut figures = 0;
    for line in md.lines().filter(|l| l.starts_with("![")) {
        let stem = line.split("](").nth(1).and_then(|r| r.strip_suffix(".png)")).expect("an image line");
        for ext in ["png", "svg"] {
            let f = out.join(format!("{stem}.{ext}"));
            let len = std::fs::metadata(&f).map(|m| m.len()).unwrap_or(0);
            assert!(len > 2000, "{} missing or empty", f.display());
        }
        figures += 1;
    }
    assert!(figures >= 8, "{figures} figures");
}

#[test]
fn quick_report_results_do_not_depend_on_the_jobs() {
    // The static cases and the paper's IIF strength again, one job at a time (the IIF
    // oscillation would double the test's time): the same numbers as the report's.
    let cases: Vec<_> = Plan::new(true)
        .independent_cases()
        .unwrap()
        .into_iter()
        .filter(|c| matches!(c.role, Role::Static | Role::PaperIif))
        .collect();
    assert_eq!(cases.len(), 2);
    let dir = tempfile::tempdir().unwrap();
    let (runner, runs) = report::run_cases(&cases, 1, dir.path()).unwrap();
    assert_eq!(runner.jobs, 1);
    let results = &quick().1.results;
    assert_eq!(quick().1.runner.jobs, JOBS);
    for run in &runs {
        let same = results.statics.iter().chain([&results.paper_iif]).find(|r| r.name == run.result.name);
        assert_eq!(Some(&run.result), same, "{}", run.result.name);
    }
}
