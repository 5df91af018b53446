//! tomolimb's reconstruction core. Every stage is a pure function over plain
//! data with physical units attached; see README.md in this folder for the
//! map of modules and the conventions.

pub mod camera;
pub mod error;
pub mod grid;
pub mod segment;

pub use error::{ReconError, Result};
