//! Report charts drawn with plotters: line charts (linear or log axes), particle maps
//! coloured by a value, log-log scatters with a Pareto front, categorical maps, and grids of
//! any of them, each written as a PNG and an SVG from one drawing routine. Text is set in
//! DejaVu Sans, embedded in the binary (`fonts/`, Bitstream Vera licence beside it).

use std::ffi::OsString;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Once;

use crate::output::render_atomic;
use anyhow::anyhow;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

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
        let (rows, columns) = panel_grid(self.panels.len(), self.columns);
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
        for (area, panel) in
            grid.split_evenly(panel_grid(self.panels.len(), self.columns)).iter().zip(self.panels)
        {
            self.draw_panel(area, panel, &extent, centre, range)?;
        }
        self.draw_colour_bar(&bar, range)
    }
}

/// A series of points with a text label each, for [`ParetoChart`].
#[derive(Debug, Clone)]
pub struct LabelledSeries {
    pub label: String,
    /// (x, y, label of the point).
    pub points: Vec<(f64, f64, String)>,
}

/// A log-log scatter of labelled points, one colour per series, with the Pareto front of all
/// series together: the step line of the lowest y reached at or below each x.
#[derive(Debug, Clone)]
pub struct ParetoChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<LabelledSeries>,
}

impl ParetoChart {
    /// Writes `stem.png` and `stem.svg`.
    pub fn write(&self, stem: &Path) -> anyhow::Result<()> {
        write_png_and_svg(self, stem)
    }

    /// The points that nothing beats on both axes, in increasing x (positive, finite only).
    pub fn front(&self) -> Vec<(f64, f64)> {
        let mut points: Vec<(f64, f64)> = self.positive_points().map(|(x, y, _)| (x, y)).collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let mut front: Vec<(f64, f64)> = Vec::new();
        for p in points {
            if front.last().is_none_or(|last| p.1 < last.1) {
                front.push(p);
            }
        }
        front
    }

    fn positive_points(&self) -> impl Iterator<Item = (f64, f64, &str)> + '_ {
        let shown = |v: f64| v.is_finite() && v > 0.0;
        self.series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(move |(x, y, _)| shown(*x) && shown(*y))
            .map(|(x, y, l)| (*x, *y, l.as_str()))
    }
}

impl Figure for ParetoChart {
    fn size(&self) -> (u32, u32) {
        CHART_SIZE
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        // Room right of the largest x for its point's label.
        let x = axis_range(self.positive_points().flat_map(|p| [p.0 / 1.5, 3.0 * p.0]), true);
        let y = axis_range(self.positive_points().map(|p| p.1), true);
        let (x_fmt, y_fmt) = (tick_formatter(&x, true), tick_formatter(&y, true));
        let x_end = x.end;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, (FONT, TITLE_PX))
            .margin(15)
            .x_label_area_size(55)
            .y_label_area_size(90)
            .build_cartesian_2d(x.log_scale(), y.log_scale())?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .label_style((FONT, LABEL_PX))
            .axis_desc_style((FONT, DESC_PX))
            .x_label_formatter(&*x_fmt)
            .y_label_formatter(&*y_fmt)
            .max_light_lines(4)
            .draw()?;
        let front = self.front();
        if let Some(&(_, last)) = front.last() {
            // Each front point holds its error until the next, cheaper-to-beat one: a step line.
            let mut steps = Vec::new();
            for (k, &(px, py)) in front.iter().enumerate() {
                if k > 0 {
                    steps.push((px, front[k - 1].1));
                }
                steps.push((px, py));
            }
            steps.push((x_end, last));
            let line = BLACK.mix(0.6).stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(steps, 8, 5, line))?
                .label("Pareto front")
                .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 7, 4, line));
        }
        let shown = |v: f64| v.is_finite() && v > 0.0;
        for (i, series) in self.series.iter().enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            chart
                .draw_series(series.points.iter().filter(|p| shown(p.0) && shown(p.1)).map(
                    |(px, py, label)| {
                        EmptyElement::at((*px, *py))
                            + Circle::new((0, 0), 5, colour.filled())
                            + Text::new(label.clone(), (7, -18), (FONT, LABEL_PX))
                    },
                ))?
                .label(series.label.as_str())
                .legend(move |(x, y)| Circle::new((x + 12, y), 5, colour.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FONT, LABEL_PX))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK.mix(0.5))
            .draw()?;
        Ok(())
    }
}

/// One cell of a [`CategoryMap`] panel.
#[derive(Debug, Clone)]
pub struct CategoryCell {
    pub column: usize,
    pub row: usize,
    /// Index into the map's categories.
    pub category: usize,
    /// 1 draws the category's colour, 0 white; between, a mix.
    pub intensity: f64,
    /// Written in the cell.
    pub text: String,
}

/// One panel of a [`CategoryMap`].
#[derive(Debug, Clone)]
pub struct CategoryPanel {
    pub title: String,
    pub cells: Vec<CategoryCell>,
}

