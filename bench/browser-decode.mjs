#!/usr/bin/env node
// The browser's own JPEG decoder in a worker, as a candidate for the
// core's decode (issue 11): per photo, the time to working-size grey
// (BT.601 of the decoded RGB, box-reduced by the plan's factor) and its
// difference from the core's grey (written by recon's decode_compare
// example with --write: the whole decode, box-reduced), two ways:
//   whole:  createImageBitmap (full size), drawn on an OffscreenCanvas,
//           getImageData, reduced in JavaScript;
//   resize: createImageBitmap with resizeWidth/resizeHeight at the working
//           size (resizeQuality "medium"), getImageData.
// Figures only.
//   node bench/browser-decode.mjs FACTOR REFDIR PHOTO...
import { chromium } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { basename, join } from 'node:path';

const [factorArg, refDir, ...photos] = process.argv.slice(2);
const factor = Number(factorArg);
if (!factor || !refDir || !photos.length) {
  console.error('usage: node bench/browser-decode.mjs FACTOR REFDIR PHOTO...');
  process.exit(2);
}

/** A binary PGM (P5) as { width, height, data }. */
function readPgm(path) {
  const b = readFileSync(path);
  const head = b.subarray(0, 64).toString('latin1').split(/\s+/);
  const [width, height, max] = [Number(head[1]), Number(head[2]), Number(head[3])];
  const offset = b.indexOf(`${max}\n`, 2, 'latin1') + `${max}\n`.length;
  return { width, height, data: new Uint8Array(b.subarray(offset, offset + width * height)) };
}

const worker = `
const luma = (d, n) => { const g = new Uint8Array(n); for (let i = 0; i < n; i++) g[i] = Math.floor((299 * d[4 * i] + 587 * d[4 * i + 1] + 114 * d[4 * i + 2] + 500) / 1000); return g; };
function boxReduce(src, w, h, f) {
  const ow = Math.ceil(w / f), oh = Math.ceil(h / f), out = new Uint8Array(ow * oh), sums = new Uint32Array(ow);
  for (let oy = 0; oy < oh; oy++) {
    sums.fill(0);
    const y0 = oy * f, y1 = Math.min(y0 + f, h);
    for (let y = y0; y < y1; y++) for (let x = 0; x < w; x++) sums[(x / f) | 0] += src[y * w + x];
    for (let ox = 0; ox < ow; ox++) { const n = (y1 - y0) * (Math.min((ox + 1) * f, w) - ox * f); out[oy * ow + ox] = Math.floor((sums[ox] + (n >> 1)) / n); }
  }
  return { width: ow, height: oh, data: out };
}
onmessage = async ({ data: { bytes, factor, how } }) => {
  const t0 = performance.now();
  const blob = new Blob([bytes], { type: 'image/jpeg' });
  let out;
  if (how === 'whole') {
    const bmp = await createImageBitmap(blob, { colorSpaceConversion: 'none' });
    const c = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d', { willReadFrequently: true });
    c.drawImage(bmp, 0, 0);
    const n = bmp.width * bmp.height, px = c.getImageData(0, 0, bmp.width, bmp.height).data;
    out = boxReduce(luma(px, n), bmp.width, bmp.height, factor);
    bmp.close();
  } else {
    const probe = await createImageBitmap(blob, { colorSpaceConversion: 'none' });
    const [w, h] = [Math.ceil(probe.width / factor), Math.ceil(probe.height / factor)];
    probe.close();
    const t1 = performance.now();
    const bmp = await createImageBitmap(blob, { colorSpaceConversion: 'none', resizeWidth: w, resizeHeight: h, resizeQuality: 'medium' });
    const c = new OffscreenCanvas(w, h).getContext('2d', { willReadFrequently: true });
    c.drawImage(bmp, 0, 0);
    out = { width: w, height: h, data: luma(c.getImageData(0, 0, w, h).data, w * h) };
    bmp.close();
    postMessage({ ...out, ms: performance.now() - t1 });
    return;
  }
  postMessage({ ...out, ms: performance.now() - t0 });
};`;

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--disable-gpu'] });
console.log(`browser decode: Chromium ${browser.version()}, factor ${factor}, ${photos.length} photos`);
for (const how of (process.env.HOW ?? 'whole,resize').split(',')) {
  // A page per way: the pixels handed back to Node are large, and one page's
  // garbage is not the next one's.
  const page = await browser.newPage();
  page.on('crash', () => console.error('browser decode: the page crashed'));
  page.on('console', (m) => console.error(`page: ${m.text()}`));
  await page.goto('about:blank');
  await page.evaluate((src) => {
    window.__w = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })));
    window.__run = (bytes, factor, how) => new Promise((res) => { window.__w.onmessage = (e) => res(e.data); window.__w.postMessage({ bytes: new Uint8Array(bytes), factor, how }); });
  }, worker);
  let ms = 0, max = 0, sum = 0, n = 0;
  for (const p of photos) {
    const bytes = [...readFileSync(p)];
    const r = await page.evaluate(([b, f, h]) => window.__run(b, f, h).then((o) => ({ ...o, data: Array.from(o.data) })), [bytes, factor, how]);
    const ref = readPgm(join(refDir, basename(p).replace(/\.[^.]+$/, '.pgm')));
    if (r.width !== ref.width || r.height !== ref.height) throw new Error(`${p}: ${r.width} x ${r.height} against ${ref.width} x ${ref.height}`);
    for (let i = 0; i < ref.data.length; i++) {
      const d = Math.abs(r.data[i] - ref.data[i]);
      max = Math.max(max, d);
      sum += d;
    }
    n += ref.data.length;
    ms += r.ms;
  }
  await page.close();
  console.log(`  ${how}: ${(ms / photos.length).toFixed(1)} ms a photo to working-size grey; |difference| from the core's grey: largest ${max}, mean ${(sum / n).toFixed(3)}`);
}
await browser.close();
