//! The report's Bodies section: what it runs and its typed results. The scenes of
//! `scenarios/bodies/` with the engine's defaults at two resolutions (the scene's Δs and twice
//! it), the head-on and off-centre collisions at three Weber numbers, and IIF beside CSF at the
//! coarser Δs; each measured against its exact reference (docs/theory.md section 3, "Scenes of
//! bodies", and section 8) and the bodies' targets in [`targets`](crate::targets).

use super::CaseRun;
use super::case::{Case, CaseResult, Depth, Role, Target};
use crate::analysis::bodies::{Sheet, acceleration, area_drift, end_speed, first_swing_period, late_swing};
use crate::analysis::coalescence::{hopper_neck, neck_half_width};
use crate::analysis::drops::Drop;
use crate::analysis::theory::{self, Mode};
use crate::run::{RunRecord, Snapshot};
use crate::scene::bodies::Body;
use crate::scene::{Geometry, Scene};
use crate::targets;
use anyhow::{Context, Result};
use glam::DVec2;

/// What a body scene is checked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// One body relaxing to a circle: its r_eq and its mode-4 swing.
    Square,
    /// Drops at rest that merge: the joint area, the merged r_eq, Laplace pressure and mode 2.
    Coalescence,
    /// Viscous drops merging: the neck against Hopper's.
    Neck,
    /// Moving drops that meet: momentum, angular momentum, centroid, the outcome.
    Collision,
    /// A sheet's ends against the Taylor-Culick speed.
    Sheet,
    /// The centroid's acceleration against the body force.
    FreeFall,
}

/// One scene of `scenarios/bodies/`.
pub struct BodyScene {
    /// Its file stem.
    pub name: &'static str,
    pub label: &'static str,
    pub check: Check,
    /// Its two spacings, coarse then fine, as multiples of the scene's Δs.
    spacings: [f64; 2],
    /// Whether the default report runs the fine spacing too (the others only with `--full`).
    fine_by_default: bool,
    text: &'static str,
}

/// A [`BodyScene`] from its file stem, label, check, spacings and whether its fine one runs by
/// default.
macro_rules! body {
    ($name:literal, $label:literal, $check:ident, $spacings:expr, $fine:literal) => {
        BodyScene {
            name: $name,
            label: $label,
            check: Check::$check,
            spacings: $spacings,
            fine_by_default: $fine,
            text: include_str!(concat!("../../scenarios/bodies/", $name, ".yaml")),
        }
    };
}

/// Twice the scene's Δs and its own.
const HALVED: [f64; 2] = [2.0, 1.0];

/// The scenes as shipped, included so that the report and the scenes cannot drift apart. The
/// three long coalescences (a minute or more at their Δs) run their fine spacing with `--full`
/// only; the sheet is at its thinnest at its scene's Δs (h/10: at h/5 no particle has its whole
/// kernel inside it), so it refines to half of it, with `--full`.
pub const BODY_SCENES: [BodyScene; 10] = [
    body!("square_water", "water square", Square, HALVED, true),
    body!("square_viscous", "viscous square", Square, HALVED, true),
    body!("coalescence_equal", "equal water drops coalesce", Coalescence, HALVED, false),
    body!("coalescence_ratio2", "water drops of radius ratio 2 coalesce", Coalescence, HALVED, false),
    body!(
        "coalescence_equal_viscous",
        "equal drops of 10× water's viscosity coalesce",
        Coalescence,
        HALVED,
        false
    ),
    body!("coalescence_viscous", "viscous coalescence (Oh = 1.08)", Neck, HALVED, true),
    body!("collision_head_on", "head-on collision", Collision, HALVED, true),
    body!("collision_off_centre", "off-centre collision (B = 0.5)", Collision, HALVED, true),
    body!("sheet_retraction", "retracting sheet", Sheet, [1.0, 0.5], false),
    body!("free_fall", "free fall", FreeFall, HALVED, true),
];

