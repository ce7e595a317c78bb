//! The drop's mode 2 as an eigenmode of the discrete equations: the stiffness matrix
//! H = -m da/dx of a relaxed inviscid drop (central differences of the engine's accelerations),
//! its eigenvector nearest Rayleigh's frequency by Rayleigh quotient iteration, and a release
//! along that eigenvector, whose period the step must reproduce. The period of mode 2 is then
//! a property of the discrete forces at rest, apart from amplitude, time step, viscosity and
//! shifting: the eigenvalue says how far the discretisation puts it from the exact theory.

use droplet_systems::Simulation;
use droplet_systems::params::{
    Discretisation, Fluid, LAPLACE_PRESSURE_IN_PARTICLES, Layout, Numerics, Scales,
};
use droplet_systems::particles::components::{Acceleration, DensityOffset, Position, Velocity};
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::surface_tension::csf::{CsfDelta, CsfParams};
use glam::DVec2;
use std::collections::HashMap;

const SIGMA: f64 = 0.0728;
const RADIUS: f64 = 2e-3;

/// The paper's drop at rest as a circle of `rings` rings, relaxed for `relax` steps with 50
/// times water's viscosity (the ring packing itself is not an equilibrium of the forces), then
/// built again inviscid at the relaxed positions with the relaxed density offsets; no shifting,
/// which moves particles outside the equations of motion, and the inviscid drop's share of its
/// Laplace pressure in both (the viscous one's would be none), so that the relaxed state is
/// at rest under the inviscid forces. (The drop, R_eq.)
fn relaxed_drop(rings: usize, sound_speed: f64, relax: usize) -> (Simulation, f64) {
    let spacing = RADIUS / (rings - 1) as f64;
    let x = ring_packing(RADIUS, rings);
    let area_per_particle = ring_area_per_particle(RADIUS, spacing, x.len());
    let equivalent_radius = (x.len() as f64 * area_per_particle / std::f64::consts::PI).sqrt();
    let layout = Layout {
        spacing,
        area_per_particle,
        initial_pressure: SIGMA / equivalent_radius,
        scales: Scales::drop(RADIUS, equivalent_radius),
    };
    let model = SurfaceTension::Csf(CsfParams { delta: CsfDelta::Tangents });
    let build = |x: &[DVec2], viscosity: f64| {
        let fluid = Fluid { density: 1000.0, viscosity, surface_tension: SIGMA, sound_speed };
        let numerics = Numerics {
            shifting: Some(0.0),
            laplace_pressure_in_particles: Some(LAPLACE_PRESSURE_IN_PARTICLES),
            ..Default::default()
        };
        Simulation::new(x, Discretisation::new(fluid, numerics, layout), &model)
    };
    let mut viscous = build(&x, 0.05);
    for _ in 0..relax {
        viscous.step();
    }
    assert!(viscous.diagnostics().failure.is_none(), "{:?}", viscous.diagnostics().failure);
    let w = &mut viscous.world;
    let relaxed: HashMap<[u64; 2], f64> =
        w.query::<(&Position, &DensityOffset)>().iter(w).map(|(p, c)| (key(p.0), c.0)).collect();
    let x: Vec<DVec2> = w.query::<&Position>().iter(w).map(|p| p.0).collect();
    let mut sim = build(&x, 0.0);
    let w = &mut sim.world;
    for (p, mut c) in w.query::<(&Position, &mut DensityOffset)>().iter_mut(w) {
        c.0 = relaxed[&key(p.0)];
    }
    (sim, equivalent_radius)
}

/// A position's bits: the inviscid drop spawns the relaxed positions in an order of its own.
fn key(x: DVec2) -> [u64; 2] {
    [x.x.to_bits(), x.y.to_bits()]
}

fn positions(sim: &mut Simulation) -> Vec<DVec2> {
    let w = &mut sim.world;
    w.query::<&Position>().iter(w).map(|p| p.0).collect()
}

/// The accelerations at positions `x` with every particle at rest: a step so short that
/// nothing moves evaluates them.
fn accelerations(sim: &mut Simulation, x: &[DVec2]) -> Vec<DVec2> {
    let w = &mut sim.world;
    for ((mut p, mut v), x) in w.query::<(&mut Position, &mut Velocity)>().iter_mut(w).zip(x) {
        (p.0, v.0) = (*x, DVec2::ZERO);
    }
    sim.step();
    let w = &mut sim.world;
    w.query::<&Acceleration>().iter(w).map(|a| a.0).collect()
}

