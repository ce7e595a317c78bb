//! The density of the Verlet integrator, summed from the positions:
//! rho_i = c_i + m sum_j W_ij (j = i included). Since d/dt sum_j m W_ij = sum_j m v_ij . grad_i W_ij,
//! this is the continuity equation (Eq. 14) integrated exactly along the particle paths, with
//! c_i fixed at the start so that every particle starts at the initial density (a surface
//! particle's sum lacks the missing half of its support). The density is then a function of
//! the positions, so the pressure force is conservative and a symplectic step keeps the
//! energy; the continuity equation integrated in time does not.

use crate::components::{Density, DensityOffset, Position, Volume, single_table};
use crate::lanes::{LANES, Scalar, Vector};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::terms::kernel_w_lanes;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// m sum_j W_ij over i itself and its candidates, in lanes.
#[inline(always)]
fn kernel_sum(x: &[Position], neighbours: &Neighbours, i: usize, disc: &Discretisation) -> f64 {
    let kernel = disc.kernel;
    let x_i = x[i].0;
    let lanes = |js: &[u32]| {
        // A lane left over sits at the support, where W is zero.
        let (mut rx, mut ry) = ([kernel.support(); LANES], [0.0; LANES]);
        for (k, &j) in js.iter().enumerate() {
            let r = x_i - x[j as usize].0;
            (rx[k], ry[k]) = (r.x, r.y);
        }
        kernel_w_lanes(&Vector::from_arrays(rx, ry), kernel)
    };
    // Full chunks first: their gather has a fixed length the compiler unrolls.
    let mut chunks = neighbours.of(i).chunks_exact(LANES);
    let mut sum = Scalar::ZERO;
    for js in &mut chunks {
        sum += lanes(js);
    }
    if !chunks.remainder().is_empty() {
        sum += lanes(chunks.remainder());
    }
    disc.mass * (kernel.w(0.0) + sum.total())
}

type DensityQuery<'w, 's> =
    Query<'w, 's, (&'static Position, &'static DensityOffset, &'static mut Density, &'static mut Volume)>;

/// Stage `Density` (Verlet only): rho_i = c_i + m sum_j W_ij and V_i = m / rho_i.
pub fn summation_density(mut query: DensityQuery, neighbours: Res<Neighbours>, disc: Res<Discretisation>) {
    let Some((x, offset, mut rho, mut volume)) = single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let m = disc.mass;
    rho.par_iter_mut().zip(volume.par_iter_mut()).zip(offset.par_iter()).enumerate().for_each(
        |(i, ((rho, volume), offset))| {
            rho.0 = offset.0 + kernel_sum(x, &neighbours, i, &disc);
            volume.0 = m / rho.0;
        },
    );
}

/// Sets c_i so that the summed density is the density each particle holds now: run once,
/// on the initial positions.
pub fn initial_offsets(
    mut query: Query<(&Position, &Density, &mut DensityOffset)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, rho, mut offset)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    offset.par_iter_mut().zip(rho.par_iter()).enumerate().for_each(|(i, (offset, rho))| {
        offset.0 = rho.0 - kernel_sum(x, &neighbours, i, &disc);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Wendland2D;
    use glam::DVec2;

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
        let fluid =
            crate::params::Fluid { density: 1000.0, viscosity: 0.0, surface_tension: 0.0, sound_speed: 5.0 };
        let layout = crate::params::Layout {
            spacing: dx,
            area_per_particle: dx * dx,
            radius: 6.0 * dx,
            initial_pressure: 0.0,
        };
        let disc = Discretisation::new(fluid, Default::default(), layout);
        let centre = x.iter().position(|p| p.0 == DVec2::ZERO).unwrap();
        let rho = kernel_sum(&x, &neighbours, centre, &disc);
        // Round-off of ~30 terms.
        assert!((rho / 1000.0 - 1.0051423407773563).abs() < 1e-12, "rho {rho}");
    }

    /// The ring packing's interior kernel sum under an area-preserving shear x(1 + e),
    /// y/(1 + e): d^2(V0 sum_j W_ij)/de^2 averages +0.050790 over the particles more than 3Δs
    /// inside (h = Δs, N = 1261; summed in Python). With p_b in every particle's pressure that
    /// is the work p_b sum_i V_i d2_i e^2 / 2 of a shear that a liquid does freely: d2/3 of the
    /// mode-2 capillary stiffness 3 pi sigma R e^2 / 2 at p_b = sigma / R, which the
    /// polygon's area of [`crate::surface_polygon`] does not have.
    #[test]
    fn the_kernel_sum_of_a_ring_packing_moves_with_its_shear() {
        let (dx, rings) = (1e-4, 21);
        let radius = dx * (rings - 1) as f64;
        let x = crate::packing::ring_packing(radius, rings);
        let area = crate::packing::ring_area_per_particle(radius, dx, x.len());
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
}
