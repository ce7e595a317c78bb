//! The report's figures (PNG and SVG) from its results and the cases' records, each returned
//! as the markdown lines that show it.

use super::CaseRun;
use super::bodies::{self, BODY_SCENES};
use super::case::{Role, Technique};
use super::liquids::{LiquidKind, LiquidRow, LiquidsResults, configuration};
use super::plan::PAPER_WORST_DENSITY_TIME;
use super::results::Results;
use super::walls::{self, WallCase};
use crate::analysis::rayleigh_period;
use crate::analysis::sessile;
use crate::charts::{
    CategoryCell, CategoryMap, CategoryPanel, LineChart, ParticleMaps, Particles, Series, SeriesStyle,
};
use crate::report::case::ring;
use crate::run::Snapshot;
use crate::sweep::charts::{OUTCOMES, milliseconds, outcome_category};
use anyhow::Result;
use droplet_systems::surface_tension::{csf, iif};
use std::path::Path;

/// The markdown of each figure, for the section that shows it.
pub(super) struct Figures {
    pub static_curvature: String,
    pub rx: String,
    pub decay: String,
    /// Quarter-period snapshots of the coarsest and, with three or more resolutions, the finest N.
    pub snapshots: String,
    pub density: String,
    pub clumping: String,
    pub convergence: String,
    /// The Liquids section's damping error against Oh, and its stability map.
    pub liquids_damping: String,
    pub liquids_map: String,
    /// The Bodies section's shapes, by scene.
    pub bodies: Vec<(&'static str, String)>,
    /// The Walls section's: the tank's pressure, the sessile drops against their caps, the
    /// spreading drop's base, the impacts' spreading factors and the impact's shapes.
    pub walls: WallFigures,
}

#[derive(Default)]
pub(super) struct WallFigures {
    pub tank: String,
    pub sessile: String,
    pub spreading: String,
    pub impact: String,
    pub impact_shapes: String,
}

/// Writes a figure with `draw` and returns its markdown image line.
fn figure(out: &Path, stem: &str, caption: &str, draw: impl FnOnce(&Path) -> Result<()>) -> Result<String> {
    draw(&out.join(stem))?;
    Ok(format!("![{caption}]({stem}.png)\n\n*{caption}* ([SVG]({stem}.svg))\n\n"))
}

/// "CSF N=1261", the label of a case in legends and panel titles.
fn label(run: &CaseRun) -> String {
    format!("{} N={}", run.result.model(), run.result.particles)
}

/// Draws every figure into `out`.
pub(super) fn draw(
    out: &Path,
    results: &Results,
    statics: &[&CaseRun],
    oscillating: &[&CaseRun],
    bodies: &[&CaseRun],
    walls: &[&CaseRun],
) -> Result<Figures> {
    Ok(Figures {
        static_curvature: static_curvature(out, statics)?,
        rx: rx(out, oscillating)?,
        decay: decay(out, oscillating)?,
        snapshots: snapshots(out, oscillating)?,
        density: density(out, oscillating)?,
        clumping: clumping(out, results)?,
        convergence: convergence(out, results)?,
        liquids_damping: liquids_damping(out, &results.liquids)?,
        liquids_map: if results.liquids.map.is_empty() {
            String::new()
        } else {
            liquids_map(out, &results.liquids)?
        },
        bodies: body_shapes(out, bodies)?,
        walls: wall_figures(out, walls)?,
    })
}

/// A figure of `series` against linear axes, returned as [`figure`] returns it.
fn linear_chart(
    out: &Path,
    stem: &str,
    caption: &str,
    labels: [&str; 3],
    series: &[Series],
) -> Result<String> {
    let [title, x_label, y_label] = labels;
    figure(out, stem, caption, |stem| {
        LineChart { title, x_label, y_label, series, log_x: false, log_y: false }.write(stem)
    })
}

/// The run of `runs` with the most particles.
fn finest(runs: Vec<&CaseRun>) -> Option<&CaseRun> {
    runs.into_iter().max_by_key(|r| r.result.particles)
}

/// The Walls section's figures, each from the runs it needs (empty where none ran).
fn wall_figures(out: &Path, runs: &[&CaseRun]) -> Result<WallFigures> {
    let of = |pick: &dyn Fn(&WallCase) -> bool| -> Vec<&CaseRun> {
        runs.iter().copied().filter(|r| matches!(&r.result.role, Role::Wall(w) if pick(w))).collect()
    };
    let mut f = WallFigures::default();
    if let Some(tank) = finest(of(&|w| *w == WallCase::Tank)) {
        f.tank = tank_pressure(out, tank)?;
    }
    let mut sessile = Vec::new();
    for angle in walls::ANGLES {
        sessile.extend(finest(of(&|w| *w == WallCase::Sessile { angle, release: None })));
    }
    if !sessile.is_empty() {
        f.sessile = sessile_shapes(out, &sessile)?;
    }
    if let Some(run) = finest(of(&|w| *w == WallCase::Spreading)) {
        f.spreading = spreading_base(out, run)?;
    }
    let impacts = of(&|w| matches!(w, WallCase::Impact { .. }));
    if !impacts.is_empty() {
        f.impact = impact_spread(out, &impacts)?;
    }
    if let Some(run) = impacts.iter().find(|r| r.result.role == Role::Wall(WallCase::Impact { speed: 1.0 })) {
        f.impact_shapes = impact_shapes(out, run)?;
    }
    Ok(f)
}

/// The tank's pressure against height at its last snapshot, and rho g (H - y).
fn tank_pressure(out: &Path, run: &CaseRun) -> Result<String> {
    let Some(last) = run.record.snapshots.last() else { return Ok(String::new()) };
    let scene = &run.result.scene;
    let g = scene.body_force.map_or(0.0, |g| g.length());
    let x: Vec<_> = last.particles.iter().map(|p| p.x).collect();
    let p: Vec<f64> = last.particles.iter().map(|p| p.pressure).collect();
    let dx = scene.geometry.spacing();
    let Some(pool) = crate::analysis::walls::pool(&x, &p, dx, crate::scene::bodies::ROW * dx) else {
        return Ok(String::new());
    };
    let rho_g = scene.fluid.density * g;
    let series = [
        Series {
            label: format!("particles, N={}", run.result.particles),
            points: last.particles.iter().map(|q| (1e3 * q.x.y, q.pressure)).collect(),
            style: SeriesStyle::Markers,
        },
        Series {
            label: "ρ g (H - y)".into(),
            points: vec![(0.0, rho_g * pool.height), (1e3 * pool.height, 0.0)],
            style: SeriesStyle::Dashed,
        },
    ];
    let caption = format!("The tank at rest at {:.0} ms: pressure against height", 1e3 * last.time);
    linear_chart(out, "fig_walls_tank", &caption, ["Tank at rest", "y (mm)", "p (Pa)"], &series)
}

/// The sessile drops at their last snapshot (0) and the exact cap of each one's area (1).
fn sessile_shapes(out: &Path, runs: &[&CaseRun]) -> Result<String> {
    let mut panels = Vec::new();
    for run in runs {
        let (Some(last), Some(drop)) = (run.record.snapshots.last(), run.record.drops.last()) else {
            continue;
        };
        let scene = &run.result.scene;
        let angle = scene.walls.first().map_or(f64::NAN, |w| w.contact_angle);
        let mut points: Vec<(f64, f64, f64)> = last.particles.iter().map(|p| (p.x.x, p.x.y, 0.0)).collect();
        if let Ok(cap) = sessile::cap(drop.area, angle.to_radians(), scene.fluid.surface_tension) {
            let (radius, theta) = (1.0 / cap.apex_curvature, angle.to_radians());
            let centre = glam::DVec2::new(drop.x, -radius * theta.cos());
            points.extend((0..=400).map(|k| {
                let phi = std::f64::consts::FRAC_PI_2 + theta * (f64::from(k) / 200.0 - 1.0);
                let q = centre + radius * glam::DVec2::from_angle(phi);
                (q.x, q.y, 1.0)
            }));
        }
        panels.push(Particles {
            title: format!("{angle}°, N={} t={:.0} ms", run.result.particles, 1e3 * last.time),
            points,
        });
    }
    let caption = "The sessile drops without gravity at their end: particles (0) and the exact cap of each drop's area at the wall's angle (1)";
    figure(out, "fig_walls_sessile", caption, |stem| {
        ParticleMaps {
            title: "Sessile drops and their caps",
            panels: &panels,
            columns: panels.len().min(3),
            range: (0.0, 1.0),
            value_label: "0 particle, 1 exact cap",
            marker_px: 2,
        }
        .write(stem)
    })
}

/// The spreading drop's wetted width and fitted base against the exact cap's base.
fn spreading_base(out: &Path, run: &CaseRun) -> Result<String> {
    let rows: Vec<_> = run.record.drops.iter().filter(|d| d.drop == 0).collect();
    let Some(last) = rows.last() else { return Ok(String::new()) };
    let scene = &run.result.scene;
    let angle = scene.walls.first().map_or(f64::NAN, |w| w.contact_angle);
    let Ok(cap) = sessile::cap(last.area, angle.to_radians(), scene.fluid.surface_tension) else {
        return Ok(String::new());
    };
    let series_of = |label: &str, f: &dyn Fn(&crate::analysis::drops::Drop) -> Option<f64>| Series {
        label: label.into(),
        points: rows.iter().filter_map(|d| Some((1e3 * d.time, f(d)? / cap.base_width))).collect(),
        style: SeriesStyle::Line,
    };
    let series = [
        series_of("wetted width", &|d| d.wetted_width),
        series_of("base of the fitted circles", &|d| d.base_width),
    ];
    let caption = format!(
        "The drop placed at 90° on a {angle}° wall (N={}): its base against the exact cap's (the fitted circles mean nothing until the block's corners have rounded)",
        run.result.particles
    );
    linear_chart(out, "fig_walls_spreading", &caption, ["Spreading", "t (ms)", "base / cap's base"], &series)
}

/// The impacts' spreading factor, wetted width over D, against time.
fn impact_spread(out: &Path, runs: &[&CaseRun]) -> Result<String> {
    let series: Vec<Series> = runs
        .iter()
        .filter_map(|r| {
            r.record.drops.first()?;
            let (d, weber, _) = walls::impact_numbers(&r.result.scene, &r.record.drops);
            Some(Series {
                label: format!("We = {weber:.1}"),
                points: crate::analysis::walls::spreading(&r.record.drops, d)
                    .into_iter()
                    .map(|(t, b)| (1e3 * t, b))
                    .collect(),
                style: SeriesStyle::Line,
            })
        })
        .collect();
    let caption = "The drop's impact: spreading factor, its wetted width over its diameter, against time";
    linear_chart(out, "fig_walls_impact", caption, ["Impact", "t (ms)", "wetted width / D"], &series)
}

/// The impact at the scene's speed at each snapshot, coloured by speed over the impact speed.
fn impact_shapes(out: &Path, run: &CaseRun) -> Result<String> {
    let u = run.result.scene.geometry.speed_differences();
    let panels: Vec<Particles> = run
        .record
        .snapshots
        .iter()
        .map(|s| Particles {
            title: format!("t={:.1} ms", 1e3 * s.time),
            points: s.particles.iter().map(|p| (p.x.x, p.x.y, p.v.length() / u)).collect(),
        })
        .collect();
    let caption =
        format!("The impact at U = {u} m/s (N={}): the particles coloured by |v|/U", run.result.particles);
    figure(out, "fig_walls_impact_shapes", &caption, |stem| {
        ParticleMaps {
            title: "Impact",
            panels: &panels,
            columns: panels.len().min(3),
            range: (0.0, 1.5),
            value_label: "|v| / U",
            marker_px: 1,
        }
        .write(stem)
    })
}

/// The Bodies section's figures, one per scene: the finest CSF run at the scene's speeds at its
/// start and end, and IIF at its end, coloured by drop.
fn body_shapes(out: &Path, runs: &[&CaseRun]) -> Result<Vec<(&'static str, String)>> {
    let mut figures = Vec::new();
    for b in &BODY_SCENES {
        let of = |model: &str| {
            runs.iter()
                .filter(|r| {
                    r.result.role == Role::Body { scene: b.name, speed: 1.0 } && r.result.model() == model
                })
                .max_by_key(|r| r.result.particles)
        };
        let mut panels = Vec::new();
        for (run, snaps) in [(of(csf::LABEL), true), (of(iif::LABEL), false)] {
            let Some(run) = run else { continue };
            let shown = bodies::shown(&run.record);
            let shown = if snaps { shown } else { shown.into_iter().skip(1).collect() };
            for snap in shown {
                panels.push(Particles {
                    title: format!("{} t={:.2} ms", label(run), 1e3 * snap.time),
                    points: snap.particles.iter().map(|p| (p.x.x, p.x.y, p.drop as f64)).collect(),
                });
            }
        }
        if panels.is_empty() {
            continue;
        }
        let stem = format!("fig_bodies_{}", b.name);
        let caption =
            format!("{}: the particles at the start and end, coloured by drop (0 the largest)", b.label);
        let md = figure(out, &stem, &caption, |stem| {
            ParticleMaps {
                title: b.label,
                panels: &panels,
                columns: panels.len(),
                range: (0.0, 3.0),
                value_label: "drop",
                marker_px: 2,
            }
            .write(stem)
        })?;
        figures.push((b.name, md));
    }
    Ok(figures)
}

/// Figure 2: the settled static droplets coloured by kappa R.
fn static_curvature(out: &Path, statics: &[&CaseRun]) -> Result<String> {
    let panels: Vec<Particles> = statics
        .iter()
        .filter_map(|c| {
            let snap = c.record.snapshots.last()?;
            let radius = ring(&c.result.scene).radius;
            Some(Particles {
                title: format!("{} N = {}", c.result.model(), c.result.particles),
                points: snap.particles.iter().map(|p| (p.x.x, p.x.y, p.curvature * radius)).collect(),
            })
        })
        .collect();
    let columns = panels.len().div_ceil(2).max(1);
    figure(
        out,
        "fig2_static_curvature",
        "Figure 2: settled static droplets, surface particles coloured by κR (interior particles carry no curvature: 0)",
        |stem| {
            ParticleMaps {
                title: "Static droplet: curvature kappa R",
                panels: &panels,
                columns,
                range: (0.0, 2.0),
                value_label: "kappa R",
                marker_px: 4,
            }
            .write(stem)
        },
    )
}

/// Figure 3: r_x(t) of every oscillating case.
fn rx(out: &Path, oscillating: &[&CaseRun]) -> Result<String> {
    let series: Vec<Series> = oscillating
        .iter()
        .map(|c| Series {
            label: label(c),
            points: c.record.samples.iter().map(|s| (s.time, 1e3 * s.r_x)).collect(),
            style: SeriesStyle::Line,
        })
        .collect();
    figure(out, "fig3_rx", "Figure 3: equatorial radius r_x(t)", |stem| {
        LineChart {
            title: "Equatorial radius r_x",
            x_label: "t (s)",
            y_label: "r_x (mm)",
            series: &series,
            log_x: false,
            log_y: false,
        }
        .write(stem)
    })
}

/// Figure 6: decay of the mode-2 maxima on a log scale, ln(A_k / A_0), against the viscous
/// rate; slopes are the decay rates.
fn decay(out: &Path, oscillating: &[&CaseRun]) -> Result<String> {
    let mut series = Vec::new();
    let mut theory_rate = f64::NAN;
    for c in oscillating.iter().filter(|c| c.result.model() == csf::LABEL) {
        let Some(o) = c.result.oscillation.as_ref() else { continue };
        let Some(m) = o.mode2.as_ref() else { continue };
        let a0 = m.peaks[0].value;
        theory_rate = o.theory_damping_rate;
        series.push(Series {
            label: format!("a_2 maxima N={}", c.result.particles),
            points: m.peaks.iter().map(|p| (p.time, (p.value / a0).ln())).collect(),
            style: SeriesStyle::LineAndMarkers,
        });
    }
    let end = oscillating.first().map_or(0.1, |c| c.record.summary.simulated_time);
    series.push(Series {
        label: "viscous theory -4 nu t / R^2".into(),
        points: vec![(0.0, 0.0), (end, -theory_rate * end)],
        style: SeriesStyle::Dashed,
    });
    figure(
        out,
        "fig6_decay",
        "Figure 6: decay of the mode-2 amplitude maxima (CSF), ln(A_k/A_0), against viscous theory",
        |stem| {
            LineChart {
                title: "Mode-2 amplitude decay",
                x_label: "t (s)",
                y_label: "ln(A_k / A_0)",
                series: &series,
                log_x: false,
                log_y: false,
            }
            .write(stem)
        },
    )
}

/// Whether a snapshot is one of the quarter periods (the other is the paper's worst time).
fn quarter(snap: &Snapshot) -> bool {
    (snap.time - PAPER_WORST_DENSITY_TIME).abs() > 1e-4
}

/// Figures 4 and 5: snapshots a quarter period apart, coarsest and finest N.
fn snapshots(out: &Path, oscillating: &[&CaseRun]) -> Result<String> {
    let mut md = String::new();
    let spacing = |c: Option<&&CaseRun>| c.map(|c| c.result.spacing());
    for (fig, pick) in [("fig4", spacing(oscillating.first())), ("fig5", spacing(oscillating.last()))] {
        let Some(dx) = pick else { continue };
        if fig == "fig5" && oscillating.len() <= 2 {
            continue;
        }
        let mut panels = Vec::new();
        let mut columns = 1;
        for c in oscillating.iter().filter(|c| c.result.spacing() == dx) {
            let quarters: Vec<&Snapshot> = c.record.snapshots.iter().filter(|s| quarter(s)).collect();
            columns = columns.max(quarters.len());
            for snap in quarters {
                panels.push(Particles {
                    title: format!("{} t={:.3} s", label(c), snap.time),
                    points: snap.particles.iter().map(|p| (p.x.x, p.x.y, 1e3 * p.v.length())).collect(),
                });
            }
        }
        let caption = format!(
            "Figure {}: particles at quarter periods, N = {}, CSF (top) and IIF (bottom), coloured by speed",
            &fig[3..],
            oscillating.iter().find(|c| c.result.spacing() == dx).map_or(0, |c| c.result.particles)
        );
        md.push_str(&figure(out, &format!("{fig}_snapshots"), &caption, |stem| {
            ParticleMaps {
                title: "Oscillating droplet: speed",
                panels: &panels,
                columns,
                range: (0.0, 40.0),
                value_label: "|v| (mm/s)",
                marker_px: 3,
            }
            .write(stem)
        })?);
    }
    Ok(md)
}

/// Figure 7: the density deviation over the first period (Eq. 34 with R_eq), and its field
/// at the paper's worst time.
fn density(out: &Path, oscillating: &[&CaseRun]) -> Result<String> {
    let series: Vec<Series> = oscillating
        .iter()
        .map(|c| {
            let (f, g) = (&c.result.scene.fluid, ring(&c.result.scene));
            let period = rayleigh_period(f.density, f.surface_tension, g.equivalent_radius());
            Series {
                label: label(c),
                points: c
                    .record
                    .samples
                    .iter()
                    .filter(|s| s.time <= period)
                    .map(|s| (s.time, 100.0 * s.max_density_deviation))
                    .collect(),
                style: SeriesStyle::Line,
            }
        })
        .collect();
    let mut md =
        figure(out, "fig7_density_history", "Figure 7a: max |ρ/ρ0 − 1| over the first period", |stem| {
            LineChart {
                title: "Largest density deviation",
                x_label: "t (s)",
                y_label: "max |rho/rho0 - 1| (%)",
                series: &series,
                log_x: false,
                log_y: false,
            }
            .write(stem)
        })?;
    let panels: Vec<Particles> = oscillating
        .iter()
        .filter_map(|c| {
            let snap = c.record.snapshots.iter().find(|s| !quarter(s))?;
            let rho0 = c.result.scene.fluid.density;
            Some(Particles {
                title: format!("{} t={:.3} s", label(c), snap.time),
                points: snap.particles.iter().map(|p| (p.x.x, p.x.y, p.density / rho0 - 1.0)).collect(),
            })
        })
        .collect();
    let columns = panels.len().div_ceil(2).max(1);
    let title = format!("Density deviation at t = {PAPER_WORST_DENSITY_TIME} s");
    let caption = format!(
        "Figure 7b: density deviation ρ/ρ0 − 1 at t = {PAPER_WORST_DENSITY_TIME} s (the paper's worst time)"
    );
    md.push_str(&figure(out, "fig7_density_field", &caption, |stem| {
        ParticleMaps {
            title: &title,
            panels: &panels,
            columns,
            range: (-0.01, 0.01),
            value_label: "rho/rho0 - 1",
            marker_px: 3,
        }
        .write(stem)
    })?);
    Ok(md)
}

/// Figure 8: the close-pair fraction against N, per case kind and model.
fn clumping(out: &Path, results: &Results) -> Result<String> {
    let mut series = Vec::new();
    for (kind, cases) in [("static", &results.statics), ("oscillating", &results.oscillating)] {
        for model in [csf::LABEL, iif::LABEL] {
            series.push(Series {
                label: format!("{kind} {model}"),
                points: cases
                    .iter()
                    .filter(|c| c.model() == model)
                    .map(|c| (c.particles as f64, c.close_pair_fraction.max(1e-5)))
                    .collect(),
                style: SeriesStyle::LineAndMarkers,
            });
        }
    }
    figure(
        out,
        "fig8_clumping",
        "Figure 8: clumping against resolution (floored at 1e-5 for the log axis)",
        |stem| {
            LineChart {
                title: "Particles with a neighbour closer than ds/2",
                x_label: "N",
                y_label: "fraction",
                series: &series,
                log_x: true,
                log_y: true,
            }
            .write(stem)
        },
    )
}

/// Figure 9: CSF's errors against resolution.
fn convergence(out: &Path, results: &Results) -> Result<String> {
    let series: Vec<Series> = results
        .convergence()
        .into_iter()
        .map(|row| Series {
            label: row.quantity.to_owned(),
            points: row.points.iter().map(|&(x, e)| (x, e.max(1e-6))).collect(),
            style: SeriesStyle::LineAndMarkers,
        })
        .collect();
    figure(out, "fig9_convergence", "Figure 9: CSF errors against resolution", |stem| {
        LineChart {
            title: "Convergence",
            x_label: "ds / R",
            y_label: "relative error",
            series: &series,
            log_x: true,
            log_y: true,
        }
        .write(stem)
    })
}

/// Figure 10: the mode-2 damping error against the exact theory over Oh, a series per
/// configuration: the defaults at each N (the matrix, and at the map's N its smallest θ),
/// then each technique of the ablation.
fn liquids_damping(out: &Path, liquids: &LiquidsResults) -> Result<String> {
    let point = |r: &LiquidRow| {
        (r.result.completed() && r.kind == LiquidKind::Linear && r.damping_error().is_finite())
            .then(|| (r.ohnesorge, 100.0 * r.damping_error()))
    };
    let mut by_n: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
    let mut add = |n: usize, p: (f64, f64)| match by_n.iter_mut().find(|s| s.0 == n) {
        Some(s) => s.1.push(p),
        None => by_n.push((n, vec![p])),
    };
    for r in &liquids.matrix {
        if let Some(p) = point(r) {
            add(r.result.particles, p);
        }
    }
    let smallest = liquids.map_theta.iter().copied().fold(f64::INFINITY, f64::min);
    for c in liquids.map.iter().filter(|c| c.theta == smallest && c.result.completed()) {
        if let Some(e) = c.result.mode2().and_then(|m| m.damping_error_vs_exact_req) {
            add(c.result.particles, (c.ohnesorge, 100.0 * e));
        }
    }
    let sorted = |mut points: Vec<(f64, f64)>| {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points
    };
    let mut series: Vec<Series> = by_n
        .into_iter()
        .map(|(n, points)| Series {
            label: format!("{}, N={n}", configuration(None)),
            points: sorted(points),
            style: SeriesStyle::LineAndMarkers,
        })
        .collect();
    for t in Technique::ALL {
        let points: Vec<(f64, f64)> =
            liquids.ablation.iter().filter(|r| r.technique == Some(t)).filter_map(point).collect();
        let n = liquids.ablation.iter().find(|r| r.technique == Some(t)).map_or(0, |r| r.result.particles);
        series.push(Series {
            label: format!("{}, N={n}", t.set()),
            points: sorted(points),
            style: SeriesStyle::LineAndMarkers,
        });
    }
    figure(
        out,
        "fig10_liquids_damping",
        "Figure 10: mode-2 damping error against the exact theory at R_eq, over Oh (completed runs)",
        |stem| {
            LineChart {
                title: "Damping error against Oh",
                x_label: "Oh at R_eq",
                y_label: "gamma / exact gamma - 1 (%)",
                series: &series,
                log_x: true,
                log_y: false,
            }
            .write(stem)
        },
    )
}

/// Figure 11: the stability map over Oh and θ, each cell its outcome.
fn liquids_map(out: &Path, liquids: &LiquidsResults) -> Result<String> {
    let longest = liquids.map.iter().map(|c| c.result.ending.time).fold(0.0, f64::max);
    let cells = liquids
        .map
        .iter()
        .filter_map(|c| {
            let column = liquids.map_ohnesorge.iter().position(|&oh| oh == c.ohnesorge)?;
            let row = liquids.map_theta.iter().position(|&t| t == c.theta)?;
            let e = &c.result.ending;
            let failed = !c.result.completed();
            Some(CategoryCell {
                column,
                row,
                category: outcome_category(&e.outcome),
                // Earlier failures darker, as in the sweep's map.
                intensity: if failed { 1.0 - 0.7 * e.time / longest.max(e.time) } else { 1.0 },
                text: if failed { milliseconds(e.time) } else { String::new() },
            })
        })
        .collect();
    let panels = [CategoryPanel {
        title: liquids.map.first().map_or_else(String::new, |c| {
            format!("water, R = {} mm, N = {}", 1e3 * ring(&c.result.scene).radius, c.result.particles)
        }),
        cells,
    }];
    let x_ticks: Vec<String> = liquids.map_ohnesorge.iter().map(|oh| format!("{oh:.0e}")).collect();
    let y_ticks: Vec<String> = liquids.map_theta.iter().map(|t| format!("{t} pi")).collect();
    figure(out, "fig11_liquids_stability", "Figure 11: stability map over Oh and θ (defaults)", |stem| {
        CategoryMap {
            title: "Stability map: outcome over Oh and theta",
            x_label: "Oh at R_eq",
            y_label: "theta",
            x_ticks: &x_ticks,
            y_ticks: &y_ticks,
            categories: &OUTCOMES,
            note: &["text: failure time", "lighter: failed later"],
            panels: &panels,
            columns: 1,
        }
        .write(stem)
    })
}
