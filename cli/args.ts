// Command-line arguments: flags to settings, with one-line usage errors.
// Every setting of the core (recon's RawSettings, by the generated
// SETTING_KINDS) is a flag: `distance_mm` is `--distance-mm`. A setting
// added in Rust is a flag here without editing this file. An object setting
// (the rig) is named by a JSON file, which main.ts reads.
import { SETTING_KINDS, type Settings, type SettingKey } from '../web/core/types.js';

const HAND_WRITTEN_USAGE = `usage: tomolimb reconstruct <photo files or one folder> --out <dir>
    [--distance-mm D] [--camera-height-mm H] [--focal-px F]
    [--reference-height-mm R] [--views N] [--direction ccw|cw|auto]
    [--method hull|fbp] [--voxel-mm V] [--levels-mm a,b,c] [--threshold otsu|auto|0-255]
    [--working-width W] [--filter ramp|shepp-logan|cosine|hamming|hann|none] [--smoothing N] [--progress] [--quiet]
    [--rig FILE.json] [--save-rig FILE.json] [--turntable-diameter-mm D] [--turntable-thickness-mm T]
    [--pitch-deg P] [--roll-deg R] [--k1 K] [--k2 K] [--step-deg S]
    [--reference-mm H] [--reference-name NAME] [--level-step-mm 20|30|40] [--distal-end top|bottom|auto]
    [--aop] [--side left|right|none] [--aop-spokes 72|120] [--aop-slice-mm 3|5]`;

const SETUP_HELP = `The set-up (measured once per room; each flag optional):
  --distance-mm D            tape-measured, lens to the turntable's centre (axis), mm
  --camera-height-mm H       lens above the turntable top, mm (checked against the model's base)
  --focal-px F               focal length in the photos' pixels (default: from the photos' EXIF)
  --turntable-diameter-mm D  the turntable top's diameter, measured once with a ruler, mm; with the
                             turntable in the photos it gives the scale without the tape distance
  --turntable-thickness-mm T the disc's thickness, mm (its side shows below the top; known, it
                             steadies the turntable's pose)
  --pitch-deg P              how far the camera looks down, degrees, if known (found from the photos)
  --roll-deg R               how far the camera leans sideways, degrees, if known
  --k1 K                     lens distortion (barrel below 0), normally from a saved set-up
  --k2 K                     its second term, likewise
  --step-deg S               the turn between photos, degrees, if not 360 / the number of photos
  --direction ccw|cw|auto    the turn seen from above (auto: found from the photos, the default)
  --rig FILE.json            a saved set-up: fills in any of the above the run does not give
  --save-rig FILE.json       after a good build, save the set-up as the photos measured it, for --rig

Measuring (each optional):
  --reference-mm H           the mid-patellar tendon (or another landmark), mm above the turntable: levels
                             then run from it to the distal end, by distance below it, with the limb's length
  --reference-name NAME      the landmark's name (MPT when not given)
  --level-step-mm S          20, 30 or 40 mm between levels (30 from a reference, 20 from the turntable)
  --distal-end top|bottom|auto  which end is the limb's end (auto: the narrower; a model usually stands on
                             its proximal cut, distal end up)
  --aop                      also write <dir>/model.aop (AAOP1, cylindrical) for CAD/CAM
  --side left|right|none     the limb's side, written in the AOP file (none by default)
  --aop-spokes 72|120        spokes per AOP slice (72 by default)
  --aop-slice-mm 3|5         mm between AOP slices (3 by default)`;

export const COMPARE_USAGE = `usage: tomolimb compare <a> <b> --out <dir> [--levels-mm a,b,c]
  a, b: each an output folder of tomolimb reconstruct (its model.stl), an STL or an AOP file;
  a is the earlier scan, b the later: every change is b minus a (positive: it grew).
  Writes <dir>/compare.json.`;

export const CHECK_USAGE = `usage: tomolimb check <photo files or one folder> [--json] [the set-up flags of reconstruct]
  The photo check alone, before a build: one line per photo to retake and how (blurred, too dark or
  burnt out, cut by the frame, the base out of view, a busy background, a turn repeated or skipped,
  another size, camera or zoom), then a summary. --json prints the flags as report.json's photo_check.
  With the set-up flags the photos are checked at the working size a build would use.`;

export class UsageError extends Error {}

/**
 * The words after the command: an input (a photo, a folder, a model), or a
 * flag whose value, when it takes one, is given inline (`--out=dir`) or as
 * the next word (`value()` reads it).
 */
type Word = { input: string } | { flag: string; inline: boolean; value: () => string };
function* words(argv: string[]): Generator<Word> {
  for (let i = 1; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--')) {
      yield { input: a };
      continue;
    }
    const eq = a.indexOf('=');
    const flag = eq > 0 ? a.slice(0, eq) : a;
    yield {
      flag,
      inline: eq > 0,
      value: () => {
        const v = eq > 0 ? a.slice(eq + 1) : argv[++i];
        if (v === undefined) throw new UsageError(`${flag}: needs a value`);
        return v;
      },
    };
  }
}

export interface ParsedCompare {
  a: string;
  b: string;
  out: string;
  levels?: number[];
}

