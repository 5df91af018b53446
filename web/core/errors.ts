// Errors are values: a kind, the setting (by its key) or photo they
// concern, and one plain sentence. The core throws them as CoreError
// objects; workers pass them on as the same fields. Each caller puts the
// setting into its own words: a flag on the command line, a form label in
// the app (`describe`).
import type { CoreError, ErrorKind as CoreErrorKind, MessageValue } from './generated/index.js';

/** `usage` exits 2, `input` and `reconstruction` 3, `internal` 1. */
export type ErrorKind = CoreErrorKind | 'cancelled';

export interface ErrorAbout {
  /** The setting's key (`distance_mm`), or a library argument's name. */
  setting?: string;
  /** The photo (or file) it concerns. */
  photo?: string;
  /** The core trapped: its state is lost and its instance must be replaced. */
  fatal?: boolean;
  /** The problem as a message key with values (the core's), for the app to put in the user's language. */
  key?: string;
  values?: Record<string, MessageValue>;
}

/** The fields of a TomolimbError, as they cross between threads. */
export interface WireError extends ErrorAbout {
  kind: ErrorKind;
  problem: string;
}

export class TomolimbError extends Error {
  readonly kind: ErrorKind;
  readonly setting?: string;
  readonly photo?: string;
  /** The sentence without its subject. */
  readonly problem: string;
  readonly fatal: boolean;
  /** The problem's message key and values, when the core gave them (web/i18n's `t`). */
  readonly key?: string;
  readonly values?: Record<string, MessageValue>;

  /** `message` names the setting by its key, as a library caller wrote it. */
  constructor(kind: ErrorKind, problem: string, about: ErrorAbout = {}) {
    const subject = about.setting ?? about.photo;
    super(subject ? `${subject}: ${problem}` : problem);
    this.name = 'TomolimbError';
    this.kind = kind;
    this.problem = problem;
    this.setting = about.setting;
    this.photo = about.photo;
    this.fatal = !!about.fatal;
    this.key = about.key;
    this.values = about.values;
  }

  /** The sentence with the setting in the caller's words. */
  describe(settingWords: (key: string) => string): string {
    if (this.setting) return `${settingWords(this.setting)}: ${this.problem}`;
    return this.message;
  }

  toWire(): WireError {
    return { kind: this.kind, problem: this.problem, setting: this.setting, photo: this.photo, fatal: this.fatal, key: this.key, values: this.values };
  }

  static fromWire(w: WireError): TomolimbError {
    return new TomolimbError(w.kind, w.problem, w);
  }
}

const KINDS = new Set<string>(['usage', 'input', 'reconstruction', 'internal']);

/** A value the core threw (see recon::error::CoreError). */
export function isCoreError(e: unknown): e is CoreError {
  if (typeof e !== 'object' || e === null) return false;
  const o = e as Record<string, unknown>;
  return typeof o.kind === 'string' && KINDS.has(o.kind) && typeof o.message === 'string';
}

/** Turn whatever a core call threw into a TomolimbError. */
export function fromCore(e: unknown): TomolimbError {
  if (e instanceof TomolimbError) return e;
  if (isCoreError(e)) {
    // Older cores sent no key: the English sentence is all there is.
    const keyed = typeof e.key === 'string' ? { key: e.key, values: e.values ?? {} } : {};
    return new TomolimbError(e.kind, e.message, { setting: e.setting ?? undefined, photo: e.photo ?? undefined, ...keyed });
  }
  // A panic in the core is a WebAssembly trap (`unreachable`, out of memory).
  if (typeof WebAssembly !== 'undefined' && e instanceof WebAssembly.RuntimeError) {
    return new TomolimbError('internal', `the reconstruction core crashed (${e}); please report this with the photos`, { fatal: true });
  }
  return new TomolimbError('internal', e instanceof Error ? e.message : String(e));
}
