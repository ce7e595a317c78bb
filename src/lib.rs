//! The `droplet` application: scenes, the run loop and its outputs, and the analysis of
//! SPEC.md section 4. The physics lives in the `droplet-systems` engine crate.

pub mod analysis;
pub mod bench;
pub mod charts;
pub mod heap;
pub mod output;
pub mod report;
pub mod rerun_log;
pub mod run;
pub mod scene;
pub mod sweep;
