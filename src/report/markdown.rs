//! report.md from the report's results: the table against the paper and the targets, a
//! section per case kind with its figures, the IIF calibration, convergence and the error
//! budget of the period. Writes no number it did not get from [`Results`].

use super::Report;
use super::bodies::{BODY_SCENES, Measure};
use super::case::{CaseResult, Depth, Target};
use super::figures::Figures;
use super::liquids::{LiquidKind, LiquidRow, configuration};
use super::plan::{
    CALIBRATION_NU_OVER_CH, CALIBRATION_SOUND_SPEED, IIF_PAPER_STRENGTH, IIF_REFERENCE_STRENGTH,
    IIF_SOUND_SPEED,
};
use super::results::Results;
use super::walls::{Release, WallCase};
use crate::analysis::viscous_damping_rate;
use crate::report::case::ring;
use crate::run::{Ending, Outcome};
use crate::sweep::charts::milliseconds;
use crate::targets;
use droplet_systems::surface_tension::{csf, iif};
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The whole of report.md.
pub(super) fn render(report: &Report, figures: &Figures) -> String {
    let r = &report.results;
    let mut md = String::new();
    header(&mut md, report);
    claims(&mut md, r);
    static_section(&mut md, r, figures);
    oscillating_section(&mut md, r, figures);
    clumping_section(&mut md, r, figures);
    calibration_section(&mut md, r);
    convergence_section(&mut md, r, figures);
    budget_section(&mut md, r);
    liquids_section(&mut md, r, figures);
    bodies_section(&mut md, report, figures);
    walls_section(&mut md, report, figures);
    md
}

fn pct(x: f64) -> String {
    if x.is_finite() { format!("{:+.2}%", 100.0 * x) } else { "—".into() }
}

/// A percentage that keeps its first digit when below 0.01%.
fn fine_pct(x: f64) -> String {
    if x.is_finite() && x != 0.0 && (100.0 * x).abs() < 0.01 {
        format!("{:+.1e}%", 100.0 * x)
    } else {
        pct(x)
    }
}

fn num(x: f64, digits: usize) -> String {
    if x.is_finite() { format!("{x:.digits$}") } else { "—".into() }
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "**no**" }
}

/// "completed", or "failed (class) at t = ... s".
fn outcome(e: &Ending) -> String {
    match &e.outcome {
        Outcome::Failed { class, .. } => format!("failed ({class}) at t = {:.4} s", e.time),
        other => other.status().to_owned(),
    }
}

/// "R = 1 mm, μ = 0.01 Pa s, c_s = 5 m/s": the fluid and size of a case's scene.
fn fluid(c: &CaseResult) -> String {
    let (g, f) = (ring(&c.scene), &c.scene.fluid);
    format!(
        "R = {} mm, ρ = {} kg/m³, μ = {} Pa s, σ = {} N/m, c_s = {} m/s",
        1e3 * g.radius,
        f.density,
        f.viscosity,
        f.surface_tension,
        f.sound_speed
    )
}

fn header(md: &mut String, report: &Report) {
    let radius = report.results.oscillating.first().map_or(f64::NAN, |c| ring(&c.scene).radius);
    let _ = writeln!(
        md,
        "# Validation report: 2D droplet surface tension in SPH\n\n\
         Reproduces Ehigiamusoe, Maxutov & Lee (2018), doi:10.1002/fld.4663, for CSF (surface-spacing \
         delta unless named) and IIF. Written by `droplet report{}` in {:.0} s of wall time{}, {} case{} at a time \
         on {} thread{} each. Every case's scene, time series and summary are under `cases/`. CSF droplets start at the \
         Laplace pressure σ/R_eq (no acoustic ringing as the surface force switches on); IIF droplets \
         start at zero pressure, since their equilibrium pressure is not σ/R_eq.\n\n\
         Periods are stated against Eq. 34 with the nominal R = {} mm and with the area-equivalent \
         R_eq = R + Δs/2 (the particles fill π R_eq²). The period is measured two ways: from the maxima of \
         r_x(t) as the paper does, and from the maxima of the surface's mode-2 Fourier amplitude a_2(t), \
         which the higher modes of the elliptic start and the jitter of the extreme particle do not shift.\n",
        report.depth.flag(),
        report.wall_seconds,
        if report.cached == 0 {
            String::new()
        } else {
            format!(
                " ({} of its {} cases read back from an earlier run's `cases/`)",
                report.cached, report.cases
            )
        },
        report.runner.jobs,
        if report.runner.jobs == 1 { "" } else { "s" },
        report.runner.threads,
        if report.runner.threads == 1 { "" } else { "s" },
        1e3 * radius,
    );
}

