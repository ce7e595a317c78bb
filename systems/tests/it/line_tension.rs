//! The tangent form of the CSF force (`delta: tangents`): a line tension on the boundary of the
//! particles' alpha shape, which also carries the background pressure p_b. Its boundary on a
//! ring-packed drop is the outer ring; a circle's polygon balances its own forces; its force is
//! minus the gradient of (sigma - p_b Δs/2) L - p_b A, with no net force or torque; a particle
//! joins it with a jump in length below the sagitta bound; and an inviscid drop keeps kinetic +
//! internal + surface energy.

use crate::common;

use droplet_systems::Simulation;
use droplet_systems::pairs::neighbours::Neighbours;
use droplet_systems::params::{Discretisation, Fluid, Integrator, Layout, Numerics, Scales};
use droplet_systems::particles::components::{Acceleration, Density, Position, PositionDivergence, Velocity};
use droplet_systems::particles::drops::Drops;
use droplet_systems::particles::packing::{ring_area_per_particle, ring_packing, stretch};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::surface_tension::csf::{CsfDelta, CsfParams};
use droplet_systems::surface_tension::surface_polygon::{Boundary, boundary};
use glam::DVec2;

const RINGS: usize = 11;
const SPACING: f64 = 1e-4;
const SIGMA: f64 = 0.0728;

/// The drop released from `theta` with a share `in_particles` of its Laplace pressure in the
/// particles' pressure and the rest on the polygon.
fn drop(theta: f64, dt: f64, in_particles: f64) -> Simulation {
    let radius = SPACING * (RINGS - 1) as f64;
    let mut x = ring_packing(radius, RINGS);
    stretch(&mut x, theta);
    let fluid = Fluid { density: 1000.0, viscosity: 0.0, surface_tension: SIGMA, sound_speed: 5.0 };
    // No shifting: it moves particles outside the equations of motion, so it is no energy's.
    let numerics = Numerics {
        fixed_dt: Some(dt),
        shifting: Some(0.0),
        laplace_pressure_in_particles: Some(in_particles),
        ..Default::default()
    };
    let area_per_particle = ring_area_per_particle(radius, SPACING, x.len());
    // The Laplace start: p = sigma / R_eq, so the pressure term p - p_b is its particles' share.
    let equivalent_radius = (x.len() as f64 * area_per_particle / std::f64::consts::PI).sqrt();
    let initial_pressure = SIGMA / equivalent_radius;
    let layout = Layout {
        spacing: SPACING,
        area_per_particle,
        initial_pressure,
        scales: Scales::drop(radius, equivalent_radius),
    };
    let model = SurfaceTension::Csf(CsfParams { delta: CsfDelta::Tangents });
    Simulation::new(&x, Discretisation::new(fluid, numerics, layout), &model)
}

/// p_b of the one drop.
fn background(sim: &Simulation) -> f64 {
    let drops = sim.world.resource::<Drops>();
    assert_eq!(drops.particles.len(), 1);
    drops.background[0]
}

/// The boundary of the particles at the step the density holds (for Verlet, Position is
/// x_(n+1) = x_n + dt v_(n+1/2)), and their positions.
fn boundary_now(sim: &mut Simulation, dt: f64) -> (Boundary, Vec<Position>, Vec<PositionDivergence>) {
    let h = sim.discretisation().kernel.h();
    let w = &mut sim.world;
    let (x, div_r): (Vec<Position>, Vec<PositionDivergence>) = w
        .query::<(&Position, &Velocity, &PositionDivergence)>()
        .iter(w)
        .map(|(x, v, d)| (Position(x.0 - dt * v.0), *d))
        .unzip();
    (boundary(&x, &div_r, w.resource::<Neighbours>(), h), x, div_r)
}

/// A step so short that nothing moves: the accelerations are those of the start (released
/// from `theta`), where the polygon carries all of the Laplace pressure, so p - p_b is zero
/// and they are the boundary's.
fn at_rest(theta: f64) -> (Simulation, Vec<DVec2>) {
    let mut sim = drop(theta, 1e-15, 0.0);
    sim.step();
    let w = &mut sim.world;
    let acc = w.query::<&Acceleration>().iter(w).map(|a| a.0).collect();
    (sim, acc)
}

