//! The report's numbers, computed before anything is written: one typed result per case, the
//! IIF calibration, and the claims against the paper and the [`targets`](crate::targets),
//! so that tests can assert what report.md states.

use super::bodies::BodiesResults;
use super::case::{CaseResult, Role, Target, percent};
use super::liquids::LiquidsResults;
use super::plan::IIF_REFERENCE_STRENGTH;
use crate::report::case::ring;
use crate::run::{Ending, ModeTwo};
use crate::targets;
use anyhow::{Result, ensure};
use droplet_systems::surface_tension::{csf, iif};

/// IIF strength from the Laplace pressure at two radii: p(R) = sigma_eff / R + P_v, where the
/// bulk virial P_v of the pair force does not depend on R, so sigma_eff = (p_1 - p_2) /
/// (1/R_1 - 1/R_2) with R the area-equivalent radius R_eq. sigma_eff is linear in s.
#[derive(Clone, Debug, PartialEq)]
pub struct Calibration {
    /// Δs (m).
    pub spacing: f64,
    /// Settled interior pressure at each radius (Pa).
    pub pressures: [f64; 2],
    /// sigma_eff at the reference strength (N/m).
    pub sigma_eff: f64,
    /// The strength that gives `sigma` (N/m).
    pub strength: f64,
}

impl Calibration {
    /// From the two radii's runs at one spacing, for the surface tension `sigma` (N/m).
    pub fn new(runs: [&CaseResult; 2], sigma: f64) -> Result<Self> {
        for run in runs {
            ensure!(
                run.completed(),
                "calibration run {} failed: {}",
                run.name,
                run.ending.outcome.reason().unwrap_or_default()
            );
        }
        let pressures = runs.map(|r| r.settled.as_ref().map_or(f64::NAN, |s| s.interior_pressure));
        let r_eq = runs.map(|r| ring(&r.scene).equivalent_radius());
        let sigma_eff = (pressures[0] - pressures[1]) / (1.0 / r_eq[0] - 1.0 / r_eq[1]);
        Ok(Self {
            spacing: runs[0].spacing(),
            pressures,
            sigma_eff,
            strength: IIF_REFERENCE_STRENGTH * sigma / sigma_eff,
        })
    }
}

/// Everything the report states, for any number of jobs.
#[derive(Clone, Debug, PartialEq)]
pub struct Results {
    pub calibrations: Vec<Calibration>,
    /// "Δs = ... mm: why" for each spacing whose calibration failed.
    pub failed_calibrations: Vec<String>,
    pub paper_iif: CaseResult,
    /// By spacing, CSF then IIF.
    pub statics: Vec<CaseResult>,
    pub oscillating: Vec<CaseResult>,
    pub literal: CaseResult,
    pub budget: Vec<CaseResult>,
    pub claims: Claims,
    pub liquids: LiquidsResults,
    pub bodies: BodiesResults,
    pub walls: super::walls::WallsResults,
}

/// The worst numbers over the resolutions run, CSF unless named: what the report's table
/// sets against the paper and the targets.
#[derive(Clone, Debug, PartialEq)]
pub struct Claims {
    /// max |kappa R_c - 1| of the settled static droplets.
    pub kappa_error: f64,
    pub kappa_error_iif: f64,
    /// max |p / (sigma/R_eq) - 1| of the settled static droplets.
    pub laplace_pressure_error: f64,
    /// Mode-2 period errors against T(R_eq) and T(R), worst and at the finest N.
    pub period_error_vs_req: f64,
    pub period_error_vs_req_finest: f64,
    pub period_error_vs_r: f64,
    pub period_error_vs_r_finest: f64,
    /// max |rho/rho0 - 1| over the first period.
    pub density_deviation: f64,
    /// max |gamma / (4 nu/R^2) - 1| of the mode-2 decay.
    pub damping_error: f64,
    /// Periods until the amplitude falls to 5%, at the finest N.
    pub periods_to_5_percent: f64,
    pub periods_to_5_percent_iif: f64,
    /// The largest spurious capillary number mu |v|max / sigma of the static droplets.
    pub capillary_number: f64,
}

