// The page: one perspective view of the head, the buttons, the help, and the engine fed by the
// pointer. Small on purpose: each part lives in its own module and is wired here.
import { Engine, replay } from '../core/engine.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import { parseSessionLog, stringifySessionLog, type SessionEvent, type SessionLog } from '../core/io/session.ts';
import { defaultSurface } from '../core/surface/default.ts';
import { defaultCamera, project } from '../core/view/camera.ts';
import type { Vec3 } from '../core/math/vec3.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import { createHairView } from '../render/hair-view.ts';
import { attachInput } from './input.ts';
import { createToolbar } from './toolbar.ts';
import { createHelp } from './help.ts';
import { cursorUpdater } from './cursor.ts';
import { createInk } from './ink.ts';
import { createStrandSource } from './strands.ts';
import { downloadText, pickTextFile } from './files.ts';

const app = document.getElementById('app')!;
const canvas = document.getElementById('view') as HTMLCanvasElement;
const inkCanvas = document.getElementById('ink') as HTMLCanvasElement;
const hud = document.getElementById('hud')!;
const loading = document.getElementById('loading')!;
canvas.tabIndex = 0;

// let the "building" note paint before the head and its distance field are built
await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
const scene = defaultSurface();
const view = createHairView(canvas);
view.setSurface(scene.mesh);
const strands = createStrandSource(scene.field);
const ink = createInk(inkCanvas);
const setCursor = cursorUpdater(canvas);
const help = createHelp(app);

let engine = new Engine({ ...scene, camera: defaultCamera(Math.max(1, innerWidth), Math.max(1, innerHeight)) });
let unsubscribe = engine.subscribe(schedule);
let shownStyle: Hairstyle | null = null;
let shownStrands: ReadonlyMap<number, ClusterStrands> = new Map();
let frames = 0;
let queued = false;

const send = (ev: SessionEvent): void => engine.handle(ev);
const t0 = performance.now();
const stamp = (): number => Math.round((performance.now() - t0) * 1000) / 1000;

function useEngine(next: Engine): void {
  unsubscribe();
  engine = next;
  unsubscribe = engine.subscribe(schedule);
  shownStyle = null;
  fit();
  schedule();
}

function fit(): void {
  const w = Math.max(1, innerWidth), h = Math.max(1, innerHeight);
  view.resize(w, h, devicePixelRatio);
  ink.resize(w, h, devicePixelRatio);
  if (engine.camera.width !== w || engine.camera.height !== h) send({ type: 'resize', width: w, height: h, t: stamp() });
  schedule();
}

function schedule(): void {
  if (queued) return;
  queued = true;
  requestAnimationFrame(draw);
}

function strandTotal(): number {
  let n = 0;
  for (const s of shownStrands.values()) n += s.strandCount;
  return n;
}

// render only when something changed (the engine says so through subscribe)
function draw(): void {
  queued = false;
  const style = engine.style;
  if (style !== shownStyle) {
    shownStrands = strands.update(style);
    view.setHair(style, shownStrands);
    shownStyle = style;
  }
  const fb = engine.feedback;
  view.setCamera(engine.camera);
  view.setOverlay({ hairOpacity: fb.hairOpacity, highlightIds: fb.highlightIds, footprint: fb.footprint });
  view.render();
  ink.draw(fb);
  setCursor(fb.cursor);
  toolbar.update(fb, { clusters: style.clusters.length, strands: strandTotal() });
  frames++;
}

async function loadLog(): Promise<void> {
  const text = await pickTextFile('.json,application/json');
  if (text === null) return;
  try {
    useEngine(replay(parseSessionLog(text), scene));
  } catch (e) {
    alert((e as Error).message);
  }
}

const saveLog = (name: string): void => downloadText(name, stringifySessionLog(engine.sessionLog()));

const toolbar = createToolbar(hud, app, {
  load: () => void loadLog(),
  save: () => saveLog('hairstyle.session.json'),
  newStyle: () => send({ type: 'command', name: 'new', t: stamp() }),
  undo: () => send({ type: 'command', name: 'undo', t: stamp() }),
  redo: () => send({ type: 'command', name: 'redo', t: stamp() }),
  downloadLog: () => saveLog(`hairsketch-session-${new Date().toISOString().replace(/[:.]/g, '-')}.json`),
  level: (level) => send({ type: 'command', name: 'level', level, t: stamp() }),
  eraser: () => send({ type: 'command', name: 'eraser', t: stamp() }),
  help: () => help.toggle(),
});

attachInput({
  canvas,
  send,
  onPageKey: (e) => {
    if (e.key === '?') { help.toggle(); return true; }
    if (e.key === 'Escape' && help.shown) { help.toggle(false); return true; }
    return false;
  },
});
addEventListener('resize', fit);
fit();
loading.remove();
draw();

// for tests and for people poking at a sketch from the console
(window as unknown as { hairsketch: unknown }).hairsketch = {
  get engine() { return engine; },
  view,
  state: () => ({
    style: engine.committed,
    shown: engine.style,
    camera: engine.camera,
    feedback: engine.feedback,
    activeColour: engine.activeColour,
    lastStroke: engine.lastStroke,
  }),
  strands: () => ({ clusters: shownStrands.size, strands: strandTotal(), byCluster: shownStrands }),
  frames: () => frames,
  /** Where a world point shows on screen (CSS px). */
  pixelOf: (p: Vec3) => { const q = project(engine.camera, p); return [q.x, q.y]; },
  /** First hit of a ray with the head, or null. */
  surfaceHit: (origin: Vec3, dir: Vec3) => scene.surface.raycast(origin, dir)?.point ?? null,
  sessionLog: (): SessionLog => engine.sessionLog(),
  /** Replays a log (object or JSON text) into a fresh engine and shows it. */
  load: (log: unknown) => useEngine(replay(parseSessionLog(log), scene)),
  ready: true,
};
