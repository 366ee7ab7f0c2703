// Autosave: after every finished edit the whole project and its undo history go into IndexedDB,
// so a reload, a crash or a closed tab brings the work back, undo included (up to
// HISTORY_FILE_LIMITS.steps steps each way). Camera moves are saved too, a moment later.
import { newWorkEngine } from './new-work.ts';
import { midPlane } from '../core/hair/mirror.ts';
import type { Engine } from '../core/engine/engine.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import { decodeHistory, encodeHistory, type HistorySnapshot } from '../core/formats/history-file.ts';
import { clusterJson, loadProject, saveProject, type EmbeddedMesh, type Project } from '../core/formats/project.ts';
import { openProject } from '../core/open/project-scene.ts';
import type { BuiltSurface } from '../core/surface/built-surface.ts';
import { withViewport } from '../core/view/camera.ts';
import { openDb as openIdb, transactionDone } from './idb.ts';

const DB = 'hairsketch';
const STORE = 'autosave';
const KEY = 'current';
const CAMERA_DELAY_MS = 600;

interface AutosaveRecord {
  readonly savedAt: number;
  readonly project: string;
  readonly history: string;
}

const openDb = (): Promise<IDBDatabase> => openIdb(DB, STORE);

async function request<T>(
  db: IDBDatabase,
  mode: IDBTransactionMode,
  f: (s: IDBObjectStore) => IDBRequest<T>,
): Promise<T> {
  const tx = db.transaction(STORE, mode);
  const req = f(tx.objectStore(STORE));
  await transactionDone(tx);
  return req.result;
}

export interface Restored {
  readonly project: Project;
  /** Undo history, with the project's hairstyle as its present; null if it could not be read. */
  readonly history: HistorySnapshot | null;
  readonly savedAt: number;
  /** A problem with the history part, for the page to say. */
  readonly note: string | null;
}

/** Where a damaged record is kept aside, so the next autosave cannot overwrite the only copy. */
const DAMAGED_KEY = 'damaged';

/** What could not be restored: the message, and the damaged project text when there is one. */
export interface AutosaveProblem {
  readonly error: string;
  readonly damaged?: string;
}

/** The autosaved work, null when there is none, or the problem when it is damaged. */
export async function readAutosave(): Promise<Restored | null | AutosaveProblem> {
  let rec: AutosaveRecord | undefined;
  let db: IDBDatabase;
  try {
    db = await openDb();
    rec = await request<AutosaveRecord | undefined>(
      db,
      'readonly',
      (s) => s.get(KEY) as IDBRequest<AutosaveRecord | undefined>,
    );
  } catch (e) {
    return { error: `autosave could not be read: ${(e as Error).message}` };
  }
  if (!rec) {
    db.close();
    return null;
  }
  const r =
    typeof rec.project === 'string' ? loadProject(rec.project) : ({ ok: false, error: 'no project text' } as const);
  if (!r.ok) {
    const damaged = typeof rec.project === 'string' ? rec.project : JSON.stringify(rec);
    let kept = '';
    try {
      await request(db, 'readwrite', (s) => s.put(rec, DAMAGED_KEY));
    } catch (e) {
      kept = ` (and it could not be kept aside: ${(e as Error).message})`;
    }
    db.close();
    return { error: `the autosaved work is damaged: ${r.error}${kept}`, damaged };
  }
  db.close();
  const h = decodeHistory(rec.history, r.project.style.surface);
  if (!h.ok)
    return { project: r.project, history: null, savedAt: rec.savedAt, note: `undo history not restored (${h.error})` };
  // The history's present must be the saved hairstyle; otherwise trust the project alone.
  const same = sameStyle(h.history.present, r.project.style);
  return {
    project: same ? { ...r.project, style: h.history.present } : r.project,
    history: same ? h.history : null,
    savedAt: rec.savedAt,
    note: same ? null : 'undo history not restored (it did not match the saved hairstyle)',
  };
}

const sameStyle = (a: Hairstyle, b: Hairstyle): boolean =>
  a.nextId === b.nextId &&
  a.clusters.length === b.clusters.length &&
  a.clusters.every((c, i) => clusterJson(c) === clusterJson(b.clusters[i]!));

/**
 * The page's starting point from the autosave: scene, engine with its undo history, and the
 * embedded mesh; null when nothing was saved. `note` says what could not be brought back.
 */