fn target(t: &Option<Target>) -> (String, &'static str) {
    t.as_ref().map_or(("—".into(), "—"), |t| (t.text.clone(), yes_no(t.met)))
}

fn claims(md: &mut String, r: &Results) {
    let _ = writeln!(md, "## Against the paper and the targets\n");
    let _ = writeln!(md, "Worst case over the resolutions run, CSF unless stated.\n");
    let _ = writeln!(md, "| quantity | paper | ours | parity target | met | beyond-paper target | met |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    for row in r.claims.rows() {
        let ((parity, p_met), (beyond, b_met)) = (target(&row.parity), target(&row.beyond));
        let _ = writeln!(
            md,
            "| {} | {} | {} | {parity} | {p_met} | {beyond} | {b_met} |",
            row.quantity, row.paper, row.ours
        );
    }
    md.push('\n');
}

fn static_section(md: &mut String, r: &Results, figures: &Figures) {
    let _ = writeln!(md, "## Static droplet (paper section 4.1)\n");
    let about = r.statics.iter().find(|c| c.model() == csf::LABEL).map_or_else(String::new, fluid);
    let _ = writeln!(
        md,
        "{about} (IIF: {IIF_SOUND_SPEED} m/s, calibrated strength), averaged over the \
         second half of the run. R_c is the circle through the surface particle centres; the Laplace jump is \
         compared with σ/R_c and σ/R_eq.\n"
    );
    let _ = writeln!(
        md,
        "| model | N | κ R_c mean | spread (std) | R_c (mm) | interior p (Pa) | vs σ/R_c | vs σ/R_eq | max speed (m/s) | Ca | outcome |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &r.statics {
        if let (Some(s), Some(vs_req)) = (c.settled(), c.pressure_error_vs_req()) {
            let _ = writeln!(
                md,
                "| {} | {} | {:.4} | {:.2}% | {:.4} | {:.2} | {} | {} | {:.2e} | {:.1e} | {} |",
                c.model(),
                c.particles,
                s.kappa_rc_mean,
                100.0 * s.kappa_rc_spread,
                1e3 * s.surface_radius,
                s.interior_pressure,
                pct(s.pressure_error),
                pct(vs_req),
                s.max_speed,
                s.capillary_number,
                outcome(&c.ending)
            );
        } else {
            let _ =
                writeln!(md, "| {} | {} | | | | | | | | | {} |", c.model(), c.particles, outcome(&c.ending));
        }
    }
    md.push('\n');
    md.push_str(&figures.static_curvature);
}

