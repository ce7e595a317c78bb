//! The shift of the particles by the direction that the fluid pass's shifting term stored
//! ([`crate::terms::shifting`]), in the `Integrate` stage after the update.

use super::SimClock;
use crate::params::Discretisation;
use crate::particles::components::{Position, ShiftDirection, Shifted, Velocity, single_table};
use crate::terms::shifting::MAX_SHIFT;
use bevy_ecs::prelude::*;
use rayon::prelude::*;

/// Stage `Integrate`, after the update: x_i += C (U_max dt / h) ShiftDirection_i, capped at
/// [`MAX_SHIFT`] Δs, and that displacement as [`Shifted`].
pub fn shift(
    mut query: Query<(&mut Position, &Velocity, &ShiftDirection, &mut Shifted)>,
    disc: Res<Discretisation>,
    clock: Res<SimClock>,
) {
    let Some((x, v, direction, shifted)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let u_max = v.par_iter().map(|v| v.0.length()).reduce(|| 0.0, f64::max);
    let scale = disc.numerics.shifting_factor() * u_max * clock.dt / disc.h();
    let cap = MAX_SHIFT * disc.spacing;
    let (x, shifted) = (
        ContiguousMut::bypass_change_detection_split(x).0,
        ContiguousMut::bypass_change_detection_split(shifted).0,
    );
    x.par_iter_mut().zip(shifted.par_iter_mut()).zip(direction.par_iter()).for_each(|((x, shifted), d)| {
        shifted.0 = (scale * d.0).clamp_length_max(cap);
        x.0 += shifted.0;
    });
}
