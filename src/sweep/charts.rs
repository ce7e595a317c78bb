//! The sweep's charts from its rows: accuracy against cost (with the Pareto front), the
//! stability map over two axes, and the kinetic energy either side of where it breaks.

use super::results::{METRICS, PointStatus, RunColumns, Start};
use super::{Point, Sweep};
use crate::charts::{
    CategoryCell, CategoryMap, CategoryPanel, FigureGrid, LabelledSeries, LineChart, ParetoChart, Series,
    SeriesStyle,
};
use crate::run::{FailureClass, Outcome};
use crate::tables::Table;
use anyhow::Result;
use csv::StringRecord;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// Outcomes as the stability maps (the sweep's and the report's) colour them, in legend order
/// ([`category`] and [`outcome_category`] index it).
pub(crate) const OUTCOMES: [(&str, (u8, u8, u8)); 5] = [
    ("completed", (44, 160, 44)),
    ("diverged", (214, 39, 40)),
    ("clumped", (255, 127, 14)),
    ("escaped", (31, 119, 180)),
    ("invalid", (150, 150, 150)),
];

/// The most kinetic-energy panels of the failure-onset chart.
const MAX_ONSET_PAIRS: usize = 6;

/// A point's row as the charts read it: its run's columns, and the record for the metrics.
struct PointRow<'a> {
    run: RunColumns,
    record: &'a StringRecord,
}

/// The last row of each id.
fn rows_by_id(table: &Table) -> Result<HashMap<&str, PointRow<'_>>> {
    let mut rows = HashMap::new();
    for record in table.rows() {
        let id = record.get(0).unwrap_or_default();
        rows.insert(id, PointRow { run: table.typed(record)?, record });
    }
    Ok(rows)
}

type Rows<'a> = HashMap<&'a str, PointRow<'a>>;

impl Sweep {
    /// Draws the charts the sweep file asks for from the rows of its points.
    pub(super) fn draw(&self, table: &Table) -> Result<Vec<PathBuf>> {
        let rows = rows_by_id(table)?;
        let mut written = Vec::new();
        if !self.charts.accuracy.is_empty() {
            let stem = self.out.join("accuracy_vs_cost");
            let panels = self.accuracy_panels(table, &rows);
            FigureGrid { title: "Accuracy against cost (completed runs)", panels: &panels, columns: 2 }
                .write(&stem)?;
            written.push(stem);
        }
        if let Some(map) = &self.charts.map {
            let x = self.axes.iter().position(|a| a.name == map.x).expect("checked on load");
            let y = self.axes.iter().position(|a| a.name == map.y).expect("checked on load");
            let panels = self.map_panels(x, y);
            let stem = self.out.join("stability_map");
            self.stability_map(&rows, (x, y), &panels, &stem)?;
            written.push(stem);
            let stem = self.out.join("failure_onset");
            self.failure_onset(&rows, (x, y), &panels, &stem)?;
            written.push(stem);
        }
        Ok(written)
    }

    /// One panel per error column: |error| against wall seconds, a series per model.
    fn accuracy_panels(&self, table: &Table, rows: &Rows) -> Vec<ParetoChart> {
        self.charts
            .accuracy
            .iter()
            .map(|column| {
                let metric = METRICS.iter().find(|m| m.name == column).expect("checked on load");
                // Per model: the points, and the runs of its kind that gave no value.
                #[derive(Default)]
                struct ModelPoints {
                    points: Vec<(f64, f64, String)>,
                    missing: Vec<String>,
                }
                let mut series: BTreeMap<String, ModelPoints> = BTreeMap::new();
                for point in &self.points {
                    let Some(row) = rows.get(point.id.as_str()) else { continue };
                    let stretched = row.run.stretch_theta.is_some();
                    let measured_here = match metric.start {
                        Start::Any => true,
                        Start::Stretched => stretched,
                        Start::Circular => !stretched,
                    };
                    if row.run.status != PointStatus::Completed || !measured_here {
                        continue;
                    }
                    // Labelled by resolution: N, and h/Δs where it is not the default 1.
                    let h = row.run.h_over_dx.filter(|&h| h != 1.0);
                    let label = format!(
                        "N={}{}",
                        row.run.particles.unwrap_or_default(),
                        h.map_or(String::new(), |h| format!(" h={h}ds"))
                    );
                    let entry = series.entry(row.run.model.clone()).or_default();
                    match (row.run.wall_seconds, table.number(row.record, column)) {
                        (Some(wall), Some(error)) => entry.points.push((wall, 100.0 * error.abs(), label)),
                        _ => entry.missing.push(label),
                    }
                }
                ParetoChart {
                    title: format!("{} ({column})", metric.about),
                    x_label: "wall time (s)".into(),
                    y_label: "|error| (%)".into(),
                    series: series
                        .into_iter()
                        .map(|(model, ModelPoints { points, missing })| LabelledSeries {
                            label: if missing.is_empty() {
                                model
                            } else {
                                format!("{model} (no value at {})", missing.join(", "))
                            },
                            points,
                        })
                        .collect(),
                }
            })
            .collect()
    }