/// The collisions' speeds as multiples of the scene's: a quarter, the same and four times its
/// Weber number, at the coarser Δs.
const COLLISION_SPEEDS: [f64; 3] = [0.5, 1.0, 2.0];

/// A mode's amplitude below which its swing is linear: where the period and damping are read.
const LINEAR_AMPLITUDE: f64 = 0.05;
/// Sheet ends are read once each has travelled this many thicknesses (the rim has formed).
const SHEET_TRAVEL: f64 = 5.0;
/// The merged drop's Laplace pressure is the mean interior pressure over this last share of the run.
const SETTLED_SHARE: f64 = 0.25;

/// What to run.
pub struct BodiesPlan {
    pub depth: Depth,
}

impl BodiesPlan {
    pub fn new(depth: Depth) -> Self {
        Self { depth }
    }

    /// The CSF cases (the defaults), which need no calibration.
    pub fn csf_cases(&self) -> Result<Vec<Case>> {
        let mut cases = Vec::new();
        for b in &BODY_SCENES {
            let speeds: &[f64] = if b.check == Check::Collision { &COLLISION_SPEEDS } else { &[1.0] };
            for &speed in speeds {
                cases.push(self.case(b, true, speed, None)?);
            }
            let fine = match self.depth {
                Depth::Quick => false,
                Depth::Default => b.fine_by_default,
                Depth::Full => true,
            };
            if fine {
                cases.push(self.case(b, false, 1.0, None)?);
            }
        }
        Ok(cases)
    }

    /// IIF at the coarser Δs of every scene, at the strength `strength_for` gives there.
    pub fn iif_cases(&self, strength_for: impl Fn(f64) -> f64) -> Result<Vec<Case>> {
        BODY_SCENES
            .iter()
            .map(|b| {
                let dx = b.spacings[0] * Scene::parse(b.text, &[])?.geometry.spacing();
                self.case(b, true, 1.0, Some(strength_for(dx)))
            })
            .collect()
    }

    /// `b` at its coarse or fine spacing, its bodies' speeds times `speed`, by IIF at
    /// `iif` (N/m) or the scene's CSF; snapshots at the start, the scene's own and the end.
    /// A quick report runs a quarter of the scene's time.
    fn case(&self, b: &'static BodyScene, coarse: bool, speed: f64, iif: Option<f64>) -> Result<Case> {
        let scene = Scene::parse(b.text, &[])?;
        let dx = scene.geometry.spacing() * b.spacings[usize::from(!coarse)];
        let end = scene.run.end_time.context("a body scene runs to an end time")?
            * if self.depth == Depth::Quick { 0.25 } else { 1.0 };
        let mut overrides = vec![format!("geometry.spacing={dx:e}"), format!("run.end_time={end}")];
        if let Some(strength) = iif {
            overrides.push(format!("surface_tension={{model: iif, strength: {strength:.6}}}"));
        }
        let text = if speed == 1.0 { b.text.to_owned() } else { scaled_speeds(b.text, speed) };
        let mut scene = Scene::parse(&text, &overrides).with_context(|| format!("body scene {}", b.name))?;
        // The last step may fall short of the end time by round-off (the run ends within 1e-12 of it).
        let mut times = vec![0.0, end * (1.0 - 1e-9)];
        times.extend(scene.output.snapshot_times.iter().copied().filter(|&t| t < end));
        times.sort_by(f64::total_cmp);
        times.dedup();
        scene.output.snapshot_times = times;
        let name = format!(
            "body_{}{}_{}{}",
            b.name,
            if speed == 1.0 { String::new() } else { format!("_speed{speed}") },
            scene.geometry.particles(),
            if iif.is_some() { "_iif" } else { "" }
        );
        Ok(Case { name, role: Role::Body { scene: b.name, speed }, scene })
    }
}

