//! Surface tension: the models ([`csf`], [`iif`]) and the choice of one ([`SurfaceTension`]);
//! what a model tells the schedule is the [`Model`] trait.

pub mod csf;
pub mod iif;
mod model;
pub mod surface_polygon;

pub use model::{Model, ModelTerms, NoSurfaceTension};

use serde::{Deserialize, Serialize};

/// The surface tension model: exactly one, chosen by name; `none` is explicit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum SurfaceTension {
    /// No surface tension force. A struct variant with no field, so that a field of
    /// another model given with it is an unknown field, not silently dropped.
    None {},
    /// The paper's modified continuum surface force (Eqs. 25-29).
    Csf(csf::CsfParams),
    /// Tartakovsky & Meakin's inter-particle interaction force (Eq. 35).
    Iif(iif::IifParams),
}

impl SurfaceTension {
    /// Whether the force is the tangent CSF delta's line tension, whose boundary polygon
    /// carries all of the Laplace pressure but the particles' share
    /// ([`crate::params::Numerics::laplace_pressure_in_particles`]); every other force leaves it all in them.
    pub fn has_boundary_polygon(&self) -> bool {
        matches!(self, Self::Csf(csf::CsfParams { delta: csf::CsfDelta::Tangents }))
    }
}
