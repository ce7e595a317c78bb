//! Pair terms and the passes that sum them, the way PySPH compiles a group of equations into
//! one loop: every term of a [`Group`] reads the same neighbours, so one loop over each
//! particle's candidates, taken in lanes (see [`crate::pairs::lanes`]), sums them all.
//!
//! A term is one module named after its physics (with its equation numbers): per-lane partial
//! sums, an `add` of [`LANES`] pairs i, j at once into them (arithmetic on [`Scalar`] and
//! [`Vector`], written as for one pair), and a `write` per particle that stores its own
//! components or hands a rate on to the terms after it through the group's results. The pass
//! gathers [`LANES`] candidates with their kernel (r_ij^2, r_ij and F_ij), then every term adds
//! them. A tuple of terms is a term, so a pass is generic over the tuple and the compiler fuses
//! the terms into one loop; an optional term is an [`Optional`] in the chain that builds the
//! tuple, not a match arm.
//!
//! Groups: [`fluid`] (group 1) reads particle state only; [`surface`] (group 2) reads the
//! free surface that group 1 found.

pub mod continuity;
pub mod curvature;
pub mod density_diffusion;
pub mod fluid;
pub mod free_surface;
pub mod monaghan_cleary_viscosity;
pub mod morris_viscosity;
pub mod nearest_pair;
pub mod pressure_gradient;
pub mod shifting;
pub mod surface;
pub mod tensile_control;

pub use crate::pairs::lanes::{Scalar, Vector};

use crate::pairs::lanes::LANES;
use crate::pairs::neighbours::Neighbours;
use bevy_ecs::prelude::*;
use bevy_ecs::query::ContiguousQueryData;
use bevy_ecs::schedule::ScheduleConfigs;
use bevy_ecs::system::ScheduleSystem;
use rayon::prelude::*;

/// A set of pair terms that share one loop over each particle's neighbour candidates.
pub trait Group: 'static {
    /// The particle data the group's terms read, as slices over all particles.
    type Input<'a>: Sync;
    /// Up to [`LANES`] candidates j of a particle i, a pair i, j per lane, with the kernel and
    /// what the terms read of i: gathered once for all the terms.
    type Pair;
    /// What the terms of one particle hand on to the terms after them.
    type Results: Default;
    /// Gathers the candidates `js` of i, reading only what `needs` asks for.
    fn gather(input: &Self::Input<'_>, needs: Needs, i: usize, js: &[u32]) -> Self::Pair;
    /// Whether particle i has pairs in this group; the terms of the others only write.
    fn active(input: &Self::Input<'_>, i: usize) -> bool;
}

/// Candidate data a term reads beyond r_ij and the kernel: the gather loads only these.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    pub velocity: bool,
    pub pressure: bool,
    pub volume: bool,
    pub density: bool,
}

impl Needs {
    pub const NONE: Self = Self { velocity: false, pressure: false, volume: false, density: false };

    pub const fn and(self, other: Self) -> Self {
        Self {
            velocity: self.velocity || other.velocity,
            pressure: self.pressure || other.pressure,
            volume: self.volume || other.volume,
            density: self.density || other.density,
        }
    }
}

/// The per-particle rows of the components a term stores: `&'static mut C`, a tuple of such,
/// or `()` for none. Two terms of one pass that store the same component make the pass's
/// query conflict, which the schedule rejects when it is built.
pub trait Stored: ContiguousQueryData + 'static {
    type Row<'w>: Send;
    /// The rows of the first `n` particles (the fluid's), in table order, for a parallel loop.
    fn rows<'w, 's>(
        columns: Self::Contiguous<'w, 's>,
        n: usize,
    ) -> impl IndexedParallelIterator<Item = Self::Row<'w>>;
}

impl<C: Component<Mutability = bevy_ecs::component::Mutable> + Send + Sync> Stored for &'static mut C {
    type Row<'w> = &'w mut C;
    fn rows<'w, 's>(
        column: Self::Contiguous<'w, 's>,
        n: usize,
    ) -> impl IndexedParallelIterator<Item = &'w mut C> {
        // No system reads change ticks: writing them per step would cost a pass over memory.
        ContiguousMut::bypass_change_detection_split(column).0[..n].par_iter_mut()
    }
}

impl Stored for () {
    type Row<'w> = ();
    fn rows<'w, 's>(_: Self::Contiguous<'w, 's>, n: usize) -> impl IndexedParallelIterator<Item = ()> {
        rayon::iter::repeat_n((), n)
    }
}

impl<A: Stored, B: Stored> Stored for (A, B) {
    type Row<'w> = (A::Row<'w>, B::Row<'w>);
    fn rows<'w, 's>(
        (a, b): Self::Contiguous<'w, 's>,
        n: usize,
    ) -> impl IndexedParallelIterator<Item = Self::Row<'w>> {
        A::rows(a, n).zip(B::rows(b, n))
    }
}

/// One physical term of a pair pass in group `G`, or a tuple of them.
pub trait PairTerm<G: Group>: Send + Sync + 'static {
    /// Candidate data the term reads.
    const NEEDS: Needs;
    /// Per-lane partial sums of one particle.
    type Sums: Copy + Default;
    /// The components the term stores per particle.
    type Out: Stored;
    /// The sums before any pair: zero unless the term says otherwise.
    fn start(&self, _input: &G::Input<'_>, _i: usize) -> Self::Sums {
        Self::Sums::default()
    }
    /// Adds the pairs i, j of the lanes to `sums`: straight-line code, no branch or library call.
    fn add(&self, sums: &mut Self::Sums, pairs: &G::Pair);
    /// Stores what the sums give for particle i, or adds it to `results` for a later term.
    fn write(
        &self,
        input: &G::Input<'_>,
        i: usize,
        sums: &Self::Sums,
        out: <Self::Out as Stored>::Row<'_>,
        results: &mut G::Results,
    );
    /// The names of the terms, in order, as summary.json lists them.
    fn names(&self, names: &mut Vec<&'static str>);
}

