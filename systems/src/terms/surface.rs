//! Group 2, the surface terms: they read the free surface that group 1 found (flags, normals)
//! on the neighbours, and have pairs only on surface particles (their neighbours j are taken
//! only where j is on the surface too).

use super::{Compiled, Needs, PairTerm, Scalar, Then, Vector, names, run_pass};
use crate::kernel::Wendland2D;
use crate::pairs::lanes::LANES;
use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{Density, Normal, Position, SurfaceFlag, Volume, single_table};
use crate::walls::Walls;
use bevy_ecs::prelude::*;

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

/// Up to [`LANES`] candidates j of a surface particle i, a pair i, j per lane. A lane left
/// over, like a neighbour off the surface, has `on_surface` 0.
pub struct SurfacePair {
    /// The inward normal of i (Eq. 28).
    pub n_i: Vector,
    pub r_ij: Vector,
    pub r2: Scalar,
    /// F_ij = (1/r) dW/dr; zero beyond the support.
    pub f_ij: Scalar,
    /// 1 where j is on the free surface, else 0.
    pub on_surface: Scalar,
    pub n_j: Vector,
    pub vol_j: Scalar,
}

/// The surface quantities of particle i as the terms find them.
#[derive(Default)]
pub struct SurfaceResults {
    /// kappa_i (1/m), Eq. 29.
    pub curvature: f64,
}

impl super::Group for Surface {
    type Input<'a> = SurfaceInput<'a>;
    type Pair = SurfacePair;
    type Results = SurfaceResults;

    #[inline(always)]
    fn gather(inp: &SurfaceInput, _: Needs, i: usize, js: &[u32]) -> SurfacePair {
        let (mut rx, mut ry) = ([1.2 * inp.kernel.support(); LANES], [0.0; LANES]);
        let (mut nx, mut ny) = ([0.0; LANES], [0.0; LANES]);
        let (mut on_surface, mut vol_j) = ([0.0; LANES], [0.0; LANES]);
        let x_i = inp.x[i].0;
        for (k, &j) in js.iter().enumerate() {
            let j = j as usize;
            let r = x_i - inp.x[j].0;
            (rx[k], ry[k]) = (r.x, r.y);
            on_surface[k] = if inp.flag[j].0 { 1.0 } else { 0.0 };
            (nx[k], ny[k]) = (inp.normal[j].0.x, inp.normal[j].0.y);
            vol_j[k] = inp.vol[j].0;
        }
        let r_ij = Vector::from_arrays(rx, ry);
        let (r2, _, f_ij) = super::kernel_lanes(&r_ij, inp.kernel);
        SurfacePair {
            n_i: Vector::splat(inp.normal[i].0),
            r_ij,
            r2,
            f_ij,
            on_surface: Scalar::from_array(on_surface),
            n_j: Vector::from_arrays(nx, ny),
            vol_j: Scalar::from_array(vol_j),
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
                           disc: Res<Discretisation>,
                           walls: Res<Walls>| {
            let Some((x, vol, rho, flag, normal)) = single_table(inputs.contiguous_iter().expect("dense"))
            else {
                return;
            };
            let out = single_table(outs.contiguous_iter_mut().expect("dense")).expect("the same table");
            let input = SurfaceInput { x, vol, rho, flag, normal, kernel: disc.kernel };
            run_pass(&terms, &input, out, walls.fluid, &neighbours);
        };
        Compiled { system: system.into_configs(), terms: terms_run }
    }
}
