//! Bad scenes are rejected before anything runs: unknown keys, wrong types, missing fields
//! and non-physical values, each with the field, where its value came from (line and column
//! of the text, or the `--set` that gave it), the value and what is allowed.

use droplet::scene::{MAX_BYTES, Origin, PAPER_SCENE, Problem, Scene, SceneError, check_text};
use droplet_systems::surface_tension::SurfaceTension;
use droplet_systems::surface_tension::csf::CsfDelta;

/// The default scene (oscillating, CSF): it has every section, numerics included.
const SCENE: &str = PAPER_SCENE;
const IIF: &str = include_str!("../../scenarios/paper/static_iif_331.yaml");

pub(crate) fn rejection(text: &str, overrides: &[&str]) -> SceneError {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let err = Scene::parse(text, &overrides).expect_err("the scene must be rejected");
    err.downcast_ref::<SceneError>().cloned().unwrap_or_else(|| panic!("not a SceneError: {err:#}"))
}

/// `text` with the first `from` replaced by `to`, which must be there.
pub(crate) fn edit(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "{from:?} is not in the scene");
    text.replacen(from, to, 1)
}

/// Line and column (from 1) of `value` inside the first line that contains `line`.
fn position(text: &str, line: &str, value: &str) -> Origin {
    let (index, l) = text.lines().enumerate().find(|(_, l)| l.contains(line)).expect("line in text");
    let column = l.find(line).unwrap() + line.find(value).expect("value in line") + 1;
    Origin::Text { line: index + 1, column }
}

/// Replaces `key: old` by `key: new` (keeping indentation) and checks that the rejection
/// names `field`, the new value's position and the value as shown, and says what is allowed.
pub(crate) fn check_value(text: &str, key_and_old: &str, new: &str, field: &str, shown: &str, allowed: &str) {
    let key = key_and_old.split(':').next().unwrap();
    let replacement = format!("{key}: {new}");
    let edited = edit(text, key_and_old, &replacement);
    let e = rejection(&edited, &[]);
    assert_eq!(e.field, field, "{e}");
    assert_eq!(e.origin, position(&edited, &replacement, new), "{e}");
    match &e.problem {
        Problem::Value { value, allowed: a } => {
            assert_eq!(value, shown, "{e}");
            assert!(a.contains(allowed), "{e}: expected the range {allowed:?}");
        }
        other => panic!("{field}: not a value problem: {other:?}"),
    }
}

#[test]
fn non_physical_geometry_is_rejected_with_field_position_value_and_range() {
    let r = "radius: 2.0e-3";
    check_value(SCENE, r, "-2.0e-3", "geometry.radius", "-0.002", "(0, inf) m");
    check_value(SCENE, r, "0", "geometry.radius", "0", "(0, inf) m");
    check_value(SCENE, r, ".nan", "geometry.radius", "NaN", "(0, inf) m");
    check_value(SCENE, r, ".inf", "geometry.radius", "inf", "(0, inf) m");
    let s = "spacing: 1.0e-4";
    check_value(SCENE, s, "0.0", "geometry.spacing", "0", "(0, inf) m");
    check_value(SCENE, s, "3.0e-3", "geometry.spacing", "0.003", "below geometry.radius = 0.002 m");
    check_value(SCENE, s, "2.0e-3", "geometry.spacing", "0.002", "below geometry.radius");
    check_value(SCENE, s, "3.0e-4", "geometry.spacing", "0.0003", "whole number");
    check_value(SCENE, s, "1.0e-7", "geometry.spacing", "0.0000001", "at most 1e7 are allowed");
    let t = "stretch_theta: 1.7278759594743862";
    check_value(SCENE, t, "0", "geometry.stretch_theta", "0", "(0, pi) rad");
    check_value(SCENE, t, "-1", "geometry.stretch_theta", "-1", "(0, pi) rad");
    check_value(SCENE, t, "3.141592653589793", "geometry.stretch_theta", "3.141592653589793", "(0, pi) rad");
    check_value(SCENE, t, "4", "geometry.stretch_theta", "4", "(0, pi) rad");
    // Inside (0, pi) but stretched beyond an escape box the scene sets: the run would fail at
    // once. With no box (the default) such a stretch is a scene like any other.
    let boxed = edit(SCENE, "  h_over_dx: 1.0", "  h_over_dx: 1.0\n  escape_radii: 4.0");
    check_value(&boxed, t, "0.01", "geometry.stretch_theta", "0.01", "inside the escape box");
    assert!(Scene::parse(&edit(SCENE, t, "stretch_theta: 0.01"), &[]).is_ok());
}