/// No term: the start of every chain.
impl<G: Group> PairTerm<G> for () {
    const NEEDS: Needs = Needs::NONE;
    type Sums = ();
    type Out = ();
    fn add(&self, _: &mut (), _: &G::Pair) {}
    fn write(&self, _: &G::Input<'_>, _: usize, _: &(), _: (), _: &mut G::Results) {}
    fn names(&self, _: &mut Vec<&'static str>) {}
}

/// Terms in order: `A`'s then `B`'s, in one loop; `B` writes after `A` and may read what
/// `A` left in the results.
impl<G: Group, A: PairTerm<G>, B: PairTerm<G>> PairTerm<G> for (A, B) {
    const NEEDS: Needs = A::NEEDS.and(B::NEEDS);
    type Sums = (A::Sums, B::Sums);
    type Out = (A::Out, B::Out);

    #[inline(always)]
    fn start(&self, input: &G::Input<'_>, i: usize) -> Self::Sums {
        (self.0.start(input, i), self.1.start(input, i))
    }

    #[inline(always)]
    fn add(&self, sums: &mut Self::Sums, pairs: &G::Pair) {
        self.0.add(&mut sums.0, pairs);
        self.1.add(&mut sums.1, pairs);
    }

    #[inline(always)]
    fn write(
        &self,
        input: &G::Input<'_>,
        i: usize,
        sums: &Self::Sums,
        (a, b): <Self::Out as Stored>::Row<'_>,
        results: &mut G::Results,
    ) {
        self.0.write(input, i, &sums.0, a, results);
        self.1.write(input, i, &sums.1, b, results);
    }

    fn names(&self, names: &mut Vec<&'static str>) {
        self.0.names(names);
        self.1.names(names);
    }
}

/// The pass of `terms` over the first `n` particles (the fluid's; their candidates may be wall
/// particles): for each particle, its candidates in lanes, then the writes in term order.
fn run_pass<G: Group, T: PairTerm<G>>(
    terms: &T,
    input: &G::Input<'_>,
    out: <T::Out as ContiguousQueryData>::Contiguous<'_, '_>,
    n: usize,
    neighbours: &Neighbours,
) {
    T::Out::rows(out, n).enumerate().for_each(|(i, row)| {
        let mut sums = terms.start(input, i);
        if G::active(input, i) {
            for js in neighbours.of(i).chunks(LANES) {
                terms.add(&mut sums, &G::gather(input, T::NEEDS, i, js));
            }
        }
        terms.write(input, i, &sums, row, &mut G::Results::default());
    });
}

/// A compiled pass: its system and the names of its terms.
pub struct Compiled {
    pub system: ScheduleConfigs<ScheduleSystem>,
    pub terms: Vec<&'static str>,
}

/// The names of `terms`, in order.
fn names<G: Group>(terms: &impl PairTerm<G>) -> Vec<&'static str> {
    let mut names = Vec::new();
    terms.names(&mut names);
    names
}

/// The rest of a pass's construction, given the terms chosen so far.
pub trait Then<G: Group> {
    fn then<T: PairTerm<G>>(self, terms: T) -> Compiled;
}

/// Appends `term` when there is one, then goes on with `next`.
pub struct Optional<P, K> {
    pub term: Option<P>,
    pub next: K,
}

impl<G: Group, P: PairTerm<G>, K: Then<G>> Then<G> for Optional<P, K> {
    fn then<T: PairTerm<G>>(self, terms: T) -> Compiled {
        match self.term {
            Some(term) => self.next.then((terms, term)),
            None => self.next.then(terms),
        }
    }
}

/// W(r_ij) of the lanes `r_ij`, as [`crate::kernel::Wendland2D::w`] (Eq. 13).
#[inline(always)]
pub fn kernel_w_lanes(r_ij: &Vector, kernel: crate::kernel::Wendland2D) -> Scalar {
    kernel_w_and_t_lanes(r_ij, kernel).0
}

/// W(r_ij) of the lanes `r_ij` and the t = max(1 - r/(3h), 0) it is made of (F_ij = c t^3).
#[inline(always)]
pub fn kernel_w_and_t_lanes(r_ij: &Vector, kernel: crate::kernel::Wendland2D) -> (Scalar, Scalar) {
    let (w0, inv_support) = kernel.w_constants();
    let s = r_ij.dot(*r_ij).sqrt() * inv_support;
    let t = (1.0 - s).max(Scalar::ZERO);
    let t2 = t * t;
    (w0 * t2 * t2 * (1.0 + 4.0 * s), t)
}

/// r_ij^2, r_ij and F_ij = (1/r) dW/dr of the lanes `r_ij`: F = c max(1 - r/(3h), 0)^3, as
/// [`crate::kernel::Wendland2D::dw_dr_over_r`].
#[inline(always)]
pub fn kernel_lanes(r_ij: &Vector, kernel: crate::kernel::Wendland2D) -> (Scalar, Scalar, Scalar) {
    let r2 = r_ij.dot(*r_ij);
    let r = r2.sqrt();
    let (c, inv_support) = kernel.factor_constants();
    let t = (1.0 - r * inv_support).max(Scalar::ZERO);
    (r2, r, c * t * t * t)
}
