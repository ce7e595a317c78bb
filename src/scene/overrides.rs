//! `--set a.b.c=value` overrides, applied to the YAML tree of a scene before it is read.

use super::checks::{Origin, Problem, SceneError};

/// Sets `a.b.c=value` in a YAML tree; the value is parsed as YAML (a number, a word, a list).
pub(super) fn apply_override(root: &mut serde_yaml::Value, assignment: &str) -> Result<(), SceneError> {
    let error = |field: &str, message: String| SceneError {
        field: field.to_owned(),
        origin: Origin::Set(assignment.to_owned()),
        problem: Problem::Message(message),
    };
    let (path, raw) = assignment.split_once('=').ok_or_else(|| error("", "expected KEY=VALUE".into()))?;
    let value: serde_yaml::Value =
        serde_yaml::from_str(raw).map_err(|e| error(path, format!("the value is not YAML: {e}")))?;
    let mut node = root;
    for key in path.split('.') {
        if key.is_empty() {
            return Err(error(path, "empty key in the path".into()));
        }
        if node.is_null() {
            // An absent section (its defaults) becomes an explicit one.
            *node = serde_yaml::Value::Mapping(serde_yaml::Mapping::new());
        }
        let map =
            node.as_mapping_mut().ok_or_else(|| error(path, format!("`{key}` is not inside a section")))?;
        node = map.entry(serde_yaml::Value::String(key.to_owned())).or_insert(serde_yaml::Value::Null);
    }
    *node = value;
    Ok(())
}
