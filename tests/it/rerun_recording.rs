//! The Rerun recording: with the `rerun` feature, a short run saves (or streams) a recording
//! that an independent reader (the rerun-sdk Python package, `tests/rerun_check.py`) opens
//! with the entity paths, frames and point counts the run logged; without it, the flags say
//! so.

use std::path::Path;
use std::process::{Command, Output};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper/static_csf_331.yaml");

/// Runs the static N = 331 droplet with extra arguments, writing its outputs to `out`.
fn droplet(out: &Path, extra: &[std::ffi::OsString]) -> Output {
    droplet_scene(SCENE, out, extra)
}

/// Runs `scene` for 40 steps with extra arguments, writing its outputs to `out`.
fn droplet_scene(scene: &str, out: &Path, extra: &[std::ffi::OsString]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_droplet"))
        // 40 steps of about 5 us with a sample every 50 us: a handful of frames.
        .args(["run", scene, "--set", "run={steps: 40}", "--set", "output.sample_interval=5.0e-5", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

#[cfg(feature = "rerun")]
mod with_feature {
    use super::*;
    use std::net::{TcpListener, TcpStream};
    use std::time::{Duration, Instant};

    /// Writes what the run logged, from its own outputs (one frame per row of
    /// timeseries.csv), and has tests/rerun_check.py compare the recording with it.
    fn check_recording(out: &Path, rrd: &Path) {
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
        let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
        let mut lines = series.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        let field = |name: &str| -> Vec<f64> {
            let c = header.iter().position(|h| *h == name).unwrap();
            rows.iter().map(|r| r[c].parse().unwrap()).collect()
        };
        assert!(rows.len() >= 4, "expected a few samples, got {}", rows.len());
        let expected = serde_json::json!({
            "particles": summary["particles"],
            "steps": field("step"),
            "times": field("time"),
            "surface_counts": field("surface_count"),
            "drops": field("drops"),
            "r_x": field("r_x"),
            "entities": [
                "/droplet/particles", "/droplet/normals", "/droplet/outline",
                "/series/r_x", "/series/r_y", "/series/kinetic_energy",
                "/series/max_density_deviation", "/series/dt", "/series/surface_count",
                "/scene", "/summary",
            ],
        });
        let expected_path = out.join("expected.json");
        std::fs::write(&expected_path, expected.to_string()).unwrap();
        let check = Command::new("python3")
            .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/rerun_check.py"))
            .arg(rrd)
            .arg(&expected_path)
            .output()
            .unwrap_or_else(|e| panic!("cannot run python3 for tests/rerun_check.py: {e}"));
        assert!(
            check.status.success(),
            "tests/rerun_check.py rejected {}:\n{}{}",
            rrd.display(),
            String::from_utf8_lossy(&check.stdout),
            String::from_utf8_lossy(&check.stderr)
        );
    }

    /// Two drops apart: an outline each, every frame.
    #[test]
    fn a_recording_outlines_every_drop() {
        let dir = tempfile::tempdir().unwrap();
        let rrd = dir.path().join("run.rrd");
        let out = dir.path().join("out");
        let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/bodies/coalescence_equal.yaml");
        let apart = "geometry={spacing: 1.0e-4, bodies: [{circle: {center: [-1.2e-3, 0.0], radius: 1.0e-3}}, \
                     {circle: {center: [1.2e-3, 0.0], radius: 1.0e-3}}]}";
        // The coarser spacing's longer steps: a sample every 20 us for a few frames.
        let extra = ["--set", apart, "--set", "output.sample_interval=2.0e-5", "--rerun"];
        let mut extra: Vec<std::ffi::OsString> = extra.iter().map(Into::into).collect();
        extra.push(rrd.clone().into());
        let run = droplet_scene(scene, &out, &extra);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
        let mut lines = series.lines();
        let column = lines.next().unwrap().split(',').position(|h| h == "drops").unwrap();
        assert!(lines.all(|l| l.split(',').nth(column) == Some("2")), "{series}");
        check_recording(&out, &rrd);
    }

    #[test]
    fn saved_recording_opens_in_rerun_sdk_with_every_sample_as_a_frame() {
        let dir = tempfile::tempdir().unwrap();
        let rrd = dir.path().join("run.rrd");
        let out = dir.path().join("out");
        let run = droplet(&out, &["--rerun".into(), rrd.clone().into()]);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        check_recording(&out, &rrd);
    }

    #[test]
    fn streamed_recording_reaches_a_running_server_whole() {
        // The rerun binary that rerun-sdk ships, as a gRPC server on the loopback that saves
        // what it receives: the same endpoint a viewer opens.
        let located = Command::new("python3")
            .args([
                "-c",
                "import os, rerun_cli; print(os.path.join(os.path.dirname(rerun_cli.__file__), 'rerun'))",
            ])
            .output()
            .unwrap_or_else(|e| panic!("cannot run python3: {e}"));
        assert!(
            located.status.success(),
            "rerun-sdk is missing (python3 -m pip install 'rerun-sdk[datafusion]==0.36.3'): {}",
            String::from_utf8_lossy(&located.stderr)
        );
        let server_exe = String::from_utf8(located.stdout).unwrap().trim().to_owned();
        let port = TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let dir = tempfile::tempdir().unwrap();
        let rrd = dir.path().join("streamed.rrd");
        let server = Command::new(&server_exe)
            .args(["--bind", "127.0.0.1", "--port", &port.to_string(), "--save"])
            .arg(&rrd)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {server_exe}: {e}"));
        let mut server = StopOnDrop(server);
        let started = Instant::now();
        while TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(started.elapsed() < Duration::from_secs(30), "the rerun server did not listen on {port}");
            std::thread::sleep(Duration::from_millis(100));
        }
        let out = dir.path().join("out");
        let url = format!("rerun+http://127.0.0.1:{port}/proxy");
        let run = droplet(&out, &["--rerun-connect".into(), url.into()]);
        // SIGTERM, so that the server closes the file it saves.
        let stopped = Command::new("kill").args(["-TERM", &server.0.id().to_string()]).status().unwrap();
        assert!(stopped.success());
        let started = Instant::now();
        while server.0.try_wait().unwrap().is_none() {
            assert!(started.elapsed() < Duration::from_secs(30), "the rerun server did not stop");
            std::thread::sleep(Duration::from_millis(100));
        }
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        check_recording(&out, &rrd);
    }

    /// Kills the server however the test ends.
    struct StopOnDrop(std::process::Child);

    impl Drop for StopOnDrop {
        fn drop(&mut self) {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

#[cfg(not(feature = "rerun"))]
#[test]
fn rerun_flags_say_the_feature_is_off() {
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("run.rrd");
    let out = dir.path().join("out");
    let flags: [Vec<std::ffi::OsString>; 3] = [
        vec!["--rerun".into(), rrd.clone().into()],
        vec!["--rerun-connect".into()],
        vec!["--set".into(), format!("output.rerun={{sink: save, path: {}}}", rrd.display()).into()],
    ];
    for flag in flags {
        let run = droplet(&out, &flag);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{flag:?}: {stderr}");
        assert!(
            stderr.contains("built without the `rerun` feature; rebuild with `--features rerun`"),
            "{flag:?}: {stderr}"
        );
        assert!(!out.exists(), "{flag:?}: nothing is written before the error");
        assert!(!rrd.exists(), "{flag:?}");
    }
}
