//! Group 1, the fluid terms: they read particle state only (positions, velocities, volumes,
//! pressures). The equation of state (Eq. 3) runs first and gives p/rho^2 per particle;
//! [`Rates`] closes the step's chain and is the one place that sets [`DensityRate`] and
//! [`Acceleration`] (the surface-tension group adds to the acceleration after it).

use super::{Compiled, Needs, PairTerm, Then, names, run_pass};
use crate::components::{
    Acceleration, Density, DensityRate, Position, PressureTerm, Velocity, Volume, single_table,
};
use crate::kernel::Wendland2D;
use crate::lanes::LANES;
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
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
    pub kernel: Wendland2D,
}

/// Up to [`LANES`] candidates j of i, a vector component per array. A lane left over holds a
/// pair beyond the support at rest, with p_j = V_j = 0: its kernel factor is zero, and so is
/// every term (1.2 supports keeps IIF's cosine within its range), and rho_j = rho_i.
pub struct FluidLanes {
    p_i: f64,
    r_ij: [[f64; LANES]; 2],
    r2: [f64; LANES],
    r: [f64; LANES],
    f_ij: [f64; LANES],
    v_ij: [[f64; LANES]; 2],
    p_j: [f64; LANES],
    vol_j: [f64; LANES],
    rho_j: [f64; LANES],
}

/// One pair i, j: r_ij = x_i - x_j, v_ij = v_i - v_j, and the kernel.
pub struct FluidPair {
    pub r_ij: DVec2,
    pub r2: f64,
    pub r: f64,
    /// F_ij = (1/r) dW/dr; zero beyond the support.
    pub f_ij: f64,
    /// grad_i W_ij = F_ij r_ij.
    pub grad_w: DVec2,
    pub v_ij: DVec2,
    /// p_i / rho_i^2 and p_j / rho_j^2.
    pub p_i: f64,
    pub p_j: f64,
    /// V_j = m / rho_j.
    pub vol_j: f64,
    /// rho_j - rho_i.
    pub rho_ji: f64,
}

/// D rho_i/Dt and D v_i/Dt as the terms add to them.
#[derive(Default)]
pub struct FluidRates {
    pub density_rate: f64,
    pub acceleration: DVec2,
}

impl super::Group for Fluid {
    type Input<'a> = FluidInput<'a>;
    type Lanes = FluidLanes;
    type Pair = FluidPair;
    type Results = FluidRates;

    #[inline(always)]
    fn gather(inp: &FluidInput, needs: Needs, i: usize, js: &[u32]) -> FluidLanes {
        let far = 1.2 * inp.kernel.support();
        let mut r_ij = [[far; LANES], [0.0; LANES]];
        let (mut v_ij, mut p_j, mut vol_j) = ([[0.0; LANES]; 2], [0.0; LANES], [0.0; LANES]);
        let rho_i = if needs.density { inp.rho[i].0 } else { 0.0 };
        let mut rho_j = [rho_i; LANES];
        let (x_i, v_i) = (inp.x[i].0, inp.v[i].0);
        for (k, &j) in js.iter().enumerate() {
            let j = j as usize;
            let r = x_i - inp.x[j].0;
            (r_ij[0][k], r_ij[1][k]) = (r.x, r.y);
            if needs.velocity {
                let v = v_i - inp.v[j].0;
                (v_ij[0][k], v_ij[1][k]) = (v.x, v.y);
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
        let (r2, r, f_ij) = super::kernel_lanes(&r_ij, inp.kernel);
        let p_i = if needs.pressure { inp.p[i].0 } else { 0.0 };
        for rho_j in &mut rho_j {
            *rho_j -= rho_i;
        }
        FluidLanes { p_i, r_ij, r2, r, f_ij, v_ij, p_j, vol_j, rho_j }
    }

    #[inline(always)]
    fn pair(_: &FluidInput, l: &FluidLanes, k: usize) -> FluidPair {
        let (r_ij, f_ij) = (DVec2::new(l.r_ij[0][k], l.r_ij[1][k]), l.f_ij[k]);
        FluidPair {
            r_ij,
            r2: l.r2[k],
            r: l.r[k],
            f_ij,
            grad_w: DVec2::new(f_ij * r_ij.x, f_ij * r_ij.y),
            v_ij: DVec2::new(l.v_ij[0][k], l.v_ij[1][k]),
            p_i: l.p_i,
            p_j: l.p_j[k],
            vol_j: l.vol_j[k],
            rho_ji: l.rho_j[k],
        }
    }

    fn active(_: &FluidInput, _: usize) -> bool {
        true
    }
}

/// p = B ((rho/rho0)^7 - 1), Eq. 3, stored as p / rho^2.
pub fn equation_of_state(mut query: Query<(&Density, &mut PressureTerm)>, disc: Res<Discretisation>) {
    let Some((rho, term)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let fluid = &disc.fluid;
    ContiguousMut::bypass_change_detection_split(term)
        .0
        .par_iter_mut()
        .zip(rho.par_iter())
        .for_each(|(t, rho)| t.0 = fluid.pressure(rho.0) / (rho.0 * rho.0));
}

type InputQuery<'w, 's> = Query<
    'w,
    's,
    (&'static Position, &'static Velocity, &'static Volume, &'static PressureTerm, &'static Density),
>;

/// The pass of the fluid `terms` as a system.
fn pass<T: PairTerm<Fluid>>(
    terms: T,
) -> impl FnMut(InputQuery, Query<T::Out>, Res<Neighbours>, Res<Discretisation>) + Send + Sync + 'static {
    move |inputs: InputQuery,
          mut outs: Query<T::Out>,
          neighbours: Res<Neighbours>,
          disc: Res<Discretisation>| {
        let Some((x, v, vol, p, rho)) = single_table(inputs.contiguous_iter().expect("dense")) else {
            return;
        };
        let out = single_table(outs.contiguous_iter_mut().expect("dense")).expect("the same table");
        let input = FluidInput { x, v, vol, p, rho, kernel: disc.kernel };
        run_pass(&terms, &input, out, x.len(), &neighbours);
    }
}

/// Compiles the chain: the equation of state, then one pass of the terms.
pub struct Compile;

impl Then<Fluid> for Compile {
    fn then<T: PairTerm<Fluid>>(self, terms: T) -> Compiled {
        let terms_run = names(&terms);
        Compiled { system: (equation_of_state, pass(terms)).chain(), terms: terms_run }
    }
}

/// Sets [`DensityRate`] and [`Acceleration`] to what the terms before it summed: the last
/// term of a step's fluid pass.
pub struct Rates;

impl PairTerm<Fluid> for Rates {
    const NEEDS: Needs = Needs::NONE;
    type Sums = ();
    type Out = (&'static mut DensityRate, &'static mut Acceleration);

    fn add(&self, _: &mut (), _: usize, _: &FluidPair) {}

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
