//! A case of the report: what it is for ([`Role`], and the ablation's [`Technique`]), its scene,
//! and its typed result ([`CaseResult`]) with the [`Target`] it is held to. Below the plan, the
//! Liquids section and the results, which all speak of cases.

use crate::analysis::SettledSurface;
use crate::run::{Ending, ModeTwo, Oscillation, Outcome, RunRecord, TroughPeriod};
use crate::scene::{RingDrop, Scene};
use anyhow::{Context, Result};

/// The paper's ring-packed drop of a report scene: every scene of the paper's sections and the
/// Liquids section is one (the Bodies section's are not).
pub(super) fn ring(scene: &Scene) -> &RingDrop {
    scene.ring().expect("the paper's sections and the liquids run the paper's ring-packed drop")
}

/// How much the report runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Depth {
    /// Every section on the coarsest cases, in under a minute: a smoke run.
    Quick,
    /// The paper's tables (N up to 2791) and the liquids at N = 1261, in minutes.
    Default,
    /// Everything: N = 4921, the liquids at N = 4921, the ablation and the stability map.
    Full,
}

impl Depth {
    /// The command's flag for it, as report.md names it.
    pub fn flag(self) -> &'static str {
        match self {
            Self::Quick => " --quick",
            Self::Default => "",
            Self::Full => " --full",
        }
    }
}

/// A technique switched against the defaults of a physics-only scene (Verlet, Monaghan-Cleary
/// viscosity, the tangent CSF delta with a fifth of its Laplace pressure in the particles and the
/// rest on the polygon, shifting C = 1, no other term): the paper's leapfrog, Morris, surface
/// spacing, all of the Laplace pressure in the particles or all on the polygon in place of the
/// default, shifting off, or another term on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Technique {
    Leapfrog,
    Morris,
    SurfaceSpacing,
    LaplaceInParticles,
    LaplaceOnPolygon,
    NoShifting,
    DensityDiffusion,
    TensileControl,
}

impl Technique {
    pub const ALL: [Self; 8] = [
        Self::Leapfrog,
        Self::Morris,
        Self::SurfaceSpacing,
        Self::LaplaceInParticles,
        Self::LaplaceOnPolygon,
        Self::NoShifting,
        Self::DensityDiffusion,
        Self::TensileControl,
    ];

    /// The scene override that switches it; also its label. delta = 0.1 is Molteni &
    /// Colagrossi's.
    pub fn set(self) -> &'static str {
        match self {
            Self::Leapfrog => "numerics.integrator=leapfrog",
            Self::Morris => "numerics.viscous_operator=morris",
            Self::SurfaceSpacing => "surface_tension.delta=surface_spacing",
            Self::LaplaceInParticles => "numerics.laplace_pressure_in_particles=1",
            Self::LaplaceOnPolygon => "numerics.laplace_pressure_in_particles=0",
            Self::NoShifting => "numerics.shifting=0",
            Self::DensityDiffusion => "numerics.density_diffusion=0.1",
            Self::TensileControl => "numerics.tensile_control=true",
        }
    }

    /// A short name for case directories.
    pub(super) fn slug(self) -> &'static str {
        match self {
            Self::Leapfrog => "leapfrog",
            Self::Morris => "morris",
            Self::SurfaceSpacing => "surface_spacing",
            Self::LaplaceInParticles => "laplace_in_particles",
            Self::LaplaceOnPolygon => "laplace_on_polygon",
            Self::NoShifting => "no_shifting",
            Self::DensityDiffusion => "diffusion",
            Self::TensileControl => "tensile",
        }
    }
}

/// What a case is for.
#[derive(Clone, Debug, PartialEq)]
pub enum Role {
    /// One radius of the IIF calibration at a spacing.
    Calibration,
    /// IIF at the paper's strength, as given.
    PaperIif,
    Static,
    Oscillating,
    /// The oscillating droplet with the paper's literal delta.
    Literal,
    /// One factor of the error budget changed from the CSF case at the same spacing.
    Budget {
        factor: &'static str,
        value: &'static str,
    },
    /// A liquid of the Liquids section: the defaults (no technique) or one technique on; a run
    /// of the matrix, or of the ablation (which runs its defaults at its own length).
    Liquid {
        case: &'static str,
        technique: Option<Technique>,
        ablation: bool,
    },
    /// A cell of the Liquids section's stability map: Oh at R_eq, theta in pi.
    StabilityCell {
        ohnesorge: f64,
        theta: f64,
    },
    /// A scene of the Bodies section (its file stem), its bodies' speeds times `speed`.
    Body {
        scene: &'static str,
        speed: f64,
    },
    /// A case of the Walls section.
    Wall(super::walls::WallCase),
}

