// Errors carry recon's one-sentence message and a kind: `usage` for bad
// parameters (the command line exits 2), `input` for unusable photos (3).
export type ErrorKind = 'usage' | 'input' | 'cancelled' | 'internal';

export class TomolimbError extends Error {
  readonly kind: ErrorKind;
  constructor(kind: ErrorKind, message: string) {
    super(message);
    this.name = 'TomolimbError';
    this.kind = kind;
  }
}

/** Turn whatever the core threw into a TomolimbError. */
export function fromCore(e: unknown): TomolimbError {
  if (e instanceof TomolimbError) return e;
  const msg = e instanceof Error ? e.message : String(e);
  if (msg.startsWith('usage: ')) return new TomolimbError('usage', msg.slice('usage: '.length));
  if (/unreachable|RuntimeError|memory access out of bounds/i.test(msg)) {
    return new TomolimbError('internal', `the reconstruction core crashed (${msg}); please report this with the photos`);
  }
  return new TomolimbError('input', msg);
}
