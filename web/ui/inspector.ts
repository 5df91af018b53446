// "What the app saw": the camera and the turn as given and as used
// (camera-view.ts), each photo's working grey image with the outline the
// core kept, the turntable axis it estimated, the base line and the
// turntable's rim, a live threshold preview (re-segmented in a worker), the
// sinogram of a chosen row, and the cross-sections of the reconstructed field.
import type { Overlays, Prepared, Report, Settings, SilhouetteMeta, SliceGrid } from '../core/types.js';
import { showCameraCheck } from './camera-view.js';
import { BackgroundView } from './background-view.js';
import { MARK_SIZES, Marks, type MarkKind, type MarkSize } from '../app/marks.js';
import { errorText } from '../app/core-text.js';
import { TomolimbError } from '../core/errors.js';
import { num, onLanguageChange, t as tr } from '../i18n/index.js';
import { length, onUnitChange, unit } from '../app/units.js';

export interface InspectorDeps {
  segment(grey: Uint8Array, width: number, height: number, name: string, threshold: string): Promise<{ silhouette: SilhouetteMeta; mask: Uint8Array }>;
  slice(iy: number): Promise<Float32Array>;
  /** The working grey image of photo i (decoded again on demand: the build keeps none). */
  grey(i: number): Promise<Uint8Array>;
  useThreshold(value: number): void;
  /** Build again: the marks (this.marks) go with the learned background. */
  rebuild(): void;
}

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

interface Sil {
  meta: SilhouetteMeta;
  mask: Uint8Array;
}

function outlinePixels(s: Sil): number[] {
  const { x0, y0, w, h, width } = s.meta;
  const out: number[] = [];
  const m = s.mask;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (!m[y * w + x]) continue;
      if (x === 0 || y === 0 || x === w - 1 || y === h - 1 || !m[y * w + x - 1] || !m[y * w + x + 1] || !m[(y - 1) * w + x] || !m[(y + 1) * w + x]) {
        out.push((y0 + y) * width + x0 + x);
      }
    }
  }
  return out;
}

/** A line that ends near its start is a loop (a base outline all round; a rim not hidden anywhere). */
function closesOnItself(pts: [number, number][]): boolean {
  const d = (a: [number, number], b: [number, number]) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  const steps = pts.slice(1).map((p, i) => d(p, pts[i])).sort((a, b) => a - b);
  return d(pts[0], pts[pts.length - 1]) < 3 * steps[steps.length >> 1];
}

export class Inspector {
  /** The background learned from the photos (shown by the build beside the camera). */
  readonly background = new BackgroundView();
  /** The user's corrections of the outline, kept until removed. */
  readonly marks = new Marks();
  /** Whether the last build learned a background (marks need one). */
  private learned = false;
  private prepared: Prepared[] = [];
  private names: string[] = [];
  private report: Report | null = null;
  private grid: SliceGrid | null = null;
  private overlays: Overlays | null = null;
  private index = 0;
  private preview: Sil | null = null;
  private previewToken = 0;
  private sliceToken = 0;
  private timer = 0;
  /** A few recently viewed grey images (each is a whole working image). */
  private greys = new Map<number, Uint8Array>();
  private greyToken = 0;
  /** The part of the working images around the model (all views), with a margin. */
  private crop = { x: 0, y: 0, w: 1, h: 1 };
  /**
   * The keyboard cursor on the photo, in working pixels: the arrow keys move
   * it, Enter marks there. It stays put from photo to photo (the background
   * does not turn).
   */
  private cursor: { x: number; y: number } | null = null;

