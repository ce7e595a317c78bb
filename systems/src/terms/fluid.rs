//! Group 1, the fluid terms: they read particle state only (positions, velocities, volumes,
//! pressures). The equation of state (Eq. 3) runs first and gives p/rho^2 per particle;
//! [`Rates`] closes the step's chain and is the one place that sets [`DensityRate`] and
//! [`Acceleration`] (the surface-tension group adds to the acceleration after it).

use super::{Compiled, Needs, PairTerm, Scalar, Then, Vector, names, run_pass};
use crate::kernel::Wendland2D;
use crate::pairs::lanes::LANES;
use crate::pairs::neighbours::Neighbours;
use crate::params::Discretisation;
use crate::particles::components::{
    Acceleration, Density, DensityRate, Position, PressureTerm, ShiftSums, Velocity, Volume, single_table,
};
use crate::particles::drops::Drops;
use crate::walls::Walls;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// Group 1 of the pair terms.
pub struct Fluid;

/// What the fluid terms read.
pub struct FluidInput<'a> {
    pub x: &'a [Position],
    pub v: &'a [Velocity],
    pub vol: &'a [Volume],
    pub p: &'a [PressureTerm],
    pub rho: &'a [Density],
    /// Shifting's sums from the Density stage (read by shifting alone).
    pub shift: &'a [ShiftSums],
    /// The delta of each particle's drop (read by the density diffusion alone).
    pub diffusion: &'a [f64],
    pub kernel: Wendland2D,
}

/// Up to [`LANES`] candidates j of i, a pair i, j per lane: r_ij = x_i - x_j, v_ij = v_i - v_j,
/// and the kernel. A lane left over holds a pair beyond the support at rest, with
/// p_j = V_j = 0: its kernel factor is zero, and so is every term (1.2 supports keeps IIF's
/// cosine within its range), and rho_j = rho_i.
pub struct FluidPair {
    pub r_ij: Vector,
    pub r2: Scalar,
    pub r: Scalar,
    /// F_ij = (1/r) dW/dr; zero beyond the support.
    pub f_ij: Scalar,
    /// grad_i W_ij = F_ij r_ij.
    pub grad_w: Vector,
    pub v_ij: Vector,
    /// p_i / rho_i^2 and p_j / rho_j^2.
    pub p_i: f64,
    pub p_j: Scalar,
    /// V_j = m / rho_j.
    pub vol_j: Scalar,
    /// rho_j - rho_i.
    pub rho_ji: Scalar,
}

/// D rho_i/Dt and D v_i/Dt as the terms add to them, and what one term hands on to another.
#[derive(Default)]
pub struct FluidRates {
    pub density_rate: f64,
    pub acceleration: DVec2,
    /// div r_i and grad c_i (Eqs. 27, 28), set by free_surface for the terms after it.
    pub div_r: f64,
    pub grad_c: DVec2,
}

impl super::Group for Fluid {
    type Input<'a> = FluidInput<'a>;
    type Pair = FluidPair;
    type Results = FluidRates;

    #[inline(always)]
    fn gather(inp: &FluidInput, needs: Needs, i: usize, js: &[u32]) -> FluidPair {
        let far = 1.2 * inp.kernel.support();
        let (mut rx, mut ry) = ([far; LANES], [0.0; LANES]);
        let (mut vx, mut vy) = ([0.0; LANES], [0.0; LANES]);
        let (mut p_j, mut vol_j) = ([0.0; LANES], [0.0; LANES]);
        let rho_i = if needs.density { inp.rho[i].0 } else { 0.0 };
        let mut rho_j = [rho_i; LANES];
        let (x_i, v_i) = (inp.x[i].0, inp.v[i].0);
        for (k, &j) in js.iter().enumerate() {
            let j = j as usize;
            let r = x_i - inp.x[j].0;
            (rx[k], ry[k]) = (r.x, r.y);
            if needs.velocity {
                let v = v_i - inp.v[j].0;
                (vx[k], vy[k]) = (v.x, v.y);
            }
            if needs.pressure {
                p_j[k] = inp.p[j].0;
            }
            if needs.volume {
                vol_j[k] = inp.vol[j].0;
            }
            if needs.density {
                rho_j[k] = inp.rho[j].0;
            }
        }
        let r_ij = Vector::from_arrays(rx, ry);
        let (r2, r, f_ij) = super::kernel_lanes(&r_ij, inp.kernel);
        let p_i = if needs.pressure { inp.p[i].0 } else { 0.0 };
        FluidPair {
            r_ij,
            r2,
            r,
            f_ij,
            grad_w: f_ij * r_ij,
            v_ij: Vector::from_arrays(vx, vy),
            p_i,
            p_j: Scalar::from_array(p_j),
            vol_j: Scalar::from_array(vol_j),
            rho_ji: Scalar::from_array(rho_j) - rho_i,
        }
    }

