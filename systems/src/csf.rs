//! The paper's modified continuum surface force (Eq. 25) on surface particles:
//! a_i = sigma kappa_i n_i l_i / m_i, where l_i is the length of free surface that particle i
//! carries. The paper's delta = 1/Δs makes l_i = V_i/Δs; SPEC.md section 7 shows that this
//! drifts on a stretched droplet, and the surface-spacing form measures l_i instead.

use crate::components::{Acceleration, Curvature, Density, Normal, Position, SurfaceFlag, single_table};
use crate::neighbours::Neighbours;
use crate::params::Discretisation;
use bevy_ecs::prelude::*;
use glam::DVec2;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// How the surface delta function of Eq. 25 is discretised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CsfDelta {
    /// delta = 1/Δs as the paper writes it: l_i = V_i / Δs.
    Literal,
    /// l_i = half the distance between the nearest surface neighbour on each side of i along
    /// its tangent (SPEC.md section 7).
    SurfaceSpacing,
}

/// Parameters of the CSF model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CsfParams {
    pub delta: CsfDelta,
}

/// The systems of the CSF model, inside the `SurfaceTension` stage.
#[derive(SystemSet, Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CsfSystems;

type CsfQuery<'w, 's> = Query<
    'w,
    's,
    (
        &'static Position,
        &'static Density,
        &'static SurfaceFlag,
        &'static Normal,
        &'static Curvature,
        &'static mut Acceleration,
    ),
>;

/// What a line-element rule may read of the particles.
struct SurfaceView<'a> {
    x: &'a [Position],
    rho: &'a [Density],
    flag: &'a [SurfaceFlag],
    normal: &'a [Normal],
    neighbours: &'a Neighbours,
    /// (3h)^2: the candidates beyond the support are not neighbours.
    support2: f64,
}

/// Adds sigma kappa_i n_i l_i / m to the acceleration of every surface particle, with l_i
/// from `line_element`.
fn add_csf(
    mut query: CsfQuery,
    neighbours: &Neighbours,
    disc: &Discretisation,
    line_element: impl Fn(usize, &SurfaceView) -> f64 + Sync,
) {
    let Some((x, rho, flag, normal, kappa, mut acc)) =
        single_table(query.contiguous_iter_mut().expect("dense"))
    else {
        return;
    };
    let support2 = disc.kernel.support() * disc.kernel.support();
    let view = SurfaceView { x, rho, flag, normal, neighbours, support2 };
    let sigma_over_m = disc.fluid.surface_tension / disc.mass;
    acc.par_iter_mut().enumerate().for_each(|(i, out)| {
        if flag[i].0 {
            out.0 += sigma_over_m * kappa[i].0 * line_element(i, &view) * normal[i].0;
        }
    });
}

/// CSF with delta = 1/Δs (Eq. 25 as written): a_i = sigma kappa_i n_i / (rho_i Δs).
pub fn csf_force_literal(query: CsfQuery, neighbours: Res<Neighbours>, disc: Res<Discretisation>) {
    let (m, dx) = (disc.mass, disc.spacing);
    add_csf(query, &neighbours, &disc, |i, s| m / (s.rho[i].0 * dx));
}

/// CSF with the surface length measured from the surface neighbours (SPEC.md section 7).
pub fn csf_force_surface_spacing(query: CsfQuery, neighbours: Res<Neighbours>, disc: Res<Discretisation>) {
    add_csf(query, &neighbours, &disc, surface_spacing);
}

/// Half the distance between the nearest surface neighbours of i on either side of its
/// tangent; the distance to the one side found when the other is empty; 0 for an isolated
/// surface particle.
fn surface_spacing(i: usize, s: &SurfaceView) -> f64 {
    let (x, flag) = (s.x, s.flag);
    let tangent = s.normal[i].0.perp();
    let (mut ahead, mut behind) = ((f64::INFINITY, DVec2::ZERO), (f64::INFINITY, DVec2::ZERO));
    for &j in s.neighbours.of(i) {
        let j = j as usize;
        let d = x[j].0 - x[i].0;
        let r2 = d.length_squared();
        if !flag[j].0 || r2 >= s.support2 {
            continue;
        }
        let side = if d.dot(tangent) >= 0.0 { &mut ahead } else { &mut behind };
        if r2 < side.0 {
            *side = (r2, x[j].0);
        }
    }
    match (ahead.0.is_finite(), behind.0.is_finite()) {
        (true, true) => 0.5 * (ahead.1 - behind.1).length(),
        (true, false) => ahead.0.sqrt(),
        (false, true) => behind.0.sqrt(),
        (false, false) => 0.0,
    }
}
