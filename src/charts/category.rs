//! Categorical maps: panels of cells over two discrete axes, coloured by category.

use super::{
    CHART_SIZE, DESC_PX, FIGURE_TITLE_PX, FONT, Figure, LABEL_PX, PANEL_TITLE_PX, TITLE_PX, panel_grid,
    write_png_and_svg,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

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
