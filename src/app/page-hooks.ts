// `window.hairsketch`: the page's state for the browser tests and for people poking at a sketch
// from the console. Read-only views, and the few actions a test needs (replay a log).
import type { Engine } from '../core/engine/engine.ts';
import type { SessionLog } from '../core/formats/session-log.ts';
import type { Vec3 } from '../core/math/vec3.ts';
import { project } from '../core/view/camera.ts';
import type { HairViewDebug as HairView } from '../render/hair-view.ts';
import type { ViewLoop } from './view-loop.ts';

export interface PageHookParts {
  readonly engine: () => Engine;
  readonly view: HairView;
  readonly loop: ViewLoop;
  /** Replays a log (object or JSON text) into a fresh engine and shows it. */
  readonly load: (log: unknown) => void;
  readonly extra: Record<string, unknown>;
}

export function installPageHooks(p: PageHookParts): void {
  const { engine, loop } = p;
  (window as unknown as { hairsketch: unknown }).hairsketch = {
    get engine() {
      return engine();
    },
    view: p.view,
    state: () => {
      const e = engine();
      return {
        style: e.committed,
        shown: e.style,
        camera: e.camera,
        feedback: e.feedback,
        activeColour: e.activeColour,
        lastStroke: e.lastStroke,
      };
    },
    /** The strands on screen: each cluster's (byCluster) and the fill groups'. */
    strands: () => ({
      clusters: loop.shown.clusters.size,
      strands: loop.strandTotal(),
      byCluster: loop.shown.clusters,
      fill: loop.shown.fill,
    }),
    /** 3D frames on screen so far. */
    frames: () => loop.frames(),
    /** Whether a full fill build is still running on the worker (the fill shown is the one before). */
    fillPending: () => engine().hair.fillPending,
    /** Resolves once the view shows what the engine holds (no frame queued, drawn or settling). */
    drawn: () => loop.drawn(),
    /** Where a world point shows on screen (CSS px). */
    pixelOf: (q: Vec3) => {
      const s = project(engine().camera, q);
      return [s.x, s.y];
    },
    /** First hit of a ray with the head, or null. */
    surfaceHit: (origin: Vec3, dir: Vec3) => engine().surface.raycast(origin, dir)?.point ?? null,
    sessionLog: (): SessionLog => engine().sessionLog(),
    load: p.load,
    ...p.extra,
    /** Milliseconds from navigation to the head drawn and input accepted. */
    readyAt: performance.now(),
    ready: true,
  };
}