  constructor(private deps: InspectorDeps) {
    $('photo-prev').addEventListener('click', () => this.select(this.index - 1));
    $('photo-next').addEventListener('click', () => this.select(this.index + 1));
    $<HTMLSelectElement>('photo-index').addEventListener('change', (e) => this.select(Number((e.target as HTMLSelectElement).value)));
    $('live-threshold').addEventListener('input', () => this.schedulePreview());
    $('sino-row').addEventListener('input', () => {
      this.drawSinogram();
      this.drawPhoto();
    });
    $('slice').addEventListener('input', () => this.drawSlice());
    $('use-threshold').addEventListener('click', () => deps.useThreshold(Number($<HTMLInputElement>('live-threshold').value)));
    const canvas = $('photo-canvas');
    canvas.addEventListener('click', (e) => this.mark(e));
    canvas.addEventListener('keydown', (e) => this.key(e));
    // The cross shows while the photo has the keyboard's focus.
    canvas.addEventListener('focus', () => {
      this.sayCursor();
      this.drawPhoto();
    });
    canvas.addEventListener('blur', () => this.drawPhoto());
    $('marks-rebuild').addEventListener('click', () => deps.rebuild());
    $('mark-size').addEventListener('change', () => this.drawPhoto());
    $('marks-clear').addEventListener('click', () => {
      this.marks.clear();
      this.renderMarks();
      this.drawPhoto();
    });
    onLanguageChange(() => this.renderMarks());
    this.renderMarks();
    // Another language or unit: the same build's words and numbers again.
    const again = () => {
      if (!this.report || !this.settings || !this.overlays) return;
      this.showTexts();
      this.select(this.index);
      this.drawSinogram();
      this.sliceLabel();
    };
    onLanguageChange(again);
    onUnitChange(again);
  }

  /** Whether the last build learned a background from the photos (not a black cloth). */
  setLearned(learned: boolean) {
    this.learned = learned;
    this.renderMarks();
  }

  private markMode(): MarkKind | null {
    const v = document.querySelector<HTMLInputElement>('input[name=mark-mode]:checked')?.value;
    return v === 'background' || v === 'model' ? v : null;
  }

  /** A click on the photo, in the mode chosen: a mark at that working pixel (and the keyboard cursor there). */
  private mark(e: MouseEvent) {
    const kind = this.markMode();
    const p = this.prepared[this.index];
    if (!kind || !p || !this.learned) return;
    const c = $<HTMLCanvasElement>('photo-canvas');
    const box = c.getBoundingClientRect();
    if (box.width <= 0 || box.height <= 0) return;
    const x = this.crop.x + ((e.clientX - box.left) * c.width) / box.width;
    const y = this.crop.y + ((e.clientY - box.top) * c.height) / box.height;
    this.cursor = { x, y };
    this.addMark(kind, x, y);
  }

  private addMark(kind: MarkKind, x: number, y: number) {
    const p = this.prepared[this.index];
    const size = $<HTMLSelectElement>('mark-size').value as MarkSize;
    this.marks.add(kind, this.index, x, y, size, p.silhouette.width);
    this.renderMarks();
    this.drawPhoto();
  }

  /** The cursor at the middle of the part shown, unless it is already on it. */
  private placeCursor() {
    const c = this.crop, k = this.cursor;
    if (!k || k.x < c.x || k.y < c.y || k.x >= c.x + c.w || k.y >= c.y + c.h) this.cursor = { x: Math.round(c.x + c.w / 2), y: Math.round(c.y + c.h / 2) };
  }

  /** Whether working pixel (x, y) of the photo shown is inside the outline the build used. */
  private inside(x: number, y: number): boolean {
    const p = this.prepared[this.index];
    if (!p) return false;
    const s = p.silhouette;
    const u = Math.floor(x) - s.x0, v = Math.floor(y) - s.y0;
    return u >= 0 && v >= 0 && u < s.w && v < s.h && !!p.mask[v * s.w + u];
  }

  /** The live region under the photo: what the keyboard did there. */
  private say(text: string) {
    $('photo-cursor').textContent = text;
  }

  private sayCursor() {
    this.placeCursor();
    const k = this.cursor!;
    this.say(tr(this.inside(k.x, k.y) ? 'marks.cursor.inside' : 'marks.cursor.outside', { x: Math.round(k.x), y: Math.round(k.y) }));
  }

