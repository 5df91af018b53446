// "Compare with an earlier model": an STL or AOP file (the file input, or a
// saved case through `compareWith`) against the model just built, run in the
// model worker; the volume change, the alignment, a table per level, and on
// the 3D model the radial difference as colours with a legend, which a
// button turns off and on. A file that cannot be compared gets one sentence
// naming it, and what was shown before stays.
import type { Comparison } from '../core/types.js';
import type { ShownModel } from '../app/cases.js';
import type { CompareArgs, Compared } from '../core/operations.js';
import { TomolimbError } from '../core/errors.js';
import { compareErrorText, compareRows, compareSummary, legend, scaleLimit, sideOnly, vertexColours } from '../app/compare.js';
import { onUnitChange, unit } from '../app/units.js';
import { onLanguageChange, t } from '../i18n/index.js';
import type { ResultsView } from './results-view.js';
import { $ } from './dom.js';

export interface CompareDeps {
  results: ResultsView;
  /** Runs the comparison (in the model worker). */
  run: (args: CompareArgs) => Promise<Compared>;
  /** A build is running: no comparison until it ends. */
  busy: () => boolean;
}

/** An earlier model to compare with the current one: its file name and bytes (STL, or AOP by its name). */
export interface EarlierModel {
  name: string;
  bytes: Uint8Array;
}

interface Shown {
  name: string;
  /** The earlier model itself, to compare again at other levels. */
  earlier: EarlierModel;
  /** The levels compared: the current report's (the results table's). */
  levels: number[];
  comparison: Comparison;
  radial: Float32Array;
  /** The current model's STL it was compared with (a new build makes it stale). */
  stl: Uint8Array;
  positions: Float32Array;
  limit: number;
  colours: Float32Array;
}

let instance: CompareView | null = null;

const levelsOf = (m: ShownModel): number[] => m.report.levels.map((l) => l.height_mm);
const sameLevels = (a: number[], b: number[]) => a.length === b.length && a.every((v, i) => v === b[i]);

/**
 * Compare an earlier model with the one on the page (for saved cases):
 * true when the comparison is shown, false when there is no model yet, a
 * build is running, or the file could not be compared (the page says why).
 */
export function compareWith(earlier: EarlierModel): Promise<boolean> {
  return instance ? instance.compareWith(earlier) : Promise.resolve(false);
}

export class CompareView {
  private shown: Shown | null = null;
  private mapOn = true;
  private error: { e: TomolimbError; file: string } | null = null;

  /** The page's comparison, the one `compareWith` (saved cases) goes to. */
  static create(d: CompareDeps): CompareView {
    instance = new CompareView(d);
    return instance;
  }

  private constructor(private d: CompareDeps) {
    const input = $<HTMLInputElement>('compare-input');
    input.addEventListener('change', () => void this.fromInput(input));
    $('compare-toggle').addEventListener('click', () => this.toggle());
    d.results.onModel = () => this.modelShown();
    onLanguageChange(() => this.render());
    onUnitChange(() => this.render());
  }

  /** What is shown, for tests: the comparison, the map (mm per vertex of `positions`) and its scale. */
  get state() {
    const s = this.shown;
    return s ? { name: s.name, comparison: s.comparison, radial: s.radial, positions: s.positions, limit: s.limit, mapOn: this.mapOn } : null;
  }

  /**
   * A model was drawn: the same mesh measured again keeps its map (and is
   * compared again when its levels changed, so the rows follow the results
   * table); another one ends the comparison.
   */
  private modelShown() {
    const m = this.d.results.model;
    $('compare').hidden = !m;
    if (this.shown && m && m.stl === this.shown.stl) {
      if (this.mapOn) this.d.results.showColours(this.shown.colours);
      if (!sameLevels(levelsOf(m), this.shown.levels)) void this.compareWith(this.shown.earlier);
      return;
    }
    this.shown = null;
    this.error = null;
    $('compare-status').textContent = '';
    this.render();
  }

