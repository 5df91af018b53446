// tomolimb's command line:
//   tomolimb reconstruct <photo files or one folder> --out <dir> [flags]
// Writes <dir>/model.stl, report.json and report.csv, with --aop model.aop
// (AAOP1, for CAD/CAM), and with --save-rig the set-up (each written to a temporary name, then renamed, so nothing is
// ever half-written), prints one summary line on stdout; progress and
// warnings go to stderr.
// Exit codes: 0 done, 2 usage error, 3 unusable input, 1 internal error.
import { readdir, readFile, stat, mkdir, writeFile, rename, rm } from 'node:fs/promises';
import { basename, dirname, join, resolve } from 'node:path';
import { availableParallelism } from 'node:os';
import { checkPhotoSet, reconstruct } from '../web/core/pipeline.js';
import { summaryLine } from '../web/core/report.js';
import { naturalSort, looksLikePhoto } from '../web/core/order.js';
import { TomolimbError } from '../web/core/errors.js';
import { WorkerPool } from '../web/core/pool.js';
import { localCore } from '../web/core/core.js';
import { localRunner } from '../web/core/operations.js';
import { rigText, savedRig } from '../web/core/rig.js';
import type { PhotoInput, SettingKey } from '../web/core/types.js';
import { nodeWorker } from './node-worker.js';
import { CHECK_USAGE, COMPARE_USAGE, flagFor, parseArgs, parseCompare, UsageError, USAGE, type Parsed } from './args.js';
import { loadWasm } from '../web/core/wasm.js';
import { fromCore } from '../web/core/errors.js';
import { readSettingFiles } from './setting-files.js';
import '../web/i18n/catalogue.js';
import { t, type Values } from '../web/i18n/index.js';

/** The photos named on the command line: files, or every photo in one folder. */
async function listPhotos(inputs: string[]): Promise<PhotoInput[]> {
  const paths: string[] = [];
  for (const input of inputs) {
    let st;
    try {
      st = await stat(input);
    } catch {
      throw new TomolimbError('input', `${input}: no such file or folder`);
    }
    if (st.isDirectory()) {
      const names = (await readdir(input, { withFileTypes: true })).filter((d) => d.isFile() && looksLikePhoto(d.name)).map((d) => d.name);
      if (names.length === 0) throw new TomolimbError('input', `${input}: the folder holds no photos (JPEG or PNG)`);
      paths.push(...naturalSort(names, (n) => n).map((n) => join(input, n)));
    } else {
      paths.push(input);
    }
  }
  // The workers read each photo from its path themselves.
  return paths.map((p) => ({ name: basename(p), source: { path: resolve(p) }, load: async () => new Uint8Array(await readFile(p)) }));
}

/** Write every file under a temporary name, then rename them all: none is ever half-written. */
async function writeAtomically(files: [path: string, data: Uint8Array | string][]) {
  const tmp: [string, string][] = [];
  let current = '';
  try {
    for (const [path, data] of files) {
      current = path;
      await mkdir(dirname(path), { recursive: true });
      const t = join(dirname(path), `.${basename(path)}.${process.pid}.tmp`);
      await writeFile(t, data);
      tmp.push([t, path]);
    }
    for (const [t, final] of tmp) {
      current = final;
      await rename(t, final);
    }
  } catch (e) {
    await Promise.all(tmp.map(([t]) => rm(t, { force: true })));
    throw new TomolimbError('input', `${dirname(current)}: cannot write ${basename(current)} (${(e as Error).message})`);
  }
}

/** A model to compare: a file, or a reconstruct output folder's model.stl. */
async function readModel(path: string): Promise<{ name: string; bytes: Uint8Array }> {
  let st;
  try {
    st = await stat(path);
  } catch {
    throw new TomolimbError('input', `${path}: no such file or folder`);
  }
  const file = st.isDirectory() ? join(path, 'model.stl') : path;
  try {
    return { name: basename(file), bytes: new Uint8Array(await readFile(file)) };
  } catch (e) {
    throw new TomolimbError('input', `${file}: cannot be read (${(e as Error).message})`);
  }
}

/** `tomolimb compare <a> <b> --out <dir>`: compare.json, and one summary line. */
async function compare(argv: string[]): Promise<number> {
  let p;
  try {
    p = parseCompare(argv);
  } catch (e) {
    if (e instanceof UsageError) {
      if (e.message === 'help') {
        process.stdout.write(COMPARE_USAGE + '\n');
        return 0;
      }
      process.stderr.write(`tomolimb: ${e.message} (tomolimb compare --help)\n`);
      return 2;
    }
    throw e;
  }
  try {
    const [a, b] = [await readModel(p.a), await readModel(p.b)];
    const core = await loadWasm();
    let json: string;
    try {
      json = core.compareModels(a.bytes, a.name, b.bytes, b.name, p.levels ? Float64Array.from(p.levels) : undefined);
    } catch (e) {
      throw fromCore(e);
    }
    await writeAtomically([[join(p.out, 'compare.json'), json + '\n']]);
    const c = JSON.parse(json);
    const sign = (v: number, d: number) => `${v >= 0 ? '+' : ''}${v.toFixed(d)}`;
    process.stdout.write(
      `tomolimb: ${b.name} against ${a.name}: volume ${sign(c.volume_change_ml, 1)} ml (${sign(c.volume_change_pct, 2)}%), radial difference ${sign(c.mean_mm, 2)} mm (${sign(c.min_mm, 2)} to ${sign(c.max_mm, 2)}) -> ${join(p.out, 'compare.json')}\n`,
    );
    return 0;
  } catch (e) {
    if (e instanceof TomolimbError) {
      process.stderr.write(`tomolimb: ${e.describe(flagFor)}\n`);
      return e.kind === 'usage' ? 2 : e.kind === 'internal' ? 1 : 3;
    }
    process.stderr.write(`tomolimb: internal error: ${(e as Error).message ?? e}\n`);
    return 1;
  }
}

