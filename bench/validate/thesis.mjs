// Issue 3, item 8: the thesis's own analyses, both methods side by side
// (`npm run validate -- --thesis`). The mean limb (Mean_Skin_Shape x 381 mm),
// 2000 x 1500 photos at about 0.5 mm/px, front light, axis centred, as the
// first validation case.
//  (a) PSNR of reconstructed cross-sections against the true sections, 18, 36,
//      72 and 180 views (tomolimb-thesis psnr; 18 views are every 10th photo of
//      the 180-view set, the others are rendered as such).
//  (b) Modified Hausdorff distance between each photo's silhouette and that of
//      the same photo with salt-and-pepper noise, at 700, 750 and 800 mm,
//      Otsu (thesis) vs Auto (tomolimb), on the 309 x 232 working image the
//      thesis used (tomolimb-thesis mhd).
//  (c) Height and the two widths at 25, 50 and 75 % of the height, % errors,
//      at 700, 750 and 800 mm, thesis fbp vs hull.
import { join } from 'node:path';
import { CASES, focalFor, THESIS_WORKING_WIDTH } from './cases.mjs';
import { renderCached, subsample, runCli, compare, fmt, table, thesisTool, openlimb } from './lib.mjs';

const DENSITIES = [0.01, 0.02, 0.05, 0.1, 0.2, 0.3];
const DISTANCES = [700, 750, 800];

export async function runThesis({ log, outRoot, hullArgs, thesisArgs }) {
  const mean = CASES[0];
  const out = {};
  const methods = [
    ['thesis fbp', thesisArgs, 'thesis'],
    ['hull', hullArgs, 'hull'],
  ];

  // (a) PSNR against the number of views.
  const set36 = renderCached(mean, { log });
  const set72 = renderCached({ ...mean, name: 'mean-381-72', views: 72 }, { log });
  const set180 = renderCached({ ...mean, name: 'mean-381-180', views: 180 }, { log });
  const bySize = [
    [18, subsample(set180, 10, 18), set180.truth],
    [36, set36.dir, set36.truth],
    [72, set72.dir, set72.truth],
    [180, set180.dir, set180.truth],
  ];
  const psnrRows = [['views', 'method', 'mean PSNR dB', 'min PSNR dB', 'max PSNR dB', 'volume %', 'seconds']];
  out.psnr = [];
  for (const [views, dir, truth] of bySize) {
    for (const [label, args, tag] of methods) {
      log(`(a) ${views} views: ${label}`);
      const run = runCli(dir, join(outRoot, `psnr-${views}-${tag}`), args(truth));
      if (!run.ok) {
        psnrRows.push([String(views), label, 'failed', '', '', '', fmt(run.seconds, 1)]);
        continue;
      }
      const p = thesisTool(['psnr', '--stl', join(openlimb, mean.shape), '--scale-mm', String(mean.scale_mm), '--model', join(run.out, 'model.stl'), '--levels-mm', truth.levels.map((l) => l.height_mm).join(','), '--grid-mm', '0.5']);
      const dbs = p.levels.map((l) => l.psnr_db).filter(Number.isFinite);
      const cmp = compare(run.report, truth);
      psnrRows.push([String(views), label, p.mean_psnr_db.toFixed(2), Math.min(...dbs).toFixed(2), Math.max(...dbs).toFixed(2), fmt(cmp.volume), run.seconds.toFixed(1)]);
      out.psnr.push({ views, method: label, ...p, volume_pct: cmp.volume });
    }
  }
  process.stdout.write(
    `\nThesis analysis (a): PSNR of cross-sections vs the true sections (mean limb x 381 mm, 750 mm; binary sections on a 0.5 mm grid 1.25x the section's size; levels every 20 mm)\n\n${table(psnrRows)}\n`,
  );

  // (c) sets at three distances, levels at 25/50/75 % of the true height.
  const H = set36.truth.height_mm;
  const fr = [0.25, 0.5, 0.75].map((f) => Math.round(f * H * 10) / 10);
  const sets = DISTANCES.map((d) => renderCached({ ...mean, name: `mean-381-${d}`, distance_mm: d, focal_35mm: focalFor(d), levels_mm: fr }, { log }));

  // (b) modified Hausdorff distance under salt-and-pepper noise.
  const mhdRows = [['distance mm', 'segmentation', ...DENSITIES.map((d) => `d=${d}`)]];
  out.mhd = [];
  for (const [i, d] of DISTANCES.entries()) {
    const set = sets[i];
    log(`(b) ${d} mm: salt and pepper`);
    const mmpp = set.truth.calibration.mm_per_px * (set.truth.calibration.width / THESIS_WORKING_WIDTH);
    const r = thesisTool(['mhd', '--photos', set.dir, '--width', String(THESIS_WORKING_WIDTH), '--densities', DENSITIES.join(','), '--mm-per-px', String(mmpp)]);
    for (const [mode, label] of [['otsu', 'Otsu (thesis)'], ['auto', 'Auto (tomolimb)']]) {
      mhdRows.push([String(d), label, ...r[mode].map((x) => (Number.isFinite(x.mhd_px) ? `${x.mhd_px.toFixed(3)} px` + (x.failed ? ` (${x.failed} failed)` : '') : `failed ${x.failed}`))]);
    }
    out.mhd.push({ distance_mm: d, mm_per_px: mmpp, ...r });
  }
  process.stdout.write(
    `\nThesis analysis (b): modified Hausdorff distance (Dubuisson & Jain 1994), clean vs salt-and-pepper silhouette, mean over the 36 photos, on the ${THESIS_WORKING_WIDTH} x 232 working image (1 px = ${out.mhd[1].mm_per_px.toFixed(2)} mm at 750 mm)\n\n${table(mhdRows)}\n`,
  );

  // (c) height and diameters.
  const cRows = [['distance mm', 'method', 'height %', ...fr.flatMap((y, k) => [`w_a@${[25, 50, 75][k]}% %`, `w_b@${[25, 50, 75][k]}% %`]), 'volume %']];
  out.diameters = [];
  for (const [i, d] of DISTANCES.entries()) {
    const set = sets[i];
    for (const [label, args, tag] of methods) {
      log(`(c) ${d} mm: ${label}`);
      const run = runCli(set.dir, join(outRoot, `diam-${d}-${tag}`), args(set.truth));
      if (!run.ok) {
        cRows.push([String(d), label, 'failed']);
        continue;
      }
      const cmp = compare(run.report, set.truth);
      cRows.push([String(d), label, fmt(cmp.height), ...cmp.levels.flatMap((l) => [fmt(l.width_a), fmt(l.width_b)]), fmt(cmp.volume)]);
      out.diameters.push({ distance_mm: d, method: label, height_pct: cmp.height, levels: cmp.levels, volume_pct: cmp.volume });
    }
  }
  const tl = sets[1].truth.levels.map((l) => `${l.height_mm} mm: ${l.width_a_mm.toFixed(1)} x ${l.width_b_mm.toFixed(1)}`).join('; ');
  process.stdout.write(
    `\nThesis analysis (c): height and diameters (width_a left-right, width_b front-back in the first photo) at 25/50/75 % of the true height ${H.toFixed(1)} mm (true widths ${tl})\n\n${table(cRows)}\n`,
  );
  return out;
}
