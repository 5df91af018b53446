// Shared by bench/validate.mjs, bench/make-sample.mjs and the fast subset in
// tests/cli/validate.test.ts: build the native tools, render photo sets with
// tomolimb-render (cached by their parameters), run the command line exactly
// as a clinic would, and compare report.json with truth.json.
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync, renameSync, linkSync, copyFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
/**
 * The OpenLimbTT shapes, looked for as testkit::openlimb does:
 * $TOMOLIMB_OPENLIMB, ../shared/data/openlimb beside the repository (where CI
 * puts the shared data), then the workplace's own copy.
 */
export const openlimb = (() => {
  const candidates = [process.env.TOMOLIMB_OPENLIMB, join(root, '../shared/data/openlimb'), '/work/shared/data/openlimb'].filter(Boolean);
  const found = candidates.find((d) => existsSync(join(d, 'version-2025-04')));
  return join(found ?? candidates[candidates.length - 1], 'version-2025-04');
})();
const targetDir = process.env.CARGO_TARGET_DIR ? process.env.CARGO_TARGET_DIR : join(root, 'wasm-core/target');
export const bins = {
  render: join(targetDir, 'release/tomolimb-render'),
  thesis: join(targetDir, 'release/tomolimb-thesis'),
};
export const cacheRoot = join(root, '.tomolimb-cache/validate');

/** cargo build --release of the renderer and the thesis tool (quiet, incremental). */
export function buildTools() {
  const r = spawnSync('cargo', ['build', '--release', '-q', '-p', 'testkit', '--bin', 'tomolimb-render', '--bin', 'tomolimb-thesis'], {
    cwd: join(root, 'wasm-core'),
    stdio: ['ignore', 'inherit', 'inherit'],
  });
  if (r.status !== 0) throw new Error('building tomolimb-render and tomolimb-thesis failed');
}

/** Hash of the renderer's sources: a changed renderer invalidates the cache. */
let rendererHash;
function rendererVersion() {
  if (rendererHash) return rendererHash;
  const h = createHash('sha1');
  const kit = join(root, 'wasm-core/testkit/src');
  const files = [
    ...readdirSync(kit).filter((f) => f.endsWith('.rs')).map((f) => join(kit, f)),
    join(root, 'wasm-core/recon/src/camera.rs'),
    join(kit, 'bin/tomolimb-render.rs'),
  ].sort();
  for (const f of files) h.update(readFileSync(f));
  rendererHash = h.digest('hex').slice(0, 12);
  return rendererHash;
}

/** Distance below the tip where measured levels stop (measure/levels.rs TIP_MM). */
export const TIP_MM = 10;

/** Every 20 mm from 20 mm; the renderer leaves out levels above the top. */
export const LEVELS_UP_TO_600 = Array.from({ length: 30 }, (_, k) => 20 * (k + 1));

/** Renderer arguments of a case (see cases.mjs for the fields). */
export function renderArgs(c) {
  const a = [
    '--stl', join(openlimb, c.shape), '--scale-mm', String(c.scale_mm),
    '--views', String(c.views), '--distance-mm', String(c.distance_mm), '--focal-35mm', String(c.focal_35mm),
    '--width', String(c.width), '--height', String(c.height),
    '--direction', c.direction, '--light', c.light,
    '--axis-offset-mm', String(c.axis_offset_mm ?? 0), '--tilt-deg', String(c.tilt_deg ?? 0),
    '--noise', String(c.noise ?? 0), '--blur', String(c.blur ?? 0), '--quality', String(c.quality ?? 90),
    '--levels-mm', (c.levels_mm ?? LEVELS_UP_TO_600).join(','), '--seed', String(c.seed ?? 1),
  ];
  if (c.camera_height_mm !== undefined) a.push('--camera-height-mm', String(c.camera_height_mm));
  return a;
}

