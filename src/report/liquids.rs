//! The report's Liquids section: what it runs and its typed results. The
//! physics-only scenes of `scenarios/liquids/` at two resolutions with the engine's defaults,
//! an ablation that switches each stabilisation technique on in turn, and a stability map of
//! the 2 mm water drop over Oh (by its viscosity) and the release eccentricity theta. Every
//! number is set against the exact linear mode 2 at R_eq (docs/theory.md section 8) and the issue's
//! targets in [`targets`](crate::targets).

use super::case::{Case, CaseResult, Depth, Role, Target, Technique};
use crate::analysis::theory::{self, Mode};
use crate::report::case::ring;
use crate::scene::Scene;
use crate::targets;
use anyhow::{Context, Result};
use droplet_systems::params::Fluid;

/// What a liquid case checks besides its outcome.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LiquidKind {
    /// Small amplitude: period and damping against the exact theory.
    Linear,
    /// No viscosity: the period, and the amplitude lost per period (all of it numerical).
    Inviscid,
    /// theta = 0.75 pi: nonlinear, so its stability and its period shift.
    LargeDeformation,
}

/// One scene of the liquids matrix.
pub struct Liquid {
    /// Its file stem under `scenarios/liquids/`.
    pub name: &'static str,
    pub label: &'static str,
    pub kind: LiquidKind,
    text: &'static str,
}

/// A [`Liquid`] from its file stem, label and kind.
macro_rules! liquid {
    ($name:literal, $label:literal, $kind:ident) => {
        Liquid {
            name: $name,
            label: $label,
            kind: LiquidKind::$kind,
            text: include_str!(concat!("../../scenarios/liquids/", $name, ".yaml")),
        }
    };
}

/// The matrix as shipped, included so that the report and the scenes cannot drift apart.
pub const LIQUIDS: [Liquid; 6] = [
    liquid!("water_paper_drop", "water, the paper's drop", Linear),
    liquid!("water_inviscid", "water, no viscosity", Inviscid),
    liquid!("water_apfel_drop", "water, Apfel's drop", Linear),
    liquid!("glycerol_water_60", "glycerol-water 60%", Linear),
    liquid!("water_100x_viscosity", "100× water's viscosity", Linear),
    liquid!("water_large_deformation", "water, θ = 0.75π", LargeDeformation),
];

/// The case the stability map varies, and the large deformation's small-amplitude twin.
const MAP_BASE: &str = "water_paper_drop";

fn liquid(name: &str) -> Option<&'static Liquid> {
    LIQUIDS.iter().find(|l| l.name == name)
}

/// What a physics-only scene gets (`numerics` and `surface_tension.delta` left out).
pub const DEFAULTS: &str = "Verlet, Monaghan-Cleary viscosity, the tangent delta (the alpha-shape line tension), shifting C = 1 below Oh = 0.1";

/// The label of a configuration: the default, or the technique's override.
pub fn configuration(technique: Option<Technique>) -> &'static str {
    technique.map_or("default (Verlet, Monaghan-Cleary, tangents, shifting)", Technique::set)
}

/// Periods the issue asks a small-amplitude case to stay stable for, and the large deformation.
const STABLE_PERIODS: f64 = 20.0;
const LARGE_DEFORMATION_PERIODS: f64 = 5.0;
/// The map's cells at and beyond this eccentricity (in pi) run as the large deformation does.
const LARGE_DEFORMATION_THETA: f64 = 0.75;
/// A run to 5% of the start lasts this much longer than ln 20/gamma, as the scenes' headers do.
const FIVE_PERCENT_MARGIN: f64 = 1.1;
/// Every case runs at least this many exact periods: a_2 needs its second maximum, and the
/// fall after it, to give a period (100 times water's viscosity reaches 5% in 1.5 periods).
const MEASURED_PERIODS: f64 = 2.0;

/// What the Liquids section runs.
pub struct LiquidsPlan {
    /// R/Δs of each resolution of the matrix (20 and 40 give N = 1261 and 4921), each with its
    /// cap on a case's length in exact periods (none: the scene's own end).
    pub divisions: Vec<(u32, Option<f64>)>,
    /// The ablation's cases, their R/Δs and their cap in exact periods; the ablation runs its
    /// own defaults at that length, so that every row of it measures over the same periods.
    pub ablation_cases: Vec<&'static str>,
    pub ablation_divisions: u32,
    pub ablation_periods: Option<f64>,
    /// The cap on the map's cases, in exact periods (`--quick`).
    pub map_periods: Option<f64>,
    /// The map's Ohnesorge numbers (at R_eq), eccentricities (in pi) and R/Δs.
    pub map_ohnesorge: Vec<f64>,
    pub map_theta: Vec<f64>,
    pub map_divisions: u32,
}

