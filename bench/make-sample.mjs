#!/usr/bin/env node
// Regenerates the app's bundled sample, web/public/sample/ (issue 3, item 7):
// 36 photos of the OpenLimbTT 2025-04 mean limb (Mean_Skin_Shape x 381 mm)
// rendered by tomolimb-render, plus sample.json (calibration and exact
// truth), LICENSE (CC-BY-SA-4.0) and README.md (how it was made,
// attribution). Deterministic: the same renderer gives the same bytes.
//   node bench/make-sample.mjs        (after node scripts/setup.mjs --build)
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { buildTools, bins, root, openlimb } from './validate/lib.mjs';

const out = join(root, 'web/public/sample');
const ATTRIBUTION =
  'Rendered from the OpenLimbTT version-2025-04 mean residual-limb shape (Mean_Skin_Shape, scaled by a 381 mm tibia length). ' +
  'OpenLimbTT: F.E. Sunderland et al., "OpenLimbTT, a Transtibial Residual Limb Shape Model for Prosthetics Simulation and Design", ' +
  'medRxiv 2024.11.27.24317622, University of Southampton (github.com/abel-research/OpenLimbTT), CC-BY-SA-4.0.';

// The clinic set-up: 750 mm from the axis, camera level at mid-height
// (123 mm of the 245 mm limb), a phone's 28 mm-equivalent lens, 36 views.
const stl = join(openlimb, 'Mean_Skin_Shape.stl');
const flags = [
  '--stl', stl, '--scale-mm', '381', '--views', '36', '--distance-mm', '750', '--camera-height-mm', '123',
  '--focal-35mm', '28', '--width', '1600', '--height', '1200', '--direction', 'ccw', '--light', 'front',
  '--noise', '3', '--blur', '0.5', '--colour', 'plaster', '--format', 'jpg', '--quality', '85', '--seed', '7',
];

