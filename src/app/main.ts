// The page: one perspective view of the head, the buttons, the help, and the engine fed by the
// pointer. Small on purpose: each part lives in its own module and is wired here.
import './no-eval.ts';
import { Engine, type Feedback } from '../core/engine/engine.ts';
import { NEW_HEAD, type Hairstyle } from '../core/hair/hairstyle.ts';
import { NEW_WORK, newWorkStyle } from './new-work.ts';
import {
  parseSessionLog,
  stringifySessionLog,
  type SessionEvent,
  type SessionLog,
} from '../core/formats/session-log.ts';
import { defaultSurface, headVersion } from '../core/surface/default-heads.ts';
import { defaultCamera, project } from '../core/view/camera.ts';
import type { Vec3 } from '../core/math/vec3.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import { createHairView } from '../render/hair-view.ts';
import { attachInput } from './input.ts';
import { mountColourWheel } from './colour-wheel.ts';
import { sessionTime } from './clock.ts';
import { createToolbar } from './toolbar.ts';
import { outcomeText } from '../core/sketch/outcome.ts';
import { createHelp } from './help.ts';
import { createHint } from './hint.ts';
import { scalpNote } from './scalp-note.ts';
import { cursorUpdater } from './cursor.ts';
import { createInk } from './ink.ts';
import { StrandCache } from '../core/strands/cache.ts';
import { FillCache } from '../core/strands/fill-cache.ts';
import type { FillGroup } from '../core/strands/fill.ts';
import { FillPool } from '../core/strands/fill-pool.ts';
import { webWorkerLike } from '../core/strands/pool.ts';
import type { FieldGrid } from '../core/surface/distance-field.ts';
import type { Cluster } from '../core/hair/cluster.ts';
import { downloadText } from './files.ts';
import { createProjectFiles } from './project-files.ts';
import { resumeFromAutosave, startAutosave } from './autosave.ts';
import { startTabLock } from './tab-lock.ts';
import { createTabBanner } from './tab-banner.ts';
import { loadDefaultHead } from './head-cache.ts';
import type { EmbeddedMesh } from '../core/formats/project.ts';
import type { Scene } from '../core/open/project-scene.ts';
import { replaySession } from '../core/open/replay.ts';
import { nextAxis, planeAlong } from '../core/hair/mirror.ts';
import { nextCombFalloff } from '../core/tools/comb-flow.ts';

const app = document.getElementById('app')!;
const canvas = document.getElementById('view') as HTMLCanvasElement;
const inkCanvas = document.getElementById('ink') as HTMLCanvasElement;
const hud = document.getElementById('hud')!;
const loading = document.getElementById('loading')!;
canvas.tabIndex = 0;

// Start-up stages are performance marks (the page bench reports where the time goes).
// Before the head and its distance field are built (a first visit), the "building" note gets a
// chance to paint, but for at most PAINT_WAIT_MS: a compositor still busy with other work
// (another tab's 3D frames on a software renderer) must not hold back the page.
const PAINT_WAIT_MS = 150;
const notePainted = (): Promise<void> =>
  new Promise<void>((done) => {
    const t = setTimeout(done, PAINT_WAIT_MS);
    requestAnimationFrame(() =>
      setTimeout(() => {
        clearTimeout(t);
        done();
      }, 0),
    );
  }).then(() => void performance.mark('hairsketch:painted'));
const headSource = await loadDefaultHead(headVersion(NEW_HEAD), notePainted);
performance.mark('hairsketch:head');
// the work autosaved before a reload, a crash or a closed tab, or else the default head
const resumed = await resumeFromAutosave(Math.max(1, innerWidth), Math.max(1, innerHeight));
let scene: Scene = resumed && 'scene' in resumed ? resumed.scene : defaultSurface(headVersion(NEW_HEAD));
let embedded: EmbeddedMesh | undefined = resumed && 'scene' in resumed ? resumed.embedded : undefined;
performance.mark('hairsketch:resumed');
const view = createHairView(canvas);
view.setSurface(scene.mesh);
performance.mark('hairsketch:view');
let strands = new StrandCache(scene.field);
let fill = new FillCache(scene.mesh, scene.field);
const ink = createInk(inkCanvas);
const setCursor = cursorUpdater(canvas);
const help = createHelp(app);
const hint = createHint(app);
const noteOf = scalpNote();

