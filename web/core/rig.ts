// Rig profiles (recon's Rig: a clinic's set-up, measured once) as files:
// read from JSON text, checked by the core on their own so that a bad value
// is blamed on the profile and its field rather than on a flag or a form
// field, and written back from a report's `rig`. The command line's --rig
// and --save-rig and the app's saved set-ups share these.
import { TomolimbError, type ErrorAbout } from './errors.js';
import type { Rig, Settings } from './types.js';

/** The profile format this build writes (recon's RIG_VERSION). */
export const RIG_FORMAT = 1;

/** A file's text as a JSON object; the problem otherwise, as a TomolimbError (`usage`) with no subject. */
export function parseRigText(text: string): Rig {
  // Each problem also as a message key (web/i18n/messages/errors.ts) for the app's languages.
  if (text.trim() === '') throw new TomolimbError('usage', 'is empty: it should hold a set-up saved by tomolimb', { key: 'error.rig_empty', values: {} });
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    const line = nearLine(text, (e as Error).message);
    const keyed: ErrorAbout = line ? { key: 'error.rig_not_json_line', values: { line } } : { key: 'error.rig_not_json', values: {} };
    throw new TomolimbError('usage', `is not valid JSON${line ? ` (near line ${line})` : ''}: save the set-up again, or correct it in a text editor`, keyed);
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new TomolimbError('usage', 'does not hold a set-up: it should be a JSON object such as {"tomolimb_rig": 1, "distance_mm": 750}', { key: 'error.rig_not_object', values: {} });
  }
  return value as Rig;
}

/** Where JSON.parse gave up, as a line number (V8 says "at position N"), or 0 when it does not say. */
function nearLine(text: string, message: string): number {
  const m = /position (\d+)/.exec(message);
  if (!m) return 0;
  return text.slice(0, Number(m[1])).split('\n').length;
}

/** The core's words for a field's value, made plain ("expected f64" is "a number"). */
function plainProblem(problem: string): string {
  const type = /invalid type: (.+), expected (.+)$/.exec(problem);
  if (type) {
    const want = /f64|float|integer/.test(type[2]) ? 'a number' : /string/.test(type[2]) ? 'text' : type[2];
    const got = type[1].replace(/^string /, 'the text ').replace(/^(integer|floating point|boolean) `(.*)`$/, '$2').replaceAll('`', '');
    return `must be ${want}, not ${got}`;
  }
  return problem;
}

/** Why the core refuses `value` as setting `key` on its own, or null when it takes it. */
function refusal(key: string, value: unknown, check: (s: Settings) => void): TomolimbError | null {
  try {
    check({ [key]: value } as Settings);
    return null;
  } catch (e) {
    if (e instanceof TomolimbError && e.kind !== 'internal') return e;
    throw e;
  }
}

/**
 * Check a profile with the core's own checks, alone (no other setting), and
 * say what is wrong with it in one sentence naming its field: a TomolimbError
 * (`usage`) about setting `rig`. `check` is the core's settings check.
 */
export function checkRig(rig: Rig, check: (s: Settings) => void): void {
  const whole = refusal('rig', rig, check);
  if (!whole) return;
  // The rig's own checks name their field in the sentence already.
  if (whole.setting === 'rig') throw new TomolimbError('usage', whole.problem, { setting: 'rig', key: whole.key, values: whole.values });
  // A value the core checks once the rig fills in the run (pitch_deg) is
  // keyed by that setting; a value serde refuses is keyed by nothing: find
  // the field by trying each alone.
  for (const [field, value] of Object.entries(rig)) {
    const e = refusal('rig', { [field]: value }, check);
    if (!e) continue;
    const unknown = /unknown field `([^`]+)`(?:, expected one of (.+?))?\)?$/.exec(e.problem);
    if (unknown) {
      const fields = unknown[2] ? ` (its fields are ${unknown[2].replaceAll('`', '')})` : '';
      const keyed: ErrorAbout = unknown[2] ? { key: 'error.rig_no_field_of', values: { field: unknown[1], fields: unknown[2].replaceAll('`', '') } } : { key: 'error.rig_no_field', values: { field: unknown[1] } };
      throw new TomolimbError('usage', `has no field "${unknown[1]}"${fields}`, { setting: 'rig', ...keyed });
    }
    const problem = e.setting ? e.problem : plainProblem(e.problem.replace(/^the settings are not valid \((.*)\)$/, '$1'));
    // The core's own words for the value when it gave them a key; serde's, made plain, otherwise.
    const said = e.setting && e.key ? { key: e.key, values: e.values ?? {} } : problem;
    throw new TomolimbError('usage', `${field} ${problem}`, { setting: 'rig', key: 'error.rig_field', values: { field, problem: said } });
  }
  throw new TomolimbError('usage', whole.problem, { setting: 'rig', key: whole.key, values: whole.values });
}

/** A report's `rig` as a profile to keep: only the values it has, with the name given (if any). */
export function savedRig(rig: Rig, name?: string): Rig {
  const out: Record<string, unknown> = { tomolimb_rig: RIG_FORMAT };
  const trimmed = name?.trim();
  if (trimmed) out.name = trimmed;
  for (const [k, v] of Object.entries(rig)) {
    if (v === null || v === undefined || k in out) continue;
    out[k] = v;
  }
  return out as Rig;
}

/** A profile as its file's text (what --save-rig writes and the app exports). */
export function rigText(rig: Rig): string {
  return JSON.stringify(rig, null, 2) + '\n';
}
