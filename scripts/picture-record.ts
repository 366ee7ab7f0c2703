// Records docs/picture/session.json, the session behind the README's picture: pen strokes that
// implant hair from the crown down all round the head, the view turned with the barrel button
// between rounds. The pointer events go through the app's engine exactly as the page feeds them
// (the same events a session log holds), here in Node, because drawing every pointer move in
// software WebGL makes recording in a headless browser take many minutes. Run it again only to
// change the hairstyle itself (npx tsx scripts/picture-record.ts); `npm run picture` renders it.
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { Engine } from '../src/core/engine/engine.ts';
import type { PointerInput as LogPointer } from '../src/core/formats/session-log.ts';
import { stringifySessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { newWorkStyle } from '../src/app/new-work.ts';
import { newWorkSettings } from '../src/core/engine/new-work.ts';
import { defaultCamera, project } from '../src/core/view/camera.ts';
import { headOf } from '../src/core/profile/profile.ts';

export const VIEWPORT = { width: 900, height: 700 };
/** The picture's view: turned this many degrees from the front. */
export const PICTURE_YAW = 40;
const OUT = resolve(import.meta.dirname, '..', 'docs', 'picture', 'session.json');

type XY = readonly [number, number];

/** Feeds pen and barrel input to an engine as pointer events, 16 ms apart. */
export class Hand {
  t = 0;
  constructor(
    readonly send: (ev: LogPointer) => void,
    readonly size: { width: number; height: number } = VIEWPORT,
  ) {}

  private ev(phase: LogPointer['phase'], [x, y]: XY, pressure: number, buttons: number, pointerType: 'pen' | 'mouse') {
    this.t += 16;
    this.send({
      type: 'pointer',
      phase,
      x,
      y,
      pressure,
      pointerType,
      eraser: false,
      barrel: false,
      buttons,
      t: this.t,
    });
  }

  /** A pen stroke through the points at one pressure, a sample every `step` px. */
  stroke(points: readonly XY[], pressure: number, step = 6): void {
    this.ev('move', points[0]!, 0, 0, 'pen');
    this.ev('down', points[0]!, pressure, 1, 'pen');
    for (let i = 1; i < points.length; i++) {
      const [ax, ay] = points[i - 1]!,
        [bx, by] = points[i]!;
      const n = Math.max(1, Math.ceil(Math.hypot(bx - ax, by - ay) / step));
      for (let k = 1; k <= n; k++)
        this.ev('move', [ax + ((bx - ax) * k) / n, ay + ((by - ay) * k) / n], pressure, 1, 'pen');
    }
    this.ev('up', points[points.length - 1]!, 0, 0, 'pen');
    this.t += 300; // a pause between strokes, so no two read as a double tap
  }

  /** Turns the view about its vertical by `deg` degrees: horizontal right-button drags through the middle. */
  turn(deg: number): void {
    const r = Math.min(this.size.width, this.size.height) / 2;
    const cx = this.size.width / 2,
      cy = this.size.height / 2;
    // a drag from -s to +s (in trackball radii) through the centre turns by 2 asin(s)
    for (let left = deg; Math.abs(left) > 1e-6; ) {
      const step = Math.sign(left) * Math.min(40, Math.abs(left));
      const s = Math.sin(((step / 2) * Math.PI) / 180);
      const from: XY = [cx - s * r, cy],
        to: XY = [cx + s * r, cy];
      this.ev('down', from, 0.5, 2, 'mouse');
      for (let k = 1; k <= 8; k++) this.ev('move', [from[0] + ((to[0] - from[0]) * k) / 8, cy], 0.5, 2, 'mouse');
      this.ev('up', to, 0, 0, 'mouse');
      left -= step;
    }
  }
}

function record(): Engine {
  // as the page starts new work: the mannequin head, locks that follow it, fill between them
  const scene = defaultSurface(headOf(NEW_HEAD));
  const engine = new Engine({
    ...scene,
    settings: newWorkSettings(),
    camera: defaultCamera(VIEWPORT.width, VIEWPORT.height),
    style: newWorkStyle(),
  });
  const hand = new Hand((ev) => engine.handle(ev));
  /** Where the scalp point straight below (x, z) shows in the current view. */
  const scalpPixel = (x: number, z: number): XY | null => {
    const hit = scene.surface.raycast([x, 40, z], [0, -1, 0]);
    if (!hit) return null;
    const q = project(engine.camera, hit.point);
    return [q.x, q.y];
  };
  /** One round of implants: roots along a line of scalp points, each stroke falling and swaying. */
  const round = (a: XY, b: XY, n: number, fall: number, sway: (i: number) => number): void => {
    for (let i = 0; i < n; i++) {
      const at = scalpPixel(a[0] + ((b[0] - a[0]) * i) / (n - 1), a[1] + ((b[1] - a[1]) * i) / (n - 1));
      if (!at) continue;
      const [x, y] = at,
        dx = sway(i);
      hand.stroke(
        [
          [x, y],
          [x + dx * 0.35, y + fall * 0.3],
          [x + dx * 0.8, y + fall * 0.7],
          [x + dx, y + fall],
        ],
        0.9,
      );
    }
  };
  // front: a fringe swept to the sides from a parting, and the top combed the same way
  round([-5, 5], [5, 5], 9, 150, (i) => (i - 4) * 12);
  round([-4, 2], [4, 2], 5, 190, (i) => (i - 2) * 34);
  hand.turn(90);
  // the head's right side (seen from the right)
  round([6, 3], [6, -7], 6, 300, (i) => -10 + i * 5);
  round([3.5, 1], [3.5, -8], 5, 330, (i) => -6 + i * 4);
  hand.turn(90);
  // the back: long hair from the crown
  round([-6, -2], [6, -2], 7, 340, (i) => (i - 3) * 12);
  round([-6, -5.5], [6, -5.5], 7, 330, (i) => (i - 3) * 14);
  round([-5, -9], [5, -9], 6, 310, (i) => (i - 2.5) * 16);
  hand.turn(90);
  // the head's left side
  round([-6, -7], [-6, 3], 6, 300, (i) => 10 - i * 5);
  round([-3.5, -8], [-3.5, 1], 5, 330, (i) => 6 - i * 4);
  // on round to a three-quarter view of the face; the level back to 1, as the toolbar sets it,
  // so the hair shows opaque and the scalp outline is gone
  hand.turn(90 + PICTURE_YAW);
  engine.handle({ type: 'command', name: 'level', level: 1, t: (hand.t += 16) });
  return engine;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const engine = record();
  writeFileSync(OUT, stringifySessionLog(engine.sessionLog()));
  console.log(`wrote ${OUT}: ${engine.committed.clusters.length} clusters`);
}