function main() {
  buildTools();
  const tmp = mkdtempSync(join(tmpdir(), 'tomolimb-sample-'));
  try {
    // Levels: every 20 mm from 20 mm below the top, as the app's defaults.
    const probe = spawnSync(bins.render, [...flags, '--views', '1', '--width', '64', '--height', '48', '--focal-35mm', '28', '--out', join(tmp, 'probe')], { encoding: 'utf8' });
    if (probe.status !== 0) throw new Error(probe.stderr);
    const h = JSON.parse(readFileSync(join(tmp, 'probe/truth.json'), 'utf8')).height_mm;
    const levels = [];
    // Up to 10 mm below the tip, as tomolimb's default levels (measure/levels.rs TIP_MM).
    for (let y = 20; y <= h - 10; y += 20) levels.push(y);
    const args = [...flags, '--levels-mm', levels.join(',')];
    const r = spawnSync(bins.render, [...args, '--out', join(tmp, 'set')], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(r.stderr);
    const truth = JSON.parse(readFileSync(join(tmp, 'set/truth.json'), 'utf8'));
    rmSync(out, { recursive: true, force: true });
    mkdirSync(out, { recursive: true });
    for (const f of truth.files) copyFileSync(join(tmp, 'set', f), join(out, f));
    const c = truth.calibration;
    const sample = {
      calibration: {
        distance_mm: c.distance_mm,
        camera_height_mm: c.camera_height_mm,
        focal_px: Number(c.focal_px_from_exif.toFixed(3)),
        views: c.views,
        direction: c.direction,
      },
      truth: {
        height_mm: Number(truth.height_mm.toFixed(3)),
        volume_ml: Number(truth.volume_ml.toFixed(3)),
        levels: truth.levels.map((l) => ({
          height_mm: l.height_mm,
          circumference_mm: Number(l.circumference_mm.toFixed(3)),
          area_mm2: Number(l.area_mm2.toFixed(2)),
          width_a_mm: Number(l.width_a_mm.toFixed(3)),
          width_b_mm: Number(l.width_b_mm.toFixed(3)),
        })),
      },
      photos: truth.files,
      attribution: ATTRIBUTION,
      license: 'CC-BY-SA-4.0',
    };
    writeFileSync(join(out, 'sample.json'), JSON.stringify(sample, null, 2) + '\n');
    copyFileSync(join(openlimb, '../DATA-LICENSE'), join(out, 'LICENSE'));
    const bytes = truth.files.reduce((s, f) => s + statSync(join(out, f)).size, 0);
    const shown = args.map((a) => (a === stl ? '"$OPENLIMB/version-2025-04/Mean_Skin_Shape.stl"' : a)).join(' ');
    writeFileSync(join(out, 'README.md'), readme(sample, shown, bytes));
    process.stdout.write(`make-sample: wrote ${truth.files.length} photos (${(bytes / 1e6).toFixed(2)} MB), sample.json, LICENSE, README.md to ${relative(root, out)}\n`);
  } finally {
    rmSync(tmp, { recursive: true, force: true });
  }
}

function readme(s, cmd, bytes) {
  const c = s.calibration;
  const rows = s.truth.levels.map((l) => `| ${l.height_mm} | ${l.circumference_mm.toFixed(1)} | ${l.area_mm2.toFixed(0)} | ${l.width_a_mm.toFixed(1)} | ${l.width_b_mm.toFixed(1)} |`).join('\n');
  return `# The bundled sample: a residual-limb model on a turntable

36 photos (\`view_000.jpg\` ... \`view_035.jpg\`, 1600 x 1200, JPEG quality 85,
${(bytes / 1e6).toFixed(1)} MB in all) of the OpenLimbTT version-2025-04 mean
transtibial residual limb, as a clinic would take them: a plaster-coloured
model on a turntable in front of a black background, turned 10° counter-
clockwise (seen from above) between photos, a phone on a tripod ${c.distance_mm} mm from
the turntable axis, level, ${c.camera_height_mm} mm above the turntable top (about mid-height),
28 mm-equivalent lens (EXIF FocalLengthIn35mmFilm = 28, focal ${c.focal_px} px), light from
near the camera, a little sensor noise (sigma 3 grey levels) and lens blur
(0.5 px). They are rendered, not photographed, so the true measurements are
exact: \`sample.json\` holds them with the calibration to type in.

The web app loads this folder with one click; its browser tests compare
the reconstruction with \`sample.json\`'s \`truth\`.

## Truth (\`sample.json\`)

Height ${s.truth.height_mm.toFixed(1)} mm, volume ${s.truth.volume_ml.toFixed(1)} ml. Sections of the exact closed solid in the
pose of the first photo (\`width_a\` left-right, \`width_b\` towards the camera):

| level mm | circumference mm | area mm² | width_a mm | width_b mm |
|---|---|---|---|---|
${rows}

## How it was made

\`node bench/make-sample.mjs\` (after \`node scripts/setup.mjs --build\`) runs the
project's renderer (wasm-core/testkit, \`tomolimb-render\`) as

\`\`\`
tomolimb-render ${cmd} --out web/public/sample
\`\`\`

with \`$OPENLIMB\` = the OpenLimbTT data folder (/work/shared/data/openlimb
here). The renderer keeps the skin, closes the open proximal end with a
plane 5 mm inside the cut and stands the model on it, scales the normalised
shape by 381 mm, and writes the truth; the script copies the photos and writes
\`sample.json\`, this README and \`LICENSE\`.

To reconstruct it from the command line:

\`\`\`
npm run --silent tomolimb -- reconstruct web/public/sample --out out/sample --distance-mm ${c.distance_mm} --camera-height-mm ${c.camera_height_mm}
\`\`\`

## Attribution and licence

${s.attribution}

The photos are an adaptation of the OpenLimbTT shape and are shared under the
same licence, CC-BY-SA-4.0 (\`LICENSE\`). The rest of tomolimb is MIT.
`;
}

main();
