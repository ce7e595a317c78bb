//! Scenes of bodies against what is exact for them: a uniform body force accelerates the
//! centre of mass at g, bodies apart stay apart drops and touching ones are one, and a
//! square's particles keep the area of the circle it relaxes to and it swings at the exact
//! mode-4 period once small, a viscous square decays as the exact mode too; colliding drops
//! merge with zero momentum; viscous drops coalesce with Hopper's neck, a merged viscous
//! drop swings and decays as the exact mode 2, and a retracting sheet's half gains momentum at
//! twice the surface tension.

use droplet::analysis::drops::Drop;
use droplet::run::RunRecord;
use droplet::scene::Scene;

const FREE_FALL: &str = include_str!("../../scenarios/bodies/free_fall.yaml");
const COALESCENCE: &str = include_str!("../../scenarios/bodies/coalescence_equal.yaml");
const SQUARE: &str = include_str!("../../scenarios/bodies/square_water.yaml");
const SQUARE_VISCOUS: &str = include_str!("../../scenarios/bodies/square_viscous.yaml");
const COLLISION: &str = include_str!("../../scenarios/bodies/collision_head_on.yaml");
const COALESCENCE_VISCOUS: &str = include_str!("../../scenarios/bodies/coalescence_viscous.yaml");
const COALESCENCE_TENFOLD: &str = include_str!("../../scenarios/bodies/coalescence_equal_viscous.yaml");
const SHEET: &str = include_str!("../../scenarios/bodies/sheet_retraction.yaml");

/// Runs `text` with `overrides`; the record and its drops' rows, which drops.csv holds.
fn run(text: &str, overrides: &[&str]) -> (RunRecord, Vec<Drop>) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let scene = Scene::parse(text, &overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let record = droplet::run::run(&scene, out.path()).unwrap();
    assert!(record.summary.completed(), "{:?}", record.summary.ending);
    let file = csv::Reader::from_path(out.path().join("drops.csv"))
        .unwrap()
        .deserialize()
        .collect::<Result<Vec<Drop>, _>>()
        .unwrap();
    assert_eq!(file, record.drops, "drops.csv holds the record's rows");
    let drops = record.drops.clone();
    (record, drops)
}

/// The total momentum of a free fall grows as -M g t: the internal forces sum to zero pair by
/// pair and a constant acceleration is integrated exactly, so 1e-3 of g (the free-fall target's 0.1%) is
/// a loose bound on round-off.
#[test]
fn a_body_force_accelerates_the_centre_of_mass_at_g() {
    let (r, _) = run(FREE_FALL, &["geometry.spacing=1.0e-4", "run.end_time=0.003"]);
    let mass = r.summary.particles as f64 * 1000.0 * 1.0e-8;
    let v: Vec<(f64, f64)> = r.samples.iter().map(|s| (s.time, s.momentum_y / mass)).collect();
    let slope = droplet::analysis::slope(&v).unwrap();
    assert!((slope / -9.81 - 1.0).abs() < 1e-3, "acceleration {slope} m/s^2");
    let sideways = r.samples.iter().map(|s| s.momentum_x.abs() / mass).fold(0.0, f64::max);
    assert!(sideways < 1e-9, "sideways drift {sideways} m/s");
    assert!(r.samples.iter().all(|s| s.drops == 1));
}

/// Two drops a few rows apart at rest stay two drops; touching, they are one from the start.
#[test]
fn drops_are_the_connected_bodies() {
    let short = ["geometry.spacing=1.0e-4", "run.steps=20"];
    let apart = COALESCENCE.replace("center: [1.0e-3, 0.0]", "center: [1.4e-3, 0.0]");
    let (r, drops) = run(&apart, &short);
    assert_eq!((r.summary.drops.start, r.summary.drops.end), (2, 2));
    assert!(r.summary.drops.changes.is_empty());
    // Ranked by size, then by centroid x: the lattice gives the two circles their own counts.
    for pair in drops.chunks(2) {
        let (a, b) = (&pair[0], &pair[1]);
        assert_eq!((a.drop, b.drop), (0, 1));
        assert!(a.particles > b.particles || (a.particles == b.particles && a.x < b.x), "{a:?} before {b:?}");
    }
    let (r, drops) = run(COALESCENCE, &short);
    assert_eq!((r.summary.drops.start, r.summary.drops.end), (1, 1));
    assert_eq!(drops[0].particles, r.summary.particles);
}