/// `text` with every body's `velocity: [x, y]` times `factor`.
pub(super) fn scaled_speeds(text: &str, factor: f64) -> String {
    text.lines()
        .map(|line| {
            let Some((head, rest)) = line.split_once("velocity: [") else { return line.to_owned() };
            let Some((inner, tail)) = rest.split_once(']') else { return line.to_owned() };
            let scaled: Vec<String> = inner
                .split(',')
                .map(|v| v.trim().parse::<f64>().map_or_else(|_| v.to_owned(), |v| format!("{}", v * factor)))
                .collect();
            format!("{head}velocity: [{}]{tail}", scaled.join(", "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// One measured quantity of a case against its reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Measure {
    pub quantity: String,
    pub measured: String,
    pub exact: String,
    /// measured / exact - 1, where there is an exact value.
    pub error: Option<f64>,
    pub target: Option<Target>,
}

impl Measure {
    pub(super) fn against(
        quantity: String,
        measured: f64,
        exact: f64,
        unit: Unit,
        target: Option<f64>,
    ) -> Self {
        let error = measured / exact - 1.0;
        Self {
            quantity,
            measured: unit.show(measured),
            exact: unit.show(exact),
            error: Some(error).filter(|e| e.is_finite()),
            target: target
                .map(|bound| Target::within(bound, if error.is_finite() { error } else { f64::INFINITY })),
        }
    }

    /// A quantity with no exact value, held to `target` as `met` says.
    pub(super) fn stated(quantity: &str, measured: String, target: Option<(&str, bool)>) -> Self {
        Self {
            quantity: quantity.into(),
            measured,
            exact: "—".into(),
            error: None,
            target: target.map(|(text, met)| Target::stated(text, met)),
        }
    }

    /// A quantity that could not be measured, against a target it then misses.
    pub(super) fn missing(quantity: String, why: &str, exact: String, target: Option<f64>) -> Self {
        Self {
            quantity,
            measured: why.into(),
            exact,
            error: None,
            target: target.map(|bound| Target::within(bound, f64::INFINITY)),
        }
    }
}

/// How a value is shown.
#[derive(Clone, Copy)]
pub(super) enum Unit {
    Millimetres,
    Milliseconds,
    PerSecond,
    Pascals,
    PascalsPerMetre,
    NewtonsPerMetre,
    MetresPerSecond,
    Accel,
    /// a fraction of a length, shown as such.
    Ratio,
}

impl Unit {
    fn show(self, x: f64) -> String {
        if !x.is_finite() {
            return "—".into();
        }
        match self {
            Self::Millimetres => format!("{:.4} mm", 1e3 * x),
            Self::Milliseconds => format!("{:.3} ms", 1e3 * x),
            Self::PerSecond => format!("{x:.2} 1/s"),
            Self::Pascals => format!("{x:.2} Pa"),
            Self::PascalsPerMetre => format!("{x:.1} Pa/m"),
            Self::NewtonsPerMetre => format!("{:.4} mN/m", 1e3 * x),
            Self::MetresPerSecond => format!("{x:.3} m/s"),
            Self::Accel => format!("{x:.4} m/s²"),
            Self::Ratio => format!("{x:.3}"),
        }
    }
}

/// One case of the section and what it measured.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyResult {
    pub case: CaseResult,
    /// The scene's file stem.
    pub scene: &'static str,
    /// The bodies' speeds against the scene's.
    pub speed: f64,
    pub measures: Vec<Measure>,
}

/// The section's results, in the scenes' order, CSF before IIF and coarse before fine.
#[derive(Clone, Debug, PartialEq)]
pub struct BodiesResults {
    pub rows: Vec<BodyResult>,
}

impl BodiesResults {
    pub fn new(runs: &[&CaseRun]) -> Self {
        let mut rows: Vec<BodyResult> = runs
            .iter()
            .filter_map(|r| {
                let Role::Body { scene, speed } = r.result.role else { return None };
                let b = BODY_SCENES.iter().find(|b| b.name == scene)?;
                Some(BodyResult {
                    case: r.result.clone(),
                    scene,
                    speed,
                    measures: measure(b.check, &r.record),
                })
            })
            .collect();
        let order = |r: &BodyResult| {
            let k = BODY_SCENES.iter().position(|b| b.name == r.scene).unwrap_or(usize::MAX);
            (k, r.case.model() != "CSF", r.case.particles)
        };
        rows.sort_by(|a, b| order(a).cmp(&order(b)).then(a.speed.total_cmp(&b.speed)));
        Self { rows }
    }

    /// The rows of one scene.
    pub fn of<'a>(&'a self, scene: &'a str) -> impl Iterator<Item = &'a BodyResult> {
        self.rows.iter().filter(move |r| r.scene == scene)
    }
}

/// The measures of `check` on a run.
fn measure(check: Check, record: &RunRecord) -> Vec<Measure> {
    let rows = &record.drops;
    if rows.is_empty() {
        return Vec::new();
    }
    let scene = &record.summary.scene;
    match check {
        Check::Square => square(scene, rows),
        Check::Coalescence => coalescence(scene, record),
        Check::Neck => neck(scene, record),
        Check::Collision => collision(scene, record),
        Check::Sheet => sheet(scene, record),
        Check::FreeFall => free_fall(scene, rows),
    }
}

/// The scene's bodies: every scene of the section is one of bodies.
fn bodies_of(scene: &Scene) -> &[Body] {
    match &scene.geometry {
        Geometry::Bodies(b) => &b.bodies,
        Geometry::Ring(_) => &[],
    }
}

/// The circle of the bodies' joint area as the scene states it (m).
fn nominal_radius(scene: &Scene) -> f64 {
    let area: f64 = bodies_of(scene).iter().flat_map(Body::shape).map(|s| s.area()).sum();
    (area / std::f64::consts::PI).sqrt()
}

/// The exact viscous mode n of the scene's liquid at `radius`.
fn exact_mode(scene: &Scene, n: u32, radius: f64) -> Option<Mode> {
    theory::viscous_mode(n, &scene.fluid, radius).ok()
}

/// The last sample's drop 0.
pub(super) fn last_drop(rows: &[Drop]) -> &Drop {
    let t = rows[rows.len() - 1].time;
    rows.iter().rev().take_while(|d| d.time == t).find(|d| d.drop == 0).unwrap_or(&rows[rows.len() - 1])
}

/// The lattice's fill (the particles' r_eq at the start against the circle of the scene's joint
/// area, within the half row at the edges) and drop 0's final r_eq against the start's.
fn radii(scene: &Scene, rows: &[Drop]) -> Vec<Measure> {
    let start: f64 = rows.iter().take_while(|d| d.time == rows[0].time).map(|d| d.area).sum();
    let start = (start / std::f64::consts::PI).sqrt();
    vec![
        Measure::against("r_eq of the fill".into(), start, nominal_radius(scene), Unit::Millimetres, None),
        Measure::against(
            "final r_eq, against the fill's".into(),
            last_drop(rows).r_eq,
            start,
            Unit::Millimetres,
            Some(targets::BODY_RADIUS),
        ),
    ]
}

/// Mode n's period and decay rate once |a_n| < 0.05 against the exact mode at `radius`; the
/// decay is held to its target when Oh >= its floor.
fn late_mode(scene: &Scene, rows: &[Drop], n: u32, radius: f64) -> Vec<Measure> {
    let Some(exact) = exact_mode(scene, n, radius) else { return Vec::new() };
    let Some(period) = exact.period() else { return Vec::new() };
    let damped = theory::ohnesorge(&scene.fluid, radius) >= targets::BODY_DAMPING_OHNESORGE;
    let damping_target = damped.then_some(targets::BODY_DAMPING);
    let (tq, gq) =
        (format!("T_{n} once a_{n} < {LINEAR_AMPLITUDE}"), format!("γ_{n} once a_{n} < {LINEAR_AMPLITUDE}"));
    match late_swing(rows, n, 0.25 * period, LINEAR_AMPLITUDE) {
        Some(s) => vec![
            Measure::against(
                format!("{tq} ({} maxima)", s.maxima),
                s.period,
                period,
                Unit::Milliseconds,
                Some(targets::BODY_PERIOD),
            ),
            Measure::against(gq, s.decay_rate, exact.decay_rate(), Unit::PerSecond, damping_target),
        ],
        None => vec![
            Measure::missing(
                tq,
                "fewer than 3 maxima below it",
                Unit::Milliseconds.show(period),
                Some(targets::BODY_PERIOD),
            ),
            Measure::missing(gq, "—", Unit::PerSecond.show(exact.decay_rate()), damping_target),
        ],
    }
}

fn square(scene: &Scene, rows: &[Drop]) -> Vec<Measure> {
    let radius = last_drop(rows).r_eq;
    let mut m = radii(scene, rows);
    m.extend(late_mode(scene, rows, 4, radius));
    if let Some(exact) = exact_mode(scene, 4, radius).and_then(|e| e.period()) {
        let a4 = rows[0].a4;
        match first_swing_period(rows, 4, 0.25 * exact) {
            Some(t) => m.push(Measure::against(
                format!("T_4 at the square's amplitude (a_4 = {a4:.3})"),
                t,
                exact,
                Unit::Milliseconds,
                None,
            )),
            None => m.push(Measure::missing(
                "T_4 at the square's amplitude".into(),
                "no maximum",
                String::new(),
                None,
            )),
        }
    }
    m
}

/// The drop count at the end, and when it last changed.
fn outcome(record: &RunRecord) -> Measure {
    let d = &record.summary.drops;
    let text = match d.changes.last() {
        Some(&(t, n)) => format!(
            "{} → {n}, {} change{}, the last at {:.3} ms",
            d.start,
            d.changes.len(),
            if d.changes.len() == 1 { "" } else { "s" },
            1e3 * t
        ),
        None => format!("{} throughout", d.start),
    };
    Measure::stated("drops", text, None)
}

fn coalescence(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let rows = &record.drops;
    let mut m = vec![outcome(record)];
    let drift = area_drift(rows);
    m.push(Measure::stated(
        "joint area, largest change",
        format!("{:.3}%", 100.0 * drift),
        Some((&format!("≤ {}%", 100.0 * targets::BODY_AREA), drift <= targets::BODY_AREA)),
    ));
    m.extend(radii(scene, rows));
    let last = last_drop(rows);
    let r_eq = last.r_eq;
    m.push(Measure::stated("a_2 at the end", format!("{:.3}", last.a2), None));
    let end = record.samples.last().map_or(0.0, |s| s.time);
    let settled: Vec<f64> = record
        .samples
        .iter()
        .filter(|s| s.time >= (1.0 - SETTLED_SHARE) * end)
        .map(|s| s.interior_pressure)
        .collect();
    let pressure = settled.iter().sum::<f64>() / settled.len().max(1) as f64;
    m.push(Measure::against(
        format!("interior pressure, last {}% of the run", 100.0 * SETTLED_SHARE),
        pressure,
        scene.fluid.surface_tension / r_eq,
        Unit::Pascals,
        Some(targets::BODY_LAPLACE),
    ));
    let late: Vec<f64> = rows
        .iter()
        .filter(|d| d.drop == 0 && d.time >= (1.0 - SETTLED_SHARE) * end)
        .map(|d| d.a2 * d.a2)
        .collect();
    let mean_a2_squared = late.iter().sum::<f64>() / late.len().max(1) as f64;
    m.push(Measure::against(
        format!("the same, against the swinging drop's (T33, <a_2²> = {mean_a2_squared:.4})"),
        pressure,
        theory::swinging_interior_pressure(scene.fluid.surface_tension, r_eq, mean_a2_squared),
        Unit::Pascals,
        None,
    ));
    m.extend(late_mode(scene, rows, 2, r_eq));
    m
}

/// The first body's radius (m): the drops of the neck scene are equal circles.
fn first_radius(scene: &Scene) -> f64 {
    bodies_of(scene).first().and_then(|b| b.circle.as_ref()).map_or(f64::NAN, |c| c.radius)
}

fn neck(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let a = first_radius(scene);
    let scale = scene.fluid.viscosity * a / scene.fluid.surface_tension;
    let spacing = scene.geometry.spacing();
    let mut m = vec![Measure::stated(
        "Oh, μa/σ",
        format!("{:.2}, {:.2} ms", theory::ohnesorge(&scene.fluid, a), 1e3 * scale),
        None,
    )];
    for s in record.snapshots.iter().filter(|s| s.time > 0.0) {
        let tau = s.time / scale;
        if !(0.1..=2.5).contains(&tau) {
            continue;
        }
        let x: Vec<DVec2> = s.particles.iter().map(|p| p.x).collect();
        let target = (tau >= targets::HOPPER_FROM - 1e-9).then_some(targets::HOPPER_NECK);
        m.push(Measure::against(
            format!("neck r_n/a at τ = {tau:.2}"),
            neck_half_width(&x, spacing) / a,
            hopper_neck(tau),
            Unit::Ratio,
            target,
        ));
    }
    m
}

fn collision(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let rows = &record.drops;
    let first: Vec<&Drop> = rows.iter().take_while(|d| d.time == rows[0].time).collect();
    let rho = scene.fluid.density;
    let (one_p, one_r) = first
        .iter()
        .map(|d| (rho * d.area * d.vx.hypot(d.vy), d.r_eq))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    let we = rho * scene.geometry.speed_differences().powi(2) * 2.0 * one_r / scene.fluid.surface_tension;
    let s = &record.samples;
    let p0 = DVec2::new(s[0].momentum_x, s[0].momentum_y);
    let dp = s.iter().map(|x| (DVec2::new(x.momentum_x, x.momentum_y) - p0).length()).fold(0.0, f64::max);
    let l0 = s[0].angular_momentum;
    let dl = s.iter().map(|x| (x.angular_momentum - l0).abs()).fold(0.0, f64::max);
    // A head-on collision's angular momentum is the fill's, near zero: its drift is read against one drop's p r.
    let off_centre = l0.abs() > 0.1 * one_p * one_r;
    let mut m = vec![
        Measure::stated("We = ρ (ΔU)² (2r) / σ", format!("{we:.1}"), None),
        outcome(record),
        Measure::stated(
            "momentum drift / one drop's",
            format!("{:.1e}", dp / one_p),
            Some((
                &format!("≤ {}%", 100.0 * targets::COLLISION_MOMENTUM),
                dp / one_p <= targets::COLLISION_MOMENTUM,
            )),
        ),
    ];
    if off_centre {
        let rel = dl / l0.abs();
        m.push(Measure::stated(
            "angular momentum drift / its start",
            format!("{:.2}%", 100.0 * rel),
            Some((&format!("≤ {}%", 100.0 * targets::COLLISION_ANGULAR), rel <= targets::COLLISION_ANGULAR)),
        ));
    } else {
        m.push(Measure::stated(
            "angular momentum drift / one drop's p r",
            format!("{:.2}%", 100.0 * dl / (one_p * one_r)),
            None,
        ));
    }
    m.push(Measure::stated(
        "centre-of-mass drift / r",
        format!("{:.1e}", centre_of_mass_drift(&record.snapshots) / one_r),
        None,
    ));
    m
}

/// The largest distance of the centre of mass at a snapshot from where the first snapshot's
/// centre of mass and momentum put it (m): zero for any internal forces.
fn centre_of_mass_drift(snapshots: &[Snapshot]) -> f64 {
    let state = |s: &Snapshot| {
        let mass: f64 = s.particles.iter().map(|p| p.mass).sum();
        let x = s.particles.iter().map(|p| p.mass * p.x).sum::<DVec2>() / mass;
        let v = s.particles.iter().map(|p| p.mass * p.v).sum::<DVec2>() / mass;
        (s.time, x, v)
    };
    let Some((t0, x0, v0)) = snapshots.first().map(state) else { return f64::NAN };
    snapshots.iter().map(state).map(|(t, x, _)| (x - x0 - v0 * (t - t0)).length()).fold(0.0, f64::max)
}

fn sheet(scene: &Scene, record: &RunRecord) -> Vec<Measure> {
    let Some(r) = bodies_of(scene).first().and_then(|b| b.rectangle.as_ref()) else { return Vec::new() };
    let thickness = r.size.x.min(r.size.y);
    let along = DVec2::from_angle(r.angle).rotate(if r.size.x >= r.size.y { DVec2::X } else { DVec2::Y });
    let f = &scene.fluid;
    let culick = (2.0 * f.surface_tension / (f.density * thickness)).sqrt();
    let sheet = Sheet { centre: r.center, along, thickness };
    let particles = |s: &Snapshot| s.particles.iter().map(|p| (p.x, p.v, p.mass)).collect::<Vec<_>>();
    // T32's balance holds while the middle is at rest: no flux of momentum crosses it but 2 sigma.
    let ratios: Vec<(f64, f64)> = record
        .snapshots
        .iter()
        .filter(|s| s.time > 0.0)
        .map(|s| (s.time, particles(s)))
        .take_while(|(_, p)| sheet.middle_at_rest(p.iter().copied(), culick))
        .map(|(t, p)| (t, -sheet.half_momentum(p.into_iter()) / (2.0 * f.surface_tension * t)))
        .collect();
    let worst = ratios.iter().map(|&(_, r)| r).max_by(|a, b| (a - 1.0).abs().total_cmp(&(b - 1.0).abs()));
    let mut m = vec![match (worst, ratios.last()) {
        (Some(ratio), Some(&(last, _))) => Measure::against(
            format!(
                "half sheet's momentum / 2σt, worst of {} snapshots to {:.1} ms",
                ratios.len(),
                1e3 * last
            ),
            ratio,
            1.0,
            Unit::Ratio,
            Some(targets::SHEET_MOMENTUM),
        ),
        _ => Measure::missing(
            "half sheet's momentum / 2σt".into(),
            "no snapshot with the middle at rest",
            Unit::Ratio.show(1.0),
            Some(targets::SHEET_MOMENTUM),
        ),
    }];
    let quantity = format!("end speed once moved {SHEET_TRAVEL} h");
    m.push(match end_speed(&record.drops, SHEET_TRAVEL * thickness) {
        Some(v) => Measure::against(quantity, v, culick, Unit::MetresPerSecond, Some(targets::SHEET_SPEED)),
        None => Measure::missing(
            quantity,
            "the ends did not travel so far",
            Unit::MetresPerSecond.show(culick),
            Some(targets::SHEET_SPEED),
        ),
    });
    m
}

fn free_fall(scene: &Scene, rows: &[Drop]) -> Vec<Measure> {
    let g = scene.body_force.unwrap_or_default();
    let a = acceleration(rows).unwrap_or(DVec2::NAN);
    let start = &rows[0];
    let shape = rows
        .iter()
        .filter(|d| d.drop == 0)
        .map(|d| (d.a2 - start.a2).abs().max((d.a3 - start.a3).abs()).max((d.a4 - start.a4).abs()))
        .fold(0.0, f64::max);
    vec![
        Measure::against(
            "centroid acceleration along g".into(),
            a.dot(g.normalize_or_zero()),
            g.length(),
            Unit::Accel,
            Some(targets::FREE_FALL),
        ),
        Measure::stated(
            "sideways acceleration",
            Unit::Accel.show(a.perp_dot(g.normalize_or_zero()).abs()),
            None,
        ),
        Measure::stated("largest change of a_2, a_3, a_4", format!("{shape:.4}"), None),
    ]
}

/// The snapshots a figure shows of a case: its first and its last.
pub fn shown(record: &RunRecord) -> Vec<&Snapshot> {
    match (record.snapshots.first(), record.snapshots.last()) {
        (Some(a), Some(b)) if record.snapshots.len() > 1 => vec![a, b],
        (Some(a), _) => vec![a],
        _ => Vec::new(),
    }
}
