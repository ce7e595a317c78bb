//! A sweep run one point at a time by the tasks of its sbatch script (here by bash, without
//! Slurm) and collected with `--collect` gives the rows of `droplet sweep --jobs 2`, value for
//! value but the wall times; a task that did not finish leaves its point without a row until
//! it runs again; a plain rerun merges the tasks' rows and runs only the rest; bad input
//! exits with code 2 and says why.

use crate::common;

use common::{POINTS, assert_same_rows, droplet, fixture, stdout_of, task_cpus};
use std::fs;
use std::path::Path;
use std::process::Command;

/// Runs task `k` of `script` as Slurm would: bash with the array index and the task's CPUs.
fn run_task(script: &Path, k: usize) -> String {
    stdout_of(
        Command::new("bash")
            .arg(script)
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_CPUS_PER_TASK", task_cpus().to_string()),
    )
}

#[test]
fn tasks_run_alone_and_collected_give_the_rows_of_the_parallel_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let (tasks, parallel, slurm) =
        (dir.path().join("tasks"), dir.path().join("parallel"), dir.path().join("slurm"));
    let cpus = task_cpus().to_string();
    let printed = stdout_of(droplet().arg("sweep").arg(fixture()).arg("--out").arg(&tasks).args([
        "--slurm".as_ref(),
        slurm.as_os_str(),
        "--cpus-per-task".as_ref(),
        cpus.as_ref(),
        "--time".as_ref(),
        "10:00".as_ref(),
    ]));
    let script = slurm.join("slurm_sweep.sbatch");
    assert_eq!(printed.trim(), format!("{POINTS} tasks: {}", script.display()));
    let text = fs::read_to_string(&script).unwrap();
    for line in [
        format!("#SBATCH --array=0-{}", POINTS - 1),
        format!("#SBATCH --cpus-per-task={cpus}"),
        "#SBATCH --time=10:00".to_owned(),
        format!("#SBATCH --output='{}'", slurm.join("slurm_sweep_%A_%a.out").display()),
        format!(
            "exec '{}' sweep '{}' --out '{}' --point \"$SLURM_ARRAY_TASK_ID\"",
            env!("CARGO_BIN_EXE_droplet"),
            fs::canonicalize(fixture()).unwrap().display(),
            tasks.display()
        ),
    ] {
        assert!(text.lines().any(|l| l == line), "no line `{line}` in\n{text}");
    }
    assert!(text.contains(&format!("sbatch --array=K '{}'", script.display())), "{text}");
    assert!(!text.contains("--partition"), "no partition unless asked");

    // Task 5 fails: it never writes its row.
    for k in (0..POINTS).filter(|&k| k != 5) {
        assert!(run_task(&script, k).contains(&format!("point {k} (")));
    }
    let collect =
        || stdout_of(droplet().arg("sweep").arg(fixture()).arg("--out").arg(&tasks).arg("--collect"));
    let first = collect();
    assert!(first.contains("8 points: 0 run, 7 already done (7 from points/*/row.csv)"), "{first}");
    assert!(
        first.contains(
            "no row yet for 1 of 8 points: 5; rerun them with `sbatch --array=5 DIR/slurm_sweep.sbatch`"
        ),
        "{first}"
    );
    for chart in ["accuracy_vs_cost.png", "stability_map.svg", "failure_onset.png"] {
        assert!(tasks.join(chart).exists(), "{chart}");
    }
    // Resubmitted alone, it runs; a task whose row is in sweep.csv does not run again.
    assert!(run_task(&script, 5).contains("ran; row in"));
    assert!(run_task(&script, 2).contains("already done; row in"));
    let second = collect();
    assert!(second.contains("8 points: 0 run, 8 already done (1 from points/*/row.csv)"), "{second}");
    assert!(!second.contains("no row yet"), "{second}");

    stdout_of(droplet().arg("sweep").arg(fixture()).arg("--out").arg(&parallel).args(["--jobs", "2"]));
    let compared = assert_same_rows(&tasks.join("sweep.csv"), &parallel.join("sweep.csv"));
    assert_eq!(compared, POINTS);
    let rerun = stdout_of(droplet().arg("sweep").arg(fixture()).arg("--out").arg(&tasks));
    assert!(rerun.starts_with("8 points: 0 run, 8 already done;"), "{rerun}");
}

#[test]
fn a_plain_rerun_merges_the_task_rows_and_runs_only_the_rest() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    for k in 0..3 {
        stdout_of(
            droplet().arg("sweep").arg(fixture()).arg("--out").arg(&out).args(["--point", &k.to_string()]),
        );
    }
    let report = droplet::sweep::sweep(&fixture(), 2, Some(&out)).unwrap();
    assert_eq!((report.points, report.ran, report.skipped, report.merged), (POINTS, 5, 3, 3));
    let table = droplet::tables::Table::read(&report.csv).unwrap();
    assert_eq!(table.rows().len(), POINTS);
    let again = droplet::sweep::sweep(&fixture(), 2, Some(&out)).unwrap();
    assert_eq!((again.ran, again.skipped, again.merged), (0, POINTS, 0));
}

#[test]
fn bad_task_input_exits_with_code_two_and_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let fails = |command: &mut Command, says: &str| {
        let out = command.output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{command:?}: {stderr}");
        assert!(stderr.contains(says), "{command:?}: `{says}` not in {stderr}");
    };
    let sweep = || {
        let mut c = droplet();
        c.arg("sweep").arg(fixture()).arg("--out").arg(dir.path().join("out"));
        c
    };
    fails(sweep().args(["--point", "8"]), "--point 8: the sweep has 8 points, numbered 0 to 7");
    let file = dir.path().join("a_file");
    fs::write(&file, "").unwrap();
    fails(sweep().arg("--slurm").arg(file.join("slurm")), "--slurm: cannot create");
    // No sbatch on PATH: the script is written, the submission refused.
    let slurm = dir.path().join("slurm");
    fails(
        sweep().arg("--slurm").arg(&slurm).arg("--submit").env("PATH", dir.path()),
        "sbatch is not on PATH",
    );
    assert!(slurm.join("slurm_sweep.sbatch").exists());
    fails(sweep().arg("--slurm").arg(&slurm).args(["--partition", "a b"]), "--partition `a b`: one word");
    fails(sweep().args(["--partition", "debug"]), "--slurm <DIR>");
    fails(sweep().arg("--slurm").arg(&slurm).args(["--cpus-per-task", "0"]), "--cpus-per-task");
    fails(sweep().args(["--point", "1", "--collect"]), "cannot be used with");
    fails(sweep().args(["--point", "1", "--jobs", "2"]), "cannot be used with");
    assert!(!dir.path().join("out").exists(), "refused input writes no output");
}
