//! What every pair loop stands on: the SIMD lanes of four pairs and the neighbour grid that
//! lists the pairs (the kernel they evaluate is [`crate::kernel`], below the parameters).

pub mod lanes;
pub mod neighbours;
