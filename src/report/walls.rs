//! The report's Walls section: what it runs and its typed results. The scenes of
//! `scenarios/walls/` with the engine's defaults (CSF), with `--full` (the default report runs
//! a part, [`WallsPlan::cases`]): the tank at rest, the sessile drop
//! without gravity at 30 to 150 degrees (and released narrow and wide at 60), under gravity at
//! Bond numbers 0.1 and 1 (the puddle's 10 with `--full`), spreading from 90 to 30 degrees,
//! and a water drop's impact at three Weber numbers; each against its exact reference
//! (docs/theory.md section 3, Walls) and the walls' targets in [`targets`](crate::targets).

use super::CaseRun;
use super::bodies::{Measure, Unit, last_drop, scaled_speeds};
use super::case::{Case, CaseResult, Depth, Role};
use crate::analysis::Sample;
use crate::analysis::drops::Drop;
use crate::analysis::sessile::{self, Sessile, puddle_height};
use crate::analysis::walls::{Impact, late_mean, pool};
use crate::run::RunRecord;
use crate::scene::Scene;
use crate::scene::bodies::ROW;
use crate::targets;
use anyhow::{Context, Result};

const TANK: &str = include_str!("../../scenarios/walls/hydrostatic_tank.yaml");
const SESSILE: &str = include_str!("../../scenarios/walls/sessile_drop.yaml");
const GRAVITY: &str = include_str!("../../scenarios/walls/sessile_drop_gravity.yaml");
const PUDDLE: &str = include_str!("../../scenarios/walls/puddle.yaml");
const SPREADING: &str = include_str!("../../scenarios/walls/spreading.yaml");
const IMPACT: &str = include_str!("../../scenarios/walls/impact.yaml");

/// The sessile drop's contact angles (degrees): the walls' targets' range, every 30 degrees.
pub const ANGLES: [f64; 5] = [30.0, 60.0, 90.0, 120.0, 150.0];
/// The sessile drop's spacing in the default report (m): N = 629; `--full` adds the scene's own.
const SESSILE_COARSE: f64 = 5.0e-5;
/// Long enough for the 30 degree drop, the slowest, to spread from its block (s).
const SESSILE_END: f64 = 0.05;
/// The block of the sessile drop's area released narrow (advancing) and wide (receding) (m).
const ADVANCING: [f64; 2] = [1.0e-3, 1.5708e-3];
const RECEDING: [f64; 2] = [3.0e-3, 5.236e-4];
/// The contact angle of the advancing and receding pair and of the drops under gravity (degrees).
const PAIR_ANGLE: f64 = 60.0;
/// Gravity of the sessile drop at Bond numbers 0.1 and 1 on its 1.57 mm^2 (m/s^2).
const GRAVITIES: [f64; 2] = [14.7, 147.0];
/// The Bond number from which a drop's height is also set against the puddle's limit, which
/// a drop of Bo 1 is still 14% short of.
const PUDDLE_BOND: f64 = 5.0;
/// The impact's speeds as multiples of the scene's: a quarter, the same and four times its
/// Weber number.
const IMPACT_SPEEDS: [f64; 3] = [0.5, 1.0, 2.0];
/// A resting drop's forces are read as their mean over the run's last 10 ms: each step the
/// contact force moves between particles as the contact line's last vertex changes.
const FORCE_WINDOW: f64 = 0.01;

/// What a case of the section is for.
#[derive(Clone, Debug, PartialEq)]
pub enum WallCase {
    Tank,
    /// At rest without gravity at a contact angle (degrees), released from the scene's block
    /// (`release: None`) or from a narrow or wide one.
    Sessile {
        angle: f64,
        release: Option<Release>,
    },
    /// At rest under gravity (m/s^2) at [`PAIR_ANGLE`] or the puddle's angle.
    Gravity {
        gravity: f64,
    },
    Spreading,
    /// The impact at the scene's speed times `speed`.
    Impact {
        speed: f64,
    },
}

/// How a sessile drop of the pair is released.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Release {
    Advancing,
    Receding,
}

/// What to run.
pub struct WallsPlan {
    pub depth: Depth,
}

impl WallsPlan {
    pub fn new(depth: Depth) -> Self {
        Self { depth }
    }

