//! `droplet report --quick`: its numbers meet the targets the report claims as met (static
//! curvature and Laplace pressure, the mode-2 period against T(R_eq), the density deviation),
//! its Liquids section states each liquid against the liquids targets as the numbers say, it
//! its Bodies section runs every body scene by both models and states each against its target as
//! the numbers say, it writes every figure it names, and its results do not depend on the number
//! of jobs.

use droplet::report::bodies::BODY_SCENES;
use droplet::report::case::{Depth, Role, Technique};
use droplet::report::liquids::{Claimed, LIQUIDS, LiquidKind};
use droplet::report::plan::Plan;
use droplet::report::walls::WallCase;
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
        let report = report::report(Depth::Quick, JOBS, out.path(), false).unwrap();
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
        "## Liquids",
        "### Stability map",
        "## Bodies",
        "## Walls",
    ] {
        assert!(md.contains(section), "missing {section}");
    }
    let mut figures = 0;
    for line in md.lines().filter(|l| l.starts_with("![")) {
        let stem = line.split("](").nth(1).and_then(|r| r.strip_suffix(".png)")).expect("an image line");
        let (width, height, marks) = svg_figure(&out.join(format!("{stem}.svg")));
        // Data, not just axes: lines, points or filled cells beyond the background.
        assert!(marks > 0, "{stem}.svg draws no data");
        let png = image::open(out.join(format!("{stem}.png"))).unwrap_or_else(|e| panic!("{stem}.png: {e}"));
        assert_eq!(
            (png.width(), png.height()),
            (width, height),
            "{stem}: the PNG and the SVG differ in size"
        );
        let pixels = png.to_rgb8();
        let background = pixels.get_pixel(0, 0);
        let drawn = pixels.pixels().filter(|p| *p != background).count();
        assert!(drawn * 100 > pixels.len() / 3, "{stem}.png is nearly blank: {drawn} pixels drawn");
        figures += 1;
    }
    assert!(figures >= 10, "{figures} figures");
}

/// The width and height an SVG figure declares, and its data marks: polylines of three points
/// or more (axes, ticks and legend samples are two-point lines), circles, and the rectangles
/// beyond a line chart's three (background, plot area, legend box).
fn svg_figure(path: &std::path::Path) -> (u32, u32, usize) {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let attribute = |name: &str| -> u32 {
        let start = svg.find(&format!("{name}=\"")).expect("a size attribute") + name.len() + 2;
        svg[start..].split('"').next().and_then(|v| v.parse().ok()).expect("a size in pixels")
    };
    let long_lines = svg
        .split("<polyline")
        .skip(1)
        .filter_map(|tag| tag.split("points=\"").nth(1)?.split('"').next())
        .filter(|points| points.split_whitespace().count() >= 3)
        .count();
    let count = |tag: &str| svg.matches(tag).count();
    (
        attribute("width"),
        attribute("height"),
        long_lines + count("<circle") + count("<rect").saturating_sub(3),
    )
}

#[test]
fn quick_report_results_do_not_depend_on_the_jobs() {
    // The static cases and the paper's IIF strength again, one job at a time (the IIF
    // oscillation would double the test's time): the same numbers as the report's.
    let cases: Vec<_> = Plan::new(Depth::Quick)
        .independent_cases()
        .unwrap()
        .into_iter()
        .filter(|c| matches!(c.role, Role::Static | Role::PaperIif))
        .collect();
    assert_eq!(cases.len(), 2);
    let dir = tempfile::tempdir().unwrap();
    let progress = report::Progress::new(0.0);
    let (runner, runs) = report::run_cases(&cases, 1, dir.path(), false, &progress).unwrap();
    assert_eq!(runner.jobs, 1);
    let results = &quick().1.results;
    assert_eq!(quick().1.runner.jobs, JOBS);
    for run in &runs {
        let same = results.statics.iter().chain([&results.paper_iif]).find(|r| r.name == run.result.name);
        assert_eq!(Some(&run.result), same, "{}", run.result.name);
    }
}

