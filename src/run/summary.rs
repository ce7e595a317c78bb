//! What summary.json holds: the run's outcome, cost and the measured quantities of docs/theory.md
//! section 4, from the samples of a finished run.

use crate::analysis::drops::Drop;
use crate::analysis::{self, Peak, Sample, SettledSurface, theory};
use crate::scene::{RingDrop, Scene};
use droplet_systems::Simulation;
use droplet_systems::diagnostics::FailureReason;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::collections::BTreeMap;

/// How a run ended (docs/theory.md section 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome {
    /// It reached its end time or step count.
    Completed,
    /// A failure check stopped it.
    Failed { class: FailureClass, reason: String },
    /// A signal (Ctrl-C, SIGTERM, SIGHUP) stopped it before its end.
    Interrupted,
}

impl Outcome {
    /// Why it ended other than completed, in words.
    pub fn reason(&self) -> Option<&str> {
        match self {
            Self::Completed => None,
            Self::Failed { reason, .. } => Some(reason),
            Self::Interrupted => Some("stopped on request (Ctrl-C or a termination signal) before the end"),
        }
    }

    /// The word summary.json gives as `status`.
    pub fn status(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Failed { .. } => "failed",
            Self::Interrupted => "interrupted",
        }
    }
}

/// The kind of a failure, as the stability map colours it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureClass {
    /// A value not finite, or the density limit passed.
    Diverged,
    /// A particle left the escape box.
    Escaped,
    /// A pair closer than the clumping limit.
    Clumped,
}

impl std::fmt::Display for FailureClass {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Diverged => "diverged",
            Self::Escaped => "escaped",
            Self::Clumped => "clumped",
        })
    }
}

impl From<&FailureReason> for FailureClass {
    fn from(reason: &FailureReason) -> Self {
        match reason {
            FailureReason::NonFinite { .. } | FailureReason::DensityLimit { .. } => Self::Diverged,
            FailureReason::Escaped { .. } => Self::Escaped,
            FailureReason::Clumped { .. } => Self::Clumped,
        }
    }
}

/// The outcome with the step and time it came at: summary.json's `outcome`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ending {
    #[serde(flatten)]
    pub outcome: Outcome,
    pub step: u64,
    /// s
    pub time: f64,
}

impl Ending {
    /// "completed at step N (t = T s)", with the reason after a colon when there is one.
    pub fn describe(&self) -> String {
        let reason = self.outcome.reason().map_or(String::new(), |r| format!(": {r}"));
        format!("{} at step {} (t = {:.6} s){reason}", self.outcome.status(), self.step, self.time)
    }
}

/// Period and damping of r_x(t).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Oscillation {
    pub peaks: Vec<Peak>,
    /// Mean spacing of successive maxima (s).
    pub period: f64,
    /// Eq. 34 with the nominal R and with R_eq = R + Δs/2 (s).
    pub theory_period_r: f64,
    pub theory_period_req: f64,
    pub period_error_vs_r: f64,
    pub period_error_vs_req: f64,
    /// Fitted decay rate of r_x peak - R (1/s), against 4 nu / R^2 (1/s).
    pub damping_rate: Option<f64>,
    pub theory_damping_rate: f64,
    /// The exact linear viscous mode 2 (docs/theory.md section 8) at R and at R_eq.
    pub exact_r: ExactMode,
    pub exact_req: ExactMode,
    /// Period and fitted damping of r_x against the exact mode 2 at R_eq.
    pub period_error_vs_exact_req: Option<f64>,
    pub damping_error_vs_exact_req: Option<f64>,
    /// Periods until the amplitude falls below 5% of its start, from the fitted rate.
    pub periods_to_5_percent: Option<f64>,
    /// The same from the maxima of the mode-2 Fourier amplitude a_2(t) of the surface, which
    /// the higher modes of the elliptic start do not shift.
    pub mode2: Option<ModeTwo>,
}