#[test]
fn non_physical_fluid_is_rejected_with_field_position_value_and_range() {
    check_value(SCENE, "density: 1000.0", "0", "fluid.density", "0", "(0, inf) kg/m^3");
    check_value(SCENE, "density: 1000.0", "-1000", "fluid.density", "-1000", "(0, inf) kg/m^3");
    check_value(SCENE, "viscosity: 1.0e-3", "-1.0e-3", "fluid.viscosity", "-0.001", "[0, inf) Pa s");
    check_value(SCENE, "surface_tension: 0.0728", "0", "fluid.surface_tension", "0", "(0, inf) N/m");
    check_value(SCENE, "surface_tension: 0.0728", "-0.07", "fluid.surface_tension", "-0.07", "(0, inf) N/m");
    check_value(SCENE, "sound_speed: 5.0", "0", "fluid.sound_speed", "0", "(0, inf) m/s");
    check_value(SCENE, "sound_speed: 5.0", "-.inf", "fluid.sound_speed", "-inf", "(0, inf) m/s");
    check_value(IIF, "strength: 0.0274", "-0.01", "surface_tension.strength", "-0.01", "(0, inf) N/m");
}

#[test]
fn non_physical_numerics_run_and_output_are_rejected() {
    let h = "h_over_dx: 1.0";
    check_value(SCENE, h, "0.4", "numerics.h_over_dx", "0.4", "[0.5, 3]");
    check_value(SCENE, h, "3.5", "numerics.h_over_dx", "3.5", "[0.5, 3]");
    let numerics = |line: &str| edit(SCENE, "  h_over_dx: 1.0", &format!("  h_over_dx: 1.0\n  {line}"));
    for (line, new, field, shown, allowed) in [
        ("surface_threshold: 1.5", "2.0", "numerics.surface_threshold", "2", "(0, 2)"),
        ("dt_safety: 0.25", "0", "numerics.dt_safety", "0", "(0, 1]"),
        ("dt_safety: 0.25", "1.5", "numerics.dt_safety", "1.5", "(0, 1]"),
        ("euler_interval: 50", "0", "numerics.euler_interval", "0", ">= 1"),
        ("density_limit: 0.1", "0", "numerics.density_limit", "0", "(0, 1]"),
        ("clump_fraction: 0.2", "1.0", "numerics.clump_fraction", "1", "[0, 1)"),
        ("escape_radii: 4.0", "1.0", "numerics.escape_radii", "1", "(1, 10] R"),
        ("escape_radii: 4.0", "100", "numerics.escape_radii", "100", "(1, 10] R"),
        ("fixed_dt: 1.0e-6", "-1.0e-6", "numerics.fixed_dt", "-0.000001", "(0, inf) s"),
        (
            "laplace_pressure_in_particles: 0.2",
            "1.5",
            "numerics.laplace_pressure_in_particles",
            "1.5",
            "[0, 1]",
        ),
    ] {
        check_value(&numerics(line), line, new, field, shown, allowed);
    }
    check_value(SCENE, "end_time: 0.095", "0", "run.end_time", "0", "(0, inf) s");
    check_value(SCENE, "end_time: 0.095", ".nan", "run.end_time", "NaN", "(0, inf) s");
    check_value(&edit(SCENE, "end_time: 0.095", "steps: 10"), "steps: 10", "0", "run.steps", "0", ">= 1");
    check_value(SCENE, "sample_interval: 1.0e-4", "0", "output.sample_interval", "0", "(0, inf) s");
    let snapshots =
        edit(SCENE, "  sample_interval: 1.0e-4", "  sample_interval: 1.0e-4\n  snapshot_times: [0.0, -1]");
    let e = rejection(&snapshots, &[]);
    assert_eq!(e.field, "output.snapshot_times[1]", "{e}");
    assert_eq!(e.origin, position(&snapshots, "snapshot_times: [0.0, -1]", "-1"), "{e}");
}