#[test]
fn quick_report_states_the_liquids_against_the_issue_targets() {
    let (out, report) = quick();
    let l = &report.results.liquids;
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    // Every liquid of the matrix ran, and each row states what its run measured: the numbers of
    // the case's own summary.json, read back as JSON, and the exact mode 2 at the R_eq and Oh
    // of its scene (the theory itself is checked against its reference table in viscous_theory).
    assert_eq!(l.matrix.len(), LIQUIDS.len() * Plan::new(Depth::Quick).liquids.divisions.len());
    for r in &l.matrix {
        let file = out.path().join("cases").join(&r.result.name).join("summary.json");
        let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        let exact = &json["oscillation"]["exact_req"];
        let mode2 = &json["oscillation"]["mode2"];
        let number = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
        let same = |ours: f64, theirs: f64| ours == theirs || (ours.is_nan() && theirs.is_nan());
        assert!(
            same(r.exact_damping, number(&exact["damping_rate"])),
            "{}: {} vs {exact}",
            r.case,
            r.exact_damping
        );
        assert!(same(r.exact_period, number(&exact["period"])), "{}: {} vs {exact}", r.case, r.exact_period);
        assert!(same(r.period(), number(&mode2["period"])), "{}: period {}", r.case, r.period());
        assert!(same(r.damping(), number(&mode2["damping_rate"])), "{}: damping {}", r.case, r.damping());
        assert!(same(r.damping_error(), number(&mode2["damping_error_vs_exact_req"])), "{}", r.case);
        let g = r.result.scene.ring().unwrap();
        let f = &r.result.scene.fluid;
        let radius = g.radius + 0.5 * g.spacing;
        assert_eq!(number(&exact["radius"]), radius, "{}: R_eq = R + Δs/2", r.case);
        let oh = f.viscosity / (f.density * f.surface_tension * radius).sqrt();
        assert!(
            (r.ohnesorge / oh - 1.0).abs() < 1e-12 || oh == r.ohnesorge,
            "{}: Oh {} vs {oh}",
            r.case,
            r.ohnesorge
        );
    }
    // Each claim is met exactly when its number is within the named target, and report.md
    // prints it so; an unmet target is stated, not a failure.
    for c in &l.claims {
        let r = l.matrix.iter().find(|r| r.case == c.case && r.result.particles == c.particles).unwrap();
        let expected = match c.about {
            Claimed::Stable => Some(r.result.completed()),
            Claimed::Period => Some(r.period_error_at_amplitude().abs() <= targets::LIQUID_PERIOD_ERROR),
            Claimed::Damping => {
                let bound = if r.ohnesorge >= targets::LIQUID_LOW_OHNESORGE {
                    targets::LIQUID_DAMPING_ERROR
                } else {
                    targets::LIQUID_DAMPING_ERROR_LOW_OH
                };
                Some(r.damping_error().abs() <= bound)
            }
            Claimed::Loss => {
                assert_eq!(r.kind, LiquidKind::Inviscid);
                Some(r.loss_per_period().abs() <= targets::INVISCID_LOSS_PER_PERIOD)
            }
            Claimed::PeriodShift => None,
        };
        assert_eq!(c.target.as_ref().map(|t| t.met), expected, "{}: {}", c.quantity, c.ours);
        let line = md
            .lines()
            .find(|line| line.starts_with(&format!("| {} | {} |", c.quantity, c.particles)))
            .unwrap_or_else(|| panic!("no line for {}", c.quantity));
        let met = c.target.as_ref().map_or("| — |", |t| if t.met { "| yes |" } else { "| **no** |" });
        assert!(line.contains(&c.ours) && line.ends_with(met), "{line}");
    }
    // What N = 331 establishes: the very viscous drop (Oh = 0.26) damps within the target of
    // the exact theory, and the defaults damp glycerol-water closer to it than Morris or the
    // surface-spacing delta (measured: -3.1%; +0.8% against -42% and +15%).
    let viscous = l.matrix.iter().find(|r| r.case == "water_100x_viscosity").unwrap();
    assert!(viscous.result.completed(), "{:?}", viscous.result.ending);
    assert!(
        viscous.damping_error().abs() <= targets::LIQUID_DAMPING_ERROR,
        "{:+.3}%",
        100.0 * viscous.damping_error()
    );
    let glycerol = |t: Option<Technique>| {
        l.ablation.iter().find(|r| r.case == "glycerol_water_60" && r.technique == t).unwrap().damping_error()
    };
    for other in [Technique::Morris, Technique::SurfaceSpacing] {
        assert!(
            glycerol(None).abs() < glycerol(Some(other)).abs(),
            "default {:+.3}, {other:?} {:+.3}",
            glycerol(None),
            glycerol(Some(other))
        );
    }
    // Every cell of the map has its outcome in the table.
    assert_eq!(l.map.len(), l.map_ohnesorge.len() * l.map_theta.len());
}