/// The hex square's initial |c_4| / r_eq at Δs = 1e-4, as its lattice points give it.
const A4: f64 = 0.1341;

/// The square's particles fill its area L^2 to within the half row at its edge, and keep their
/// area as it rounds: r_eq = sqrt(sum m / rho / pi) moves by half the density's variation, a
/// few percent at most in the first 2 ms; 0.5% is the bodies' target.
#[test]
fn a_square_keeps_the_area_of_its_circle() {
    let (r, drops) = run(SQUARE, &["geometry.spacing=1.0e-4", "run.end_time=0.002"]);
    let (side, dx) = (2.0e-3, 1.0e-4);
    let filled = r.summary.particles as f64 * dx * dx;
    assert!((filled - side * side).abs() <= 0.5 * 4.0 * side * droplet::scene::bodies::PITCH * dx);
    let r_eq = (filled / std::f64::consts::PI).sqrt();
    assert!((drops[0].r_eq / r_eq - 1.0).abs() < 1e-12, "r_eq {} at the start", drops[0].r_eq);
    let worst = drops.iter().map(|d| (d.r_eq / r_eq - 1.0).abs()).fold(0.0, f64::max);
    assert!(worst < 5e-3, "r_eq off by {worst}");
    // The square's own mode 4, |c_4| / r_eq = A4 for its lattice points; it swings through
    // round (|c_4| near zero) within the first half period, T_4 / 2 = 1.8 ms.
    assert!((drops[0].a4 - A4).abs() < 0.002, "a_4 {}", drops[0].a4);
    let least = drops.iter().map(|d| d.a4).fold(f64::INFINITY, f64::min);
    assert!(least < 0.25 * drops[0].a4, "least a_4 {least}");
    assert!(drops.iter().all(|d| d.drop == 0));
}

/// The period and damping of drop 0's mode n = `mode` (2 or 4) once |a_n| < 0.05
/// ([`late_swing`](droplet::analysis::bodies::late_swing), its maxima a quarter of the exact
/// period apart at least), and the exact viscous mode n of the liquid at the particles' r_eq
/// (docs/theory.md section 8).
fn late_mode(drops: &[Drop], mode: u32, viscosity: f64) -> (f64, f64, droplet::analysis::theory::Mode) {
    let fluid = droplet_systems::params::Fluid {
        density: 1000.0,
        viscosity,
        surface_tension: 0.0728,
        sound_speed: 1.0,
    };
    let exact = droplet::analysis::theory::viscous_mode(mode, &fluid, drops[drops.len() - 1].r_eq).unwrap();
    let gap = 0.25 * exact.period().unwrap();
    let swing =
        droplet::analysis::bodies::late_swing(drops, mode, gap, 0.05).expect("three maxima below 0.05");
    (swing.period, swing.decay_rate, exact)
}

/// The water square swings at the exact mode-4 period once small: within 2% (the bodies'
/// target) at the scene's N = 1554, where the coarse N = 418 is +5.4% and this resolution
/// +1.1%: the error falls about five times as Δs halves. Its damping is not yet the exact one
/// (scenarios/bodies/square_water.yaml).
#[test]
#[ignore = "40 ms at N = 1554: about 15 s"]
fn the_square_swings_at_the_exact_mode_4_period() {
    let (_, drops) = run(SQUARE, &[]);
    let (period, _, exact) = late_mode(&drops, 4, 0.001);
    let t = exact.period().unwrap();
    assert!((period / t - 1.0).abs() < 0.02, "T_4 {period} s against {t} s");
}

/// The same at the coarse N = 418 (3 s): within 8%, its measured +5.4% and room for the
/// samples' scatter; a surface force off by 20% would move the period by 10%.
#[test]
fn the_coarse_square_swings_near_the_exact_mode_4_period() {
    let (_, drops) = run(SQUARE, &["geometry.spacing=1.0e-4"]);
    let (period, _, exact) = late_mode(&drops, 4, 0.001);
    let t = exact.period().unwrap();
    assert!((period / t - 1.0).abs() < 0.08, "T_4 {period} s against {t} s");
}

