// The results on the page: the summary, the table of levels (hover and
// focus light the ring in the 3D view, and back), the circumference plot,
// the warnings, the 3D model, and the downloads (the command line's bytes).
import { circumferenceNote, circumferencePlot, levelRows, reportCsvText, reportJson, summaryItems } from '../app/results.js';
import type { Report } from '../core/types.js';
import type { ShownModel } from '../app/cases.js';
import { TomolimbError } from '../core/errors.js';
import { errorText } from '../app/core-text.js';
import { ModelView } from '../viewer/scene.js';
import { dateTime, num, onLanguageChange, t } from '../i18n/index.js';
import { length, onUnitChange, unit } from '../app/units.js';
import { warningTexts } from '../app/core-text.js';
import { $ } from './dom.js';
import { downloadFile as save } from './download.js';

const SVG = 'http://www.w3.org/2000/svg';

export class ResultsView {
  private view: ModelView | null = null;
  private viewFailed = false;
  private last: ShownModel | null = null;
  /** The last model as an AOP file, made by the core that keeps it (set by the build). */
  aopSource: (() => Promise<string>) | null = null;
  /** Called with the height a shift+click on the model points at (the reference level). */
  onHeight: ((heightMm: number) => void) | null = null;
  /** Called when a new model is shown in the 3D view (a comparison of the one before no longer applies). */
  onModel: (() => void) | null = null;

  /** The model shown (its STL and the vertices the 3D view draws), or null before a build. */
  get model(): ShownModel | null {
    return this.last;
  }

  /** Colour the 3D model per vertex (the comparison's map), or plain again (null). */
  showColours(colours: Float32Array | null) {
    this.view?.setColours(colours);
  }

  constructor() {
    $('dl-stl').addEventListener('click', () => this.last && save('model.stl', this.last.stl as Uint8Array<ArrayBuffer>, 'model/stl'));
    $('dl-report').addEventListener('click', () => this.last && save('report.json', reportJson(this.last.report), 'application/json'));
    // The CSV in the unit the page shows (its columns say which); STL, AOP and report.json stay in mm.
    $('dl-csv').addEventListener('click', () => this.last && save('report.csv', reportCsvText(this.last.report, unit()), 'text/csv'));
    $('dl-aop').addEventListener('click', () => void this.saveAop());
    // Another language or unit: the same model's numbers again, without building again.
    const again = () => {
      if (this.last) this.show(this.last, true);
      if (this.printedAt) this.preparePrint(this.printedVersion);
    };
    onLanguageChange(again);
    onUnitChange(again);
  }

  /** When the print page was last prepared, and for which version (a language switch prepares it again). */
  private printedAt: Date | null = null;
  private printedVersion = '';

  /** "Save for CAD/CAM": the AOP file, or one sentence on why the model cannot be one. */
  private async saveAop() {
    const source = this.aopSource;
    const msg = $('aop-msg');
    if (!source) return;
    msg.textContent = '';
    try {
      save('model.aop', await source(), 'application/octet-stream');
    } catch (e) {
      msg.textContent = e instanceof TomolimbError ? errorText(e) : (e as Error).message;
    }
  }

  /** Set up the 3D view (WebGL) before any model exists, while the page is idle. */
  prepareView() {
    const t = performance.now();
    this.ensureView();
    performance.measure('tomolimb:view-setup', { start: t, end: performance.now() });
  }

  /** Fill the printed page's header and pictures (just before printing). */
  preparePrint(version: string) {
    const name = $<HTMLInputElement>('case-name').value.trim();
    $('print-case').textContent = name || t('results.case_not_named');
    this.printedAt = new Date();
    this.printedVersion = version;
    $('print-date').textContent = dateTime(this.printedAt);
    $('print-version').textContent = `tomolimb ${version}`;
    const pics = this.view?.snapshots() ?? [];
    const alts = [t('results.view_front'), t('results.view_side'), t('results.view_above')];
    $('print-views').replaceChildren(...pics.map((src, i) => Object.assign(document.createElement('img'), { src, alt: alts[i] ?? '' })));
  }

  /** The 3D view's camera (test hook), or null without a view. */
  get camera() {
    return this.view?.cameraState() ?? null;
  }

  /** The report of the numbers shown (a build's or a reopened case's), or null (test hook). */
  get shownReport(): Report | null {
    return this.last?.report ?? null;
  }

  get hasView() {
    return !!this.view;
  }

  private ensureView() {
    if (this.view || this.viewFailed) return;
    try {
      this.view = new ModelView($('viewer'), (level, clicked) => this.highlightRow(level, clicked));
      this.view.onHeight = (h) => this.onHeight?.(h);
    } catch {
      this.viewFailed = true;
      $('viewer').replaceChildren(Object.assign(document.createElement('p'), { className: 'empty', textContent: t('results.no_webgl') }));
    }
  }

