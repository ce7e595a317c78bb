//! The density of the Verlet integrator, summed from the positions:
//! rho_i = c_i + m sum_j W_ij (j = i included). Since d/dt sum_j m W_ij = sum_j m v_ij . grad_i W_ij,
//! this is the continuity equation (Eq. 14) integrated exactly along the particle paths, with
//! c_i fixed at the start so that every particle starts at the initial density (a surface
//! particle's sum lacks the missing half of its support). The density is then a function of
//! the positions, so the pressure force is conservative and a symplectic step keeps the
//! energy; the continuity equation integrated in time does not. The stage also sums shifting's
//! sums that read positions only, from the same kernel values, so that the fluid pass carries no
//! pair work of shifting (measured: 0.31-0.37 of its 1.43 ms a step at N = 4921 on one thread).

use crate::kernel::Wendland2D;
use crate::pairs::lanes::{LANES, Scalar, Vector};
use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{Density, DensityOffset, Position, ShiftSums, Volume, single_table};
use crate::terms::shifting::PositionLanes;
use crate::terms::{kernel_w_and_t_lanes, kernel_w_lanes};
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// W_ij of up to [`LANES`] candidates `js` of i at `x_i` and, with `SHIFT`, adds their pairs
/// to shifting's sums.
#[inline(always)]
fn lanes<const SHIFT: bool>(
    x: &[Position],
    x_i: glam::DVec2,
    js: &[u32],
    kernel: Wendland2D,
    shift: &mut PositionLanes,
) -> Scalar {
    // A lane left over sits at the support, where W and grad W are zero.
    let (mut rx, mut ry) = ([kernel.support(); LANES], [0.0; LANES]);
    for (k, &j) in js.iter().enumerate() {
        let r = x_i - x[j as usize].0;
        (rx[k], ry[k]) = (r.x, r.y);
    }
    let r_ij = Vector::from_arrays(rx, ry);
    if !SHIFT {
        return kernel_w_lanes(&r_ij, kernel);
    }
    let (w, t) = kernel_w_and_t_lanes(&r_ij, kernel);
    shift.add(&r_ij, w, t * t * t);
    w
}

/// m sum_j W_ij over i itself and its candidates and, with `SHIFT`, shifting's sums
/// ([`ShiftSums`]), in lanes: the sums that read positions only.
#[inline(always)]
pub fn position_sums<const SHIFT: bool>(
    x: &[Position],
    neighbours: &Neighbours,
    i: usize,
    disc: &Discretisation,
) -> (f64, ShiftSums) {
    let (kernel, x_i) = (disc.kernel, x[i].0);
    let (mut w_sum, mut shift) = (Scalar::ZERO, PositionLanes::default());
    // Full chunks first: their gather has a fixed length the compiler unrolls.
    let mut chunks = neighbours.of(i).chunks_exact(LANES);
    for js in &mut chunks {
        w_sum += lanes::<SHIFT>(x, x_i, js, kernel, &mut shift);
    }
    if !chunks.remainder().is_empty() {
        w_sum += lanes::<SHIFT>(x, x_i, chunks.remainder(), kernel, &mut shift);
    }
    (disc.mass * (kernel.w(0.0) + w_sum.total()), shift.total(kernel, disc.spacing))
}

/// m sum_j W_ij over i itself and its candidates.
pub fn kernel_sum(x: &[Position], neighbours: &Neighbours, i: usize, disc: &Discretisation) -> f64 {
    position_sums::<false>(x, neighbours, i, disc).0
}

type DensityQuery<'w, 's> =
    Query<'w, 's, (&'static Position, &'static DensityOffset, &'static mut Density, &'static mut Volume)>;

/// Stage `Density` (Verlet without shifting): rho_i = c_i + m sum_j W_ij and V_i = m / rho_i
/// of the fluid, the walls among the j.
pub fn summation_density(
    mut query: DensityQuery,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
) {
    let Some((x, offset, mut rho, mut volume)) = single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let (m, n) = (disc.mass, walls.fluid);
    rho[..n].par_iter_mut().zip(volume[..n].par_iter_mut()).zip(offset.par_iter()).enumerate().for_each(
        |(i, ((rho, volume), offset))| {
            rho.0 = offset.0 + kernel_sum(x, &neighbours, i, &disc);
            volume.0 = m / rho.0;
        },
    );
}

type ShiftedDensityQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static DensityOffset,
        &'static mut Density,
        &'static mut Volume,
        &'static mut ShiftSums,
    ),
>;

/// Stage `Density` (Verlet with shifting): the summed density and volume, and shifting's sums
/// from the same kernel values.
pub fn summation_density_and_shift_sums(
    mut query: ShiftedDensityQuery,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
) {
    let Some((x, offset, mut rho, mut volume, mut sums)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let (m, n) = (disc.mass, walls.fluid);
    let rows = rho[..n].par_iter_mut().zip(volume[..n].par_iter_mut()).zip(sums[..n].par_iter_mut());
    rows.zip(offset.par_iter()).enumerate().for_each(|(i, (((rho, volume), sums), offset))| {
        let (w_sum, shift) = position_sums::<true>(x, &neighbours, i, &disc);
        rho.0 = offset.0 + w_sum;
        volume.0 = m / rho.0;
        *sums = shift;
    });
}

/// Stage `Density` (the leapfrog with shifting): shifting's sums alone.
pub fn shift_sums(
    mut query: Query<(&Position, &mut ShiftSums)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
) {
    let Some((x, mut sums)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    sums[..walls.fluid].par_iter_mut().enumerate().for_each(|(i, sums)| {
        *sums = position_sums::<true>(x, &neighbours, i, &disc).1;
    });
}

/// Sets c_i so that the summed density is the density each fluid particle holds now: run once,
/// on the initial positions.
pub fn initial_offsets(
    mut query: Query<(&Position, &Density, &mut DensityOffset)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
) {
    let Some((x, rho, mut offset)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    offset[..walls.fluid].par_iter_mut().zip(rho.par_iter()).enumerate().for_each(|(i, (offset, rho))| {
        offset.0 = rho.0 - kernel_sum(x, &neighbours, i, &disc);
    });
}
