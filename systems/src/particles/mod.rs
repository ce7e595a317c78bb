//! The particles: their components (one entity each) and the initial packings.

pub mod components;
pub mod packing;