/// Periods the matrix runs at N = 4921, and the ablation, in the full report: the period and
/// damping converge in five, and the twenty that stability asks are run at N = 1261 by the
/// matrix and the map (a 20-period N = 4921 liquid costs half an hour of a core).
const MEASURED_CONVERGED_PERIODS: f64 = 5.0;

impl LiquidsPlan {
    pub fn new(depth: Depth) -> Self {
        match depth {
            Depth::Quick => Self {
                divisions: vec![(10, Some(MEASURED_PERIODS))],
                ablation_cases: vec!["glycerol_water_60"],
                ablation_divisions: 10,
                ablation_periods: Some(MEASURED_PERIODS),
                map_periods: Some(MEASURED_PERIODS),
                map_ohnesorge: vec![3e-3, 0.1],
                map_theta: vec![0.55, 0.75],
                map_divisions: 10,
            },
            // The matrix at N = 1261 to each scene's end; the studies are the full report's.
            Depth::Default => Self {
                divisions: vec![(20, None)],
                ablation_cases: Vec::new(),
                ablation_divisions: 20,
                ablation_periods: None,
                map_periods: None,
                map_ohnesorge: Vec::new(),
                map_theta: Vec::new(),
                map_divisions: 20,
            },
            Depth::Full => Self {
                divisions: vec![(20, None), (40, Some(MEASURED_CONVERGED_PERIODS))],
                ablation_cases: vec!["water_paper_drop", "glycerol_water_60", "water_100x_viscosity"],
                ablation_divisions: 20,
                ablation_periods: Some(MEASURED_CONVERGED_PERIODS),
                map_periods: None,
                map_ohnesorge: vec![1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3],
                map_theta: vec![0.55, 0.65, 0.75],
                map_divisions: 20,
            },
        }
    }

    /// The matrix, the ablation (its defaults, then each technique) and the map, as cases.
    pub fn cases(&self) -> Result<Vec<Case>> {
        let mut cases = Vec::new();
        for l in &LIQUIDS {
            for &(div, cap) in &self.divisions {
                cases.push(self.liquid_case(l, div, cap)?);
            }
        }
        for name in &self.ablation_cases {
            let l = liquid(name).with_context(|| format!("no liquid {name}"))?;
            for t in std::iter::once(None).chain(Technique::ALL.map(Some)) {
                cases.push(self.ablation_case(l, t)?);
            }
        }
        let base = liquid(MAP_BASE).context("the map's base scene")?;
        for &theta in &self.map_theta {
            for &oh in &self.map_ohnesorge {
                cases.push(self.map_case(base, oh, theta)?);
            }
        }
        Ok(cases)
    }

    /// The matrix's scene `l` at R/Δs = `div`, to its scene's end or `cap` periods.
    fn liquid_case(&self, l: &'static Liquid, div: u32, cap: Option<f64>) -> Result<Case> {
        let (scene, overrides) = capped(l, div, None, cap)?;
        let name = format!("liquid_{}_{}", l.name, ring(&scene).particles());
        Case::new(name, Role::Liquid { case: l.name, technique: None, ablation: false }, l.text, &overrides)
    }

    /// The ablation's run of `l` with `technique` on (the defaults for none).
    fn ablation_case(&self, l: &'static Liquid, technique: Option<Technique>) -> Result<Case> {
        let (scene, overrides) = capped(l, self.ablation_divisions, technique, self.ablation_periods)?;
        let name = format!(
            "ablation_{}_{}_{}",
            l.name,
            ring(&scene).particles(),
            technique.map_or("defaults", Technique::slug)
        );
        Case::new(name, Role::Liquid { case: l.name, technique, ablation: true }, l.text, &overrides)
    }

