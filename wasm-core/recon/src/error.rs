//! Errors are values written for the user: one plain sentence naming the
//! file (or setting) and the problem. Nothing in the core panics on user data.
//!
//! A parameter error names the setting by its key (the `RawSettings` field,
//! e.g. `distance_mm`), never by a command-line flag or a form label: the
//! command line and the app each turn the key into their own words.

use crate::messages::{Message, Value};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;
use ts_rs::TS;

#[derive(Debug, Clone, PartialEq)]
pub enum ReconError {
    /// A named input (photo file, STL, ...) could not be used.
    Input { name: String, problem: Message },
    /// The photo set as a whole cannot be used (none, too few).
    Photos(Message),
    /// A setting (by its `RawSettings` key), or an argument of a library
    /// function (by its name), is out of range or inconsistent.
    Parameter { key: String, problem: Message },
    /// The photos were readable but the reconstruction cannot proceed.
    Reconstruction(Message),
}

impl ReconError {
    pub fn input(name: impl Into<String>, problem: impl Into<Message>) -> Self {
        ReconError::Input { name: name.into(), problem: problem.into() }
    }
    pub fn photos(problem: impl Into<Message>) -> Self {
        ReconError::Photos(problem.into())
    }
    pub fn parameter(key: impl Into<String>, problem: impl Into<Message>) -> Self {
        ReconError::Parameter { key: key.into(), problem: problem.into() }
    }
    pub fn reconstruction(problem: impl Into<Message>) -> Self {
        ReconError::Reconstruction(problem.into())
    }
    /// True for errors caused by parameters (the command line exits 2), false
    /// for unusable input (exit 3).
    pub fn is_usage(&self) -> bool {
        matches!(self, ReconError::Parameter { .. })
    }
}

impl fmt::Display for ReconError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReconError::Input { name, problem } => write!(f, "{name}: {problem}"),
            ReconError::Parameter { key, problem } => write!(f, "{key}: {problem}"),
            ReconError::Photos(p) | ReconError::Reconstruction(p) => write!(f, "{p}"),
        }
    }
}

impl std::error::Error for ReconError {}

pub type Result<T> = std::result::Result<T, ReconError>;

/// What kind of error crossed the boundary: `usage` (a setting; the command
/// line exits 2), `input` (a photo or the photo set; exit 3),
/// `reconstruction` (usable photos, no model; exit 3), `internal` (a bug:
/// the core trapped or a value could not cross; exit 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, TS)]
#[serde(rename_all = "lowercase")]
pub enum ErrorKind {
    Usage,
    Input,
    Reconstruction,
    Internal,
}

/// An error as it crosses to JavaScript: a plain value, not a string to parse.
#[derive(Clone, Debug, PartialEq, Serialize, TS)]
pub struct CoreError {
    pub kind: ErrorKind,
    /// The setting's key (`RawSettings` field), or a library argument's name.
    pub setting: Option<String>,
    /// The photo (or other named file) it concerns. An `input` error with
    /// neither concerns the photo set as a whole.
    pub photo: Option<String>,
    /// One plain sentence, without the setting or photo in front.
    pub message: String,
    /// The same sentence as a message key (`core.error.*`, or
    /// `core.sentence` for one without its own key) and its values, for the
    /// app to put in the user's language.
    pub key: String,
    pub values: BTreeMap<String, Value>,
}

impl CoreError {
    pub fn internal(message: impl Into<String>) -> Self {
        let message: String = message.into();
        let m = Message::from(message.clone());
        CoreError { kind: ErrorKind::Internal, setting: None, photo: None, message, key: m.key, values: m.values }
    }
}

impl From<&ReconError> for CoreError {
    fn from(e: &ReconError) -> Self {
        let (kind, setting, photo, message) = match e {
            ReconError::Input { name, problem } => (ErrorKind::Input, None, Some(name), problem),
            ReconError::Photos(p) => (ErrorKind::Input, None, None, p),
            ReconError::Parameter { key, problem } => (ErrorKind::Usage, Some(key), None, problem),
            ReconError::Reconstruction(p) => (ErrorKind::Reconstruction, None, None, p),
        };
        CoreError {
            kind,
            setting: setting.cloned(),
            photo: photo.cloned(),
            message: message.to_string(),
            key: message.key.clone(),
            values: message.values.clone(),
        }
    }
}