let engine =
  resumed && 'engine' in resumed
    ? resumed.engine
    : new Engine({
        ...scene,
        ...NEW_WORK,
        camera: defaultCamera(Math.max(1, innerWidth), Math.max(1, innerHeight)),
        style: newWorkStyle(),
      });
let unsubscribe = engine.subscribe(changed);
let shownStyle: Hairstyle | null = null;
let shownStrands: ReadonlyMap<number, ClusterStrands> = new Map();
let frames = 0;
let queued = false;
let shownCamera: unknown = null;
let shownOverlay = '';
let redraw = true;

const send = (ev: SessionEvent): void => engine.handle(ev);
const stamp = (): number => sessionTime();

function showScene(next: Scene): void {
  if (next === scene) return;
  scene = next;
  view.setSurface(next.mesh);
  strands = new StrandCache(next.field);
  fill = new FillCache(next.mesh, next.field);
  fillPool?.close();
  fillPool = null;
  shownFill = new Map();
}

// A full fill build (fill turned on, a lock implanted or removed, a new head) is shaped on this
// thread and a worker at once; edits regenerate here. Until a build is in, the fill shown before stays.
let fillPool: FillPool | null = null;
let fillPoolFailed = false;
let fillBuilding: Promise<unknown> | null = null;
let shownFill: ReadonlyMap<number, FillGroup> = new Map();

function poolOfScene(): FillPool | null {
  if (fillPool || fillPoolFailed) return fillPool;
  const grid = (scene.field as { grid?: FieldGrid }).grid;
  if (!grid) return null;
  try {
    fillPool = new FillPool(grid, () =>
      webWorkerLike(new Worker(new URL('../core/strands/web-worker.ts', import.meta.url), { type: 'module' })),
    );
  } catch {
    fillPoolFailed = true; // no workers here: every build on this thread
  }
  return fillPool;
}

function fillOf(style: Hairstyle): ReadonlyMap<number, FillGroup> {
  const pool = fill.needsBuild(style) ? poolOfScene() : null;
  if (!pool) return (shownFill = fill.update(style));
  if (!fillBuilding) {
    const cache = fill;
    fillBuilding = cache
      .build(style, pool)
      .catch(() => {
        fillPoolFailed = true; // the worker failed: build here from now on
        fillPool?.close();
        fillPool = null;
      })
      .finally(() => {
        fillBuilding = null;
        if (cache !== fill) return;
        shownStyle = null; // draw again with the built fill
        schedule();
      });
  }
  return shownFill;
}

function useEngine(next: Engine): void {
  unsubscribe();
  engine = next;
  unsubscribe = engine.subscribe(changed);
  shownStyle = null;
  seenStroke = next.lastStroke;
  outcome = null;
  fit();
  schedule();
}

function fit(): void {
  redraw = true;
  const w = Math.max(1, innerWidth),
    h = Math.max(1, innerHeight);
  view.resize(w, h, devicePixelRatio);
  ink.resize(w, h, devicePixelRatio);
  if (engine.camera.width !== w || engine.camera.height !== h)
    send({ type: 'resize', width: w, height: h, t: stamp() });
  schedule();
}

function schedule(): void {
  if (queued) return;
  queued = true;
  requestAnimationFrame(() => draw());
}

function strandTotal(): number {
  let n = 0;
  for (const s of shownStrands.values()) n += s.strandCount;
  return n;
}

let pinsOf: { style: Hairstyle | null; pins: Vec3[] } = { style: null, pins: [] };
function pinPositions(style: Hairstyle): Vec3[] {
  if (pinsOf.style !== style) {
    const pins: Vec3[] = [];
    for (const c of style.clusters) for (const i of c.pins) pins.push(c.points[i]!);
    pinsOf = { style, pins };
  }
  return pinsOf.pins;
}

