// Clinic photo sets (issue 8): the real limb shapes photographed as a
// low-resource clinic would, on a hand-turned lazy Susan in front of
// whatever wall there is, with a phone on a tripod: the camera looking down
// a few degrees and a little rolled, barrel distortion, a visible turntable
// disc with angle marks, walls of any colour (one a cloth sweep), a room
// light with soft shadows, hand-turned steps up to 2 degrees off, auto
// exposure and white balance changing from photo to photo.
//
// Same geometry as cases.mjs (2000 x 1500, about 0.5 mm per pixel at the
// axis, OpenLimbTT version-2025-04), but every 35 mm-equivalent focal
// length is NOT a whole number of millimetres: EXIF holds whole
// millimetres, so the focal length the photos claim is 0.5-2 % off, as with
// real phones (truth.json has both: calibration.focal_35mm and
// exif_focal_35mm). Each pitched camera stands higher, so it still aims at
// about the middle of the limb.
//
// `clinicRenderArgs(c)` gives the renderer arguments (cases.mjs fields
// through lib.mjs's renderArgs, then the clinic flags); `node
// bench/validate/render-clinic.mjs` renders them.
import { renderArgs } from './lib.mjs';

const base = { width: 2000, height: 1500, noise: 2, blur: 0.6, quality: 90 };
/** Camera height that aims a camera pitched `pitch_deg` down at height `aim_mm` on the axis. */
const heightFor = (distance_mm, pitch_deg, aim_mm) => Math.round(aim_mm + distance_mm * Math.tan((pitch_deg * Math.PI) / 180));
const mk = (c) => ({ ...base, ...c });

