//! Throughput of salva2d on the 2D water drop of docs/peers: a disc of radius R at spacing
//! Δs, water, no gravity, no walls, released at rest. Only the stepping loop is timed; the
//! first `--warmup` steps (buffer allocation, the first contact lists) are left out.
//!
//! Threads: salva's "parallel" feature uses rayon's global pool, so RAYON_NUM_THREADS sets
//! them. Prints one `RESULT,...` line that run.sh turns into a CSV row.

use salva2d::math::{Real, Vector};
use salva2d::object::interaction_groups::InteractionGroups;
use salva2d::object::Fluid;
use salva2d::solver::{Akinci2013SurfaceTension, ArtificialViscosity, DFSPHSolver, WCSPHSurfaceTension};
use salva2d::LiquidWorld;
use std::time::Instant;

struct Args {
    radius: f64,
    spacing: f64,
    lattice: bool,
    density: f64,
    viscosity: f64,
    sound_speed: f64,
    dt: f64,
    surface_tension: Option<f64>,
    akinci: bool,
    max_density_error: Option<f64>,
    steps: usize,
    warmup: usize,
    save_positions: Option<String>,
}

fn parse() -> Args {
    let mut a = Args {
        radius: 4.0e-3,
        spacing: 1.0e-4,
        lattice: true,
        density: 1000.0,
        viscosity: 1.0e-3,
        sound_speed: 10.0,
        dt: 2.5e-6,
        // The surface tension model's own coefficient, not sigma; by default chosen in main().
        surface_tension: None,
        akinci: false,
        max_density_error: None,
        steps: 1000,
        warmup: 10,
        save_positions: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        if flag == "--help" || flag == "-h" {
            println!(
                "salva2d-drop [--radius m] [--spacing m] [--packing rings|lattice] [--density kg/m3]\n\
                 \x20            [--viscosity Pa.s] [--sound-speed m/s] [--dt s] [--surface-tension k]\n\
                 \x20            [--surface-tension-model becker|akinci] [--max-density-error fraction]\n\
                 \x20            [--steps n] [--warmup n] [--save-positions file]"
            );
            std::process::exit(0);
        }
        let value = it.next().unwrap_or_else(|| panic!("{flag} needs a value"));
        let num = || value.parse::<f64>().unwrap_or_else(|_| panic!("bad value for {flag}: {value}"));
        match flag.as_str() {
            "--radius" => a.radius = num(),
            "--spacing" => a.spacing = num(),
            "--packing" => a.lattice = value == "lattice",
            "--surface-tension-model" => a.akinci = value == "akinci",
            "--density" => a.density = num(),
            "--viscosity" => a.viscosity = num(),
            "--sound-speed" => a.sound_speed = num(),
            "--dt" => a.dt = num(),
            "--surface-tension" => a.surface_tension = Some(num()),
            "--max-density-error" => a.max_density_error = Some(num()),
            "--steps" => a.steps = num() as usize,
            "--warmup" => a.warmup = num() as usize,
            "--save-positions" => a.save_positions = Some(value.clone()),
            _ => panic!("unknown flag {flag}"),
        }
    }
    a
}

/// A square lattice of spacing Δs cut to the disc, its points at cell centres so that no lone
/// point sticks out on the axes; or the droplet engine's concentric rings (ring k at k Δs
/// holds 6k particles). As in splishsplash_drop.py.
fn disc(a: &Args) -> Vec<Vector<Real>> {
    let mut pts = Vec::new();
    if a.lattice {
        let m = (a.radius / a.spacing).ceil() as i64;
        for i in -m..m {
            for j in -m..m {
                let (x, y) = ((i as f64 + 0.5) * a.spacing, (j as f64 + 0.5) * a.spacing);
                if x * x + y * y <= a.radius * a.radius * (1.0 + 1e-9) {
                    pts.push(Vector::new(x as Real, y as Real));
                }
            }
        }
    } else {
        pts.push(Vector::zeros());
        let rings = (a.radius / a.spacing).round() as usize;
        for k in 1..=rings {
            let n = 6 * k;
            for j in 0..n {
                let t = 2.0 * std::f64::consts::PI * j as f64 / n as f64;
                let r = k as f64 * a.spacing;
                pts.push(Vector::new((r * t.cos()) as Real, (r * t.sin()) as Real));
            }
        }
    }
    pts
}

/// The area, hence the mass rho0 * area, given to each particle: its share of the disc, Δs^2
/// on the lattice or pi R_eq^2 / N with R_eq = R + Δs/2 on the rings (the engine's), less
/// 0.3%. The drop then starts 0.2% under rest density, so that DFSPH, whose pressure is never
/// negative, gives it no initial push: that push rebounds as tension it cannot hold and opens
/// voids at the centre. The cohesion settles it instead. As in splishsplash_drop.py.
fn particle_area(a: &Args, n: usize) -> f64 {
    let share = if a.lattice {
        a.spacing * a.spacing
    } else {
        std::f64::consts::PI * (a.radius + 0.5 * a.spacing).powi(2) / n as f64
    };
    0.997 * share
}