#[test]
fn the_boundary_of_a_ring_drop_is_its_outer_ring() {
    let (mut sim, _) = at_rest(std::f64::consts::FRAC_PI_2);
    let (b, x, _) = boundary_now(&mut sim, 0.0);
    let radius = SPACING * (RINGS - 1) as f64;
    let outer: Vec<DVec2> = x.iter().map(|p| p.0).filter(|p| p.length() > radius - 0.5 * SPACING).collect();
    let n = outer.len() as f64;
    assert_eq!(b.vertices, outer.len());
    let perimeter = 2.0 * n * radius * (std::f64::consts::PI / n).sin();
    // The ring's regular polygon, to round-off (nothing has moved).
    assert!((b.length / perimeter - 1.0).abs() < 1e-9, "length {} against {perimeter}", b.length);
}

/// The circle at rest: p_b on the liquid's area, the polygon's and the half row outside it,
/// acts at R_eq = R + Δs/2, where the line tension sigma - p_b Δs/2 of the vertices at R
/// balances it but for the regular polygon's 1 - cos(pi/n); the polygon is the ring's.
#[test]
fn the_polygon_of_a_circle_at_rest_balances_its_line_tension() {
    let (mut sim, acc) = at_rest(std::f64::consts::FRAC_PI_2);
    let (disc, pb) = (sim.discretisation().clone(), background(&sim));
    let radius = SPACING * (RINGS - 1) as f64;
    // p_b = sigma / R_eq, R_eq = R + Δs/2 for the ring packing (docs/theory.md section 2).
    assert!((pb * (radius + 0.5 * SPACING) / SIGMA - 1.0).abs() < 1e-12);
    // Each vertex is pulled by 2 (sigma - p_b Δs/2) sin(pi/n) and pushed by p_b R sin(2 pi/n),
    // n = 6 (rings - 1) of them; nothing else moves (p - p_b is zero).
    let n = 6.0 * (RINGS - 1) as f64;
    let (sin, cos) = (std::f64::consts::PI / n).sin_cos();
    let residual = 2.0 * sin * (SIGMA - 0.5 * pb * SPACING - pb * radius * cos);
    let largest = acc.iter().map(|a| disc.mass * a.length()).fold(0.0, f64::max);
    assert!((largest / residual.abs() - 1.0).abs() < 1e-6, "a force of {largest:e} N/m against {residual:e}");
    // Without the half row the pull would exceed the push by about Δs/(2 R_eq) of it (1/21),
    // against 1 - cos(pi/n) (1.4e-3), about 3% of it.
    let without = 2.0 * sin * (SIGMA - pb * radius * cos);
    assert!(residual.abs() < 0.05 * without, "{residual:e} against {without:e} without the half row");
    let (_, x, div_r) = boundary_now(&mut sim, 0.0);
    let neighbours = sim.world.resource::<Neighbours>();
    let b = boundary(&x, &div_r, neighbours, disc.kernel.h());
    let polygon = 0.5 * n * radius * radius * (2.0 * std::f64::consts::PI / n).sin();
    assert!((b.area / polygon - 1.0).abs() < 1e-9, "area {} against {polygon}", b.area);
}

/// The drop released from the paper's stretch, at rest, where the forces do not balance.
#[test]
fn the_force_is_minus_the_gradient_of_the_boundary_energy_with_no_net_force_or_torque() {
    let (mut sim, acc) = at_rest(0.55 * std::f64::consts::PI);
    let (disc, pb) = (sim.discretisation().clone(), background(&sim));
    let (m, h) = (disc.mass, disc.kernel.h());
    let (_, x, div_r) = boundary_now(&mut sim, 0.0);
    let neighbours = sim.world.resource::<Neighbours>();
    // A vertex, moved both ways along x and y by a millionth of the spacing.
    let i = x.iter().enumerate().max_by(|a, b| a.1.0.x.total_cmp(&b.1.0.x)).unwrap().0;
    let eps = 1e-6 * SPACING;
    let energy_at = |d: DVec2| {
        let mut moved = x.clone();
        moved[i].0 += d;
        boundary(&moved, &div_r, neighbours, h).energy(&disc, pb)
    };
    let gradient = DVec2::new(
        (energy_at(DVec2::X * eps) - energy_at(-DVec2::X * eps)) / (2.0 * eps),
        (energy_at(DVec2::Y * eps) - energy_at(-DVec2::Y * eps)) / (2.0 * eps),
    );
    let force = m * acc[i];
    // A central difference's error is O(eps^2 / spacing^2) of the force: round-off dominates.
    assert!((force + gradient).length() < 1e-6 * force.length(), "{force} against {}", -gradient);
    // Equal and opposite line tension pairs, and a uniform pressure on a closed polygon: no net
    // force or torque, to round-off of sigma per particle.
    let net: DVec2 = acc.iter().map(|a| m * *a).sum();
    let torque: f64 = x.iter().zip(&acc).map(|(x, a)| x.0.perp_dot(m * *a)).sum();
    assert!(net.length() < 1e-12 * SIGMA, "net force {net}");
    assert!(torque.abs() < 1e-12 * SIGMA * SPACING, "net torque {torque}");
}

