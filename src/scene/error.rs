//! A rejected scene: the field, where its value came from and what is wrong. Below the
//! checks, the limits, the overrides and the positions, which all make one.

use std::fmt;

/// Where a scene value came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// Line and column (from 1) of the value in the scene text.
    Text { line: usize, column: usize },
    /// A `--set KEY=VALUE` override, as given.
    Set(String),
    /// Not written in the scene: the field's default.
    Default,
    /// The parser gave no position.
    Unplaced,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Text { line, column } => write!(f, "at line {line}, column {column}"),
            Self::Set(assignment) => write!(f, "from --set {assignment}"),
            Self::Default => write!(f, "(its default: not in the scene)"),
            Self::Unplaced => write!(f, "(no position)"),
        }
    }
}

/// What is wrong with a field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Problem {
    /// A value outside what is allowed.
    Value { value: String, allowed: String },
    /// Anything else: a syntax error, a wrong type, an unknown or missing key.
    Message(String),
}

/// A scene rejected before anything runs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// Dotted path of the field, e.g. `fluid.surface_tension`; empty for the whole scene.
    pub field: String,
    pub origin: Origin,
    pub problem: Problem,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let field = if self.field.is_empty() { "scene" } else { &self.field };
        match &self.problem {
            Problem::Value { value, allowed } => {
                write!(f, "{field} = {value} {}: must be {allowed}", self.origin)
            }
            Problem::Message(message) => write!(f, "{field} {}: {message}", self.origin),
        }
    }
}

impl std::error::Error for SceneError {}
