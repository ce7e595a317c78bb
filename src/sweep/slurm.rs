//! `droplet sweep SWEEP.yaml --slurm DIR`: an sbatch script for a Slurm job array with one
//! task per point, each running `droplet sweep SWEEP.yaml --point $SLURM_ARRAY_TASK_ID` with
//! absolute paths (a task may start in any directory), and its submission with `sbatch`.

use super::Sweep;
use crate::output::write_atomic;
use anyhow::{Context, Result, bail, ensure};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The `#SBATCH` options the user may set.
#[derive(Clone, Debug)]
pub struct Options {
    pub partition: Option<String>,
    /// A Slurm time limit, e.g. `30:00` or `1-00:00:00`.
    pub time: Option<String>,
    /// The CPUs of each task, and so the threads of its run.
    pub cpus_per_task: u32,
}

/// A written script.
#[derive(Debug)]
pub struct Script {
    pub path: PathBuf,
    /// Tasks of the array (the sweep's points).
    pub tasks: usize,
}

/// Writes the script of the sweep in `sweep_path` (output directory `out`, as `--out`) into
/// `dir` as `<sweep name>.sbatch`.
pub fn write_script(sweep_path: &Path, out: Option<&Path>, dir: &Path, options: &Options) -> Result<Script> {
    let sweep = Sweep::load(sweep_path, out)?;
    for (flag, value) in [("--partition", &options.partition), ("--time", &options.time)] {
        if let Some(v) = value {
            ensure!(
                !v.is_empty() && v.chars().all(|c| c.is_ascii_graphic()),
                "{flag} `{v}`: one word of printable characters is expected"
            );
        }
    }
    let binary = std::env::current_exe().context("cannot find the droplet binary's path")?;
    let file =
        fs::canonicalize(sweep_path).with_context(|| format!("cannot resolve {}", sweep_path.display()))?;
    let out =
        std::path::absolute(&sweep.out).with_context(|| format!("cannot resolve {}", sweep.out.display()))?;
    let dir = std::path::absolute(dir).with_context(|| format!("cannot resolve {}", dir.display()))?;
    // Slurm expands %A, %a, %j... in --output, so a literal % would name another file.
    ensure!(
        !dir.to_string_lossy().contains('%'),
        "--slurm {}: Slurm reads % in a log path as a pattern",
        dir.display()
    );
    fs::create_dir_all(&dir).with_context(|| format!("--slurm: cannot create {}", dir.display()))?;
    let stem = sweep_path.file_stem().map_or_else(|| "sweep".into(), |s| s.to_string_lossy().into_owned());
    let path = dir.join(format!("{stem}.sbatch"));
    let tasks = sweep.points.len();
    let (abs_file, abs_out) = (file, out);
    let (binary, file, out) = (quote(&binary)?, quote(&abs_file)?, quote(&abs_out)?);
    let (script, log) = (quote(&path)?, quote(&dir.join(format!("{stem}_%A_%a.out")))?);
    let mut text = String::new();
    let mut line = |l: String| {
        text.push_str(&l);
        text.push('\n');
    };
    line("#!/bin/bash".into());
    line(format!(
        "# The sweep {} as a Slurm job array: task K runs point K (0 to {}).",
        abs_file.display(),
        tasks - 1
    ));
    line(format!(
        "# Each task writes {}/points/<id>/, its row there in row.csv: no file is shared.",
        abs_out.display()
    ));
    line(format!("# Submit:   sbatch {script}"));
    line(format!("# Resubmit a failed task K alone (its point has no row.csv): sbatch --array=K {script}"));
    line(format!(
        "# Collect the rows into sweep.csv and draw the charts: {binary} sweep {file} --out {out} --collect"
    ));
    line(format!("#SBATCH --job-name=droplet-{}", stem.replace(|c: char| !c.is_ascii_alphanumeric(), "_")));
    line(format!("#SBATCH --array=0-{}", tasks - 1));
    line(format!("#SBATCH --cpus-per-task={}", options.cpus_per_task));
    line(format!("#SBATCH --output={log}"));
    if let Some(p) = &options.partition {
        line(format!("#SBATCH --partition={p}"));
    }
    if let Some(t) = &options.time {
        line(format!("#SBATCH --time={t}"));
    }
    line("set -euo pipefail".into());
    line(format!("exec {binary} sweep {file} --out {out} --point \"$SLURM_ARRAY_TASK_ID\""));
    write_atomic(&path, text.as_bytes())
        .with_context(|| format!("--slurm: cannot write into {}", dir.display()))?;
    Ok(Script { path, tasks })
}

/// Submits `script` with `sbatch`; returns the job id.
pub fn submit(script: &Path) -> Result<String> {
    let output = match Command::new("sbatch").arg("--parsable").arg(script).output() {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            bail!("--submit: sbatch is not on PATH (is Slurm installed?); the script is {}", script.display())
        }
        r => r.context("--submit: cannot run sbatch")?,
    };
    let stderr = String::from_utf8_lossy(&output.stderr);
    ensure!(
        output.status.success(),
        "--submit: sbatch {} ended with {}: {}",
        script.display(),
        output.status,
        stderr.trim()
    );
    // `--parsable` prints `jobid` or `jobid;cluster`.
    let stdout = String::from_utf8_lossy(&output.stdout);
    let id = stdout.trim().split(';').next().unwrap_or_default();
    ensure!(
        !id.is_empty() && id.bytes().all(|b| b.is_ascii_digit()),
        "--submit: sbatch printed no job id: {stdout}{stderr}"
    );
    Ok(id.to_owned())
}

/// `path` in single quotes for bash and for sbatch's `#SBATCH` lines (both read `'\''` as a
/// quote), refused when it is not UTF-8 or holds a line break.
fn quote(path: &Path) -> Result<String> {
    let Some(text) = path.to_str() else { bail!("{}: not a UTF-8 path", path.display()) };
    ensure!(!text.contains(['\n', '\r']), "{}: a path with a line break", path.display());
    let mut quoted = String::from("'");
    for c in text.chars() {
        if c == '\'' { quoted.push_str("'\\''") } else { quoted.push(c) }
    }
    quoted.push('\'');
    Ok(quoted)
}

/// Point indices as a Slurm `--array` list: runs of consecutive ones as `a-b`, e.g. `2,4-6`.
pub fn array_list(indices: &[usize]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut k = 0;
    while k < indices.len() {
        let start = indices[k];
        while k + 1 < indices.len() && indices[k + 1] == indices[k] + 1 {
            k += 1;
        }
        parts.push(if indices[k] == start { start.to_string() } else { format!("{start}-{}", indices[k]) });
        k += 1;
    }
    parts.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_quoted_for_bash_and_sbatch() {
        assert_eq!(quote(Path::new("/a b/it's#1")).unwrap(), "'/a b/it'\\''s#1'");
        assert!(quote(Path::new("/a\nb")).is_err());
    }

    #[test]
    fn missing_points_read_as_an_array_list() {
        assert_eq!(array_list(&[2, 4, 5, 6, 9]), "2,4-6,9");
        assert_eq!(array_list(&[0]), "0");
        assert_eq!(array_list(&[]), "");
    }
}
