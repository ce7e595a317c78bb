//! ParaView output: with `output.vtk` (or `--vtk`) a run writes each snapshot as a VTK
//! PolyData file beside its CSV snapshot and lists them, with their simulated times, in
//! snapshots.pvd. Checked here in Rust (structure, byte counts, points against the CSV), and
//! by the VTK Python package (`tests/vtk_check.py`, ignored by default: it needs python3 vtk).

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Output};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper/static_csf_331.yaml");
const RADIUS: f64 = 1.0e-3;
/// The snapshot times, equal to sample times (interval 5e-5 s), so that each VTK file's time
/// is a row of timeseries.csv.
const TIMES: &str = "output.snapshot_times=[0.0, 5.0e-5, 1.0e-4]";

/// The point arrays: name, components, VTK type.
const ARRAYS: [(&str, usize, &str); 10] = [
    ("velocity", 3, "Float64"),
    ("mass", 1, "Float64"),
    ("density", 1, "Float64"),
    ("pressure", 1, "Float64"),
    ("div_r", 1, "Float64"),
    ("surface", 1, "UInt8"),
    ("normal", 3, "Float64"),
    ("curvature", 1, "Float64"),
    ("kappa_R", 1, "Float64"),
    ("drop", 1, "Int64"),
];

/// 30 steps of about 5 us of the static N = 331 droplet, sampled every 50 us.
fn droplet(out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_droplet"))
        .args(["run", SCENE, "--set", "run={steps: 30}", "--set", "output.sample_interval=5.0e-5", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

fn run_ok(out: &Path, extra: &[&str]) {
    let run = droplet(out, extra);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
}

/// The value of `attribute="..."` in `tag`.
fn attribute<'a>(tag: &'a str, attribute: &str) -> Option<&'a str> {
    let start = tag.find(&format!(" {attribute}=\""))? + attribute.len() + 3;
    Some(&tag[start..start + tag[start..].find('"')?])
}

/// Every `<name ...>` opening tag of `xml`, without its brackets.
fn tags<'a>(xml: &'a str, name: &str) -> Vec<&'a str> {
    xml.match_indices(&format!("<{name} ")).map(|(k, _)| &xml[k..k + xml[k..].find('>').unwrap()]).collect()
}

/// The (time, file) entries of a .pvd.
fn collection(out: &Path) -> Vec<(String, String)> {
    let pvd = std::fs::read_to_string(out.join("snapshots.pvd")).unwrap();
    assert!(pvd.contains("<VTKFile type=\"Collection\""), "{pvd}");
    tags(&pvd, "DataSet")
        .into_iter()
        .map(|t| (attribute(t, "timestep").unwrap().to_owned(), attribute(t, "file").unwrap().to_owned()))
        .collect()
}

fn base64_decode(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut bytes = Vec::new();
    for chunk in text.trim().as_bytes().chunks(4) {
        let digits: Vec<u8> = chunk.iter().filter(|&&c| c != b'=').map(|&c| value(c)).collect();
        let word = digits.iter().enumerate().fold(0u32, |w, (k, &d)| w | u32::from(d) << (18 - 6 * k));
        bytes.extend(word.to_be_bytes()[1..digits.len()].iter());
    }
    bytes
}

/// The arrays of a .vtp, by name (the points as `Points`): components, type and the bytes
/// after the UInt64 byte-count header, which must match them.
fn arrays(vtp: &str) -> BTreeMap<String, (usize, String, Vec<u8>)> {
    let mut arrays = BTreeMap::new();
    for (k, _) in vtp.match_indices("<DataArray ") {
        let open = &vtp[k..k + vtp[k..].find('>').unwrap()];
        let body = &vtp[k + open.len() + 1..k + vtp[k..].find("</DataArray>").unwrap()];
        assert_eq!(attribute(open, "format"), Some("binary"), "{open}");
        let payload = base64_decode(body);
        let (header, data) = payload.split_at(8);
        assert_eq!(u64::from_le_bytes(header.try_into().unwrap()) as usize, data.len(), "{open}");
        let name = attribute(open, "Name").unwrap_or("Points").to_owned();
        let components = attribute(open, "NumberOfComponents").unwrap().parse().unwrap();
        arrays.insert(name, (components, attribute(open, "type").unwrap().to_owned(), data.to_vec()));
    }
    arrays
}

fn float64s(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks(8).map(|b| f64::from_le_bytes(b.try_into().unwrap())).collect()
}

fn particles(out: &Path) -> usize {
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    summary["particles"].as_u64().unwrap() as usize
}

