//! The exact linear theory of a viscous 2D drop (`droplet::analysis::theory`) against docs/theory.md section 8:
//! its reference table, its limits (mu -> 0, small Oh, the onset of overdamping, Stokes) and
//! independent high-precision roots for modes 2 and 3.

use droplet::analysis::rayleigh_period;
use droplet::analysis::theory::{
    Mode, critical_ohnesorge, inviscid_frequency, ohnesorge, viscous_mode, weak_damping,
};
use droplet_systems::params::Fluid;

/// shared/reference/viscous_drop_2d.csv (docs/theory.md section 8's Python reference), copied.
const REFERENCE_TABLE: &str = include_str!("../fixtures/viscous_drop_2d.csv");

/// The brief's tolerance on omega, gamma and T against the reference table, which holds 10
/// significant digits (5e-10 relative) of a root found to ~1e-14: an error in the theory,
/// not the table's rounding, is what can exceed it.
const TABLE_REL: f64 = 1e-6;
/// Oh, omega0 and T0 are closed forms: only the table's 10 digits limit them.
const TABLE_CLOSED_FORM_REL: f64 = 1e-9;
/// Against mpmath's Bessel functions at 40 digits (tests/fixtures/viscous_modes_mpmath.py):
/// the solver's root is good to ~1e-14 away from the double root at Oh_c.
const MPMATH_REL: f64 = 1e-12;

fn water_like(oh: f64) -> (Fluid, f64) {
    // Water's rho and sigma at R = 2 mm, with the viscosity that gives Oh.
    let (density, surface_tension, radius): (f64, f64, f64) = (1000.0, 0.0728, 2.0e-3);
    let viscosity = oh * (density * surface_tension * radius).sqrt();
    (Fluid { density, viscosity, surface_tension, sound_speed: 0.0 }, radius)
}

/// s R^2/nu: the dimensionless root of the mode (Im S = 0 when overdamped).
fn dimensionless(mode: Mode, fluid: &Fluid, radius: f64) -> (f64, f64) {
    let unit = fluid.kinematic_viscosity() / (radius * radius);
    match mode {
        Mode::Oscillatory { angular_frequency, damping_rate } => {
            (-damping_rate / unit, angular_frequency / unit)
        }
        Mode::Overdamped { decay_rate } => (-decay_rate / unit, 0.0),
    }
}

