//! The engine against a recorded reference: 100 steps of the default scene (CSF) and of its
//! IIF variant, particle by particle. The fixtures were written by the engine before any
//! speed work; an optimisation may change round-off, never results.
//! Regenerate (only for a deliberate change of the physics) with
//! `cargo test --release --test it reference_run:: -- --ignored`. The fixtures list particles
//! in the ring packing's order; the engine stores them in its own (spatial) order, so the
//! comparison matches particles by their initial position.

use droplet::scene::{PAPER_SCENE, Scene};
use droplet_systems::particles::components::{Density, Position, Velocity};
use droplet_systems::particles::packing::{ring_packing, stretch};
use std::fmt::Write as _;

const STEPS: usize = 100;

fn variants() -> [(&'static str, Vec<String>); 2] {
    [
        ("csf", vec![]),
        (
            "iif",
            vec![
                "geometry.laplace_start=false".into(),
                "fluid.sound_speed=10".into(),
                "surface_tension={model: iif, strength: 0.01}".into(),
            ],
        ),
    ]
}

/// x, y, vx, vy, rho of every particle after STEPS steps, in shortest round-trip form.
fn state(overrides: &[String]) -> Vec<[f64; 5]> {
    let scene = Scene::parse(PAPER_SCENE, overrides).unwrap();
    let mut sim = droplet::run::build(&scene);
    let start = positions(&mut sim);
    for _ in 0..STEPS {
        sim.step();
    }
    assert!(sim.diagnostics().failure.is_none());
    let w = &mut sim.world;
    let stored: Vec<[f64; 5]> = w
        .query::<(&Position, &Velocity, &Density)>()
        .iter(w)
        .map(|(x, v, r)| [x.0.x, x.0.y, v.0.x, v.0.y, r.0])
        .collect();
    // Back to the order of the ring packing, matching the initial positions exactly.
    let mut x = ring_packing(scene.ring().unwrap().radius, scene.ring().unwrap().rings());
    stretch(&mut x, scene.ring().unwrap().stretch_theta.expect("the default scene is stretched"));
    x.iter()
        .map(|p| stored[start.iter().position(|q| q == p).expect("every packed particle is stored")])
        .collect()
}

fn positions(sim: &mut droplet_systems::Simulation) -> Vec<glam::DVec2> {
    let w = &mut sim.world;
    w.query::<&Position>().iter(w).map(|x| x.0).collect()
}

fn fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("tests/fixtures/reference_{name}_1261_100.csv"))
}

#[test]
fn matches_the_reference_run_particle_by_particle() {
    for (name, overrides) in variants() {
        let text = std::fs::read_to_string(fixture(name)).unwrap();
        let reference: Vec<[f64; 5]> = text
            .lines()
            .map(|l| {
                let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
                [v[0], v[1], v[2], v[3], v[4]]
            })
            .collect();
        let now = state(&overrides);
        assert_eq!(now.len(), reference.len());
        let (mut dx, mut dv, mut drho) = (0.0f64, 0.0f64, 0.0f64);
        for (a, b) in now.iter().zip(&reference) {
            dx = dx.max((a[0] - b[0]).abs()).max((a[1] - b[1]).abs());
            dv = dv.max((a[2] - b[2]).abs()).max((a[3] - b[3]).abs());
            drho = drho.max((a[4] - b[4]).abs());
        }
        println!("{name}: max |dx| {dx:e} m, |dv| {dv:e} m/s, |drho| {drho:e} kg/m^3");
        // Round-off only: positions ~2e-3 m carry ~4e-19 m per ulp; after 100 steps of
        // reordered sums, differences stay below 1e-15 m (a millionth of a nanometre), far
        // below any physical change (the particles move ~1e-6 m in these steps).
        assert!(dx < 1e-15 && dv < 1e-12 && drho < 1e-9, "{name}: the results changed");
    }
}

#[test]
#[ignore]
fn write_reference_fixtures() {
    for (name, overrides) in variants() {
        let mut text = String::new();
        for p in state(&overrides) {
            let _ = writeln!(text, "{:e},{:e},{:e},{:e},{:e}", p[0], p[1], p[2], p[3], p[4]);
        }
        std::fs::write(fixture(name), text).unwrap();
    }
}
