// The page: one perspective view of the head, the buttons, the help, and the engine fed by the
// pointer. Wiring only: each part lives in its own module. The engine owns the hairstyle and its
// hair scene (strands and fill); the view loop draws them; files, autosave and the tab lock keep
// the work.
import './no-eval.ts';
import type { Engine } from '../core/engine/engine.ts';
import { commandForKey, commandNamed } from '../core/engine/commands.ts';
import { NEW_HEAD } from '../core/hair/hairstyle.ts';
import { parseSessionLog, stringifySessionLog, type SessionEvent } from '../core/formats/session-log.ts';
import type { EmbeddedMesh } from '../core/formats/project.ts';
import { replaySession } from '../core/open/replay.ts';
import { headOf } from '../core/profile/profile.ts';
import { defaultSurface } from '../core/surface/default-heads.ts';
import { defaultCamera } from '../core/view/camera.ts';
import { createHairView } from '../render/hair-view.ts';
import { resumeFromAutosave, startAutosave } from './autosave.ts';
import { sessionTime } from './clock.ts';
import { mountColourWheel } from './colour-wheel.ts';
import { cursorUpdater } from './cursor.ts';
import { downloadText } from './files.ts';
import { loadDefaultHead } from './head-cache.ts';
import { createHelp } from './help.ts';
import { createHint } from './hint.ts';
import { createInk } from './ink.ts';
import { attachInput } from './input.ts';
import { newWorkEngine, newWorkStyle } from './new-work.ts';
import { installPageHooks } from './page-hooks.ts';
import { createProjectFiles } from './project-files.ts';
import { scalpNote } from './scalp-note.ts';
import { createTabBanner } from './tab-banner.ts';
import { startTabLock } from './tab-lock.ts';
import { createToolbar } from './toolbar.ts';
import { createViewLoop } from './view-loop.ts';

const app = document.getElementById('app')!;
const canvas = document.getElementById('view') as HTMLCanvasElement;
const hud = document.getElementById('hud')!;
// messages below the toolbar sit under its last row, however many rows the window's width gives it
new ResizeObserver(() =>
  document.documentElement.style.setProperty('--hud-bottom', `${Math.ceil(hud.getBoundingClientRect().bottom)}px`),
).observe(hud);
canvas.tabIndex = 0;
const size = (): [number, number] => [Math.max(1, innerWidth), Math.max(1, innerHeight)];

// Start-up stages are performance marks (the page bench reports where the time goes). Before the
// head and its distance field are built (a first visit), the "building" note gets a chance to
// paint, but for at most PAINT_WAIT_MS: a compositor still busy with other work (another tab's 3D
// frames on a software renderer) must not hold back the page.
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
const headSource = await loadDefaultHead(headOf(NEW_HEAD), notePainted);
performance.mark('hairsketch:head');
// the work autosaved before a reload, a crash or a closed tab, or else the default head
const resumed = await resumeFromAutosave(...size());
let embedded: EmbeddedMesh | undefined = resumed && 'embedded' in resumed ? resumed.embedded : undefined;
performance.mark('hairsketch:resumed');
const view = createHairView(canvas);
performance.mark('hairsketch:view');
let engine: Engine =
  resumed && 'engine' in resumed
    ? resumed.engine
    : newWorkEngine({
        ...defaultSurface(headOf(NEW_HEAD)),
        camera: defaultCamera(...size()),
        style: newWorkStyle(),
      });
view.setSurface(engine.mesh);

const ink = createInk(document.getElementById('ink') as HTMLCanvasElement);
const setCursor = cursorUpdater(canvas);
const help = createHelp(app);
const hint = createHint(app);
const noteOf = scalpNote();
const wheel = mountColourWheel(app);
const send = (ev: SessionEvent): void => engine.handle(ev);
const stamp = (): number => sessionTime();
let shownMesh = engine.mesh;

const loop = createViewLoop({
  view,
  engine: () => engine,
  toolbar: () => toolbar,
  drawLayers: (fb) => {
    ink.draw(fb);
    wheel.update(fb.wheel);
    wheel.setActive(engine.activeColour);
    setCursor(fb.cursor);
    if (engine.lastStroke) hint.strokeDone();
  },
  note: (e) => noteOf(e.lastStroke, e.committed, e.surface),
});
const changed = (): void => {
  // a mesh opened in this engine (a 'surface' event): the view shows the new head
  if (engine.mesh !== shownMesh) view.setSurface((shownMesh = engine.mesh));
  loop.changed();
};
let unsubscribe = engine.subscribe(changed);

