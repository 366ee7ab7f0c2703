// The default head and its distance field, kept in IndexedDB so a second visit skips building
// them (about a second). The record is keyed by the generator's and the field's versions: a new
// head or field algorithm misses the cache, is built, and replaces the old record.
import {
  defaultSurface,
  defaultSurfaceSnapshot,
  type HeadName,
  restoreDefaultSurface,
  surfaceKey,
} from '../core/surface/default-heads.ts';
import { openDb, transactionDone } from './idb.ts';

const DB = 'hairsketch-head';
const STORE = 'surfaces';

/** Where the default head came from on this visit, for tests and the benchmark. */
export type HeadSource = 'cache' | 'built';

/**
 * Makes defaultSurface(head) ready: from the cache when it holds this head, else built (and then
 * cached in the background). A cache that cannot be read or holds something else is only a miss.
 * `beforeBuild` runs only when the head is built (the page lets its "building" note paint).
 */
export async function loadDefaultHead(
  head: HeadName,
  beforeBuild: () => Promise<void> = async () => {},
): Promise<HeadSource> {
  let db: IDBDatabase | null = null;
  try {
    db = await openDb(DB, STORE);
    const tx = db.transaction(STORE, 'readonly');
    const req = tx.objectStore(STORE).get(surfaceKey(head));
    await transactionDone(tx);
    if (req.result !== undefined) {
      restoreDefaultSurface(req.result, head);
      db.close();
      return 'cache';
    }
  } catch (e) {
    console.warn(`hairsketch: the cached head was not used (${(e as Error).message}); building it`);
  }
  await beforeBuild();
  defaultSurface(head);
  // once the page is up, so writing the cache does not hold back the first stroke
  const idle = db;
  if (idle) (globalThis.requestIdleCallback ?? ((f: () => void) => setTimeout(f, 1000)))(() => void store(idle, head));
  return 'built';
}

/** Writes this head under its key and drops records of other heads. */
async function store(db: IDBDatabase, head: HeadName): Promise<void> {
  try {
    const tx = db.transaction(STORE, 'readwrite');
    const s = tx.objectStore(STORE);
    s.clear();
    s.put(defaultSurfaceSnapshot(head), surfaceKey(head));
    await transactionDone(tx);
  } catch (e) {
    // no space or private browsing: the head is simply built again next time
    console.warn(`hairsketch: the head could not be cached (${(e as Error).message})`);
  } finally {
    db.close();
  }
}