/// -da/dx at x0 (row-major, 2N by 2N, x and y of each particle in turn), symmetrised: the
/// forces are minus the gradient of an energy, so its asymmetry is the differences' error.
fn stiffness_over_mass(sim: &mut Simulation, x0: &[DVec2]) -> Vec<f64> {
    sim.world.resource_mut::<Discretisation>().numerics.fixed_dt = Some(1e-15);
    let n = 2 * x0.len();
    // Displacements of 1e-5 spacing: truncation O(d^2) and round-off O(eps a / d) both below 1e-8.
    let d = 1e-5 * sim.discretisation().spacing;
    let mut h = vec![0.0; n * n];
    for k in 0..n {
        let moved = |s: f64| {
            let mut x = x0.to_vec();
            x[k / 2][k % 2] += s;
            x
        };
        let (plus, minus) = (accelerations(sim, &moved(d)), accelerations(sim, &moved(-d)));
        for (i, (p, m)) in plus.iter().zip(&minus).enumerate() {
            h[2 * i * n + k] = -(p.x - m.x) / (2.0 * d);
            h[(2 * i + 1) * n + k] = -(p.y - m.y) / (2.0 * d);
        }
    }
    for i in 0..n {
        for j in 0..i {
            let mean = 0.5 * (h[i * n + j] + h[j * n + i]);
            (h[i * n + j], h[j * n + i]) = (mean, mean);
        }
    }
    h
}

/// Solves (A - mu I) y = b by Gaussian elimination with partial pivoting.
fn solve_shifted(a: &[f64], mu: f64, b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut m: Vec<f64> = a.to_vec();
    for i in 0..n {
        m[i * n + i] -= mu;
    }
    let mut y = b.to_vec();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| m[i * n + c].abs().total_cmp(&m[j * n + c].abs())).unwrap();
        if p != c {
            for k in 0..n {
                m.swap(c * n + k, p * n + k);
            }
            y.swap(c, p);
        }
        let pivot = m[c * n + c];
        for r in c + 1..n {
            let f = m[r * n + c] / pivot;
            if f != 0.0 {
                for k in c..n {
                    m[r * n + k] -= f * m[c * n + k];
                }
                y[r] -= f * y[c];
            }
        }
    }
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|k| m[c * n + k] * y[k]).sum();
        y[c] = (y[c] - s) / m[c * n + c];
    }
    y
}