/// A second-ring particle pushed out through the outer ring: the boundary's length does not
/// depend on it until it joins, and then grows by at most 2 s^2 / l, the sagitta s of the
/// alpha disc on the edge of length l it splits (module note of `surface_polygon`).
#[test]
fn a_particle_joins_the_boundary_with_a_jump_of_at_most_the_sagitta_bound() {
    let (mut sim, _) = at_rest(std::f64::consts::FRAC_PI_2);
    let h = sim.discretisation().kernel.h();
    let (start, mut x, div_r) = boundary_now(&mut sim, 0.0);
    // Every particle a candidate vertex: the div r of the start does not hold for moved ones.
    let div_r = vec![PositionDivergence(0.0); div_r.len()];
    let neighbours = sim.world.resource::<Neighbours>();
    let radius = SPACING * (RINGS - 1) as f64;
    let k = x.iter().position(|p| (p.0.length() - (radius - SPACING)).abs() < 0.25 * SPACING).unwrap();
    let outward = x[k].0.normalize();
    let outer: Vec<DVec2> = x.iter().map(|p| p.0).filter(|p| p.length() > radius - 0.5 * SPACING).collect();
    let l = 2.0 * radius * (std::f64::consts::PI / outer.len() as f64).sin();
    let alpha = droplet_systems::surface_tension::surface_polygon::ALPHA_OVER_H * h;
    let sagitta = alpha - (alpha * alpha - 0.25 * l * l).sqrt();
    let step = 1e-3 * SPACING;
    let mut before = start;
    for n in 1..=1500 {
        x[k].0 += step * outward;
        let now = boundary(&x, &div_r, neighbours, h);
        if now.vertices != before.vertices {
            let jump = now.length - before.length;
            eprintln!(
                "joined after {:.4} spacings: jump {:.3e} spacings, bound {:.3e}",
                n as f64 * 1e-3,
                jump / SPACING,
                2.0 * sagitta * sagitta / l / SPACING
            );
            assert_eq!(before.length, start.length, "the length moved before the particle joined");
            assert!(jump > 0.0 && jump <= 2.0 * sagitta * sagitta / l + 2.0 * step, "jump {jump:e} m");
            return;
        }
        before = now;
    }
    panic!("the particle never joined the boundary");
}

/// Measured (N = 331, released from the paper's stretch, 3800 steps of 5 µs, about two
/// periods; the default share of the Laplace pressure in the particles): |E - E_0| at most
/// 2.6e-11 J/m against 2.1e-6 J/m of kinetic + internal energy.
#[test]
fn an_inviscid_drop_keeps_kinetic_internal_and_surface_energy() {
    let dt = 5e-6;
    let mut sim =
        drop(0.55 * std::f64::consts::PI, dt, droplet_systems::params::LAPLACE_PRESSURE_IN_PARTICLES);
    // (kinetic + internal, surface energy): the pressure term's energy is that of Eq. 3's
    // less the polygon's p_b in every particle, e(rho) + p_b / rho, and the boundary's
    // sigma L - p_b (A + L Δs/2).
    let energy = |sim: &mut Simulation| {
        let b = boundary_now(sim, dt).0;
        let (disc, pb) = (sim.discretisation().clone(), background(sim));
        let w = &mut sim.world;
        let volume: f64 = w.query::<&Density>().iter(w).map(|rho| disc.mass / rho.0).sum();
        let internal = common::kinetic_and_internal(sim, Integrator::Verlet, dt);
        (internal + pb * volume, b.energy(&disc, pb))
    };
    sim.step();
    let (k0, s0) = energy(&mut sim);
    let (mut error, mut motion) = (0.0f64, 0.0f64);
    for _ in 1..3800 {
        sim.step();
        assert!(sim.diagnostics().failure.is_none(), "{:?}", sim.diagnostics().failure);
        let (k, s) = energy(&mut sim);
        error = error.max((k + s - k0 - s0).abs());
        motion = motion.max(k - k0);
    }
    eprintln!("largest |E - E0| {error:e} J/m, kinetic + internal up to {motion:e} J/m");
    // Verlet's bounded O(dt^2) error: 1e-3 of the oscillation's energy is 4 times the measured.
    assert!(error < 1e-3 * motion, "energy error {error:e} J/m against an oscillation of {motion:e}");
}

