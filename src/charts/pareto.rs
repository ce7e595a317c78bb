//! Log-log scatters of labelled points with the Pareto front of all series.

use super::{
    CHART_SIZE, DESC_PX, FONT, Figure, LABEL_PX, PALETTE, TITLE_PX, axis_range, draw_legend, tick_formatter,
    write_png_and_svg,
};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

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
        draw_legend(&mut chart)
    }
}