export async function main(argv: string[]): Promise<number> {
  if (argv[0] === 'compare') return compare(argv);
  let parsed: Parsed;
  try {
    parsed = parseArgs(argv);
  } catch (e) {
    if (e instanceof UsageError) {
      if (e.message === 'help') {
        process.stdout.write(USAGE + '\n\n' + CHECK_USAGE + '\n\n' + COMPARE_USAGE + '\n');
        return 0;
      }
      process.stderr.write(`tomolimb: ${e.message} (tomolimb reconstruct --help lists the options)\n`);
      return 2;
    }
    throw e;
  }
  const { inputs, out, quiet, progressLines: showProgress } = parsed;
  // A setting read from a file is named with its file (`--rig room2.json: ...`).
  const words = (key: string) => (parsed.files[key as SettingKey] ? `${flagFor(key)} ${parsed.files[key as SettingKey]}` : flagFor(key));
  const progress = (msg: string) => {
    if (!quiet) process.stderr.write(msg);
  };
  let pool: WorkerPool | undefined;
  try {
    const core = await localCore();
    const settings = { ...parsed.settings, ...(await readSettingFiles(parsed.files, (s) => core.check({ settings: s }))) };
    const photos = await listPhotos(inputs);
    const workerUrl = new URL('./core-worker.js', import.meta.url);
    // The init message makes each worker load its core now, while the headers are read.
    pool = new WorkerPool(Math.max(1, Math.min(availableParallelism(), 4)), () => nodeWorker(workerUrl), { init: async () => ({ op: 'init' }) });
    pool.warm();
    if (parsed.command === 'check') {
      const flags = await checkPhotoSet(photos, settings, { photos: pool });
      if (parsed.json) process.stdout.write(JSON.stringify(flags, null, 2) + '\n');
      else {
        for (const f of flags) process.stdout.write(`${f.photo}: ${t(f.key, f.values as Values, 'en')}\n`);
        process.stdout.write(`tomolimb: photo check of ${photos.length} photos: ${flags.length ? `${flags.length} to look at` : 'nothing to retake'}\n`);
      }
      return 0;
    }
    // On a terminal, one line updated in place; with --progress (for logs), a
    // line per stage. Otherwise stderr stays for warnings and errors.
    const tty = process.stderr.isTTY;
    let lastStage = '';
    const t0 = performance.now();
    const result = await reconstruct(photos, settings, {
      photos: pool,
      // The model stays in this thread's core for the AOP export.
      keepModel: parsed.aop,
      onProgress: ({ stage, done, total }) => {
        const label = { read: 'reading headers', prepare: 'decoding and segmenting', reconstruct: 'reconstructing' }[stage];
        if (tty) {
          if (stage !== lastStage && lastStage) progress('\n');
          progress(`\rtomolimb: ${label} ${done}/${total}`);
        } else if (showProgress && done === total) {
          progress(`tomolimb: ${label} ${done}/${total} (${((performance.now() - t0) / 1000).toFixed(1)} s)\n`);
        }
        lastStage = stage;
      },
    });
    if (tty) progress('\n');
    result.report.timings_ms.total = performance.now() - t0;
    // A model the AOP cannot describe (a spoke that misses it) still gets
    // its STL and report; the error follows them.
    let aop: string | undefined;
    let aopError: unknown;
    if (parsed.aop) {
      try {
        aop = await localRunner(core).call('aop', { settings });
      } catch (e) {
        aopError = e;
      }
    }
    await writeAtomically([
      [join(out, 'model.stl'), result.stl],
      [join(out, 'report.json'), JSON.stringify(result.report, null, 2) + '\n'],
      [join(out, 'report.csv'), result.csv],
      ...(aop !== undefined ? ([[join(out, 'model.aop'), aop]] as [string, string][]) : []),
      ...(parsed.saveRig ? ([[parsed.saveRig, rigText(savedRig(result.report.rig))]] as [string, string][]) : []),
    ]);
    for (const w of result.report.warnings) process.stderr.write(`tomolimb: warning: ${w}\n`);
    // The photo check's flags, in the app's English words (report.json keeps their keys).
    for (const f of result.report.photo_check) process.stderr.write(`tomolimb: photo check: ${f.photo}: ${t(f.key, f.values as Values, 'en')}\n`);
    if (parsed.saveRig) progress(`tomolimb: the set-up is saved in ${parsed.saveRig} (use it with --rig)\n`);
    process.stdout.write(summaryLine(result.report, join(out, 'model.stl')) + '\n');
    if (aopError) throw aopError;
    if (parsed.stats) {
      const u = process.resourceUsage();
      process.stderr.write(`tomolimb-stats: ${JSON.stringify({ max_rss_mb: u.maxRSS / 1024, user_s: u.userCPUTime / 1e6, system_s: u.systemCPUTime / 1e6 })}\n`);
    }
    return 0;
  } catch (e) {
    if (process.stderr.isTTY) progress('\n');
    if (e instanceof TomolimbError) {
      // The core names a setting by its key; here it is the flag.
      process.stderr.write(`tomolimb: ${e.describe(words)}\n`);
      return e.kind === 'usage' ? 2 : e.kind === 'internal' ? 1 : 3;
    }
    process.stderr.write(`tomolimb: internal error: ${(e as Error).message ?? e}\n`);
    return 1;
  } finally {
    pool?.close();
  }
}

main(process.argv.slice(2)).then((code) => process.exit(code));
