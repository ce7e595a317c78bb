//! The sweep file: its schema (base scene, overrides, axes, charts, output) and the grid of
//! points it spells out, each with a stable id.

use anyhow::{Result, bail, ensure};
use serde::Deserialize;
use serde_yaml::Value;
use std::path::PathBuf;

/// A sweep file (YAML). Unknown keys are errors.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// The base scene: a path relative to the sweep file, or `default` (the default scene).
    pub base: String,
    /// Overrides of every point, before the axes' (dotted key: YAML value), e.g. a shorter run.
    #[serde(default)]
    pub set: serde_yaml::Mapping,
    /// The grid: every combination of one value from each axis, the last axis varying fastest.
    pub axes: Vec<Axis>,
    #[serde(default)]
    pub charts: Charts,
    /// Output directory; `out/sweeps/<sweep file stem>` when absent (`--out` overrides).
    #[serde(default)]
    pub output: Option<PathBuf>,
}

/// One axis of the grid.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// The scene field it sets (dotted), or a list of fields set together, each value then a
    /// list with one entry per field.
    pub key: Keys,
    /// Its name in the charts and in `charts.map`; the key when absent (needed for a list).
    #[serde(default)]
    pub name: Option<String>,
    /// YAML values, as `--set` takes them (a number, a word, a `{model: ...}` block).
    pub values: Vec<Value>,
    /// One label per value for the charts; the values as written when absent.
    #[serde(default)]
    pub labels: Option<Vec<String>>,
}

/// The field or fields an axis sets.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum Keys {
    One(String),
    Several(Vec<String>),
}

/// Which charts to draw.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Charts {
    /// Error columns of the CSV drawn against wall seconds, one panel each.
    #[serde(default = "default_accuracy")]
    pub accuracy: Vec<String>,
    /// The two axes (by name) of the stability map and failure-onset chart; none when absent.
    #[serde(default)]
    pub map: Option<MapAxes>,
}

impl Default for Charts {
    fn default() -> Self {
        Self { accuracy: default_accuracy(), map: None }
    }
}

fn default_accuracy() -> Vec<String> {
    vec!["mode2_period_error_vs_req".into(), "kappa_rc_error".into()]
}

/// The axes of the stability map: x across, y up.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapAxes {
    pub x: String,
    pub y: String,
}

/// One value of an axis: what it sets and how it is shown.
pub(super) struct Level {
    pub(super) label: String,
    /// One `key=value` per key of the axis.
    pub(super) assignments: Vec<String>,
    /// The values as written, one per key, for the CSV.
    pub(super) cells: Vec<String>,
}

/// An axis with its levels, checked.
pub(super) struct AxisLevels {
    pub(super) name: String,
    pub(super) keys: Vec<String>,
    pub(super) levels: Vec<Level>,
}

/// Checks axis `i` and spells out its levels.
pub(super) fn levels(i: usize, axis: &Axis) -> Result<AxisLevels> {
    let at = format!("axes[{i}]");
    let keys = match &axis.key {
        Keys::One(k) => vec![k.clone()],
        Keys::Several(ks) => ks.clone(),
    };
    ensure!(!keys.is_empty(), "{at}.key: no field named");
    for k in &keys {
        ensure!(
            !k.is_empty() && !k.contains('=') && k.split('.').all(|part| !part.is_empty()),
            "{at}.key: `{k}` is not a dotted field name"
        );
    }
    let name = match (&axis.name, &axis.key) {
        (Some(n), _) => n.clone(),
        (None, Keys::One(k)) => k.clone(),
        (None, Keys::Several(_)) => bail!("{at}.name: an axis that sets several fields needs a name"),
    };
    ensure!(!axis.values.is_empty(), "{at}.values: no values");
    if let Some(labels) = &axis.labels {
        ensure!(
            labels.len() == axis.values.len(),
            "{at}.labels: {} labels for {} values",
            labels.len(),
            axis.values.len()
        );
    }
    let mut levels = Vec::new();
    for (j, value) in axis.values.iter().enumerate() {
        let parts: Vec<&Value> = match (&axis.key, value) {
            (Keys::One(_), v) => vec![v],
            (Keys::Several(_), Value::Sequence(items)) if items.len() == keys.len() => items.iter().collect(),
            (Keys::Several(_), _) => {
                bail!("{at}.values[{j}]: a list of {} values (one per key) is expected", keys.len())
            }
        };
        let cells: Vec<String> = parts.iter().map(|v| flow(v)).collect();
        let label = axis.labels.as_ref().map_or_else(|| cells.join(", "), |l| l[j].clone());
        let assignments = keys.iter().zip(&cells).map(|(k, v)| format!("{k}={v}")).collect();
        levels.push(Level { label, assignments, cells });
    }
    Ok(AxisLevels { name, keys, levels })
}

/// Every combination of levels, the last axis varying fastest.
pub(super) fn grid(axes: &[AxisLevels]) -> Vec<Vec<usize>> {
    let mut combos = vec![Vec::new()];
    for axis in axes {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                (0..axis.levels.len()).map(move |l| {
                    let mut c = c.clone();
                    c.push(l);
                    c
                })
            })
            .collect();
    }
    combos
}

/// A YAML value on one line, in the flow form that `--set` reads back as the same value.
pub(super) fn flow(value: &Value) -> String {
    match value {
        Value::Null => "null".into(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.to_string(),
        Value::String(s) => {
            let plain = !s.is_empty()
                && s.chars().all(|c| c.is_alphanumeric() || "_.-+/ ".contains(c))
                && serde_yaml::from_str::<Value>(s).is_ok_and(|v| &v == value);
            if plain { s.clone() } else { serde_json::to_string(s).unwrap_or_else(|_| s.clone()) }
        }
        Value::Sequence(items) => format!("[{}]", items.iter().map(flow).collect::<Vec<_>>().join(", ")),
        Value::Mapping(map) => format!(
            "{{{}}}",
            map.iter().map(|(k, v)| format!("{}: {}", flow(k), flow(v))).collect::<Vec<_>>().join(", ")
        ),
        Value::Tagged(t) => format!("{} {}", t.tag, flow(&t.value)),
    }
}

/// 64-bit FNV-1a over the parts, each ended by a newline: the same on every platform and
/// Rust version (std's hasher promises neither), so ids survive a rebuild.
pub(super) fn fnv1a<'a>(parts: impl Iterator<Item = &'a str>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in parts.flat_map(|p| p.bytes().chain(std::iter::once(b'\n'))) {
        h ^= u64::from(byte);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flow_values_read_back_as_the_same_yaml() {
        for text in [
            "5",
            "6.666666666666667e-5",
            "{model: iif, strength: 0.0274}",
            "[1, two, null]",
            "\"a: b\"",
            "yes",
        ] {
            let value: Value = serde_yaml::from_str(text).unwrap();
            let back: Value = serde_yaml::from_str(&flow(&value)).unwrap();
            assert_eq!(back, value, "{text} -> {}", flow(&value));
        }
    }

    #[test]
    fn ids_are_stable_and_distinct() {
        // Fixed forever: a changed hash would re-run every finished sweep.
        assert_eq!(fnv1a(["a"].into_iter()), 0x089b_dc07_b544_e7b2);
        assert_ne!(fnv1a(["ab", "c"].into_iter()), fnv1a(["a", "bc"].into_iter()));
    }
}