    /// The map's base drop at Oh (at R_eq) and theta (in pi), for as long as a matrix case
    /// would run: 20 periods or until a_2 falls to 5% (at least two), 5 for a large deformation.
    fn map_case(&self, base: &'static Liquid, ohnesorge: f64, theta: f64) -> Result<Case> {
        let mut overrides = vec![spacing(base.text, self.map_divisions)?];
        let scene = Scene::parse(base.text, &overrides)?;
        let (g, mut fluid) = (ring(&scene), scene.fluid.clone());
        fluid.viscosity = ohnesorge * (fluid.density * fluid.surface_tension * g.equivalent_radius()).sqrt();
        let mode = theory::viscous_mode(2, &fluid, g.equivalent_radius())?;
        let period = mode.period().context("a map cell beyond the overdamped limit")?;
        let end = if theta >= LARGE_DEFORMATION_THETA {
            LARGE_DEFORMATION_PERIODS * period
        } else {
            (STABLE_PERIODS * period).min(FIVE_PERCENT_MARGIN * 20f64.ln() / mode.decay_rate())
        };
        let end = length(&scene, &fluid, end, self.map_periods)?;
        overrides.extend([
            format!("fluid.viscosity={:e}", fluid.viscosity),
            format!("geometry.stretch_theta={}", theta * std::f64::consts::PI),
            format!("run.end_time={end}"),
        ]);
        let name = format!("map_oh{ohnesorge:e}_theta{theta}pi_{}", g.particles());
        Case::new(name, Role::StabilityCell { ohnesorge, theta }, base.text, &overrides)
    }
}

/// The scene `l` at R/Δs = `div` with `technique` on, to its scene's end or `cap` periods, and
/// the overrides that give it.
fn capped(
    l: &'static Liquid,
    div: u32,
    technique: Option<Technique>,
    cap: Option<f64>,
) -> Result<(Scene, Vec<String>)> {
    let mut overrides = vec![spacing(l.text, div)?];
    overrides.extend(technique.map(|t| t.set().to_owned()));
    let scene = Scene::parse(l.text, &overrides).with_context(|| format!("liquid {}", l.name))?;
    let scene_end = scene.run.end_time.with_context(|| format!("liquid {} has no end time", l.name))?;
    let end = length(&scene, &scene.fluid, scene_end, cap)?;
    if end != scene_end {
        overrides.push(format!("run.end_time={end}"));
    }
    Ok((scene, overrides))
}

/// `end` (s) lengthened to [`MEASURED_PERIODS`] of the exact mode 2 of `fluid` in the scene's
/// geometry, then shortened to `cap` periods.
fn length(scene: &Scene, fluid: &Fluid, end: f64, cap: Option<f64>) -> Result<f64> {
    let Some(period) = theory::viscous_mode(2, fluid, ring(scene).equivalent_radius())?.period() else {
        return Ok(end);
    };
    let end = end.max(MEASURED_PERIODS * period);
    Ok(cap.map_or(end, |p| end.min(p * period)))
}

/// The override that gives the scene `text` R/Δs = `div`.
fn spacing(text: &str, div: u32) -> Result<String> {
    let radius = ring(&Scene::parse(text, &[])?).radius;
    Ok(format!("geometry.spacing={:e}", radius / f64::from(div)))
}

/// The exact linear mode 2 at the scene's R_eq.
fn exact(scene: &Scene) -> Result<Mode> {
    theory::viscous_mode(2, &scene.fluid, ring(scene).equivalent_radius())
}

/// One run of a liquid: a matrix row, or an ablation row.
#[derive(Clone, Debug, PartialEq)]
pub struct LiquidRow {
    pub case: &'static str,
    pub label: &'static str,
    pub kind: LiquidKind,
    /// None for the defaults.
    pub technique: Option<Technique>,
    /// Oh at R_eq.
    pub ohnesorge: f64,
    /// The exact mode 2 at R_eq: period (s) and damping rate (1/s).
    pub exact_period: f64,
    pub exact_damping: f64,
    pub result: CaseResult,
}

impl LiquidRow {
    fn new(l: &'static Liquid, technique: Option<Technique>, result: CaseResult) -> Self {
        // NaN (printed "—") where the theory failed: the case's summary says why.
        let mode = exact(&result.scene).ok();
        Self {
            case: l.name,
            label: l.label,
            kind: l.kind,
            technique,
            ohnesorge: theory::ohnesorge(&result.scene.fluid, ring(&result.scene).equivalent_radius()),
            exact_period: mode.and_then(|m| m.period()).unwrap_or(f64::NAN),
            exact_damping: mode.map_or(f64::NAN, |m| m.decay_rate()),
            result,
        }
    }

