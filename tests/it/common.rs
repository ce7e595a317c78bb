//! Shared by the job-array tests (`sweep_tasks.rs`, `slurm_sweep.rs`): the fixture sweep, the
//! binary, and sweep.csv compared row by row.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The columns measured by the clock: they differ between any two runs. The particle-steps per
/// second are the particle-steps over the wall seconds.
pub const WALL_COLUMNS: [&str; 2] = ["wall_seconds", "particle_steps_per_second"];

/// Points of the fixture sweep.
pub const POINTS: usize = 8;

/// The fixture sweep, 8 points of 200 steps at N = 331.
pub fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/slurm_sweep.yaml")
}

/// The CPUs a task needs to run on the threads of each point of `--jobs 2`: max(1, cores/2).
pub fn task_cpus() -> usize {
    (std::thread::available_parallelism().map_or(1, |n| n.get()) / 2).max(1)
}

/// The `droplet` binary, outside any Slurm task.
pub fn droplet() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_droplet"));
    command.env_remove("SLURM_CPUS_PER_TASK");
    command
}

/// Runs `command`, which must succeed, and returns its stdout.
pub fn stdout_of(command: &mut Command) -> String {
    let out = command.output().expect("the command starts");
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "{command:?} ended with {}:\n{stdout}\n{stderr}", out.status);
    stdout.into_owned()
}

/// The rows of a sweep.csv by id, each as (column, cell) but the wall-time columns.
fn rows_by_id(csv: &Path) -> BTreeMap<String, Vec<(String, String)>> {
    let mut reader = csv::Reader::from_path(csv).unwrap_or_else(|e| panic!("{}: {e}", csv.display()));
    let header = reader.headers().unwrap().clone();
    let mut rows = BTreeMap::new();
    for record in reader.records() {
        let record = record.unwrap();
        let cells = header
            .iter()
            .zip(&record)
            .filter(|(column, _)| !WALL_COLUMNS.contains(column))
            .map(|(column, cell)| (column.to_owned(), cell.to_owned()))
            .collect();
        assert!(
            rows.insert(record[0].to_owned(), cells).is_none(),
            "{}: id {} twice",
            csv.display(),
            &record[0]
        );
    }
    rows
}

/// Asserts that two sweep.csv files hold the same rows (in any order: parallel points finish in
/// any order), cell for cell but the wall-time columns; returns the number of rows compared.
pub fn assert_same_rows(a: &Path, b: &Path) -> usize {
    let (rows_a, rows_b) = (rows_by_id(a), rows_by_id(b));
    assert_eq!(rows_a.keys().collect::<Vec<_>>(), rows_b.keys().collect::<Vec<_>>(), "the same points");
    for (id, cells) in &rows_a {
        for ((column, x), (_, y)) in cells.iter().zip(&rows_b[id]) {
            assert_eq!(x, y, "point {id}, column {column}");
        }
        assert_eq!(cells.len(), rows_b[id].len(), "point {id}: the same columns");
    }
    rows_a.len()
}

/// The shipped scenes: every YAML file under scenarios/ but the sweeps, sorted.
pub fn scene_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files = Vec::new();
    let mut dirs = vec![root.clone()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() && path != root.join("sweeps") {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "yaml") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

/// The shipped sweep files, scenarios/sweeps/*.yaml, sorted.
pub fn sweep_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/sweeps");
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .collect();
    files.sort();
    files
}