/// The viscous square (Oh = 0.035) swings in mode 4 at the exact viscous period and damping
/// once small: within 2% and 25% (the bodies' targets) at the scene's N = 1554 (measured +1.2%
/// and -2.7%).
#[test]
#[ignore = "25 ms at N = 1554: about 10 s"]
fn the_viscous_square_swings_and_decays_as_the_exact_mode_4() {
    viscous_square_within(&[], 0.02, 0.25);
}

/// The same at the coarse N = 418 (3 s), where the curvature's kernel spans a larger share of
/// the mode's wavelength: the period within 8% (measured +4.8%) and the damping within 25%
/// (measured -12.6%).
#[test]
fn the_coarse_viscous_square_swings_and_decays_near_the_exact_mode_4() {
    viscous_square_within(&["geometry.spacing=1.0e-4"], 0.08, 0.25);
}

/// Runs the viscous square with `overrides` and holds its mode 4 to the exact viscous period
/// and damping within the relative `period` and `damping`.
fn viscous_square_within(overrides: &[&str], period: f64, damping: f64) {
    let (_, drops) = run(SQUARE_VISCOUS, overrides);
    mode_within(&drops, 4, period, damping);
}

/// Holds the mode `mode` of drops of a liquid ten times as viscous as water to the exact viscous
/// period and damping within the relative `period` and `damping`.
fn mode_within(drops: &[Drop], mode: u32, period: f64, damping: f64) {
    let (measured, gamma, exact) = late_mode(drops, mode, 0.01);
    let (t, g) = (exact.period().unwrap(), exact.decay_rate());
    assert!((measured / t - 1.0).abs() < period, "T_{mode} {measured} s against {t} s");
    assert!((gamma / g - 1.0).abs() < damping, "gamma {gamma} 1/s against {g} 1/s");
}

/// Two touching drops ten times as viscous as water merge into one drop whose mode 2, once
/// |a_2| < 0.05, swings and decays as the exact viscous mode at the particles' r_eq: within 2%
/// and 25% (the bodies' targets) at the scene's N = 2506 (measured +0.67% and +22%), and the
/// area stays within 0.5% (the bodies' target; measured 0.04%).
#[test]
#[ignore = "160 ms at N = 2506: about 85 s"]
fn merged_viscous_drops_swing_and_decay_as_the_exact_mode_2() {
    merged_within(&[], 0.02, 0.25);
}

/// The same at the coarse N = 630 (160 ms, 14 s): the period within 4% (measured +1.9%) and the
/// damping within 40% (measured +29%: the coarse lattice's own dissipation, as in the square's).
#[test]
fn coarse_merged_viscous_drops_swing_and_decay_near_the_exact_mode_2() {
    merged_within(&["geometry.spacing=1.0e-4"], 0.04, 0.4);
}

/// Runs the tenfold viscous coalescence with `overrides`: one drop throughout, its area within
/// 0.5%, and its mode 2 within the relative `period` and `damping` of the exact.
fn merged_within(overrides: &[&str], period: f64, damping: f64) {
    let (r, drops) = run(COALESCENCE_TENFOLD, overrides);
    assert!(r.samples.iter().all(|s| s.drops == 1));
    let worst = droplet::analysis::bodies::area_drift(&drops);
    assert!(worst < 5e-3, "area off by {worst}");
    mode_within(&drops, 2, period, damping);
}

/// Two drops meeting head on (N = 630, 0.6 ms): they are one drop from contact on, and the
/// total momentum stays zero: every pair force is antisymmetric and shifting moves positions
/// only, so 1e-12 of one drop's momentum bounds round-off.
#[test]
fn colliding_drops_merge_and_keep_zero_momentum() {
    let (r, _) = run(COLLISION, &["geometry.spacing=5.0e-5", "run.end_time=6.0e-4"]);
    assert_eq!((r.summary.drops.start, r.summary.drops.end), (2, 1));
    let contact = r.summary.drops.changes[0].0;
    assert!(contact < 3.0e-4, "one drop from {contact} s");
    let one_drop = 0.5 * r.summary.particles as f64 * 1000.0 * 2.5e-9 * 0.5;
    let worst = r.samples.iter().map(|s| s.momentum_x.hypot(s.momentum_y)).fold(0.0, f64::max);
    assert!(worst < 1e-12 * one_drop, "momentum {worst} against {one_drop}");
}

