//! The integration and validation tests, as modules of one test crate: linked once, not once a
//! file. Each module is named after the claims it checks.

mod common;
mod conservation_properties;
mod custom_term;
mod density_sums;
mod kernel_moments;
mod kernel_properties;
mod lanes;
mod line_tension;
mod linear_modes;
mod neighbour_properties;
mod neighbour_search;
mod packing;
mod sample_schedule;
mod scheduled_terms;
mod verlet_energy;
