//! The particles: their components (one entity each), the initial packings and the drops
//! they form.

pub mod components;
pub mod drops;
pub mod packing;
