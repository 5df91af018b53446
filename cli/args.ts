// Command-line arguments: flags to settings, with one-line usage errors.
import type { Settings } from '../web/core/types.js';

export const USAGE = `usage: tomolimb reconstruct <photo files or one folder> --out <dir>
    [--distance-mm D] [--camera-height-mm H] [--focal-px F]
    [--reference-height-mm R] [--views N] [--direction ccw|cw|auto]
    [--method hull|fbp] [--voxel-mm V] [--levels-mm a,b,c] [--threshold otsu|auto|0-255]
    [--working-width W] [--filter ramp|shepp-logan|cosine|hamming|hann|none] [--smoothing N] [--progress] [--quiet]`;

export class UsageError extends Error {}

export interface Parsed {
  inputs: string[];
  out: string;
  settings: Settings;
  quiet: boolean;
  progressLines: boolean;
  /** Print peak memory and CPU time as JSON on stderr (for the benchmark). */
  stats: boolean;
}

const NUMBER_FLAGS: Record<string, keyof Settings> = {
  '--distance-mm': 'distance_mm',
  '--camera-height-mm': 'camera_height_mm',
  '--focal-px': 'focal_px',
  '--reference-height-mm': 'reference_height_mm',
  '--views': 'views',
  '--voxel-mm': 'voxel_mm',
  '--working-width': 'working_width',
  '--working-mm-per-px': 'working_mm_per_px',
  '--smoothing': 'smoothing',
};
const STRING_FLAGS: Record<string, keyof Settings> = {
  '--direction': 'direction',
  '--method': 'method',
  '--threshold': 'threshold',
  '--filter': 'filter',
};

function parseNumber(flag: string, v: string): number {
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n)) throw new UsageError(`${flag}: '${v}' is not a number`);
  return n;
}

export function parseArgs(argv: string[]): Parsed {
  if (argv[0] === '--help' || argv[0] === 'help') throw new UsageError('help');
  if (argv[0] !== 'reconstruct') {
    throw new UsageError(argv.length === 0 ? 'no command given' : `unknown command '${argv[0]}'`);
  }
  const inputs: string[] = [];
  const settings: Record<string, unknown> = {};
  let out: string | undefined;
  let quiet = false;
  let progressLines = false;
  let stats = false;
  for (let i = 1; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) {
      inputs.push(a);
      continue;
    }
    const eq = a.indexOf('=');
    const flag = eq > 0 ? a.slice(0, eq) : a;
    if (flag === '--quiet') {
      quiet = true;
      continue;
    }
    if (flag === '--stats') {
      stats = true;
      continue;
    }
    if (flag === '--progress') {
      progressLines = true;
      continue;
    }
    if (flag === '--help') throw new UsageError('help');
    const value = eq > 0 ? a.slice(eq + 1) : argv[++i];
    if (value === undefined) throw new UsageError(`${flag}: needs a value`);
    if (flag === '--out') out = value;
    else if (flag in NUMBER_FLAGS) settings[NUMBER_FLAGS[flag]] = parseNumber(flag, value);
    else if (flag in STRING_FLAGS) settings[STRING_FLAGS[flag]] = value;
    else if (flag === '--levels-mm') {
      settings.levels_mm = value.split(',').filter((s) => s.trim() !== '').map((s) => parseNumber(flag, s));
      if ((settings.levels_mm as number[]).length === 0) throw new UsageError(`${flag}: give heights in mm separated by commas`);
    } else throw new UsageError(`unknown option ${flag}`);
  }
  if (inputs.length === 0) throw new UsageError('no photos given: name the photo files or their folder');
  if (!out) throw new UsageError('--out: give the folder to write model.stl and report.json to');
  return { inputs, out, settings: settings as Settings, quiet, progressLines, stats };
}