fn oscillating_section(md: &mut String, r: &Results, figures: &Figures) {
    let _ = writeln!(md, "## Oscillating droplet (paper section 4.2)\n");
    if let Some(c) = r.oscillating.iter().find(|c| c.model() == csf::LABEL) {
        let (g, f) = (ring(&c.scene), &c.scene.fluid);
        let _ = writeln!(
            md,
            "{} (IIF: {IIF_SOUND_SPEED} m/s), released from the Eq. 33 ellipse, θ = {:.3}π. γ is fitted to \
             the maxima of a_2(t); theory 4ν/R² = {:.3} 1/s; the exact linear viscous mode 2 (docs/theory.md \
             section 8) at R_eq of this N: T = {} s, γ = {} 1/s.\n",
            fluid(c),
            g.stretch_theta.unwrap_or(f64::NAN) / PI,
            viscous_damping_rate(f.kinematic_viscosity(), g.radius),
            num(c.oscillation.as_ref().and_then(|o| o.exact_req.period).unwrap_or(f64::NAN), 5),
            num(c.oscillation.as_ref().map_or(f64::NAN, |o| o.exact_req.damping_rate), 4)
        );
    }
    let _ = writeln!(
        md,
        "| model | N | T from r_x (s) | vs T(R) | vs T(R_eq) | T from a_2 (s) | vs T(R) | vs T(R_eq) | 2 × first trough of a_2 (s) | vs T(R_eq) | γ (1/s) | γ vs exact γ(R_eq) | periods to 5% | max δρ/ρ0, 1st period | outcome |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in r.oscillating.iter().chain(std::iter::once(&r.literal)) {
        let o = c.oscillation.as_ref();
        let m = c.mode2();
        let t = c.trough.as_ref();
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2}% | {} |",
            c.model(),
            c.particles,
            num(o.map_or(f64::NAN, |o| o.period), 5),
            pct(o.map_or(f64::NAN, |o| o.period_error_vs_r)),
            pct(o.map_or(f64::NAN, |o| o.period_error_vs_req)),
            num(m.map_or(f64::NAN, |m| m.period), 5),
            pct(m.map_or(f64::NAN, |m| m.period_error_vs_r)),
            pct(m.map_or(f64::NAN, |m| m.period_error_vs_req)),
            num(t.map_or(f64::NAN, |t| t.period), 5),
            pct(t.map_or(f64::NAN, |t| t.period_error_vs_req)),
            num(m.and_then(|m| m.damping_rate).unwrap_or(f64::NAN), 2),
            pct(m.and_then(|m| m.damping_error_vs_exact_req).unwrap_or(f64::NAN)),
            num(o.and_then(|o| o.periods_to_5_percent).unwrap_or(f64::NAN), 0),
            100.0 * c.max_density_deviation_first_period,
            outcome(&c.ending)
        );
    }
    md.push('\n');
    md.push_str(&figures.rx);
    md.push_str(&figures.decay);
    md.push_str(&figures.snapshots);
    md.push_str(&figures.density);
}

fn clumping_section(md: &mut String, r: &Results, figures: &Figures) {
    let _ = writeln!(md, "## Clumping\n");
    let _ = writeln!(
        md,
        "Fraction of particles whose nearest neighbour is closer than Δs/2, averaged over the samples \
         (static: second half; oscillating: whole run).\n"
    );
    let _ = writeln!(md, "| case | model | N | close-pair fraction |");
    let _ = writeln!(md, "|---|---|---|---|");
    for (kind, cases) in [("static", &r.statics), ("oscillating", &r.oscillating)] {
        for model in [csf::LABEL, iif::LABEL] {
            for c in cases.iter().filter(|c| c.model() == model) {
                let _ = writeln!(md, "| {kind} | {model} | {} | {:.4} |", c.particles, c.close_pair_fraction);
            }
        }
    }
    md.push('\n');
    md.push_str(&figures.clumping);
}

fn calibration_section(md: &mut String, r: &Results) {
    let sigma = r.paper_iif.scene.fluid.surface_tension;
    let _ = writeln!(md, "## IIF calibration\n");
    let _ = writeln!(
        md,
        "Eq. 35's strength s_ij has no unit or rule in the paper. A static droplet's interior pressure under IIF is \
         p(R) = σ_eff/R + P_v, where P_v, the bulk virial of the pair force, does not depend on R and dominates: a \
         single radius cannot measure σ. Two radii at the same spacing (R = 1 and 2 mm, R_eq = R + Δs/2, \
         s = {IIF_REFERENCE_STRENGTH} N/m, c_s = {CALIBRATION_SOUND_SPEED} m/s, ν = {CALIBRATION_NU_OVER_CH} c_s h to damp the \
         breathing mode) give σ_eff = (p_1 − p_2)/(1/R_1 − 1/R_2); \
         σ_eff is linear in s, so s_water = s σ/σ_eff.\n"
    );
    let _ = writeln!(
        md,
        "| Δs (mm) | p(1 mm) (Pa) | p(2 mm) (Pa) | σ_eff at s = {IIF_REFERENCE_STRENGTH} (N/m) | s for σ = {sigma} N/m |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|");
    for c in &r.calibrations {
        let _ = writeln!(
            md,
            "| {:.4} | {:.2} | {:.2} | {:.5} | {:.5} |",
            1e3 * c.spacing,
            c.pressures[0],
            c.pressures[1],
            c.sigma_eff,
            c.strength
        );
    }
    for f in &r.failed_calibrations {
        let _ = writeln!(md, "\nCalibration failed at {f}; the nearest calibrated spacing serves there.");
    }
    let check: Vec<String> = r
        .oscillating
        .iter()
        .filter(|c| c.model() == iif::LABEL)
        .map(|c| {
            let t = c.trough.as_ref();
            format!(
                "N = {}: 2 × first trough of a_2 = {} s, {} vs T(R_eq) ({})",
                c.particles,
                num(t.map_or(f64::NAN, |t| t.period), 5),
                pct(t.map_or(f64::NAN, |t| t.period_error_vs_req)),
                outcome(&c.ending)
            )
        })
        .collect();
    let _ = writeln!(
        md,
        "\nCheck by the period of the oscillating IIF droplet at the calibrated strength: {}.\n",
        check.join("; ")
    );
    let p = &r.paper_iif;
    let e = &p.ending;
    let _ = writeln!(
        md,
        "The paper's s_ij = {IIF_PAPER_STRENGTH}, as given (N/m, static droplet N = {}, c_s = {} m/s): {} at t = {:.4} s{}.\n",
        p.particles,
        p.scene.fluid.sound_speed,
        e.outcome.status(),
        e.time,
        e.outcome.reason().map_or(String::new(), |r| format!(" ({r})"))
    );
}