/// A retracting sheet's half (h = 0.5 mm, N = 1860, 4 ms) gains momentum at 2 sigma, the balance
/// that makes the Taylor-Culick speed exact (T32) and that holds for any rim: at each of the
/// scene's snapshots, while the middle is at rest, within `targets::SHEET_MOMENTUM` (1%, four
/// times the flux of the middle moving at a twentieth of V; measured within 0.03%).
#[test]
fn a_retracting_sheets_half_gains_momentum_at_twice_sigma() {
    use droplet::analysis::bodies::Sheet;
    let (r, _) = run(SHEET, &["run.end_time=0.004"]);
    let sheet = Sheet { centre: glam::DVec2::ZERO, along: glam::DVec2::X, thickness: 5.0e-4 };
    let speed = (2.0 * 0.0728 / (1000.0 * 5.0e-4_f64)).sqrt();
    let balances: Vec<(f64, f64)> = r
        .snapshots
        .iter()
        .filter(|s| s.time > 0.0)
        .map(|s| {
            let particles = || s.particles.iter().map(|p| (p.x, p.v, p.mass));
            assert!(sheet.middle_at_rest(particles(), speed), "the middle moves at {} s", s.time);
            (s.time, -sheet.half_momentum(particles()) / (2.0 * 0.0728 * s.time))
        })
        .collect();
    assert_eq!(balances.len(), 4, "the scene's snapshots to 4 ms");
    for (t, ratio) in balances {
        assert!(
            (ratio - 1.0).abs() < droplet::targets::SHEET_MOMENTUM,
            "{t} s: momentum {ratio} of 2 sigma t"
        );
    }
}

/// The viscous coalescence (a = 1 mm, mu a / sigma = 4 ms) at `spacing`: at each snapshot, tau
/// = sigma t / (mu a), the particles' neck half-width over a and Hopper's (T30).
fn hopper_necks(spacing: f64) -> Vec<(f64, f64, f64)> {
    use droplet::analysis::coalescence::{hopper_neck, neck_half_width};
    let (r, _) = run(COALESCENCE_VISCOUS, &[&format!("geometry.spacing={spacing}")]);
    let necks = r
        .snapshots
        .iter()
        .map(|s| {
            let x: Vec<glam::DVec2> = s.particles.iter().map(|p| p.x).collect();
            let tau = s.time / 4.0e-3;
            (tau, neck_half_width(&x, spacing) / 1.0e-3, hopper_neck(tau))
        })
        .collect::<Vec<_>>();
    assert_eq!(necks.len(), 7, "the scene's snapshots");
    necks
}

/// The neck of two viscous drops (Oh = 1.08) at the coarse a / Δs = 10 (N = 630, 1 s) is within
/// 10% of Hopper's from tau = 0.75 to 2 (measured +4.7%, -0.2%, -1.0%, +0.1%); earlier it runs
/// ahead (+18% at tau = 0.5, +74% at 0.2), as the line tension bridges the gap between the
/// drops within 2.5h (docs/theory.md section 9).
#[test]
fn viscous_drops_coalesce_near_hoppers_neck() {
    for (tau, measured, exact) in hopper_necks(1.0e-4) {
        if tau >= 0.75 {
            assert!((measured / exact - 1.0).abs() < 0.1, "tau {tau}: r_n {measured} a against {exact} a");
        }
    }
}

/// At the scene's a / Δs = 20 the neck is within 10% of Hopper's (the bodies' target) from
/// tau = 0.75 to 2 (measured +4.2%, +0.2%, -0.5%, +1.1%), and where the bridge leads it, up to
/// tau = 0.5, closer than at a / Δs = 10 (+65%, +37%, +14% against +74%, +44%, +18%); the
/// target's range starts at tau = 0.2.
#[test]
#[ignore = "8 ms at N = 2506: about 12 s"]
fn viscous_drops_coalesce_at_hoppers_neck() {
    let (fine, coarse) = (hopper_necks(5.0e-5), hopper_necks(1.0e-4));
    for ((tau, measured, exact), (_, rough, _)) in fine.into_iter().zip(coarse) {
        let error = (measured / exact - 1.0).abs();
        if tau >= 0.75 {
            assert!(error < 0.1, "tau {tau}: r_n {measured} a against {exact} a");
        } else {
            assert!(error < (rough / exact - 1.0).abs(), "tau {tau}: {measured} a, coarser {rough} a");
        }
    }
}