#[test]
fn fixed_dt_above_the_stability_limit_needs_the_explicit_override() {
    let scene = Scene::parse(SCENE, &[]).unwrap();
    // h = Δs = 1e-4 m, c_s = 5 m/s: the acoustic limit h/(4 c_s) = 5e-6 s is the smallest.
    let limit = scene.stability_limit();
    assert!((limit - 5.0e-6).abs() < 1e-18, "{limit}");
    Scene::parse(SCENE, &[format!("numerics.fixed_dt={limit:e}")]).unwrap();
    let above = format!("numerics.fixed_dt={:e}", 1.01 * limit);
    let e = rejection(SCENE, &[&above]);
    assert_eq!(e.field, "numerics.fixed_dt");
    assert_eq!(e.origin, Origin::Set(above.clone()));
    assert!(e.to_string().contains("stability limit 5.0000e-6 s"), "{e}");
    assert!(e.to_string().contains("numerics.allow_unstable_dt"), "{e}");
    let allowed = Scene::parse(SCENE, &[above, "numerics.allow_unstable_dt=true".into()]).unwrap();
    assert!(allowed.numerics.allow_unstable_dt);
}

#[test]
fn the_ranges_include_their_closed_ends() {
    for o in [
        "numerics.h_over_dx=0.5",
        "numerics.h_over_dx=3",
        "numerics.dt_safety=1",
        "numerics.clump_fraction=0",
        "numerics.density_limit=1",
        "numerics.escape_radii=10",
        "fluid.viscosity=0",
        "output.snapshot_times=[0]",
    ] {
        Scene::parse(SCENE, &[o.into()]).unwrap_or_else(|e| panic!("{o}: {e:#}"));
    }
}

#[test]
fn the_message_names_field_position_value_and_range() {
    let text = edit(SCENE, "sound_speed: 5.0", "sound_speed: -5.0");
    let message = rejection(&text, &[]).to_string();
    assert_eq!(
        message,
        "fluid.sound_speed = -5 at line 17, column 16: must be a finite number in (0, inf) m/s"
    );
    let message = rejection(SCENE, &["fluid.viscosity=-1"]).to_string();
    assert_eq!(
        message,
        "fluid.viscosity = -1 from --set fluid.viscosity=-1: must be a finite number in [0, inf) Pa s"
    );
}

#[test]
fn unknown_keys_wrong_types_and_missing_fields_name_field_and_position() {
    let text = edit(SCENE, "  radius: 2.0e-3", "  radius: 2.0e-3\n  radiu: 1.0");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "geometry.radiu");
    assert_eq!(e.origin, position(&text, "radiu: 1.0", "1.0"));
    assert!(e.to_string().contains("unknown field `radiu`, expected one of `radius`"), "{e}");

    let text = edit(SCENE, "density: 1000.0", "density: heavy");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "fluid.density");
    assert_eq!(e.origin, position(&text, "density: heavy", "heavy"));
    assert!(e.to_string().contains("invalid type: string \"heavy\", expected f64"), "{e}");

    let text = edit(SCENE, "  surface_tension: 0.0728", "");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "fluid.surface_tension");
    assert!(matches!(e.origin, Origin::Text { .. }), "{e}");
    assert!(e.to_string().contains("missing field `surface_tension`"), "{e}");

    // Inside the tagged model section the parser's position is the section's.
    let text = edit(SCENE, "  delta: surface_spacing", "  delta: surface_spacing\n  colour: 3");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "surface_tension");
    assert_eq!(e.origin, position(&text, "model: csf", "model"));
    assert!(e.to_string().contains("unknown field `colour`"), "{e}");

    let e = rejection(&edit(SCENE, "end_time: 0.095", "end_time: 0.095\n  steps: 10"), &[]);
    assert_eq!(e.field, "run");
    assert!(e.to_string().contains("exactly one of end_time (s) and steps"), "{e}");

    let e = rejection("", &[]);
    assert!(e.to_string().contains("missing field `geometry`"), "{e}");
    let e = rejection("geometry: [1, 2\n", &[]);
    assert!(matches!(e.origin, Origin::Text { line: 1, .. }), "{e}");
}

