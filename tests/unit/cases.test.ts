// Saved cases: kept in a real IndexedDB implementation (fake-indexeddb, in
// memory) through the app's own storage, so the transactions are the ones
// the browser runs: saved, listed newest first, reopened as they were,
// deleted and put back, a full disk leaving the store as it was, a name in
// use refused. The one-file format: written and read back equal; every kind
// of damage refused with one sentence naming the file; nothing saved changes.
import { IDBFactory } from 'fake-indexeddb';
import { describe, expect, it } from 'vitest';
import { CaseError, CaseStore, caseBytes, caseFileName, caseModelStl, checkCaseName, isQuotaError, makeCase, shownModel, sizeText, storageText, type CaseInput, type ShownModel } from '../../web/app/cases.js';
import { IdbCaseStorage } from '../../web/app/case-db.js';
import { CASE_FORMAT, caseFile, crc32, readCaseFile } from '../../web/app/case-file.js';
import type { Report } from '../../web/core/types.js';

/** A small closed model: a tetrahedron, its STL and a report with two levels. */
function model(volume = 123.4): ShownModel {
  const positions = new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10]);
  const normals = new Float32Array([-1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1].map((v) => v / Math.SQRT2));
  const indices = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
  const tris = indices.length / 3;
  const stl = new Uint8Array(84 + 50 * tris);
  const dv = new DataView(stl.buffer);
  dv.setUint32(80, tris, true);
  for (let t = 0; t < tris; t++) for (let v = 0; v < 3; v++) for (let k = 0; k < 3; k++) dv.setFloat32(84 + 50 * t + 12 + 12 * v + 4 * k, positions[indices[3 * t + v] * 3 + k], true);
  const report = {
    tomolimb: '0.0.0', height_mm: 10, volume_ml: volume, warnings: ['a warning'], messages: [{ key: 'x', values: {} }],
    levels: [{ height_mm: 2, circumference_mm: 30.5, area_mm2: 40 }, { height_mm: 5, circumference_mm: 20.25, area_mm2: 18 }],
  } as unknown as Report;
  return { report, stl, positions, indices, normals, outlines: [[[0, 0], [1, 0], [0, 1]], []] };
}

const input = (name: string, extra: Partial<CaseInput> = {}): CaseInput => ({ name, settings: { distance_mm: 750, camera_height_mm: 120 }, model: model(), version: '1.2.3', ...extra });
const photo = (name: string, text: string) => ({ name, type: 'image/jpeg', data: new Blob([text], { type: 'image/jpeg' }) });
/** A fresh database each test (a new factory: nothing shared between tests). */
const fresh = () => {
  const storage = new IdbCaseStorage(new IDBFactory());
  return { storage, store: new CaseStore(storage) };
};

