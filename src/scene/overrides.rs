//! `--set a.b.c=value` overrides, applied to the YAML tree of a scene before it is read.

use super::error::{Origin, Problem, SceneError};
use super::limits::{MAX_DEPTH, depth_message, too_deep};
use serde_yaml::Value;

/// Fields of which a section holds exactly one: setting one drops the others.
const ONE_OF: [&[&str]; 1] = [&["run.end_time", "run.steps"]];

/// The fields of each surface-tension model besides `model`, as the engine's
/// `SurfaceTension` reads them (a unit test holds the two together).
const MODEL_FIELDS: [(&str, &[&str]); 3] = [("none", &[]), ("csf", &["delta"]), ("iif", &["strength"])];

/// Applies the overrides in order. Two fields of one choice on the same command line
/// (`run.steps` and `run.end_time`) are an error, where otherwise the later would silently
/// win; the same field twice takes the later value.
pub(super) fn apply_overrides(root: &mut Value, assignments: &[String]) -> Result<(), SceneError> {
    let paths: Vec<&str> =
        assignments.iter().map(|a| a.split_once('=').map_or(a.as_str(), |(p, _)| p)).collect();
    for (k, assignment) in assignments.iter().enumerate() {
        let path = paths[k];
        if let Some(group) = ONE_OF.iter().find(|g| g.contains(&path))
            && let Some(other) = paths[..k].iter().find(|&&p| p != path && group.contains(&p))
        {
            return Err(SceneError {
                field: path.to_owned(),
                origin: Origin::Set(assignment.clone()),
                problem: Problem::Message(format!("set together with {other}: a run ends by one of them")),
            });
        }
        apply_override(root, assignment)?;
    }
    Ok(())
}

/// Sets `a.b.c=value` in a YAML tree; the value is parsed as YAML (a number, a word, a list).
/// Setting one of a choice replaces the others: `run.steps` drops `run.end_time` and the
/// reverse, and `surface_tension.model` drops the fields that the new model does not have.
fn apply_override(root: &mut Value, assignment: &str) -> Result<(), SceneError> {
    let error = |field: &str, message: String| SceneError {
        field: field.to_owned(),
        origin: Origin::Set(assignment.to_owned()),
        problem: Problem::Message(message),
    };
    let (path, raw) = assignment.split_once('=').ok_or_else(|| error("", "expected KEY=VALUE".into()))?;
    if path.split('.').count() > MAX_DEPTH || too_deep(raw).is_some() {
        return Err(error(path, depth_message()));
    }
    let value: Value =
        serde_yaml::from_str(raw).map_err(|e| error(path, format!("the value is not YAML: {e}")))?;
    // The fields a model switched here keeps, looked up before the value moves into the tree.
    let kept = MODEL_FIELDS
        .iter()
        .find(|(m, _)| path == "surface_tension.model" && value.as_str() == Some(*m))
        .map(|(_, fields)| *fields);
    let mut node = &mut *root;
    for key in path.split('.') {
        if key.is_empty() {
            return Err(error(path, "empty key in the path".into()));
        }
        if node.is_null() {
            // An absent section (its defaults) becomes an explicit one.
            *node = Value::Mapping(serde_yaml::Mapping::new());
        }
        let map =
            node.as_mapping_mut().ok_or_else(|| error(path, format!("`{key}` is not inside a section")))?;
        node = map.entry(Value::String(key.to_owned())).or_insert(Value::Null);
    }
    *node = value;
    for group in ONE_OF.iter().filter(|g| g.contains(&path)) {
        for other in group.iter().filter(|&&o| o != path) {
            let (section, field) = other.rsplit_once('.').expect("a dotted path");
            if let Some(map) = root.get_mut(section).and_then(Value::as_mapping_mut) {
                map.remove(field);
            }
        }
    }
    if let Some(kept) = kept
        && let Some(map) = root.get_mut("surface_tension").and_then(Value::as_mapping_mut)
    {
        map.retain(|k, _| k.as_str().is_some_and(|k| k == "model" || kept.contains(&k)));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use droplet_systems::surface_tension::SurfaceTension;

    #[test]
    fn model_fields_are_the_engines() {
        // Every model of the engine is in the table: serde lists them for an unknown one.
        let err = serde_yaml::from_str::<SurfaceTension>("{model: x}").unwrap_err().to_string();
        let listed = MODEL_FIELDS.map(|(m, _)| format!("`{m}`")).join(", ");
        assert!(err.contains(&format!("expected one of {listed}")), "{err}");
        // Each reads its own fields and refuses the others'.
        let values = [("delta", "literal"), ("strength", "0.01")];
        for (model, fields) in MODEL_FIELDS {
            let own: String = values
                .iter()
                .filter(|(f, _)| fields.contains(f))
                .map(|(f, v)| format!(", {f}: {v}"))
                .collect();
            let yaml = format!("{{model: {model}{own}}}");
            serde_yaml::from_str::<SurfaceTension>(&yaml).unwrap_or_else(|e| panic!("{yaml}: {e}"));
            for (f, v) in values.iter().filter(|(f, _)| !fields.contains(f)) {
                let extra = format!("{{model: {model}{own}, {f}: {v}}}");
                assert!(serde_yaml::from_str::<SurfaceTension>(&extra).is_err(), "{extra} must be refused");
            }
        }
    }
}