/// Period and damping of the mode-2 amplitude a_2(t).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeTwo {
    pub peaks: Vec<Peak>,
    /// s
    pub period: f64,
    pub period_error_vs_r: f64,
    pub period_error_vs_req: f64,
    /// Fitted decay rate of the a_2 maxima (1/s).
    pub damping_rate: Option<f64>,
    /// Period and damping against the exact mode 2 at R_eq (docs/theory.md section 8).
    pub period_error_vs_exact_req: Option<f64>,
    pub damping_error_vs_exact_req: Option<f64>,
    /// The weakly nonlinear lengthening of the period at the run's amplitudes,
    /// [`theory::amplitude_period_shift`]: +0.49% for the paper's release if undamped.
    pub amplitude_period_shift: f64,
    /// The period against the exact mode 2 at R_eq as this release would measure it: lengthened
    /// by the amplitude's shift, and with the release's shift of the maxima
    /// ([`ExactMode::release_shift`]) spread over the spacings. The discretisation's error, where
    /// `period_error_vs_exact_req` holds the physics of the finite amplitude and of the
    /// release from rest too.
    pub period_error_vs_exact_req_at_amplitude: Option<f64>,
}

/// The exact linear mode 2 of a viscous 2D drop of one radius (docs/theory.md section 8).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExactMode {
    /// m
    pub radius: f64,
    /// s; none for an overdamped mode (Oh above 0.845).
    pub period: Option<f64>,
    /// The amplitude's decay rate gamma (1/s).
    pub damping_rate: f64,
    /// s: the lead (negative) of a release from rest's maxima on kT,
    /// [`theory::release_shift`]; none for an overdamped mode.
    pub release_shift: Option<f64>,
}

impl ExactMode {
    fn of(fluid: &droplet_systems::params::Fluid, radius: f64) -> anyhow::Result<Self> {
        let mode = theory::viscous_mode(2, fluid, radius)?;
        Ok(Self {
            radius,
            period: mode.period(),
            damping_rate: mode.decay_rate(),
            release_shift: theory::release_shift(2, fluid, radius)?,
        })
    }

    /// (measured period / exact - 1, measured rate / exact - 1); a rate against an exact 0 has
    /// no relative error.
    fn errors(&self, period: Option<f64>, damping_rate: Option<f64>) -> (Option<f64>, Option<f64>) {
        let relative = |measured: Option<f64>, exact: Option<f64>| {
            measured.zip(exact.filter(|&e| e > 0.0)).map(|(m, e)| m / e - 1.0)
        };
        (relative(period, self.period), relative(damping_rate, Some(self.damping_rate)))
    }
}

/// A period and decay rate from the first trough of a_2(t)
/// ([`analysis::trough_damping_rate`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TroughPeriod {
    pub trough: Peak,
    /// s
    pub period: f64,
    pub period_error_vs_req: f64,
    /// 1/s
    pub damping_rate: Option<f64>,
    pub period_error_vs_exact_req: Option<f64>,
    pub damping_error_vs_exact_req: Option<f64>,
}

/// Everything summary.json holds.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Summary {
    pub scene: Scene,
    pub particles: usize,
    pub steps: u64,
    /// s
    pub simulated_time: f64,
    /// s
    pub wall_seconds: f64,
    pub threads: usize,
    /// N x steps / wall seconds of the stepping loop (1/s).
    pub particle_steps_per_second: f64,
    /// Wall milliseconds per step in each stage.
    pub stage_ms_per_step: BTreeMap<Cow<'static, str>, f64>,
    /// The pair terms a step ran, in order (continuity, pressure_gradient, ...).
    pub terms: Vec<Cow<'static, str>>,
    #[serde(rename = "outcome")]
    pub ending: Ending,
    /// max |rho/rho0 - 1| over the run, and over the first period (Eq. 34 with R_eq when no
    /// period was measured).
    pub max_density_deviation: f64,
    pub max_density_deviation_first_period: f64,
    pub oscillation: Option<Oscillation>,
    /// For a stretched start: twice the time of the first trough of a_2(t), the period of an
    /// oscillation too damped for a second maximum (IIF, Oh near 0.3), against Eq. 34 and the
    /// exact theory at R_eq, and the decay rate the trough gives.
    pub mode2_trough_period: Option<TroughPeriod>,
    /// For a droplet started circular: the surface over the second half of the run.
    pub settled: Option<SettledSurface>,
    /// Why the exact theory could not be evaluated, when it could not: then nothing is set
    /// against it (no `oscillation`, no `mode2_trough_period`).
    pub theory_error: Option<String>,
    /// How many drops there were at the first and the last sample, and each change.
    pub drops: DropCount,
    /// The drops on a wall at the last sample: their contact points, base width, height and
    /// contact angle (drops.csv has them at every sample).
    pub contacts: Vec<DropContact>,
}

