//! Group 2, the surface terms: they read the free surface that group 1 found (flags, normals)
//! on the neighbours, and have pairs only on surface particles (their neighbours j are taken
//! only where j is on the surface too).

use super::{Compiled, Needs, PairTerm, Then, names, run_pass};
use crate::components::{Density, Normal, Position, SurfaceFlag, Volume, single_table};
use crate::kernel::Wendland2D;
use crate::lanes::LANES;
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;

/// Group 2 of the pair terms.
pub struct Surface;

/// What the surface terms read.
pub struct SurfaceInput<'a> {
    pub x: &'a [Position],
    pub vol: &'a [Volume],
    pub rho: &'a [Density],
    pub flag: &'a [SurfaceFlag],
    pub normal: &'a [Normal],
    pub kernel: Wendland2D,
}

/// Up to [`LANES`] candidates j of a surface particle i. A lane left over, like a neighbour
/// off the surface, has `on_surface` 0 and V_j = 0.
pub struct SurfaceLanes {
    pub r_ij: [[f64; LANES]; 2],
    pub r2: [f64; LANES],
    /// F_ij = (1/r) dW/dr; zero beyond the support.
    pub f_ij: [f64; LANES],
    /// 1 where j is on the free surface, else 0.
    pub on_surface: [f64; LANES],
    pub n_j: [[f64; LANES]; 2],
    pub vol_j: [f64; LANES],
}

/// The surface quantities of particle i as the terms find them.
#[derive(Default)]
pub struct SurfaceResults {
    /// kappa_i (1/m), Eq. 29.
    pub curvature: f64,
}

impl super::Group for Surface {
    type Input<'a> = SurfaceInput<'a>;
    type Lanes = SurfaceLanes;
    type Results = SurfaceResults;

    #[inline(always)]
    fn gather(inp: &SurfaceInput, _: Needs, i: usize, js: &[u32]) -> SurfaceLanes {
        let mut lanes = SurfaceLanes {
            r_ij: [[1.2 * inp.kernel.support(); LANES], [0.0; LANES]],
            r2: [0.0; LANES],
            f_ij: [0.0; LANES],
            on_surface: [0.0; LANES],
            n_j: [[0.0; LANES]; 2],
            vol_j: [0.0; LANES],
        };
        let x_i = inp.x[i].0;
        for (k, &j) in js.iter().enumerate() {
            let j = j as usize;
            let r_ij = x_i - inp.x[j].0;
            (lanes.r_ij[0][k], lanes.r_ij[1][k]) = (r_ij.x, r_ij.y);
            lanes.on_surface[k] = if inp.flag[j].0 { 1.0 } else { 0.0 };
            (lanes.n_j[0][k], lanes.n_j[1][k]) = (inp.normal[j].0.x, inp.normal[j].0.y);
            lanes.vol_j[k] = inp.vol[j].0;
        }
        for k in 0..LANES {
            lanes.r2[k] = lanes.r_ij[0][k] * lanes.r_ij[0][k] + lanes.r_ij[1][k] * lanes.r_ij[1][k];
            lanes.f_ij[k] = inp.kernel.dw_dr_over_r(lanes.r2[k].sqrt());
        }
        lanes
    }

    fn active(inp: &SurfaceInput, i: usize) -> bool {
        inp.flag[i].0
    }
}

type InputQuery<'w, 's> = Query<
    'w,
    's,
    (&'static Position, &'static Volume, &'static Density, &'static SurfaceFlag, &'static Normal),
>;

/// Compiles the chain into one pass.
pub struct Compile;

impl Then<Surface> for Compile {
    fn then<T: PairTerm<Surface>>(self, terms: T) -> Compiled {
        let terms_run = names(&terms);
        let system = move |inputs: InputQuery,
                           mut outs: Query<T::Out>,
                           neighbours: Res<Neighbours>,
                           disc: Res<Discretisation>| {
            let Some((x, vol, rho, flag, normal)) = single_table(inputs.contiguous_iter().expect("dense"))
            else {
                return;
            };
            let out = single_table(outs.contiguous_iter_mut().expect("dense")).expect("the same table");
            let input = SurfaceInput { x, vol, rho, flag, normal, kernel: disc.kernel };
            run_pass(&terms, &input, out, x.len(), &neighbours);
        };
        Compiled { system: system.into_configs(), terms: terms_run }
    }
}

/// The tangent of i's surface, for terms that tell one side of i from the other.
pub fn tangent(inp: &SurfaceInput, i: usize) -> DVec2 {
    inp.normal[i].0.perp()
}