/**
 * The clusters' strands and the fill's, and the hairstyle as the renderer reads it: each fill group
 * is drawn like one more cluster, in the colour of the cluster it is nearest to.
 */
function hairOf(style: Hairstyle): { style: Hairstyle; strands: ReadonlyMap<number, ClusterStrands> } {
  const byCluster = strands.update(style);
  const groups = fillOf(style);
  if (groups.size === 0) return { style, strands: byCluster };
  const all = new Map<number, ClusterStrands>(byCluster);
  const extra: Cluster[] = [];
  const byId = new Map(style.clusters.map((c) => [c.id, c]));
  for (const [id, g] of groups) {
    // (fill shown while a build runs may have lost its cluster since)
    const src = byId.get(g.sourceId);
    if (!src) continue;
    all.set(id, g);
    extra.push({ ...src, id });
  }
  return { style: { ...style, clusters: [...style.clusters, ...extra] }, strands: all };
}

let lastFullStyle: Hairstyle | null = null;
let settle: ReturnType<typeof setTimeout> | undefined;
/** Redraws the full hair once nothing has moved for a moment. */
function settleSoon(): void {
  clearTimeout(settle);
  settle = setTimeout(() => {
    settle = undefined;
    lastFullStyle = shownStyle;
    redraw = true;
    schedule();
  }, 200);
}

// What the 3D view shows besides hair and camera: hairpins as green highlights; the footprint
// and the scalp outline while implanting (level 3).
const overlayKey = (fb: Feedback): string =>
  JSON.stringify([fb.hairOpacity, fb.highlightIds, fb.footprint?.centre, fb.footprint?.radius]);

/**
 * The engine changed (it says so after each event): the ink, cursor and status line are drawn
 * now, on their 2D and DOM layers; the 3D view waits for the next animation frame, and only
 * if it shows something that changed. So input never waits for a 3D frame.
 */
function changed(): void {
  drawOverlays();
  if (changedSinceShown()) schedule();
}

function changedSinceShown(): boolean {
  return (
    redraw ||
    engine.style !== shownStyle ||
    engine.camera !== shownCamera ||
    overlayKey(engine.feedback) !== shownOverlay
  );
}

function drawOverlays(): void {
  const fb = engine.feedback;
  ink.draw(fb);
  wheel.update(fb.wheel);
  wheel.setActive(engine.activeColour);
  setCursor(fb.cursor);
  const note = noteOf(engine.lastStroke, engine.committed, scene.surface);
  toolbar.update(fb, {
    clusters: engine.style.clusters.length,
    strands: strandTotal(),
    outcome: strokeOutcome(),
    note,
    mirrorPlane: engine.mirrorChoice,
  });
  if (engine.lastStroke) hint.strokeDone();
}

/**
 * Mirror across the next axis, through the middle of the head (x = 0 on the default head): a mirror
 * command with its plane, so the log replays it without knowing how the page chose it.
 */
/** The comb's next falloff, recorded as a command so a log replays with it. */
function combFalloff(): void {
  send({ type: 'command', name: 'comb', falloff: nextCombFalloff(engine.feedback.comb ?? undefined), t: stamp() });
}

function mirrorAxis(): void {
  const plane = planeAlong(nextAxis(engine.mirrorChoice.axis), scene.mesh, engine.committed.surface.kind !== 'mesh');
  send({ type: 'command', name: 'mirror', on: true, axis: plane.axis, at: plane.at, t: stamp() });
}

// the Home key's event, recorded like any key (a new style goes back to the front view with it)
const home = (): void => send({ type: 'key', key: 'Home', ctrl: false, shift: false, alt: false, t: stamp() });

/**
 * At most once per animation frame, and never while the last frame is still being drawn: the
 * GPU finishes it in the background (seconds on a software renderer with much hair) and asks
 * for the next when it is on screen. `now` draws and shows the frame before returning (the
 * first frame, so that the page is ready with its head drawn).
 */
