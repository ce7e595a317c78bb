//! Charts drawn with plotters: line charts (linear or log axes, [`line`]), particle maps
//! coloured by a value ([`particles`]), log-log scatters with a Pareto front ([`pareto`]),
//! categorical maps ([`category`]), and grids of any of them, each written as a PNG and an
//! SVG from one drawing routine. Text is set in DejaVu Sans, embedded in the binary
//! (`fonts/`, Bitstream Vera licence beside it).

mod category;
mod line;
mod pareto;
mod particles;

pub use category::{CategoryCell, CategoryMap, CategoryPanel};
pub use line::{LineChart, Series, SeriesStyle};
pub use pareto::{LabelledSeries, ParetoChart};
pub use particles::{ParticleMaps, Particles};

use crate::output::render_atomic;
use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ffi::OsString;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Once;

/// The family every chart asks for; [`register_font`] gives it the embedded face.
const FONT: &str = "sans-serif";
/// DejaVu Sans 2.37 (Debian's fonts-dejavu-core), so that text renders on a machine without fonts.
const FONT_BYTES: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
const TITLE_PX: u32 = 24;
const PANEL_TITLE_PX: u32 = 20;
const DESC_PX: u32 = 18;
const LABEL_PX: u32 = 16;
const CHART_SIZE: (u32, u32) = (900, 600);
const PANEL_PX: u32 = 700;
/// Width of the colour bar strip (bar, ticks and the rotated value label) right of the panels.
const BAR_STRIP_PX: u32 = 170;
/// Height reserved for the figure title above the panel grid.
const FIGURE_TITLE_PX: u32 = 50;

/// Tableau 10 (first 8): distinct on white and familiar from matplotlib.
const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// Panel grid (rows, columns) for `panels` panels in at most `columns` columns; at least one
/// cell, so an empty figure still has a layout.
fn panel_grid(panels: usize, columns: usize) -> (usize, usize) {
    let columns = columns.clamp(1, panels.max(1));
    (panels.div_ceil(columns).max(1), columns)
}

/// Figures of one kind in a grid under one title, each panel at its own size.
pub struct FigureGrid<'a, F> {
    pub title: &'a str,
    pub panels: &'a [F],
    /// At most this many panels per row.
    pub columns: usize,
}

impl<F: Figure> FigureGrid<'_, F> {
    /// Writes `stem.png` and `stem.svg`.
    pub fn write(&self, stem: &Path) -> anyhow::Result<()> {
        write_png_and_svg(self, stem)
    }
}

impl<F: Figure> Figure for FigureGrid<'_, F> {
    fn size(&self) -> (u32, u32) {
        let (rows, columns) = panel_grid(self.panels.len(), self.columns);
        let (w, h) = self.panels.first().map_or(CHART_SIZE, F::size);
        let n = |k: usize| u32::try_from(k).unwrap_or(u32::MAX);
        (w.saturating_mul(n(columns)), h.saturating_mul(n(rows)).saturating_add(FIGURE_TITLE_PX))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let body = root.titled(self.title, (FONT, TITLE_PX))?;
        for (area, panel) in
            body.split_evenly(panel_grid(self.panels.len(), self.columns)).iter().zip(self.panels)
        {
            panel.draw(area)?;
        }
        Ok(())
    }
}

/// A chart that can be drawn on any plotters backend, so PNG and SVG share one routine.
pub trait Figure {
    /// Canvas size in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws the whole figure on a white root area.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;
}

/// Draws the legend every chart has: upper right, on a light box.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, LABEL_PX))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.5))
        .draw()
}

/// Registers the embedded font under [`FONT`] once per process: plotters' ab_glyph backend
/// knows no other fonts.
fn register_font() {
    static REGISTERED: Once = Once::new();
    REGISTERED.call_once(|| {
        let registered = plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES);
        assert!(registered.is_ok(), "the embedded DejaVu Sans is a valid TrueType font");
    });
}

/// Writes `stem.png` and `stem.svg` of the figure.
fn write_png_and_svg(figure: &impl Figure, stem: &Path) -> anyhow::Result<()> {
    register_font();
    let size = figure.size();
    // Each file is drawn into a temporary file and renamed, so none is ever half-drawn.
    render_atomic(&with_suffix(stem, ".png"), |png| {
        render(figure, BitMapBackend::new(png, size).into_drawing_area(), png)
    })?;
    render_atomic(&with_suffix(stem, ".svg"), |svg| {
        render(figure, SVGBackend::new(svg, size).into_drawing_area(), svg)
    })
}

