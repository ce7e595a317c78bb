//! The [`Model`] trait: each surface tension model says which pair terms it adds to the fluid pass
//! (group 1) and which surface pass (group 2) it runs in the `SurfaceTension` stage; its
//! parameters live in its terms, so it inserts no resource of its own.

use crate::params::Discretisation;
use crate::particles::drops::DropRules;
use crate::terms::fluid::Fluid;
use crate::terms::{Compiled, PairTerm, Then};

/// A surface tension model: its name, its parameters' checks, the terms and passes it adds
/// to a step. [`super::SurfaceTension`] is the one place that lists the models.
pub trait Model {
    /// The model's name in tables, charts and CSV rows: "CSF", "IIF", ...
    fn label(&self) -> &'static str;
    /// The model's parameters that must be positive, for a scene loader to check: the field
    /// under `surface_tension`, its value and its unit.
    fn positive_parameters(&self) -> Vec<(&'static str, f64, &'static str)> {
        Vec::new()
    }
    /// Whether the model's boundary polygon carries the drop's Laplace pressure but the
    /// particles' share ([`crate::params::Numerics::laplace_pressure_in_particles`]); every
    /// other model leaves it all in the particles.
    fn has_boundary_polygon(&self) -> bool {
        false
    }
    /// How much of each drop's Laplace pressure stays in its particles' pressure term (the
    /// rest its boundary polygon carries, [`crate::particles::drops::Drops::background`]) and
    /// each drop's delta of the density diffusion. All of the pressure and the scene's delta
    /// (none unset) unless the model carries a polygon.
    fn drop_rules(&self, disc: &Discretisation) -> DropRules {
        DropRules::scene(&disc.numerics)
    }
    /// Appends the model's terms of the fluid pass to `terms` and goes on with `next`.
    fn fluid_terms<T: PairTerm<Fluid>>(
        &self,
        disc: &Discretisation,
        terms: T,
        next: impl Then<Fluid>,
    ) -> Compiled
    where
        Self: Sized;
    /// The model's pass over the free surface, if it has one.
    fn surface_pass(&self, disc: &Discretisation) -> Option<Compiled>;
    /// Whether the model's fluid terms include free_surface (the sums shifting reads).
    fn finds_free_surface(&self) -> bool {
        false
    }
}

/// No surface tension: no term of its own.
pub struct NoSurfaceTension;

impl Model for NoSurfaceTension {
    fn label(&self) -> &'static str {
        "none"
    }

    fn fluid_terms<T: PairTerm<Fluid>>(
        &self,
        _: &Discretisation,
        terms: T,
        next: impl Then<Fluid>,
    ) -> Compiled {
        next.then(terms)
    }

    fn surface_pass(&self, _: &Discretisation) -> Option<Compiled> {
        None
    }
}

/// Something done with the chosen model, whichever it is: [`super::SurfaceTension::apply`]
/// calls [`WithModel::with`] with it (building its step schedule, say).
pub trait WithModel<'a> {
    type Output;
    fn with<M: Model + 'a>(self, model: &'a M) -> Self::Output;
}

/// The chosen model as a trait object: what [`super::SurfaceTension::model`] returns.
pub(super) struct AsDyn;

impl<'a> WithModel<'a> for AsDyn {
    type Output = &'a dyn Model;
    fn with<M: Model + 'a>(self, model: &'a M) -> &'a dyn Model {
        model
    }
}

/// Hands the terms chosen so far to `model`, which appends its own and goes on with `next`.
pub struct ModelTerms<'a, M, K> {
    pub model: &'a M,
    pub disc: &'a Discretisation,
    pub next: K,
}

impl<M: Model, K: Then<Fluid>> Then<Fluid> for ModelTerms<'_, M, K> {
    fn then<T: PairTerm<Fluid>>(self, terms: T) -> Compiled {
        self.model.fluid_terms(self.disc, terms, self.next)
    }
}
