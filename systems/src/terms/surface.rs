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
/// off the surface, has `on_surface` 0.
pub struct SurfaceLanes {
    n_i: DVec2,
    r_ij: [[f64; LANES]; 2],
    on_surface: [f64; LANES],
    n_j: [[f64; LANES]; 2],
    vol_j: [f64; LANES],
}

/// One pair i, j of surface candidates.
pub struct SurfacePair {
    /// The inward normal of i (Eq. 28).
    pub n_i: DVec2,
    pub r_ij: DVec2,
    pub r2: f64,
    /// F_ij = (1/r) dW/dr; zero beyond the support.
    pub f_ij: f64,
    /// 1 where j is on the free surface, else 0.
    pub on_surface: f64,
    pub n_j: DVec2,
    pub vol_j: f64,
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
    type Pair = SurfacePair;
    type Results = SurfaceResults;

    #[inline(always)]
    fn gather(inp: &SurfaceInput, _: Needs, i: usize, js: &[u32]) -> SurfaceLanes {
        let mut lanes = SurfaceLanes {
            n_i: inp.normal[i].0,
            r_ij: [[1.2 * inp.kernel.support(); LANES], [0.0; LANES]],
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
        lanes
    }

    #[inline(always)]
    fn pair(inp: &SurfaceInput, l: &SurfaceLanes, k: usize) -> SurfacePair {
        let r_ij = DVec2::new(l.r_ij[0][k], l.r_ij[1][k]);
        let r2 = r_ij.x * r_ij.x + r_ij.y * r_ij.y;
        SurfacePair {
            n_i: l.n_i,
            r_ij,
            r2,
            f_ij: inp.kernel.dw_dr_over_r(r2.sqrt()),
            on_surface: l.on_surface[k],
            n_j: DVec2::new(l.n_j[0][k], l.n_j[1][k]),
            vol_j: l.vol_j[k],
        }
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
