//! Walls against what is exact for them: water at rest in a tank under gravity is pushed by
//! the walls with its weight, its pressure grows with depth at rho g from zero at its
//! surface, and no liquid particle crosses a wall's face.

use droplet::analysis::walls::{late_mean, pool};
use droplet::analysis::{Sample, sessile};
use droplet::scene::Scene;
use droplet::scene::bodies::ROW;

const TANK: &str = include_str!("../../scenarios/walls/hydrostatic_tank.yaml");
const G: f64 = 9.81;
const RHO: f64 = 1000.0;

/// The tank at Δs = 0.1 mm (H/20) for 20 ms, started hydrostatic. The walls' force against the
/// weight within 1%: at rest the two balance exactly, and 1% holds the acoustic ringing left
/// over the last half (0.3% of the weight at its peaks). The pressure's slope within 3% of
/// rho g: the kernel's first moment on the lattice at h = Δs falls 0.5% short of one, and the
/// particles steepen the gradient by as much to hold the liquid. The pressure at the floor's
/// face within 1% of rho g H, H the liquid's height to the top row's half row: the same 0.5%
/// and a half row of surface (the fit over the interior, three spacings from the walls and the
/// surface: `analysis::walls::pool`). No liquid particle past a wall's face at any snapshot, and none
/// of the floor's rows flagged as free surface.
#[test]
fn a_tank_at_rest_pushes_its_weight_and_holds_the_hydrostatic_pressure() {
    let spacing = 1.0e-4;
    let overrides = [
        format!("geometry.spacing={spacing:e}"),
        "run.end_time=0.02".to_string(),
        "output={sample_interval: 1.0e-4, snapshot_times: [0.005, 0.01, 0.015, 0.02]}".to_string(),
    ];
    let scene = Scene::parse(TANK, &overrides).unwrap();
    let out = tempfile::tempdir().unwrap();
    let r = droplet::run::run(&scene, out.path()).unwrap();
    assert!(r.summary.completed(), "{:?}", r.summary.ending);

    let last = r.snapshots.last().unwrap();
    let weight = last.particles.iter().map(|p| p.mass).sum::<f64>() * G;
    let late: Vec<f64> = r.samples.iter().filter(|s| s.time > 0.01).map(|s| s.wall_force_y).collect();
    let force = late.iter().sum::<f64>() / late.len() as f64;
    assert!((force / weight - 1.0).abs() < 0.01, "wall force {force} N/m against the weight {weight} N/m");
    let sideways = r.samples.iter().map(|s| s.wall_force_x.abs()).fold(0.0, f64::max);
    assert!(sideways < 0.01 * weight, "sideways wall force {sideways} N/m");

    for snapshot in &r.snapshots {
        for p in &snapshot.particles {
            assert!(
                p.x.y > 0.0 && p.x.x.abs() < 2.0e-3,
                "a liquid particle at {} past a face at {} s",
                p.x,
                snapshot.time
            );
        }
    }

    // Free-surface detection reads the walls as neighbours: no particle of the floor's rows is flagged.
    let at_floor: Vec<_> = last.particles.iter().filter(|p| p.x.y < 2.0 * ROW * spacing).collect();
    assert!(
        !at_floor.is_empty() && at_floor.iter().all(|p| !p.surface),
        "a particle at the floor flagged as surface"
    );
    let x: Vec<_> = last.particles.iter().map(|p| p.x).collect();
    let p: Vec<f64> = last.particles.iter().map(|p| p.pressure).collect();
    let pool = pool(&x, &p, spacing, ROW * spacing).unwrap();
    assert!(
        (pool.gradient / (-RHO * G) - 1.0).abs() < 0.03,
        "dp/dy {} Pa/m against {}",
        pool.gradient,
        -RHO * G
    );
    let exact = RHO * G * pool.height;
    assert!(
        (pool.floor_pressure / exact - 1.0).abs() < 0.01,
        "pressure at the floor {} Pa against rho g H = {exact} Pa",
        pool.floor_pressure
    );
}