/// A drop on a wall at the last sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DropContact {
    /// Its rank in drops.csv, largest first.
    pub drop: usize,
    /// The two contact points (m).
    pub a: [f64; 2],
    pub b: [f64; 2],
    /// m
    pub base_width: f64,
    /// m
    pub height: f64,
    /// Degrees, inside the liquid.
    pub contact_angle: f64,
}

impl DropContact {
    /// The contact of `d`, if it is on a wall.
    fn of(d: &Drop) -> Option<Self> {
        Some(Self {
            drop: d.drop,
            a: [d.contact_ax?, d.contact_ay?],
            b: [d.contact_bx?, d.contact_by?],
            base_width: d.base_width?,
            height: d.height?,
            contact_angle: d.contact_angle?,
        })
    }
}

/// The drops of a run over its samples (drops.csv has each drop).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DropCount {
    pub start: usize,
    pub end: usize,
    /// (time in s, drops from then on) at every sample where the count changed.
    pub changes: Vec<(f64, usize)>,
}

impl Summary {
    pub fn completed(&self) -> bool {
        self.ending.outcome == Outcome::Completed
    }
}

/// Why the stepping loop stopped.
pub(super) enum End {
    Completed,
    Failed(droplet_systems::diagnostics::Failure),
    Interrupted,
}

/// The summary of a run that ended with `end` after `wall` seconds of stepping.
pub(super) fn summarise(
    scene: &Scene,
    sim: &Simulation,
    samples: &[Sample],
    (drop_counts, last_drops): (&[(f64, usize)], &[Drop]),
    particles: usize,
    wall: f64,
    end: End,
) -> Summary {
    let clock = sim.clock();
    let fluid = &scene.fluid;
    // The oscillation and its theory belong to the paper's one drop; bodies have neither.
    let (oscillation, mode2_trough_period, theory_error, first_period) = match scene.ring() {
        Some(g) => {
            let t_r = analysis::rayleigh_period(fluid.density, fluid.surface_tension, g.radius);
            let t_req =
                analysis::rayleigh_period(fluid.density, fluid.surface_tension, g.equivalent_radius());
            let exact = ExactMode::of(fluid, g.radius)
                .and_then(|r| Ok((r, ExactMode::of(fluid, g.equivalent_radius())?)));
            // Without the exact mode nothing is compared with it; the run's files stand, and say why.
            let theory_error = exact.as_ref().err().map(|e| format!("the exact mode 2: {e:#}"));
            let (oscillation, trough) = match exact {
                Ok((exact_r, exact_req)) => {
                    compare(g, fluid, samples, Theory { t_r, t_req, exact_r, exact_req })
                }
                Err(_) => (None, None),
            };
            let first_period = oscillation.as_ref().map_or(t_req, |o| o.period);
            (oscillation, trough, theory_error, first_period)
        }
        None => (None, None, None, f64::INFINITY),
    };
    let max_over = |until: f64| {
        samples.iter().filter(|s| s.time <= until).map(|s| s.max_density_deviation).fold(0.0, f64::max)
    };
    let steps = clock.step;
    let stage_ms_per_step = sim
        .timings()
        .per_stage()
        .map(|(stage, t)| (Cow::Borrowed(stage.name()), 1e3 * t.as_secs_f64() / steps.max(1) as f64))
        .collect();
    let ending = match end {
        End::Completed => Ending { outcome: Outcome::Completed, step: steps, time: clock.time },
        End::Failed(f) => Ending {
            outcome: Outcome::Failed { class: (&f.reason).into(), reason: f.reason.to_string() },
            step: f.step,
            time: f.time,
        },
        End::Interrupted => Ending { outcome: Outcome::Interrupted, step: steps, time: clock.time },
    };
    Summary {
        scene: scene.clone(),
        particles,
        steps,
        simulated_time: clock.time,
        wall_seconds: wall,
        threads: rayon::current_num_threads(),
        particle_steps_per_second: particles as f64 * steps as f64 / wall,
        stage_ms_per_step,
        terms: sim.terms().iter().map(|&t| Cow::Borrowed(t)).collect(),
        ending,
        max_density_deviation: max_over(f64::INFINITY),
        max_density_deviation_first_period: max_over(first_period),
        oscillation,
        mode2_trough_period,
        // Only the paper's droplet started at rest in its equilibrium shape settles.
        settled: if scene.ring().is_some_and(|g| g.stretch_theta.is_none()) {
            analysis::settled_surface(samples, fluid.surface_tension, fluid.viscosity)
        } else {
            None
        },
        theory_error,
        drops: DropCount {
            start: drop_counts.first().map_or(0, |&(_, n)| n),
            end: drop_counts.last().map_or(0, |&(_, n)| n),
            changes: drop_counts.iter().skip(1).copied().collect(),
        },
        contacts: last_drops.iter().filter_map(DropContact::of).collect(),
    }
}

