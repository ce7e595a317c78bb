//! `droplet bench --compare OTHER`: this build against another, the way every change to the
//! step is measured. The two benchmarks run in turn, OTHER then this one, `pairs` times; each
//! pair gives a ratio per row (this build's particle-steps per second over OTHER's), so a
//! drift of the machine's speed between pairs cancels within each; the two halves of a pair
//! are minutes apart, so a drift within one shows as scatter between pairs (take several, or
//! narrow the rows with `--only`). The rows both builds measured are compared; compare.csv
//! holds every pair's ratio.

use super::Selection;
use crate::output::write_atomic;
use crate::tables::{header_of, line_of, record_line};
use anyhow::{Context, Result, bail};
use serde::{Deserialize, Serialize};
use std::io::Write as _;
use std::path::Path;
use std::process::Command;

/// The columns of a bench.csv that identify a row and its throughput: those every build writes.
#[derive(Deserialize)]
struct Measured {
    model: String,
    threads: usize,
    particles: usize,
    particle_steps_per_second: f64,
}

/// One row's ratios over the pairs.
#[derive(Serialize)]
struct Compared {
    model: String,
    threads: usize,
    particles: usize,
    /// This build's particle-steps per second over OTHER's, pair by pair.
    ratios: Vec<f64>,
}

/// A row's identity in both builds' bench.csv.
type Key<'a> = (&'a str, usize, usize);

impl Measured {
    fn key(&self) -> Key<'_> {
        (&self.model, self.threads, self.particles)
    }
}

impl Compared {
    fn key(&self) -> Key<'_> {
        (&self.model, self.threads, self.particles)
    }
}

/// Runs `binary bench` with `selection` into `out`, its output passed through with `label`.
fn run_bench(binary: &Path, selection: &Selection, out: &Path, label: &str) -> Result<Vec<Measured>> {
    println!("{label}: {} bench {}", binary.display(), selection.args().join(" "));
    let status = Command::new(binary)
        .arg("bench")
        .args(selection.args())
        .arg("--out")
        .arg(out)
        .arg("--force")
        .status()
        .with_context(|| format!("cannot start {}", binary.display()))?;
    if !status.success() {
        bail!("{} bench failed ({status}): does it know the flags {:?}?", binary.display(), selection.args());
    }
    let path = out.join("bench.csv");
    let mut reader =
        csv::Reader::from_path(&path).with_context(|| format!("cannot read {}", path.display()))?;
    reader.deserialize().map(|r| r.with_context(|| format!("{}: a row", path.display()))).collect()
}

/// Adds one pair's ratio to each row both builds measured.
fn add_pair(rows: &mut Vec<Compared>, ours: &[Measured], theirs: &[Measured]) {
    for mine in ours {
        let Some(them) = theirs.iter().find(|t| t.key() == mine.key()) else {
            continue;
        };
        let ratio = mine.particle_steps_per_second / them.particle_steps_per_second;
        match rows.iter_mut().find(|r| r.key() == mine.key()) {
            Some(row) => row.ratios.push(ratio),
            None => rows.push(Compared {
                model: mine.model.clone(),
                threads: mine.threads,
                particles: mine.particles,
                ratios: vec![ratio],
            }),
        }
    }
}

/// The median of `values` (not empty).
fn median(values: &[f64]) -> f64 {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 { v[m] } else { 0.5 * (v[m - 1] + v[m]) }
}

/// Alternates `other`'s benchmark with this build's `pairs` times and writes compare.csv.
pub fn compare(other: &Path, selection: &Selection, pairs: usize, out: &Path) -> Result<()> {
    selection.check()?;
    if pairs == 0 {
        bail!("--pairs must be at least 1");
    }
    let this = std::env::current_exe().context("cannot find this build's binary")?;
    let mut rows: Vec<Compared> = Vec::new();
    for k in 1..=pairs {
        let theirs =
            run_bench(other, selection, &out.join(format!("other_{k}")), &format!("pair {k}, other"))?;
        let ours = run_bench(&this, selection, &out.join(format!("this_{k}")), &format!("pair {k}, this"))?;
        add_pair(&mut rows, &ours, &theirs);
    }
    if rows.is_empty() {
        bail!("the two builds measured no row in common");
    }
    let mut stdout = std::io::stdout().lock();
    writeln!(stdout, "this build's particle-steps per second over {}'s, pair by pair", other.display())?;
    writeln!(stdout, "model       threads        N  median  pairs")?;
    for row in &rows {
        let each: Vec<String> = row.ratios.iter().map(|r| format!("{r:.3}")).collect();
        writeln!(
            stdout,
            "{:11} {:7} {:8} {:7.3}  {}",
            row.model,
            row.threads,
            row.particles,
            median(&row.ratios),
            each.join(" ")
        )?;
    }
    let mut bytes = record_line(&header_of(&CsvLine::from(&rows[0]))?)?;
    for row in &rows {
        bytes.extend(line_of(&CsvLine::from(row))?);
    }
    write_atomic(&out.join("compare.csv"), &bytes)?;
    writeln!(stdout, "written {}", out.join("compare.csv").display())?;
    Ok(())
}

/// A row of compare.csv: the pairs' ratios joined by spaces.
#[derive(Serialize)]
struct CsvLine<'a> {
    model: &'a str,
    threads: usize,
    particles: usize,
    median_ratio: f64,
    ratios: String,
}

impl<'a> From<&'a Compared> for CsvLine<'a> {
    fn from(r: &'a Compared) -> Self {
        let ratios: Vec<String> = r.ratios.iter().map(|x| format!("{x}")).collect();
        Self {
            model: &r.model,
            threads: r.threads,
            particles: r.particles,
            median_ratio: median(&r.ratios),
            ratios: ratios.join(" "),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(model: &str, threads: usize, particles: usize, throughput: f64) -> Measured {
        Measured { model: model.into(), threads, particles, particle_steps_per_second: throughput }
    }

    #[test]
    fn each_pair_adds_a_ratio_to_the_rows_both_builds_measured() {
        let mut rows = Vec::new();
        let theirs = [row("CSF", 1, 4921, 2.0), row("CSF", 2, 4921, 4.0), row("IIF", 1, 4921, 1.0)];
        add_pair(
            &mut rows,
            &[row("CSF", 1, 4921, 3.0), row("CSF", 2, 4921, 4.0), row("wall", 1, 4876, 1.0)],
            &theirs,
        );
        add_pair(&mut rows, &[row("CSF", 1, 4921, 2.0), row("CSF", 2, 4921, 6.0)], &theirs);
        let got: Vec<_> = rows.iter().map(|r| (r.model.as_str(), r.threads, r.ratios.clone())).collect();
        assert_eq!(got, [("CSF", 1, vec![1.5, 1.0]), ("CSF", 2, vec![1.0, 1.5])]);
    }

    #[test]
    fn the_median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