    fn active(_: &FluidInput, _: usize) -> bool {
        true
    }
}

/// p = B ((rho/rho0)^7 - 1), Eq. 3, less the background p_b of the particle's drop that its
/// surface polygon carries, stored as (p - p_b) / rho^2, for the fluid (the walls' comes from
/// [`crate::walls::wall_state`]).
pub fn equation_of_state(
    mut query: Query<(&Density, &mut PressureTerm)>,
    disc: Res<Discretisation>,
    drops: Res<Drops>,
    walls: Res<Walls>,
) {
    let Some((rho, term)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let fluid = &disc.fluid;
    ContiguousMut::bypass_change_detection_split(term).0[..walls.fluid]
        .par_iter_mut()
        .zip(rho.par_iter())
        .zip(drops.particle_backgrounds().par_iter())
        .with_min_len(crate::ELEMENTWISE_MIN_LEN)
        .for_each(|((t, rho), p_b)| t.0 = (fluid.pressure(rho.0) - p_b) / (rho.0 * rho.0));
}

type InputQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static Velocity,
        &'static Volume,
        &'static PressureTerm,
        &'static Density,
        &'static ShiftSums,
    ),
>;

/// What a fluid pass reads besides its particles: the pairs, the constants and the drops.
type PassResources<'w> = (Res<'w, Neighbours>, Res<'w, Discretisation>, Res<'w, Drops>, Res<'w, Walls>);

/// The pass of the fluid `terms` as a system.
fn pass<T: PairTerm<Fluid>>(
    terms: T,
) -> impl FnMut(InputQuery, Query<T::Out>, PassResources) + Send + Sync + 'static {
    move |inputs: InputQuery, mut outs: Query<T::Out>, (neighbours, disc, drops, walls): PassResources| {
        let Some((x, v, vol, p, rho, shift)) = single_table(inputs.contiguous_iter().expect("dense")) else {
            return;
        };
        let out = single_table(outs.contiguous_iter_mut().expect("dense")).expect("the same table");
        let input = FluidInput {
            x,
            v,
            vol,
            p,
            rho,
            shift,
            diffusion: drops.particle_diffusions(),
            kernel: disc.kernel,
        };
        run_pass(&terms, &input, out, walls.fluid, &neighbours);
    }
}

/// Compiles the chain: the equation of state, the walls' state if the scene has walls, then
/// one pass of the terms.
pub struct Compile {
    pub walls: bool,
}

impl Then<Fluid> for Compile {
    fn then<T: PairTerm<Fluid>>(self, terms: T) -> Compiled {
        let terms_run = names(&terms);
        let system = if self.walls {
            (equation_of_state, crate::walls::wall_state, pass(terms)).chain()
        } else {
            (equation_of_state, pass(terms)).chain()
        };
        Compiled { system, terms: terms_run }
    }
}

/// Sets [`DensityRate`] and [`Acceleration`] to what the terms before it summed: the last
/// term of a step's fluid pass.
pub struct Rates;

impl PairTerm<Fluid> for Rates {
    const NEEDS: Needs = Needs::NONE;
    type Sums = ();
    type Out = (&'static mut DensityRate, &'static mut Acceleration);

    fn add(&self, _: &mut (), _: &FluidPair) {}

    #[inline(always)]
    fn write(
        &self,
        _: &FluidInput,
        _: usize,
        _: &(),
        (rate, acc): (&mut DensityRate, &mut Acceleration),
        results: &mut FluidRates,
    ) {
        rate.0 = results.density_rate;
        acc.0 = results.acceleration;
    }

    fn names(&self, _: &mut Vec<&'static str>) {}
}