    /// The points of each map panel (one per combination of the other axes' levels), with its title.
    fn map_panels(&self, x: usize, y: usize) -> Vec<(String, Vec<&Point>)> {
        let others: Vec<usize> = (0..self.axes.len()).filter(|&k| k != x && k != y).collect();
        let mut panels: Vec<(Vec<usize>, String, Vec<&Point>)> = Vec::new();
        for point in &self.points {
            let key: Vec<usize> = others.iter().map(|&k| point.levels[k]).collect();
            match panels.iter_mut().find(|p| p.0 == key) {
                Some(p) => p.2.push(point),
                None => {
                    let title =
                        others.iter().map(|&k| self.level_text(k, point)).collect::<Vec<_>>().join(", ");
                    panels.push((key, title, vec![point]));
                }
            }
        }
        panels.into_iter().map(|(_, title, points)| (title, points)).collect()
    }

    fn stability_map(
        &self,
        rows: &Rows,
        (x, y): (usize, usize),
        panels: &[(String, Vec<&Point>)],
        stem: &Path,
    ) -> Result<()> {
        let longest = rows.values().filter_map(|r| r.run.simulated_time).fold(0.0, f64::max);
        let panels: Vec<CategoryPanel> = panels
            .iter()
            .map(|(title, points)| CategoryPanel {
                title: title.clone(),
                cells: points
                    .iter()
                    .filter_map(|p| {
                        let row = rows.get(p.id.as_str())?;
                        let (category, failed_at) = (category(&row.run), row.run.failure_time);
                        Some(CategoryCell {
                            column: p.levels[x],
                            row: p.levels[y],
                            category,
                            // Earlier failures darker: the shade is the time the run lasted.
                            intensity: failed_at.map_or(1.0, |t| 1.0 - 0.7 * t / longest.max(t)),
                            text: failed_at.map_or_else(String::new, milliseconds),
                        })
                    })
                    .collect(),
            })
            .collect();
        let ticks = |k: usize| self.axes[k].levels.iter().map(|l| l.label.clone()).collect::<Vec<_>>();
        let categories: Vec<(&str, (u8, u8, u8))> = OUTCOMES.to_vec();
        CategoryMap {
            title: "Stability map: outcome of each run",
            x_label: &self.axes[x].name,
            y_label: &self.axes[y].name,
            x_ticks: &ticks(x),
            y_ticks: &ticks(y),
            categories: &categories,
            note: &["text: failure time", "lighter: failed later"],
            panels: &panels,
            columns: 2,
        }
        .write(stem)
    }

