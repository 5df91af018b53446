// The unit the page shows lengths in: millimetres (the default), centimetres
// or inches, chosen by the user and remembered. Only what the page shows and
// the CSV change: the core, the STL, the AOP file and report.json are in
// millimetres always. Volumes stay in millilitres; areas follow the length
// (mm², cm², in²).
import { num } from '../i18n/index.js';

export const UNITS = ['mm', 'cm', 'in'] as const;
export type Unit = (typeof UNITS)[number];
export const UNITS_STORAGE_KEY = 'tomolimb.units';

/** Millimetres in one unit. */
export const MM_PER: Record<Unit, number> = { mm: 1, cm: 10, in: 25.4 };
/** Decimals a length is shown with: a tenth of a millimetre, a hundredth of a centimetre or an inch. */
export const LENGTH_DIGITS: Record<Unit, number> = { mm: 1, cm: 2, in: 2 };
/** Decimals an area is shown with. */
export const AREA_DIGITS: Record<Unit, number> = { mm: 0, cm: 2, in: 2 };
/** The area unit that goes with each length unit. */
export const AREA_UNIT: Record<Unit, string> = { mm: 'mm²', cm: 'cm²', in: 'in²' };

export function isUnit(x: unknown): x is Unit {
  return typeof x === 'string' && (UNITS as readonly string[]).includes(x);
}

/** A length in millimetres in `unit`. */
export function fromMm(mm: number, unit: Unit): number {
  return mm / MM_PER[unit];
}

/** An area in square millimetres in `unit` squared. */
export function areaFromMm2(mm2: number, unit: Unit): number {
  return mm2 / (MM_PER[unit] * MM_PER[unit]);
}

/** A length for the page: the number in the language's way, without the unit ('–' when unknown). */
export function lengthNumber(mm: number | null | undefined, unit: Unit, digits = LENGTH_DIGITS[unit]): string {
  return typeof mm === 'number' && Number.isFinite(mm) ? num(fromMm(mm, unit), digits) : '–';
}

/** A length for the page with its unit, e.g. "12,34 cm". */
export function length(mm: number | null | undefined, unit: Unit, digits = LENGTH_DIGITS[unit]): string {
  const n = lengthNumber(mm, unit, digits);
  return n === '–' ? n : `${n} ${unit}`;
}

/** An area for the page: the number without its unit. */
export function areaNumber(mm2: number | null | undefined, unit: Unit): string {
  return typeof mm2 === 'number' && Number.isFinite(mm2) ? num(areaFromMm2(mm2, unit), AREA_DIGITS[unit]) : '–';
}

let current: Unit = 'mm';
const listeners = new Set<(u: Unit) => void>();

export function unit(): Unit {
  return current;
}

/** Switches the unit and tells whoever listens (the page shows its numbers again). */
export function setUnit(u: Unit): void {
  if (u === current) return;
  current = u;
  for (const f of listeners) f(u);
}

export function onUnitChange(f: (u: Unit) => void): () => void {
  listeners.add(f);
  return () => listeners.delete(f);
}

/** The unit to start in: the one chosen before, else millimetres. */
export function pickUnit(stored: string | null | undefined): Unit {
  return isUnit(stored) ? stored : 'mm';
}