/// Under a body force the default sound speed holds a fall across the scene, sqrt(2 g D) for its
/// extent D along g, at the flow Mach number of the bodies' speeds: a 10 cm tank gets at least
/// 28 m/s, where its capillary scale alone would give a few.
#[test]
fn a_tall_tank_gets_the_sound_speed_of_a_fall_across_it() {
    let tall = [
        "geometry={spacing: 2.0e-3, bodies: [{rectangle: {center: [0.0, 0.05], size: [0.2, 0.1]}}]}",
        "walls=[{rectangle: {center: [0.0, -0.004], size: [0.216, 0.008]}, contact_angle: 90}]",
    ];
    let overrides: Vec<String> = tall.iter().map(|s| s.to_string()).collect();
    let scene = Scene::parse(TANK, &overrides).unwrap();
    let fall = (2.0 * G * 0.108).sqrt() / droplet_systems::params::FLOW_MACH;
    assert!(
        scene.fluid.sound_speed >= fall * (1.0 - 1e-12),
        "{} m/s against {fall} m/s",
        scene.fluid.sound_speed
    );
    let without: Vec<String> = vec![overrides[0].clone(), "walls=[]".to_string()];
    let free = Scene::parse(TANK, &without).unwrap();
    assert!(
        free.fluid.sound_speed < 0.5 * fall,
        "a free body falls without pressure: {} m/s",
        free.fluid.sound_speed
    );
}

const LAYER: &str = include_str!("../../scenarios/walls/sliding_layer.yaml");

/// The floor's impulse on a viscous layer sliding at U over a no-slip floor, against Stokes's
/// first problem, 2 mu U L sqrt(t / (pi nu)) per metre of depth (exact while the shear layer
/// sqrt(nu t) is thin against the layer: 0.14 mm of 0.5 mm at 2 ms), within 3% from 0.2 ms on,
/// where the shear layer spans two spacings; on a free-slip floor under 1e-3 of it: the wall
/// particles then move with the liquid above them, and only the layer's ends see a difference.
#[test]
fn a_no_slip_floor_shears_a_sliding_layer_as_stokes_first_problem_and_a_free_slip_one_not() {
    let (mu, nu, u, length) = (0.01, 1.0e-5, 0.01, 4.0e-3);
    let stokes = |t: f64| 2.0 * mu * u * length * (t / (std::f64::consts::PI * nu)).sqrt();
    let loss = |overrides: &[&str]| {
        let mut all = vec!["output={sample_interval: 2.0e-4}".to_string()];
        all.extend(overrides.iter().map(|s| s.to_string()));
        let scene = Scene::parse(LAYER, &all).unwrap();
        let out = tempfile::tempdir().unwrap();
        let r = droplet::run::run(&scene, out.path()).unwrap();
        assert!(r.summary.completed(), "{:?}", r.summary.ending);
        let p0 = r.samples[0].momentum_x;
        r.samples[1..].iter().map(|s| (s.time, p0 - s.momentum_x)).collect::<Vec<_>>()
    };
    for (t, lost) in loss(&[]) {
        assert!(
            (lost / stokes(t) - 1.0).abs() < 0.03,
            "at {t} s the floor took {lost}, Stokes {}",
            stokes(t)
        );
    }
    let free = "walls=[{rectangle: {center: [0.0, -2.0e-4], size: [6.0e-3, 4.0e-4]}, contact_angle: 90, slip: free_slip}]";
    for (t, lost) in loss(&["geometry.spacing=5.0e-5", free]) {
        assert!(
            lost.abs() < 1e-3 * stokes(t),
            "at {t} s a free-slip floor took {lost}, Stokes {}",
            stokes(t)
        );
    }
}

const SESSILE: &str = include_str!("../../scenarios/walls/sessile_drop.yaml");

