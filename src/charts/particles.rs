//! Particle maps: panels of particles coloured by a value, sharing one extent and one colour
//! bar.

use super::{
    BAR_STRIP_PX, DESC_PX, FIGURE_TITLE_PX, FONT, Figure, LABEL_PX, PANEL_PX, PANEL_TITLE_PX, TITLE_PX,
    panel_grid, tick_formatter, write_png_and_svg,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;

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