export async function resumeFromAutosave(
  width: number,
  height: number,
): Promise<
  | { scene: BuiltSurface; engine: Engine; embedded: EmbeddedMesh | undefined; note: string | null }
  | AutosaveProblem
  | null
> {
  const r = await readAutosave();
  if (!r || 'error' in r) return r;
  try {
    // (roots off the surface, from an older release: moved onto it, and said)
    const { project: p, scene, notes } = openProject(r.project);
    const engine = newWorkEngine({
      ...scene,
      camera: withViewport(p.camera, width, height),
      start: { activeColour: [...p.activeColour], ...(p.mesh ? { mirrorPlane: midPlane(scene.mesh) } : {}) },
      style: p.style,
      embedded: p.mesh,
      ...(r.history ? { history: r.history } : {}),
    });
    const note = [r.note, ...notes].filter((n) => n).join('; ');
    return { scene, engine, embedded: p.mesh, note: note || null };
  } catch (e) {
    return { error: `the autosaved work could not be rebuilt: ${(e as Error).message}` };
  }
}

export async function clearAutosave(): Promise<void> {
  const db = await openDb();
  await request(db, 'readwrite', (s) => s.delete(KEY));
  db.close();
}

export interface AutosaveHost {
  engine(): Engine;
  embedded(): EmbeddedMesh | undefined;
  /** Says a problem (a full disk) once. */
  warn(text: string): void;
  /** Whether this tab may write (another tab may hold the work, see tab-lock.ts); always when absent. */
  mayWrite?(): boolean;
}

export interface Autosave {
  /** Writes now if anything changed since the last write. */
  flush(): Promise<void>;
  /** Call when the page switches to another engine (a loaded project or mesh). */
  watch(engine: Engine): void;
  /** Writes done so far (tests wait on it). */
  readonly writes: number;
}

export function startAutosave(host: AutosaveHost): Autosave {
  let dbp: Promise<IDBDatabase> | null = null;
  let last: { style: Hairstyle; camera: unknown; colour: unknown; engine: Engine } | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let unsubscribe: (() => void) | null = null;
  let warned = false;
  let writes = 0;

  const changed = (e: Engine): { style: boolean; any: boolean } => {
    const style = !last || last.engine !== e || last.style !== e.committed;
    return { style, any: style || last!.camera !== e.camera || last!.colour !== e.activeColour };
  };

  async function write(): Promise<void> {
    if (host.mayWrite && !host.mayWrite()) return;
    const e = host.engine();
    if (!changed(e).any) return;
    const state = { style: e.committed, camera: e.camera, colour: e.activeColour, engine: e };
    const embedded = host.embedded();
    const p: Project = embedded
      ? { style: state.style, camera: state.camera, activeColour: state.colour, mesh: embedded }
      : { style: state.style, camera: state.camera, activeColour: state.colour };
    const rec: AutosaveRecord = {
      savedAt: Date.now(),
      project: saveProject(p),
      history: encodeHistory(e.historySnapshot()),
    };
    dbp ??= openDb();
    const db = await dbp;
    await request(db, 'readwrite', (s) => s.put(rec, KEY));
    last = state;
    writes++;
  }

  // Writes run one after another; a call while one is waiting to start joins it, so the promise
  // returned resolves only once everything up to this call is stored.
  let chain: Promise<void> = Promise.resolve();
  let queued = false;
  function run(): Promise<void> {
    if (queued) return chain;
    queued = true;
    chain = chain
      .then(() => {
        queued = false;
        return write();
      })
      .catch((err: Error) => {
        if (!warned) host.warn(`autosave failed: ${err.message}`);
        warned = true;
      });
    return chain;
  }

  function onChange(): void {
    const e = host.engine();
    const c = changed(e);
    if (!c.any) return;
    if (timer) clearTimeout(timer);
    timer = null;
    // A finished edit is written at once; a camera move a moment after it stops.
    if (c.style) void run();
    else timer = setTimeout(() => void run(), CAMERA_DELAY_MS);
  }

  const api: Autosave = {
    flush: run,
    watch(engine) {
      unsubscribe?.();
      unsubscribe = engine.subscribe(onChange);
      onChange();
    },
    get writes() {
      return writes;
    },
  };
  addEventListener('pagehide', () => void run());
  document.addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') void run();
  });
  api.watch(host.engine());
  return api;
}