#[test]
fn set_overrides_go_through_the_same_checks_and_say_where_they_came_from() {
    for (set, field) in [
        ("fluid.density=-1", "fluid.density"),
        ("fluid.colour=3", "fluid.colour"),
        ("fluid.density=heavy", "fluid.density"),
        ("geometry.spacing=3e-4", "geometry.spacing"),
        ("numerics.h_over_dx=.nan", "numerics.h_over_dx"),
        ("surface_tension={model: iif, strength: abc}", "surface_tension"),
        ("surface_tension={model: iif}", "surface_tension.strength"),
        ("surface_tension={model: vof}", "surface_tension.model"),
        ("run={steps: 0}", "run.steps"),
        ("output.snapshot_times=[-1]", "output.snapshot_times[0]"),
    ] {
        let e = rejection(SCENE, &[set]);
        assert_eq!(e.field, field, "--set {set}: {e}");
        assert_eq!(e.origin, Origin::Set(set.into()), "--set {set}: {e}");
    }
    // A bad value in the text is still placed in the text when an override is given.
    let text = edit(SCENE, "viscosity: 1.0e-3", "viscosity: -1.0e-3");
    let e = rejection(&text, &["fluid.density=1000"]);
    assert_eq!(e.origin, position(&text, "viscosity: -1.0e-3", "-1.0e-3"), "{e}");
    for bad in ["fluid.density", "fluid..density=1", "geometry.radius.x=1", "fluid.density=[1,"] {
        let e = rejection(SCENE, &[bad]);
        assert_eq!(e.origin, Origin::Set(bad.into()), "--set {bad}: {e}");
    }
}

#[test]
fn every_shipped_scene_passes_the_checks() {
    for entry in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios")).unwrap() {
        let path = entry.unwrap().path();
        // scenarios/sweeps holds sweep files, checked by the sweep tests.
        if path.extension().is_some_and(|e| e == "yaml") {
            Scene::load(&path, &[]).unwrap_or_else(|e| panic!("{}: {e:#}", path.display()));
        }
    }
}

#[test]
fn set_steps_replaces_end_time_and_end_time_replaces_steps() {
    // The run section is one choice: the default scene gives end_time, --set gives steps.
    let scene = Scene::parse(SCENE, &["run.steps=10".into()]).unwrap();
    assert_eq!((scene.run.steps, scene.run.end_time), (Some(10), None));
    let steps = edit(SCENE, "end_time: 0.095", "steps: 10");
    let scene = Scene::parse(&steps, &["run.end_time=0.01".into()]).unwrap();
    assert_eq!((scene.run.steps, scene.run.end_time), (None, Some(0.01)));
    // Both on one command line are refused (the later would silently win); the same field
    // twice takes the later value.
    let both = ["run.steps=10", "run.end_time=0.02"];
    let e = rejection(SCENE, &both);
    assert_eq!((e.field.as_str(), e.origin.clone()), ("run.end_time", Origin::Set(both[1].into())), "{e}");
    assert!(e.to_string().contains("set together with run.steps"), "{e}");
    let scene = Scene::parse(SCENE, &["run.steps=10".into(), "run.steps=20".into()]).unwrap();
    assert_eq!((scene.run.steps, scene.run.end_time), (Some(20), None));
    // The value is still checked, and the text may still not give both.
    let e = rejection(SCENE, &["run.steps=0"]);
    assert_eq!((e.field.as_str(), e.origin.clone()), ("run.steps", Origin::Set("run.steps=0".into())), "{e}");
    let e = rejection(&edit(SCENE, "end_time: 0.095", "end_time: 0.095\n  steps: 10"), &[]);
    assert!(e.to_string().contains("not both"), "{e}");
}