/// Two drops of different sizes, apart: each is its own drop, found at the start and again
/// in the run, and carries p_b = (1 - beta) sigma / R_eq of its own particles' area, not of
/// the whole liquid's, and each of its particles reads that p_b.
#[test]
fn each_drop_carries_the_background_pressure_of_its_own_size() {
    let (big, small) = (SPACING * (RINGS - 1) as f64, SPACING * 5.0);
    let mut x = ring_packing(big, RINGS);
    let n_big = x.len();
    x.extend(ring_packing(small, 6).into_iter().map(|p| p + DVec2::new(big + small + 4.0 * SPACING, 0.0)));
    let fluid = Fluid { density: 1000.0, viscosity: 1e-3, surface_tension: SIGMA, sound_speed: 5.0 };
    let beta = 0.2;
    let numerics = Numerics { laplace_pressure_in_particles: Some(beta), ..Default::default() };
    let area_per_particle = ring_area_per_particle(big, SPACING, n_big);
    let layout = Layout {
        spacing: SPACING,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(big, big + 0.5 * SPACING),
    };
    let model = SurfaceTension::Csf(CsfParams { delta: CsfDelta::Tangents });
    let mut sim = Simulation::new(&x, Discretisation::new(fluid, numerics, layout), &model);
    let expected =
        |n: usize| (1.0 - beta) * SIGMA / (n as f64 * area_per_particle / std::f64::consts::PI).sqrt();
    let check = |sim: &Simulation| {
        let drops = sim.world.resource::<Drops>();
        let mut found: Vec<(u32, f64)> =
            drops.particles.iter().zip(&drops.background).map(|(&n, &p)| (n, p)).collect();
        found.sort_by_key(|&(n, _)| std::cmp::Reverse(n));
        let n_small = (x.len() - n_big) as u32;
        assert_eq!(found.iter().map(|f| f.0).collect::<Vec<_>>(), [n_big as u32, n_small]);
        // Same float operations in the engine and here: equal to rounding.
        for (n, p) in found {
            assert!((p / expected(n as usize) - 1.0).abs() < 1e-12, "{n} particles: p_b {p}");
        }
        for (i, &label) in drops.label.iter().enumerate() {
            assert_eq!(drops.background_of(i), drops.background[label as usize]);
        }
    };
    check(&sim);
    // The smaller drop's p_b is the larger's times sqrt(N_big / N_small): about 2.
    let ratio = expected(x.len() - n_big) / expected(n_big);
    assert!((ratio - (n_big as f64 / (x.len() - n_big) as f64).sqrt()).abs() < 1e-12);
    for _ in 0..=droplet_systems::particles::drops::DROP_STEPS {
        sim.step();
    }
    check(&sim);
}