/** `tomolimb compare <a> <b> --out <dir> [--levels-mm a,b,c]`. */
export function parseCompare(argv: string[]): ParsedCompare {
  const inputs: string[] = [];
  let out: string | undefined;
  let levels: number[] | undefined;
  for (const w of words(argv)) {
    if ('input' in w) {
      inputs.push(w.input);
      continue;
    }
    const { flag } = w;
    if (flag === '--help') throw new UsageError('help');
    if (flag !== '--out' && flag !== '--levels-mm') throw new UsageError(`unknown option ${flag} (compare takes --out and --levels-mm)`);
    const value = w.value();
    if (flag === '--out') out = value;
    else levels = settingValue(flag, 'numbers', value) as number[];
  }
  if (inputs.length !== 2) throw new UsageError(`compare: give two models, the earlier and the later (${inputs.length} given)`);
  if (!out) throw new UsageError('--out: give the folder to write compare.json to');
  return { a: inputs[0], b: inputs[1], out, levels };
}

export interface Parsed {
  /** `reconstruct`, or `check` (the photo check alone: no --out). */
  command: 'reconstruct' | 'check';
  inputs: string[];
  out: string;
  settings: Settings;
  quiet: boolean;
  progressLines: boolean;
  /** Print peak memory and CPU time as JSON on stderr (for the benchmark). */
  stats: boolean;
  /** Settings given as a JSON file (`--rig room2.json`), by key: read by the caller. */
  files: Partial<Record<SettingKey, string>>;
  /** Where to save the set-up after a good build (`--save-rig`). */
  saveRig?: string;
  /** Also write model.aop (`--aop`). */
  aop: boolean;
  /** `check`: the flags as JSON (`--json`). */
  json: boolean;
}

const KEYS = Object.keys(SETTING_KINDS) as SettingKey[];

/** The one table from the core's setting keys to the command line's flags. */
export const SETTING_FLAGS: Record<SettingKey, string> = Object.fromEntries(KEYS.map((k) => [k, `--${k.replaceAll('_', '-')}`])) as Record<SettingKey, string>;
const FLAG_KEYS = new Map(KEYS.map((k) => [SETTING_FLAGS[k], k]));

/** A setting's key in the command line's words; other names (library arguments) as they are. */
export function flagFor(key: string): string {
  return SETTING_FLAGS[key as SettingKey] ?? key;
}

const PLACEHOLDER = { number: 'N', numbers: 'a,b,c', text: 'TEXT', object: 'FILE.json' } as const;

/** The help text: the hand-written lines, any setting they do not mention yet, and what the set-up flags mean. */
export const USAGE = (() => {
  const missing = KEYS.filter((k) => !HAND_WRITTEN_USAGE.includes(`${SETTING_FLAGS[k]} `)).map((k) => `[${SETTING_FLAGS[k]} ${PLACEHOLDER[SETTING_KINDS[k]]}]`);
  const synopsis = missing.length ? `${HAND_WRITTEN_USAGE}\n    ${missing.join(' ')}` : HAND_WRITTEN_USAGE;
  return `${synopsis}\n\n${SETUP_HELP}`;
})();

function parseNumber(flag: string, v: string): number {
  const n = Number(v);
  if (v.trim() === '' || !Number.isFinite(n)) throw new UsageError(`${flag}: '${v}' is not a number`);
  return n;
}

type Kind = (typeof SETTING_KINDS)[SettingKey];

/** A flag's text as its setting's kind (an object setting is named by its file instead). */
function settingValue(flag: string, kind: Exclude<Kind, 'object'>, value: string): number | number[] | string {
  switch (kind) {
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
  const check = argv[0] === 'check';
  if (argv[0] !== 'reconstruct' && !check) {
    if (argv[0] === 'compare') throw new UsageError('compare is parsed by parseCompare');
    throw new UsageError(argv.length === 0 ? 'no command given' : `unknown command '${argv[0]}'`);
  }
  const inputs: string[] = [];
  const settings: Record<string, unknown> = {};
  let out: string | undefined;
  let quiet = false;
  let progressLines = false;
  let stats = false;
  let saveRig: string | undefined;
  let aop = false;
  let json = false;
  const files: Partial<Record<SettingKey, string>> = {};
  for (const w of words(argv)) {
    if ('input' in w) {
      inputs.push(w.input);
      continue;
    }
    const { flag } = w;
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
    if (flag === '--json' && check) {
      json = true;
      continue;
    }
    if (flag === '--aop') {
      if (w.inline) throw new UsageError('--aop: takes no value (it writes model.aop beside model.stl)');
      aop = true;
      continue;
    }
    if (flag === '--help') throw new UsageError('help');
    const key = FLAG_KEYS.get(flag);
    if (flag !== '--out' && flag !== '--save-rig' && !key) throw new UsageError(`unknown option ${flag}`);
    const value = w.value();
    if (key) {
      const kind = SETTING_KINDS[key];
      if (kind !== 'object') settings[key] = settingValue(flag, kind, value);
      else if (value.trim() === '') throw new UsageError(`${flag}: give the file's name`);
      else files[key] = value;
    } else if (flag === '--save-rig') {
      if (value.trim() === '') throw new UsageError(`${flag}: give the file's name`);
      saveRig = value;
    } else out = value;
  }
  if (inputs.length === 0) throw new UsageError('no photos given: name the photo files or their folder');
  if (check && (out || saveRig || aop)) throw new UsageError('check writes no files: --out, --save-rig and --aop belong to reconstruct');
  if (!out && !check) throw new UsageError('--out: give the folder to write model.stl and report.json to');
  return { command: check ? 'check' : 'reconstruct', inputs, out: out ?? '', settings: settings as Settings, quiet, progressLines, stats, files, saveRig, aop, json };
}