impl Claims {
    pub fn new(statics: &[CaseResult], oscillating: &[CaseResult]) -> Self {
        let of = |cases: &[CaseResult], model: &str| -> Vec<CaseResult> {
            cases.iter().filter(|c| c.model() == model).cloned().collect()
        };
        let (csf_static, iif_static) = (of(statics, csf::LABEL), of(statics, iif::LABEL));
        let (csf_osc, iif_osc) = (of(oscillating, csf::LABEL), of(oscillating, iif::LABEL));
        let worst = |values: &mut dyn Iterator<Item = f64>| values.map(f64::abs).fold(0.0, f64::max);
        let kappa = |cases: &[CaseResult]| {
            worst(&mut cases.iter().filter_map(CaseResult::settled).map(|s| s.kappa_rc_mean - 1.0))
        };
        let mode2 = |f: fn(&ModeTwo) -> f64| worst(&mut csf_osc.iter().filter_map(CaseResult::mode2).map(f));
        let finest = csf_osc.last().and_then(CaseResult::mode2);
        let periods = |cases: &[CaseResult]| {
            cases.last().and_then(|c| c.oscillation.as_ref()?.periods_to_5_percent).unwrap_or(f64::NAN)
        };
        Self {
            kappa_error: kappa(&csf_static),
            kappa_error_iif: kappa(&iif_static),
            laplace_pressure_error: worst(
                &mut csf_static.iter().filter_map(CaseResult::pressure_error_vs_req),
            ),
            period_error_vs_req: mode2(|m| m.period_error_vs_req),
            period_error_vs_req_finest: finest.map_or(f64::NAN, |m| m.period_error_vs_req),
            period_error_vs_r: mode2(|m| m.period_error_vs_r),
            period_error_vs_r_finest: finest.map_or(f64::NAN, |m| m.period_error_vs_r),
            density_deviation: csf_osc
                .iter()
                .map(|c| c.max_density_deviation_first_period)
                .fold(0.0, f64::max),
            damping_error: worst(&mut csf_osc.iter().filter_map(|c| {
                let o = c.oscillation.as_ref()?;
                Some(o.mode2.as_ref()?.damping_rate? / o.theory_damping_rate - 1.0)
            })),
            periods_to_5_percent: periods(&csf_osc),
            periods_to_5_percent_iif: periods(&iif_osc),
            capillary_number: csf_static
                .iter()
                .filter_map(CaseResult::settled)
                .map(|s| s.capillary_number)
                .fold(0.0, f64::max),
        }
    }

    /// The table's rows: the quantity, the paper's value, ours, and each target with whether
    /// it is met.
    pub fn rows(&self) -> Vec<ClaimRow> {
        let pct = |x: f64| format!("{:.2}%", 100.0 * x);
        let period =
            |worst: f64, finest: f64| format!("worst {}, finest {:+.2}%", pct(worst), 100.0 * finest);
        let paper = |x: f64| format!("{}%", percent(x));
        vec![
            ClaimRow {
                quantity: "static κ R_c error",
                paper: paper(targets::PAPER_CSF_KAPPA_ERROR),
                ours: format!("{:.3}%", 100.0 * self.kappa_error),
                parity: Some(Target::at_most(targets::PAPER_CSF_KAPPA_ERROR, self.kappa_error)),
                beyond: Some(Target::at_most(targets::KAPPA_ERROR, self.kappa_error)),
            },
            ClaimRow {
                quantity: "static κ R_c error, IIF",
                paper: format!("~{}", paper(targets::PAPER_IIF_KAPPA_ERROR)),
                ours: pct(self.kappa_error_iif),
                parity: None,
                beyond: None,
            },
            ClaimRow {
                quantity: "static Laplace pressure error vs σ/R_eq",
                paper: "—".into(),
                ours: pct(self.laplace_pressure_error),
                parity: None,
                beyond: Some(Target::at_most(targets::LAPLACE_PRESSURE_ERROR, self.laplace_pressure_error)),
            },
            ClaimRow {
                quantity: "period error (mode 2), vs T(R_eq)",
                paper: format!("~{}", paper(targets::PAPER_PERIOD_ERROR)),
                ours: period(self.period_error_vs_req, self.period_error_vs_req_finest),
                parity: Some(Target::at_most(targets::PAPER_PERIOD_ERROR, self.period_error_vs_req)),
                beyond: Some(Target::finest(targets::PERIOD_ERROR_FINEST, self.period_error_vs_req_finest)),
            },
            ClaimRow {
                quantity: "period error (mode 2), vs T(R)",
                paper: format!("~{}", paper(targets::PAPER_PERIOD_ERROR)),
                ours: period(self.period_error_vs_r, self.period_error_vs_r_finest),
                parity: Some(Target::at_most(targets::PAPER_PERIOD_ERROR, self.period_error_vs_r)),
                beyond: Some(Target::finest(targets::PERIOD_ERROR_FINEST, self.period_error_vs_r_finest)),
            },
            ClaimRow {
                quantity: "max density deviation, first period",
                paper: paper(targets::PAPER_DENSITY_DEVIATION),
                ours: pct(self.density_deviation),
                parity: Some(Target::at_most(targets::PAPER_DENSITY_DEVIATION, self.density_deviation)),
                beyond: None,
            },
            ClaimRow {
                quantity: "damping rate vs 4ν/R²",
                paper: "not compared".into(),
                ours: format!("worst {:.0}% off", 100.0 * self.damping_error),
                parity: None,
                beyond: Some(Target::within(targets::DAMPING_ERROR, self.damping_error)),
            },
            ClaimRow {
                quantity: "oscillations until damped to 5%",
                paper: "~60 (CSF), 4 (IIF)".into(),
                ours: format!(
                    "{} (CSF, finest), {} (IIF)",
                    whole(self.periods_to_5_percent),
                    whole(self.periods_to_5_percent_iif)
                ),
                parity: None,
                beyond: None,
            },
            ClaimRow {
                quantity: "spurious capillary number μ v_max / σ, static",
                paper: "—".into(),
                ours: format!("{:.1e}", self.capillary_number),
                parity: None,
                beyond: Some(Target::below(targets::CAPILLARY_NUMBER, self.capillary_number)),
            },
        ]
    }
}