/// Panels of cells over two discrete axes, each cell coloured by its category and shaded by
/// its intensity, with a legend of the categories beside them.
pub struct CategoryMap<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// Names of the columns and rows, left to right and bottom to top.
    pub x_ticks: &'a [String],
    pub y_ticks: &'a [String],
    /// Name and colour (RGB) of each category.
    pub categories: &'a [(&'a str, (u8, u8, u8))],
    /// Lines under the legend, e.g. what the shade means.
    pub note: &'a [&'a str],
    pub panels: &'a [CategoryPanel],
    pub columns: usize,
}

/// Panel grid (rows, columns) for `panels` panels in at most `columns` columns; at least one
/// cell, so an empty figure still has a layout.
fn panel_grid(panels: usize, columns: usize) -> (usize, usize) {
    let columns = columns.clamp(1, panels.max(1));
    (panels.div_ceil(columns).max(1), columns)
}

/// Width of the legend strip right of a category map's panels.
const LEGEND_STRIP_PX: u32 = 260;

impl CategoryMap<'_> {
    /// Writes `stem.png` and `stem.svg`.
    pub fn write(&self, stem: &Path) -> anyhow::Result<()> {
        write_png_and_svg(self, stem)
    }

    fn draw_panel<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        panel: &CategoryPanel,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let (nx, ny) = (self.x_ticks.len().max(1), self.y_ticks.len().max(1));
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, (FONT, PANEL_TITLE_PX))
            .margin(15)
            .x_label_area_size(60)
            .y_label_area_size(110)
            .build_cartesian_2d(0.0..nx as f64, 0.0..ny as f64)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(0)
            .y_labels(0)
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .axis_desc_style((FONT, DESC_PX))
            .draw()?;
        // The axis values name the cell centres; plotters' numeric ticks would fall between.
        let (base_x, base_y) = area.get_base_pixel();
        let tick = |h: HPos, v: VPos| TextStyle::from((FONT, LABEL_PX)).pos(Pos::new(h, v));
        for (k, name) in self.x_ticks.iter().enumerate() {
            let (px, py) = chart.backend_coord(&(k as f64 + 0.5, 0.0));
            area.draw(&Text::new(
                name.clone(),
                (px - base_x, py - base_y + 8),
                tick(HPos::Center, VPos::Top),
            ))?;
        }
        for (k, name) in self.y_ticks.iter().enumerate() {
            let (px, py) = chart.backend_coord(&(0.0, k as f64 + 0.5));
            area.draw(&Text::new(
                name.clone(),
                (px - base_x - 8, py - base_y),
                tick(HPos::Right, VPos::Center),
            ))?;
        }
        let centred = tick(HPos::Center, VPos::Center);
        for cell in &panel.cells {
            let (r, g, b) = self.categories.get(cell.category).map_or((255, 255, 255), |c| c.1);
            let colour = faded(RGBColor(r, g, b), cell.intensity);
            let (x, y) = (cell.column as f64, cell.row as f64);
            chart.draw_series([
                Rectangle::new([(x, y), (x + 1.0, y + 1.0)], colour.filled()),
                Rectangle::new([(x, y), (x + 1.0, y + 1.0)], WHITE.stroke_width(2)),
            ])?;
            chart.draw_series(std::iter::once(Text::new(
                cell.text.clone(),
                (x + 0.5, y + 0.5),
                centred.clone(),
            )))?;
        }
        Ok(())
    }

    fn draw_legend<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        const ROW_PX: i32 = 30;
        let mut y = 80;
        for (name, (r, g, b)) in self.categories {
            area.draw(&Rectangle::new([(15, y), (41, y + 20)], RGBColor(*r, *g, *b).filled()))?;
            area.draw(&Text::new(name.to_string(), (50, y + 2), (FONT, LABEL_PX)))?;
            y += ROW_PX;
        }
        y += ROW_PX / 2;
        for line in self.note {
            area.draw(&Text::new(line.to_string(), (15, y), (FONT, LABEL_PX)))?;
            y += ROW_PX * 2 / 3;
        }
        Ok(())
    }
}

/// `colour` mixed with white: intensity 1 is the colour, 0 white.
fn faded(colour: RGBColor, intensity: f64) -> RGBColor {
    let t = if intensity.is_finite() { intensity.clamp(0.0, 1.0) } else { 1.0 };
    let mix = |c: u8| (255.0 - (255.0 - f64::from(c)) * t).round() as u8;
    RGBColor(mix(colour.0), mix(colour.1), mix(colour.2))
}

impl Figure for CategoryMap<'_> {
    fn size(&self) -> (u32, u32) {
        let (rows, columns) = panel_grid(self.panels.len(), self.columns);
        let px = |n: usize, each: u32, extra: u32| {
            u32::try_from(n).unwrap_or(u32::MAX).saturating_mul(each).saturating_add(extra)
        };
        (px(columns, CHART_SIZE.0 * 2 / 3, LEGEND_STRIP_PX), px(rows, CHART_SIZE.1, FIGURE_TITLE_PX))
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let body = root.titled(self.title, (FONT, TITLE_PX))?;
        let (width, _) = body.dim_in_pixel();
        let (grid, legend) = body.split_horizontally(width.saturating_sub(LEGEND_STRIP_PX));
        for (area, panel) in
            grid.split_evenly(panel_grid(self.panels.len(), self.columns)).iter().zip(self.panels)
        {
            self.draw_panel(area, panel)?;
        }
        self.draw_legend(&legend)
    }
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