/** Render (or reuse) a photo set; returns { dir, truth, cached, seconds }. */
export function renderCached(c, { cache = cacheRoot, log = () => {}, args = renderArgs(c) } = {}) {
  const key = createHash('sha1').update(JSON.stringify([rendererVersion(), args])).digest('hex').slice(0, 16);
  const dir = join(cache, key);
  if (existsSync(join(dir, '.done'))) {
    return { dir, truth: JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8')), cached: true, seconds: 0 };
  }
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  log(`rendering ${c.name ?? dir} (${c.views} views, ${c.width}x${c.height})`);
  const t0 = performance.now();
  const r = spawnSync(bins.render, [...args, '--out', dir], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`tomolimb-render failed for ${c.name}: ${r.stderr.trim()}`);
  writeFileSync(join(dir, 'render-args.json'), JSON.stringify(args, null, 1) + '\n');
  writeFileSync(join(dir, '.done'), '');
  return { dir, truth: JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8')), cached: false, seconds: (performance.now() - t0) / 1000 };
}

/** A folder of hard links (the command line skips symbolic links) to every `step`-th photo of a set (natural order kept). */
export function subsample(set, step, views) {
  const dir = `${set.dir}-every${step}`;
  if (existsSync(join(dir, '.done'))) return dir;
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const files = set.truth.files;
  for (let k = 0; k < views; k++) {
    const name = `view_${String(k).padStart(3, '0')}.jpg`;
    try {
      linkSync(join(set.dir, files[k * step]), join(dir, name));
    } catch {
      copyFileSync(join(set.dir, files[k * step]), join(dir, name));
    }
  }
  writeFileSync(join(dir, '.done'), '');
  return dir;
}

/** Calibration as a clinic would type it: tape-measured to the mm, focal from EXIF. */
export function clinicCalibration(truth) {
  const c = truth.calibration;
  return ['--distance-mm', String(Math.round(c.distance_mm)), '--camera-height-mm', String(Math.round(c.camera_height_mm))];
}

export const levelsOf = (truth) => truth.levels.map((l) => l.height_mm);

/** The command line as DESIGN.md specifies it; returns the report and the wall time. */
const memo = new Map();
export function runCli(photos, out, args) {
  // One run per (photos, arguments) in a process: the thesis table reuses
  // the hull runs of the main table.
  const key = JSON.stringify([photos, args]);
  if (memo.has(key)) return memo.get(key);
  const res = runCliOnce(photos, out, args);
  memo.set(key, res);
  return res;
}

function runCliOnce(photos, out, args) {
  rmSync(out, { recursive: true, force: true });
  const t0 = performance.now();
  const r = spawnSync('npm', ['run', '--silent', 'tomolimb', '--', 'reconstruct', photos, '--out', out, '--quiet', ...args], {
    cwd: root,
    encoding: 'utf8',
  });
  const seconds = (performance.now() - t0) / 1000;
  if (r.status !== 0) return { ok: false, status: r.status, error: (r.stderr || r.stdout).trim().split('\n').pop(), seconds, args };
  const report = JSON.parse(readFileSync(join(out, 'report.json'), 'utf8'));
  return { ok: true, report, seconds, args, out };
}

const pct = (got, want) => (100 * (got - want)) / want;
const maxAbs = (xs) => xs.reduce((m, x) => (Math.abs(x) > Math.abs(m) ? x : m), 0);

/** Errors of a report against the truth, level by level (matched by height). */
export function compare(report, truth) {
  // Levels from 20 mm up to TIP_MM below the tip, the range tomolimb measures
  // by default (wasm-core/recon/src/measure/levels.rs); nearer the tip it warns.
  const levels = truth.levels.filter((t) => t.height_mm <= truth.height_mm - TIP_MM).map((t) => {
    const r = report.levels.find((l) => Math.abs(l.height_mm - t.height_mm) < 1e-6);
    return {
      height_mm: t.height_mm,
      found: !!r && Number.isFinite(r.circumference_mm) && r.circumference_mm > 0,
      circumference: r ? pct(r.circumference_mm, t.circumference_mm) : NaN,
      area: r ? pct(r.area_mm2, t.area_mm2) : NaN,
      width_a: r ? pct(r.width_a_mm, t.width_a_mm) : NaN,
      width_b: r ? pct(r.width_b_mm, t.width_b_mm) : NaN,
    };
  });
  const bad = (x) => !Number.isFinite(x);
  return {
    volume: pct(report.volume_ml, truth.volume_ml),
    height: pct(report.height_mm, truth.height_mm),
    // Largest errors over the levels that were measured (see `found`).
    circumference: maxAbs(levels.filter((l) => l.found && !bad(l.circumference)).map((l) => l.circumference)),
    area: maxAbs(levels.filter((l) => l.found && !bad(l.area)).map((l) => l.area)),
    found: levels.filter((l) => l.found).length,
    levels,
  };
}

/** DESIGN.md / issue 3 targets for hull: which of them a comparison misses. */
export const TARGETS = { volume: 1, height: 1, circumference: 1, area: 2 };
export function misses(cmp, report, truth) {
  const out = [];
  if (report && truth && report.direction !== truth.calibration.direction) out.push(`direction found ${report.direction}, turned ${truth.calibration.direction}`);
  if (!(Math.abs(cmp.volume) <= TARGETS.volume)) out.push(`volume ${fmt(cmp.volume)}%`);
  if (!(Math.abs(cmp.height) <= TARGETS.height)) out.push(`height ${fmt(cmp.height)}%`);
  const missing = cmp.levels.filter((l) => !l.found).map((l) => l.height_mm);
  if (missing.length) out.push(`not measured at ${missing.join(', ')} mm`);
  for (const [key, label] of [['circumference', 'circumference'], ['area', 'area']]) {
    const over = cmp.levels.filter((l) => l.found && !(Math.abs(l[key]) <= TARGETS[key]));
    if (!over.length) continue;
    const worst = over.reduce((a, b) => (Math.abs(b[key]) > Math.abs(a[key]) ? b : a));
    out.push(`${label} beyond ${TARGETS[key]}% at ${over.map((l) => l.height_mm).join(', ')} mm (worst ${fmt(worst[key])}% at ${worst.height_mm} mm)`);
  }
  if (out.length && truth) {
    const top = Math.max(...cmp.levels.map((l) => l.height_mm));
    out.push(`[top level ${top} mm is ${(truth.height_mm - top).toFixed(1)} mm below the ${truth.height_mm.toFixed(1)} mm tip]`);
  }
  return out;
}

export function fmt(x, digits = 2) {
  if (!Number.isFinite(x)) return 'n/a';
  const s = x.toFixed(digits);
  return x > 0 ? `+${s}` : s;
}

/** A plain-text table: rows of cells, first row the header. Numbers right-aligned. */
export function table(rows) {
  const widths = rows[0].map((_, i) => Math.max(...rows.map((r) => String(r[i] ?? '').length)));
  const line = (r) => r.map((c, i) => (i === 0 || /^[a-z]/i.test(String(c)) ? String(c).padEnd(widths[i]) : String(c).padStart(widths[i]))).join('  ');
  return [line(rows[0]), widths.map((w) => '-'.repeat(w)).join('  '), ...rows.slice(1).map(line)].join('\n');
}

export function thesisTool(args) {
  const r = spawnSync(bins.thesis, args, { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`tomolimb-thesis ${args[0]} failed: ${r.stderr.trim()}`);
  return JSON.parse(r.stdout);
}

export function writeJson(path, data) {
  mkdirSync(dirname(path), { recursive: true });
  writeFileSync(`${path}.tmp`, JSON.stringify(data, null, 2) + '\n');
  renameSync(`${path}.tmp`, path);
}