  /**
   * The photo by keyboard: the arrows move the cross (Shift: ten times as
   * far), Enter marks the background there, Shift+Enter the model, Delete
   * (or Backspace) removes the mark nearest the cross, Page Up and Page Down
   * show the previous and next photo.
   */
  private key(e: KeyboardEvent) {
    if (!this.prepared.length || e.altKey || e.ctrlKey || e.metaKey) return;
    this.placeCursor();
    const k = this.cursor!;
    const c = this.crop;
    const step = Math.max(1, Math.round(c.w / 100)) * (e.shiftKey ? 10 : 1);
    const move: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    if (e.key in move) {
      const [dx, dy] = move[e.key];
      k.x = Math.min(c.x + c.w - 1, Math.max(c.x, k.x + dx * step));
      k.y = Math.min(c.y + c.h - 1, Math.max(c.y, k.y + dy * step));
      this.sayCursor();
      this.drawPhoto();
    } else if (e.key === 'Enter') {
      if (!this.learned) this.say(tr('marks.dark'));
      else {
        const kind: MarkKind = e.shiftKey ? 'model' : 'background';
        this.addMark(kind, k.x, k.y);
        this.say(tr(kind === 'model' ? 'marks.added.model' : 'marks.added.background', { x: Math.round(k.x), y: Math.round(k.y) }));
      }
    } else if (e.key === 'Delete' || e.key === 'Backspace') {
      const i = this.marks.nearest(this.index, k.x, k.y);
      if (i < 0) this.say(tr('marks.none_to_remove'));
      else {
        const m = this.marks.all[i];
        const values = { x: Math.round(m.x), y: Math.round(m.y) };
        this.marks.remove(i);
        this.renderMarks();
        this.drawPhoto();
        this.say(tr(m.model ? 'marks.removed.model' : 'marks.removed.background', values));
      }
    } else if (e.key === 'PageUp' || e.key === 'PageDown') {
      this.select(this.index + (e.key === 'PageUp' ? -1 : 1));
      this.say(tr('marks.photo', { n: this.index + 1, count: this.prepared.length, name: this.names[this.index] ?? '' }));
    } else return;
    e.preventDefault();
  }

  /** Test hook: the keyboard cursor on the photo, in working pixels. */
  get cursorAt(): { x: number; y: number } | null {
    return this.cursor ? { ...this.cursor } : null;
  }

  /** Test hook: the photo shown (0-based). */
  get shown(): number {
    return this.index;
  }

  /** The marks' texts and list, in the page's language. */
  private renderMarks() {
    const set = (id: string, key: string) => ($(id).textContent = tr(key));
    set('marks-legend', 'marks.legend');
    set('marks-mode-label', 'marks.mode');
    set('mark-mode-none', 'marks.none');
    set('mark-mode-background', 'marks.background');
    set('mark-mode-model', 'marks.model');
    set('mark-size-label', 'marks.size');
    set('mark-size-small', 'marks.small');
    set('mark-size-medium', 'marks.medium');
    set('mark-size-large', 'marks.large');
    set('marks-rebuild', 'marks.rebuild');
    set('marks-clear', 'marks.clear');
    set('marks-keys', 'marks.keys');
    set('marks-help', this.learned || !this.prepared.length ? 'marks.help' : 'marks.dark');
    for (const r of document.querySelectorAll<HTMLInputElement>('input[name=mark-mode]')) r.disabled = !this.learned && r.value !== '';
    const list = $('marks-list');
    list.replaceChildren(
      ...this.marks.all.map((m, i) => {
        const li = document.createElement('li');
        const values = { x: Math.round(m.x), y: Math.round(m.y), photo: this.names[m.view] ?? String(m.view + 1) };
        li.append(tr(m.model ? 'marks.item.model' : 'marks.item.background', values), ' ');
        const b = document.createElement('button');
        b.type = 'button';
        b.textContent = tr('marks.remove');
        b.addEventListener('click', () => {
          this.marks.remove(i);
          this.renderMarks();
          this.drawPhoto();
        });
        li.append(b);
        return li;
      }),
    );
    $<HTMLButtonElement>('marks-rebuild').disabled = this.marks.length === 0 || !this.learned;
    $<HTMLButtonElement>('marks-clear').disabled = this.marks.length === 0;
  }

  private settings: Settings | null = null;

  /** The camera check and the overlay note, in the current language and unit. */
  private showTexts() {
    const overlays = this.overlays!;
    const rims = overlays.turntable_rims.filter((r) => r.length > 1).length;
    showCameraCheck(this.report!, this.settings!, rims);
    const bases = overlays.base_lines.filter((l) => l.length > 1).length;
    $('overlay-note').textContent = tr(bases === 0 ? 'inspector.no_base_line' : 'inspector.base_line');
  }