fn convergence_section(md: &mut String, r: &Results, figures: &Figures) {
    let _ = writeln!(md, "## Convergence (CSF)\n");
    let _ = writeln!(
        md,
        "Absolute errors against Δs/R; the observed order between successive resolutions is log(e_1/e_2)/log(Δs_1/Δs_2).\n"
    );
    let _ = writeln!(md, "| quantity | Δs/R: error | observed orders |");
    let _ = writeln!(md, "|---|---|---|");
    for row in r.convergence() {
        let values: Vec<String> =
            row.points.iter().map(|(x, e)| format!("{x:.4}: {:.3}%", 100.0 * e)).collect();
        let orders: Vec<String> = row.orders.iter().map(|o| format!("{o:.2}")).collect();
        let _ = writeln!(md, "| {} | {} | {} |", row.quantity, values.join(", "), orders.join(", "));
    }
    md.push('\n');
    md.push_str(&figures.convergence);
}

fn budget_section(md: &mut String, r: &Results) {
    let Some(base) = r.oscillating.iter().find(|c| c.model() == csf::LABEL) else { return };
    let _ = writeln!(md, "## Error budget of the period (CSF, one factor at a time)\n");
    let _ = writeln!(md, "Each change is against the CSF case at the same N.\n");
    let _ = writeln!(
        md,
        "| factor | change | N | T from a_2 (s) | change of T | T from r_x (s) | change of T | outcome |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
    for row in r.budget_rows() {
        let e = row.ending;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {} | {}{} |",
            row.factor,
            row.value,
            row.particles,
            num(row.period_a2, 5),
            pct(row.change_a2),
            num(row.period_rx, 5),
            pct(row.change_rx),
            e.outcome.status(),
            e.outcome.reason().map_or(String::new(), |r| format!(": {r} at t = {:.4} s", e.time))
        );
    }
    let r_def = base.oscillation.as_ref().map_or(f64::NAN, |o| o.theory_period_req / o.theory_period_r - 1.0);
    let _ = writeln!(
        md,
        "| radius definition | R_eq = R + Δs/2 instead of R in Eq. 34 | {} | — | theory {} | — | — | — |",
        base.particles,
        pct(r_def)
    );
    let _ = writeln!(md, "| resolution | see the convergence table | | | | | | |\n");
}

/// "completed", or the failure class and time in ms: a stability map cell.
fn cell(e: &Ending) -> String {
    match &e.outcome {
        Outcome::Failed { class, .. } => format!("{class} at {}", milliseconds(e.time)),
        other => other.status().to_owned(),
    }
}

/// Five significant digits, as the scenes' headers state the exact theory; a dash for none.
fn significant(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let decimals = (4.0 - x.abs().log10().floor()).clamp(0.0, 12.0) as usize;
    num(x, decimals)
}

