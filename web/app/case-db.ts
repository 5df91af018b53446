// The saved cases in this browser's IndexedDB (this device only): database
// "tomolimb-cases", two object stores keyed by the case's id, "summaries"
// (what the list shows, small) and "cases" (the whole record: report,
// settings, model arrays, photos as Blobs). A save or a delete writes both in
// one transaction, so a full disk (QuotaExceededError, which aborts the
// transaction) leaves the store exactly as it was.
import type { CaseRecord, CaseStorage, CaseSummary } from './cases.js';

const DB_NAME = 'tomolimb-cases';
const DB_VERSION = 1;
const SUMMARIES = 'summaries';
const CASES = 'cases';

const done = <T>(r: IDBRequest<T>) =>
  new Promise<T>((resolve, reject) => {
    r.onsuccess = () => resolve(r.result);
    r.onerror = () => reject(r.error);
  });

/** A transaction's end: its error (a full disk's QuotaExceededError among them) when it aborts. */
const finished = (tx: IDBTransaction) =>
  new Promise<void>((resolve, reject) => {
    tx.oncomplete = () => resolve();
    // A request's error is left to abort the transaction (no preventDefault:
    // that would let the other store's write commit alone).
    tx.onabort = () => reject(tx.error ?? new DOMException('The transaction was aborted', 'AbortError'));
  });

export class IdbCaseStorage implements CaseStorage {
  private db: Promise<IDBDatabase> | null = null;
  /**
   * Unit tests' hook (fake-indexeddb has no quota; the browser test fills
   * Chromium's real one): the next put writes both stores, then its
   * transaction aborts with this error as a full disk aborts it, to show
   * that nothing is kept.
   */
  failNextPut: DOMException | null = null;

  constructor(private idb: IDBFactory = globalThis.indexedDB) {}

  private open(): Promise<IDBDatabase> {
    this.db ??= new Promise<IDBDatabase>((resolve, reject) => {
      if (!this.idb) return reject(new DOMException('IndexedDB is not available', 'NotSupportedError'));
      const r = this.idb.open(DB_NAME, DB_VERSION);
      r.onupgradeneeded = () => {
        const db = r.result;
        if (!db.objectStoreNames.contains(SUMMARIES)) db.createObjectStore(SUMMARIES, { keyPath: 'id' });
        if (!db.objectStoreNames.contains(CASES)) db.createObjectStore(CASES, { keyPath: 'id' });
      };
      r.onsuccess = () => {
        // Another tab upgrading the database later: let it, and open again next time.
        r.result.onversionchange = () => {
          r.result.close();
          this.db = null;
        };
        resolve(r.result);
      };
      r.onerror = () => reject(r.error);
      r.onblocked = () => reject(new DOMException('The saved cases are open in an older tab', 'InvalidStateError'));
    });
    this.db.catch(() => (this.db = null));
    return this.db;
  }

  async list(): Promise<CaseSummary[]> {
    const db = await this.open();
    return done(db.transaction(SUMMARIES, 'readonly').objectStore(SUMMARIES).getAll() as IDBRequest<CaseSummary[]>);
  }

  async get(id: string): Promise<CaseRecord | undefined> {
    const db = await this.open();
    return done(db.transaction(CASES, 'readonly').objectStore(CASES).get(id) as IDBRequest<CaseRecord | undefined>);
  }

  async put(rec: CaseRecord, summary: CaseSummary): Promise<void> {
    const db = await this.open();
    const tx = db.transaction([SUMMARIES, CASES], 'readwrite');
    const end = finished(tx);
    try {
      tx.objectStore(CASES).put(rec);
      tx.objectStore(SUMMARIES).put(summary);
    } catch (e) {
      // A value the browser cannot store throws here: nothing is written.
      tx.abort();
      await end.catch(() => {});
      throw e;
    }
    const fail = this.failNextPut;
    if (fail) {
      this.failNextPut = null;
      tx.abort();
      await end.catch(() => {});
      throw fail;
    }
    await end;
  }

  async delete(id: string): Promise<void> {
    const db = await this.open();
    const tx = db.transaction([SUMMARIES, CASES], 'readwrite');
    const end = finished(tx);
    tx.objectStore(CASES).delete(id);
    tx.objectStore(SUMMARIES).delete(id);
    await end;
  }
}
