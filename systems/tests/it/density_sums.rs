//! The summed density and shifting's sums in lanes against the scalar kernel's pairwise sums,
//! on lattices and on the ring packing under shear.

use droplet_systems::integrate::density::*;
use droplet_systems::kernel::Wendland2D;
use droplet_systems::pairs::neighbours::Neighbours;
use droplet_systems::params::Discretisation;
use droplet_systems::particles::components::Position;
use glam::DVec2;

/// An inviscid liquid on a lattice of spacing `dx` (h = Δs, a particle per dx^2).
fn lattice_discretisation(dx: f64) -> Discretisation {
    let fluid = droplet_systems::params::Fluid {
        density: 1000.0,
        viscosity: 0.0,
        surface_tension: 0.0,
        sound_speed: 5.0,
    };
    let layout = droplet_systems::params::Layout {
        spacing: dx,
        area_per_particle: dx * dx,
        initial_pressure: 0.0,
        scales: droplet_systems::params::Scales::drop(6.0 * dx, 6.5 * dx),
    };
    Discretisation::new(fluid, Default::default(), layout)
}

/// On a square lattice of spacing Δs with h = Δs the lanes give m times the lattice sum of
/// Eq. 13 term by term (1.0051423407773563 / Δs^2, summed in Python): the kernel's unit
/// integral plus the lattice's quadrature error, which the offset c_i takes out.
#[test]
fn the_kernel_sum_of_a_full_support_is_the_mass_per_area() {
    let dx = 1e-4;
    let x: Vec<Position> = (-6..=6)
        .flat_map(|a| (-6..=6).map(move |b| Position(DVec2::new(a as f64 * dx, b as f64 * dx))))
        .collect();
    let mut neighbours = Neighbours::default();
    neighbours.rebuild(&x, &Wendland2D::new(dx));
    let disc = lattice_discretisation(dx);
    let centre = x.iter().position(|p| p.0 == DVec2::ZERO).unwrap();
    let rho = kernel_sum(&x, &neighbours, centre, &disc);
    // Round-off of ~30 terms.
    assert!((rho / 1000.0 - 1.0051423407773563).abs() < 1e-12, "rho {rho}");
}

/// Shifting's sums from the lanes are the pairwise sums of the scalar kernel, and the
/// density summed beside them is the density summed alone, to the bit.
#[test]
fn the_shift_sums_are_the_pairwise_sums_of_the_kernel() {
    let dx = 1e-4;
    // A lattice with a pseudo-random jitter of up to 0.2 Δs, so no sum cancels by symmetry.
    let x: Vec<Position> = (0..169)
        .map(|k| {
            let (a, b) = ((k % 13) as f64 - 6.0, (k / 13) as f64 - 6.0);
            let jitter = |m: usize| 0.2 * ((k * m % 97) as f64 / 48.5 - 1.0);
            Position(DVec2::new((a + jitter(31)) * dx, (b + jitter(57)) * dx))
        })
        .collect();
    let kernel = Wendland2D::new(dx);
    let mut neighbours = Neighbours::default();
    neighbours.rebuild(&x, &kernel);
    let disc = lattice_discretisation(dx);
    let w_dx = kernel.w(dx);
    for i in [0, 84, 100] {
        let (rho, sums) = position_sums::<true>(&x, &neighbours, i, &disc);
        assert_eq!(rho, kernel_sum(&x, &neighbours, i, &disc));
        let (mut grad_w, mut tensile) = (DVec2::ZERO, DVec2::ZERO);
        for (_, x_j) in x.iter().enumerate().filter(|&(j, _)| j != i) {
            let r_ij = x[i].0 - x_j.0;
            let g = kernel.dw_dr_over_r(r_ij.length()) * r_ij;
            grad_w += g;
            tensile += (kernel.w(r_ij.length()) / w_dx).powi(4) * g;
        }
        // Round-off of ~30 terms of either sign, against the sums' size.
        let scale = kernel.dw_dr_over_r(0.0).abs() * dx;
        assert!((sums.grad_w - grad_w).length() < 1e-12 * scale, "{i}: {:?} {grad_w:?}", sums.grad_w);
        assert!((sums.tensile - tensile).length() < 1e-12 * scale, "{i}: {:?} {tensile:?}", sums.tensile);
        assert!(grad_w.length() > 1e-3 * scale && tensile.length() > 1e-4 * scale, "{i}: sums near zero");
    }
}

/// The ring packing's interior kernel sum under an area-preserving shear x(1 + e),
/// y/(1 + e): d^2(V0 sum_j W_ij)/de^2 averages +0.050790 over the particles more than 3Δs
/// inside (h = Δs, N = 1261; summed in Python). With p_b in every particle's pressure that
/// is the work p_b sum_i V_i d2_i e^2 / 2 of a shear that a liquid does freely: d2/3 of the
/// mode-2 capillary stiffness 3 pi sigma R e^2 / 2 at p_b = sigma / R, which the
/// polygon's area of [`droplet_systems::surface_tension::surface_polygon`] does not have.
#[test]
fn the_kernel_sum_of_a_ring_packing_moves_with_its_shear() {
    let (dx, rings) = (1e-4, 21);
    let radius = dx * (rings - 1) as f64;
    let x = droplet_systems::particles::packing::ring_packing(radius, rings);
    let area = droplet_systems::particles::packing::ring_area_per_particle(radius, dx, x.len());
    let kernel = Wendland2D::new(dx);
    let sum = |i: usize, e: f64| {
        let shear = DVec2::new(1.0 + e, 1.0 / (1.0 + e));
        area * x.iter().map(|p| kernel.w(((x[i] - *p) * shear).length())).sum::<f64>()
    };
    let inner: Vec<usize> = (0..x.len()).filter(|&i| x[i].length() < radius - 3.0 * dx + 1e-12).collect();
    let e = 1e-3;
    let d2 = inner.iter().map(|&i| (sum(i, e) - 2.0 * sum(i, 0.0) + sum(i, -e)) / (e * e)).sum::<f64>()
        / inner.len() as f64;
    assert_eq!(inner.len(), 919);
    // Round-off of 1e-16 over e^2 = 1e-6 and the central difference's O(e^2).
    assert!((d2 - 0.050790).abs() < 1e-5, "d2 {d2}");
}
