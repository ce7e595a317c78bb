//! The density of the Verlet integrator, summed from the positions:
//! rho_i = c_i + m sum_j W_ij (j = i included). Since d/dt sum_j m W_ij = sum_j m v_ij . grad_i W_ij,
//! this is the continuity equation (Eq. 14) integrated exactly along the particle paths, with
//! c_i fixed at the start so that every particle starts at the initial density (a surface
//! particle's sum lacks the missing half of its support). The density is then a function of
//! the positions, so the pressure force is conservative and a symplectic step keeps the
//! energy; the continuity equation integrated in time does not. A shift is no flow: the offsets
//! take out the change of the kernel sum that it made, so that a shifted particle keeps its
//! density, as under the leapfrog. Left in, the shift's change pulled the energy of a swing into
//! the lattice (the 2 mm water square's mode 4 decayed at 56 1/s, against 25 1/s taken out and
//! 18.5 exact), the faster the finer the spacing. The stage also sums shifting's
//! sums that read positions only, from the same kernel values, so that the fluid pass carries no
//! pair work of shifting (measured: 0.31-0.37 of its 1.43 ms a step at N = 4921 on one thread).

use crate::kernel::Wendland2D;
use crate::pairs::lanes::{LANES, Scalar, Vector};
use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{
    Density, DensityOffset, Position, ShiftSums, Shifted, Volume, single_table,
};
use crate::terms::shifting::PositionLanes;
use crate::terms::{kernel_w_and_t_lanes, kernel_w_lanes};
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// W_ij of up to [`LANES`] candidates `js` of i at `x_i` and, with `SHIFT`, adds their pairs
/// to shifting's sums and, given the last shifts `shifted`, to sum_j t^3 r_ij . dr_j.
#[inline(always)]
fn lanes<const SHIFT: bool>(
    x: &[Position],
    shifted: Option<&[Shifted]>,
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
    let t3 = t * t * t;
    shift.add(&r_ij, w, t3);
    if let Some(shifted) = shifted {
        let (mut dx, mut dy) = ([0.0; LANES], [0.0; LANES]);
        for (k, &j) in js.iter().enumerate() {
            let dr = shifted[j as usize].0;
            (dx[k], dy[k]) = (dr.x, dr.y);
        }
        shift.add_shifted(&r_ij, t3, &Vector::from_arrays(dx, dy));
    }
    w
}

/// m sum_j W_ij over i itself and its candidates and, with `SHIFT`, shifting's sums
/// ([`ShiftSums`]) and, given the last shifts `shifted`, sum_j grad_i W_ij . dr_j, in lanes:
/// the sums that read positions only.
#[inline(always)]
pub fn position_sums<const SHIFT: bool>(
    x: &[Position],
    shifted: Option<&[Shifted]>,
    neighbours: &Neighbours,
    i: usize,
    disc: &Discretisation,
) -> (f64, ShiftSums, f64) {
    let (kernel, x_i) = (disc.kernel, x[i].0);
    let (mut w_sum, mut shift) = (Scalar::ZERO, PositionLanes::default());
    // Full chunks first: their gather has a fixed length the compiler unrolls.
    let mut chunks = neighbours.of(i).chunks_exact(LANES);
    for js in &mut chunks {
        w_sum += lanes::<SHIFT>(x, shifted, x_i, js, kernel, &mut shift);
    }
    if !chunks.remainder().is_empty() {
        w_sum += lanes::<SHIFT>(x, shifted, x_i, chunks.remainder(), kernel, &mut shift);
    }
    let (sums, shifted) = shift.total(kernel, disc.spacing);
    (disc.mass * (kernel.w(0.0) + w_sum.total()), sums, shifted)
}

/// m sum_j W_ij over i itself and its candidates.
pub fn kernel_sum(x: &[Position], neighbours: &Neighbours, i: usize, disc: &Discretisation) -> f64 {
    position_sums::<false>(x, None, neighbours, i, disc).0
}

type DensityQuery<'w, 's> =
    Query<'w, 's, (&'static Position, &'static DensityOffset, &'static mut Density, &'static mut Volume)>;

/// Stage `Density` (Verlet without shifting): rho_i = c_i + m sum_j W_ij and V_i = m / rho_i.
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

type ShiftedDensityQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static Shifted,
        &'static mut DensityOffset,
        &'static mut Density,
        &'static mut Volume,
        &'static mut ShiftSums,
    ),
>;

/// Stage `Density` (Verlet with shifting): the offsets take out the change of the kernel sum
/// that the last shift made, m sum_j grad_i W_ij . (dr_i - dr_j) to first order, so that a
/// shift moves a particle with its density as the leapfrog's does; then the summed density
/// and volume, and shifting's sums from the same kernel values.
pub fn summation_density_and_shift_sums(
    mut query: ShiftedDensityQuery,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, shifted, mut offset, mut rho, mut volume, mut sums)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let rows = rho.par_iter_mut().zip(volume.par_iter_mut()).zip(sums.par_iter_mut());
    rows.zip(offset.par_iter_mut()).enumerate().for_each(|(i, (((rho, volume), sums), offset))| {
        let (w_sum, shift, corrected) = shifted_density(x, shifted, offset.0, &neighbours, i, &disc);
        offset.0 = corrected;
        rho.0 = offset.0 + w_sum;
        volume.0 = disc.mass / rho.0;
        *sums = shift;
    });
}

/// The probe's [`summation_density_and_shift_sums`]: the density the next step will sum,
/// leaving the offsets to it.
pub fn shifted_summation_density(
    mut query: Query<(&Position, &Shifted, &DensityOffset, &mut Density, &mut Volume)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, shifted, offset, mut rho, mut volume)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    rho.par_iter_mut().zip(volume.par_iter_mut()).zip(offset.par_iter()).enumerate().for_each(
        |(i, ((rho, volume), offset))| {
            let (w_sum, _, corrected) = shifted_density(x, shifted, offset.0, &neighbours, i, &disc);
            rho.0 = corrected + w_sum;
            volume.0 = disc.mass / rho.0;
        },
    );
}

/// m sum_j W_ij and shifting's sums of i, and its offset with the last shifts taken out.
#[inline(always)]
fn shifted_density(
    x: &[Position],
    shifted: &[Shifted],
    offset: f64,
    neighbours: &Neighbours,
    i: usize,
    disc: &Discretisation,
) -> (f64, ShiftSums, f64) {
    let (w_sum, shift, grad_w_dr) = position_sums::<true>(x, Some(shifted), neighbours, i, disc);
    (w_sum, shift, offset - disc.mass * (shift.grad_w.dot(shifted[i].0) - grad_w_dr))
}

/// Stage `Density` (the leapfrog with shifting): shifting's sums alone.
pub fn shift_sums(
    mut query: Query<(&Position, &mut ShiftSums)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, mut sums)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    sums.par_iter_mut().enumerate().for_each(|(i, sums)| {
        *sums = position_sums::<true>(x, None, &neighbours, i, &disc).1;
    });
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