function draw(now = false): void {
  queued = false;
  if (view.busy) return;
  const style = engine.style;
  if (style !== shownStyle) {
    const hair = hairOf(style);
    shownStrands = hair.strands;
    view.setHair(hair.style, shownStrands);
    shownStyle = style;
    redraw = true;
  }
  const fb = engine.feedback;
  const key = overlayKey(fb);
  if (redraw || engine.camera !== shownCamera || key !== shownOverlay) {
    // a turning view or hair changing under the pen draws a level of detail; full hair once idle
    const moving = engine.camera !== shownCamera || shownStyle !== lastFullStyle;
    view.setMoving(moving);
    if (moving) settleSoon();
    else lastFullStyle = shownStyle;
    view.setCamera(engine.camera);
    view.setOverlay({
      hairOpacity: fb.hairOpacity,
      highlightIds: fb.highlightIds,
      footprint: fb.footprint,
      pins: pinPositions(style),
      showScalp: fb.hairOpacity < 1,
    });
    if (now) {
      view.render();
      frames++;
    } else
      view.renderSoon(() => {
        frames++;
        schedule();
      });
    shownCamera = engine.camera;
    shownOverlay = key;
    redraw = false;
  }
  drawOverlays(); // the strand count follows the hair shown
}

// What the last stroke did, for the status line: kept until the next stroke.
let seenStroke: Engine['lastStroke'] = engine.lastStroke;
let outcome: string | null = null;
function strokeOutcome(): string | null {
  const last = engine.lastStroke;
  if (last !== seenStroke) {
    outcome = last ? outcomeText(last) : null;
    seenStroke = last;
  }
  return outcome;
}

const toolbar = createToolbar(hud, app, {
  load: () => files.load(),
  save: () => files.save(),
  newStyle: () => {
    if (!files.mayReplace('Start a new hairstyle')) return;
    send({ type: 'command', name: 'new', t: stamp() });
    home();
  },
  home: () => home(),
  undo: () => send({ type: 'command', name: 'undo', t: stamp() }),
  redo: () => send({ type: 'command', name: 'redo', t: stamp() }),
  downloadLog: () => saveLog(`hairsketch-session-${new Date().toISOString().replace(/[:.]/g, '-')}.json`),
  level: (level) => send({ type: 'command', name: 'level', level, t: stamp() }),
  eraser: () => send({ type: 'command', name: 'eraser', t: stamp() }),
  fill: () => send({ type: 'command', name: 'fill', t: stamp() }),
  mirror: () => send({ type: 'command', name: 'mirror', t: stamp() }),
  mirrorAxis: () => mirrorAxis(),
  combFalloff: () => combFalloff(),
  help: () => help.toggle(),
});

// One tab writes the autosave; another tab on the same work says so and may take it over.
const showTabState = createTabBanner(app, () => tabs.takeOver());
performance.mark('hairsketch:ui');
const tabs = await startTabLock({
  flush: () => autosave.flush(),
  async resume() {
    // the other tab stored its last edit: continue from it
    const r = await resumeFromAutosave(Math.max(1, innerWidth), Math.max(1, innerHeight));
    if (r && 'engine' in r) {
      showScene(r.scene);
      embedded = r.embedded;
      useEngine(r.engine);
    }
    autosave.watch(engine);
  },
  changed: (state) => showTabState(state),
});
performance.mark('hairsketch:tabs');
const autosave = startAutosave({
  engine: () => engine,
  embedded: () => embedded,
  warn: (t) => files.notify(t, true),
  mayWrite: () => tabs.writing,
});
const files = createProjectFiles(app, hud, {
  engine: () => engine,
  scene: () => scene,
  embedded: () => embedded,
  show(next, nextEngine, nextEmbedded) {
    showScene(next);
    embedded = nextEmbedded;
    useEngine(nextEngine);
    autosave.watch(nextEngine);
  },
  strands: (style) => hairOf(style).strands,
  replayLog: (text) => showReplay(replaySession(parseSessionLog(text))),
  now: stamp,
  view,
});