#[test]
fn switching_the_model_by_set_names_the_field_the_new_model_lacks() {
    // The default scene is CSF with delta: switching to IIF drops delta and asks for strength.
    let set = "surface_tension.model=iif";
    let e = rejection(SCENE, &[set]);
    assert_eq!(e.field, "surface_tension.strength", "{e}");
    assert_eq!(e.origin, Origin::Set(set.into()), "{e}");
    assert_eq!(
        e.to_string(),
        "surface_tension.strength from --set surface_tension.model=iif: missing field `strength`"
    );
    let scene = Scene::parse(SCENE, &[set.into(), "surface_tension.strength=0.02".into()]).unwrap();
    assert!(matches!(scene.surface_tension, SurfaceTension::Iif(p) if p.strength == 0.02));
    // IIF to CSF takes the default delta, the tangent form; to none asks for nothing.
    let set = "surface_tension.model=csf";
    let scene = Scene::parse(IIF, &[set.into()]).unwrap();
    assert!(matches!(scene.surface_tension, SurfaceTension::Csf(p) if p.delta == CsfDelta::Tangents));
    let scene = Scene::parse(IIF, &[set.into(), "surface_tension.delta=literal".into()]).unwrap();
    assert!(matches!(scene.surface_tension, SurfaceTension::Csf(p) if p.delta == CsfDelta::Literal));
    let scene = Scene::parse(IIF, &["surface_tension.model=none".into()]).unwrap();
    assert_eq!(scene.surface_tension, SurfaceTension::None {});
    // In the text, a model without its field is named the same way, at the section.
    let text = edit(IIF, "  strength: 0.0274", "");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "surface_tension.strength", "{e}");
    assert!(matches!(e.origin, Origin::Text { .. }), "{e}");
    // A field of another model, when the model stays, is still an unknown field.
    let e = rejection(SCENE, &["surface_tension.strength=0.02"]);
    assert!(e.to_string().contains("unknown field `strength`"), "{e}");
}

/// Rejects `text` and returns the message and how long the rejection took.
fn timed_rejection(text: &str, overrides: &[&str]) -> (String, std::time::Duration) {
    let started = std::time::Instant::now();
    let e = rejection(text, overrides);
    (e.to_string(), started.elapsed())
}

#[test]
fn huge_or_deeply_nested_scenes_are_rejected_at_once_naming_the_limit() {
    // 100 kB of brackets took the YAML parser 25 s; the scan refuses it before the parser.
    let bound = std::time::Duration::from_millis(100);
    for (text, limit) in [
        (format!("geometry: {}", "[".repeat(100_000)), "depth limit of 32"),
        (format!("{SCENE}output:\n  directory: {}\n", "[{".repeat(50_000)), "depth limit of 32"),
        ("- ".repeat(50_000), "depth limit of 32"),
        ((0..40).map(|k| format!("{}k{k}:\n", " ".repeat(k))).collect(), "depth limit of 32"),
        (format!("{SCENE}# {}\n", "x".repeat(MAX_BYTES as usize)), "size limit of 1048576 bytes (1 MiB)"),
    ] {
        let (message, took) = timed_rejection(&text, &[]);
        assert!(message.contains(limit), "{message}");
        assert!(took < bound, "{limit}: {took:?}");
    }
    let (message, took) = timed_rejection(SCENE, &[&format!("geometry={}", "[".repeat(100_000))]);
    assert!(message.contains("from --set geometry=[[[") && message.contains("depth limit"), "{message}");
    assert!(took < bound, "{took:?}");
    let (message, _) = timed_rejection(SCENE, &[&format!("{}=1", vec!["a"; 40].join("."))]);
    assert!(message.contains("depth limit"), "{message}");
    // The position of the first level too deep.
    let e = rejection(&format!("geometry: {}", "[".repeat(100)), &[]);
    assert_eq!(e.origin, Origin::Text { line: 1, column: 11 + 31 }, "{e}");
    // A file above the size limit is refused before it is read.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("big.yaml");
    std::fs::write(&path, format!("{SCENE}# {}\n", "x".repeat(MAX_BYTES as usize))).unwrap();
    let started = std::time::Instant::now();
    let message = format!("{:#}", Scene::load(&path, &[]).unwrap_err());
    assert!(message.contains("size limit") && message.contains("big.yaml"), "{message}");
    assert!(started.elapsed() < bound);
}