/// What a stretched drop's oscillation is measured against: Eq. 34 at R and R_eq, and the exact
/// mode 2 at both.
struct Theory {
    t_r: f64,
    t_req: f64,
    exact_r: ExactMode,
    exact_req: ExactMode,
}

/// The measured periods and damping of r_x and a_2 against the theory; none for a drop started
/// circular, whose r_x rings acoustically.
fn compare(
    g: &RingDrop,
    fluid: &droplet_systems::params::Fluid,
    samples: &[Sample],
    Theory { t_r, t_req, exact_r, exact_req }: Theory,
) -> (Option<Oscillation>, Option<TroughPeriod>) {
    let Some(theta) = g.stretch_theta else { return (None, None) };
    let times: Vec<f64> = samples.iter().map(|s| s.time).collect();
    let r_x: Vec<f64> = samples.iter().map(|s| s.r_x).collect();
    let peaks = analysis::maxima(&times, &r_x);
    let a2: Vec<f64> = samples.iter().map(|s| s.mode2_amplitude).collect();
    let mode2_peaks = analysis::maxima(&times, &a2);
    let mode2 = analysis::period(&mode2_peaks).map(|period| {
        let damping_rate = analysis::damping_rate(&mode2_peaks, 0.0);
        let (period_error_vs_exact_req, damping_error_vs_exact_req) =
            exact_req.errors(Some(period), damping_rate);
        let values: Vec<f64> = mode2_peaks.iter().map(|p| p.value).collect();
        let amplitude_period_shift =
            theory::amplitude_period_shift(theory::stretch_amplitude(theta), &values);
        ModeTwo {
            period,
            period_error_vs_r: period / t_r - 1.0,
            period_error_vs_req: period / t_req - 1.0,
            damping_rate,
            period_error_vs_exact_req,
            damping_error_vs_exact_req,
            amplitude_period_shift,
            period_error_vs_exact_req_at_amplitude: exact_req.period.zip(exact_req.release_shift).map(
                |(t, shift)| {
                    // period() needs two maxima, so there is at least one spacing.
                    let spacings = (mode2_peaks.len() - 1) as f64;
                    period / ((t + shift / spacings) * (1.0 + amplitude_period_shift)) - 1.0
                },
            ),
            peaks: mode2_peaks,
        }
    });
    let oscillation = analysis::period(&peaks).map(|period| {
        let gamma = analysis::damping_rate(&peaks, g.radius);
        let (period_error_vs_exact_req, damping_error_vs_exact_req) = exact_req.errors(Some(period), gamma);
        Oscillation {
            period,
            theory_period_r: t_r,
            theory_period_req: t_req,
            period_error_vs_r: period / t_r - 1.0,
            period_error_vs_req: period / t_req - 1.0,
            damping_rate: gamma,
            theory_damping_rate: analysis::viscous_damping_rate(fluid.kinematic_viscosity(), g.radius),
            exact_r,
            exact_req,
            period_error_vs_exact_req,
            damping_error_vs_exact_req,
            periods_to_5_percent: gamma.filter(|&g| g > 0.0).map(|g| 20f64.ln() / g / period),
            peaks,
            mode2,
        }
    });
    let mode2_trough_period = analysis::first_trough(&times, &a2).map(|trough| {
        let (period, damping_rate) = (2.0 * trough.time, analysis::trough_damping_rate(a2[0], trough));
        let (period_error_vs_exact_req, damping_error_vs_exact_req) =
            exact_req.errors(Some(period), damping_rate);
        TroughPeriod {
            trough,
            period,
            period_error_vs_req: period / t_req - 1.0,
            damping_rate,
            period_error_vs_exact_req,
            damping_error_vs_exact_req,
        }
    });
    (oscillation, mode2_trough_period)
}
