//! The shift of the particles by the direction that the fluid pass's shifting term stored
//! ([`crate::terms::shifting`]), in the `Integrate` stage after the update.

use super::SimClock;
use crate::ELEMENTWISE_MIN_LEN;
use crate::params::Discretisation;
use crate::particles::components::{Position, ShiftDirection, Velocity, single_table};
use crate::terms::shifting::MAX_SHIFT;
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// Stage `Integrate`, after the update: x_i += C (U_max dt / h) ShiftDirection_i, capped at
/// [`MAX_SHIFT`] Δs.
pub fn shift(
    mut query: Query<(&mut Position, &Velocity, &ShiftDirection)>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
    clock: Res<SimClock>,
) {
    let Some((x, v, direction)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let n = walls.fluid;
    let speeds = v[..n].par_iter().with_min_len(ELEMENTWISE_MIN_LEN).map(|v| v.0.length());
    let u_max = speeds.reduce(|| 0.0, f64::max);
    let scale = disc.numerics.shifting_factor() * u_max * clock.dt / disc.h();
    let cap = MAX_SHIFT * disc.spacing;
    let rows =
        ContiguousMut::bypass_change_detection_split(x).0[..n].par_iter_mut().zip(direction.par_iter());
    rows.with_min_len(ELEMENTWISE_MIN_LEN).for_each(|(x, d)| {
        let dr = scale * d.0;
        x.0 += dr.clamp_length_max(cap);
    });
}
