// The photo guide's drawings: inline SVG, drawn here so the guide works
// offline and in the one-file edition (nothing to fetch), with no photos of
// people. Presentation attributes only (no style attributes: the page's
// content security policy allows no inline styles). Each is decorative: the
// step's text says everything it shows.

const svg = (body: string) =>
  `<svg viewBox="0 0 160 100" width="160" height="100" aria-hidden="true" focusable="false" xmlns="http://www.w3.org/2000/svg">${body}</svg>`;

/** The model: a rounded, tapering residual-limb shape standing at (cx, base). */
const model = (cx: number, base: number, h: number, fill = '#efe6d2') =>
  `<path d="M${cx - 14} ${base} C${cx - 15} ${base - h * 0.55} ${cx - 12} ${base - h * 0.85} ${cx - 6} ${base - h} Q${cx} ${base - h - 4} ${cx + 6} ${base - h} C${cx + 12} ${base - h * 0.85} ${cx + 15} ${base - h * 0.55} ${cx + 14} ${base} Z" fill="${fill}" stroke="#8a7b5c" stroke-width="1"/>`;

/** The turntable seen from the side, its top at `top`. */
const turntable = (cx: number, top: number) =>
  `<ellipse cx="${cx}" cy="${top + 5}" rx="34" ry="6" fill="#6b6f73"/><ellipse cx="${cx}" cy="${top}" rx="34" ry="6" fill="#9aa0a6" stroke="#55595d" stroke-width="1"/>`;

/** A phone on a tripod, its lens at (x, y), facing right. */
const tripod = (x: number, y: number, ground: number) =>
  `<line x1="${x - 4}" y1="${y + 8}" x2="${x - 14}" y2="${ground}" stroke="#37474f" stroke-width="2"/>` +
  `<line x1="${x - 4}" y1="${y + 8}" x2="${x + 4}" y2="${ground}" stroke="#37474f" stroke-width="2"/>` +
  `<line x1="${x - 4}" y1="${y + 8}" x2="${x - 4}" y2="${ground}" stroke="#37474f" stroke-width="2"/>` +
  `<rect x="${x - 8}" y="${y - 12}" width="8" height="22" rx="2" fill="#263238"/><circle cx="${x}" cy="${y}" r="2.5" fill="#4fc3f7" stroke="#263238"/>`;