/// Appends the extension rather than replacing one, so a stem like "run.v2" keeps its dot.
fn with_suffix(stem: &Path, suffix: &str) -> PathBuf {
    let mut name = OsString::from(stem.as_os_str());
    name.push(suffix);
    name.into()
}

/// Draws the figure on one backend and flushes it to `path`.
fn render<DB: DrawingBackend>(
    figure: &impl Figure,
    root: DrawingArea<DB, Shift>,
    path: &Path,
) -> anyhow::Result<()> {
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("writing {}: {e}", path.display());
    root.fill(&WHITE).map_err(fail)?;
    figure.draw(&root).map_err(fail)?;
    root.present().map_err(fail)
}

/// Axis range of the values: 5% margin on linear axes, whole decades on log axes.
fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    match (lo <= hi, log) {
        (false, false) => 0.0..1.0,
        (false, true) => 1.0..10.0,
        (true, false) => {
            let pad = if hi > lo {
                0.05 * (hi - lo)
            } else if lo != 0.0 {
                0.05 * lo.abs()
            } else {
                1.0
            };
            (lo - pad)..(hi + pad)
        }
        (true, true) => {
            let lo = 10f64.powf(lo.log10().floor());
            let hi = 10f64.powf(hi.log10().ceil());
            lo..if hi > lo { hi } else { 10.0 * lo }
        }
    }
}

/// Tick formatter for an axis: resolution from the span on linear axes, from the value on log axes.
fn tick_formatter(range: &Range<f64>, log: bool) -> Box<dyn Fn(&f64) -> String> {
    if log {
        Box::new(|v| tick_label(*v, 0.01 * v.abs()))
    } else {
        let resolution = 0.1 * (range.end - range.start).abs();
        Box::new(move |v| tick_label(*v, resolution))
    }
}