/// Oh in three significant digits, 0 for an inviscid liquid.
fn ohnesorge(oh: f64) -> String {
    if oh == 0.0 { "0".into() } else { format!("{oh:.2e}") }
}

/// One row of the matrix table, or with its configuration of the ablation table.
fn liquid_row(r: &LiquidRow, ablation: bool) -> String {
    let c = &r.result;
    let config = if !ablation {
        String::new()
    } else if let Some(t) = r.technique {
        format!(" `{}` |", t.set())
    } else {
        format!(" {} |", configuration(None))
    };
    format!(
        "| {} | {} | {} |{config} {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2}% |",
        r.label,
        ohnesorge(r.ohnesorge),
        c.particles,
        outcome(&c.ending),
        significant(r.exact_period),
        significant(r.period()),
        pct(r.period_error()),
        pct(r.period_error_at_amplitude()),
        significant(r.exact_damping),
        significant(r.damping()),
        if r.kind == LiquidKind::Inviscid { "—".into() } else { pct(r.damping_error()) },
        if r.kind == LiquidKind::Inviscid { pct(r.loss_per_period()) } else { "—".into() },
        num(r.periods_to_5_percent(), 1),
        num(c.scene.run.end_time.unwrap_or(f64::NAN), 4),
        100.0 * c.max_density_deviation
    )
}

const LIQUID_COLUMNS: &str = "outcome | exact T (s) | T (s) | T vs exact | T at its amplitude | exact γ (1/s) | γ (1/s) | γ vs exact | \
     loss per period | periods to 5% | end (s) | max δρ/ρ0 |";

/// The matrix's caps on a case's length, as the Liquids section's text states them.
fn caps(divisions: &[(u32, Option<f64>)]) -> String {
    let capped: Vec<String> = divisions
        .iter()
        .filter_map(|&(div, cap)| cap.map(|p| format!("at most {p} at R/Δs = {div}")))
        .collect();
    if capped.is_empty() { String::new() } else { format!(" ({})", capped.join(", ")) }
}

fn liquids_section(md: &mut String, r: &Results, figures: &Figures) {
    let l = &r.liquids;
    let _ = writeln!(md, "## Liquids\n");
    let _ = writeln!(
        md,
        "The physics-only scenes of `scenarios/liquids/` (geometry, fluid, model and run; CSF) with the \
         engine's defaults ({}), at each N. Each runs its \
         scene's end time, and at least two exact periods so that a_2 gives a period{}. T and γ are the \
         mode-2 period and decay rate of a_2(t), set against the exact linear viscous mode 2 (docs/theory.md \
         section 8) at R_eq = R + Δs/2 of that N; periods to 5% at the measured rate; the loss per period \
         1 − exp(−γT). Oh = μ/√(ρσR_eq). The section ran {:.2e} particle-steps (N × steps).\n",
        super::liquids::DEFAULTS,
        caps(&l.divisions),
        l.particle_steps
    );
    let _ = writeln!(md, "| case | Oh | N | {LIQUID_COLUMNS}");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for m in &l.matrix {
        let _ = writeln!(md, "{}", liquid_row(m, false));
    }
    let _ = writeln!(md, "\n### Against the liquids targets\n");
    let _ = writeln!(
        md,
        "The issue states its damping, period and loss targets at N = 4921; they are checked here at the \
         finest N this report ran.\n"
    );
    let _ = writeln!(md, "| quantity | N | ours | target | met |");
    let _ = writeln!(md, "|---|---|---|---|---|");
    for c in &l.claims {
        let (text, met) = target(&c.target);
        let _ = writeln!(md, "| {} | {} | {} | {text} | {met} |", c.quantity, c.particles, c.ours);
    }
    if l.ablation.is_empty() && l.map.is_empty() {
        let _ = writeln!(md, "\nThe ablation and the stability map are run by `droplet report --full`.\n");
        md.push_str(&figures.liquids_damping);
        return;
    }
    let _ = writeln!(md, "\n### Ablation: each default off in turn, each other technique on in turn\n");
    let _ = writeln!(
        md,
        "Against the defaults, one scene override each; every row of a case runs the same length (its \
         scene's end, at least two exact periods{}).\n",
        l.ablation_periods.map_or(String::new(), |p| format!(", at most {p}"))
    );
    let _ = writeln!(md, "| case | Oh | N | configuration | {LIQUID_COLUMNS}");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for a in &l.ablation {
        let _ = writeln!(md, "{}", liquid_row(a, true));
    }
    md.push('\n');
    md.push_str(&figures.liquids_damping);
    let _ = writeln!(md, "### Stability map\n");
    let base = l.map.first().map_or_else(String::new, |c| {
        format!("R = {} mm, N = {}, ", 1e3 * ring(&c.result.scene).radius, c.result.particles)
    });
    let _ = writeln!(
        md,
        "The paper's water drop ({base}defaults) with its viscosity set for each Oh at R_eq, released from \
         θ; each cell runs 20 exact periods or until a_2 would fall to 5%, 5 periods from θ = 0.75π.\n"
    );
    let mut header = String::from("| θ \\ Oh |");
    let mut rule = String::from("|---|");
    for oh in &l.map_ohnesorge {
        let _ = write!(header, " {oh:.0e} |");
        rule.push_str("---|");
    }
    let _ = writeln!(md, "{header}\n{rule}");
    for theta in l.map_theta.iter().rev() {
        let cells: Vec<String> = l
            .map_ohnesorge
            .iter()
            .map(|oh| {
                l.map
                    .iter()
                    .find(|c| c.ohnesorge == *oh && c.theta == *theta)
                    .map_or_else(|| "—".into(), |c| cell(&c.result.ending))
            })
            .collect();
        let _ = writeln!(md, "| {theta}π | {} |", cells.join(" | "));
    }
    md.push('\n');
    md.push_str(&figures.liquids_map);
}

