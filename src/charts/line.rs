//! Line charts: several series (lines, markers, dashes) against shared linear or log axes.

use super::{
    CHART_SIZE, DESC_PX, FONT, Figure, LABEL_PX, PALETTE, TITLE_PX, axis_range, draw_legend, tick_formatter,
    write_png_and_svg,
};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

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
            draw_legend(&mut chart)?;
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
