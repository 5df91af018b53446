//! The key light: a distant light fixed in the world (the model and the
//! turntable disc turn under it), of some angular size so the shadows it
//! casts on the disc have a soft edge. `front` and `side` sit near the
//! camera as they always have; `room` is anywhere in the room (a ceiling
//! lamp, a window).

use super::shapes::normalize;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Unit vector towards the light, world frame.
    pub towards: [f64; 3],
    /// Angular diameter of the light seen from the model, radians (0: a
    /// point light and hard shadows). Only shadows depend on it.
    pub size_rad: f64,
}

/// A ceiling lamp with a diffuser or a small window, seen from the table.
pub const DEFAULT_SIZE_DEG: f64 = 8.0;

impl Light {
    /// From near the camera, a little above it.
    pub fn front() -> Self {
        Light { towards: normalize([0.0, 0.25, 1.0]), size_rad: DEFAULT_SIZE_DEG.to_radians() }
    }
    /// From the side (+x for `sign` > 0, -x otherwise), a little in front and
    /// above, so the far side of the limb is in shade (ambient only).
    pub fn side(sign: f64) -> Self {
        Light { towards: normalize([sign.signum(), 0.3, 0.35]), size_rad: DEFAULT_SIZE_DEG.to_radians() }
    }
    /// From the room: `azimuth_deg` from the camera's side of the table
    /// towards the right of the photo (+x; 90 is from the right, 180 from
    /// behind the model), `elevation_deg` above the horizontal (90: straight
    /// above the table).
    pub fn room(azimuth_deg: f64, elevation_deg: f64) -> Self {
        let (sa, ca) = azimuth_deg.to_radians().sin_cos();
        let (se, ce) = elevation_deg.to_radians().sin_cos();
        Light { towards: normalize([sa * ce, se, ca * ce]), size_rad: DEFAULT_SIZE_DEG.to_radians() }
    }
    /// Azimuth and elevation of `towards`, degrees (for truth files).
    pub fn azimuth_elevation_deg(&self) -> (f64, f64) {
        let t = self.towards;
        (t[0].atan2(t[2]).to_degrees(), t[1].clamp(-1.0, 1.0).asin().to_degrees())
    }
}