/// A whole number, or a dash where there is none.
fn whole(x: f64) -> String {
    if x.is_finite() { format!("{x:.0}") } else { "—".into() }
}

/// One row of the table against the paper and the targets.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimRow {
    pub quantity: &'static str,
    pub paper: String,
    pub ours: String,
    /// Parity with the paper, and beyond it.
    pub parity: Option<Target>,
    pub beyond: Option<Target>,
}

/// One factor of the error budget against the CSF case at its spacing.
#[derive(Clone, Debug, PartialEq)]
pub struct BudgetRow<'a> {
    pub factor: &'static str,
    pub value: &'static str,
    pub particles: usize,
    /// Period from a_2 and from r_x (s), and their changes against the base case.
    pub period_a2: f64,
    pub change_a2: f64,
    pub period_rx: f64,
    pub change_rx: f64,
    pub ending: &'a Ending,
}

/// Absolute errors of one quantity against Δs/R, with the observed orders between
/// successive resolutions, log(e_1/e_2)/log(Δs_1/Δs_2).
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    pub quantity: &'static str,
    /// (Δs/R, |error|).
    pub points: Vec<(f64, f64)>,
    pub orders: Vec<f64>,
}

impl Results {
    /// The budget's rows, and the literal delta's, each against the CSF case at its spacing.
    pub fn budget_rows(&self) -> Vec<BudgetRow<'_>> {
        let periods = |c: &CaseResult| {
            (c.mode2().map_or(f64::NAN, |m| m.period), c.oscillation.as_ref().map_or(f64::NAN, |o| o.period))
        };
        let literal = ("surface delta", "literal 1/Δs");
        self.budget
            .iter()
            .filter_map(|c| match c.role {
                Role::Budget { factor, value } => Some((factor, value, c)),
                _ => None,
            })
            .chain(std::iter::once((literal.0, literal.1, &self.literal)))
            .filter_map(|(factor, value, c)| {
                let base = self
                    .oscillating
                    .iter()
                    .find(|b| b.model() == csf::LABEL && b.spacing() == c.spacing())?;
                let ((a2, rx), (b_a2, b_rx)) = (periods(c), periods(base));
                Some(BudgetRow {
                    factor,
                    value,
                    particles: base.particles,
                    period_a2: a2,
                    change_a2: a2 / b_a2 - 1.0,
                    period_rx: rx,
                    change_rx: rx / b_rx - 1.0,
                    ending: &c.ending,
                })
            })
            .collect()
    }

    /// CSF's errors against resolution: static kappa R_c and Laplace pressure, the mode-2
    /// period against T(R) and T(R_eq).
    pub fn convergence(&self) -> Vec<Convergence> {
        let csf = |cases: &[CaseResult]| -> Vec<CaseResult> {
            cases.iter().filter(|c| c.model() == csf::LABEL).cloned().collect()
        };
        let (statics, oscillating) = (csf(&self.statics), csf(&self.oscillating));
        let at = |c: &CaseResult, e: f64| (c.spacing() / ring(&c.scene).radius, e.abs());
        let rows = [
            (
                "static κR_c error",
                statics.iter().filter_map(|c| Some(at(c, c.settled()?.kappa_rc_mean - 1.0))).collect(),
            ),
            (
                "static p error vs σ/R_eq",
                statics.iter().filter_map(|c| Some(at(c, c.pressure_error_vs_req()?))).collect(),
            ),
            (
                "period (a_2) error vs T(R)",
                oscillating.iter().filter_map(|c| Some(at(c, c.mode2()?.period_error_vs_r))).collect(),
            ),
            (
                "period (a_2) error vs T(R_eq)",
                oscillating.iter().filter_map(|c| Some(at(c, c.mode2()?.period_error_vs_req))).collect(),
            ),
        ];
        rows.into_iter()
            .map(|(quantity, points): (&'static str, Vec<(f64, f64)>)| Convergence {
                quantity,
                orders: points.windows(2).map(|w| (w[0].1 / w[1].1).ln() / (w[0].0 / w[1].0).ln()).collect(),
                points,
            })
            .collect()
    }
}