    /// The mode-2 period and damping rate measured (s, 1/s).
    pub fn period(&self) -> f64 {
        self.result.mode2().map_or(f64::NAN, |m| m.period)
    }

    pub fn damping(&self) -> f64 {
        self.result.mode2().and_then(|m| m.damping_rate).unwrap_or(f64::NAN)
    }

    /// Against the exact mode 2 at R_eq, as summary.json states them.
    pub fn period_error(&self) -> f64 {
        self.result.mode2().and_then(|m| m.period_error_vs_exact_req).unwrap_or(f64::NAN)
    }

    /// The same, the exact T lengthened for the run's amplitude: the discretisation's error.
    pub fn period_error_at_amplitude(&self) -> f64 {
        self.result.mode2().and_then(|m| m.period_error_vs_exact_req_at_amplitude).unwrap_or(f64::NAN)
    }

    pub fn damping_error(&self) -> f64 {
        self.result.mode2().and_then(|m| m.damping_error_vs_exact_req).unwrap_or(f64::NAN)
    }

    /// Periods until a_2 falls to 5% of its start at the measured rate.
    pub fn periods_to_5_percent(&self) -> f64 {
        let (gamma, period) = (self.damping(), self.period());
        if gamma > 0.0 { 20f64.ln() / (gamma * period) } else { f64::NAN }
    }

    /// The fraction of amplitude lost per period at the measured rate, 1 - exp(-gamma T).
    pub fn loss_per_period(&self) -> f64 {
        1.0 - (-self.damping() * self.period()).exp()
    }

    /// The damping bound at this Oh: 10% from Oh = 5e-3 up, 25% below.
    pub fn damping_bound(&self) -> f64 {
        if self.ohnesorge >= targets::LIQUID_LOW_OHNESORGE {
            targets::LIQUID_DAMPING_ERROR
        } else {
            targets::LIQUID_DAMPING_ERROR_LOW_OH
        }
    }
}

/// One cell of the stability map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapCell {
    /// Oh at R_eq, and theta in pi.
    pub ohnesorge: f64,
    pub theta: f64,
    pub result: CaseResult,
}

/// A claim of the section against one of the targets.
#[derive(Clone, Debug, PartialEq)]
pub struct LiquidClaim {
    /// The row it is about: its case and N.
    pub case: &'static str,
    pub particles: usize,
    pub about: Claimed,
    pub quantity: String,
    pub ours: String,
    /// None for a number the issue asks stated, not bounded.
    pub target: Option<Target>,
}

/// What a [`LiquidClaim`] is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Claimed {
    /// The run completes its length (the matrix's "stable").
    Stable,
    /// The mode-2 period against the exact T(R_eq).
    Period,
    /// The mode-2 damping against the exact gamma(R_eq).
    Damping,
    /// The amplitude lost per period, with no viscosity.
    Loss,
    /// The large deformation's period against the exact theory and its small-amplitude twin.
    PeriodShift,
}

/// Everything the Liquids section states.
#[derive(Clone, Debug, PartialEq)]
pub struct LiquidsResults {
    /// By case, then N.
    pub matrix: Vec<LiquidRow>,
    /// By case: the defaults, then each technique, in the plan's order.
    pub ablation: Vec<LiquidRow>,
    /// By theta, then Oh.
    pub map: Vec<MapCell>,
    /// Each resolution's cap on a case's length, in exact periods.
    pub divisions: Vec<(u32, Option<f64>)>,
    /// The ablation's cap, in exact periods.
    pub ablation_periods: Option<f64>,
    /// The map's axes.
    pub map_ohnesorge: Vec<f64>,
    pub map_theta: Vec<f64>,
    /// Against the targets at the matrix's finest N.
    pub claims: Vec<LiquidClaim>,
    /// N x steps of every case of the section.
    pub particle_steps: f64,
}

