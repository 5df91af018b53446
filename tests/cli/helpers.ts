// Shared by the command-line tests: render photo sets with the project's own
// renderer (wasm-core's tomolimb-render, built by scripts/test.mjs) and run
// the command line exactly as a user would.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
export const renderBin = join(root, 'wasm-core/target/release/tomolimb-render');

export function tempDir(prefix: string): string {
  return mkdtempSync(join(tmpdir(), `tomolimb-${prefix}-`));
}

export interface Truth {
  height_mm: number;
  volume_ml: number;
  levels: { height_mm: number; circumference_mm: number; area_mm2: number; width_a_mm: number; width_b_mm: number }[];
  calibration: { distance_mm: number; camera_height_mm: number; focal_px: number; views: number; width: number; height: number };
}

/** Render a photo set; returns its folder and truth. */
export function render(args: string[], out = tempDir('photos')): { dir: string; truth: Truth } {
  if (!existsSync(renderBin)) throw new Error(`${renderBin} is missing: run npm test (it builds it)`);
  const r = spawnSync(renderBin, [...args, '--out', out], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`tomolimb-render failed: ${r.stderr}`);
  return { dir: out, truth: JSON.parse(readFileSync(join(out, 'truth.json'), 'utf8')) };
}

export interface CliRun {
  status: number;
  stdout: string;
  stderr: string;
}

/** `npm run --silent tomolimb -- ...`, as DESIGN.md specifies it. */
export function tomolimb(args: string[]): CliRun {
  const r = spawnSync('npm', ['run', '--silent', 'tomolimb', '--', ...args], { cwd: root, encoding: 'utf8' });
  return { status: r.status ?? -1, stdout: r.stdout, stderr: r.stderr };
}

export const pct = (got: number, want: number) => (100 * (got - want)) / want;