fn main() {
    let a = parse();
    let start_positions = disc(&a);
    let area = particle_area(&a, start_positions.len());
    // The same particle radius, so the same kernel support 2 * 2 r, as the SPlisHSPlasH run.
    let particle_radius = (0.5 * area.sqrt()) as Real;
    let smoothing_factor = 2.0;
    let mut solver: DFSPHSolver = DFSPHSolver::new();
    if let Some(e) = a.max_density_error {
        solver.max_density_error = e as Real;
    }
    let max_density_error = solver.max_density_error;
    let mut world = LiquidWorld::new(solver, particle_radius, smoothing_factor, 1.0);
    let h = world.h() as f64;

    let start_rms = rms(&start_positions, [0.0; 2]);
    let mut fluid =
        Fluid::new(start_positions, particle_radius, a.density as Real, InteractionGroups::default());
    // salva's default volume 0.8 (2r)^2 would start the drop 20% under-dense, to be crushed by
    // the cohesion.
    fluid.volumes.iter_mut().for_each(|v| *v = area as Real);
    // Becker & Teschner 2007 (salva's "WCSPH surface tension"), the same pair cohesion and
    // kernel as SPlisHSPlasH's, with its coefficient: 0.09 gives the drop's inner half about
    // its Laplace pressure sigma/R_eq there. Akinci et al. 2013 optionally, with the cohesion
    // of SPlisHSPlasH's 5e-4: salva's 2D kernel is normalised by h^8 where that one uses h^9.
    // Boundary coefficients stay 0: there are no walls (and salva's Becker boundary loop
    // would index the boundaries with fluid contacts).
    let k = a.surface_tension.unwrap_or(if a.akinci { 5.0e-4 / h } else { 0.09 });
    if a.akinci {
        fluid.nonpressure_forces.push(Box::new(Akinci2013SurfaceTension::new(k as Real, 0.0)));
    } else {
        fluid.nonpressure_forces.push(Box::new(WCSPHSurfaceTension::new(k as Real, 0.0)));
    }
    // Monaghan's artificial viscosity: nu = alpha c h / 8 in 2D gives alpha for the water's nu.
    let mut visc =
        ArtificialViscosity::new((8.0 * a.viscosity / a.density / (a.sound_speed * h)) as Real, 0.0);
    visc.speed_of_sound = a.sound_speed as Real;
    fluid.nonpressure_forces.push(Box::new(visc));
    let n = fluid.num_particles();
    let handle = world.add_fluid(fluid);

    let gravity = Vector::zeros();
    let dt = a.dt as Real;
    for _ in 0..a.warmup {
        world.step(dt, &gravity);
    }
    let start = Instant::now();
    for _ in 0..a.steps {
        // salva's substep is the whole step (its CFL is switched off in 0.11), so one call
        // is one SPH step.
        world.step(dt, &gravity);
    }
    let wall = start.elapsed().as_secs_f64();

    let fluid = &world.fluids()[handle];
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    let mut finite = true;
    let mut centre = [0.0; 2];
    for p in &fluid.positions {
        for d in 0..2 {
            let x = p[d] as f64;
            finite &= x.is_finite();
            lo[d] = lo[d].min(x);
            hi[d] = hi[d].max(x);
            centre[d] += x / n as f64;
        }
    }
    // Stays a drop: its RMS radius barely moves and no particle has left it.
    let rms_ratio = rms(&fluid.positions, centre) / start_rms;
    let far = 1.2 * (a.radius + a.spacing);
    let outside = fluid
        .positions
        .iter()
        .filter(|p| ((p[0] as f64 - centre[0]).powi(2) + (p[1] as f64 - centre[1]).powi(2)).sqrt() > far)
        .count();
    let vmax = fluid.velocities.iter().map(|v| v.norm() as f64).fold(0.0, f64::max);
    if let Some(path) = &a.save_positions {
        let text: String = fluid.positions.iter().map(|p| format!("{:e} {:e} 0\n", p[0], p[1])).collect();
        std::fs::write(path, text).expect("cannot write --save-positions");
    }
    let rate = (n * a.steps) as f64 / wall;
    println!(
        "particles {n}, steps {} (+{} warm-up), dt {:e} s, simulated {:.6e} s, threads {}, particle radius {:.5} mm",
        a.steps,
        a.warmup,
        a.dt,
        a.dt * (a.steps + a.warmup) as f64,
        rayon::current_num_threads(),
        particle_radius * 1e3
    );
    println!(
        "bounding box x [{:.4}, {:.4}] mm, y [{:.4}, {:.4}] mm (start radius {} mm), max speed {:.4} m/s",
        lo[0] * 1e3,
        hi[0] * 1e3,
        lo[1] * 1e3,
        hi[1] * 1e3,
        a.radius * 1e3,
        vmax
    );
    println!(
        "{} coefficient {k:.4}, kernel support {:.5} mm, DFSPH max density error {max_density_error}",
        if a.akinci { "Akinci et al. 2013" } else { "Becker & Teschner 2007" },
        h * 1e3
    );
    println!("wall {wall:.3} s, {rate:.4e} particle-steps/s");
    println!("RMS radius {rms_ratio:.4} of the start's, {outside} particles beyond 1.2 (R + spacing)");
    let stable = finite && (rms_ratio - 1.0).abs() < 0.1 && outside == 0;
    println!("RESULT,{n},{},{wall:.6},{rate:.1},{}", a.steps, if stable { "stable" } else { "UNSTABLE" });
    std::process::exit(if stable { 0 } else { 1 });
}

fn rms(points: &[Vector<Real>], centre: [f64; 2]) -> f64 {
    let sum: f64 =
        points.iter().map(|p| (p[0] as f64 - centre[0]).powi(2) + (p[1] as f64 - centre[1]).powi(2)).sum();
    (sum / points.len() as f64).sqrt()
}
