// Fill that keeps the style (issue 21), in the page: each scene of fill-scenes-plan.ts drawn with
// the pen in a new page session with fill on, then every strand the page shows (the ones the
// exports write) measured in the page against its own distance field, and pictured from the
// front, the side and the back. No strand has a segment over 2.5 cm or a point more than 0.1 cm
// inside the head; fill below a cut line ends within 1 cm of it; the mohawk stays a crest; fill
// beside the ponytail's pinned locks goes through the pin.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync, writeFileSync } from 'node:fs';
import { startHarness, type Harness } from './harness.ts';
import { cameraOf, cutAtHeight, implantLock, openToolPage, type ToolPage, turnView } from './tools-page.ts';
import { settle } from './sketch-pen.ts';
import { type Scene, type SceneStep, SCENES } from './fill-scenes-plan.ts';
import { newWorkSettings } from '../src/core/engine/new-work.ts';
import { DEFAULT_COLOUR } from '../src/core/hair/cluster.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import { NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { NEW_FILL } from '../src/core/profile/profile.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { SESSION_FORMAT, SESSION_VERSION, type SessionLog } from '../src/core/formats/session-log.ts';
import { type Camera, defaultCamera, project } from '../src/core/view/camera.ts';

const SHOTS = '/tmp/shots/fill';
const VIEW = { width: 640, height: 480 };
/** Fill density in the browser: 0.15 of the default 0.5 keeps SwiftShader frames short. */
const DENSITY = 0.15;
const base = defaultCamera(VIEW.width, VIEW.height);
const VIEWS: Record<'front' | 'side' | 'back', Camera> = {
  front: base,
  side: { ...base, eye: [-62, 8, 0] },
  back: { ...base, eye: [0, 8, -62] },
};

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

/** A new page session: new work's settings and bald mannequin with fill on (at the test's density). */
function newSession(): SessionLog {
  return {
    format: SESSION_FORMAT,
    version: SESSION_VERSION,
    viewport: VIEW,
    camera: base,
    settings: newWorkSettings({ activeColour: [...DEFAULT_COLOUR] as [number, number, number] }),
    style: { surface: NEW_HEAD, clusters: [], nextId: 1, fill: { ...NEW_FILL, density: DENSITY } },
    events: [],
  };
}

type P2 = [number, number];

/** Plays one step of a scene with the pen, as a person would. */
async function play(tp: ToolPage, step: SceneStep): Promise<void> {
  if ('turn' in step) return turnView(tp, step.turn, VIEW);
  const cam = await cameraOf(tp.page);
  if ('implant' in step) return implantLock(tp, cam, step.implant);
  if ('cut' in step) return cutAtHeight(tp, cam, step.cut.y, step.cut.leftToRight);
  const px = (p: Vec3): P2 => {
    const q = project(cam, p);
    return [q.x, q.y];
  };
  const style: Hairstyle = await tp.style();
  if ('lengthen' in step) {
    // the cluster end nearest the point on screen; none near it: every lock is lengthened already
    const at = px(step.lengthen.from);
    const ends = style.clusters.map((c) => px(c.points[c.points.length - 1]!));
    const best = ends.reduce(
      (b, e) => (Math.hypot(e[0] - at[0], e[1] - at[1]) < Math.hypot(b[0] - at[0], b[1] - at[1]) ? e : b),
      [Infinity, Infinity] as P2,
    );
    if (Math.hypot(best[0] - at[0], best[1] - at[1]) > 30) return;
    await tp.pen.stroke([best, ...step.lengthen.through.map(px)], 0.2, 6);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'lengthen', level: 1, changed: true });
    return;
  }
  if ('pin' in step) {
    const [x, y] = px(step.pin);
    await tp.doubleTap(x, y, 0.5);
    expect(await tp.lastStroke()).toMatchObject({ tool: 'hairpin', changed: true });
    return;
  }
  await tp.pen.stroke(step.comb.through.map(px), step.comb.level === 1 ? 0.2 : 0.5, 6);
  expect(await tp.lastStroke()).toMatchObject({ tool: 'comb', changed: true });
}

/** What the page shows, measured strand by strand in the page against its distance field. */
interface Measure {
  strands: number;
  fillStrands: number;
  /** Strands with a segment over 2.5 cm, or a point more than 0.1 cm inside the head. */
  longSegments: number;
  inside: number;
  worstSegment: number;
  deepest: number;
  /** The lowest point of any fill strand, and of any cluster strand (where a cut left the locks), cm. */
  fillLowest: number;
  clusterLowest: number;
  /** Strands rising 8 cm or more above their root, rooted more than 3 cm off the mid-line. */
  tallOffMid: number;
  /** Fill strands rooted within 3 cm of a pinned lock that pass farther than 1.5 cm from its pin. */
  pinned: number;
  missPin: number;
}

