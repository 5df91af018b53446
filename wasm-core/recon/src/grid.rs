//! Plain data shared by every stage: 2-D images and masks, 3-D fields on a
//! millimetre voxel grid, triangle meshes. Flat, row-major, no hidden padding.

/// An 8-bit grey image, row-major (`data[y * width + x]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Grey {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl Grey {
    pub fn new(width: usize, height: usize) -> Self {
        Grey { width, height, data: vec![0; width * height] }
    }
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> u8 {
        self.data[y * self.width + x]
    }
}

/// An 8-bit RGB image, row-major and interleaved (`data[(y * width + x) * 3 + c]`).
#[derive(Clone, Debug, PartialEq)]
pub struct Rgb {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl Rgb {
    pub fn new(width: usize, height: usize) -> Self {
        Rgb { width, height, data: vec![0; width * height * 3] }
    }
    /// One channel as a grey image.
    pub fn plane(&self, c: usize) -> Grey {
        Grey { width: self.width, height: self.height, data: self.data.iter().skip(c).step_by(3).copied().collect() }
    }
    /// Interleave three planes of one size.
    pub fn from_planes(r: &Grey, g: &Grey, b: &Grey) -> Self {
        let mut data = Vec::with_capacity(r.data.len() * 3);
        for i in 0..r.data.len() {
            data.extend_from_slice(&[r.data[i], g.data[i], b.data[i]]);
        }
        Rgb { width: r.width, height: r.height, data }
    }
    /// BT.601 luma, as JPEG's Y channel and scikit-image's rgb2gray weigh it.
    pub fn to_grey(&self) -> Grey {
        Grey {
            width: self.width,
            height: self.height,
            data: self
                .data
                .chunks_exact(3)
                .map(|p| ((299 * p[0] as u32 + 587 * p[1] as u32 + 114 * p[2] as u32 + 500) / 1000) as u8)
                .collect(),
        }
    }
}

/// A binary mask (0 or 1 per pixel), row-major, same layout as [`Grey`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

impl Mask {
    pub fn new(width: usize, height: usize) -> Self {
        Mask { width, height, data: vec![0; width * height] }
    }
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> bool {
        self.data[y * self.width + x] != 0
    }
    pub fn count(&self) -> usize {
        self.data.iter().filter(|&&v| v != 0).count()
    }
}

/// A scalar field sampled on a regular grid in millimetres: node (ix, iy, iz)
/// sits at `origin + spacing * (ix, iy, iz)`. Positive inside the object,
/// negative outside; the surface is the zero level set.
/// Layout: `data[(iz * ny + iy) * nx + ix]`.
#[derive(Clone, Debug)]
pub struct Field {
    pub nx: usize,
    pub ny: usize,
    pub nz: usize,
    pub origin: [f64; 3],
    pub spacing: f64,
    pub data: Vec<f32>,
}

impl Field {
    pub fn new(nx: usize, ny: usize, nz: usize, origin: [f64; 3], spacing: f64, fill: f32) -> Self {
        Field { nx, ny, nz, origin, spacing, data: vec![fill; nx * ny * nz] }
    }
    #[inline]
    pub fn index(&self, ix: usize, iy: usize, iz: usize) -> usize {
        (iz * self.ny + iy) * self.nx + ix
    }
    #[inline]
    pub fn get(&self, ix: usize, iy: usize, iz: usize) -> f32 {
        self.data[self.index(ix, iy, iz)]
    }
    #[inline]
    pub fn position(&self, ix: usize, iy: usize, iz: usize) -> [f64; 3] {
        [
            self.origin[0] + self.spacing * ix as f64,
            self.origin[1] + self.spacing * iy as f64,
            self.origin[2] + self.spacing * iz as f64,
        ]
    }
}

/// An indexed triangle mesh in millimetres. Triangles are counter-clockwise
/// seen from outside (outward normals by the right-hand rule).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub triangles: Vec<[u32; 3]>,
}
