//! Scene files: every shipped scenario runs, bad input is rejected with a named field, and an
//! unstable run fails with its reason and a non-zero exit code.

use crate::common;
use droplet::scene::Scene;
use std::process::Command;

#[test]
fn every_scenario_runs_a_few_steps() {
    let files = common::scene_files();
    assert!(files.len() >= 20, "scenarios: {files:?}");
    for path in files {
        // Shortened, as TrixiParticles re-runs its examples: the full runs are the report's.
        let (scene, text) = Scene::load(&path, &["run={steps: 20}".into()]).unwrap();
        assert!(text.starts_with('#'), "{} must open with a comment", path.display());
        let out = tempfile::tempdir().unwrap();
        let summary = droplet::run::run(&scene, out.path()).unwrap().summary;
        assert!(summary.completed(), "{}: {:?}", path.display(), summary.ending);
        assert_eq!(summary.steps, 20);
        for file in ["timeseries.csv", "summary.json"] {
            assert!(out.path().join(file).exists(), "{}: no {file}", path.display());
        }
        // summary.json names the terms that ran; the engine's scheduled_terms test checks
        // that they are only those the physics needs.
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap()).unwrap();
        let terms: Vec<&str> =
            json["terms"].as_array().unwrap().iter().map(|t| t.as_str().unwrap()).collect();
        // Continuity is the leapfrog's density; Verlet sums it from the positions instead.
        let leapfrog = scene.numerics.integrator == droplet_systems::params::Integrator::Leapfrog;
        let first =
            if leapfrog { &["continuity", "pressure_gradient"][..] } else { &["pressure_gradient"][..] };
        assert_eq!(terms[..first.len()], *first, "{}", path.display());
        let model = &scene.surface_tension;
        // The curvature only where the force reads it: the line tension does not.
        let curvature_force = matches!(model, droplet_systems::surface_tension::SurfaceTension::Csf(csf)
            if csf.delta != droplet_systems::surface_tension::csf::CsfDelta::Tangents);
        assert_eq!(terms.contains(&"curvature"), curvature_force, "{}: {terms:?}", path.display());
        let viscous = terms.iter().any(|t| t.ends_with("_viscosity"));
        assert_eq!(viscous, scene.fluid.viscosity > 0.0, "{}: {terms:?}", path.display());
    }
}

#[test]
fn unknown_key_is_rejected_with_its_name() {
    let text = droplet::scene::PAPER_SCENE.replace("  radius: 2.0e-3", "  radius: 2.0e-3\n  radiu: 1.0");
    let err = format!("{:#}", Scene::parse(&text, &[]).unwrap_err());
    assert!(err.contains("radiu"), "{err}");
    assert!(err.contains("line"), "the message should give the line: {err}");
    let err = format!(
        "{:#}",
        Scene::parse(droplet::scene::PAPER_SCENE, &["numerics.h_over_dxx=1".into()]).unwrap_err()
    );
    assert!(err.contains("h_over_dxx"), "{err}");
}

#[test]
fn unknown_model_is_rejected_with_the_choices() {
    let text = droplet::scene::PAPER_SCENE.replace("model: csf", "model: vof");
    let err = format!("{:#}", Scene::parse(&text, &[]).unwrap_err());
    assert!(err.contains("vof") && err.contains("csf") && err.contains("iif"), "{err}");
}

#[test]
fn unstable_run_stops_with_its_reason_and_exit_code_one() {
    let out = tempfile::tempdir().unwrap();
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/paper/static_csf_331.yaml");
    // A fixed step 20 times the acoustic limit h/(4 c_s) = 5e-6 s, allowed explicitly.
    let status = Command::new(env!("CARGO_BIN_EXE_droplet"))
        .args(["run", scene, "--set", "numerics.fixed_dt=1.0e-4", "--set", "numerics.allow_unstable_dt=true"])
        .arg("--out")
        .arg(out.path())
        .output()
        .unwrap();
    assert_eq!(status.status.code(), Some(1), "{}", String::from_utf8_lossy(&status.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["outcome"]["status"], "failed");
    assert_eq!(summary["outcome"]["class"], "diverged");
    let step = summary["outcome"]["step"].as_u64().unwrap();
    assert!(step > 0);
    assert!(
        summary["outcome"]["reason"].as_str().is_some_and(|r| r.contains("exceeds the limit")),
        "{summary}"
    );
    let series = std::fs::read_to_string(out.path().join("timeseries.csv")).unwrap();
    assert!(series.lines().count() >= 2, "the time series up to the failure is kept");
    // Only sound states are sampled: no NaN in the file, and no row at or after the failure.
    assert!(!series.to_lowercase().contains("nan"), "{series}");
    let last_step: u64 = series.lines().last().unwrap().split(',').nth(1).unwrap().parse().unwrap();
    assert!(last_step < step, "last row at step {last_step}, failure at {step}");
}

#[test]
fn bad_input_exits_with_code_two() {
    let status =
        Command::new(env!("CARGO_BIN_EXE_droplet")).args(["run", "no/such/scene.yaml"]).output().unwrap();
    assert_eq!(status.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&status.stderr).contains("no/such/scene.yaml"));
}
