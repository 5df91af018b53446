//! The two reconstruction methods, each silhouettes in and a field on a mm
//! grid out (positive inside, zero level set the surface):
//!
//! - [`hull`], the default: the visual hull from signed distance maps.
//! - [`fbp`], the 2017 thesis method as published: inverse Radon per row.

pub mod fbp;
pub mod hull;