/** Shows a replayed engine on the surface its log ended on (the current scene if it is that one). */
function showReplay(next: Engine): void {
  // (the fill cache too: a log's fill grows on its own surface)
  if (next.surface !== scene.surface) showScene({ surface: next.surface, field: next.field, mesh: next.surface.mesh });
  embedded = next.embedded;
  useEngine(next);
  autosave.watch(next);
}

const saveLog = (name: string): void => downloadText(name, stringifySessionLog(engine.sessionLog()));

attachInput({
  canvas,
  send,
  onPageKey: (e) => {
    if (e.key === '?') {
      help.toggle();
      return true;
    }
    if (e.key.toLowerCase() === 'm' && e.shiftKey && !e.ctrlKey && !e.metaKey && !e.altKey) {
      if (!e.repeat) mirrorAxis();
      return true;
    }
    if (e.key.toLowerCase() === 'c' && !e.shiftKey && !e.ctrlKey && !e.metaKey && !e.altKey) {
      if (!e.repeat) combFalloff();
      return true;
    }
    if (e.key === 'Escape' && help.shown) {
      help.toggle(false);
      return true;
    }
    return false;
  },
});
const wheel = mountColourWheel(app);
addEventListener('resize', fit);
fit();
loading.remove();
if (resumed && 'error' in resumed) {
  // The damaged record is kept aside in the database; this offers it as a file too.
  const damaged = resumed.damaged;
  const keep = damaged
    ? Object.assign(document.createElement('button'), {
        id: 'btn-damaged-autosave',
        textContent: 'Download it',
        onclick: () => downloadText('damaged-autosave.hairsketch.json', damaged),
      })
    : undefined;
  files.notify(`Autosaved work could not be restored: ${resumed.error}`, true, keep);
} else if (resumed)
  files.notify(resumed.note ? `Restored your work; ${resumed.note}.` : 'Restored your work from the autosave.');
performance.mark('hairsketch:drawing');
draw(true);
performance.mark('hairsketch:drawn');

// for tests and for people poking at a sketch from the console
(window as unknown as { hairsketch: unknown }).hairsketch = {
  get engine() {
    return engine;
  },
  view,
  state: () => ({
    style: engine.committed,
    shown: engine.style,
    camera: engine.camera,
    feedback: engine.feedback,
    activeColour: engine.activeColour,
    lastStroke: engine.lastStroke,
  }),
  // fill groups have negative ids: clusters counts the clusters' own strand sets
  strands: () => ({
    clusters: [...shownStrands.keys()].filter((id) => id > 0).length,
    strands: strandTotal(),
    byCluster: shownStrands,
  }),
  /** 3D frames on screen so far. */
  frames: () => frames,
  /** Whether a full fill build is still running on the worker (the fill shown is the one before). */
  fillPending: () => fillBuilding !== null,
  /** Resolves once the view shows what the engine holds (no frame queued, drawn or settling). */
  drawn: () =>
    new Promise<void>((done) => {
      const check = (): void => {
        if (!queued && !view.busy && settle === undefined && !changedSinceShown()) done();
        else setTimeout(check, 20);
      };
      check();
    }),
  /** Where a world point shows on screen (CSS px). */
  pixelOf: (p: Vec3) => {
    const q = project(engine.camera, p);
    return [q.x, q.y];
  },
  /** First hit of a ray with the head, or null. */
  surfaceHit: (origin: Vec3, dir: Vec3) => scene.surface.raycast(origin, dir)?.point ?? null,
  sessionLog: (): SessionLog => engine.sessionLog(),
  /** Replays a log (object or JSON text) into a fresh engine and shows it. */
  load: (log: unknown) => showReplay(replaySession(parseSessionLog(log))),
  files,
  autosave,
  tabs,
  resumed: resumed ? ('error' in resumed ? resumed.error : (resumed.note ?? 'resumed')) : null,
  /** Where the default head came from: 'cache' (IndexedDB) or 'built'. */
  headSource,
  /** Milliseconds from navigation to the head drawn and input accepted. */
  readyAt: performance.now(),
  ready: true,
};