/// Each drop keeps its own share of its Laplace pressure in its particles, read from its own
/// surface (T27): the round drop the floor 0.2, the stretched one 1 - kappa_min R_eq of its
/// flattest side, both none once viscosity holds the lattice (Oh >= 0.1).
#[test]
fn each_drop_keeps_the_share_its_own_surface_needs() {
    let found = per_drop_rules(1e-3, 0.75 * std::f64::consts::PI);
    let ([round, stretched], flattest) = (found.background, found.flattest);
    let floor = droplet_systems::params::LAPLACE_PRESSURE_IN_PARTICLES;
    // kappa R_eq = R_eq / R = 1.05 on the ring, above 1 - floor: the floor, to rounding.
    assert!((round - (1.0 - floor)).abs() < 1e-12, "round drop: p_b / (sigma / R_eq) = {round}");
    let share = 1.0 - stretched;
    eprintln!("stretched: share {share:.4} in the particles, 1 - kappa_min R_eq = {:.4}", 1.0 - flattest);
    // The lowest twentieth of the surface particles lies within a few spacings of the flat
    // side's middle, where the ellipse's curvature is within 0.03 / R_eq of its least.
    assert!((share - (1.0 - flattest)).abs() < 0.03, "share {share} against {}", 1.0 - flattest);
    // From Oh = 0.1 at each drop's R_eq up, all of it on the polygon; just below, the floor.
    let radius = SPACING * (RINGS - 1) as f64;
    let n = ring_packing(radius, RINGS).len();
    let req = (n as f64 * ring_area_per_particle(radius, SPACING, n) / std::f64::consts::PI).sqrt();
    let threshold = droplet_systems::params::VISCOUS_OHNESORGE * (1000.0 * SIGMA * req).sqrt();
    let theta = 0.75 * std::f64::consts::PI;
    let [round, stretched] = per_drop_rules(threshold * (1.0 + 1e-9), theta).background;
    for ratio in [round, stretched] {
        assert!((ratio - 1.0).abs() < 1e-12, "Oh >= 0.1: p_b / (sigma / R_eq) = {ratio}");
    }
    let [round, _] = per_drop_rules(threshold * (1.0 - 1e-9), theta).background;
    assert!((round - (1.0 - floor)).abs() < 1e-12, "just below Oh = 0.1: {round}");
}

/// Each drop's rules as the engine chose them: p_b over its sigma / R_eq and its delta, the
/// round drop's first, and the stretched one's kappa_min R_eq of its Eq. 33 ellipse.
struct DropsFound {
    background: [f64; 2],
    diffusion: [f64; 2],
    flattest: f64,
}

/// A round drop and one released from `theta`, apart, with the share and the delta left to
/// the engine, of a fluid of viscosity `viscosity`.
fn per_drop_rules(viscosity: f64, theta: f64) -> DropsFound {
    let radius = SPACING * (RINGS - 1) as f64;
    let round = ring_packing(radius, RINGS);
    let n = round.len();
    let mut stretched = round.clone();
    stretch(&mut stretched, theta);
    let mut x = round;
    x.extend(stretched.into_iter().map(|p| p + DVec2::new(3.0 * radius, 0.0)));
    let fluid = Fluid { density: 1000.0, viscosity, surface_tension: SIGMA, sound_speed: 5.0 };
    let area_per_particle = ring_area_per_particle(radius, SPACING, n);
    let equivalent_radius = (n as f64 * area_per_particle / std::f64::consts::PI).sqrt();
    let layout = Layout {
        spacing: SPACING,
        area_per_particle,
        initial_pressure: 0.0,
        scales: Scales::drop(radius, equivalent_radius),
    };
    let model = SurfaceTension::Csf(CsfParams { delta: CsfDelta::Tangents });
    let mut sim = Simulation::new(&x, Discretisation::new(fluid, Numerics::default(), layout), &model);
    // The round drop holds the leftmost particle; the storage (and label) order is spatial.
    let w = &mut sim.world;
    let leftmost =
        w.query::<&Position>().iter(w).enumerate().min_by(|a, b| a.1.0.x.total_cmp(&b.1.0.x)).unwrap().0;
    let drops = sim.world.resource::<Drops>();
    assert_eq!(drops.particles, [n as u32, n as u32], "two drops");
    let round = drops.label[leftmost] as usize;
    let p_b = SIGMA / equivalent_radius;
    let (s, c) = ((theta / 2.0).sin(), (theta / 2.0).cos());
    let scale = (2.0 / theta.sin()).sqrt();
    let (a, b) = (radius * scale * s, radius * scale * c);
    for (i, &label) in drops.label.iter().enumerate() {
        assert_eq!(drops.particle_diffusions()[i], drops.diffusion[label as usize]);
    }
    DropsFound {
        background: [drops.background[round] / p_b, drops.background[1 - round] / p_b],
        diffusion: [drops.diffusion[round], drops.diffusion[1 - round]],
        flattest: b / (a * a) * equivalent_radius,
    }
}

