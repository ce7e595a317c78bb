//! The command line with real processes: bad input exits with code 2 and a message, never a
//! panic; results are not replaced without `--force`; Ctrl-C stops a run that still writes its
//! summary and time series; a closed stdout (`| head`) is a clean exit; an oscillating run
//! prints its period and damping against the exact theory; bad bench flags exit with code 2.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const STATIC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper/static_csf_331.yaml");

fn droplet(args: &[&str], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_droplet")).args(args).arg("--out").arg(out).output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn summary(out: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn bad_scenes_exit_with_code_two_and_a_message_never_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(STATIC).unwrap();
    let cases = [
        ("sound_speed: 5.0", "sound_speed: -5.0", "fluid.sound_speed = -5 at line"),
        ("radius: 1.0e-3", "radius: 1.0e-3\n  radiu: 1", "geometry.radiu at line"),
        ("density: 1000.0", "density: [1000.0", "line"),
        ("model: csf", "model: vof", "unknown variant `vof`"),
    ];
    for (k, (from, to, expected)) in cases.into_iter().enumerate() {
        let scene = dir.path().join(format!("bad{k}.yaml"));
        std::fs::write(&scene, text.replacen(from, to, 1)).unwrap();
        let o = droplet(&["run", scene.to_str().unwrap()], &dir.path().join(format!("out{k}")));
        assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
        assert!(stderr(&o).contains(expected) && !stderr(&o).contains("panicked"), "{}", stderr(&o));
        assert!(!dir.path().join(format!("out{k}")).exists(), "nothing is written for a rejected scene");
    }
    let o = droplet(&["run", STATIC, "--set", "numerics.h_over_dx=9"], &dir.path().join("set"));
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("numerics.h_over_dx = 9 from --set numerics.h_over_dx=9"), "{}", stderr(&o));
}

/// The terminal summary fits in 15 lines and states the exact mode 2 and the errors against it
/// that summary.json holds (the paper's drop at N = 331, 60 ms: two maxima of a_2).
#[test]
fn bad_bench_selections_and_a_missing_build_to_compare_exit_with_code_two() {
    let dir = tempfile::tempdir().unwrap();
    let o = droplet(&["bench", "--quick", "--only", "CSF-W"], &dir.path().join("a"));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--only CSF-W: no such row (the rows are CSF, CSF-V, IIF, coalescence, wall)")
    );
    let missing = dir.path().join("no_such_droplet");
    let o = droplet(&["bench", "--quick", "--compare", missing.to_str().unwrap()], &dir.path().join("b"));
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot start"), "{}", stderr(&o));
    let o = droplet(&["bench", "--pairs", "2"], &dir.path().join("c"));
    assert_eq!(o.status.code(), Some(2), "--pairs without --compare: {}", stderr(&o));
}

#[test]
fn an_oscillating_run_prints_its_errors_against_the_exact_theory() {
    let dir = tempfile::tempdir().unwrap();
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/liquids/water_paper_drop.yaml");
    let args = ["run", scene, "--set", "geometry.spacing=0.0002", "--set", "run.end_time=0.06"];
    let o = droplet(&args, &dir.path().join("run"));
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s = summary(&dir.path().join("run"));
    let exact = &s["oscillation"]["exact_req"];
    let mode2 = &s["oscillation"]["mode2"];
    let percent = |key: &str| format!("{:+.2}% vs exact", 100.0 * mode2[key].as_f64().unwrap());
    let expected = [
        format!(
            "exact      mode 2 at R_eq: T {:.5} s, gamma {:.4} 1/s",
            exact["period"].as_f64().unwrap(),
            exact["damping_rate"].as_f64().unwrap()
        ),
        format!("maxima of a_2: {}", percent("period_error_vs_exact_req")),
        format!(
            "damping    {:.4} 1/s from the maxima of a_2: {}",
            mode2["damping_rate"].as_f64().unwrap(),
            percent("damping_error_vs_exact_req")
        ),
    ];
    let stdout = String::from_utf8_lossy(&o.stdout);
    for line in &expected {
        assert!(stdout.contains(line.as_str()), "{stdout}\nexpected {line}");
    }
    assert!(stdout.lines().count() <= 15, "{stdout}");
}

