// What the page shows of the engine, and when. After every engine change the ink, cursor, colour
// wheel and status line are drawn at once, on their 2D and DOM layers; the 3D view waits for the
// next animation frame, and only if it shows something that changed, so input never waits for a
// 3D frame. Never more than one 3D frame in flight: the GPU finishes it in the background
// (seconds on a software renderer with much hair) and asks for the next when it is on screen.
import type { Engine, Feedback } from '../core/engine/engine.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { Vec3 } from '../core/math/vec3.ts';
import { outcomeText } from '../core/sketch/outcome.ts';
import type { HairStrands } from '../core/strands/hair-strands.ts';
import type { HairViewDebug as HairView } from '../render/hair-view.ts';
import type { Toolbar } from './toolbar.ts';

export interface ViewLoopParts {
  readonly view: HairView;
  readonly engine: () => Engine;
  readonly toolbar: () => Toolbar;
  /** The 2D and DOM layers: ink, colour wheel, cursor, first-visit hint, scalp note. */
  readonly drawLayers: (fb: Feedback) => void;
  readonly note: (e: Engine) => string | null;
}

export interface ViewLoop {
  /** The engine changed: draw the layers now and the 3D view at the next frame if it shows something new. */
  changed(): void;
  /** A new engine (or surface): everything is drawn again. */
  reset(): void;
  /** The view changed size: the 3D view is drawn again. */
  redraw(): void;
  schedule(): void;
  /** Draws and shows the frame before returning (the first frame, so the page is ready with its head drawn). */
  drawNow(): void;
  /** The strands on screen: the clusters' and the fill's. */
  readonly shown: HairStrands;
  strandTotal(): number;
  frames(): number;
  /** Resolves once the view shows what the engine holds (no frame queued, drawn or settling). */
  drawn(): Promise<void>;
}

/** The view draws full hair again once nothing has moved for this long (ms). */
const SETTLE_MS = 200;

// What the 3D view shows besides hair and camera: hairpins as green highlights; the footprint
// and the scalp outline while implanting (level 3).
const overlayKey = (fb: Feedback): string =>
  JSON.stringify([fb.hairOpacity, fb.highlightIds, fb.footprint?.centre, fb.footprint?.radius]);

export function createViewLoop(p: ViewLoopParts): ViewLoop {
  const { view } = p;
  let shownStyle: Hairstyle | null = null;
  let shown: HairStrands = { clusters: new Map(), fill: new Map() };
  let shownScene: unknown = null;
  let shownCamera: unknown = null;
  let shownOverlay = '';
  let lastFullStyle: Hairstyle | null = null;
  let frames = 0;
  let queued = false;
  let redraw = true;
  let settle: ReturnType<typeof setTimeout> | undefined;
  let seenStroke: Engine['lastStroke'] | undefined;
  let outcome: string | null = null;
  let pins: { style: Hairstyle | null; at: Vec3[] } = { style: null, at: [] };

  const strandTotal = (): number => {
    let n = 0;
    for (const s of shown.clusters.values()) n += s.strandCount;
    for (const g of shown.fill.values()) n += g.strandCount;
    return n;
  };

  const pinPositions = (style: Hairstyle): Vec3[] => {
    if (pins.style !== style) {
      const at: Vec3[] = [];
      for (const c of style.clusters) for (const i of c.pins) at.push(c.points[i]!);
      pins = { style, at };
    }
    return pins.at;
  };

  // What the last stroke did, for the status line: kept until the hairstyle changes otherwise
  // (undo, redo, New, a file opened) or the next stroke
  let outcomeStyle: Hairstyle | null = null;
  const strokeOutcome = (e: Engine): string | null => {
    if (e.lastStroke !== seenStroke) {
      outcome = e.lastStroke ? outcomeText(e.lastStroke) : null;
      seenStroke = e.lastStroke;
      outcomeStyle = e.committed;
    } else if (outcome !== null && e.committed !== outcomeStyle) outcome = null;
    return outcome;
  };

  const drawLayers = (): void => {
    const e = p.engine();
    const fb = e.feedback;
    p.drawLayers(fb);
    p.toolbar().update(fb, {
      clusters: e.style.clusters.length,
      strands: strandTotal(),
      outcome: strokeOutcome(e),
      note: p.note(e),
      mirrorPlane: e.state.mirrorChoice,
    });
  };

  const changedSinceShown = (): boolean => {
    const e = p.engine();
    return redraw || e.style !== shownStyle || e.camera !== shownCamera || overlayKey(e.feedback) !== shownOverlay;
  };

  const settleSoon = (): void => {
    clearTimeout(settle);
    settle = setTimeout(() => {
      settle = undefined;
      lastFullStyle = shownStyle;
      redraw = true;
      schedule();
    }, SETTLE_MS);
  };

  const schedule = (): void => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => draw(false));
  };

  function draw(now: boolean): void {
    queued = false;
    if (view.busy) return;
    const e = p.engine();
    const style = e.style;
    if (style !== shownStyle || e.hair !== shownScene) {
      const scene = e.hair;
      // a full fill build lands later: draw again then, if this is still the scene shown
      shown = scene.soon(style, () => {
        if (p.engine().hair !== scene) return;
        shownStyle = null;
        schedule();
      });
      view.setHair(style, shown);
      shownStyle = style;
      shownScene = scene;
      redraw = true;
    }
    const fb = e.feedback;
    const key = overlayKey(fb);
    if (redraw || e.camera !== shownCamera || key !== shownOverlay) {
      // a turning view or hair changing under the pen draws a level of detail; full hair once idle
      const moving = e.camera !== shownCamera || shownStyle !== lastFullStyle;
      view.setMoving(moving);
      if (moving) settleSoon();
      else lastFullStyle = shownStyle;
      view.setCamera(e.camera);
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
      shownCamera = e.camera;
      shownOverlay = key;
      redraw = false;
    }
    drawLayers(); // the strand count follows the hair shown
  }

  return {
    changed() {
      drawLayers();
      if (changedSinceShown()) schedule();
    },
    reset() {
      shownStyle = null;
      seenStroke = p.engine().lastStroke;
      outcome = null;
      redraw = true;
      schedule();
    },
    redraw() {
      redraw = true;
      schedule();
    },
    schedule,
    drawNow: () => draw(true),
    get shown() {
      return shown;
    },
    strandTotal,
    frames: () => frames,
    drawn: () =>
      new Promise<void>((done) => {
        const check = (): void => {
          if (!queued && !view.busy && settle === undefined && !changedSinceShown()) done();
          else setTimeout(check, 20);
        };
        check();
      }),
  };
}