    /// The default report runs the tank, the sessile drop at 30, 90 and 150 degrees at
    /// N = 629, the Bo 1 drop, the spreading drop and the impact at its scene's speed, in about
    /// a minute on 2 cores; `--full` adds the tank at its scene's Δs, every angle at N = 629 and
    /// 2516, the advancing and receding pair, Bo 0.1, the Bo 10 puddle (half an hour on a
    /// core), the spreading drop at half its Δs and the impact at half and twice its speed;
    /// `--quick` runs the tank, the 60 degree drop and the impact, shortened.
    pub fn cases(&self) -> Result<Vec<Case>> {
        let (quick, full) = (self.depth == Depth::Quick, self.depth == Depth::Full);
        let mut cases = Vec::new();
        let tank_end = if quick { 0.01 } else { 0.02 };
        cases.push(self.case(
            WallCase::Tank,
            TANK,
            &["geometry.spacing=1.0e-4".into(), format!("run.end_time={tank_end}")],
        )?);
        if full {
            cases.push(self.case(WallCase::Tank, TANK, &[])?);
        }
        let angles: &[f64] = match self.depth {
            Depth::Quick => &[PAIR_ANGLE],
            Depth::Default => &[ANGLES[0], ANGLES[2], ANGLES[4]],
            Depth::Full => &ANGLES,
        };
        let end = if quick { 0.015 } else { SESSILE_END };
        let spacings: &[f64] = if full { &[SESSILE_COARSE, 2.5e-5] } else { &[SESSILE_COARSE] };
        for &dx in spacings {
            for &angle in angles {
                let o = [format!("geometry.spacing={dx:e}"), wall(angle), format!("run.end_time={end}")];
                cases.push(self.case(WallCase::Sessile { angle, release: None }, SESSILE, &o)?);
            }
        }
        if full {
            for (release, size) in [(Release::Advancing, ADVANCING), (Release::Receding, RECEDING)] {
                let body = format!(
                    "geometry={{spacing: {SESSILE_COARSE:e}, bodies: [{{rectangle: {{center: [0.0, {}], size: [{}, {}]}}}}]}}",
                    0.5 * size[1],
                    size[0],
                    size[1]
                );
                let o = [body, wall(PAIR_ANGLE), format!("run.end_time={SESSILE_END}")];
                cases.push(self.case(
                    WallCase::Sessile { angle: PAIR_ANGLE, release: Some(release) },
                    SESSILE,
                    &o,
                )?);
            }
        }
        if !quick {
            let gravities: &[f64] = if full { &GRAVITIES } else { &GRAVITIES[1..] };
            for g in gravities {
                cases.push(self.case(
                    WallCase::Gravity { gravity: *g },
                    GRAVITY,
                    &[format!("body_force=[0.0, -{g}]")],
                )?);
            }
            cases.push(self.case(WallCase::Spreading, SPREADING, &[])?);
        }
        if full {
            let g = Scene::parse(PUDDLE, &[])?.body_force.map_or(0.0, |g| -g.y);
            cases.push(self.case(WallCase::Gravity { gravity: g }, PUDDLE, &[])?);
            cases.push(self.case(WallCase::Spreading, SPREADING, &["geometry.spacing=2.5e-5".into()])?);
        }
        let speeds: &[f64] = if full { &IMPACT_SPEEDS } else { &[1.0] };
        for &speed in speeds {
            let text = if speed == 1.0 { IMPACT.to_owned() } else { scaled_speeds(IMPACT, speed) };
            let o: Vec<String> = if quick { vec!["run.end_time=0.0025".into()] } else { Vec::new() };
            cases.push(self.case(WallCase::Impact { speed }, &text, &o)?);
        }
        Ok(cases)
    }

