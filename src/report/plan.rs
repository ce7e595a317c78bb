//! What the report runs: the paper's cases for both models as the shipped scenes with
//! overrides (so the report and the scenes cannot drift apart), the IIF calibration runs,
//! the one-factor-at-a-time error budget of the period; the Liquids section's cases are
//! [`LiquidsPlan`]'s and the Bodies section's [`BodiesPlan`]'s and the Walls section's [`WallsPlan`]'s. The default report runs the paper's tables to N = 2791 and the liquids
//! at N = 1261; `--full` adds N = 4921, the liquids at N = 4921, their ablation and stability
//! map; `--quick` runs the same sections as `--full` on the coarsest cases and shorter times.

use super::bodies::BodiesPlan;
use super::case::{Case, Depth, Role};
use super::liquids::LiquidsPlan;
use super::walls::WallsPlan;
use crate::analysis::rayleigh_period;
use crate::report::case::ring;
use crate::scene::Scene;
use anyhow::{Context, Result};
use std::f64::consts::PI;

pub(super) const STATIC_BASE: &str = include_str!("../../scenarios/paper/static_csf_331.yaml");
pub(super) const OSCILLATING_BASE: &str = include_str!("../../scenarios/paper/oscillating_csf_1261.yaml");

/// IIF needs a stiffer equation of state than CSF: at the calibrated strength the bulk
/// virial of the pair force (about 2 kPa) compresses the fluid by several percent and fails
/// the 10% density limit within the first millisecond at c_s = 5 m/s, and at N >= 1261 at
/// c_s = 10 m/s.
pub(super) const IIF_SOUND_SPEED: f64 = 20.0;
/// Sound speed of the calibration runs (m/s): at their small strength 10 m/s keeps the
/// fluid within 1%, at half the cost of IIF_SOUND_SPEED.
pub(super) const CALIBRATION_SOUND_SPEED: f64 = 10.0;
/// Strength of the calibration runs (N/m): small, so that the response is linear in it.
pub(super) const IIF_REFERENCE_STRENGTH: f64 = 0.001;
/// The paper's "0.012 for water", evaluated as given (as N/m, with the paper's c_s).
pub(super) const IIF_PAPER_STRENGTH: f64 = 0.012;
/// Radii of the two-radius Laplace calibration (m).
pub(super) const CALIBRATION_RADII: [f64; 2] = [1.0e-3, 2.0e-3];
/// Kinematic viscosity of the calibration runs, as a multiple of c_s h (m^2/s). Viscosity
/// does not enter the Laplace pressure; it damps the breathing mode, whose ringing (tens of
/// Pa) would swamp the pressure difference between the radii (a few Pa). The leapfrog update
/// (Eq. 17) is unstable on the viscous term between its Euler steps, so nu is held at
/// lambda dt = 3.1 nu dt / h^2 ~ 0.05 (runs at 0.155 clumped within 300 steps).
pub(super) const CALIBRATION_NU_OVER_CH: f64 = 0.06;
/// The paper's time of largest density deviation (s), where the density field is shown.
pub(super) const PAPER_WORST_DENSITY_TIME: f64 = 0.015;

/// What to run.
pub struct Plan {
    pub depth: Depth,
    /// Spacings of the static droplet and the oscillating one (m).
    pub static_spacings: Vec<f64>,
    pub oscillating_spacings: Vec<f64>,
    /// Spacings at which IIF is calibrated (m).
    pub calibration_spacings: Vec<f64>,
    /// s
    pub static_end: f64,
    pub oscillating_end: f64,
    /// Long enough for the 2 mm droplet's breathing mode to die out (s).
    pub calibration_end: f64,
    /// Run the one-factor-at-a-time error budget of the period.
    pub budget: bool,
    pub liquids: LiquidsPlan,
    pub bodies: BodiesPlan,
    pub walls: WallsPlan,
}

