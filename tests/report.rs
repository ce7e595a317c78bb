//! `droplet report --quick` writes the report and every figure it names.

#[test]
fn quick_report_writes_report_and_figures() {
    let out = tempfile::tempdir().unwrap();
    droplet::report::report(true, out.path()).unwrap();
    let md = std::fs::read_to_string(out.path().join("report.md")).unwrap();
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
            let f = out.path().join(format!("{stem}.{ext}"));
            let len = std::fs::metadata(&f).map(|m| m.len()).unwrap_or(0);
            assert!(len > 2000, "{} missing or empty", f.display());
        }
        figures += 1;
    }
    assert!(figures >= 8, "{figures} figures");
}
