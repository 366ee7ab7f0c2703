// The default head and its distance field, kept in IndexedDB so a second visit skips building
// them (about a second). The record is keyed by the generator's and the field's versions: a new
// head or field algorithm misses the cache, is built, and replaces the old record.
import {
  DEFAULT_SURFACE_KEY,
  defaultSurface,
  defaultSurfaceSnapshot,
  restoreDefaultSurface,
} from '../core/surface/default.ts';

const DB = 'hairsketch-head';
const STORE = 'surfaces';

/** Where the default head came from on this visit, for tests and the benchmark. */
export type HeadSource = 'cache' | 'built';

function openDb(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error('IndexedDB could not be opened'));
  });
}

function done(tx: IDBTransaction): Promise<void> {
  return new Promise((resolve, reject) => {
    tx.oncomplete = () => resolve();
    tx.onerror = () => reject(tx.error ?? new Error('IndexedDB transaction failed'));
    tx.onabort = () => reject(tx.error ?? new Error('IndexedDB transaction aborted (the disk may be full)'));
  });
}

/**
 * Makes defaultSurface() ready: from the cache when it holds this head, else built (and then
 * cached in the background). A cache that cannot be read or holds something else is only a miss.
 */
export async function loadDefaultHead(): Promise<HeadSource> {
  let db: IDBDatabase | null = null;
  try {
    db = await openDb();
    const tx = db.transaction(STORE, 'readonly');
    const req = tx.objectStore(STORE).get(DEFAULT_SURFACE_KEY);
    await done(tx);
    if (req.result !== undefined) {
      restoreDefaultSurface(req.result);
      db.close();
      return 'cache';
    }
  } catch (e) {
    console.warn(`hairsketch: the cached head was not used (${(e as Error).message}); building it`);
  }
  defaultSurface();
  // once the page is up, so writing the cache does not hold back the first stroke
  const idle = db;
  if (idle) (globalThis.requestIdleCallback ?? ((f: () => void) => setTimeout(f, 1000)))(() => void store(idle));
  return 'built';
}

/** Writes this head under its key and drops records of other heads. */
async function store(db: IDBDatabase): Promise<void> {
  try {
    const tx = db.transaction(STORE, 'readwrite');
    const s = tx.objectStore(STORE);
    s.clear();
    s.put(defaultSurfaceSnapshot(), DEFAULT_SURFACE_KEY);
    await done(tx);
  } catch (e) {
    // no space or private browsing: the head is simply built again next time
    console.warn(`hairsketch: the head could not be cached (${(e as Error).message})`);
  } finally {
    db.close();
  }
}
