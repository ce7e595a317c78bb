//! The integration and validation tests, as modules of one test crate: linked once, not once a
//! file. Each module is named after the claims it checks.

mod bodies;
mod cli_outputs;
mod common;
mod determinism;
mod failure_detection;
mod initial_ring_geometry;
mod rayleigh_oscillation;
mod reference_run;
mod report;
mod rerun_recording;
mod scene_checks;
mod scene_fuzz;
mod scene_reference;
mod scene_walls;
mod scenes;
mod similarity;
mod slurm_sweep;
mod stabilisation;
mod static_droplet;
mod sweep;
mod sweep_tasks;
mod viscous_theory;
mod viscous_time_step;
mod vtk_output;
mod walls;
