//! docs/scenes.md documents every field a scene and a sweep file accept: each field the loader
//! knows, read from its own "expected one of" list for an unknown key at that level, appears
//! there in backticks as its dotted path, and so does every choice of a named variant.

use droplet::scene::{PAPER_SCENE, Scene};
use droplet::sweep::file::SweepFile;

const REFERENCE: &str = include_str!("../../docs/scenes.md");

/// The names serde lists after "expected one of" (or "expected") in `message`.
fn expected(message: &str) -> Vec<String> {
    let list = message.split("expected").last().unwrap_or_default();
    list.split('`').skip(1).step_by(2).map(str::to_owned).collect()
}

/// The names the scene loader expects where `probe` (a `--set` override) puts an unknown one.
fn scene_names(probe: &str) -> Vec<String> {
    let e = Scene::parse(PAPER_SCENE, &[probe.to_owned()]).expect_err(probe);
    let names = expected(&format!("{e:#}"));
    assert!(!names.is_empty(), "{probe}: no list in {e:#}");
    names
}

fn assert_documented(path: &str) {
    assert!(REFERENCE.contains(&format!("`{path}`")), "docs/scenes.md does not document `{path}`");
}

#[test]
fn every_scene_field_and_choice_is_in_the_scene_reference() {
    let mut checked = 0;
    for section in scene_names("zzz=1") {
        assert_documented(&section);
        checked += 1;
    }
    for (prefix, probe) in [
        ("geometry", "geometry.zzz=1"),
        ("fluid", "fluid.zzz=1"),
        ("numerics", "numerics.zzz=1"),
        ("run", "run.zzz=1"),
        ("output", "output.zzz=1"),
        ("geometry.bodies[k]", "geometry={spacing: 1.0e-4, bodies: [{zzz: 1}]}"),
        ("geometry.bodies[k].circle", "geometry={spacing: 1.0e-4, bodies: [{circle: {zzz: 1}}]}"),
        ("geometry.bodies[k].ellipse", "geometry={spacing: 1.0e-4, bodies: [{ellipse: {zzz: 1}}]}"),
        ("geometry.bodies[k].rectangle", "geometry={spacing: 1.0e-4, bodies: [{rectangle: {zzz: 1}}]}"),
        ("geometry.bodies[k].polygon", "geometry={spacing: 1.0e-4, bodies: [{polygon: {zzz: 1}}]}"),
        ("walls[i]", "walls=[{zzz: 1}]"),
        ("surface_tension", "surface_tension={model: csf, zzz: 1}"),
        ("surface_tension", "surface_tension={model: iif, strength: 0.01, zzz: 1}"),
        ("output.rerun", "output.rerun={sink: save, path: a.rrd, zzz: 1}"),
        ("output.rerun", "output.rerun={sink: connect, zzz: 1}"),
    ] {
        for field in scene_names(probe) {
            assert_documented(&format!("{prefix}.{field}"));
            checked += 1;
        }
    }
    for probe in [
        "surface_tension={model: zzz}",
        "surface_tension={model: csf, delta: zzz}",
        "numerics.integrator=zzz",
        "numerics.viscous_operator=zzz",
        "output.rerun={sink: zzz}",
        "walls=[{contact_angle: 90, slip: zzz}]",
    ] {
        for choice in scene_names(probe) {
            assert_documented(&choice);
            checked += 1;
        }
    }
    assert!(checked >= 40, "{checked} names checked");
}

#[test]
fn every_sweep_field_is_in_the_scene_reference() {
    let names = |text: &str| {
        let e = serde_yaml::from_str::<SweepFile>(text).expect_err(text);
        let names = expected(&e.to_string());
        assert!(!names.is_empty(), "{text}: no list in {e}");
        names
    };
    let axis = "axes: [{key: run.steps, values: [1]";
    for (prefix, text) in [
        ("", "base: default\nzzz: 1\n".to_owned()),
        ("axes.", format!("base: default\n{axis}, zzz: 1}}]\n")),
        ("charts.", format!("base: default\n{axis}}}]\ncharts: {{zzz: 1}}\n")),
        ("charts.map.", format!("base: default\n{axis}}}]\ncharts: {{map: {{x: a, y: b, zzz: 1}}}}\n")),
    ] {
        for field in names(&text) {
            assert_documented(&format!("{prefix}{field}"));
        }
    }
}
