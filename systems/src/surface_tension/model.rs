//! The [`Model`] trait: each surface tension model says which pair terms it adds to the fluid pass
//! (group 1) and which surface pass (group 2) it runs in the `SurfaceTension` stage; its
//! parameters live in its terms, so it inserts no resource of its own.

use crate::params::Discretisation;
use crate::terms::fluid::Fluid;
use crate::terms::{Compiled, PairTerm, Then};

/// A surface tension model.
pub trait Model {
    /// Appends the model's terms of the fluid pass to `terms` and goes on with `next`.
    fn fluid_terms<T: PairTerm<Fluid>>(
        &self,
        disc: &Discretisation,
        terms: T,
        next: impl Then<Fluid>,
    ) -> Compiled;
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
