// The validation cases of `npm run validate` (issue 3, item 4). Photos are
// 2000 x 1500 with a whole-millimetre 35 mm-equivalent focal length chosen so
// the axis is seen at about 0.5 mm per pixel (EXIF then holds the exact
// focal length). OpenLimbTT version-2025-04: Mean_Skin_Shape is the skin
// alone; 102m, 102p, 1m20, 1p20 are skin plus bones, of which the renderer
// keeps the largest part, the skin.

/** Whole-mm 35 mm focal length giving about 0.5 mm/px at the axis on 2000 x 1500. */
export const focalFor = (distance_mm) => Math.round(distance_mm / (0.5 * (2500 / 43.27)));

const base = { width: 2000, height: 1500 };
const mk = (c) => ({ ...base, focal_35mm: focalFor(c.distance_mm), ...c });

export const CASES = [
  mk({ name: 'mean-381', shape: 'Mean_Skin_Shape.stl', scale_mm: 381, distance_mm: 750, views: 36, direction: 'ccw', light: 'front', axis_offset_mm: 0, tilt_deg: 0, noise: 2, blur: 0.5, quality: 92 }),
  mk({ name: '102m-340', shape: '102m.stl', scale_mm: 340, distance_mm: 650, views: 24, direction: 'cw', light: 'side', axis_offset_mm: 4, tilt_deg: 0.5, noise: 3, blur: 0.7, quality: 85 }),
  mk({ name: '102p-420', shape: '102p.stl', scale_mm: 420, distance_mm: 850, views: 72, direction: 'ccw', light: 'front', axis_offset_mm: -10, tilt_deg: 1, noise: 2, blur: 1, quality: 90 }),
  mk({ name: '1m20-360', shape: '1m20.stl', scale_mm: 360, distance_mm: 700, views: 36, direction: 'cw', light: 'side', axis_offset_mm: 7, tilt_deg: -0.8, noise: 4, blur: 0.6, quality: 80 }),
  mk({ name: '1p20-400', shape: '1p20.stl', scale_mm: 400, distance_mm: 800, views: 36, direction: 'ccw', light: 'side', axis_offset_mm: -5, tilt_deg: 0.3, noise: 3, blur: 0.8, quality: 88 }),
  mk({ name: 'mean-410', shape: 'Mean_Skin_Shape.stl', scale_mm: 410, distance_mm: 800, views: 72, direction: 'cw', light: 'side', axis_offset_mm: 10, tilt_deg: 1, noise: 3, blur: 1, quality: 85 }),
  mk({ name: '102m-380', shape: '102m.stl', scale_mm: 380, distance_mm: 720, views: 36, direction: 'ccw', light: 'front', axis_offset_mm: 2, tilt_deg: -0.4, noise: 2, blur: 0.5, quality: 95 }),
];

/**
 * The thesis reproduction runs on the same shapes (at each shape's first
 * scale above) photographed as the thesis did: 36 views, the turntable axis
 * through the image centre and upright, front light, 750 mm. The mean limb at
 * 381 mm is then exactly the first case (one render, cached).
 */
export function thesisSets() {
  const seen = new Set();
  const out = [];
  for (const c of CASES) {
    if (seen.has(c.shape)) continue;
    seen.add(c.shape);
    out.push(mk({ name: `thesis-${c.name}`, shape: c.shape, scale_mm: c.scale_mm, distance_mm: 750, views: 36, direction: 'ccw', light: 'front', axis_offset_mm: 0, tilt_deg: 0, noise: 2, blur: 0.5, quality: 92 }));
  }
  return out;
}

/** The working width of `fbp` in the main table: about 1 mm/px (FBP and its mesh cost grow fast with resolution). */
export const FBP_WORKING_WIDTH = 1000;
/** The thesis's working image: 309 x 232 px. */
export const THESIS_WORKING_WIDTH = 309;