#[test]
fn every_shipped_scene_and_sweep_is_well_within_the_text_limits() {
    // Each file nested under 24 more levels still passes: none is deeper than 8.
    let nested = |text: &str| {
        let keys: String = (0..24).map(|k| format!("{}k{k}:\n", "  ".repeat(k))).collect();
        let body: String = text.lines().map(|l| format!("{}{l}\n", "  ".repeat(24))).collect();
        keys + &body
    };
    let mut files = 0;
    for path in crate::common::scene_files().into_iter().chain(crate::common::sweep_files()) {
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.len() < 4096, "{}", path.display());
        check_text(&nested(&text)).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        files += 1;
    }
    assert!(files >= 24, "{files}");
}

#[test]
fn vtk_output_needs_snapshot_times_and_a_boolean() {
    let text = edit(SCENE, "  sample_interval: 1.0e-4", "  sample_interval: 1.0e-4\n  vtk: true");
    let e = rejection(&text, &[]);
    assert_eq!(e.field, "output.vtk", "{e}");
    assert_eq!(e.origin, position(&text, "vtk: true", "true"), "{e}");
    assert!(e.to_string().contains("needs output.snapshot_times"), "{e}");
    let e = rejection(&text, &["output.vtk=yes"]);
    assert_eq!(
        (e.field.as_str(), e.origin.clone()),
        ("output.vtk", Origin::Set("output.vtk=yes".into())),
        "{e}"
    );
    assert!(e.to_string().contains("expected a boolean"), "{e}");
    let scene = Scene::parse(&text, &["output.snapshot_times=[0.01]".into()]).unwrap();
    assert!(scene.output.vtk);
}

#[test]
fn the_share_of_the_laplace_pressure_is_refused_where_no_polygon_carries_the_rest() {
    // The default scene pins the paper's surface-spacing delta; IIF has no boundary polygon.
    let set = "numerics.laplace_pressure_in_particles=0.5";
    for (text, name) in [(SCENE, "surface_spacing"), (IIF, "iif")] {
        let e = rejection(text, &[set]);
        assert_eq!(e.field, "numerics.laplace_pressure_in_particles", "{name}: {e}");
        assert_eq!(e.origin, Origin::Set(set.into()), "{name}: {e}");
        assert!(e.to_string().contains("tangents"), "{name}: {e}");
    }
    let tangents = ["surface_tension.delta=tangents".to_string(), set.to_string()];
    let scene = Scene::parse(SCENE, &tangents).expect("the tangent delta takes a share");
    assert_eq!(scene.numerics.laplace_pressure_in_particles, Some(0.5));
}

/// The loader leaves a ring's Laplace share and density diffusion to the engine's per-drop
/// rules, whatever its release; a scene's own values win; bodies get density diffusion 0.1.
#[test]
fn the_numerics_defaults_follow_the_scene() {
    let large = include_str!("../../scenarios/liquids/water_large_deformation.yaml");
    let scene = Scene::parse(large, &[]).unwrap();
    // The Laplace share and the density diffusion are each drop's own, chosen by the engine
    // from its particles as it runs: the release enters neither.
    assert_eq!(scene.numerics.laplace_pressure_in_particles, None);
    assert_eq!(scene.numerics.density_diffusion, None);
    let written = serde_yaml::to_string(&scene).unwrap();
    assert_eq!(Scene::parse(&written, &[]).unwrap(), scene, "{written}");
    let small = Scene::parse(large, &["geometry.stretch_theta=1.7278759594743864".into()]).unwrap();
    assert_eq!(small.numerics, scene.numerics);
    let set = ["numerics.laplace_pressure_in_particles=0.5".into(), "numerics.density_diffusion=0".into()];
    let set = Scene::parse(large, &set).unwrap();
    assert_eq!(set.numerics.laplace_pressure_in_particles, Some(0.5));
    assert_eq!(set.numerics.density_diffusion, Some(0.0));
    let other = Scene::parse(large, &["surface_tension.delta=surface_spacing".into()]).unwrap();
    assert_eq!(other.numerics.laplace_pressure_in_particles, None);
    assert_eq!(other.numerics.density_diffusion, None);
    // Bodies: the literature's delta for any model; a scene's own delta wins.
    let bodies = Scene::parse(BODIES, &[]).unwrap();
    assert_eq!(bodies.numerics.laplace_pressure_in_particles, None);
    assert_eq!(bodies.numerics.density_diffusion, Some(0.1));
    let iif = Scene::parse(BODIES, &["surface_tension={model: iif, strength: 0.001}".into()]).unwrap();
    assert_eq!(iif.numerics.density_diffusion, Some(0.1));
    let off = Scene::parse(BODIES, &["numerics.density_diffusion=0".into()]).unwrap();
    assert_eq!(off.numerics.density_diffusion, Some(0.0));
}

