//! STL in and out, millimetres. Binary is written; binary and ASCII are read.
//! Reading welds bit-identical vertices so the result is an indexed mesh whose
//! connectivity (closedness, components) can be checked.

use crate::grid::Mesh;
use crate::{ReconError, Result};
use glam::Vec3;
use std::collections::HashMap;

/// Binary STL: 80-byte header, u32 count, 50 bytes per facet (normal, three
/// vertices, u16 attribute), little-endian. Normals come from the geometry.
pub fn write_binary(mesh: &Mesh, header: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * mesh.triangles.len());
    let mut h = [0u8; 80];
    let hb = header.as_bytes();
    // A header starting with "solid" fools naive readers into ASCII mode.
    let skip = if hb.len() >= 5 && hb[..5].eq_ignore_ascii_case(b"solid") { 5 } else { 0 };
    let hb = &hb[skip..];
    let n = hb.len().min(80);
    h[..n].copy_from_slice(&hb[..n]);
    out.extend_from_slice(&h);
    out.extend_from_slice(&(mesh.triangles.len() as u32).to_le_bytes());
    let p = |i: u32| mesh.positions.get(i as usize).copied().unwrap_or([0.0; 3]);
    for t in &mesh.triangles {
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        for v in facet_normal(a, b, c).iter().chain(a.iter()).chain(b.iter()).chain(c.iter()) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

/// The unit normal by the right-hand rule: the edges as f32 differences of
/// the corners, the cross product in f64; zero for a degenerate facet.
fn facet_normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> [f32; 3] {
    let (a, b, c) = (Vec3::from(a), Vec3::from(b), Vec3::from(c));
    let n = (b - a).as_dvec3().cross((c - a).as_dvec3());
    let len = n.length();
    if len > 0.0 {
        (n / len).as_vec3().to_array()
    } else {
        [0.0; 3]
    }
}

/// Read a binary or ASCII STL. `name` is used in error messages.
pub fn read(bytes: &[u8], name: &str) -> Result<Mesh> {
    let not_stl = |why: &str| ReconError::input(name, format!("is not an STL file ({why})"));
    // The size check is the reliable test: many binary exporters start the
    // header with "solid" too.
    if bytes.len() >= 84 {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        if bytes.len() as u64 == 84 + 50 * n {
            return read_binary(&bytes[84..], n as usize, name);
        }
    }
    if looks_ascii(bytes) {
        return read_ascii(bytes, name);
    }
    if bytes.len() < 84 {
        return Err(not_stl("too short for a binary STL and not ASCII STL text"));
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
    let expected = 84 + 50 * n;
    // Only call it truncated when what is there reads as facets; random
    // bytes also announce more triangles than they hold.
    if (bytes.len() as u64) < expected && plausible_facets(&bytes[84..]) {
        Err(ReconError::input(
            name,
            format!(
                "is truncated: its header announces {n} triangles ({expected} bytes) but the file has {} bytes",
                bytes.len()
            ),
        ))
    } else {
        Err(not_stl(&format!(
            "{} bytes where a binary STL of {n} triangles has {expected}, and it is not ASCII STL text",
            bytes.len()
        )))
    }
}

/// The complete facets present (up to 20) have finite coordinates and unit
/// or zero normals, and there is at least one.
fn plausible_facets(body: &[u8]) -> bool {
    let f32s = |f: &[u8]| -> Vec<f32> {
        f[..48].chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect()
    };
    let facets: Vec<&[u8]> = body.chunks_exact(50).take(20).collect();
    !facets.is_empty()
        && facets.iter().all(|f| {
            let v = f32s(f);
            let n2 = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64;
            v.iter().all(|x| x.is_finite() && x.abs() < 1e7) && (n2 == 0.0 || (0.8..1.2).contains(&n2))
        })
}

fn looks_ascii(bytes: &[u8]) -> bool {
    let start = bytes.iter().position(|b| !b.is_ascii_whitespace()).unwrap_or(bytes.len());
    let rest = &bytes[start..];
    rest.len() >= 5 && rest[..5].eq_ignore_ascii_case(b"solid") && bytes.iter().all(|&b| b.is_ascii() && b != 0)
}

fn read_binary(body: &[u8], n: usize, name: &str) -> Result<Mesh> {
    let mut w = Welder::new(name);
    for f in body.chunks_exact(50) {
        let mut v = [[0f32; 3]; 3];
        for (k, vk) in v.iter_mut().enumerate() {
            for (c, x) in vk.iter_mut().enumerate() {
                let o = 12 + 12 * k + 4 * c;
                *x = f32::from_le_bytes([f[o], f[o + 1], f[o + 2], f[o + 3]]);
            }
        }
        w.triangle(v)?;
    }
    debug_assert_eq!(body.len(), 50 * n);
    w.finish()
}

fn read_ascii(bytes: &[u8], name: &str) -> Result<Mesh> {
    // looks_ascii checked every byte is ASCII, so this cannot fail.
    let text = std::str::from_utf8(bytes).map_err(|_| ReconError::input(name, "is not an STL file (not text)"))?;
    let bad =
        |line: usize, why: &str| ReconError::input(name, format!("is not a valid ASCII STL file (line {line}: {why})"));
    let mut w = Welder::new(name);
    let mut verts: Vec<[f32; 3]> = Vec::with_capacity(3);
    for (i, line) in text.lines().enumerate() {
        let mut tok = line.split_whitespace();
        let Some(key) = tok.next() else { continue };
        match key.to_ascii_lowercase().as_str() {
            "vertex" => {
                let mut v = [0f32; 3];
                for x in v.iter_mut() {
                    let t = tok.next().ok_or_else(|| bad(i + 1, "vertex needs three numbers"))?;
                    *x = t.parse::<f32>().map_err(|_| bad(i + 1, &format!("'{t}' is not a number")))?;
                }
                verts.push(v);
            }
            "endloop" => {
                if verts.len() != 3 {
                    return Err(bad(i + 1, &format!("a facet has {} vertices, not 3", verts.len())));
                }
                w.triangle([verts[0], verts[1], verts[2]])?;
                verts.clear();
            }
            "solid" | "facet" | "outer" | "endfacet" | "endsolid" => {}
            other => return Err(bad(i + 1, &format!("unexpected '{other}'"))),
        }
    }
    w.finish()
}

/// Collects facets, merging vertices with identical coordinates.
struct Welder<'a> {
    name: &'a str,
    mesh: Mesh,
    index: HashMap<[u32; 3], u32>,
    facets: usize,
}

impl<'a> Welder<'a> {
    fn new(name: &'a str) -> Self {
        Welder { name, mesh: Mesh::default(), index: HashMap::new(), facets: 0 }
    }

    fn triangle(&mut self, v: [[f32; 3]; 3]) -> Result<()> {
        self.facets += 1;
        let mut t = [0u32; 3];
        for (k, p) in v.iter().enumerate() {
            if p.iter().any(|x| !x.is_finite()) {
                return Err(ReconError::input(
                    self.name,
                    format!("has a non-finite (NaN or infinite) coordinate in triangle {}", self.facets),
                ));
            }
            // +0.0 and -0.0 are the same point.
            let key = p.map(|x| if x == 0.0 { 0 } else { x.to_bits() });
            let next = self.mesh.positions.len() as u32;
            t[k] = *self.index.entry(key).or_insert_with(|| {
                self.mesh.positions.push(*p);
                next
            });
        }
        // Facets with a repeated corner carry no area and break edge counting.
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            self.mesh.triangles.push(t);
        }
        Ok(())
    }

    fn finish(self) -> Result<Mesh> {
        if self.mesh.triangles.is_empty() {
            let why = if self.facets == 0 { "has zero triangles" } else { "has only degenerate triangles" };
            return Err(ReconError::input(self.name, why));
        }
        Ok(self.mesh)
    }
}