  show(prepared: Prepared[], names: string[], report: Report, grid: SliceGrid, overlays: Overlays, settings: Settings) {
    this.prepared = prepared;
    this.overlays = overlays;
    this.report = report;
    this.settings = settings;
    this.showTexts();
    this.greys.clear();
    for (const [i, p] of prepared.entries()) if (p.grey) this.greys.set(i, p.grey);
    this.names = names;
    this.report = report;
    this.grid = grid;
    this.preview = null;
    {
      const W = prepared[0].silhouette.width, H = prepared[0].silhouette.height;
      let x0 = W, y0 = H, x1 = 0, y1 = 0;
      for (const p of prepared) {
        const s = p.silhouette;
        x0 = Math.min(x0, s.x0);
        y0 = Math.min(y0, s.y0);
        x1 = Math.max(x1, s.x0 + s.w);
        y1 = Math.max(y1, s.y0 + s.h);
      }
      const m = Math.round(Math.max(x1 - x0, y1 - y0) * 0.12);
      x0 = Math.max(0, x0 - m);
      y0 = Math.max(0, y0 - m);
      x1 = Math.min(W, x1 + m);
      y1 = Math.min(H, y1 + m);
      this.crop = x1 > x0 && y1 > y0 ? { x: x0, y: y0, w: x1 - x0, h: y1 - y0 } : { x: 0, y: 0, w: W, h: H };
    }
    this.placeCursor();
    this.say('');
    $('inspector-empty').hidden = true;
    $('inspector-body').hidden = false;
    const sel = $<HTMLSelectElement>('photo-index');
    sel.replaceChildren(...names.map((n, i) => new Option(`${i + 1}. ${n}`, String(i))));
    const g = prepared[0].silhouette;
    const row = $<HTMLInputElement>('sino-row');
    row.max = String(g.height - 1);
    row.value = String(Math.round(this.crop.y + this.crop.h * 0.6));
    const sl = $<HTMLInputElement>('slice');
    sl.max = String(Math.max(0, grid.ny - 1));
    sl.value = String(Math.floor(grid.ny * 0.4));
    this.select(Math.min(this.index, prepared.length - 1));
    // Each picture in its own task, so the page never stalls.
    setTimeout(() => this.drawSinogram(), 0);
    setTimeout(() => void this.drawSlice(), 0);
  }

  hide() {
    $('inspector-empty').hidden = false;
    $('inspector-body').hidden = true;
  }

  select(i: number) {
    if (!this.prepared.length) return;
    this.index = (i + this.prepared.length) % this.prepared.length;
    $<HTMLSelectElement>('photo-index').value = String(this.index);
    const t = this.prepared[this.index].silhouette.threshold;
    const slider = $<HTMLInputElement>('live-threshold');
    slider.value = String(Math.round(t));
    $('live-threshold-out').textContent = String(Math.round(t));
    this.preview = null;
    void this.loadGrey(this.index);
    const low = this.prepared[this.index].silhouette.low_threshold;
    $('live-info').textContent = low != null ? tr('inspector.cut_shaded', { cut: Math.round(t), low: Math.round(low) }) : tr('inspector.cut', { cut: Math.round(t) });
    this.drawPhoto();
  }

  private async loadGrey(i: number) {
    if (this.greys.has(i)) return;
    const token = ++this.greyToken;
    try {
      const g = await this.deps.grey(i);
      this.greys.set(i, g);
      while (this.greys.size > 4) this.greys.delete(this.greys.keys().next().value!);
      if (token === this.greyToken && i === this.index) this.drawPhoto();
    } catch {
      // The outline is still shown on black.
    }
  }

