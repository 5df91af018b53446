// Command-line arguments: flags to settings, with one-line usage errors.
// Every setting of the core (recon's RawSettings, by the generated
// SETTING_KINDS) is a flag: `distance_mm` is `--distance-mm`. A setting
// added in Rust is a flag here without editing this file.
import { SETTING_KINDS, type Settings, type SettingKey } from '../web/core/types.js';

const HAND_WRITTEN_USAGE = `usage: tomolimb reconstruct <photo files or one folder> --out <dir>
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

const KEYS = Object.keys(SETTING_KINDS) as SettingKey[];

/** The one table from the core's setting keys to the command line's flags. */
export const SETTING_FLAGS: Record<SettingKey, string> = Object.fromEntries(KEYS.map((k) => [k, `--${k.replaceAll('_', '-')}`])) as Record<SettingKey, string>;
const FLAG_KEYS = new Map(KEYS.map((k) => [SETTING_FLAGS[k], k]));

/** A setting's key in the command line's words; other names (library arguments) as they are. */
export function flagFor(key: string): string {
  return SETTING_FLAGS[key as SettingKey] ?? key;
}

/** The help text: the hand-written lines, and any setting they do not mention yet. */
export const USAGE = (() => {
  const missing = KEYS.filter((k) => !HAND_WRITTEN_USAGE.includes(`${SETTING_FLAGS[k]} `)).map((k) => `[${SETTING_FLAGS[k]} ${SETTING_KINDS[k] === 'text' ? 'TEXT' : 'N'}]`);
  return missing.length ? `${HAND_WRITTEN_USAGE}\n    ${missing.join(' ')}` : HAND_WRITTEN_USAGE;
})();

function parseNumber(flag: string, v: string): number {
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n)) throw new UsageError(`${flag}: '${v}' is not a number`);
  return n;
}

function settingValue(flag: string, key: SettingKey, value: string): number | number[] | string {
  switch (SETTING_KINDS[key]) {
    case 'number':
      return parseNumber(flag, value);
    case 'numbers': {
      const list = value.split(',').filter((s) => s.trim() !== '').map((s) => parseNumber(flag, s));
      if (list.length === 0) throw new UsageError(`${flag}: give numbers separated by commas`);
      return list;
    }
    case 'text':
      return value;
  }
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
    const key = FLAG_KEYS.get(flag);
    if (flag !== '--out' && !key) throw new UsageError(`unknown option ${flag}`);
    const value = eq > 0 ? a.slice(eq + 1) : argv[++i];
    if (value === undefined) throw new UsageError(`${flag}: needs a value`);
    if (key) settings[key] = settingValue(flag, key, value);
    else out = value;
  }
  if (inputs.length === 0) throw new UsageError('no photos given: name the photo files or their folder');
  if (!out) throw new UsageError('--out: give the folder to write model.stl and report.json to');
  return { inputs, out, settings: settings as Settings, quiet, progressLines, stats };
}
