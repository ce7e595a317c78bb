//! Report charts drawn with plotters: line charts (linear or log axes) and particle maps
//! coloured by a value, each written as a PNG and an SVG from one drawing routine.

use std::ffi::OsString;
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::output::render_atomic;
use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::element::DashedPathElement;
use plotters::prelude::*;

const FONT: &str = "sans-serif";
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

/// One line (and/or marker) series.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: SeriesStyle,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesStyle {
    Line,
    Markers,
    LineAndMarkers,
    Dashed,
}

/// A chart of several series against shared x and y axes.
pub struct LineChart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: &'a [Series],
    pub log_x: bool,
    pub log_y: bool,
}

impl LineChart<'_> {
    /// Writes `stem.png` and `stem.svg` with axis ranges taken from the finite data.
    pub fn write(&self, stem: &Path) -> anyhow::Result<()> {
        write_png_and_svg(self, stem)
    }

    /// Draws the chart on prepared axes; generic because linear and log axes are different types.
    fn draw_on<DB, X, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        data: &[Vec<(f64, f64)>],
        (x, x_fmt): (X, &dyn Fn(&f64) -> String),
        (y, y_fmt): (Y, &dyn Fn(&f64) -> String),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, (FONT, TITLE_PX))
            .margin(15)
            .x_label_area_size(55)
            .y_label_area_size(90)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .label_style((FONT, LABEL_PX))
            .axis_desc_style((FONT, DESC_PX))
            .x_label_formatter(x_fmt)
            .y_label_formatter(y_fmt)
            // Plotters' default of 10 light lines per tick makes a dense grid that hides thin lines.
            .max_light_lines(4)
            .draw()?;
        for (i, (series, points)) in self.series.iter().zip(data).enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            let line = colour.stroke_width(2);
            let points = points.iter().copied();
            // Legend samples sit in the 30 px glyph area whose left middle is (x, y).
            let anno = match series.style {
                SeriesStyle::Line => chart
                    .draw_series(LineSeries::new(points, line))?
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], line)),
                SeriesStyle::Markers => chart
                    .draw_series(points.map(|p| Circle::new(p, 4, colour.filled())))?
                    .legend(move |(x, y)| Circle::new((x + 12, y), 4, colour.filled())),
                SeriesStyle::LineAndMarkers => chart
                    .draw_series(LineSeries::new(points, colour.filled().stroke_width(2)).point_size(4))?
                    .legend(move |(x, y)| {
                        EmptyElement::at((x, y))
                            + PathElement::new(vec![(0, 0), (24, 0)], line)
                            + Circle::new((12, 0), 4, colour.filled())
                    }),
                SeriesStyle::Dashed => chart
                    .draw_series(DashedLineSeries::new(points, 10, 6, line))?
                    .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 7, 4, line)),
            };
            anno.label(series.label.as_str());
        }
        if self.series.iter().any(|s| !s.label.is_empty()) {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font((FONT, LABEL_PX))
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK.mix(0.5))
                .draw()?;
        }
        Ok(())
    }
}

impl Figure for LineChart<'_> {
    fn size(&self) -> (u32, u32) {
        CHART_SIZE
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let shown = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
        let data: Vec<Vec<(f64, f64)>> = self
            .series
            .iter()
            .map(|s| {
                s.points
                    .iter()
                    .copied()
                    .filter(|&(x, y)| shown(x, self.log_x) && shown(y, self.log_y))
                    .collect()
            })
            .collect();
        let x = axis_range(data.iter().flatten().map(|p| p.0), self.log_x);
        let y = axis_range(data.iter().flatten().map(|p| p.1), self.log_y);
        let x_fmt = tick_formatter(&x, self.log_x);
        let y_fmt = tick_formatter(&y, self.log_y);
        match (self.log_x, self.log_y) {
            (false, false) => self.draw_on(root, &data, (x, &*x_fmt), (y, &*y_fmt)),
            (true, false) => self.draw_on(root, &data, (x.log_scale(), &*x_fmt), (y, &*y_fmt)),
            (false, true) => self.draw_on(root, &data, (x, &*x_fmt), (y.log_scale(), &*y_fmt)),
            (true, true) => self.draw_on(root, &data, (x.log_scale(), &*x_fmt), (y.log_scale(), &*y_fmt)),
        }
    }
}

