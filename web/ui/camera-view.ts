// "What the app saw", the camera and turntable part: a table of each
// quantity as given and as used (web/app/camera-check.ts), and a bar per
// photo of its turn against an even step, the photos far off named.
import { cameraRows, turnChart, turnText, viewTurns } from '../app/camera-check.js';
import type { Report, Settings } from '../core/types.js';
import { num, t as tr } from '../i18n/index.js';
import { unit } from '../app/units.js';
import { $ } from './dom.js';

const SVG = 'http://www.w3.org/2000/svg';

function svg(tag: string, attrs: Record<string, string | number>, text?: string): SVGElement {
  const e = document.createElementNS(SVG, tag) as SVGElement;
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text != null) e.textContent = text;
  return e;
}

export function showCameraCheck(rep: Report, settings: Settings, rimsFound: number) {
  const rows = cameraRows(rep, settings, rimsFound, unit()).map((r) => {
    const tr = document.createElement('tr');
    tr.classList.toggle('flag', r.flag);
    const th = Object.assign(document.createElement('th'), { scope: 'row', textContent: r.what });
    tr.append(th, ...[r.given, r.used, r.how].map((t) => Object.assign(document.createElement('td'), { textContent: t })));
    return tr;
  });
  $('camera-table').querySelector('tbody')!.replaceChildren(...rows);

  const turns = viewTurns(rep);
  $('turn-text').textContent = turnText(rep);
  const c = turnChart(turns);
  const kids: SVGElement[] = [
    svg('rect', { x: 0, y: c.farTop, width: c.width, height: c.farBottom - c.farTop, class: 'band' }),
    svg('line', { x1: 0, x2: c.width, y1: c.zero, y2: c.zero, class: 'zero' }),
    svg('text', { x: 2, y: c.farTop - 2, class: 'tick' }, '+3°'),
    svg('text', { x: 2, y: c.farBottom + 9, class: 'tick' }, '−3°'),
  ];
  for (const b of c.bars) {
    const bar = svg('rect', { x: b.x, y: b.y, width: b.w, height: b.h, class: b.far ? 'bar far' : 'bar' });
    const sigma = b.view.sigmaDeg != null ? ` ± ${num(b.view.sigmaDeg, 2)}°` : '';
    bar.append(svg('title', {}, `${b.view.index + 1}. ${b.view.name}: ${b.view.offsetDeg >= 0 ? '+' : ''}${num(b.view.offsetDeg, 2)}°${sigma}`));
    kids.push(bar);
    if (b.err) kids.push(svg('line', { x1: b.x + b.w / 2, x2: b.x + b.w / 2, y1: b.err.y0, y2: b.err.y1, class: 'err' }));
  }
  const chart = $('turn-svg');
  chart.setAttribute('viewBox', `0 0 ${c.width} ${c.height}`);
  chart.replaceChildren(...kids);
  const far = turns.filter((t) => t.far);
  const list = $('turn-far');
  list.replaceChildren(
    ...far.map((t) =>
      Object.assign(document.createElement('li'), {
        textContent: tr(t.offsetDeg > 0 ? 'camera.far_past' : 'camera.far_short', { n: t.index + 1, name: t.name, deg: num(Math.abs(t.offsetDeg), 1) }),
      }),
    ),
  );
  list.hidden = far.length === 0;
}
