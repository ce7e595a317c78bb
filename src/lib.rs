//! The `droplet` application: the command line ([`cli`]), scenes ([`scene`]), the run loop
//! and its outputs ([`run`]), the analysis of docs/theory.md section 4 ([`analysis`]), the
//! validation report ([`report`]) against named [`targets`], sweeps ([`sweep`]), the
//! benchmark ([`bench`]), charts ([`charts`]) and the optional Rerun logging
//! ([`rerun_log`]). Report cases and sweep points share one job runner ([`jobs`]); files are
//! written whole ([`output`]) and CSV goes through serde ([`tables`]). The physics lives in
//! the `droplet-systems` engine crate.

pub mod analysis;
pub mod bench;
pub mod charts;
pub mod cli;
pub mod jobs;
pub mod output;
pub mod report;
pub mod rerun_log;
pub mod run;
pub mod scene;
pub mod sweep;
pub mod tables;
pub mod targets;