/// Particles drawn as filled circles coloured by a value.
#[derive(Debug, Clone)]
pub struct Particles {
    pub title: String,
    /// (x, y, value) in data units (metres); value mapped to colour.
    pub points: Vec<(f64, f64, f64)>,
}

/// A grid of particle panels sharing one extent and one colour scale.
pub struct ParticleMaps<'a> {
    pub title: &'a str,
    /// One panel per entry, laid out in a grid with at most `columns` panels per row.
    pub panels: &'a [Particles],
    pub columns: usize,
    /// Value range of the colour scale (fixed, the same for all panels); values outside are clamped.
    pub range: (f64, f64),
    /// Name of the coloured quantity, shown beside the colour bar, e.g. "kappa R".
    pub value_label: &'a str,
    /// Marker radius in pixels.
    pub marker_px: u32,
}

impl ParticleMaps<'_> {
    /// Writes `stem.png` and `stem.svg`: square panels in millimetres and a shared colour bar.
    pub fn write(&self, stem: &Path) -> anyhow::Result<()> {
        write_png_and_svg(self, stem)
    }

    /// Panel grid as (rows, columns), at least one cell so an empty figure still has a layout.
    fn grid(&self) -> (usize, usize) {
        let columns = self.columns.clamp(1, self.panels.len().max(1));
        (self.panels.len().div_ceil(columns).max(1), columns)
    }

    /// Draws one panel with a square plotting area so that equal data spans get equal pixels.
    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &Particles,
        extent: &Range<f64>,
        (x0, y0): (f64, f64),
        (lo, hi): (f64, f64),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        const LEFT_PX: u32 = 75;
        const BOTTOM_PX: u32 = 60;
        const PAD_PX: u32 = 15;
        let body = area.titled(&panel.title, (FONT, PANEL_TITLE_PX))?;
        let (w, h) = body.dim_in_pixel();
        let free_w = w.saturating_sub(LEFT_PX + 2 * PAD_PX);
        let free_h = h.saturating_sub(BOTTOM_PX + 2 * PAD_PX);
        let side = free_w.min(free_h);
        let (extra_w, extra_h) = (free_w - side, free_h - side);
        let x = (x0 + extent.start)..(x0 + extent.end);
        let y = (y0 + extent.start)..(y0 + extent.end);
        let fmt = tick_formatter(extent, false);
        let mut chart = ChartBuilder::on(&body)
            .margin_left(PAD_PX + extra_w / 2)
            .margin_right(PAD_PX + extra_w - extra_w / 2)
            .margin_top(PAD_PX + extra_h / 2)
            .margin_bottom(PAD_PX + extra_h - extra_h / 2)
            .x_label_area_size(BOTTOM_PX)
            .y_label_area_size(LEFT_PX)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc("x (mm)")
            .y_desc("y (mm)")
            .label_style((FONT, LABEL_PX))
            .axis_desc_style((FONT, DESC_PX))
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .max_light_lines(0)
            .draw()?;
        chart.draw_series(finite_points(panel).map(|(px, py, v)| {
            let colour = ViridisRGB::get_color_normalized(v, lo, hi);
            Circle::new((px * 1e3, py * 1e3), self.marker_px, colour.filled())
        }))?;
        Ok(())
    }

    /// Draws the vertical colour bar over `lo..hi` with its ticks and the value label on the right.
    fn draw_colour_bar<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        (lo, hi): (f64, f64),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        const STEPS: u32 = 256;
        let mut chart = ChartBuilder::on(area)
            .margin_top(50)
            .margin_bottom(80)
            .margin_left(10)
            .margin_right(10)
            .right_y_label_area_size(105)
            .build_cartesian_2d(0.0..1.0, lo..hi)?;
        let fmt = tick_formatter(&(lo..hi), false);
        chart
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(self.value_label)
            .label_style((FONT, LABEL_PX))
            .axis_desc_style((FONT, DESC_PX))
            .y_label_formatter(&fmt)
            .draw()?;
        let at = |i: u32| lo + (hi - lo) * f64::from(i) / f64::from(STEPS);
        chart.draw_series((0..STEPS).map(|i| {
            let colour = ViridisRGB::get_color_normalized(0.5 * (at(i) + at(i + 1)), lo, hi);
            Rectangle::new([(0.0, at(i)), (1.0, at(i + 1))], colour.filled())
        }))?;
        chart.draw_series(std::iter::once(Rectangle::new([(0.0, lo), (1.0, hi)], BLACK.stroke_width(1))))?;
        Ok(())
    }
}

