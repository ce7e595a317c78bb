//! What every pair loop stands on: the Wendland kernel, the SIMD lanes of four pairs and the
//! neighbour grid that lists the pairs.

pub mod kernel;
pub mod lanes;
pub mod neighbours;