    /// A case of `what` on `base` with `overrides`, named after them and its particle count.
    fn case(&self, what: WallCase, base: &str, overrides: &[String]) -> Result<Case> {
        let mut scene = Scene::parse(base, overrides).with_context(|| format!("wall case {what:?}"))?;
        let end = scene.run.end_time.context("a wall scene runs to an end time")?;
        // The start and the end for the figures, the scene's own snapshots between (the
        // impact's), and the tank's quarters, at which no particle may be inside a wall.
        let times = &mut scene.output.snapshot_times;
        times.retain(|&t| t < end);
        if what == WallCase::Tank {
            times.extend([0.25, 0.5, 0.75].map(|k| k * end));
        }
        // The last step may fall short of the end time by round-off (the run ends within 1e-12 of it).
        times.extend([0.0, end * (1.0 - 1e-9)]);
        times.sort_by(f64::total_cmp);
        times.dedup();
        let slug = match &what {
            WallCase::Tank => "tank".to_string(),
            WallCase::Sessile { angle, release: None } => format!("sessile_{angle}"),
            WallCase::Sessile { angle, release: Some(r) } => format!("sessile_{angle}_{r:?}").to_lowercase(),
            WallCase::Gravity { gravity } => format!("gravity_{gravity}"),
            WallCase::Spreading => "spreading".into(),
            WallCase::Impact { speed } => format!("impact_speed{speed}"),
        };
        Ok(Case {
            name: format!("wall_{slug}_{}", scene.geometry.particles()),
            role: Role::Wall(what),
            scene,
        })
    }
}

/// The floor of the sessile scenes at `angle` (degrees).
fn wall(angle: f64) -> String {
    format!(
        "walls=[{{rectangle: {{center: [0.0, -2.0e-4], size: [8.0e-3, 4.0e-4]}}, contact_angle: {angle}}}]"
    )
}

/// One case of the section and what it measured.
#[derive(Clone, Debug, PartialEq)]
pub struct WallResult {
    pub case: CaseResult,
    pub what: WallCase,
    /// The largest drop's contact angle at the last sample (degrees), where one was fitted.
    pub angle: Option<f64>,
    pub measures: Vec<Measure>,
}

/// The section's results in the plan's order.
#[derive(Clone, Debug, PartialEq)]
pub struct WallsResults {
    pub rows: Vec<WallResult>,
}

impl WallsResults {
    pub fn new(runs: &[&CaseRun]) -> Self {
        let rows = runs
            .iter()
            .filter_map(|r| {
                let Role::Wall(what) = &r.result.role else { return None };
                let angle =
                    r.record.drops.last().map(|_| last_drop(&r.record.drops)).and_then(|d| d.contact_angle);
                Some(WallResult {
                    case: r.result.clone(),
                    what: what.clone(),
                    angle,
                    measures: measure(what, &r.record),
                })
            })
            .collect();
        Self { rows }
    }

    /// The advancing drop's measured angle less the receding one's (degrees), if both ran.
    pub fn angle_gap(&self) -> Option<f64> {
        let angle = |release: Release| {
            self.rows
                .iter()
                .find(|r| matches!(r.what, WallCase::Sessile { release: Some(x), .. } if x == release))
                .and_then(|r| r.angle)
        };
        Some(angle(Release::Advancing)? - angle(Release::Receding)?)
    }
}

/// The measures of case `what` on its run.
fn measure(what: &WallCase, record: &RunRecord) -> Vec<Measure> {
    if record.samples.is_empty() || record.drops.is_empty() {
        return Vec::new();
    }
    let scene = &record.summary.scene;
    match *what {
        WallCase::Tank => tank(scene, record),
        WallCase::Sessile { angle, release } => {
            let mut m = at_rest(scene, record, angle, None);
            // The pair is read for its angles; its shapes are the plain release's.
            if release.is_some() {
                m.truncate(1);
            }
            m
        }
        WallCase::Gravity { gravity } => at_rest(scene, record, wall_angle(scene), Some(gravity)),
        WallCase::Spreading => {
            let mut m = at_rest(scene, record, wall_angle(scene), None);
            m.push(time_to_spread(scene, &record.drops));
            m
        }
        WallCase::Impact { .. } => impact(scene, record),
    }
}

/// The first wall's contact angle (degrees).
fn wall_angle(scene: &Scene) -> f64 {
    scene.walls.first().map_or(f64::NAN, |w| w.contact_angle)
}