export const PICTURES: Record<string, string> = {
  // A black cloth behind a pale model: the strongest contrast.
  background: svg(
    `<rect x="20" y="4" width="120" height="80" fill="#1b1b1b"/>` +
      [38, 62, 86, 110].map((x) => `<path d="M${x} 4 q4 40 0 80" stroke="#2c2c2c" stroke-width="3" fill="none"/>`).join('') +
      turntable(80, 80) +
      model(80, 80, 58) +
      `<rect x="0" y="84" width="160" height="16" fill="#d9d4c7"/>`,
  ),
  // From above: 36 marks, the first in red, the turn always one way.
  turntable: svg(
    `<circle cx="80" cy="50" r="40" fill="#b0b6bb" stroke="#55595d" stroke-width="1.5"/>` +
      Array.from({ length: 36 }, (_, k) => {
        const a = (k * 10 * Math.PI) / 180;
        const [c, s] = [Math.cos(a), Math.sin(a)];
        return `<line x1="${(80 + 40 * s).toFixed(1)}" y1="${(50 - 40 * c).toFixed(1)}" x2="${(80 + (k % 9 ? 35 : 31) * s).toFixed(1)}" y2="${(50 - (k % 9 ? 35 : 31) * c).toFixed(1)}" stroke="${k ? '#263238' : '#d32f2f'}" stroke-width="${k ? 1 : 2.5}"/>`;
      }).join('') +
      `<circle cx="80" cy="50" r="13" fill="#efe6d2" stroke="#8a7b5c"/><circle cx="80" cy="50" r="1.5" fill="#263238"/>` +
      `<path d="M124 36 A46 46 0 0 0 100 8" fill="none" stroke="#1d4e5f" stroke-width="2.5"/><path d="M100 8 l9 0 l-5 7 z" fill="#1d4e5f"/>`,
  ),
  // The lens at half the model's height, the phone level.
  tripod: svg(
    `<rect x="0" y="92" width="160" height="8" fill="#d9d4c7"/>` +
      `<rect x="96" y="62" width="12" height="30" fill="#8d6e63"/>` +
      turntable(102, 60) +
      model(102, 60, 50) +
      tripod(30, 35, 92) +
      `<line x1="32" y1="35" x2="124" y2="35" stroke="#1d4e5f" stroke-width="1.5" stroke-dasharray="4 3"/>` +
      `<path d="M128 10 v50 M124 10 h8 M124 60 h8" stroke="#55636b" stroke-width="1.2" fill="none"/><path d="M124 35 h8" stroke="#1d4e5f" stroke-width="2"/>` +
      `<rect x="14" y="6" width="30" height="9" rx="4.5" fill="#fff59d" stroke="#827717"/><circle cx="29" cy="10.5" r="3" fill="#9ccc65" stroke="#33691e"/>`,
  ),
  // The tape: lens to the turntable's centre, and the turntable's top up to the lens.
  measure: svg(
    `<rect x="0" y="92" width="160" height="8" fill="#d9d4c7"/>` +
      `<rect x="110" y="62" width="12" height="30" fill="#8d6e63"/>` +
      turntable(116, 60) +
      model(116, 60, 44, '#f4efe4') +
      tripod(26, 34, 92) +
      `<line x1="116" y1="26" x2="116" y2="66" stroke="#263238" stroke-width="1" stroke-dasharray="2 2"/>` +
      `<path d="M29 30 H113" stroke="#e65100" stroke-width="2"/><path d="M29 30 l6 -3 v6 z M113 30 l-6 -3 v6 z" fill="#e65100"/>` +
      `<path d="M44 60 H150" stroke="#263238" stroke-width="1" stroke-dasharray="2 2"/>` +
      `<path d="M44 36 V58" stroke="#1565c0" stroke-width="2"/><path d="M44 36 l-3 6 h6 z M44 58 l-3 -6 h6 z" fill="#1565c0"/>` +
      `<line x1="28" y1="34" x2="44" y2="34" stroke="#1565c0" stroke-width="1" stroke-dasharray="2 2"/>`,
  ),
  // 36 photos, one every 10 degrees.
  photos: svg(
    Array.from({ length: 36 }, (_, k) => {
      const a = (k * 10 * Math.PI) / 180;
      return `<circle cx="${(62 + 38 * Math.sin(a)).toFixed(1)}" cy="${(50 - 38 * Math.cos(a)).toFixed(1)}" r="${k ? 3 : 4.5}" fill="${k ? '#1d4e5f' : '#d32f2f'}"/>`;
    }).join('') +
      `<path d="M62 50 L62 12 A38 38 0 0 1 68.6 12.6 Z" fill="#fde6d5" stroke="#e65100"/>` +
      `<text x="116" y="44" font-size="20" font-family="sans-serif" fill="#1f2a30">36</text><text x="116" y="70" font-size="16" font-family="sans-serif" fill="#e65100">10°</text>`,
  ),
  // A finger holds the model on the screen: exposure and focus locked.
  lock: svg(
    `<rect x="46" y="4" width="68" height="92" rx="9" fill="#263238"/><rect x="51" y="12" width="58" height="74" fill="#1b1b1b"/>` +
      model(80, 74, 48) +
      `<rect x="66" y="36" width="28" height="26" fill="none" stroke="#ffca28" stroke-width="2"/>` +
      `<rect x="96" y="20" width="10" height="8" rx="1.5" fill="#ffca28"/><path d="M98 20 v-3 a3 3 0 0 1 6 0 v3" fill="none" stroke="#ffca28" stroke-width="1.5"/>` +
      `<path d="M122 70 q-8 -14 -22 -16 q-4 0 -2 4 l8 8 q-10 -2 -8 4 l12 10 q8 6 14 0 z" fill="#ffe0b2" stroke="#8d6e63"/>`,
  ),
  // The whole model and the turntable's top inside the frame, with room around.
  base: svg(
    `<rect x="30" y="4" width="100" height="92" fill="#1b1b1b"/>` +
      turntable(80, 76) +
      model(80, 76, 56) +
      `<rect x="38" y="12" width="84" height="76" fill="none" stroke="#9ccc65" stroke-width="1.5" stroke-dasharray="5 3"/>` +
      `<path d="M30 4 h12 M30 4 v12 M130 4 h-12 M130 4 v12 M30 96 h12 M30 96 v-12 M130 96 h-12 M130 96 v-12" stroke="#ffffff" stroke-width="2.5" fill="none"/>`,
  ),
};

/** The guide's steps in order: their message keys are `guide.<step>.title` and `.text`. */
export const STEPS = ['background', 'turntable', 'tripod', 'measure', 'photos', 'lock', 'base'] as const;
