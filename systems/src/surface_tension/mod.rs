//! Surface tension: the models ([`csf`], [`iif`]) and the choice of one ([`SurfaceTension`]);
//! what a model tells the schedule is the [`Model`] trait.

pub mod csf;
pub mod iif;
mod model;
pub mod surface_polygon;

pub use model::{Model, ModelTerms, NoSurfaceTension, WithModel};

use model::AsDyn;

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
    /// Calls `what` with the chosen model: the one match over the models.
    pub fn apply<'a, W: WithModel<'a>>(&'a self, what: W) -> W::Output {
        match self {
            Self::None {} => what.with(&NoSurfaceTension),
            Self::Csf(params) => what.with(params),
            Self::Iif(params) => what.with(params),
        }
    }

    /// The chosen model: its label, checks and what it adds to a step ([`Model`]).
    pub fn model(&self) -> &dyn Model {
        self.apply(AsDyn)
    }

    /// The model's name in tables, charts and CSV rows ([`Model::label`]).
    pub fn label(&self) -> &'static str {
        self.model().label()
    }

    /// Whether the force is the tangent CSF delta's line tension ([`Model::has_boundary_polygon`]).
    pub fn has_boundary_polygon(&self) -> bool {
        self.model().has_boundary_polygon()
    }
}