/// A case's outcome and its measures as table rows, each after `head`, its first cells.
fn measure_rows(md: &mut String, head: &str, ending: &Ending, measures: &[Measure]) {
    let _ = writeln!(md, "{head} outcome | {} | — | — | — | — |", outcome(ending));
    for m in measures {
        let (text, met) = target(&m.target);
        let _ = writeln!(
            md,
            "{head} {} | {} | {} | {} | {text} | {met} |",
            m.quantity,
            m.measured,
            m.exact,
            m.error.map_or_else(|| "—".into(), fine_pct)
        );
    }
}

fn bodies_section(md: &mut String, report: &Report, figures: &Figures) {
    let r = &report.results;
    let _ = writeln!(md, "## Bodies\n");
    let _ = writeln!(
        md,
        "The scenes of `scenarios/bodies/` with the engine's defaults (CSF), at twice the scene's Δs and at \
         its own (the sheet at its own and half of it; {}); the collisions also at half and twice their speeds (a quarter and four times their \
         Weber number) at the coarser Δs; IIF at the coarser Δs, at the strength calibrated at the nearest \
         calibrated Δs. Each is set against its exact reference, read as docs/theory.md section 3 says (*Scenes of bodies*): the circle of the \
         scene's joint area and its Laplace pressure σ/r_eq, the exact viscous mode n (section 8) at the \
         final r_eq once |a_n| < 0.05, Hopper's neck (T30), the conservation of momentum and angular \
         momentum, the Taylor-Culick speed √(2σ/(ρh)) (T32) and g. A run that fails is reported with what it \
         measured until then.\n",
        match report.depth {
            Depth::Quick => "`--quick`: the coarser Δs only, a quarter of each scene's time",
            Depth::Default => "the three long coalescences and the sheet at the finer Δs only with `--full`",
            Depth::Full => "every scene at both",
        }
    );
    for b in &BODY_SCENES {
        let rows: Vec<_> = r.bodies.of(b.name).collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(md, "### {} (`scenarios/bodies/{}.yaml`)\n", b.label, b.name);
        let _ = writeln!(md, "| model | N | speed × | quantity | measured | exact | error | target | met |");
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|");
        for row in rows {
            let c = &row.case;
            let head = format!("| {} | {} | {} |", c.model(), c.particles, row.speed);
            measure_rows(md, &head, &c.ending, &row.measures);
        }
        md.push('\n');
        if let Some((_, figure)) = figures.bodies.iter().find(|(name, _)| *name == b.name) {
            md.push_str(figure);
        }
    }
}

