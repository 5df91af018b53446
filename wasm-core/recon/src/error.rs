//! Errors are values written for the user: one plain sentence naming the
//! file (or flag) and the problem. Nothing in the core panics on user data.

use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum ReconError {
    /// A named input (photo file, STL, ...) could not be used.
    Input { name: String, problem: String },
    /// A parameter is out of range or inconsistent.
    Parameter { name: String, problem: String },
    /// The photos were readable but the reconstruction cannot proceed.
    Reconstruction(String),
}

impl ReconError {
    pub fn input(name: impl Into<String>, problem: impl Into<String>) -> Self {
        ReconError::Input { name: name.into(), problem: problem.into() }
    }
    pub fn parameter(name: impl Into<String>, problem: impl Into<String>) -> Self {
        ReconError::Parameter { name: name.into(), problem: problem.into() }
    }
    pub fn reconstruction(problem: impl Into<String>) -> Self {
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
            ReconError::Parameter { name, problem } => write!(f, "{name}: {problem}"),
            ReconError::Reconstruction(p) => write!(f, "{p}"),
        }
    }
}

impl std::error::Error for ReconError {}

pub type Result<T> = std::result::Result<T, ReconError>;