#[test]
fn a_second_report_into_the_same_directory_reads_every_case_back() {
    let (out, first) = quick();
    let again = report::report(Depth::Quick, JOBS, out.path(), false).unwrap();
    assert_eq!((again.cached, again.cases), (first.cases, first.cases), "every case from the cache");
    assert_eq!(again.results.statics, first.results.statics);
    assert_eq!(again.results.oscillating, first.results.oscillating);
    assert_eq!(again.results.liquids, first.results.liquids);
}

/// Every body scene ran by both models; the free fall meets its 0.1% of g and every collision
/// its momentum target (exact conservation: these fail only if the engine breaks it); and each
/// measure's row in report.md says met or not as its target does.
#[test]
fn quick_report_states_the_bodies_against_their_targets() {
    let (out, report) = quick();
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    let bodies = &report.results.bodies;
    for b in &BODY_SCENES {
        let models: Vec<&str> = bodies.of(b.name).map(|r| r.case.model()).collect();
        assert!(models.contains(&"CSF") && models.contains(&"IIF"), "{}: {models:?}", b.name);
    }
    for row in &bodies.rows {
        for m in &row.measures {
            let met =
                |quantity: &str| (m.quantity.starts_with(quantity)).then(|| m.target.as_ref().map(|t| t.met));
            if let Some(met) = met("centroid acceleration").or(met("momentum drift")) {
                assert_eq!(met, Some(true), "{} {}: {m:?}", row.case.name, m.quantity);
            }
            let Some(target) = &m.target else { continue };
            let label = BODY_SCENES.iter().find(|b| b.name == row.scene).unwrap().label;
            let section = md.split(&format!("### {label} (")).nth(1).expect("the scene's section");
            let section = section.split("\n### ").next().unwrap();
            let line = section
                .lines()
                .find(|l| {
                    l.starts_with(&format!(
                        "| {} | {} | {} | {} |",
                        row.case.model(),
                        row.case.particles,
                        row.speed,
                        m.quantity
                    ))
                })
                .unwrap_or_else(|| panic!("no row for {} {}", row.case.name, m.quantity));
            assert!(line.contains(&m.measured), "{line}");
            assert_eq!(line.ends_with("| **no** |"), !target.met, "{line}");
        }
    }
}

/// Every wall case ran with the defaults (CSF, the tank with no surface tension); the tank's walls push its weight within 1% (force balance at
/// rest: it fails only if the walls' force breaks it); and each measure's row in report.md says
/// met or not as its target does.
#[test]
fn quick_report_states_the_walls_against_their_targets() {
    let (out, report) = quick();
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
    let section = md.split("## Walls").nth(1).expect("the Walls section");
    let walls = &report.results.walls;
    assert!(walls.rows.iter().any(|r| r.what == WallCase::Tank), "no tank");
    assert!(walls.rows.iter().any(|r| matches!(r.what, WallCase::Sessile { .. })), "no sessile drop");
    assert!(walls.rows.iter().any(|r| matches!(r.what, WallCase::Impact { .. })), "no impact");
    for row in &walls.rows {
        assert_ne!(row.case.model(), "IIF", "{}", row.case.name);
        for m in &row.measures {
            if row.what == WallCase::Tank && m.quantity.starts_with("walls' force") {
                assert_eq!(m.target.as_ref().map(|t| t.met), Some(true), "{m:?}");
            }
            let Some(target) = &m.target else { continue };
            let line = section
                .lines()
                .find(|l| {
                    l.contains(&format!(" | {} | {} |", row.case.particles, m.quantity))
                        && l.contains(&m.measured)
                })
                .unwrap_or_else(|| panic!("no row for {} {}", row.case.name, m.quantity));
            assert_eq!(line.ends_with("| **no** |"), !target.met, "{line}");
        }
    }
}