/// The 100x-viscosity scene: a 2 mm water drop, R_eq = 2.05 mm at N = 1261.
const VISCOUS: &str = include_str!("../../scenarios/liquids/water_100x_viscosity.yaml");

/// The numerics the scene `text` resolves with the `--set` overrides `set`.
fn resolved(text: &str, set: &[&str]) -> droplet_systems::params::Numerics {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    Scene::parse(text, &set).unwrap().numerics
}

/// `--set` of the 2 mm water drop's viscosity at `factor` times Oh = 0.1 at R_eq = 2.05 mm,
/// mu = 0.1 sqrt(1000 x 0.0728 x 0.00205).
fn viscosity_at_threshold(factor: f64) -> String {
    let mu = droplet_systems::params::VISCOUS_OHNESORGE * (1000.0 * 0.0728 * 0.00205f64).sqrt();
    format!("fluid.viscosity={}", mu * factor)
}

/// From Oh = 0.1 at R_eq up a drop gets no shifting, whatever its model; just below, C = 1.
/// A scene's own factor wins, and the step schedules the term only where it is on.
#[test]
fn a_viscous_drop_gets_no_shifting() {
    use droplet_systems::params::SHIFTING;
    let factor = |text: &str, set: &[&str]| resolved(text, set).shifting.unwrap();
    let (above, below) = (viscosity_at_threshold(1.0 + 1e-9), viscosity_at_threshold(1.0 - 1e-9));
    assert_eq!(factor(VISCOUS, &[]), 0.0);
    assert_eq!(factor(VISCOUS, &[&above]), 0.0);
    assert_eq!(factor(VISCOUS, &[&below]), SHIFTING);
    let iif = "surface_tension={model: iif, strength: 0.0274}";
    assert_eq!(factor(VISCOUS, &[iif, &above]), 0.0);
    assert_eq!(factor(VISCOUS, &[iif, &below]), SHIFTING);
    assert_eq!(factor(VISCOUS, &["numerics.shifting=1"]), 1.0);
    let paper = include_str!("../../scenarios/liquids/water_paper_drop.yaml");
    assert_eq!(factor(paper, &[]), SHIFTING);
    let shifts =
        |text: &str| droplet::run::build(&Scene::parse(text, &[]).unwrap()).terms().contains(&"shifting");
    assert!(!shifts(VISCOUS));
    assert!(shifts(paper));
}

/// The artificial sound speed is numerics: a scene without one gets the capillary Mach number
/// 0.02 (U_c = sqrt(sigma / (rho0 R)), 9.54 m/s for the paper's drop), which it states when
/// written out, and a scene's own is kept.
#[test]
fn a_scene_without_a_sound_speed_gets_the_capillary_default() {
    let scene = Scene::parse(&edit(SCENE, "  sound_speed: 5.0", ""), &[]).unwrap();
    let (f, r) = (&scene.fluid, scene.ring().unwrap().radius);
    let u_c = (f.surface_tension / (f.density * r)).sqrt();
    assert!((f.sound_speed * 0.02 / u_c - 1.0).abs() < 1e-12, "{}", f.sound_speed);
    assert!((f.sound_speed - 9.5394).abs() < 1e-4, "{}", f.sound_speed);
    let written = serde_yaml::to_string(&scene).unwrap();
    assert_eq!(Scene::parse(&written, &[]).unwrap(), scene, "{written}");
    assert_eq!(Scene::parse(SCENE, &[]).unwrap().fluid.sound_speed, 5.0);
    let set = Scene::parse(&edit(SCENE, "  sound_speed: 5.0", ""), &["fluid.sound_speed=7".into()]).unwrap();
    assert_eq!(set.fluid.sound_speed, 7.0);
}