fn tank(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let Some(last) = record.snapshots.last() else { return Vec::new() };
    let g = scene.body_force.map_or(0.0, |g| g.length());
    let rho = scene.fluid.density;
    let weight = last.particles.iter().map(|p| p.mass).sum::<f64>() * g;
    let end = record.samples.last().map_or(0.0, |s| s.time);
    let force = late_mean(&record.samples, 0.5 * end, |s| s.wall_force_y);
    let mut m = vec![Measure::against(
        "walls' force, mean over the last half".into(),
        force,
        weight,
        Unit::NewtonsPerMetre,
        Some(targets::WALL_WEIGHT),
    )];
    let x: Vec<_> = last.particles.iter().map(|p| p.x).collect();
    let p: Vec<f64> = last.particles.iter().map(|p| p.pressure).collect();
    let dx = scene.geometry.spacing();
    if let Some(pool) = pool(&x, &p, dx, ROW * dx) {
        m.push(Measure::against(
            "dp/dy over the interior".into(),
            pool.gradient,
            -rho * g,
            Unit::PascalsPerMetre,
            Some(targets::HYDROSTATIC_GRADIENT),
        ));
        m.push(Measure::against(
            "pressure at the floor".into(),
            pool.floor_pressure,
            rho * g * pool.height,
            Unit::Pascals,
            Some(targets::HYDROSTATIC_PRESSURE),
        ));
        let speed = record.samples.last().map_or(f64::NAN, |s| s.max_speed) / (g * pool.height).sqrt();
        m.push(Measure::stated(
            "largest speed at the end / √(gH)",
            format!("{speed:.1e}"),
            Some((&format!("< {:e}", targets::SPURIOUS_SPEED), speed < targets::SPURIOUS_SPEED)),
        ));
    }
    let inside = record
        .snapshots
        .iter()
        .flat_map(|s| &s.particles)
        .filter(|p| scene.walls.iter().filter_map(|w| w.shape()).any(|shape| shape.contains(p.x)))
        .count();
    m.push(Measure::stated(
        &format!("liquid particles inside a wall, over {} snapshots", record.snapshots.len()),
        inside.to_string(),
        Some(("0", inside == 0)),
    ));
    m
}

/// A drop at rest on the wall at `angle` (degrees) under `gravity` (m/s^2; none without): its
/// measured angle, height and base against the exact drop of its area, and the walls' force
/// against the exact one and, with the surface force, against the weight.
fn at_rest(scene: &Scene, record: &RunRecord, angle: f64, gravity: Option<f64>) -> Vec<Measure> {
    let drop = last_drop(&record.drops);
    let (rho, sigma, theta) = (scene.fluid.density, scene.fluid.surface_tension, angle.to_radians());
    let mut m = Vec::new();
    if let Some(g) = gravity {
        let bond = rho * g * drop.area / (std::f64::consts::PI * sigma);
        m.push(Measure::stated("Bo = ρ g A / (π σ)", format!("{bond:.2}"), None));
    }
    let Some(measured) = drop.contact_angle else {
        m.push(Measure::missing("contact angle".into(), "no contact fitted", format!("{angle}°"), None));
        return m;
    };
    m.push(Measure::stated(
        "contact angle",
        format!("{measured:.1}° ({:+.1}°)", measured - angle),
        Some((
            &format!("within {}°", targets::CONTACT_ANGLE),
            (measured - angle).abs() <= targets::CONTACT_ANGLE,
        )),
    ));
    let exact = match gravity {
        None => sessile::cap(drop.area, theta, sigma),
        Some(g) => sessile::sessile(drop.area, theta, rho, sigma, g),
    };
    let Ok(exact) = exact else { return m };
    let shape_target = if gravity.is_some() { targets::GRAVITY_HEIGHT } else { targets::CAP_SHAPE };
    let base_target = if gravity.is_none() && angle > 135.0 { targets::CAP_SHORT_BASE } else { shape_target };
    let reference = if gravity.is_some() { "Young-Laplace" } else { "the cap" };
    m.push(Measure::against(
        format!("height against {reference}"),
        drop.height.unwrap_or(f64::NAN),
        exact.height,
        Unit::Millimetres,
        Some(shape_target),
    ));
    m.push(Measure::against(
        format!("base against {reference}"),
        drop.base_width.unwrap_or(f64::NAN),
        exact.base_width,
        Unit::Millimetres,
        Some(base_target),
    ));
    if let Some(g) = gravity.filter(|&g| rho * g * drop.area / (std::f64::consts::PI * sigma) >= PUDDLE_BOND)
    {
        m.push(Measure::against(
            "height against the puddle's limit 2 l_c sin(θ/2)".into(),
            drop.height.unwrap_or(f64::NAN),
            puddle_height(theta, (sigma / (rho * g)).sqrt()),
            Unit::Millimetres,
            None,
        ));
    }
    m.extend(forces(&record.samples, &exact, rho * gravity.unwrap_or(0.0) * drop.area, sigma, theta));
    m
}