/// The release angle theta of the Eq. 33 ellipse of amplitude eps = (a - b) / (a + b), whose
/// axes ratio is a / b = tan(theta / 2).
fn release_of_amplitude(eps: f64) -> f64 {
    2.0 * ((1.0 + eps) / (1.0 - eps)).atan()
}

/// Each drop strained past the ellipse of amplitude 0.2 gets the density diffusion, read from
/// its own surface (T28), and the others none: releases of amplitude 0.25 and 0.15 (kappa_min
/// R_eq 0.488 and 0.667 at the packing's R_eq, either side of 0.544; the lowest twentieth reads
/// a few hundredths above), and theta = 0.75 pi, each beside a round drop.
#[test]
fn each_strained_drop_gets_its_density_diffusion() {
    let strained = droplet_systems::params::STRAINED_DENSITY_DIFFUSION;
    for (theta, expected) in [
        (release_of_amplitude(0.25), strained),
        (release_of_amplitude(0.15), 0.0),
        (0.75 * std::f64::consts::PI, strained),
    ] {
        let found = per_drop_rules(1e-3, theta);
        assert_eq!(found.diffusion, [0.0, expected], "theta {theta}, kappa_min R_eq {}", found.flattest);
    }
}

/// A drop that diffused keeps its diffusion when its surface reads round again (T28: a lattice
/// once strained stays rearranged; a swinging drop is round twice a period), and so does a
/// drop it merges into; a drop that never diffused gets none at the same curvature.
#[test]
fn a_drop_that_diffused_keeps_its_diffusion() {
    use droplet_systems::particles::components::{Curvature, SurfaceFlag};
    use droplet_systems::particles::drops::{DropRules, PerDrop};
    let fluid = Fluid { density: 1000.0, viscosity: 1e-3, surface_tension: SIGMA, sound_speed: 5.0 };
    let layout = Layout {
        spacing: SPACING,
        area_per_particle: SPACING * SPACING,
        initial_pressure: 0.0,
        scales: Scales::drop(1e-3, 1e-3),
    };
    let disc = Discretisation::new(fluid, Numerics::default(), layout);
    let rules = DropRules { share: PerDrop::Own, diffusion: PerDrop::Own };
    // Two rows of ten particles, 3 spacings apart: two drops, every particle on the surface.
    let row = |i: usize| DVec2::new((i % 10) as f64 * SPACING, (i / 10) as f64 * 3.0 * SPACING);
    let n = 20;
    let all: Vec<u32> = (0..n as u32).collect();
    let surface = vec![SurfaceFlag(true); n];
    // kappa R_eq of every surface particle, R_eq = sqrt(10 Δs^2 / pi) of each drop.
    let req = (10.0 * SPACING * SPACING / std::f64::consts::PI).sqrt();
    let curvature = |kappa_req: [f64; 2]| -> Vec<Curvature> {
        (0..n).map(|i| Curvature(kappa_req[i / 10] / req)).collect()
    };
    let strained = droplet_systems::params::STRAINED_DENSITY_DIFFUSION;
    let mut drops = Drops::default();
    drops.find(n, row, |_| all.as_slice(), 1.5 * SPACING);
    drops.set_rules(&disc, rules, &surface, &curvature([0.3, 1.0]));
    assert_eq!(drops.diffusion, [strained, 0.0], "the flat drop diffuses");
    drops.set_rules(&disc, rules, &surface, &curvature([1.0, 1.0]));
    assert_eq!(drops.diffusion, [strained, 0.0], "round again, it keeps it; the other never had it");
    // The rows merge (1 spacing apart): the joint drop holds particles that diffused.
    let merged = |i: usize| DVec2::new((i % 10) as f64 * SPACING, (i / 10) as f64 * SPACING);
    drops.find(n, merged, |_| all.as_slice(), 1.5 * SPACING);
    drops.set_rules(&disc, rules, &surface, &curvature([1.0, 1.0]));
    assert_eq!(drops.diffusion, [strained]);
    let mut fresh = Drops::default();
    fresh.find(n, merged, |_| all.as_slice(), 1.5 * SPACING);
    fresh.set_rules(&disc, rules, &surface, &curvature([1.0, 1.0]));
    assert_eq!(fresh.diffusion, [0.0]);
}