fn oscillatory(mode: Mode) -> (f64, f64) {
    match mode {
        Mode::Oscillatory { angular_frequency, damping_rate } => (angular_frequency, damping_rate),
        Mode::Overdamped { .. } => panic!("overdamped: {mode:?}"),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn every_row_of_the_reference_table() {
    let mut lines = REFERENCE_TABLE.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let mut worst = [0.0_f64; 3];
    let mut rows = 0;
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        let get = |name: &str| -> f64 { fields[col(name)].parse().unwrap() };
        let fluid = Fluid {
            density: get("rho"),
            viscosity: get("mu"),
            surface_tension: get("sigma"),
            sound_speed: 0.0,
        };
        let radius = get("R");
        let mode = viscous_mode(2, &fluid, radius).unwrap();
        let (omega, gamma) = oscillatory(mode);
        let period = mode.period().unwrap();
        let errors = [rel(omega, get("omega")), rel(gamma, get("gamma")), rel(period, get("T"))];
        println!(
            "{:<22} R {:<9} omega {:.3e} gamma {:.3e} T {:.3e}",
            fields[0], radius, errors[0], errors[1], errors[2]
        );
        for (w, e) in worst.iter_mut().zip(errors) {
            assert!(e < TABLE_REL, "{line}: omega {omega}, gamma {gamma}, T {period}");
            *w = w.max(e);
        }
        assert!(rel(ohnesorge(&fluid, radius), get("Oh")) < TABLE_CLOSED_FORM_REL, "{line}");
        assert!(rel(inviscid_frequency(2, &fluid, radius), get("omega0")) < TABLE_CLOSED_FORM_REL);
        let t0 = rayleigh_period(fluid.density, fluid.surface_tension, radius);
        assert!(rel(t0, get("T0")) < TABLE_CLOSED_FORM_REL, "{line}");
        assert!(rel(weak_damping(2, &fluid, radius), get("gamma_weak_4nu_R2")) < TABLE_CLOSED_FORM_REL);
        rows += 1;
    }
    println!("worst relative error: omega {:.2e}, gamma {:.2e}, T {:.2e}", worst[0], worst[1], worst[2]);
    assert_eq!(rows, 13, "the table has 13 rows");
}

#[test]
fn inviscid_limit() {
    for n in [2, 3, 4] {
        let (mut fluid, radius) = water_like(0.0);
        let omega0 = inviscid_frequency(n, &fluid, radius);
        // mu = 0 exactly: omega0 and no damping, by construction, with nothing divided by mu.
        assert_eq!(
            viscous_mode(n, &fluid, radius).unwrap(),
            Mode::Oscillatory { angular_frequency: omega0, damping_rate: 0.0 }
        );
        if n == 2 {
            // Eq. 34 is the same frequency.
            let period = viscous_mode(n, &fluid, radius).unwrap().period().unwrap();
            assert!(rel(period, rayleigh_period(fluid.density, fluid.surface_tension, radius)) < 1e-15);
        }
        // mu -> 0 continuously, down to Oh = 3e-30 (Omega = 8e29): omega -> omega0 with the
        // relative shift sqrt(2) n (n-1)^2 Omega^{-3/2}, gamma -> 2n(n-1) nu/R^2 with
        // (n-1)/sqrt(2 Omega); each bounded here by twice its leading term.
        let nf = f64::from(n);
        for viscosity in [1e-6, 1e-9, 1e-15, 1e-30] {
            fluid.viscosity = viscosity;
            let big_omega = (nf * (nf * nf - 1.0)).sqrt() / ohnesorge(&fluid, radius);
            let (omega, gamma) = oscillatory(viscous_mode(n, &fluid, radius).unwrap());
            let freq_bound = 2.0 * 2f64.sqrt() * nf * (nf - 1.0).powi(2) * big_omega.powf(-1.5);
            let damp_bound = 2.0 * (nf - 1.0) / (2.0 * big_omega).sqrt();
            // The floors: a few ulp of rounding where the bounds fall below it.
            assert!(
                rel(omega, omega0) <= freq_bound.max(4e-16),
                "n {n}, mu {viscosity}: {omega} vs {omega0}"
            );
            let weak = weak_damping(n, &fluid, radius);
            assert!(rel(gamma, weak) <= damp_bound.max(1e-15), "n {n}, mu {viscosity}: {gamma} vs {weak}");
            assert!(
                gamma > 0.0 && gamma < weak,
                "n {n}, mu {viscosity}: the exact rate is below the weak one"
            );
        }
    }
}

#[test]
fn weak_viscosity_expansion() {
    // docs/theory.md section 8: 1 - gamma R^2/(2n(n-1) nu) -> (n-1)/sqrt(2 Omega). The series
    // solution of G = 0 about S = i Omega in Omega^{-1/2} (sympy, in
    // tests/fixtures/viscous_modes_mpmath.py) continues, with no Omega^{-1} term,
    //   1 - gamma/gamma_weak = (n-1)/sqrt(2 Omega) + c3 Omega^{-3/2} + c4 Omega^{-2} + ...,
    //   c3 = sqrt(2) (n-1)(4n^2 + 24n - 15)/16,  c4 = -(n-1)(36n^2 - 80n + 15)/8,
    //   omega/omega0 - 1 = -sqrt(2) n(n-1)^2 Omega^{-3/2} - 3n(n-1)^2 Omega^{-2} + O(Omega^{-5/2}).
    // Each check allows twice the first neglected term.
    for n in [2, 3] {
        let nf = f64::from(n);
        let c3 = 2f64.sqrt() * (nf - 1.0) * (4.0 * nf * nf + 24.0 * nf - 15.0) / 16.0;
        let c4 = -(nf - 1.0) * (36.0 * nf * nf - 80.0 * nf + 15.0) / 8.0;
        let k = nf * (nf - 1.0).powi(2);
        for oh in [1e-3, 1e-4, 1e-5] {
            let (fluid, radius) = water_like(oh);
            let big_omega = (nf * (nf * nf - 1.0)).sqrt() / ohnesorge(&fluid, radius);
            let (omega, gamma) = oscillatory(viscous_mode(n, &fluid, radius).unwrap());
            let deficit = 1.0 - gamma / weak_damping(n, &fluid, radius);
            let lead = (nf - 1.0) / (2.0 * big_omega).sqrt();
            let residual = deficit - lead;
            println!(
                "n {n} Oh {oh:e}: 1 - gamma/gamma_weak {deficit:.6e}, (n-1)/sqrt(2 Omega) {lead:.6e}, \
                 residual/(c3 Omega^-1.5) {:.6}",
                residual / (c3 * big_omega.powf(-1.5))
            );
            // The docs/theory.md limit, to its next order.
            assert!(residual.abs() <= 2.0 * c3 * big_omega.powf(-1.5), "n {n}, Oh {oh}: {residual:e}");
            // The next order itself, to the one after.
            let beyond = residual - c3 * big_omega.powf(-1.5);
            assert!(beyond.abs() <= 2.0 * c4.abs() * big_omega.powi(-2), "n {n}, Oh {oh}: {beyond:e}");
            let shift = omega / inviscid_frequency(n, &fluid, radius) - 1.0;
            let freq_beyond = shift + 2f64.sqrt() * k * big_omega.powf(-1.5);
            assert!(freq_beyond.abs() <= 2.0 * 3.0 * k * big_omega.powi(-2), "n {n}, Oh {oh}: {shift:e}");
        }
    }
}

#[test]
fn mode_two_overdamped_above_oh_0_8451() {
    // docs/theory.md section 8 quotes 0.8451; mpmath gives 0.84509253951789 (the maximum of
    // Omega^2(S) on the real axis). The 1e-12 allows the last digits of the golden section.
    let oh_c = critical_ohnesorge(2).unwrap();
    assert!((oh_c - 0.84509253951789).abs() < 1e-12, "{oh_c}");
    assert!((oh_c - 0.8451).abs() < 5e-5, "{oh_c}");
    for (oh, overdamped) in [(0.8450, false), (0.8451, true), (0.9, true), (0.8, false)] {
        let (fluid, radius) = water_like(oh);
        let mode = viscous_mode(2, &fluid, radius).unwrap();
        assert_eq!(matches!(mode, Mode::Overdamped { .. }), overdamped, "Oh {oh}: {mode:?}");
        assert_eq!(mode.period().is_none(), overdamped);
        assert!(mode.decay_rate() > 0.0);
    }
    // Across Oh_c the decay rate is continuous: both sides are within the square-root
    // splitting of the double root S_c = -2.7874016406 (mpmath), |S - S_c| <=
    // sqrt(2 |Omega^2 - Omega_c^2|/|c|) with c = -2.18566, doubled for the model's error.
    let (s_c, curvature) = (-2.787401640630025, -2.185657624);
    for side in [-1.0, 1.0] {
        let oh = oh_c * (1.0 + side * 1e-6);
        let (fluid, radius) = water_like(oh);
        let (re, im) = dimensionless(viscous_mode(2, &fluid, radius).unwrap(), &fluid, radius);
        let d_omega2 = (6.0 / (oh * oh) - 6.0 / (oh_c * oh_c)).abs();
        let split = (2.0 * d_omega2 / -curvature).sqrt();
        assert!(((re - s_c).powi(2) + im * im).sqrt() <= 2.0 * split, "side {side}: {re} {im}");
    }
}

#[test]
fn mode_three_overdamps_earlier() {
    // mpmath: Oh_c(3) = 0.6599197481316526; higher modes overdamp at smaller Oh.
    let oh_c = critical_ohnesorge(3).unwrap();
    assert!((oh_c - 0.6599197481316526).abs() < 1e-12, "{oh_c}");
    for (oh, overdamped) in [(0.6599, false), (0.6600, true)] {
        let (fluid, radius) = water_like(oh);
        let mode = viscous_mode(3, &fluid, radius).unwrap();
        assert_eq!(matches!(mode, Mode::Overdamped { .. }), overdamped, "Oh {oh}: {mode:?}");
    }
    assert!(critical_ohnesorge(4).unwrap() < oh_c);
}

#[test]
fn roots_match_mpmath() {
    // (n, Oh, Re S, Im S) from tests/fixtures/viscous_modes_mpmath.py; Im S = 0: overdamped.
    let cases = [
        (2, 0.1, -3.298265124392399, 23.85617651702122),
        (2, 0.5, -2.81748600506726, 3.783526457622249),
        (2, 0.8, -2.789335681785801, 0.9440458701488691),
        (3, 0.003, -11.57716346850622, 1632.554149589263),
        (3, 0.03, -10.58803910516661, 161.8466281215632),
        (3, 0.3, -7.261172397985244, 13.24275727093054),
        (3, 0.65, -6.794832133874626, 1.170730195465364),
        (2, 1.0, -1.300625745145596, 0.0),
        (2, 3.0, -0.1133885321781317, 0.0),
        (3, 1.0, -1.707640008554675, 0.0),
    ];
    for (n, oh, re, im) in cases {
        let (fluid, radius) = water_like(oh);
        let mode = viscous_mode(n, &fluid, radius).unwrap();
        let (got_re, got_im) = dimensionless(mode, &fluid, radius);
        assert!(rel(got_re, re) < MPMATH_REL, "n {n}, Oh {oh}: Re S {got_re} vs {re}");
        if im == 0.0 {
            assert!(matches!(mode, Mode::Overdamped { .. }), "n {n}, Oh {oh}: {mode:?}");
        } else {
            assert!(rel(got_im, im) < MPMATH_REL, "n {n}, Oh {oh}: Im S {got_im} vs {im}");
        }
    }
}

#[test]
fn stokes_limit() {
    // Oh -> infinity: S -> -Omega^2/(2(n^2-1)), i.e. s -> -n sigma/(2 mu R) (creeping flow),
    // times 1 + c Omega^2 with c = (3n^2 + 2n + 1)/(8n(n-1)^2(n+1)^2(n+2)) (sympy, in
    // tests/fixtures/viscous_modes_mpmath.py). Allowed: c Omega^4, the order after.
    for n in [2, 3] {
        let nf = f64::from(n);
        let c = (3.0 * nf * nf + 2.0 * nf + 1.0)
            / (8.0 * nf * (nf - 1.0).powi(2) * (nf + 1.0).powi(2) * (nf + 2.0));
        for oh in [10.0, 100.0, 1000.0] {
            let (fluid, radius) = water_like(oh);
            let mode = viscous_mode(n, &fluid, radius).unwrap();
            assert!(matches!(mode, Mode::Overdamped { .. }), "n {n}, Oh {oh}: {mode:?}");
            let stokes = nf * fluid.surface_tension / (2.0 * fluid.viscosity * radius);
            let big_omega2 = nf * (nf * nf - 1.0) / (oh * oh);
            let correction = mode.decay_rate() / stokes - 1.0;
            println!(
                "n {n} Oh {oh}: decay/Stokes - 1 = {correction:.4e}, c Omega^2 = {:.4e}",
                c * big_omega2
            );
            // 1e-14: rounding of the ratio once c Omega^4 falls below it.
            let allowed = c * big_omega2 * big_omega2 + 1e-14;
            assert!((correction - c * big_omega2).abs() <= allowed, "n {n}, Oh {oh}: {correction:e}");
        }
    }
}