    /// Kinetic energy against time for neighbouring map cells whose outcome flips from
    /// completed to failed, one panel per pair.
    fn failure_onset(
        &self,
        rows: &Rows,
        (x, y): (usize, usize),
        panels: &[(String, Vec<&Point>)],
        stem: &Path,
    ) -> Result<()> {
        let status = |p: &Point| rows.get(p.id.as_str()).map(|r| r.run.status);
        let label = |k: usize, p: &Point| self.axes[k].levels[p.levels[k]].label.clone();
        let others: Vec<usize> = (0..self.axes.len()).filter(|&k| k != x && k != y).collect();
        let mut per_panel: Vec<Vec<(String, Vec<Series>)>> = panels
            .iter()
            .map(|(_, points)| {
                let mut flips = [Vec::new(), Vec::new()];
                for (slot, (k, other)) in [(x, y), (y, x)].into_iter().enumerate() {
                    for a in points {
                        let next = points
                            .iter()
                            .find(|b| b.levels[k] == a.levels[k] + 1 && b.levels[other] == a.levels[other]);
                        let Some(b) = next else { continue };
                        let pair = match (status(a), status(b)) {
                            (Some(PointStatus::Completed), Some(PointStatus::Failed)) => [*a, *b],
                            (Some(PointStatus::Failed), Some(PointStatus::Completed)) => [*b, *a],
                            _ => continue,
                        };
                        let series: Vec<Series> = pair
                            .iter()
                            .zip([SeriesStyle::Line, SeriesStyle::Dashed])
                            .map(|(p, style)| Series {
                                label: format!(
                                    "{} = {}: {}",
                                    self.axes[k].name,
                                    label(k, p),
                                    outcome_text(rows, p)
                                ),
                                points: self.kinetic_energy(p),
                                style,
                            })
                            .collect();
                        // A run that failed before its second sample shows nothing.
                        if series[1].points.iter().filter(|q| q.1 > 0.0).count() < 2 {
                            continue;
                        }
                        // Labels only (the figure title names the axes), to fit the panel.
                        let fixed: Vec<String> =
                            others.iter().chain([&other]).map(|&o| label(o, a)).collect();
                        let name = format!("{}: {} -> {}", fixed.join(", "), label(k, a), label(k, b));
                        flips[slot].push((name, series));
                    }
                }
                // Both axes' edges in turn, taken from the back.
                let [mut along_x, mut along_y] = flips;
                let mut mixed = Vec::new();
                while !along_x.is_empty() || !along_y.is_empty() {
                    mixed.extend(along_y.pop());
                    mixed.extend(along_x.pop());
                }
                mixed
            })
            .collect();
        // Pairs from every panel in turn, so that each shows its edge.
        let mut chosen = Vec::new();
        while chosen.len() < MAX_ONSET_PAIRS && per_panel.iter().any(|p| !p.is_empty()) {
            for pairs in &mut per_panel {
                if chosen.len() < MAX_ONSET_PAIRS
                    && let Some(pair) = pairs.pop()
                {
                    chosen.push(pair);
                }
            }
        }
        let charts: Vec<LineChart> = chosen
            .iter()
            .map(|(name, series)| LineChart {
                title: name,
                x_label: "t (s)",
                y_label: "kinetic energy (J/m)",
                series,
                log_x: false,
                log_y: true,
            })
            .collect();
        let title = format!(
            "Failure onset: kinetic energy either side of the stable edge (x: {}, y: {})",
            self.axes[x].name, self.axes[y].name
        );
        FigureGrid { title: &title, panels: &charts, columns: 2 }.write(stem)
    }

    /// "name = label" of axis `k` at `point`.
    fn level_text(&self, k: usize, point: &Point) -> String {
        format!("{} = {}", self.axes[k].name, self.axes[k].levels[point.levels[k]].label)
    }

    /// (t, kinetic energy) from the point's timeseries.csv; empty when it has none.
    fn kinetic_energy(&self, point: &Point) -> Vec<(f64, f64)> {
        let Ok(table) = Table::read(&self.out.join("points").join(&point.id).join("timeseries.csv")) else {
            return Vec::new();
        };
        table
            .rows()
            .iter()
            .filter_map(|r| Some((table.number(r, "time")?, table.number(r, "kinetic_energy")?)))
            .collect()
    }
}

/// "completed", or the failure class and time, of a point's row.
fn outcome_text(rows: &Rows, point: &Point) -> String {
    let Some(row) = rows.get(point.id.as_str()) else { return String::new() };
    match row.run.status {
        PointStatus::Failed => format!(
            "{} at {}",
            OUTCOMES[category(&row.run)].0,
            milliseconds(row.run.failure_time.unwrap_or(f64::NAN))
        ),
        status => status.to_string(),
    }
}

/// A time in ms with two significant digits below 1 ms.
pub(crate) fn milliseconds(t: f64) -> String {
    let ms = 1e3 * t;
    if ms < 1.0 { format!("{ms:.2} ms") } else { format!("{ms:.1} ms") }
}

/// The map category of a row: its index in [`OUTCOMES`].
fn category(run: &RunColumns) -> usize {
    match run.status {
        PointStatus::Completed => 0,
        PointStatus::Failed => failure_category(run.class),
        PointStatus::Invalid | PointStatus::Interrupted => 4,
    }
}

/// The map category of a run's outcome: its index in [`OUTCOMES`].
pub(crate) fn outcome_category(outcome: &Outcome) -> usize {
    match outcome {
        Outcome::Completed => 0,
        Outcome::Failed { class, .. } => failure_category(Some(*class)),
        Outcome::Interrupted => 4,
    }
}

/// A failure's index in [`OUTCOMES`]; one of unknown class counts as diverged.
fn failure_category(class: Option<FailureClass>) -> usize {
    match class {
        Some(FailureClass::Diverged) | None => 1,
        Some(FailureClass::Clumped) => 2,
        Some(FailureClass::Escaped) => 3,
    }
}
