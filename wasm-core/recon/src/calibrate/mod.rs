//! What the photos say about the set-up: the camera height from the base of
//! the object (and, as they are added, the camera's pose, the turn angles
//! and the scale).

pub mod camera_height;
pub mod direction;
pub mod initial;