/** Shows another engine (an opened project or log, the other tab's work): its surface and hair. */
function useEngine(next: Engine, nextEmbedded: EmbeddedMesh | undefined): void {
  unsubscribe();
  if (next.mesh !== shownMesh) view.setSurface((shownMesh = next.mesh));
  if (next.hair !== engine.hair) engine.hair.close();
  engine = next;
  embedded = nextEmbedded;
  unsubscribe = engine.subscribe(changed);
  autosave.watch(next);
  loop.reset();
  fit();
}

function fit(): void {
  const [w, h] = size();
  view.resize(w, h, devicePixelRatio);
  ink.resize(w, h, devicePixelRatio);
  if (engine.camera.width !== w || engine.camera.height !== h)
    send({ type: 'resize', width: w, height: h, t: stamp() });
  loop.redraw();
}

/** A command of the table (engine/commands.ts), from a button or a page key. */
function command(name: string): void {
  const c = commandNamed(name);
  if (!c) return;
  if (c.via === 'help') help.toggle();
  else if (c.via === 'page' && c.event) send({ ...c.event(engine.state), t: stamp() } as SessionEvent);
  else send({ type: 'command', name, t: stamp() } as SessionEvent);
}
// the Home key's event, recorded like any key (a new style goes back to the front view with it)
const home = (): void => send({ type: 'key', key: 'Home', ctrl: false, shift: false, alt: false, t: stamp() });

const toolbar = createToolbar(hud, app, {
  load: () => files.load(),
  save: () => files.save(),
  newStyle: () => {
    if (!files.mayReplace('Start a new hairstyle')) return;
    command('new');
    home();
  },
  home,
  undo: () => command('undo'),
  redo: () => command('redo'),
  downloadLog: () => saveLog(`hairsketch-session-${new Date().toISOString().replace(/[:.]/g, '-')}.json`),
  level: (level) => send({ type: 'command', name: 'level', level, t: stamp() }),
  eraser: () => command('eraser'),
  fill: () => command('fill'),
  fillFade: () => command('fill fade'),
  mirror: () => command('mirror'),
  mirrorAxis: () => command('mirror axis'),
  combFalloff: () => command('comb'),
  help: () => help.toggle(),
});

// One tab writes the autosave; another tab on the same work says so and may take it over.
const showTabState = createTabBanner(app, () => tabs.takeOver());
performance.mark('hairsketch:ui');
const tabs = await startTabLock({
  flush: () => autosave.flush(),
  async resume() {
    // the other tab stored its last edit: continue from it
    const r = await resumeFromAutosave(...size());
    if (r && 'engine' in r) useEngine(r.engine, r.embedded);
    else autosave.watch(engine);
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
/** Shows a replayed engine on the surface its log ended on. */
const showReplay = (next: Engine): void => useEngine(next, next.embedded);
const files = createProjectFiles(app, hud, {
  engine: () => engine,
  scene: () => engine.hair.built,
  embedded: () => embedded,
  show: (_scene, nextEngine, nextEmbedded) => useEngine(nextEngine, nextEmbedded),
  strands: (style) => engine.hair.of(style),
  replayLog: (text) => showReplay(replaySession(parseSessionLog(text))),
  now: stamp,
  view,
});
const saveLog = (name: string): void => downloadText(name, stringifySessionLog(engine.sessionLog()));

attachInput({
  canvas,
  send,
  onPageKey: (e) => {
    if (e.key === 'Escape' && help.shown) {
      help.toggle(false);
      return true;
    }
    const k = commandForKey({ key: e.key, ctrl: e.ctrlKey || e.metaKey, shift: e.shiftKey, alt: e.altKey });
    if (!k || k.command.via === 'engine') return false;
    if (!e.repeat) command(k.command.name);
    return true;
  },
});
addEventListener('resize', fit);
fit();
document.getElementById('loading')!.remove();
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
loop.drawNow();
performance.mark('hairsketch:drawn');

installPageHooks({
  engine: () => engine,
  view,
  loop,
  load: (log) => showReplay(replaySession(parseSessionLog(log))),
  extra: {
    files,
    autosave,
    tabs,
    resumed: resumed ? ('error' in resumed ? resumed.error : (resumed.note ?? 'resumed')) : null,
    /** Where the default head came from: 'cache' (IndexedDB) or 'built'. */
    headSource,
  },
});