/// Short tick text: enough significant digits to resolve `resolution`, no float noise such as
/// 0.30000000000000004, and scientific notation outside [1e-3, 1e5).
fn tick_label(v: f64, resolution: f64) -> String {
    // Ticks computed as lo + k*step land a few ulps off zero.
    if v == 0.0 || v.abs() <= 1e-9 * resolution {
        return "0".to_owned();
    }
    // The float-to-int cast saturates and maps NaN to 0, so the clamp bounds every case.
    let digits = ((v.abs().log10().floor() - resolution.log10().floor() + 2.0) as i32).clamp(1, 17);
    let rounded: f64 = format!("{v:.*e}", digits as usize - 1).parse().unwrap_or(v);
    if (1e-3..1e5).contains(&rounded.abs()) { format!("{rounded}") } else { format!("{rounded:e}") }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PNG_SIGNATURE: &[u8] = b"\x89PNG\r\n\x1a\n";

    fn assert_written(stem: &Path) -> (Vec<u8>, String) {
        let png = std::fs::read(with_suffix(stem, ".png")).expect("png written");
        let svg = std::fs::read_to_string(with_suffix(stem, ".svg")).expect("svg written");
        assert!(png.starts_with(PNG_SIGNATURE), "not a PNG: {}", stem.display());
        (png, svg)
    }

    #[test]
    fn line_charts_write_png_and_svg_with_labels() {
        let dir = tempfile::tempdir().unwrap();
        let h: Vec<f64> = (0..8).map(|i| 1e-4 * 2f64.powi(i)).collect();
        let log_series = [
            Series {
                label: "CSF error".into(),
                points: h.iter().map(|&h| (h, 3.0 * h * h)).collect(),
                style: SeriesStyle::LineAndMarkers,
            },
            Series {
                label: "second order".into(),
                points: h.iter().map(|&h| (h, h * h)).collect(),
                style: SeriesStyle::Dashed,
            },
        ];
        let linear_series = [
            Series {
                label: "kinetic energy".into(),
                points: (0..200).map(|i| (f64::from(i) * 1e-3, (f64::from(i) * 0.1).sin())).collect(),
                style: SeriesStyle::Line,
            },
            Series {
                label: "samples".into(),
                points: (0..20).map(|i| (f64::from(i) * 1e-2, (f64::from(i)).cos())).collect(),
                style: SeriesStyle::Markers,
            },
        ];
        for (name, series, log) in [("loglog", &log_series, true), ("linear", &linear_series, false)] {
            let stem = dir.path().join(name);
            LineChart { title: name, x_label: "h (m)", y_label: "error", series, log_x: log, log_y: log }
                .write(&stem)
                .unwrap();
            let (png, svg) = assert_written(&stem);
            assert!(png.len() > 5_000, "{name}.png is only {} bytes", png.len());
            for s in series {
                assert!(svg.contains(&s.label), "{name}.svg lacks label {}", s.label);
            }
        }
    }

    #[test]
    fn empty_and_nan_series_still_write_both_files() {
        let dir = tempfile::tempdir().unwrap();
        let series = [
            Series { label: "empty".into(), points: vec![], style: SeriesStyle::Line },
            Series {
                label: "bad".into(),
                points: vec![(f64::NAN, 1.0), (1.0, f64::NAN), (2.0, -1.0), (f64::INFINITY, 2.0), (3.0, 4.0)],
                style: SeriesStyle::Dashed,
            },
        ];
        for (i, (log_x, log_y)) in
            [(false, false), (true, false), (false, true), (true, true)].into_iter().enumerate()
        {
            for (j, series) in [&series[..1], &series[..]].into_iter().enumerate() {
                let stem = dir.path().join(format!("chart_{i}_{j}"));
                LineChart { title: "degenerate", x_label: "x", y_label: "y", series, log_x, log_y }
                    .write(&stem)
                    .unwrap();
                assert_written(&stem);
            }
        }
    }

    #[test]
    fn particle_maps_write_png_and_svg() {
        let dir = tempfile::tempdir().unwrap();
        let circle = |phase: f64| Particles {
            title: format!("t = {phase} s"),
            points: (0..300)
                .map(|i| {
                    let a = std::f64::consts::TAU * f64::from(i) / 300.0;
                    (1e-3 * a.cos(), 1e-3 * a.sin(), (a + phase).sin() * 1e3)
                })
                .collect(),
        };
        let panels = [circle(0.0), circle(1.0)];
        let stem = dir.path().join("maps");
        ParticleMaps {
            title: "curvature",
            panels: &panels,
            columns: 2,
            range: (-1e3, 1e3),
            value_label: "kappa R",
            marker_px: 4,
        }
        .write(&stem)
        .unwrap();
        let (_, svg) = assert_written(&stem);
        assert!(svg.contains("kappa R"));
        assert!(svg.contains("x (mm)"));
    }

    #[test]
    fn pareto_front_keeps_the_points_nothing_beats() {
        let point = |x: f64, y: f64| (x, y, format!("{x}"));
        let chart = ParetoChart {
            title: "front".into(),
            x_label: "wall (s)".into(),
            y_label: "error".into(),
            series: vec![
                LabelledSeries {
                    label: "A".into(),
                    points: vec![point(1.0, 5.0), point(4.0, 1.0), point(8.0, 2.0)],
                },
                LabelledSeries {
                    label: "B".into(),
                    points: vec![point(2.0, 3.0), point(3.0, 4.0), point(f64::NAN, 0.1), point(5.0, 0.0)],
                },
            ],
        };
        assert_eq!(chart.front(), vec![(1.0, 5.0), (2.0, 3.0), (4.0, 1.0)]);
        let dir = tempfile::tempdir().unwrap();
        let stem = dir.path().join("pareto");
        FigureGrid { title: "grid", panels: &[chart.clone(), chart], columns: 2 }.write(&stem).unwrap();
        let (_, svg) = assert_written(&stem);
        assert!(svg.contains("Pareto front") && svg.contains("grid"));
    }

    #[test]
    fn category_maps_write_png_and_svg_with_legend() {
        let dir = tempfile::tempdir().unwrap();
        let ticks = |n: usize| (0..n).map(|k| format!("v{k}")).collect::<Vec<_>>();
        let panels: Vec<CategoryPanel> = (0..3)
            .map(|p| CategoryPanel {
                title: format!("panel {p}"),
                cells: (0..6)
                    .map(|k| CategoryCell {
                        column: k % 3,
                        row: k / 3,
                        category: (k + p) % 3,
                        intensity: k as f64 / 5.0,
                        text: format!("{k} ms"),
                    })
                    .collect(),
            })
            .collect();
        let stem = dir.path().join("map");
        CategoryMap {
            title: "outcomes",
            x_label: "x axis",
            y_label: "y axis",
            x_ticks: &ticks(3),
            y_ticks: &ticks(2),
            categories: &[("ok", (0, 200, 0)), ("bad", (200, 0, 0)), ("odd", (0, 0, 200))],
            note: &["shade: time"],
            panels: &panels,
            columns: 2,
        }
        .write(&stem)
        .unwrap();
        let (_, svg) = assert_written(&stem);
        for text in ["panel 2", "v1", "odd", "shade: time", "x axis"] {
            assert!(svg.contains(text), "svg lacks {text}");
        }
    }
}