impl Figure for ParticleMaps<'_> {
    fn size(&self) -> (u32, u32) {
        let (rows, columns) = self.grid();
        let px = |n: usize, extra: u32| {
            u32::try_from(n).unwrap_or(u32::MAX).saturating_mul(PANEL_PX).saturating_add(extra)
        };
        (px(columns, BAR_STRIP_PX), px(rows, FIGURE_TITLE_PX))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let range = colour_range(self.range);
        let (centre, extent) = square_extent_mm(self.panels);
        let body = root.titled(self.title, (FONT, TITLE_PX))?;
        let (width, _) = body.dim_in_pixel();
        let (grid, bar) = body.split_horizontally(width.saturating_sub(BAR_STRIP_PX));
        for (area, panel) in grid.split_evenly(self.grid()).iter().zip(self.panels) {
            self.draw_panel(area, panel, &extent, centre, range)?;
        }
        self.draw_colour_bar(&bar, range)
    }
}

/// A chart that can be drawn on any plotters backend, so PNG and SVG share one routine.
trait Figure {
    /// Canvas size in pixels.
    fn size(&self) -> (u32, u32);
    /// Draws the whole figure on a white root area.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>;
}

/// Writes `stem.png` and `stem.svg` of the figure.
fn write_png_and_svg(figure: &impl Figure, stem: &Path) -> anyhow::Result<()> {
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

/// Points whose position and value are all finite.
fn finite_points(panel: &Particles) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
    panel.points.iter().copied().filter(|(x, y, v)| x.is_finite() && y.is_finite() && v.is_finite())
}

/// Centre (mm) and the square offset range (mm) around it covering all panels' points plus 5% per side.
fn square_extent_mm(panels: &[Particles]) -> ((f64, f64), Range<f64>) {
    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (x, y, _) in panels.iter().flat_map(finite_points) {
        (x_lo, x_hi, y_lo, y_hi) = (x_lo.min(x), x_hi.max(x), y_lo.min(y), y_hi.max(y));
    }
    if x_lo > x_hi {
        return ((0.0, 0.0), -1.0..1.0);
    }
    let half = 0.5e3 * 1.1 * (x_hi - x_lo).max(y_hi - y_lo);
    // A single particle has no span; show one millimetre around it.
    let half = if half > 0.0 { half } else { 1.0 };
    ((0.5e3 * (x_lo + x_hi), 0.5e3 * (y_lo + y_hi)), -half..half)
}

/// Colour scale range made usable: ordered, finite and of non-zero width.
fn colour_range((a, b): (f64, f64)) -> (f64, f64) {
    if !(a.is_finite() && b.is_finite()) {
        (0.0, 1.0)
    } else if a == b {
        (a - 0.5, a + 0.5)
    } else {
        (a.min(b), a.max(b))
    }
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
}