#[test]
fn each_snapshot_is_a_vtk_file_with_every_array_and_the_collection_lists_its_time() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok(&out, &["--set", TIMES, "--set", "output.vtk=true"]);
    let n = particles(&out);
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let sample_times: Vec<f64> =
        series.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    let entries = collection(&out);
    let files: Vec<&str> = entries.iter().map(|(_, f)| f.as_str()).collect();
    assert_eq!(files, ["snapshot_t0.000000.vtp", "snapshot_t0.000050.vtp", "snapshot_t0.000100.vtp"]);
    for (time, file) in &entries {
        assert!(sample_times.contains(&time.parse().unwrap()), "{file} at t = {time} is no sample time");
        let vtp = std::fs::read_to_string(out.join(file)).unwrap();
        let piece = tags(&vtp, "Piece")[0];
        assert_eq!(attribute(piece, "NumberOfPoints"), Some(n.to_string().as_str()));
        assert_eq!(attribute(piece, "NumberOfVerts"), Some(n.to_string().as_str()));
        let arrays = arrays(&vtp);
        for (name, components, kind) in ARRAYS {
            let (c, k, data) = &arrays[name];
            assert_eq!((*c, k.as_str()), (components, kind), "{file}: {name}");
            let size = if kind == "UInt8" { 1 } else { 8 };
            assert_eq!(data.len(), n * components * size, "{file}: {name}");
        }
        assert_eq!(arrays.len(), ARRAYS.len() + 3, "{file}: the point arrays, Points, connectivity, offsets");
        let connectivity: Vec<i64> =
            arrays["connectivity"].2.chunks(8).map(|b| i64::from_le_bytes(b.try_into().unwrap())).collect();
        assert_eq!(connectivity, (0..n as i64).collect::<Vec<_>>());
        // The points and kappa R against the CSV snapshot of the same time, which prints
        // shortest round-trip numbers: equal to the bit.
        let csv = std::fs::read_to_string(out.join(file.replace(".vtp", ".csv"))).unwrap();
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
        let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        assert_eq!(rows.len(), n);
        let points = float64s(&arrays["Points"].2);
        let kappa_r = float64s(&arrays["kappa_R"].2);
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(
                points[3 * i..3 * i + 3],
                [row[column("x")], row[column("y")], 0.0],
                "{file}: point {i}"
            );
            let surface = row[column("surface")] == 1.0;
            let expected = if surface { row[column("curvature")] * RADIUS } else { 0.0 };
            assert_eq!(kappa_r[i], expected, "{file}: kappa_R of particle {i}");
        }
    }
}

#[test]
fn vtk_needs_snapshot_times_and_a_forced_rerun_replaces_the_vtk_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let run = droplet(&out, &["--vtk"]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("--vtk needs output.snapshot_times"), "{stderr}");
    assert!(!out.exists(), "nothing is written before the error");

    run_ok(&out, &["--set", TIMES, "--vtk"]);
    assert_eq!(collection(&out).len(), 3);
    run_ok(&out, &["--set", "output.snapshot_times=[5.0e-5]", "--vtk", "--force"]);
    let entries = collection(&out);
    assert_eq!(entries.len(), 1, "{entries:?}");
    let mut vtp: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".vtp"))
        .collect();
    vtp.sort();
    assert_eq!(vtp, ["snapshot_t0.000050.vtp"], "the earlier run's VTK files are removed");
    // Without VTK output, a forced run leaves no collection behind.
    run_ok(&out, &["--set", TIMES, "--force"]);
    assert!(!out.join("snapshots.pvd").exists());
}

/// The VTK Python package reads every file back: point count, array names, components and
/// lengths, every value against the CSV snapshot, and the times of the collection.
#[test]
#[ignore = "needs python3 vtk: .ci/run installs it"]
fn vtk_files_read_back_with_the_vtk_python_package_match_the_csv_snapshots() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok(&out, &["--set", TIMES, "--vtk"]);
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let sample_times: Vec<f64> =
        series.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    // Each snapshot is taken at the first step at or after its time, a sample step here.
    let times = [0.0, 5.0e-5, 1.0e-4].map(|t: f64| *sample_times.iter().find(|&&s| s >= t).unwrap());
    let expected = serde_json::json!({
        "particles": particles(&out),
        "radius": RADIUS,
        "files": ["snapshot_t0.000000.vtp", "snapshot_t0.000050.vtp", "snapshot_t0.000100.vtp"],
        "times": times,
        "arrays": ARRAYS.map(|(name, components, _)| serde_json::json!([name, components])),
    });
    let expected_path = out.join("expected.json");
    std::fs::write(&expected_path, expected.to_string()).unwrap();
    // python3 on PATH, else Debian's, which python3-vtk9 serves (a pyenv python3 may come
    // first on PATH); the checker exits 3 when its interpreter has no vtk.
    let mut check = None;
    for python in ["python3", "/usr/bin/python3"] {
        let run = Command::new(python)
            .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/vtk_check.py"))
            .arg(&out)
            .arg(&expected_path)
            .output();
        let Ok(run) = run else { continue };
        let found = run.status.code() != Some(3);
        check = Some(run);
        if found {
            break;
        }
    }
    let check = check.expect("cannot run python3 for tests/vtk_check.py");
    assert!(
        check.status.success(),
        "tests/vtk_check.py rejected {}:\n{}{}",
        out.display(),
        String::from_utf8_lossy(&check.stdout),
        String::from_utf8_lossy(&check.stderr)
    );
}