fn normalised(v: Vec<f64>) -> Vec<f64> {
    let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    v.into_iter().map(|x| x / norm).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn times(a: &[f64], v: &[f64]) -> Vec<f64> {
    a.chunks(v.len()).map(|row| dot(row, v)).collect()
}

/// The eigenpair (omega^2, v) of `a` reached from `start`: two inverse iterations shifted to
/// `guess`, then Rayleigh quotient iteration to a relative 1e-12.
fn eigenpair(a: &[f64], start: &[f64], guess: f64) -> (f64, Vec<f64>) {
    let mut v = normalised(start.to_vec());
    for _ in 0..2 {
        v = normalised(solve_shifted(a, guess, &v));
    }
    let mut mu = dot(&v, &times(a, &v));
    for _ in 0..20 {
        v = normalised(solve_shifted(a, mu, &v));
        let next = dot(&v, &times(a, &v));
        let converged = (next - mu).abs() < 1e-12 * mu;
        mu = next;
        if converged {
            break;
        }
    }
    (mu, v)
}

/// The projection on `v` of the displacement from x0 of a drop kicked at t = 0 with velocity
/// `kick` v, sampled at every step for `duration`: (t, q).
fn kicked(sim: &mut Simulation, x0: &[DVec2], v: &[f64], kick: f64, duration: f64) -> Vec<(f64, f64)> {
    sim.world.resource_mut::<Discretisation>().numerics.fixed_dt = None;
    let w = &mut sim.world;
    for (i, (mut p, mut u)) in w.query::<(&mut Position, &mut Velocity)>().iter_mut(w).enumerate() {
        (p.0, u.0) = (x0[i], kick * DVec2::new(v[2 * i], v[2 * i + 1]));
    }
    let start = sim.clock().time;
    let mut samples = vec![(0.0, 0.0)];
    while sim.clock().time - start < duration {
        sim.step();
        assert!(sim.diagnostics().failure.is_none(), "{:?}", sim.diagnostics().failure);
        let q: f64 = positions(sim)
            .iter()
            .zip(x0)
            .enumerate()
            .map(|(i, (x, o))| (*x - *o).dot(DVec2::new(v[2 * i], v[2 * i + 1])))
            .sum();
        samples.push((sim.clock().time - start, q));
    }
    samples
}

/// The mean spacing of the downward zero crossings of q(t) (linear interpolation).
fn period_of(samples: &[(f64, f64)]) -> f64 {
    let crossings: Vec<f64> = samples
        .windows(2)
        .filter(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    assert!(crossings.len() >= 2, "{} crossings", crossings.len());
    (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64
}

/// (the period of the eigenmode against Rayleigh's at R_eq, its overlap with the affine
/// mode x(1 + e), y(1 - e), the period a release along it measures against the eigenvalue's).
fn mode_two(rings: usize, sound_speed: f64, relax: usize) -> (f64, f64, f64) {
    let (mut sim, equivalent_radius) = relaxed_drop(rings, sound_speed, relax);
    let x0 = positions(&mut sim);
    let h = stiffness_over_mass(&mut sim, &x0);
    let centre = x0.iter().sum::<DVec2>() / x0.len() as f64;
    let affine = normalised(x0.iter().flat_map(|x| [x.x - centre.x, centre.y - x.y]).collect());
    let rho =
        x0.len() as f64 * sim.discretisation().mass / (std::f64::consts::PI * equivalent_radius.powi(2));
    // Rayleigh (1879), mode n = 2 in 2D: omega^2 = n (n^2 - 1) sigma / (rho R^3).
    let rayleigh = 6.0 * SIGMA / (rho * equivalent_radius.powi(3));
    let (omega2, v) = eigenpair(&h, &affine, rayleigh);
    let period = 2.0 * std::f64::consts::PI / omega2.sqrt();
    // A kick both ways: the difference cancels what the state does unkicked (it is not exactly
    // at rest) and the even orders of the amplitude. A rim displacement of about 1e-3 spacing.
    let kick = 1e-3 * sim.discretisation().spacing * omega2.sqrt() * (0.5 * x0.len() as f64).sqrt();
    let duration = 2.3 * period;
    let plus = kicked(&mut sim, &x0, &v, kick, duration);
    let (mut other, _) = relaxed_drop(rings, sound_speed, relax);
    assert_eq!(positions(&mut other), x0, "the relaxation is deterministic");
    let minus = kicked(&mut other, &x0, &v, -kick, duration);
    let difference: Vec<(f64, f64)> = plus.iter().zip(&minus).map(|(p, m)| (p.0, p.1 - m.1)).collect();
    let rayleigh_period = 2.0 * std::f64::consts::PI / rayleigh.sqrt();
    (period / rayleigh_period - 1.0, dot(&v, &affine).powi(2), period_of(&difference) / period - 1.0)
}

/// N = 331, relaxed for 16000 steps (measured: T +1.04% against Rayleigh's at R_eq, overlap
/// 0.995, the release's period the eigenvalue's less 2.4e-4; -0.88% before p_b moved to the
/// liquid's area). About 5 s.
#[test]
fn mode_two_is_an_eigenmode_of_the_discrete_forces_whose_period_the_step_keeps() {
    let (error, overlap, release) = mode_two(11, 5.0, 16000);
    eprintln!(
        "N = 331: T {:+.3}% against Rayleigh's at R_eq, overlap {overlap:.4}, release {release:+.2e}",
        100.0 * error
    );
    // Rayleigh's mode is affine; the surface layer's own motion takes the rest.
    assert!(overlap > 0.95, "overlap with the affine mode {overlap}");
    // Verlet's period error (omega dt)^2/24 is 2e-7, the crossings' interpolation below 1e-5;
    // the relaxed state is not an exact equilibrium, and its own drift under the kick moved the
    // release's period by up to 5.4e-4 (measured after relaxations of 8000 and 16000 steps).
    assert!(
        release.abs() < 1e-3,
        "a release along the eigenmode measures T {release:+e} against its eigenvalue"
    );
}

/// N = 1261 at sound speeds 5, 10 and 20 m/s, relaxed for 16000 steps (measured at 5 and
/// 10 m/s: T +0.247% and +0.209%, overlap 0.956 and 0.974, release -9.9e-4 and -1.4e-3; with
/// p_b on the polygon's area alone T was -0.736%, -0.769%, -0.755%; the release's bound is
/// doubled for the larger drop's longer drift). It fails at 20 m/s: T +0.188%, overlap 0.889,
/// release -4.3e-3. Those two depend on the state the relaxation ends in, not steadily on its
/// length: relaxed 64000 and 128000 steps, 20 m/s gave 0.946 and 0.943, -1.7e-3 and -1.8e-3;
/// 10 m/s relaxed 32000 steps gave 0.862 and -4.8e-3; T stayed within +0.18% to +0.25%. About 100 s:
/// `cargo test --release -p droplet-systems --test it linear_modes:: -- --ignored --nocapture`.
#[test]
#[ignore]
fn mode_two_at_n_1261_and_three_sound_speeds() {
    for c in [5.0, 10.0, 20.0] {
        let (error, overlap, release) = mode_two(21, c, 16000);
        eprintln!(
            "N = 1261, c_s = {c} m/s: T {:+.3}% against Rayleigh's at R_eq, overlap {overlap:.4}, release {release:+.2e}",
            100.0 * error
        );
        assert!(overlap > 0.95 && release.abs() < 2e-3);
    }
}