impl LiquidsResults {
    /// From the report's case results, in the plan's order.
    pub fn new(plan: &LiquidsPlan, results: &[&CaseResult]) -> Self {
        let mut matrix = Vec::new();
        let mut ablation = Vec::new();
        let mut map = Vec::new();
        for r in results {
            match &r.role {
                Role::Liquid { case, technique, ablation: in_ablation } => {
                    let Some(l) = liquid(case) else { continue };
                    let row = LiquidRow::new(l, *technique, (*r).clone());
                    if *in_ablation { ablation.push(row) } else { matrix.push(row) }
                }
                Role::StabilityCell { ohnesorge, theta } => {
                    map.push(MapCell { ohnesorge: *ohnesorge, theta: *theta, result: (*r).clone() })
                }
                _ => {}
            }
        }
        let at = |div: u32, row: &LiquidRow| {
            let g = ring(&row.result.scene);
            (g.radius / g.spacing).round() == f64::from(div)
        };
        let finest = plan.divisions.iter().map(|d| d.0).max().unwrap_or_default();
        let finest: Vec<&LiquidRow> = matrix.iter().filter(|r| at(finest, r)).collect();
        let particle_steps = results
            .iter()
            .filter(|r| matches!(r.role, Role::Liquid { .. } | Role::StabilityCell { .. }))
            .map(|r| r.particles as f64 * r.ending.step as f64)
            .sum();
        Self {
            claims: claims(&matrix, &finest),
            matrix,
            ablation,
            map,
            divisions: plan.divisions.clone(),
            ablation_periods: plan.ablation_periods,
            map_ohnesorge: plan.map_ohnesorge.clone(),
            map_theta: plan.map_theta.clone(),
            particle_steps,
        }
    }
}

/// The targets: every case stable at every N; at the finest N the period of each
/// small-amplitude case within 0.3%, the damping within 10% (25% below Oh = 5e-3), the
/// inviscid loss per period at most 0.5%; and the large deformation's period shift, stated.
fn claims(matrix: &[LiquidRow], finest: &[&LiquidRow]) -> Vec<LiquidClaim> {
    let pct = |x: f64| if x.is_finite() { format!("{:+.2}%", 100.0 * x) } else { "—".into() };
    let claim = |r: &LiquidRow, about: Claimed, quantity: String, ours: String, target: Option<Target>| {
        LiquidClaim { case: r.case, particles: r.result.particles, about, quantity, ours, target }
    };
    let mut claims: Vec<LiquidClaim> = matrix
        .iter()
        .map(|r| {
            let end = r.result.scene.run.end_time.unwrap_or(f64::NAN);
            let target = Target::stated(&format!("completes {end:.3} s"), r.result.completed());
            let ours = r.result.ending.outcome.status().to_owned();
            claim(r, Claimed::Stable, format!("stable, {}", r.label), ours, Some(target))
        })
        .collect();
    for r in finest {
        if r.kind != LiquidKind::LargeDeformation {
            // At the amplitude: the linear theory's T misses the release's own lengthening.
            let target = Target::within(targets::LIQUID_PERIOD_ERROR, r.period_error_at_amplitude());
            let quantity = format!("period vs exact T(R_eq) at its amplitude, {}", r.label);
            let ours =
                format!("{} ({} vs the linear T)", pct(r.period_error_at_amplitude()), pct(r.period_error()));
            claims.push(claim(r, Claimed::Period, quantity, ours, Some(target)));
        }
        claims.push(match r.kind {
            LiquidKind::Linear => claim(
                r,
                Claimed::Damping,
                format!("damping vs exact γ(R_eq), {} (Oh = {:.2e})", r.label, r.ohnesorge),
                pct(r.damping_error()),
                Some(Target::within(r.damping_bound(), r.damping_error())),
            ),
            LiquidKind::Inviscid => claim(
                r,
                Claimed::Loss,
                format!("amplitude loss per period, {}", r.label),
                pct(r.loss_per_period()),
                Some(Target::at_most(targets::INVISCID_LOSS_PER_PERIOD, r.loss_per_period())),
            ),
            LiquidKind::LargeDeformation => {
                let twin = finest.iter().find(|t| t.case == MAP_BASE).map_or(f64::NAN, |t| t.period());
                let ours = format!(
                    "{} vs exact T(R_eq), {} vs the θ = 0.55π drop",
                    pct(r.period_error()),
                    pct(r.period() / twin - 1.0)
                );
                claim(r, Claimed::PeriodShift, format!("period shift, {}", r.label), ours, None)
            }
        });
    }
    claims
}
