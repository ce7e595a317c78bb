//! Solid walls of fixed particles (Adami, Hu & Adams 2012): each wall particle takes the
//! pressure and velocity the fluid around it implies, so the fluid's own pair terms push off
//! the wall and shear along it (docs/theory.md section 2, Walls).

use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{
    Acceleration, Density, Position, PressureTerm, Velocity, Volume, single_table,
};
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// How a wall holds the liquid along it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Slip {
    /// The liquid at the wall moves with it (at rest).
    #[default]
    NoSlip,
    /// The liquid slides along the wall without shear.
    FreeSlip,
}

/// A wall particle as a scene places it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallParticle {
    pub position: DVec2,
    pub slip: Slip,
    /// The static contact angle of the liquid on its wall (radians, inside the liquid).
    pub contact_angle: f64,
}

/// Where the wall particles are: the rows from `fluid` on, after every fluid particle, so that
/// the passes over the fluid read the walls as neighbours and write the fluid's rows alone.
#[derive(Resource, Debug, Clone, Default)]
pub struct Walls {
    /// The fluid particles' count: the wall particles' first row.
    pub fluid: usize,
    /// The slip of each wall particle, in row order from `fluid` on.
    pub slip: Vec<Slip>,
    /// cos theta of each wall particle's contact angle, in the same order.
    pub cos_angle: Vec<f64>,
    /// The force the walls exert on the liquid (N per metre of depth) in the last step's fluid
    /// pass: the fluid's pairs cancel, so it is the pass's sum of m a over the fluid.
    pub force: DVec2,
}

/// Stage `Interactions`, between the equation of state and the fluid pass: each wall particle
/// takes the pressure its fluid neighbours imply at it (T34, for a wall at rest), its density
/// from it by Eq. 3 inverted, and the velocity -v~ (no slip: the fluid's kernel-weighted
/// velocity v~ mirrored, so that the viscous terms see the wall at rest) or v~ (free slip: no
/// shear across the wall). With no fluid neighbour it holds p = 0 at rest.
pub fn wall_state(
    mut query: Query<(&Position, &mut Velocity, &mut Density, &mut Volume, &mut PressureTerm)>,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
    walls: Res<Walls>,
) {
    let Some((x, v, rho, volume, p)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let n_f = walls.fluid;
    let (v, rho, volume, p) = (
        ContiguousMut::bypass_change_detection_split(v).0,
        ContiguousMut::bypass_change_detection_split(rho).0,
        ContiguousMut::bypass_change_detection_split(volume).0,
        ContiguousMut::bypass_change_detection_split(p).0,
    );
    let (v_f, v_w) = v.split_at_mut(n_f);
    let (rho_f, rho_w) = rho.split_at_mut(n_f);
    let (p_f, p_w) = p.split_at_mut(n_f);
    let (kernel, fluid, g, m) = (disc.kernel, &disc.fluid, disc.body_force, disc.mass);
    let rows = v_w.par_iter_mut().zip(rho_w.par_iter_mut()).zip(p_w.par_iter_mut());
    rows.zip(volume[n_f..].par_iter_mut()).zip(walls.slip.par_iter()).enumerate().for_each(
        |(k, ((((v, rho), p), volume), slip))| {
            let w = n_f + k;
            let (mut w_sum, mut p_sum, mut rho_r, mut v_sum) = (0.0, 0.0, DVec2::ZERO, DVec2::ZERO);
            for &f in neighbours.of(w) {
                let f = f as usize;
                if f >= n_f {
                    continue;
                }
                let r = x[w].0 - x[f].0;
                let w_wf = kernel.w(r.length());
                let rho_f = rho_f[f].0;
                w_sum += w_wf;
                p_sum += p_f[f].0 * rho_f * rho_f * w_wf;
                rho_r += rho_f * w_wf * r;
                v_sum += w_wf * v_f[f].0;
            }
            let (pressure, v_tilde) = if w_sum > 0.0 {
                ((p_sum + g.dot(rho_r)) / w_sum, v_sum / w_sum)
            } else {
                (0.0, DVec2::ZERO)
            };
            rho.0 = fluid.density_at(pressure);
            volume.0 = m / rho.0;
            p.0 = pressure / (rho.0 * rho.0);
            v.0 = match slip {
                Slip::NoSlip => -v_tilde,
                Slip::FreeSlip => v_tilde,
            };
        },
    );
}

/// Stage `Interactions`, after the fluid pass: [`Walls::force`], m sum_f a_f over the fluid.
pub fn wall_force(query: Query<&Acceleration>, disc: Res<Discretisation>, mut walls: ResMut<Walls>) {
    let Some(a) = single_table(query.contiguous_iter().expect("dense")) else {
        return;
    };
    walls.force = disc.mass * a[..walls.fluid].par_iter().map(|a| a.0).sum::<DVec2>();
}