/// The label of a Walls case in its table.
fn wall_case(w: &WallCase) -> String {
    match w {
        WallCase::Tank => "tank".into(),
        WallCase::Sessile { angle, release: None } => format!("{angle}°"),
        WallCase::Sessile { angle, release: Some(Release::Advancing) } => {
            format!("{angle}°, released narrow")
        }
        WallCase::Sessile { angle, release: Some(Release::Receding) } => format!("{angle}°, released wide"),
        WallCase::Gravity { gravity } => format!("g = {gravity} m/s²"),
        WallCase::Spreading => "90° → 30°".into(),
        WallCase::Impact { speed } => format!("speed × {speed}"),
    }
}

fn walls_section(md: &mut String, report: &Report, figures: &Figures) {
    let r = &report.results.walls;
    if r.rows.is_empty() {
        return;
    }
    let _ = writeln!(md, "## Walls\n");
    let _ = writeln!(
        md,
        "The scenes of `scenarios/walls/` with the engine's defaults (CSF; IIF does not yet wet walls), {}. \
         Each is set against its exact reference, read as docs/theory.md section 3 says (*Walls*): the hydrostatic \
         pool, the circular cap of the drop's area at the wall's angle (S6) and the exact 2D Young-Laplace drop \
         (S1-S5), whose walls push 2 w p0 = ρ g A + 2 σ sin θ (S3); the contact angle, height and base are read \
         from the drop's particles as drops.csv gives them, the forces as their mean over the last 10 ms. The \
         impact has no exact reference: its spreading factor and outcome are reported. A run that fails is \
         reported with what it measured until then.\n",
        match report.depth {
            Depth::Quick =>
                "`--quick`: the tank, the 60° drop and the impact at its scene's speed, for a short time",
            Depth::Default =>
                "the sessile drops at 30°, 90° and 150° at N = 629 (`--full` adds 60° and 120°, N = 2516, the advancing and receding pair, the tank at its scene's Δs, Bo 0.1, the Bo 10 puddle, the spreading drop at half its Δs and the impact at half and twice its speed)",
            Depth::Full =>
                "the sessile drops at N = 629 and 2516, the tank at two Δs, the spreading drop at two, Bo 0.1, 1 and the Bo 10 puddle, the impact at three speeds",
        }
    );
    // Title, scene, which cases, figure.
    type Group<'a> = (&'a str, &'a str, fn(&WallCase) -> bool, &'a str);
    let groups: [Group; 5] = [
        ("Tank at rest", "hydrostatic_tank", |w| *w == WallCase::Tank, &figures.walls.tank),
        (
            "Sessile drops without gravity",
            "sessile_drop",
            |w| matches!(w, WallCase::Sessile { .. }),
            &figures.walls.sessile,
        ),
        (
            "Drops and a puddle under gravity",
            "sessile_drop_gravity",
            |w| matches!(w, WallCase::Gravity { .. }),
            "",
        ),
        ("Spreading", "spreading", |w| *w == WallCase::Spreading, &figures.walls.spreading),
        ("Impact", "impact", |w| matches!(w, WallCase::Impact { .. }), &figures.walls.impact),
    ];
    for (title, scene, pick, figure) in groups {
        let rows: Vec<_> = r.rows.iter().filter(|row| pick(&row.what)).collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(md, "### {title} (`scenarios/walls/{scene}.yaml`)\n");
        let _ = writeln!(md, "| case | N | quantity | measured | exact | error | target | met |");
        let _ = writeln!(md, "|---|---|---|---|---|---|---|---|");
        for row in rows {
            let head = format!("| {} | {} |", wall_case(&row.what), row.case.particles);
            measure_rows(md, &head, &row.case.ending, &row.measures);
        }
        md.push('\n');
        if scene == "sessile_drop"
            && let Some(gap) = r.angle_gap()
        {
            let _ = writeln!(
                md,
                "Released narrow (advancing) and wide (receding), the drop's angles differ by {gap:+.1}° (target: within {}°: {}).\n",
                targets::ANGLE_GAP,
                yes_no(gap.abs() <= targets::ANGLE_GAP)
            );
        }
        md.push_str(figure);
        if scene == "impact" {
            md.push_str(&figures.walls.impact_shapes);
        }
    }
}
