//! tomolimb's reconstruction core. Every stage is a pure function over plain
//! data with physical units attached; see README.md in this folder for the
//! map of modules and the conventions.

pub mod aop;
pub mod axis;
pub mod calibrate;
pub mod camera;
pub mod compare;
pub mod decode;
pub mod diagnostics;
pub mod error;
pub mod faint_edges;
pub mod grid;
pub mod measure;
pub mod mesh;
pub mod messages;
pub mod method;
pub mod overlay;
pub mod photo_check;
pub mod pipeline;
pub mod prepare;
pub mod radon;
pub mod rectify;
pub mod report;
pub mod rig;
pub mod segment;
pub mod settings;
pub mod silhouette;
pub mod stl;
#[cfg(test)]
mod test_shapes;

pub use error::{ReconError, Result};
