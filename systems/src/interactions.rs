//! The pair pass of a step. Every pair term reads the same neighbours, so one loop over each
//! particle's candidates sums them all: continuity (Eq. 14), the pressure gradient and, for a
//! viscous fluid, the Morris viscosity of the momentum equation (Eq. 15), and, when the model
//! needs the free surface, its detection and normals (Eqs. 27, 28). The equation of state
//! (Eq. 3) runs first and gives p/rho^2 per particle. The loop takes the candidates in lanes
//! (see [`crate::lanes`]).

use crate::components::{
    Acceleration, Density, DensityRate, NearestNeighbour, Normal, Position, PositionDivergence, PressureTerm,
    SurfaceFlag, Velocity, Volume, single_table,
};
use crate::kernel::Wendland2D;
use crate::lanes::{LANES, total};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;

/// p = B ((rho/rho0)^7 - 1), Eq. 3, stored as p / rho^2.
pub fn equation_of_state(mut query: Query<(&Density, &mut PressureTerm)>, disc: Res<Discretisation>) {
    let Some((rho, mut term)) = single_table(query.contiguous_iter_mut().expect("dense")) else {
        return;
    };
    let fluid = &disc.fluid;
    term.par_iter_mut()
        .zip(rho.par_iter())
        .for_each(|(t, rho)| t.0 = fluid.pressure(rho.0) / (rho.0 * rho.0));
}

/// What the pair terms read.
struct Inputs<'a> {
    x: &'a [Position],
    v: &'a [Velocity],
    vol: &'a [Volume],
    p: &'a [PressureTerm],
    kernel: Wendland2D,
    support2: f64,
}

/// r_ij, v_ij (a component per array), p_j/rho_j^2 and V_j of up to LANES candidates j of i.
struct Lanes {
    r_ij: [[f64; LANES]; 2],
    v_ij: [[f64; LANES]; 2],
    p_j: [f64; LANES],
    vol_j: [f64; LANES],
}

impl Lanes {
    /// A lane left over holds a pair beyond the support, at rest, with p_j = V_j = 0: its
    /// kernel factor is zero, and so are all its terms.
    #[inline(always)]
    fn gather(i: usize, js: &[u32], inp: &Inputs) -> Self {
        let mut lanes = Self {
            r_ij: [[2.0 * inp.kernel.support(); LANES], [0.0; LANES]],
            v_ij: [[0.0; LANES]; 2],
            p_j: [0.0; LANES],
            vol_j: [0.0; LANES],
        };
        let (x_i, v_i) = (inp.x[i].0, inp.v[i].0);
        for (k, &j) in js.iter().enumerate() {
            let j = j as usize;
            let (r_ij, v_ij) = (x_i - inp.x[j].0, v_i - inp.v[j].0);
            (lanes.r_ij[0][k], lanes.r_ij[1][k]) = (r_ij.x, r_ij.y);
            (lanes.v_ij[0][k], lanes.v_ij[1][k]) = (v_ij.x, v_ij.y);
            lanes.p_j[k] = inp.p[j].0;
            lanes.vol_j[k] = inp.vol[j].0;
        }
        lanes
    }
}

/// Per-lane partial sums of the pair terms, a vector component per array.
struct LaneSums {
    density_rate: [f64; LANES],
    pressure: [[f64; LANES]; 2],
    viscous: [[f64; LANES]; 2],
    div_r: [f64; LANES],
    grad_c: [[f64; LANES]; 2],
    nearest2: [f64; LANES],
}

impl LaneSums {
    /// Adds the terms of the pairs in `lanes`: straight-line code over arrays, with no
    /// bounds check or branch, which the compiler turns into vector instructions.
    #[inline(always)]
    fn add<const VISCOUS: bool, const SURFACE: bool>(
        &mut self,
        p_i: f64,
        lanes: &Lanes,
        kernel: &Wendland2D,
    ) {
        let ([rx, ry], [vx, vy]) = (&lanes.r_ij, &lanes.v_ij);
        for k in 0..LANES {
            let r2 = rx[k] * rx[k] + ry[k] * ry[k];
            // Zero beyond the support, so a candidate there adds nothing to any sum.
            let f_ij = kernel.dw_dr_over_r(r2.sqrt());
            let (gx, gy) = (f_ij * rx[k], f_ij * ry[k]);
            self.nearest2[k] = if r2 < self.nearest2[k] { r2 } else { self.nearest2[k] };
            self.density_rate[k] += vx[k] * gx + vy[k] * gy;
            let f_p = f_ij * (p_i + lanes.p_j[k]);
            self.pressure[0][k] -= f_p * rx[k];
            self.pressure[1][k] -= f_p * ry[k];
            if VISCOUS {
                let f_v = f_ij * lanes.vol_j[k];
                self.viscous[0][k] += f_v * vx[k];
                self.viscous[1][k] += f_v * vy[k];
            }
            if SURFACE {
                let v_j = lanes.vol_j[k];
                self.div_r[k] -= v_j * (rx[k] * gx + ry[k] * gy);
                self.grad_c[0][k] += v_j * gx;
                self.grad_c[1][k] += v_j * gy;
            }
        }
    }
}