/// A scene of two touching circles, at rest.
const BODIES: &str = include_str!("../../scenarios/bodies/coalescence_equal.yaml");

/// Where bodies may meet, the default sound speed is at least the spacing's capillary velocity
/// sqrt(sigma / (rho0 Δs)) over 0.1: 17.06 m/s for two touching water drops at Δs = 25 µm;
/// at 50 µm that is 12.07 and the drops' own capillary 13.49 m/s holds; one body has no contact.
#[test]
fn bodies_that_may_meet_get_the_sound_speed_of_their_contact() {
    let at = |text: &str, dx: &str| {
        Scene::parse(text, &[format!("geometry.spacing={dx}")]).unwrap().fluid.sound_speed
    };
    let contact = (0.0728f64 / (1000.0 * 2.5e-5)).sqrt() / droplet_systems::params::CONTACT_MACH;
    assert!((at(BODIES, "2.5e-5") - contact).abs() < 1e-12, "{}", at(BODIES, "2.5e-5"));
    assert!((at(BODIES, "5.0e-5") - 13.4907).abs() < 1e-4, "{}", at(BODIES, "5.0e-5"));
    let one = BODIES.replace("    - circle: {center: [1.0e-3, 0.0], radius: 1.0e-3}\n", "");
    assert_ne!(one, BODIES);
    assert!((at(&one, "2.5e-5") - 13.4907).abs() < 1e-4, "{}", at(&one, "2.5e-5"));
}

/// `message`'s rejection names `field` and its line in the text, and says `what`.
pub(crate) fn check_message(text: &str, field: &str, line: &str, what: &str) {
    let e = rejection(text, &[]);
    assert_eq!(e.field, field, "{e}");
    let expected_line = text.lines().position(|l| l.contains(line)).expect("line in text") + 1;
    assert!(
        matches!(e.origin, Origin::Text { line, .. } if line == expected_line),
        "{e}: not at line {expected_line}"
    );
    assert!(e.to_string().contains(what), "{e}: expected {what:?}");
}

#[test]
fn bad_bodies_are_rejected_with_the_body_and_its_line() {
    let overlap = edit(BODIES, "center: [1.0e-3, 0.0]", "center: [0.9e-3, 0.0]");
    check_message(&overlap, "geometry.bodies[1]", "center: [0.9e-3", "overlaps geometry.bodies[0]");
    let thin = edit(BODIES, "radius: 1.0e-3}\n    - circle", "radius: 1.0e-4}\n    - circle");
    check_message(&thin, "geometry.bodies[0]", "radius: 1.0e-4", "thinner than the kernel needs");
    let bow_tie = edit(
        BODIES,
        "circle: {center: [1.0e-3, 0.0], radius: 1.0e-3}",
        "polygon: {vertices: [[1.0e-3, 0.0], [3.0e-3, 0.0], [1.0e-3, 2.0e-3], [3.0e-3, 2.0e-3]]}",
    );
    check_message(
        &bow_tie,
        "geometry.bodies[1].polygon.vertices",
        "polygon:",
        "edges from vertex 1 and from vertex 3 cross",
    );
    let two_shapes = edit(
        BODIES,
        "radius: 1.0e-3}\n    - circle",
        "radius: 1.0e-3}\n      rectangle: {center: [0.0, 0.0], size: [1.0e-3, 1.0e-3]}\n    - circle",
    );
    check_message(&two_shapes, "geometry.bodies[0]", "- circle: {center: [-1.0e-3", "exactly one shape");
    check_value(
        BODIES,
        "radius: 1.0e-3}",
        "-1.0e-3}",
        "geometry.bodies[0].circle.radius",
        "-0.001",
        "(0, inf) m",
    );
    let both = edit(BODIES, "spacing: 5.0e-5", "spacing: 5.0e-5\n  radius: 1.0e-3");
    assert!(format!("{:#}", Scene::parse(&both, &[]).unwrap_err()).contains("not both"));
    let moving = edit(
        BODIES,
        "radius: 1.0e-3}\n    - circle",
        "radius: 1.0e-3}\n      velocity: [.nan, 0.0]\n    - circle",
    );
    check_message(&moving, "geometry.bodies[0].velocity[0]", "velocity: [.nan", "finite number");
}
