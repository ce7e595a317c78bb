//! The integration and validation tests, as modules of one test crate: linked once, not once a
//! file. Each module is named after the claims it checks.

mod common;
mod conservation_properties;
mod custom_term;
mod kernel_properties;
mod line_tension;
mod linear_modes;
mod neighbour_properties;
mod scheduled_terms;
mod verlet_energy;