#[test]
fn an_output_directory_with_results_is_replaced_only_with_force() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let args = ["run", STATIC, "--set", "run={steps: 3}", "--set", "output.snapshot_times=[0]"];
    let o = droplet(&args, &out);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let first = std::fs::read_to_string(out.join("summary.json")).unwrap();
    // A file of an earlier run that this one does not write, and one of the user's.
    std::fs::write(out.join("snapshot_t9.000000.csv"), "stale").unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();

    let o = droplet(&["run", STATIC, "--set", "run={steps: 5}"], &out);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("already holds results") && stderr(&o).contains("--force"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        first,
        "untouched without --force"
    );

    let o = droplet(&["run", STATIC, "--set", "run={steps: 5}", "--force"], &out);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(summary(&out)["steps"], 5);
    assert!(!out.join("snapshot_t9.000000.csv").exists(), "an earlier run's files go");
    assert!(!out.join("snapshot_t0.000000.csv").exists(), "an earlier run's files go");
    assert_eq!(std::fs::read_to_string(out.join("notes.txt")).unwrap(), "mine", "other files stay");
    let hidden: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(hidden.is_empty(), "temporary files left: {hidden:?}");
}

/// Runs a long scene, sends `signals` once it is stepping, and checks what it leaves.
fn interrupt(signals: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    // Far longer than the test waits: only the signal ends it.
    let child = Command::new(env!("CARGO_BIN_EXE_droplet"))
        .args(["run", STATIC, "--set", "run.end_time=100", "--set", "output.sample_interval=1.0e-6", "--out"])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Rows reach the temporary series once its buffer fills: the loop is running, with the
    // handler installed.
    let started = Instant::now();
    let running = || {
        std::fs::read_dir(&out).into_iter().flatten().flatten().any(|e| {
            e.file_name().to_string_lossy().starts_with(".timeseries.")
                && e.metadata().is_ok_and(|m| m.len() > 10_000)
        })
    };
    while !running() {
        assert!(started.elapsed() < Duration::from_secs(60), "the run did not start");
        std::thread::sleep(Duration::from_millis(20));
    }
    for signal in signals {
        let kill = Command::new("kill").args([*signal, &child.id().to_string()]).status().unwrap();
        assert!(kill.success());
    }
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{signals:?}: {}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    let s = summary(&out);
    assert_eq!(s["outcome"]["status"], "interrupted", "{s}");
    let step = s["outcome"]["step"].as_u64().unwrap();
    assert!(step > 0 && s["outcome"]["time"].as_f64().unwrap() < 100.0, "{s}");
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let last: u64 = series.lines().last().unwrap().split(',').nth(1).unwrap().parse().unwrap();
    assert_eq!(last, step, "the series runs up to the interrupt");
    assert!(String::from_utf8_lossy(&o.stdout).contains("outcome    interrupted at step"));
}

#[test]
fn ctrl_c_stops_the_run_and_leaves_a_summary_and_the_time_series() {
    // Twice at once, as `timeout` delivers it (to the process and to its group).
    interrupt(&["-INT", "-INT"]);
}

#[test]
fn sigterm_stops_the_run_as_ctrl_c_does() {
    interrupt(&["-TERM"]);
}

#[test]
fn a_closed_stdout_is_a_clean_exit() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_droplet"))
        .args(["run", STATIC, "--set", "run={steps: 5}", "--out"])
        .arg(dir.path().join("run"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // As `| head` that has already exited: the summary goes to a pipe nobody reads.
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    assert!(dir.path().join("run/summary.json").exists());
}