describe('CaseStore on IndexedDB', () => {
  it('saves a case and reopens it as it was: report, settings, every model array, the photos', async () => {
    const { store } = fresh();
    const at = new Date('2026-12-22T09:30:00Z');
    const saved = await store.save(input('  Smith   J ', { photos: [photo('view_000.jpg', 'jpeg one'), photo('view_001.jpg', 'jpeg two')], at }));
    expect(saved.name).toBe('Smith J');
    const back = await store.open(saved.id);
    const m = model();
    expect(back.report).toEqual(m.report);
    expect(back.settings).toEqual({ distance_mm: 750, camera_height_mm: 120 });
    expect(back.saved_at).toBe(at.toISOString());
    expect(back.app_version).toBe('1.2.3');
    const shown = shownModel(back);
    expect(shown.positions).toBeInstanceOf(Float32Array);
    expect(shown.indices).toBeInstanceOf(Uint32Array);
    expect([...shown.positions]).toEqual([...m.positions]);
    expect([...shown.normals]).toEqual([...m.normals]);
    expect([...shown.indices]).toEqual([...m.indices]);
    expect([...shown.stl]).toEqual([...m.stl]);
    expect(shown.outlines).toEqual(m.outlines);
    expect(back.photos.map((p) => p.name)).toEqual(['view_000.jpg', 'view_001.jpg']);
    expect(await back.photos[1].data.text()).toBe('jpeg two');
  });

  it('lists summaries newest first, with the size and the numbers, and survives a new store on the same database', async () => {
    const idb = new IDBFactory();
    const store = new CaseStore(new IdbCaseStorage(idb));
    await store.save(input('Older', { at: new Date('2026-01-01T00:00:00Z') }));
    const b = await store.save(input('Newer', { at: new Date('2026-06-01T00:00:00Z'), photos: [photo('p.jpg', 'x'.repeat(1000))] }));
    const list = await new CaseStore(new IdbCaseStorage(idb)).list();
    expect(list.map((c) => c.name)).toEqual(['Newer', 'Older']);
    expect(list[0]).toMatchObject({ id: b.id, photos: 1, height_mm: 10, volume_ml: 123.4 });
    expect(list[0].bytes).toBe(caseBytes(b));
    // The photo's bytes count: the one with the photo is 1000 bytes bigger.
    expect(list[0].bytes - list[1].bytes).toBe(1000);
  });

  it('refuses a name already used (case and spaces aside) and an empty or long one, saving nothing', async () => {
    const { store } = fresh();
    await store.save(input('Smith J'));
    await expect(store.save(input('smith  j'))).rejects.toThrow(/already a case called "Smith J"/);
    await expect(store.save(input('   '))).rejects.toThrow(/Type a case name/);
    await expect(store.save(input('x'.repeat(81)))).rejects.toThrow(/under 80 letters/);
    expect((await store.list()).map((c) => c.name)).toEqual(['Smith J']);
    expect(checkCaseName(' a  b ')).toBe('a b');
  });

  it('a full disk (QuotaExceededError aborting the transaction) says so and leaves the store as it was', async () => {
    const { storage, store } = fresh();
    const first = await store.save(input('First'));
    storage.failNextPut = new DOMException('full', 'QuotaExceededError');
    const err = await store.save(input('Second', { photos: [photo('p.jpg', 'abc')] })).catch((e) => e);
    expect(err).toBeInstanceOf(CaseError);
    expect(err.message).toMatch(/storage for tomolimb is full, so the case "Second" was not saved; the cases saved before are as they were\. Save it without its photos/);
    const list = await store.list();
    expect(list.map((c) => c.name)).toEqual(['First']);
    expect((await store.open(first.id)).report).toEqual(model().report);
    // Neither store of the transaction kept a half: the record is not there either.
    expect(await storage.get((await storage.list())[0].id)).toBeDefined();
    const ids = (await storage.list()).map((c) => c.id);
    expect(ids).toEqual([first.id]);
    // Another error than a full disk: a plain sentence too, nothing kept.
    storage.failNextPut = new DOMException('denied', 'UnknownError');
    await expect(store.save(input('Third'))).rejects.toThrow(/would not keep the case "Third"/);
    expect((await store.list()).length).toBe(1);
    // And the next save works again.
    await store.save(input('Fourth'));
    expect((await store.list()).map((c) => c.name).sort()).toEqual(['First', 'Fourth']);
  });

  it('deletes a case and Undo puts it back with the same id and contents', async () => {
    const { store } = fresh();
    const a = await store.save(input('A', { photos: [photo('p.jpg', 'abc')] }));
    await store.save(input('B'));
    const gone = await store.remove(a.id);
    expect((await store.list()).map((c) => c.name)).toEqual(['B']);
    await expect(store.open(a.id)).rejects.toThrow(/no longer saved/);
    await store.restore(gone);
    const back = await store.open(a.id);
    expect(back.name).toBe('A');
    expect(await back.photos[0].data.text()).toBe('abc');
  });

  it('gives a saved case model as STL bytes and its name (for the comparison with an earlier model)', async () => {
    const { store } = fresh();
    const a = await store.save(input('Smith J, socket 1'));
    const got = await caseModelStl(store, a.id);
    expect(got.name).toBe('Smith J, socket 1');
    expect([...got.stl]).toEqual([...model().stl]);
    await expect(caseModelStl(store, 'nope')).rejects.toBeInstanceOf(CaseError);
  });

  it('imports a case: the same case again changes nothing; another under a name in use gets "(2)"', async () => {
    const { store } = fresh();
    const a = await store.save(input('Smith J'));
    const again = await store.importCase({ ...a, name: 'Renamed elsewhere' });
    expect(again.already).toBe(true);
    expect(again.rec.name).toBe('Smith J');
    const other = makeCase(input('smith j'), 'smith j');
    const r = await store.importCase(other);
    expect(r).toMatchObject({ already: false });
    expect(r.rec.name).toBe('smith j (2)');
    expect((await store.list()).map((c) => c.name).sort()).toEqual(['Smith J', 'smith j (2)']);
  });
});