export const CLINIC_CASES = [
  // A grey painted wall lit from the ceiling, white disc with marks, camera 4 degrees down.
  mk({
    name: 'clinic-grey-wall', shape: 'Mean_Skin_Shape.stl', scale_mm: 381, distance_mm: 750, focal_35mm: 25.7, views: 36,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(750, 4, 115),
    clinic: {
      'pitch-deg': 4, 'roll-deg': 0.5, 'k1': -0.02, 'background': '150,150,148', 'background-gradient': 0.2, 'vignette': 0.15,
      'disc-radius-mm': 160, 'disc-colour': 'white', 'disc-marks-deg': 10,
      'light-azimuth-deg': 25, 'light-elevation-deg': 60, 'ambient': 0.3,
      'turn-error-deg': 1, 'exposure': 0.05, 'white-balance': 0.02, 'colour': 'plaster',
    },
  }),
  // A white wall behind a black disc, stronger barrel distortion, 2 degree turn errors, clockwise.
  mk({
    name: 'clinic-white-wall', shape: '102m.stl', scale_mm: 340, distance_mm: 650, focal_35mm: 22.4, views: 36,
    direction: 'cw', light: 'room', camera_height_mm: heightFor(650, 6, 95), axis_offset_mm: 4, tilt_deg: 0.5,
    clinic: {
      'pitch-deg': 6, 'roll-deg': -1, 'k1': -0.04, 'background': '228,225,218', 'background-gradient': 0.15, 'vignette': 0.2,
      'disc-radius-mm': 150, 'disc-colour': 'black', 'disc-marks-deg': 10,
      'light-azimuth-deg': -30, 'light-elevation-deg': 55, 'ambient': 0.3,
      'turn-error-deg': 2, 'exposure': 0.1, 'white-balance': 0.03, 'colour': 'skin',
    },
  }),
  // A blue woven cloth sweep with folds, wooden disc, camera 8 degrees down.
  mk({
    name: 'clinic-blue-cloth', shape: '1m20.stl', scale_mm: 360, distance_mm: 700, focal_35mm: 24.2, views: 36,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(700, 8, 90),
    clinic: {
      'pitch-deg': 8, 'roll-deg': 1, 'k1': -0.03, 'background': '60,80,130', 'background-gradient': 0.3, 'cloth': 1, 'vignette': 0.25,
      'disc-radius-mm': 170, 'disc-colour': 'wood', 'disc-marks-deg': 10,
      'light-azimuth-deg': 40, 'light-elevation-deg': 50, 'ambient': 0.3,
      'turn-error-deg': 1.5, 'exposure': 0.08, 'white-balance': 0.03, 'colour': 'plaster',
    },
  }),
  // No disc in view (the table edge is below the frame): a green wall, strong barrel distortion.
  mk({
    name: 'clinic-green-wall-no-disc', shape: '1p20.stl', scale_mm: 400, distance_mm: 800, focal_35mm: 27.6, views: 36,
    direction: 'cw', light: 'room', camera_height_mm: heightFor(800, 2, 160), axis_offset_mm: -5, tilt_deg: 0.3,
    clinic: {
      'pitch-deg': 2, 'roll-deg': 0.3, 'k1': -0.05, 'background': '120,140,108', 'background-gradient': 0.25, 'vignette': 0.2,
      'light-azimuth-deg': 15, 'light-elevation-deg': 40, 'ambient': 0.3,
      'turn-error-deg': 2, 'exposure': 0.1, 'white-balance': 0.04, 'colour': 'skin',
    },
  }),
  // 16 views 23.5 degrees apart: 376 degrees in all (the last view past the first), a white
  // plaster model on a dark cloth, as in the public 16-view plaster set the issue was tried on.
  mk({
    name: 'clinic-16-views-376', shape: 'Mean_Skin_Shape.stl', scale_mm: 410, distance_mm: 800, focal_35mm: 27.3, views: 16,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(800, 5, 125),
    clinic: {
      'step-deg': 23.5, 'turn-error-deg': 1, 'pitch-deg': 5, 'roll-deg': 0.6, 'k1': -0.025,
      'background': '46,44,48', 'background-gradient': 0.2, 'cloth': 0.8, 'vignette': 0.15,
      'disc-radius-mm': 165, 'disc-colour': 'white', 'disc-marks-deg': 10,
      'light-azimuth-deg': 30, 'light-elevation-deg': 55, 'ambient': 0.3, 'exposure': 0.06, 'white-balance': 0.02, 'colour': 'plaster',
    },
  }),
  // What no photo can measure, and must say so: the same 376-degree set on a beige wall that the
  // white plaster's lit top matches (175,171,162 against 175,170,160). Its target is the warning
  // (expect_warning), not the figures, which the table prints beside it.
  mk({
    name: 'clinic-camouflage-376', expect_warning: 'core.warning.top_fades', shape: 'Mean_Skin_Shape.stl', scale_mm: 410, distance_mm: 800, focal_35mm: 27.3, views: 16,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(800, 5, 125),
    clinic: {
      'step-deg': 23.5, 'turn-error-deg': 1, 'pitch-deg': 5, 'roll-deg': 0.6, 'k1': -0.025,
      'background': '175,170,160', 'background-gradient': 0.2, 'vignette': 0.15,
      'disc-radius-mm': 165, 'disc-colour': 'white', 'disc-marks-deg': 10,
      'light-azimuth-deg': 30, 'light-elevation-deg': 55, 'ambient': 0.3, 'exposure': 0.06, 'white-balance': 0.02, 'colour': 'plaster',
    },
  }),
  // A dark wall and a low window light from the side: long soft shadows, low contrast.
  mk({
    name: 'clinic-dark-wall-window', shape: 'Mean_Skin_Shape.stl', scale_mm: 381, distance_mm: 750, focal_35mm: 26.4, views: 36,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(750, 3, 115),
    clinic: {
      'pitch-deg': 3, 'roll-deg': -0.5, 'k1': -0.03, 'background': '58,56,60', 'background-gradient': -0.15, 'vignette': 0.2,
      'disc-radius-mm': 160, 'disc-colour': 'grey', 'disc-marks-deg': 10,
      'light-azimuth-deg': 75, 'light-elevation-deg': 30, 'light-size-deg': 20, 'ambient': 0.35,
      'turn-error-deg': 1.5, 'exposure': 0.08, 'white-balance': 0.03, 'colour': 'plaster',
    },
  }),
  // Everything at once: beige cloth, offset and tilted axis, pitch, roll, k1 and k2, vignetting,
  // wooden disc with marks, soft shadows, 2 degree turn errors, 10 % exposure swings, white balance.
  mk({
    name: 'clinic-everything', shape: '102p.stl', scale_mm: 420, distance_mm: 850, focal_35mm: 29.4, views: 36,
    direction: 'ccw', light: 'room', camera_height_mm: heightFor(850, 7, 135), axis_offset_mm: 6, tilt_deg: 0.8,
    noise: 3, blur: 0.8, quality: 85,
    clinic: {
      'pitch-deg': 7, 'roll-deg': 1.5, 'k1': -0.045, 'k2': 0.01, 'background': '170,150,120', 'background-gradient': 0.35, 'cloth': 1.2,
      'vignette': 0.3, 'disc-radius-mm': 180, 'disc-colour': 'wood', 'disc-marks-deg': 10,
      'light-azimuth-deg': -35, 'light-elevation-deg': 45, 'light-size-deg': 12, 'ambient': 0.3,
      'turn-error-deg': 2, 'exposure': 0.1, 'white-balance': 0.04, 'colour': 'skin',
    },
  }),
];

/** Renderer arguments of a clinic case: the cases.mjs ones, then the clinic flags. */
export function clinicRenderArgs(c) {
  const a = renderArgs(c);
  for (const [flag, value] of Object.entries(c.clinic ?? {})) a.push(`--${flag}`, String(value));
  return a;
}
