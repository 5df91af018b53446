//! tomolimb's reconstruction core. Every stage is a pure function over plain
//! data with physical units attached; see README.md in this folder for the
//! map of modules and the conventions.

pub mod axis;
pub mod base;
pub mod camera;
pub mod decode;
pub mod error;
pub mod fbp;
pub mod fbp_method;
pub mod grid;
pub mod hull;
pub mod measure;
pub mod mesh;
pub mod pipeline;
pub mod render;
pub mod report;
pub mod segment;
pub mod settings;
pub mod silhouette;
pub mod stl;

pub use error::{ReconError, Result};