impl Plan {
    pub fn new(depth: Depth) -> Self {
        let (liquids, bodies, walls) =
            (LiquidsPlan::new(depth), BodiesPlan::new(depth), WallsPlan::new(depth));
        match depth {
            Depth::Quick => Self {
                depth,
                static_spacings: vec![1.0e-4],
                oscillating_spacings: vec![1.0e-4],
                calibration_spacings: vec![1.0e-4],
                static_end: 0.02,
                oscillating_end: 0.037,
                calibration_end: 0.03,
                budget: false,
                liquids,
                bodies,
                walls,
            },
            Depth::Default => Self {
                depth,
                static_spacings: vec![1.0e-4, 5.0e-5],
                oscillating_spacings: vec![1.0e-4, 2.0e-3 / 30.0],
                calibration_spacings: vec![1.0e-4],
                static_end: 0.04,
                oscillating_end: 0.095,
                calibration_end: 0.08,
                budget: true,
                liquids,
                bodies,
                walls,
            },
            Depth::Full => Self {
                depth,
                static_spacings: vec![1.0e-4, 5.0e-5, 2.5e-5],
                oscillating_spacings: vec![1.0e-4, 2.0e-3 / 30.0, 5.0e-5],
                calibration_spacings: vec![1.0e-4, 5.0e-5],
                static_end: 0.04,
                oscillating_end: 0.095,
                calibration_end: 0.08,
                budget: true,
                liquids,
                bodies,
                walls,
            },
        }
    }

    /// The static droplet's scene as shipped: its fluid is the one the report compares with.
    pub fn static_scene() -> Result<Scene> {
        Scene::parse(STATIC_BASE, &[])
    }

    /// The oscillating droplet's scene as shipped.
    pub fn oscillating_scene() -> Result<Scene> {
        Scene::parse(OSCILLATING_BASE, &[])
    }

    /// Snapshot times of the oscillating droplet (s): a period of the coarsest case in
    /// quarters (to the millisecond, as the figures show them), and the paper's time of
    /// largest density deviation.
    pub fn snapshot_times(&self) -> Result<Vec<f64>> {
        let dx = self.oscillating_spacings.first().copied().context("no oscillating case")?;
        let scene = Scene::parse(OSCILLATING_BASE, &[format!("geometry.spacing={dx:e}")])?;
        let f = &scene.fluid;
        let period = rayleigh_period(f.density, f.surface_tension, ring(&scene).equivalent_radius());
        let mut times: Vec<f64> = (0..5).map(|k| (1e3 * period * f64::from(k) / 4.0).round() / 1e3).collect();
        times.push(PAPER_WORST_DENSITY_TIME);
        times.sort_by(f64::total_cmp);
        Ok(times)
    }

    /// The calibration runs at `spacing`, one per radius of [`CALIBRATION_RADII`].
    pub fn calibration_cases(&self, spacing: f64) -> Result<Vec<Case>> {
        let density = Self::static_scene()?.fluid.density;
        CALIBRATION_RADII
            .into_iter()
            .map(|radius| {
                let name = format!("calibrate_iif_dx{:.0}um_R{:.0}mm", spacing * 1e6, radius * 1e3);
                // Dynamic viscosity for nu = CALIBRATION_NU_OVER_CH c_s h, with h = Δs.
                let viscosity = density * CALIBRATION_NU_OVER_CH * CALIBRATION_SOUND_SPEED * spacing;
                let overrides = [
                    format!("geometry.radius={radius:e}"),
                    format!("geometry.spacing={spacing:e}"),
                    "geometry.laplace_start=false".into(),
                    format!("fluid.viscosity={viscosity:e}"),
                    format!("fluid.sound_speed={CALIBRATION_SOUND_SPEED}"),
                    format!("surface_tension={{model: iif, strength: {IIF_REFERENCE_STRENGTH}}}"),
                    format!("run.end_time={}", self.calibration_end),
                ];
                Case::new(name, Role::Calibration, STATIC_BASE, &overrides)
            })
            .collect()
    }