  private schedulePreview() {
    const v = Number($<HTMLInputElement>('live-threshold').value);
    $('live-threshold-out').textContent = String(v);
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.runPreview(v), 40);
  }

  private async runPreview(v: number) {
    const p = this.prepared[this.index];
    const grey = this.greys.get(this.index);
    if (!p || !grey) return;
    const token = ++this.previewToken;
    try {
      const r = await this.deps.segment(grey, p.silhouette.width, p.silhouette.height, this.names[this.index], String(v));
      if (token !== this.previewToken) return;
      this.preview = { meta: r.silhouette, mask: r.mask };
      const used = p.silhouette.area_px;
      const change = used ? ((r.silhouette.area_px - used) / used) * 100 : 0;
      const values = { cut: v, change: `${change >= 0 ? '+' : ''}${num(change, 1)}` };
      $('live-info').textContent = tr(r.silhouette.touches_edge ? 'inspector.preview_edge' : 'inspector.preview', values);
      this.drawPhoto();
    } catch (e) {
      if (token !== this.previewToken) return;
      this.preview = null;
      $('live-info').textContent = tr('inspector.preview_failed', { cut: v, problem: e instanceof TomolimbError ? errorText(e) : (e as Error).message });
      this.drawPhoto();
    }
  }

  private drawPhoto() {
    const p = this.prepared[this.index];
    if (!p) return;
    const { width, height } = p.silhouette;
    const c = $<HTMLCanvasElement>('photo-canvas');
    const cr = this.crop;
    c.width = cr.w;
    c.height = cr.h;
    const ctx = c.getContext('2d')!;
    // Only the part around the model: the rest of the photo is background.
    const img = new ImageData(cr.w, cr.h);
    const d = img.data;
    const g = this.greys.get(this.index);
    for (let y = 0; y < cr.h; y++) {
      const row = (cr.y + y) * width + cr.x;
      for (let x = 0, o = y * cr.w * 4; x < cr.w; x++, o += 4) {
        const v = g ? g[row + x] : 0;
        d[o] = d[o + 1] = d[o + 2] = v;
        d[o + 3] = 255;
      }
    }
    const r = Math.max(1, Math.round(cr.w / 450));
    const paint = (pix: number[], rgb: [number, number, number]) => {
      for (const q of pix) {
        const x = (q % width) - cr.x, y = Math.floor(q / width) - cr.y;
        for (let dy = -r + 1; dy < r; dy++) {
          for (let dx = -r + 1; dx < r; dx++) {
            const xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= cr.w || yy >= cr.h) continue;
            const o = (yy * cr.w + xx) * 4;
            d[o] = rgb[0];
            d[o + 1] = rgb[1];
            d[o + 2] = rgb[2];
          }
        }
      }
    };
    paint(outlinePixels({ meta: p.silhouette, mask: p.mask }), [40, 220, 90]);
    if (this.preview) paint(outlinePixels(this.preview), [60, 150, 255]);
    ctx.putImageData(img, 0, 0);
    ctx.translate(-cr.x, -cr.y);
    ctx.lineWidth = r * 1.5;
    if (this.report) {
      const scale = this.report.camera.photo_width / width;
      const slope = Math.tan((this.report.axis.tilt_deg * Math.PI) / 180);
      const col = (v: number) => this.report!.axis.column / scale + slope * (v - height / 2);
      ctx.strokeStyle = 'rgb(255,140,0)';
      ctx.setLineDash([8 * r, 5 * r]);
      ctx.beginPath();
      ctx.moveTo(col(0), 0);
      ctx.lineTo(col(height), height);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    if (this.report && this.overlays) {
      // Overlays are in the original photo's pixels.
      const k = width / this.report.camera.photo_width;
      const line = (pts: [number, number][] | undefined, colour: string) => {
        if (!pts || pts.length < 2) return;
        ctx.strokeStyle = colour;
        ctx.beginPath();
        pts.forEach(([u, v], i) => (i ? ctx.lineTo(u * k, v * k) : ctx.moveTo(u * k, v * k)));
        if (closesOnItself(pts)) ctx.closePath();
        ctx.stroke();
      };
      line(this.overlays.turntable_rims[this.index], 'rgb(255,220,0)');
      line(this.overlays.base_lines[this.index], 'rgb(0,210,255)');
    }
    // The user's marks on this photo: background red and dashed, the model green.
    for (const m of this.marks.on(this.index)) {
      ctx.strokeStyle = m.model ? 'rgb(40,220,90)' : 'rgb(255,70,70)';
      ctx.setLineDash(m.model ? [] : [4 * r, 3 * r]);
      ctx.beginPath();
      ctx.arc(m.x, m.y, m.radius_px, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    // The keyboard cursor, while the photo has the focus: a cross, black
    // under white so it shows on any photo, and the circle a mark there takes.
    if (this.cursor && document.activeElement === c) {
      const { x, y } = this.cursor;
      const arm = 12 * r;
      const radius = Math.max(2, MARK_SIZES[$<HTMLSelectElement>('mark-size').value as MarkSize] * width);
      for (const [colour, w] of [['rgb(0,0,0)', 4 * r], ['rgb(255,255,255)', 2 * r]] as const) {
        ctx.strokeStyle = colour;
        ctx.lineWidth = w;
        ctx.beginPath();
        ctx.moveTo(x - arm, y);
        ctx.lineTo(x + arm, y);
        ctx.moveTo(x, y - arm);
        ctx.lineTo(x, y + arm);
        ctx.moveTo(x + radius, y);
        ctx.arc(x, y, radius, 0, 2 * Math.PI);
        ctx.stroke();
      }
      ctx.lineWidth = r * 1.5;
    }
    const row = Number($<HTMLInputElement>('sino-row').value);
    ctx.strokeStyle = 'rgba(255,60,160,0.9)';
    ctx.beginPath();
    ctx.moveTo(0, row + 0.5);
    ctx.lineTo(width, row + 0.5);
    ctx.stroke();
  }

  private drawSinogram() {
    if (!this.prepared.length) return;
    const row = Number($<HTMLInputElement>('sino-row').value);
    const { width, height } = this.prepared[0].silhouette;
    const n = this.prepared.length;
    const c = $<HTMLCanvasElement>('sino-canvas');
    const cx = this.crop.x, cw = this.crop.w;
    c.width = cw;
    c.height = n;
    const ctx = c.getContext('2d')!;
    const img = ctx.createImageData(cw, n);
    const d = img.data;
    for (let k = 0; k < n; k++) {
      const p = this.prepared[k];
      const s = p.silhouette;
      for (let x = cx; x < cx + cw; x++) {
        const o = (k * cw + x - cx) * 4;
        let inside = false;
        if (row >= s.y0 && row < s.y0 + s.h && x >= s.x0 && x < s.x0 + s.w) inside = !!p.mask[(row - s.y0) * s.w + (x - s.x0)];
        d[o] = d[o + 1] = d[o + 2] = inside ? 255 : 0;
        d[o + 3] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
    const mm = this.report ? this.report.mm_per_px * (this.report.camera.photo_width / width) : 0;
    const y = this.report ? this.report.camera.camera_height_mm + (height / 2 - row) * mm : 0;
    const values = { row: row + 1, rows: height, height: length(Math.max(0, y), unit(), unit() === 'mm' ? 0 : 1) };
    $('sino-row-out').textContent = tr(this.report?.camera.model === 'pinhole' ? 'inspector.row_height' : 'inspector.row', values);
  }

  /** The chosen cross-section's height, in the unit shown. */
  private sliceLabel() {
    const g = this.grid;
    if (!g) return;
    const iy = Number($<HTMLInputElement>('slice').value);
    $('slice-out').textContent = length(g.origin[1] + iy * g.spacing, unit());
  }

  private async drawSlice() {
    const g = this.grid;
    if (!g) return;
    const iy = Number($<HTMLInputElement>('slice').value);
    this.sliceLabel();
    const token = ++this.sliceToken;
    let s: Float32Array;
    try {
      s = await this.deps.slice(iy);
    } catch {
      if (token === this.sliceToken) $('slice-out').textContent += ' (build again to see cross-sections)';
      return;
    }
    if (token !== this.sliceToken) return;
    const c = $<HTMLCanvasElement>('slice-canvas');
    c.width = g.nx;
    c.height = g.nz;
    const ctx = c.getContext('2d')!;
    const img = ctx.createImageData(g.nx, g.nz);
    const d = img.data;
    let max = 1e-6;
    for (const v of s) if (v > max) max = v;
    for (let i = 0; i < s.length; i++) {
      const v = s[i];
      const o = i * 4;
      if (v > 0) {
        const t = 0.35 + 0.65 * Math.min(1, v / max);
        d[o] = 230 * t;
        d[o + 1] = 180 * t;
        d[o + 2] = 120 * t;
      } else {
        d[o] = d[o + 1] = d[o + 2] = 30;
      }
      d[o + 3] = 255;
    }
    // The boundary (zero crossing) in white.
    for (let z = 0; z < g.nz; z++) {
      for (let x = 0; x < g.nx; x++) {
        const i = z * g.nx + x;
        const inside = s[i] > 0;
        const edge = (x + 1 < g.nx && s[i + 1] > 0 !== inside) || (z + 1 < g.nz && s[i + g.nx] > 0 !== inside);
        if (edge) d[i * 4] = d[i * 4 + 1] = d[i * 4 + 2] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
  }
}