/// A case to run: its directory under `cases/`, what it is for, and its scene.
pub struct Case {
    pub name: String,
    pub role: Role,
    pub scene: Scene,
}

impl Case {
    pub(super) fn new(name: String, role: Role, base: &str, overrides: &[String]) -> Result<Self> {
        let scene = Scene::parse(base, overrides).with_context(|| format!("case {name}"))?;
        Ok(Self { name, role, scene })
    }

    /// A case named `<prefix>_<N>` after its particle count.
    pub(super) fn counted(prefix: &str, role: Role, base: &str, overrides: &[String]) -> Result<Self> {
        let scene = Scene::parse(base, overrides).with_context(|| format!("case {prefix}"))?;
        Ok(Self { name: format!("{prefix}_{}", scene.geometry.particles()), role, scene })
    }
}

/// The physics of one case (its cost left out: it does not repeat).
#[derive(Clone, Debug, PartialEq)]
pub struct CaseResult {
    /// Its directory under `cases/`.
    pub name: String,
    pub role: Role,
    pub scene: Scene,
    pub particles: usize,
    pub ending: Ending,
    /// max |rho/rho0 - 1| over the run, and over the first period.
    pub max_density_deviation: f64,
    pub max_density_deviation_first_period: f64,
    pub oscillation: Option<Oscillation>,
    pub trough: Option<TroughPeriod>,
    pub settled: Option<SettledSurface>,
    /// Mean fraction of particles with a neighbour closer than Δs/2: over the second half of
    /// a static run, over the whole of an oscillating one.
    pub close_pair_fraction: f64,
}

impl CaseResult {
    pub fn new(case: &Case, record: &RunRecord) -> Self {
        let s = &record.summary;
        let end = record.samples.last().map_or(0.0, |x| x.time);
        let released = s.scene.ring().is_some_and(|g| g.stretch_theta.is_some());
        let start = if released { 0.0 } else { 0.5 * end };
        let window: Vec<f64> =
            record.samples.iter().filter(|x| x.time >= start).map(|x| x.close_pair_fraction).collect();
        Self {
            name: case.name.clone(),
            role: case.role.clone(),
            scene: s.scene.clone(),
            particles: s.particles,
            ending: s.ending.clone(),
            max_density_deviation: s.max_density_deviation,
            max_density_deviation_first_period: s.max_density_deviation_first_period,
            oscillation: s.oscillation.clone(),
            trough: s.mode2_trough_period.clone(),
            settled: s.settled.clone(),
            close_pair_fraction: window.iter().sum::<f64>() / window.len().max(1) as f64,
        }
    }

    pub fn model(&self) -> &'static str {
        self.scene.model()
    }

    /// Δs (m).
    pub fn spacing(&self) -> f64 {
        self.scene.geometry.spacing()
    }

    pub fn completed(&self) -> bool {
        self.ending.outcome == Outcome::Completed
    }

    pub fn mode2(&self) -> Option<&ModeTwo> {
        self.oscillation.as_ref().and_then(|o| o.mode2.as_ref())
    }

    /// The settled surface of a completed run.
    pub fn settled(&self) -> Option<&SettledSurface> {
        self.settled.as_ref().filter(|_| self.completed())
    }

    /// The settled interior pressure against the Laplace jump sigma/R_eq.
    pub fn pressure_error_vs_req(&self) -> Option<f64> {
        let laplace = self.scene.fluid.surface_tension / ring(&self.scene).equivalent_radius();
        self.settled().map(|s| s.interior_pressure / laplace - 1.0)
    }
}

/// A target as the table states it, and whether the value meets it.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    pub text: String,
    pub met: bool,
}

impl Target {
    /// A target met or not as `met` says, described by `text`.
    pub(super) fn stated(text: &str, met: bool) -> Self {
        Self { text: text.to_owned(), met }
    }

    pub(super) fn at_most(bound: f64, value: f64) -> Self {
        Self { text: format!("≤ {}%", percent(bound)), met: value.abs() <= bound }
    }

    pub(super) fn finest(bound: f64, value: f64) -> Self {
        Self { text: format!("≤ {}% at finest", percent(bound)), met: value.abs() <= bound }
    }

    pub(super) fn within(bound: f64, value: f64) -> Self {
        Self { text: format!("within {}%", percent(bound)), met: value.abs() <= bound }
    }

    pub(super) fn below(bound: f64, value: f64) -> Self {
        Self { text: format!("< {bound:e}"), met: value < bound }
    }
}

/// A fraction in percent with at most two decimals and no trailing zeros: 0.004 is "0.4".
pub(super) fn percent(x: f64) -> String {
    let text = format!("{:.2}", 100.0 * x);
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}
