//! `droplet sweep`: a small sweep of N = 331 points writes one CSV row per point and both
//! charts, a bad point gets an "invalid" row, a resumed sweep skips finished points, and a bad
//! sweep file exits with code 2 naming the field.

use droplet::sweep::{Sweep, sweep};
use droplet::tables::Table;
use std::path::Path;
use std::process::Command;

/// CSF and two IIF strengths (calibrated, and 100 times it) over three sound speeds, one of
/// them invalid: 9 points of 100 steps.
const SWEEP: &str = r#"
base: BASE
set: {run: {steps: 100}, output.sample_interval: 1.0e-5}
axes:
  - key: surface_tension
    name: model
    values: [{model: csf, delta: surface_spacing}, {model: iif, strength: 0.0274}, {model: iif, strength: 2.74}]
    labels: [CSF, IIF, IIF x100]
  - key: fluid.sound_speed
    values: [-1, 20, 5]
charts:
  accuracy: [kappa_rc_error, max_density_deviation]
  map: {x: fluid.sound_speed, y: model}
"#;

fn write_sweep(dir: &Path) -> std::path::PathBuf {
    let base = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper/static_csf_331.yaml");
    let path = dir.join("small.yaml");
    std::fs::write(&path, SWEEP.replace("BASE", base)).unwrap();
    path
}

fn assert_chart(stem: &Path) {
    for ext in ["png", "svg"] {
        let f = stem.with_extension(ext);
        let len = std::fs::metadata(&f).map(|m| m.len()).unwrap_or(0);
        assert!(len > 2000, "{} missing or empty", f.display());
    }
}

#[test]
fn small_sweep_writes_one_row_per_point_and_both_charts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let report = sweep(&write_sweep(dir.path()), 2, Some(&out)).unwrap();
    assert_eq!((report.points, report.ran, report.skipped), (9, 9, 0));
    let table = Table::read(&report.csv).unwrap();
    assert_eq!(table.rows().len(), 9);
    let status = |row: &csv::StringRecord| table.cell(row, "status").to_owned();
    let invalid: Vec<_> = table.rows().iter().filter(|r| status(r) == "invalid").collect();
    assert_eq!(invalid.len(), 3);
    assert!(invalid.iter().all(|r| table.cell(r, "reason").contains("fluid.sound_speed")));
    let csf = table.rows().iter().find(|r| table.cell(r, "point") == "CSF, 5").unwrap();
    assert_eq!(status(csf), "completed");
    assert_eq!(table.cell(csf, "particles"), "331");
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert_eq!(table.cell(csf, "threads"), (cores / 2).max(1).to_string(), "two jobs share the cores");
    assert!(!table.cell(csf, "kappa_rc_error").is_empty());
    let strong = table.rows().iter().find(|r| table.cell(r, "point") == "IIF x100, 20").unwrap();
    assert_eq!(status(strong), "failed");
    assert!(!table.cell(strong, "failure_time").is_empty() && !table.cell(strong, "class").is_empty());
    assert!(out.join("points").join(table.cell(csf, "id")).join("timeseries.csv").exists());
    assert_eq!(report.charts.len(), 3);
    for chart in ["accuracy_vs_cost", "stability_map", "failure_onset"] {
        assert!(report.charts.contains(&out.join(chart)), "{chart}");
        assert_chart(&out.join(chart));
    }
}

#[test]
fn resumed_sweep_skips_finished_points() {
    let dir = tempfile::tempdir().unwrap();
    let (file, out) = (write_sweep(dir.path()), dir.path().join("out"));
    sweep(&file, 1, Some(&out)).unwrap();
    let csv = out.join("sweep.csv");
    let before = std::fs::read_to_string(&csv).unwrap();
    // Interrupted: the last row lost, and the one before it cut off mid-line by the kill.
    let lines: Vec<&str> = before.lines().collect();
    let kept = lines[..lines.len() - 2].join("\n") + "\n";
    let cut = &lines[lines.len() - 2][..10];
    std::fs::write(&csv, kept.clone() + cut).unwrap();
    let report = sweep(&file, 1, Some(&out)).unwrap();
    assert_eq!((report.ran, report.skipped), (2, 7));
    let after = std::fs::read_to_string(&csv).unwrap();
    // The finished rows (with their wall times) are untouched; the lost two are back once.
    assert!(after.starts_with(&kept), "finished rows changed");
    assert_eq!(after.lines().count(), lines.len());
    let report = sweep(&file, 1, Some(&out)).unwrap();
    assert_eq!((report.ran, report.skipped), (0, 9));
}

#[test]
fn bad_sweep_file_exits_with_code_two_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_sweep(dir.path());
    let text =
        std::fs::read_to_string(&file).unwrap().replace("labels: [CSF, IIF, IIF x100]", "labels: [CSF]");
    std::fs::write(&file, text).unwrap();
    let run = |file: &Path| {
        Command::new(env!("CARGO_BIN_EXE_droplet"))
            .arg("sweep")
            .arg(file)
            .arg("--out")
            .arg(dir.path())
            .output()
            .unwrap()
    };
    let out = run(&file);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("axes[0].labels"), "{err}");
    std::fs::write(&file, "base: default\naxis: []\n").unwrap();
    let out = run(&file);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("axis"));
}

#[test]
fn shipped_sweeps_load_and_every_point_is_a_valid_scene() {
    for (name, points) in
        [("speed_vs_accuracy", 16), ("stability", 60), ("deformation", 20), ("period_bias", 16)]
    {
        let path = format!("{}/scenarios/sweeps/{name}.yaml", env!("CARGO_MANIFEST_DIR"));
        assert!(std::fs::read_to_string(&path).unwrap().starts_with('#'), "{name} must open with a comment");
        let loaded = Sweep::load(Path::new(&path), None).unwrap();
        assert_eq!(loaded.points.len(), points, "{name}");
        for p in &loaded.points {
            loaded.scene(p).unwrap_or_else(|e| panic!("{name}: {}: {e:#}", p.label));
        }
    }
}