async function measure(tp: ToolPage): Promise<Measure> {
  return tp.page.evaluate(() => {
    const hs = (window as any).hairsketch;
    const field = hs.engine.field;
    const style = hs.state().style;
    const { byCluster, fill } = hs.strands();
    const pins: { root: number[]; pin: number[] }[] = [];
    for (const c of style.clusters) if (c.pins.length) pins.push({ root: c.points[0], pin: c.points[c.pins[0]] });
    const m = {
      strands: 0,
      fillStrands: 0,
      longSegments: 0,
      inside: 0,
      worstSegment: 0,
      deepest: 0,
      fillLowest: Infinity,
      clusterLowest: Infinity,
      tallOffMid: 0,
      pinned: 0,
      missPin: 0,
    };
    const look = (g: { strandCount: number; pointsPerStrand: number; positions: Float32Array }, isFill: boolean) => {
      const n = g.pointsPerStrand,
        P = g.positions;
      for (let s = 0; s < g.strandCount; s++) {
        const o = s * n * 3;
        let seg = 0,
          deep = 0,
          top = -Infinity,
          low = Infinity;
        for (let k = 0; k < n; k++) {
          const x = P[o + 3 * k]!,
            y = P[o + 3 * k + 1]!,
            z = P[o + 3 * k + 2]!;
          if (k > 0)
            seg = Math.max(seg, Math.hypot(x - P[o + 3 * k - 3]!, y - P[o + 3 * k - 2]!, z - P[o + 3 * k - 1]!));
          // the root lies on the head: only the points after it must stay out
          if (k > 0) deep = Math.max(deep, -field.distance(x, y, z));
          top = Math.max(top, y);
          low = Math.min(low, y);
        }
        m.strands++;
        if (seg > 2.5) m.longSegments++;
        if (deep > 0.1) m.inside++;
        m.worstSegment = Math.max(m.worstSegment, seg);
        m.deepest = Math.max(m.deepest, deep);
        const rx = P[o]!,
          ry = P[o + 1]!,
          rz = P[o + 2]!;
        if (top - ry >= 8 && Math.abs(rx) > 3) m.tallOffMid++;
        if (!isFill) {
          m.clusterLowest = Math.min(m.clusterLowest, low);
          continue;
        }
        m.fillStrands++;
        m.fillLowest = Math.min(m.fillLowest, low);
        // the pinned lock rooted nearest (within 3 cm): the strand passes by its pin
        let near: { root: number[]; pin: number[] } | null = null,
          nd = 3;
        for (const q of pins) {
          const d = Math.hypot(q.root[0]! - rx, q.root[1]! - ry, q.root[2]! - rz);
          if (d <= nd) {
            nd = d;
            near = q;
          }
        }
        if (!near) continue;
        m.pinned++;
        let closest = Infinity;
        for (let k = 0; k < n; k++)
          closest = Math.min(
            closest,
            Math.hypot(
              P[o + 3 * k]! - near.pin[0]!,
              P[o + 3 * k + 1]! - near.pin[1]!,
              P[o + 3 * k + 2]! - near.pin[2]!,
            ),
          );
        if (closest > 1.5) m.missPin++;
      }
    };
    for (const g of byCluster.values()) look(g, false);
    for (const g of fill.values()) look(g, true);
    return m;
  });
}

async function pictures(tp: ToolPage, name: string): Promise<void> {
  const page = tp.page;
  for (const [view, cam] of Object.entries(VIEWS)) {
    await page.evaluate((c) => {
      const hs = (window as any).hairsketch;
      hs.view.render = hs.realRender;
      hs.view.setMoving(false); // the full hair and fresh shadows
      hs.view.setCamera(c);
      hs.view.render();
      hs.view.render = () => {};
    }, cam);
    // a full frame of a few tens of thousands of strands takes SwiftShader a while on a busy machine
    await page.locator('#view').screenshot({ path: `${SHOTS}/${name}-${view}.png`, timeout: 240_000 });
  }
}

describe('fill that keeps the style, drawn in the page', () => {
  for (const scene of SCENES as readonly Scene[])
    it(`${scene.name}: no long segment, nothing inside the head${scene.cutY !== undefined ? ', fill ends at the cut' : ''}`, async () => {
      const tp = await openToolPage(h, newSession());
      await tp.page.addStyleTag({ content: '#app > :not(#view) { display: none !important; }' });
      if (scene.mirror) await tp.page.keyboard.press('m');
      for (const step of scene.steps) await play(tp, step);
      const style: Hairstyle = await tp.style();
      expect(style.fill?.on).toBe(true);
      // the fill build runs on a worker: wait until the view holds the finished hair
      await settle(tp.page);
      const m = await measure(tp);
      console.log(`fill ${scene.name}: ${style.clusters.length} clusters, ${JSON.stringify(m)}`);
      // the session as a person would save it: other checks (Blender's render) replay it
      writeFileSync(
        `${SHOTS}/${scene.name}.session.json`,
        JSON.stringify(await tp.page.evaluate(() => (window as any).hairsketch.sessionLog())),
      );
      await pictures(tp, scene.name);
      expect(m.fillStrands).toBeGreaterThan(500);
      expect(m.longSegments, `strands with a segment over 2.5 cm (worst ${m.worstSegment.toFixed(2)})`).toBe(0);
      expect(m.inside, `strands more than 0.1 cm inside the head (deepest ${m.deepest.toFixed(2)})`).toBe(0);
      // the cut line is where the cut left the locks (a screen stroke: a little lower on hair
      // nearer the eye); fill below it ends within 1 cm of it
      if (scene.cutY !== undefined) {
        expect(m.clusterLowest).toBeLessThan(scene.cutY + 1);
        expect(m.fillLowest).toBeGreaterThanOrEqual(m.clusterLowest - 1);
      }
      if (scene.name === 'mohawk') expect(m.tallOffMid).toBe(0);
      if (scene.name === 'ponytail') {
        expect(m.pinned).toBeGreaterThan(50);
        expect(m.missPin).toBe(0);
      }
      await tp.page.close();
    }, 900_000);
});