describe('the .tomolimb-case file', () => {
  const rec = () => makeCase(input('Smith J', { photos: [photo('view_000.jpg', 'first photo'), photo('view_001.jpg', 'second')] }), 'Smith J', 'case-1');
  const bytes = async (r = rec()) => new Uint8Array(await (await caseFile(r)).arrayBuffer());

  it('CRC-32 is the IEEE one (as zip): "123456789" gives cbf43926, and it runs over chunks', () => {
    const d = new TextEncoder().encode('123456789');
    expect(crc32(d).toString(16)).toBe('cbf43926');
    expect(crc32(d.subarray(4), crc32(d.subarray(0, 4)))).toBe(crc32(d));
  });

  it('reads back what it wrote: id, name, date, settings, report, model arrays, photos', async () => {
    const r = rec();
    const back = readCaseFile(await bytes(r), 'smith.tomolimb-case');
    expect(back.id).toBe('case-1');
    expect(back.name).toBe('Smith J');
    expect(back.saved_at).toBe(r.saved_at);
    expect(back.settings).toEqual(r.settings);
    expect(back.report).toEqual(r.report);
    expect([...back.model.positions]).toEqual([...r.model.positions]);
    expect([...back.model.normals]).toEqual([...r.model.normals]);
    expect([...back.model.indices]).toEqual([...r.model.indices]);
    expect([...back.model.stl]).toEqual([...r.model.stl]);
    expect(back.model.outlines).toEqual(r.model.outlines);
    expect(back.photos.map((p) => [p.name, p.type])).toEqual([['view_000.jpg', 'image/jpeg'], ['view_001.jpg', 'image/jpeg']]);
    expect(await back.photos[0].data.text()).toBe('first photo');
    // Starts as documented: the magic line, then the header's length.
    const b = await bytes(r);
    expect(new TextDecoder().decode(b.subarray(0, 14))).toBe('tomolimb-case\n');
    const header = JSON.parse(new TextDecoder().decode(b.subarray(18, 18 + new DataView(b.buffer).getUint32(14, true))));
    expect(header.tomolimb_case).toBe(CASE_FORMAT);
    expect(header.parts.map((p: { kind: string }) => p.kind)).toEqual(['stl', 'positions', 'normals', 'indices', 'photo', 'photo']);
  });

  /** The sentence a damaged file gets, and that it names the file. */
  const refusal = (b: Uint8Array, file = 'smith.tomolimb-case') => {
    try {
      readCaseFile(b, file);
    } catch (e) {
      expect(e).toBeInstanceOf(CaseError);
      const msg = (e as Error).message;
      expect(msg.startsWith(file)).toBe(true);
      // One sentence: a single full stop, at the end.
      expect(msg.trim().split(/\.\s/).length).toBe(1);
      return msg;
    }
    throw new Error('the damaged file was read');
  };

  it('refuses every kind of damage in one sentence naming the file and the part', async () => {
    const good = await bytes();
    const headerLen = new DataView(good.buffer).getUint32(14, true);
    const partsAt = 18 + headerLen;
    expect(refusal(new TextEncoder().encode('{"tomolimb_rig": 1}'), 'room-2.json')).toMatch(/room-2\.json is not a tomolimb case/);
    expect(refusal(new Uint8Array(0))).toMatch(/is not a tomolimb case/);
    expect(refusal(good.slice(0, good.length - 3))).toMatch(/cut short/);
    expect(refusal(good.slice(0, 30))).toMatch(/cut short/);
    const extra = new Uint8Array(good.length + 2);
    extra.set(good);
    expect(refusal(extra)).toMatch(/bytes after its last part/);
    const flip = (at: number) => {
      const b = good.slice();
      b[at] ^= 0x40;
      return b;
    };
    // A byte of the STL, of the positions, of the second photo.
    expect(refusal(flip(partsAt + 90))).toMatch(/its STL does not match/);
    expect(refusal(flip(partsAt + 84 + 50 * 4 + 5))).toMatch(/its 3D model does not match/);
    expect(refusal(flip(good.length - 2))).toMatch(/the photo view_001\.jpg does not match/);
    // The header: not JSON, or JSON of something else.
    expect(refusal(flip(20))).toMatch(/description of the case cannot be read|report is not one/);
    const withHeader = (h: unknown, tail = good.subarray(partsAt)) => {
      const json = new TextEncoder().encode(JSON.stringify(h));
      const b = new Uint8Array(18 + json.length + tail.length);
      b.set(good.subarray(0, 14));
      new DataView(b.buffer).setUint32(14, json.length, true);
      b.set(json, 18);
      b.set(tail, 18 + json.length);
      return b;
    };
    const header = JSON.parse(new TextDecoder().decode(good.subarray(18, partsAt)));
    expect(refusal(withHeader({ ...header, tomolimb_case: 2 }))).toMatch(/newer tomolimb \(case format 2\)/);
    expect(refusal(withHeader({ ...header, report: { height_mm: 'tall' } }))).toMatch(/its report is not one tomolimb wrote/);
    expect(refusal(withHeader({ ...header, report: { ...header.report, levels: [{ height_mm: 2, circumference_mm: '30.5' }] } }))).toMatch(/its report is not one tomolimb wrote/);
    expect(refusal(withHeader({ ...header, name: '' }))).toMatch(/description of the case cannot be read/);
    expect(refusal(withHeader({ ...header, parts: header.parts.map((p: { bytes: number }, i: number) => (i === 0 ? { ...p, bytes: p.bytes - 0.5 } : p)) }))).toMatch(/description of the case cannot be read/);
    expect(refusal(withHeader([1, 2])) ).toMatch(/description of the case cannot be read/);
    // Parts missing (the photos dropped from the header and the file: fine; the model dropped: damaged).
    const noPhotos = withHeader({ ...header, parts: header.parts.slice(0, 4) }, good.subarray(partsAt, partsAt + header.parts.slice(0, 4).reduce((n: number, p: { bytes: number }) => n + p.bytes, 0)));
    expect(readCaseFile(noPhotos, 'x.tomolimb-case').photos).toEqual([]);
    expect(refusal(withHeader({ ...header, parts: header.parts.slice(1) }, good.subarray(partsAt + header.parts[0].bytes)))).toMatch(/its 3D model does not match/);
    // An index past the vertices, with a correct check sum: still refused.
    const bad = rec();
    bad.model.indices = new Uint32Array([0, 1, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2]);
    expect(refusal(await bytes(bad))).toMatch(/its 3D model/);
  });

  it('a damaged import saves nothing and changes nothing already saved', async () => {
    const { store } = fresh();
    const a = await store.save(input('Kept'));
    const good = await bytes();
    const damaged = good.slice(0, good.length - 1);
    expect(() => readCaseFile(damaged, 'x.tomolimb-case')).toThrow(CaseError);
    const list = await store.list();
    expect(list.map((c) => c.id)).toEqual([a.id]);
    expect((await store.open(a.id)).report).toEqual(model().report);
    // The good file imports.
    const r = await store.importCase(readCaseFile(good, 'x.tomolimb-case'));
    expect(r.already).toBe(false);
    expect((await store.list()).length).toBe(2);
  });

  it('names the file it exports from the case and its date', () => {
    expect(caseFileName({ name: 'Smith, J. (left)', saved_at: '2026-12-22T09:30:00.000Z' })).toBe('smith-j-left-2026-12-22.tomolimb-case');
    expect(caseFileName({ name: '***', saved_at: '2026-12-22T09:30:00.000Z' })).toBe('case-2026-12-22.tomolimb-case');
  });
});

describe('storage words', () => {
  it('sizes in kB, MB, GB; the storage line with the cases, the room left and whether the browser may clear them', () => {
    expect(sizeText(1500)).toBe('2 kB');
    expect(sizeText(12_345_678)).toBe('12.3 MB');
    expect(sizeText(2.5e9)).toBe('2.5 GB');
    const c = [{ id: '1', name: 'a', saved_at: '', bytes: 2e6, photos: 0, height_mm: 1, volume_ml: 1 }];
    expect(storageText([], null)).toBe('No case is saved on this device yet.');
    expect(storageText(c, { usage: 5e6, quota: 1e9 }, true)).toBe('1 case saved on this device, using 2 MB. This browser can keep about 995 MB more.');
    expect(storageText([...c, ...c], { usage: 5e6, quota: 1e9 }, false)).toMatch(/^2 cases saved .* export the cases you must keep\.$/);
    expect(isQuotaError(new DOMException('x', 'QuotaExceededError'))).toBe(true);
    expect(isQuotaError(new Error('x'))).toBe(false);
  });
});