    /// Every case that needs no calibrated strength, the calibration runs first: the IIF cases
    /// wait for them.
    pub fn independent_cases(&self) -> Result<Vec<Case>> {
        let mut cases = Vec::new();
        for &dx in &self.calibration_spacings {
            cases.extend(self.calibration_cases(dx)?);
        }
        cases.push(Case::new(
            "static_iif_paper_strength".into(),
            Role::PaperIif,
            STATIC_BASE,
            &[
                "geometry.laplace_start=false".into(),
                format!("surface_tension={{model: iif, strength: {IIF_PAPER_STRENGTH}}}"),
                format!("run.end_time={}", self.static_end),
            ],
        )?);
        for &dx in &self.static_spacings {
            cases.push(Case::counted("static_csf", Role::Static, STATIC_BASE, &self.static_overrides(dx))?);
        }
        let oscillating = self.oscillating_overrides()?;
        for &dx in &self.oscillating_spacings {
            let mut o = vec![format!("geometry.spacing={dx:e}")];
            o.extend(oscillating.iter().cloned());
            cases.push(Case::counted("oscillating_csf", Role::Oscillating, OSCILLATING_BASE, &o)?);
        }
        let end = format!("run.end_time={}", self.oscillating_end);
        cases.push(Case::counted(
            "oscillating_csf_literal",
            Role::Literal,
            OSCILLATING_BASE,
            &["surface_tension={model: csf, delta: literal}".into(), end.clone()],
        )?);
        if self.budget {
            cases.extend(self.budget_cases(&end)?);
        }
        Ok(cases)
    }

    /// The IIF cases at the strength `strength_for` gives at each spacing.
    pub fn iif_cases(&self, strength_for: impl Fn(f64) -> f64) -> Result<Vec<Case>> {
        let iif = |dx: f64| {
            vec![
                format!("geometry.spacing={dx:e}"),
                // IIF's interior pressure is not sigma/R_eq (see the calibration), so it starts at 0.
                "geometry.laplace_start=false".into(),
                format!("fluid.sound_speed={IIF_SOUND_SPEED}"),
                format!("surface_tension={{model: iif, strength: {:.6}}}", strength_for(dx)),
            ]
        };
        let mut cases = Vec::new();
        for &dx in &self.static_spacings {
            let mut o = iif(dx);
            o.extend(self.static_overrides(dx).into_iter().skip(1));
            cases.push(Case::counted("static_iif", Role::Static, STATIC_BASE, &o)?);
        }
        let oscillating = self.oscillating_overrides()?;
        for &dx in &self.oscillating_spacings {
            let mut o = iif(dx);
            o.extend(oscillating.iter().cloned());
            cases.push(Case::counted("oscillating_iif", Role::Oscillating, OSCILLATING_BASE, &o)?);
        }
        Ok(cases)
    }

    /// The static droplet at `dx`: its spacing first, then its end and final snapshot.
    fn static_overrides(&self, dx: f64) -> Vec<String> {
        vec![
            format!("geometry.spacing={dx:e}"),
            format!("run.end_time={}", self.static_end),
            format!("output.snapshot_times=[{}]", self.static_end),
        ]
    }

    /// The oscillating droplet's end and snapshots, at any spacing.
    fn oscillating_overrides(&self) -> Result<Vec<String>> {
        let times: Vec<String> = self.snapshot_times()?.iter().map(f64::to_string).collect();
        Ok(vec![
            format!("run.end_time={}", self.oscillating_end),
            format!("output.snapshot_times=[{}]", times.join(", ")),
        ])
    }

    /// One change at a time from the CSF case at the same spacing.
    fn budget_cases(&self, end: &str) -> Result<Vec<Case>> {
        let coarse = 1.0e-4;
        // The smoothing length twice: whether its effect shrinks with Δs tells a
        // discretisation error at fixed h/Δs from one that converges.
        let factors: [(&str, &str, f64, String); 6] = [
            (
                "start",
                "p = 0, the paper's (instead of sigma/R_eq)",
                coarse,
                "geometry.laplace_start=false".into(),
            ),
            ("sound speed", "c_s = 10 m/s", coarse, "fluid.sound_speed=10".into()),
            ("time step", "dt safety 0.125", coarse, "numerics.dt_safety=0.125".into()),
            (
                "amplitude",
                "theta = 0.525 pi (a_2 x 0.55)",
                coarse,
                format!("geometry.stretch_theta={}", 0.525 * PI),
            ),
            ("smoothing length", "h/Δs = 1.2", coarse, "numerics.h_over_dx=1.2".into()),
            ("smoothing length", "h/Δs = 1.2", 2.0e-3 / 30.0, "numerics.h_over_dx=1.2".into()),
        ];
        factors
            .into_iter()
            .enumerate()
            .map(|(i, (factor, value, dx, o))| {
                let overrides = [format!("geometry.spacing={dx:e}"), o, end.to_owned()];
                Case::new(format!("budget_{i}"), Role::Budget { factor, value }, OSCILLATING_BASE, &overrides)
            })
            .collect()
    }
}