/// The mean of `f` over the samples of a run's last 10 ms (`analysis::walls::late_mean`).
fn last_10_ms(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> f64 {
    late_mean(samples, samples.last().unwrap().time - 0.01, f)
}
const SESSILE_GRAVITY: &str = include_str!("../../scenarios/walls/sessile_drop_gravity.yaml");

/// The sessile drop at Δs = 50 µm (N = 629) on walls of 60, 120 and 150 degrees, without
/// gravity, released from its block with 90 degree corners: at 30 ms the measured contact
/// angle within 3 degrees of the wall's, the height within 2% of the exact cap of the drop's
/// area and the base within 2% (5% above 135 degrees, where it is a short chord: the targets;
/// they read 60.2, 120.4 and 149.7 degrees, the base -0.5%, -0.8% and +0.4%), and the walls'
/// force and the surface force summing to zero within 1% of 2 sigma sin theta, the pull each
/// balances (the liquid's pairs cancel exactly), averaged over the last 10 ms.
#[test]
fn a_sessile_drop_takes_the_walls_angle_and_the_cap_of_its_area() {
    for theta_deg in [60.0_f64, 120.0, 150.0] {
        let overrides = [
            "geometry.spacing=5.0e-5".to_string(),
            format!(
                "walls=[{{rectangle: {{center: [0.0, -2.0e-4], size: [6.0e-3, 4.0e-4]}}, contact_angle: {theta_deg}}}]"
            ),
        ];
        let scene = Scene::parse(SESSILE, &overrides).unwrap();
        let out = tempfile::tempdir().unwrap();
        let r = droplet::run::run(&scene, out.path()).unwrap();
        assert!(r.summary.completed(), "{theta_deg}: {:?}", r.summary.ending);
        let drop = r.drops.last().unwrap();
        let (sigma, theta) = (scene.fluid.surface_tension, theta_deg.to_radians());
        let cap = sessile::cap(drop.area, theta, sigma).unwrap();
        let angle = drop.contact_angle.expect("the drop touches the floor");
        assert!((angle - theta_deg).abs() < 3.0, "{theta_deg}: measured {angle} degrees");
        let height = drop.height.unwrap() / cap.height - 1.0;
        assert!(height.abs() < 0.02, "{theta_deg}: height {:+.2}% off the cap", 100.0 * height);
        let base = drop.base_width.unwrap() / cap.base_width - 1.0;
        let base_tolerance = if theta_deg > 135.0 { 0.05 } else { 0.02 };
        assert!(base.abs() < base_tolerance, "{theta_deg}: base {:+.2}% off the cap", 100.0 * base);
        let pull = 2.0 * sigma * theta.sin();
        let sum = last_10_ms(&r.samples, |s| s.wall_force_y + s.surface_force_y)
            .hypot(last_10_ms(&r.samples, |s| s.wall_force_x + s.surface_force_x));
        assert!(sum < 0.01 * pull, "{theta_deg}: walls and surface force sum to {sum} N/m against {pull}");
    }
}

/// The sessile drop on a 60 degree floor under gravity at Bond numbers 0.1 and 1 (g = 14.7
/// and 147 m/s^2 on its 1.57 mm^2, N = 629, the scene of `sessile_drop_gravity.yaml`) at 40 ms: its height and base within 3% of the
/// exact 2D Young-Laplace drop of its area and angle (S1-S5; the target; it reads +0.1% and
/// -0.4% at Bo 0.1, -0.0% and -0.5% at Bo 1), and the walls' force and the surface force
/// holding its weight within 1% of the larger of the weight and 2 sigma sin theta over the
/// last 10 ms (the liquid's pairs cancel, so at rest the three balance exactly; it holds it
/// to 0.1% and 0.2%).
#[test]
fn a_sessile_drop_under_gravity_takes_the_young_laplace_shape() {
    for g in [14.7_f64, 147.0] {
        let scene = Scene::parse(SESSILE_GRAVITY, &[format!("body_force=[0.0, -{g}]")]).unwrap();
        let out = tempfile::tempdir().unwrap();
        let r = droplet::run::run(&scene, out.path()).unwrap();
        assert!(r.summary.completed(), "g {g}: {:?}", r.summary.ending);
        let drop = r.drops.last().unwrap();
        let (rho, sigma, theta) = (scene.fluid.density, scene.fluid.surface_tension, 60f64.to_radians());
        let exact = sessile::sessile(drop.area, theta, rho, sigma, g).unwrap();
        let height = drop.height.unwrap() / exact.height - 1.0;
        assert!(height.abs() < 0.03, "g {g}: height {:+.2}% off Young-Laplace", 100.0 * height);
        let base = drop.base_width.unwrap() / exact.base_width - 1.0;
        assert!(base.abs() < 0.03, "g {g}: base {:+.2}% off Young-Laplace", 100.0 * base);
        // The particles' mass is rho0 times their lattice area, the drop's sum of m/rho to 1e-3.
        let weight = rho * g * drop.area;
        let held = last_10_ms(&r.samples, |s| s.wall_force_y + s.surface_force_y);
        let scale = weight.max(2.0 * sigma * theta.sin());
        assert!((held - weight).abs() < 0.01 * scale, "g {g}: walls and surface hold {held} N/m of {weight}");
    }
}

/// The drop of `spreading.yaml`, placed at 90 degrees on a 30 degree floor (N = 629), at 40 ms:
/// its angle within 3 degrees of the wall's, its height and base within 2% of the exact cap
/// (the targets; it reads 30.2 degrees, -0.2% and -1.2%), having spread from a base of
/// 44% of the cap's.
#[test]
fn a_drop_spreads_on_a_30_degree_wall_to_the_cap_of_its_area() {
    let scene = Scene::parse(include_str!("../../scenarios/walls/spreading.yaml"), &[]).unwrap();
    let out = tempfile::tempdir().unwrap();
    let r = droplet::run::run(&scene, out.path()).unwrap();
    assert!(r.summary.completed(), "{:?}", r.summary.ending);
    let drop = r.drops.last().unwrap();
    let cap = sessile::cap(drop.area, 30f64.to_radians(), scene.fluid.surface_tension).unwrap();
    let angle = drop.contact_angle.expect("the drop touches the floor");
    assert!((angle - 30.0).abs() < 3.0, "measured {angle} degrees");
    let height = drop.height.unwrap() / cap.height - 1.0;
    assert!(height.abs() < 0.02, "height {:+.2}% off the cap", 100.0 * height);
    let base = drop.base_width.unwrap() / cap.base_width - 1.0;
    assert!(base.abs() < 0.02, "base {:+.2}% off the cap", 100.0 * base);
}

/// The sessile drop released narrow (a 1 x 1.57 mm block, its contact line advancing) and wide
/// (3 x 0.52 mm, receding) on a 60 degree floor without gravity (N = 629): at 50 ms the two
/// measured angles within 2 degrees of each other (the target; contact line pinning would
/// show as a gap) and each within 3 degrees of the wall's. It reads 60.1 and 60.2 degrees.
#[test]
fn advancing_and_receding_drops_settle_at_one_angle() {
    let angle = |size: [f64; 2]| {
        let body = format!(
            "geometry={{spacing: 5.0e-5, bodies: [{{rectangle: {{center: [0.0, {}], size: [{}, {}]}}}}]}}",
            0.5 * size[1],
            size[0],
            size[1]
        );
        let scene = Scene::parse(SESSILE, &[body, "run.end_time=0.05".to_string()]).unwrap();
        let out = tempfile::tempdir().unwrap();
        let r = droplet::run::run(&scene, out.path()).unwrap();
        assert!(r.summary.completed(), "{size:?}: {:?}", r.summary.ending);
        r.drops.last().unwrap().contact_angle.expect("the drop touches the floor")
    };
    let (advancing, receding) = (angle([1.0e-3, 1.5708e-3]), angle([3.0e-3, 5.236e-4]));
    assert!((advancing - receding).abs() < 2.0, "advancing {advancing}, receding {receding} degrees");
    for a in [advancing, receding] {
        assert!((a - 60.0).abs() < 3.0, "{a} degrees on a 60 degree wall");
    }
}