/// The walls' force against the exact drop's (S3), and the walls' and surface force against
/// the weight, within the larger of it and 2 sigma sin theta, averaged over [`FORCE_WINDOW`].
fn forces(samples: &[Sample], exact: &Sessile, weight: f64, sigma: f64, theta: f64) -> Vec<Measure> {
    let end = samples.last().map_or(0.0, |s| s.time);
    let from = end - FORCE_WINDOW;
    let walls = late_mean(samples, from, |s| s.wall_force_y);
    let held = late_mean(samples, from, |s| s.wall_force_y + s.surface_force_y);
    let scale = weight.max(2.0 * sigma * theta.sin());
    let off = (held - weight) / scale;
    vec![
        Measure::against(
            "walls' force, last 10 ms".into(),
            walls,
            exact.wall_force,
            Unit::NewtonsPerMetre,
            Some(targets::WALL_FORCE),
        ),
        Measure::stated(
            "walls' and surface force less the weight, / max(weight, 2σ sin θ)",
            format!("{:+.2}%", 100.0 * off),
            Some((
                &format!("within {}%", 100.0 * targets::FORCE_BALANCE),
                off.abs() <= targets::FORCE_BALANCE,
            )),
        ),
    ]
}

/// When the spreading drop's wetted width first reached 90% of the exact cap's base.
fn time_to_spread(scene: &Scene, rows: &[Drop]) -> Measure {
    let drop = last_drop(rows);
    let cap = sessile::cap(drop.area, wall_angle(scene).to_radians(), scene.fluid.surface_tension);
    let reached = cap.ok().and_then(|cap| {
        rows.iter()
            .filter(|d| d.drop == 0)
            .find(|d| d.wetted_width.is_some_and(|w| w >= 0.9 * cap.base_width))
    });
    Measure::stated(
        "wetted width reaches 90% of the cap's base",
        reached.map_or_else(|| "never".into(), |d| format!("at {:.1} ms", 1e3 * d.time)),
        None,
    )
}

/// The drop's diameter D (2 r_eq at the first sample) and its Weber and Reynolds numbers
/// rho U^2 D / sigma and rho U D / mu at the impact's speed U.
pub(super) fn impact_numbers(scene: &Scene, rows: &[Drop]) -> (f64, f64, f64) {
    let f = &scene.fluid;
    let u = scene.geometry.speed_differences();
    let d = rows.first().map_or(f64::NAN, |r| 2.0 * r.r_eq);
    (d, f.density * u * u * d / f.surface_tension, f.density * u * d / f.viscosity)
}

fn impact(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let rows = &record.drops;
    let (d, weber, reynolds) = impact_numbers(scene, rows);
    let mut m = vec![Measure::stated("We = ρU²D/σ, Re = ρUD/μ", format!("{weber:.1}, {reynolds:.0}"), None)];
    let Some(i) = Impact::of(rows) else {
        m.push(Measure::stated("spreading factor", "never touched the wall".into(), None));
        return m;
    };
    m.push(Measure::stated(
        "largest spreading factor (wetted width / D)",
        format!("{:.2} at {:.2} ms", i.max_spread, 1e3 * i.at),
        None,
    ));
    m.push(Measure::stated("spreading factor at the end", format!("{:.2}", i.final_spread), None));
    let top = last_drop(rows).ymax / d;
    let outcome = match i.rebound {
        Some(t) => format!("rebound: off the wall after {:.2} ms, top at {top:.2} D", 1e3 * t),
        None => format!("on the wall, its top at {top:.2} D"),
    };
    m.push(Measure::stated("what the drop does", outcome, None));
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each depth plans the cases its docs name, and every one parses: the quick tank, 60 degree
    /// drop and impact; the default's tank, three angles, Bo 1, spreading and impact; and
    /// `--full`'s two tanks, five angles at two spacings, the pair, Bo 0.1 and 1, the puddle,
    /// two spreading drops and three impacts.
    #[test]
    fn every_depth_plans_its_wall_cases() {
        for (depth, count) in [(Depth::Quick, 3), (Depth::Default, 7), (Depth::Full, 22)] {
            let cases = WallsPlan::new(depth).cases().unwrap();
            assert_eq!(cases.len(), count, "{depth:?}");
            let mut names: Vec<&str> = cases.iter().map(|c| c.name.as_str()).collect();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), count, "{depth:?}: two cases share a directory");
        }
    }
}
