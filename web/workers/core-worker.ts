// A core worker: its own instance of the WebAssembly core, compiled once by
// the page and handed over in the first message. It decodes and segments
// photos, re-segments a grey image for the threshold preview, and runs the
// final reconstruction, keeping the last one for its slices.
import { setWasmSource, loadWasm, type Bindings } from '../core/wasm.js';
import { fromCore, TomolimbError } from '../core/errors.js';
import type { Envelope, FinishReply, Reply } from './protocol.js';
import type { Reconstruction } from '../../wasm-core/pkg/tomolimb_bindings.js';

type Rec = Reconstruction;

let ready: Promise<Bindings> | null = null;
let last: Rec | null = null;

const scope = self as unknown as {
  postMessage(msg: unknown, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent<Envelope>) => void) | null;
};

function vertexNormals(pos: Float32Array, idx: Uint32Array): Float32Array {
  const n = new Float32Array(pos.length);
  for (let t = 0; t < idx.length; t += 3) {
    const a = idx[t] * 3, b = idx[t + 1] * 3, c = idx[t + 2] * 3;
    const ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
    const vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const k of [a, b, c]) {
      n[k] += nx;
      n[k + 1] += ny;
      n[k + 2] += nz;
    }
  }
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.hypot(n[i], n[i + 1], n[i + 2]) || 1;
    n[i] /= l;
    n[i + 1] /= l;
    n[i + 2] /= l;
  }
  return n;
}

async function handle(req: Envelope): Promise<[Record<string, unknown>, Transferable[]]> {
  if (req.type === 'init') {
    setWasmSource(req.module);
    ready = loadWasm();
    await ready;
    return [{}, []];
  }
  if (req.type === 'crash') {
    // An uncaught error, as a real crash gives the page.
    setTimeout(() => {
      throw new Error('test crash');
    });
    return new Promise(() => {});
  }
  if (!ready) throw new TomolimbError('internal', 'the worker was not started properly');
  const core = await ready;
  switch (req.type) {
    case 'prepare': {
      const bytes = new Uint8Array(await req.photo.arrayBuffer());
      const t0 = performance.now();
      const p = core.preparePhoto(bytes, req.name, JSON.stringify(req.plan), req.threshold, req.keepGrey);
      try {
        const meta = JSON.parse(p.metaJson());
        const mask = p.mask();
        const sdf = p.sdf();
        const grey = req.keepGrey ? (p.grey() ?? undefined) : undefined;
        const prepared = { info: meta.info, silhouette: meta.silhouette, mask, sdf, grey, ms: { decode_segment: performance.now() - t0 } };
        const transfer: Transferable[] = [mask.buffer, sdf.buffer];
        if (grey) transfer.push(grey.buffer);
        return [{ prepared }, transfer];
      } finally {
        p.free();
      }
    }
    case 'segment': {
      const s = core.segmentGrey(req.grey, req.width, req.height, req.name, req.threshold);
      try {
        const mask = s.mask();
        return [{ silhouette: JSON.parse(s.metaJson()), mask }, [mask.buffer]];
      } finally {
        s.free();
      }
    }
    case 'finish': {
      last?.free();
      last = null;
      const job = new core.Job();
      try {
        for (const s of req.silhouettes) job.addSilhouette(JSON.stringify(s.silhouette), s.mask, s.sdf);
        const rec = job.reconstruct(JSON.stringify(req.info), JSON.stringify(req.plan), JSON.stringify(req.settings));
        last = rec;
        const positions = rec.positions();
        const indices = rec.indices();
        const normals = vertexNormals(positions, indices);
        const stl = rec.stl();
        const out: FinishReply = {
          report: JSON.parse(rec.reportJson()),
          stl,
          positions,
          indices,
          normals,
          outlines: JSON.parse(rec.outlinesJson()),
          sliceGrid: JSON.parse(rec.sliceGridJson()),
        };
        return [out as unknown as Record<string, unknown>, [stl.buffer, positions.buffer, indices.buffer, normals.buffer]];
      } finally {
        job.free();
      }
    }
    case 'slice': {
      if (!last) throw new TomolimbError('internal', 'no model has been built yet');
      const slice = last.slice(req.iy);
      return [{ slice }, [slice.buffer]];
    }
  }
  throw new TomolimbError('internal', 'unknown request');
}

scope.onmessage = (e) => {
  const req = e.data;
  handle(req).then(
    ([result, transfer]) => scope.postMessage({ id: req.id, ok: true, ...result }, transfer),
    (err) => {
      const te = fromCore(err);
      const fatal = te.kind === 'internal' && /crashed/.test(te.message);
      const reply: Reply = { id: req.id, ok: false, kind: te.kind, message: te.message, fatal };
      scope.postMessage(reply);
    },
  );
};