/// The sums of one particle over its neighbours.
struct PairSums {
    /// sum_j (v_i - v_j) . grad_i W_ij (Eq. 14, without m).
    density_rate: f64,
    /// -sum_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij (Eq. 15, without m).
    pressure: DVec2,
    /// sum_j V_j v_ij (1/r_ij) dW/dr (the Morris term of Eq. 15, without 2 mu / rho_i).
    viscous: DVec2,
    /// -sum_j V_j r_ij . grad_i W_ij (Eq. 27).
    div_r: f64,
    /// sum_j V_j grad_i W_ij, the colour gradient (Eq. 28).
    grad_c: DVec2,
    /// Distance to the nearest neighbour within the support; infinite with none.
    nearest: f64,
}

/// The sums of particle i over its neighbour candidates `row`.
#[inline(always)]
fn pair_sums<const VISCOUS: bool, const SURFACE: bool>(i: usize, row: &[u32], inp: &Inputs) -> PairSums {
    let mut lanes = LaneSums {
        density_rate: [0.0; LANES],
        pressure: [[0.0; LANES]; 2],
        viscous: [[0.0; LANES]; 2],
        div_r: [0.0; LANES],
        grad_c: [[0.0; LANES]; 2],
        nearest2: [inp.support2; LANES],
    };
    let p_i = inp.p[i].0;
    for js in row.chunks(LANES) {
        lanes.add::<VISCOUS, SURFACE>(p_i, &Lanes::gather(i, js, inp), &inp.kernel);
    }
    let vector = |[x, y]: &[[f64; LANES]; 2]| DVec2::new(total(x), total(y));
    let nearest2 = lanes.nearest2.into_iter().fold(inp.support2, f64::min);
    PairSums {
        density_rate: total(&lanes.density_rate),
        pressure: vector(&lanes.pressure),
        viscous: vector(&lanes.viscous),
        div_r: total(&lanes.div_r),
        grad_c: vector(&lanes.grad_c),
        nearest: if nearest2 < inp.support2 { nearest2.sqrt() } else { f64::INFINITY },
    }
}

type PassQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static Velocity,
        &'static Volume,
        &'static PressureTerm,
        &'static Density,
        &'static mut DensityRate,
        &'static mut Acceleration,
        &'static mut NearestNeighbour,
        &'static mut PositionDivergence,
        &'static mut SurfaceFlag,
        &'static mut Normal,
    ),
>;

/// Stage `Interactions`: sets [`DensityRate`] (Eq. 14), [`Acceleration`] without the surface
/// force (Eq. 15: a_i = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij, plus for VISCOUS
/// the Morris term sum_j m_j (mu_i + mu_j)/(rho_i rho_j) v_ij (1/r_ij) dW/dr) and
/// [`NearestNeighbour`]; for SURFACE also div r_i = -sum_j V_j r_ij . grad_i W_ij (about 2
/// inside), the flag div r_i <= threshold (Eq. 27) and on the surface the inward normal
/// n_i = grad c_i / |grad c_i| with grad c_i = sum_j V_j grad_i W_ij (Eq. 28), zero elsewhere.
pub fn interactions<const VISCOUS: bool, const SURFACE: bool>(
    mut query: PassQuery,
    neighbours: Res<Neighbours>,
    disc: Res<Discretisation>,
) {
    let Some((x, v, vol, p, rho, mut rate, mut acc, mut nearest, mut div, mut flag, mut normal)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let nb = &*neighbours;
    let kernel = disc.kernel;
    let inp = Inputs { x, v, vol, p, kernel, support2: kernel.support() * kernel.support() };
    let sums = |i: usize| pair_sums::<VISCOUS, SURFACE>(i, nb.of(i), &inp);
    let (m, two_mu) = (disc.mass, 2.0 * disc.fluid.viscosity);
    let write = |i: usize,
                 s: &PairSums,
                 rate: &mut DensityRate,
                 acc: &mut Acceleration,
                 nearest: &mut NearestNeighbour| {
        rate.0 = m * s.density_rate;
        acc.0 = m * s.pressure + (two_mu / rho[i].0) * s.viscous;
        nearest.0 = s.nearest;
    };
    let fluid = rate.par_iter_mut().zip(acc.par_iter_mut()).zip(nearest.par_iter_mut());
    if SURFACE {
        let threshold = disc.numerics.surface_threshold;
        fluid
            .zip(div.par_iter_mut())
            .zip(flag.par_iter_mut())
            .zip(normal.par_iter_mut())
            .enumerate()
            .for_each(|(i, (((((rate, acc), nearest), div), flag), normal))| {
                let s = sums(i);
                write(i, &s, rate, acc, nearest);
                div.0 = s.div_r;
                flag.0 = s.div_r <= threshold;
                normal.0 = if flag.0 { s.grad_c.normalize_or_zero() } else { DVec2::ZERO };
            });
    } else {
        fluid.enumerate().for_each(|(i, ((rate, acc), nearest))| write(i, &sums(i), rate, acc, nearest));
    }
}