  /** The numbers, the table, the plot and the downloads (`again`: the same model in another language or unit). */
  show(m: ShownModel, again = false) {
    this.last = m;
    const rep = m.report;
    const list = document.createElement('dl');
    for (const [k, v] of summaryItems(rep, m.indices.length / 3, unit())) {
      const d = document.createElement('div');
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      d.append(dt, dd);
      list.append(d);
    }
    $('summary').replaceChildren(list);
    this.showTable(rep);
    const note = circumferenceNote(rep);
    $('levels-note').textContent = note ?? '';
    $('levels-note').hidden = !note;
    this.drawPlot(rep);
    const warn = $('warnings');
    warn.replaceChildren(...warningTexts(rep).map((w) => Object.assign(document.createElement('li'), { textContent: w })));
    warn.hidden = rep.warnings.length === 0;
    if (again) return;
    for (const id of ['dl-stl', 'dl-report', 'dl-csv', 'print']) $<HTMLButtonElement>(id).disabled = false;
    $<HTMLButtonElement>('dl-aop').disabled = !this.aopSource;
    $('aop-msg').textContent = '';
  }

  /** The 3D model, with a ring per level. */
  showModel(m: ShownModel) {
    this.ensureView();
    this.view?.setModel({
      positions: m.positions,
      indices: m.indices,
      normals: m.normals,
      heightMm: m.report.height_mm,
      levels: m.report.levels.map((l) => l.height_mm),
      outlines: m.outlines,
    });
    this.onModel?.();
  }

  private showTable(rep: Report) {
    const tbody = $('levels-table').querySelector('tbody')!;
    tbody.replaceChildren(
      ...levelRows(rep, unit()).map((row, i) => {
        const tr = document.createElement('tr');
        tr.tabIndex = 0;
        for (const v of [row.height, row.below, row.tape, row.circumference, row.area, row.widthA, row.widthB]) {
          const td = document.createElement(tr.children.length ? 'td' : 'th');
          if (!tr.children.length) td.setAttribute('scope', 'row');
          td.textContent = v;
          tr.append(td);
        }
        const on = () => {
          this.view?.highlight(i);
          this.highlightRow(i, false);
        };
        tr.addEventListener('mouseenter', on);
        tr.addEventListener('focus', on);
        tr.addEventListener('mouseleave', () => this.view?.highlight(null));
        tr.addEventListener('blur', () => this.view?.highlight(null));
        return tr;
      }),
    );
    $('levels-table').hidden = rep.levels.length === 0;
  }

  private highlightRow(level: number | null, clicked: boolean) {
    const rows = $('levels-table').querySelectorAll('tbody tr');
    rows.forEach((tr, i) => tr.classList.toggle('hi', i === level));
    if (clicked && level !== null) {
      const tr = rows[level] as HTMLElement | undefined;
      tr?.scrollIntoView({ block: 'nearest' });
      tr?.focus();
    }
  }

  private drawPlot(rep: Report) {
    const fig = $('plot');
    fig.hidden = rep.levels.length === 0;
    if (fig.hidden) return;
    const u = unit();
    const p = circumferencePlot(rep, undefined, undefined, u);
    const svg = $('plot-svg') as unknown as SVGSVGElement;
    svg.setAttribute('viewBox', `0 0 ${p.width} ${p.height}`);
    const el = (tag: string, attrs: Record<string, string | number>, text?: string) => {
      const e = document.createElementNS(SVG, tag);
      for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
      if (text != null) e.textContent = text;
      return e;
    };
    const kids: Element[] = [];
    for (const tick of p.xTicks) {
      kids.push(el('line', { x1: tick.x, x2: tick.x, y1: p.top, y2: p.bottom, class: 'gridline' }));
      kids.push(el('text', { x: tick.x, y: p.bottom + 14, 'text-anchor': 'middle', class: 'tick' }, num(tick.v)));
    }
    for (const tick of p.yTicks) {
      kids.push(el('line', { x1: p.left, x2: p.right, y1: tick.y, y2: tick.y, class: 'gridline' }));
      kids.push(el('text', { x: p.left - 6, y: tick.y + 4, 'text-anchor': 'end', class: 'tick' }, num(tick.v)));
    }
    if (p.tapePath) kids.push(el('path', { d: p.tapePath, class: 'curve tape' }));
    kids.push(el('path', { d: p.path, class: 'curve' }));
    for (const pt of p.points) {
      const c = el('circle', { cx: pt.x, cy: pt.y, r: 4, class: 'pt' });
      const l = rep.levels[pt.level];
      const values = { height: length(l.height_mm, u), tape: length(l.tape_circumference_mm, u), outline: length(l.circumference_mm, u) };
      c.appendChild(el('title', {}, t(typeof l.tape_circumference_mm === 'number' ? 'results.point' : 'results.point_outline', values)));
      kids.push(c);
    }
    kids.push(el('text', { x: (p.left + p.right) / 2, y: p.height - 6, 'text-anchor': 'middle', class: 'axis-label' }, t('results.axis_circumference', { unit: u })));
    kids.push(el('text', { x: 12, y: (p.top + p.bottom) / 2, transform: `rotate(-90 12 ${(p.top + p.bottom) / 2})`, 'text-anchor': 'middle', class: 'axis-label' }, t('results.axis_height', { unit: u })));
    svg.replaceChildren(...kids);
  }
}
