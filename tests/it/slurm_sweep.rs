//! On a real Slurm (`.ci/slurm-up` starts a single-node one): the fixture sweep submitted as a
//! job array with `--submit` runs every point as a task, `--collect` then gives the rows of
//! `droplet sweep --jobs 2`, value for value but the wall times, and a task whose row is lost
//! is resubmitted alone with `sbatch --array=K` and collected. Prints the job ids, the task
//! states and the number of rows compared (run with `--nocapture` to see them).

use crate::common;

use common::{POINTS, assert_same_rows, droplet, fixture, stdout_of, task_cpus};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// Longest wait for a job array: its points take about a second each.
const JOB_LIMIT: Duration = Duration::from_secs(300);

/// Waits until job `id` has no task pending or running, and returns each task's state by
/// `scontrol show job` (which keeps ended jobs for MinJobAge, 300 s by default).
fn wait_for(id: &str) -> Vec<(usize, String)> {
    let started = Instant::now();
    loop {
        let queued = stdout_of(Command::new("squeue").args(["-h", "-r", "-j", id, "-o", "%i %T"]));
        if queued.trim().is_empty() {
            break;
        }
        if started.elapsed() > JOB_LIMIT {
            let _ = Command::new("scancel").arg(id).status();
            panic!("job {id} still queued after {JOB_LIMIT:?}:\n{queued}");
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    let shown = stdout_of(Command::new("scontrol").args(["show", "job", "-o", id]));
    let field =
        |line: &str, key: &str| line.split_whitespace().find_map(|f| f.strip_prefix(key)).map(str::to_owned);
    let mut states: Vec<(usize, String)> = shown
        .lines()
        .filter_map(|l| Some((field(l, "ArrayTaskId=")?.parse().ok()?, field(l, "JobState=")?)))
        .collect();
    states.sort();
    states
}

/// Waits for job `id`, prints its tasks' states and asserts that its `tasks` all completed.
fn finish(id: &str, tasks: usize) {
    let states = wait_for(id);
    for (task, state) in &states {
        println!("job {id} task {task}: {state}");
    }
    assert_eq!(states.len(), tasks, "job {id}: one state per task");
    assert!(states.iter().all(|(_, s)| s == "COMPLETED"), "job {id}: {states:?}");
}

#[test]
#[ignore = "needs a running Slurm: .ci/slurm-up starts one"]
fn job_array_sweep_collects_the_rows_of_the_parallel_sweep() {
    assert!(
        Command::new("sinfo").output().is_ok_and(|o| o.status.success()),
        "no Slurm answers (sinfo): start one with .ci/slurm-up"
    );
    let dir = tempfile::tempdir().unwrap();
    let (array, parallel, slurm) =
        (dir.path().join("array"), dir.path().join("parallel"), dir.path().join("slurm"));
    let sweep = || {
        let mut c = droplet();
        c.arg("sweep").arg(fixture()).arg("--out").arg(&array);
        c
    };
    let cpus = task_cpus().to_string();
    let submitted =
        stdout_of(sweep().arg("--slurm").arg(&slurm).args(["--cpus-per-task", &cpus, "--submit"]));
    print!("{submitted}");
    let id = submitted.lines().find_map(|l| l.strip_prefix("submitted job ")).expect("a job id").to_owned();
    finish(&id, POINTS);

    // Task 3's row lost (a node that died after the run): collect names it, and it runs alone.
    let csv = |dir: &Path| dir.join("sweep.csv");
    let dirs = std::fs::read_dir(array.join("points")).unwrap().count();
    assert_eq!(dirs, POINTS, "a directory per point, the invalid ones too");
    let lost = std::fs::read_dir(array.join("points"))
        .unwrap()
        .map(|e| e.unwrap().path().join("row.csv"))
        .find(|row| std::fs::read_to_string(row).unwrap().contains(",\"CSF, 20\","))
        .expect("the row of point 3 (CSF, 20)");
    std::fs::remove_file(&lost).unwrap();
    let first = stdout_of(sweep().arg("--collect"));
    print!("{first}");
    assert!(first.contains("no row yet for 1 of 8 points: 3;"), "{first}");
    let script = slurm.join("slurm_sweep.sbatch");
    let resubmitted = stdout_of(Command::new("sbatch").args(["--parsable", "--array=3"]).arg(&script));
    println!("resubmitted task 3: job {}", resubmitted.trim());
    finish(resubmitted.trim(), 1);
    let second = stdout_of(sweep().arg("--collect"));
    print!("{second}");
    assert!(second.contains("8 points: 0 run, 8 already done (1 from points/*/row.csv)"), "{second}");

    stdout_of(droplet().arg("sweep").arg(fixture()).arg("--out").arg(&parallel).args(["--jobs", "2"]));
    let compared = assert_same_rows(&csv(&array), &csv(&parallel));
    println!(
        "rows compared: {compared} of sweep.csv, every column but {}",
        common::WALL_COLUMNS.join(" and ")
    );
    assert_eq!(compared, POINTS);
}
