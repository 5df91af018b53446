// The user's corrections of the outline, marked on the photos in "What the
// app saw": a disc that is background (in every photo, since the background
// does not turn: a stain on the wall, a shadow taken for the model) or the
// model (in that photo only: a part of the model the colours lost). They
// reach the core with the learned background (its meta's `marks`) and the
// next build segments every photo with them.
import type { SegmentMark } from '../core/types.js';

export type MarkKind = 'background' | 'model';

/** Brush sizes, as a share of the working photo's width. */
export const MARK_SIZES = { small: 0.01, medium: 0.025, large: 0.06 } as const;
export type MarkSize = keyof typeof MARK_SIZES;

export class Marks {
  private list: SegmentMark[] = [];

  get all(): readonly SegmentMark[] {
    return this.list;
  }

  get length(): number {
    return this.list.length;
  }

  /** A mark at working pixel (x, y) of photo `view`, for a working photo `width` wide. */
  add(kind: MarkKind, view: number, x: number, y: number, size: MarkSize, width: number): SegmentMark {
    const m: SegmentMark = { x, y, radius_px: Math.max(2, MARK_SIZES[size] * width), model: kind === 'model', view };
    this.list.push(m);
    return m;
  }

  remove(i: number) {
    this.list.splice(i, 1);
  }

  clear() {
    this.list = [];
  }

  /** The marks drawn on photo `view`: the background's everywhere, the model's on its own photo. */
  on(view: number): SegmentMark[] {
    return this.list.filter((m) => !m.model || m.view === view);
  }

  /**
   * The index (in `all`) of the mark drawn on photo `view` nearest to working
   * pixel (x, y), or -1 when none is drawn there: the one Delete removes at
   * the keyboard cursor. Of two equally near, the later.
   */
  nearest(view: number, x: number, y: number): number {
    let best = -1;
    let bestD = Infinity;
    this.list.forEach((m, i) => {
      if (m.model && m.view !== view) return;
      const d = Math.hypot(m.x - x, m.y - y);
      if (d <= bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }

  /** For the core (copies: the build may outlive later edits). */
  toCore(): SegmentMark[] {
    return this.list.map((m) => ({ ...m }));
  }
}
