// A worker thread that decodes and segments photos with its own instance of
// the core, so the command line uses every core of the machine.
import { parentPort } from 'node:worker_threads';
import { readFile } from 'node:fs/promises';
import { localProcessor } from '../web/core/pipeline.js';
import type { DecodePlan } from '../web/core/types.js';
import { TomolimbError } from '../web/core/errors.js';

interface Request {
  id: number;
  path: string;
  name: string;
  plan: DecodePlan;
  threshold: string;
}

const processor = localProcessor();

parentPort?.on('message', async (req: Request) => {
  try {
    const bytes = new Uint8Array(await readFile(req.path));
    const p = await (await processor).prepare({ name: req.name, load: async () => bytes }, req.plan, req.threshold, false);
    parentPort?.postMessage({ id: req.id, ok: true, prepared: p }, [p.mask.buffer as ArrayBuffer, p.sdf.buffer as ArrayBuffer]);
  } catch (e) {
    const kind = e instanceof TomolimbError ? e.kind : 'internal';
    const message = e instanceof Error ? e.message : String(e);
    parentPort?.postMessage({ id: req.id, ok: false, kind, message });
  }
});
