//! Where a scene value came from: its line and column in the YAML text, or the `--set`
//! override that gave it.

use super::error::{Origin, Problem, SceneError};
use serde::Deserialize;
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::cell::Cell;
use std::fmt;

/// The text of a scene and the overrides applied to it: where each value came from.
pub(super) struct Sources<'a> {
    pub(super) text: &'a str,
    pub(super) overrides: &'a [String],
}

impl Sources<'_> {
    /// The `--set` that gave `field` (the last one that set it, a section holding it or a
    /// field inside it), else its position in the text, else its default.
    pub(super) fn origin(&self, field: &str) -> Origin {
        let within = |inner: &str, outer: &str| {
            inner == outer
                || inner
                    .strip_prefix(outer)
                    .is_some_and(|rest| rest.starts_with('.') || rest.starts_with('['))
        };
        let set = self.overrides.iter().rev().find(|o| {
            let key = o.split_once('=').map_or(o.as_str(), |(k, _)| k);
            !field.is_empty() && (within(field, key) || within(key, field))
        });
        match set {
            Some(o) => Origin::Set(o.clone()),
            None if field.is_empty() => Origin::Default,
            None => locate(self.text, field)
                .map_or(Origin::Default, |(line, column)| Origin::Text { line, column }),
        }
    }

    /// A deserialisation error: its field from the tracked path, its position from the
    /// parser (text) or from [`Self::origin`] (after overrides).
    pub(super) fn serde_error(&self, e: serde_path_to_error::Error<serde_yaml::Error>) -> SceneError {
        let path = e.path().to_string();
        let field = if path == "." { String::new() } else { path };
        self.yaml_error(field, e.into_inner())
    }

    pub(super) fn yaml_error(&self, field: String, e: serde_yaml::Error) -> SceneError {
        let location = e.location().filter(|l| l.line() > 0);
        let mut message = e.to_string();
        // The parser's text repeats the path and the position, which the error shows itself.
        if let Some(l) = &location
            && let Some(m) = message.strip_suffix(&format!(" at line {} column {}", l.line(), l.column()))
        {
            message = m.to_owned();
        }
        // The parser's own path is the field's or a section holding it.
        if let Some((path, rest)) = message.split_once(": ")
            && (path == "." || field == path || field.starts_with(&format!("{path}.")))
        {
            message = rest.to_owned();
        }
        // The field's origin first: after overrides the tree has no positions, and inside a
        // model section the parser places errors at the section or the document.
        let origin = match (self.origin(&field), location) {
            (Origin::Default, Some(l)) => Origin::Text { line: l.line(), column: l.column() },
            (Origin::Default, None) => Origin::Unplaced,
            (origin, _) => origin,
        };
        // A missing field is named by its own path, at the place of the section that lacks it.
        let field = match message.strip_prefix("missing field `").and_then(|m| m.strip_suffix('`')) {
            Some(missing) if field.is_empty() => missing.to_owned(),
            Some(missing) => format!("{field}.{missing}"),
            None => field,
        };
        SceneError { field, origin, problem: Problem::Message(message) }
    }
}

/// Line and column (from 1) of the value at `field` (`a.b[2].c`) in `text`, if it is there.
///
/// The YAML parser keeps positions to itself but attaches the position of the node being
/// read to any error raised while reading it; so the text is read again with a seed that
/// walks down the path, and fails on arrival.
fn locate(text: &str, field: &str) -> Option<(usize, usize)> {
    let steps = steps(field);
    let arrived = Cell::new(false);
    let error =
        Probe::new(Some(&steps), &arrived).deserialize(serde_yaml::Deserializer::from_str(text)).err()?;
    let location = error.location().filter(|_| arrived.get())?;
    Some((location.line(), location.column()))
}

/// One step of a field path.
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

/// `a.b[2].c` as steps; a malformed index is kept as a key, which matches nothing.
fn steps(field: &str) -> Vec<Step<'_>> {
    let mut steps = Vec::new();
    for part in field.split('.') {
        let mut pieces = part.split('[');
        if let Some(key) = pieces.next().filter(|k| !k.is_empty()) {
            steps.push(Step::Key(key));
        }
        for index in pieces {
            steps.push(
                index.strip_suffix(']').and_then(|i| i.parse().ok()).map_or(Step::Key(index), Step::Index),
            );
        }
    }
    steps
}

/// Reads one node: skips it, fails on it (the end of the path), or walks into it.
enum Probe<'p, 's> {
    Skip,
    Arrive(&'p Cell<bool>),
    Descend(Descend<'p, 's>),
}

/// The rest of a path, at least one step.
struct Descend<'p, 's> {
    first: &'p Step<'s>,
    rest: &'p [Step<'s>],
    arrived: &'p Cell<bool>,
}

impl<'p, 's> Probe<'p, 's> {
    fn new(path: Option<&'p [Step<'s>]>, arrived: &'p Cell<bool>) -> Self {
        match path {
            None => Self::Skip,
            Some([]) => Self::Arrive(arrived),
            Some([first, rest @ ..]) => Self::Descend(Descend { first, rest, arrived }),
        }
    }
}

impl<'de> DeserializeSeed<'de> for Probe<'_, '_> {
    type Value = ();

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        match self {
            Self::Skip => IgnoredAny::deserialize(d).map(|_| ()),
            Self::Arrive(arrived) => {
                arrived.set(true);
                // Arrival rejects any node: the error carries the node's position.
                d.deserialize_any(Arrival)
            }
            Self::Descend(descend) => d.deserialize_any(descend),
        }
    }
}

impl<'de> Visitor<'de> for Descend<'_, '_> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a section holding the field")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        while let Some(key) = map.next_key::<serde_yaml::Value>()? {
            let hit = matches!(self.first, Step::Key(k) if key.as_str() == Some(k));
            map.next_value_seed(Probe::new(hit.then_some(self.rest), self.arrived))?;
        }
        Ok(())
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        for index in 0.. {
            let hit = matches!(self.first, Step::Index(i) if *i == index);
            if seq.next_element_seed(Probe::new(hit.then_some(self.rest), self.arrived))?.is_none() {
                break;
            }
        }
        Ok(())
    }
}

/// A visitor that accepts nothing.
struct Arrival;

impl<'de> Visitor<'de> for Arrival {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("nothing: the probe has arrived")
    }
}