  private async fromInput(input: HTMLInputElement) {
    const file = input.files?.[0];
    // The same file can be chosen again (after it was fixed, say).
    input.value = '';
    if (!file) return;
    let bytes: Uint8Array;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
    } catch (e) {
      this.fail(new TomolimbError('input', (e as Error).message, { photo: file.name }), file.name);
      return;
    }
    await this.compareWith({ name: file.name, bytes });
  }

  async compareWith(earlier: EarlierModel): Promise<boolean> {
    const m = this.d.results.model;
    if (!m || this.d.busy()) return false;
    // The rows at the levels of the results table (the clinic's from the reference, when one is set).
    const levels = levelsOf(m);
    this.error = null;
    $('compare-msg').hidden = true;
    $('compare-status').textContent = t('compare.working', { file: earlier.name });
    let r: Compared;
    try {
      r = await this.d.run({ earlier: earlier.bytes, earlierName: earlier.name, current: m.stl, currentName: 'model.stl', points: m.positions, levels });
    } catch (e) {
      this.fail(e instanceof TomolimbError ? e : new TomolimbError('internal', (e as Error)?.message ?? String(e)), earlier.name);
      return false;
    }
    $('compare-status').textContent = '';
    // Another model was built meanwhile: this comparison is of the one before.
    if (this.d.results.model?.stl !== m.stl) return false;
    // Only the side wall: a flat base or the distal cap has no meaningful horizontal difference.
    const radial = sideOnly(r.radial, m.normals);
    const limit = scaleLimit(radial);
    // The same earlier model at other levels keeps the map as it was (on or off).
    const again = this.shown?.earlier === earlier;
    this.shown = { name: earlier.name, earlier, levels, comparison: r.comparison, radial, stl: m.stl, positions: m.positions, limit, colours: vertexColours(radial, limit) };
    if (!again) this.mapOn = true;
    this.d.results.showColours(this.mapOn ? this.shown.colours : null);
    this.render();
    return true;
  }

  /** One sentence naming the file; the comparison shown before (if any) stays. */
  private fail(e: TomolimbError, file: string) {
    this.error = { e, file };
    $('compare-status').textContent = '';
    this.render();
  }

  private toggle() {
    if (!this.shown) return;
    this.mapOn = !this.mapOn;
    this.d.results.showColours(this.mapOn ? this.shown.colours : null);
    this.render();
  }

  /** Everything in the language and unit shown now. */
  private render() {
    const msg = $('compare-msg');
    msg.textContent = this.error ? compareErrorText(this.error.e, this.error.file) : '';
    msg.hidden = !this.error;
    const s = this.shown;
    const toggle = $<HTMLButtonElement>('compare-toggle');
    toggle.hidden = !s;
    toggle.textContent = t(this.mapOn ? 'compare.show_plain' : 'compare.show_map');
    toggle.setAttribute('aria-pressed', String(!this.mapOn));
    $('compare-body').hidden = !s;
    if (!s) return;
    const u = unit();
    $('compare-title').textContent = t('compare.title', { file: s.name });
    const list = document.createElement('dl');
    for (const [k, v] of compareSummary(s.comparison, u)) {
      const div = document.createElement('div');
      div.append(Object.assign(document.createElement('dt'), { textContent: k }), Object.assign(document.createElement('dd'), { textContent: v }));
      list.append(div);
    }
    $('compare-summary').replaceChildren(list);
    const lg = legend(s.limit);
    $('compare-scale').style.background = lg.gradient;
    $('compare-ticks').replaceChildren(
      ...lg.ticks.map((tick) => {
        const span = document.createElement('span');
        span.style.left = `${tick.at * 100}%`;
        span.textContent = tick.label;
        return span;
      }),
    );
    $('compare-legend').hidden = !this.mapOn;
    const tbody = $('compare-table').querySelector('tbody')!;
    tbody.replaceChildren(
      ...compareRows(s.comparison, u).map((row) => {
        const tr = document.createElement('tr');
        for (const v of [row.height, row.tapeEarlier, row.tapeNow, row.tapeChange, row.areaChange, row.radial]) {
          const td = document.createElement(tr.children.length ? 'td' : 'th');
          if (!tr.children.length) td.setAttribute('scope', 'row');
          td.textContent = v;
          tr.append(td);
        }
        return tr;
      }),
    );
  }
}
