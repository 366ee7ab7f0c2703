// Issue 11 in the page, each with a screenshot to look at (out/issue11-*.png): a hairline stamped
// with copies, a clumped ponytail tail, an oblique strand cut, and a comb from the front seen
// from the side. Strokes go through the page with the new work's settings; the model is read
// back and checked in Node, and each page log replays in Node to the page's hairstyle.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { startHarness, type Harness } from './harness.ts';
import { FORCE, openToolPage, type ToolPage } from './tools-page.ts';
import { camera, startingLog, startingStyle } from './tools-scene.ts';
import { makeCluster, type Cluster } from '../src/core/hair/cluster.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import { parseSessionLog, type SessionLog } from '../src/core/formats/session-log.ts';
import { addScaled, normalize, sub, type Vec3 } from '../src/core/math/vec3.ts';
import { generateClusterStrands } from '../src/core/strands/generate.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { project, type Camera } from '../src/core/view/camera.ts';
import { line, zigzag } from '../test/support/tools-fixtures.ts';
import { replay } from '../src/core/open/replay.ts';

const OUT = resolve(import.meta.dirname, '../out');
const { surface, field } = defaultSurface('first');
let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync(OUT, { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

/** The new work's settings (src/app/new-work.ts), as a log records them. */
const NEW_SETTINGS = {
  level: 1,
  eraser: false,
  activeColour: [0.16, 0.1, 0.06],
  followHead: true,
  comb: { falloff: 0.5 },
  strandCuts: true,
  recognizer: 2,
  picking: 2,
} as const;
const newWorkLog = (style: Hairstyle, cam: Camera = camera): SessionLog => ({
  ...startingLog(style),
  camera: cam,
  settings: { ...NEW_SETTINGS, activeColour: [...NEW_SETTINGS.activeColour] },
});
const px = (p: Vec3, cam: Camera = camera): [number, number] => {
  const q = project(cam, p);
  return [q.x, q.y];
};
const fromHead = (p: Vec3) => field.distance(p[0], p[1], p[2]);

/** The tool page, with room for software-rendered screenshots on a busy machine. */
async function open(log: SessionLog): Promise<ToolPage> {
  const tp = await openToolPage(h, log);
  tp.page.setDefaultTimeout(180_000);
  return tp;
}

async function replaysExactly(tp: ToolPage): Promise<void> {
  const node = replay(parseSessionLog(await tp.log()), defaultSurface('first'));
  expect(JSON.parse(JSON.stringify(node.committed))).toEqual(await tp.style());
}

describe('issue 11 in the page', () => {
  it('a hairline stamped with copies: an eraser tap on the fringe, then a drag along the forehead', async () => {
    const start = startingStyle();
    const tp = await open(newWorkLog(start));
    const fringe = start.clusters.find((c) => c.id === 4)!;
    const [x, y] = px(fringe.points[3]!);
    // along the hairline, from the fringe's root to the right temple, curved as a hairline is
    const path: [number, number][] = [];
    for (let i = 0; i <= 40; i++) path.push([x + 2 * i, y + 35 * Math.sin((Math.PI * i) / 40)]);
    await tapThenDrag(tp, path, FORCE[1]);
    expect((await tp.lastStroke())?.tool).toBe('copy');
    const after: Hairstyle = await tp.style();
    const copies = after.clusters.filter((c) => !start.clusters.some((s) => s.id === c.id));
    expect(copies.length).toBeGreaterThanOrEqual(4);
    for (const c of copies) {
      expect(surface.closestPoint(c.points[0]!).distance).toBeLessThan(1e-3);
      expect(c.density).toBe(fringe.density);
      expect(c.seed).not.toBe(fringe.seed);
    }
    await tp.shot(`${OUT}/issue11-hairline.png`);
    // a copy turns its curve with sin, cos and atan2, whose last bit Chromium and Node may differ in
    const node = replay(parseSessionLog(await tp.log()), defaultSurface('first')).committed;
    expect(node.clusters.map((c) => c.id)).toEqual(after.clusters.map((c) => c.id));
    node.clusters.forEach((c, i) => {
      const d = after.clusters[i]!;
      expect(c.points.length).toBe(d.points.length);
      c.points.forEach((p, k) => {
        for (let j = 0; j < 3; j++) expect(Math.abs(p[j]! - d.points[k]![j]!)).toBeLessThan(1e-9);
      });
      expect({ ...c, points: 0, rootNormal: 0 }).toEqual({ ...d, points: 0, rootNormal: 0 });
    });
  });

  it('a clumped ponytail tail: an eraser scribble over the tails at level 2 gathers them into one bundle', async () => {
    const fixture = JSON.parse(
      readFileSync(resolve(import.meta.dirname, '../test/fixtures/ponytail.session.json'), 'utf8'),
    );
    const tp = await open(fixture);
    const tails: Hairstyle = await tp.style();
    // the scribble over the middle of the tails, wide as the bundle
    const mids = tails.clusters.map((c) => px(c.points[c.points.length - 3]!));
    const cx = mids.reduce((s, p) => s + p[0], 0) / mids.length,
      cy = mids.reduce((s, p) => s + p[1], 0) / mids.length;
    await tp.eraser(zigzag(cx, cy - 20, 40, 8, 5), FORCE[2]);
    expect((await tp.lastStroke())?.tool).toBe('clump');
    const clumped: Hairstyle = await tp.style();
    const gathered = clumped.clusters.filter((c) => (c.clump ?? 0) > 0.5);
    expect(gathered.length).toBeGreaterThanOrEqual(2);
    // at the tip a clumped lock's strands lie well within its radius of the curve
    for (const c of gathered) expect(tipSpread(c) / tipSpread({ ...c, clump: undefined })).toBeLessThan(0.4);
    await tp.shot(`${OUT}/issue11-ponytail-clump.png`);
    await replaysExactly(tp);
  });

  it('an oblique strand cut across the two locks on the right gives an oblique edge', async () => {
    const start = startingStyle();
    const tp = await open(newWorkLog(start));
    const c1 = start.clusters.find((c) => c.id === 1)!;
    const [x, y] = px(c1.points[7]!);
    const from: [number, number] = [x - 40, y - 30],
      to: [number, number] = [x + 40, y + 30];
    await tp.eraser(line(from, to, 30), FORCE[2]);
    expect((await tp.lastStroke())?.tool).toBe('cut');
    const cut: Hairstyle = await tp.style();
    const a = cut.clusters.find((c) => c.id === 1)!;
    expect(a.strandLengths).toBeDefined();
    // every cut strand's tip lies on the stroke in the image: the edge runs along it, obliquely
    const g = generateClusterStrands(a, field);
    const n = g.pointsPerStrand;
    let onStroke = 0;
    for (let s = 0; s < g.strandCount; s++) {
      if ((a.strandLengths![s] ?? 1) === 1) continue;
      const o = (s * n + n - 1) * 3;
      const [tx, ty] = px([g.positions[o]!, g.positions[o + 1]!, g.positions[o + 2]!]);
      const t = ((tx - from[0]) * (to[0] - from[0]) + (ty - from[1]) * (to[1] - from[1])) / (80 * 80 + 60 * 60);
      const d = Math.hypot(tx - from[0] - t * 80, ty - from[1] - t * 60);
      expect(d).toBeLessThan(3);
      onStroke++;
    }
    expect(onStroke).toBeGreaterThan(g.strandCount / 2);
    await tp.shot(`${OUT}/issue11-oblique-cut.png`);
    await replaysExactly(tp);
    // close up, from the front, where the stroke crossed
    const at = c1.points[7]!;
    const near: Camera = { ...camera, eye: [at[0], at[1], at[2] + 22], target: at };
    await tp.load(newWorkLog(cut, near));
    await tp.shot(`${OUT}/issue11-oblique-cut-close.png`);
  });

  it('a comb from the front over hair on the crown: seen from the side, it stays on the head', async () => {
    const crown = [-3, 0, 3].map((x, i) => lying(10 + i, x, 3, [x * 0.1, 0, 1]));
    const start: Hairstyle = { surface: { kind: 'default-head' }, clusters: crown, nextId: 13 };
    const tp = await open(newWorkLog(start));
    for (const c of crown) {
      const [x, y] = px(c.points[2]!);
      await tp.pen.stroke(line([x, y], [x + 70, y + 40], 12), FORCE[1], 6);
    }
    const combed: Hairstyle = await tp.style();
    let moved = 0;
    for (const c of combed.clusters) {
      if (c === crown.find((k) => k.id === c.id)) continue;
      moved++;
      for (const p of c.points) expect(fromHead(p)).toBeLessThanOrEqual(2.5);
    }
    expect(moved).toBe(3);
    await tp.shot(`${OUT}/issue11-comb-front.png`);
    await replaysExactly(tp);
    // the same hairstyle from the right side
    const side: Camera = { ...camera, eye: [62, 8, 0], target: [0, 6, 0] };
    await tp.load(newWorkLog(combed, side));
    await tp.shot(`${OUT}/issue11-comb-side.png`);
  });

  it("the comb's falloff from C and the Comb button: shown, recorded, and the combs after it replay exactly", async () => {
    const locks = [-3, 3].map((x, i) => lying(20 + i, x, 3, [x * 0.1, 0, 1]));
    const tp = await open(newWorkLog({ surface: { kind: 'default-head' }, clusters: locks, nextId: 22 }));
    const page = tp.page;
    const label = () => page.locator('#btn-comb').textContent();
    const status = () => page.locator('#status').textContent();
    expect(await label()).toBe('Comb: tips more');
    await page.keyboard.press('c');
    await expect.poll(label).toBe('Comb: tips only');
    expect(await status()).toContain('comb tips only');
    const comb = async (c: Cluster) => {
      const [x, y] = px(c.points[2]!);
      await tp.pen.stroke(line([x, y], [x + 70, y + 40], 12), FORCE[1], 6);
      expect(await tp.lastStroke()).toMatchObject({ tool: 'comb', changed: true });
    };
    await comb(locks[0]!);
    await page.locator('#btn-comb').click();
    await expect.poll(label).toBe('Comb: even');
    expect(await status()).toContain('comb even');
    await comb(locks[1]!);
    const log = await tp.log();
    const choices = log.events.filter((e) => e.type === 'command' && e.name === 'comb');
    expect(choices.map((e) => (e as { falloff?: number }).falloff)).toEqual([1, 0]);
    await replaysExactly(tp);
  });
});

/**
 * An eraser tap at the path's start, then at once an eraser drag along it, in one page task (two
 * round trips can leave more than the tap-then-drag window between them on a busy machine).
 */
async function tapThenDrag(tp: ToolPage, path: readonly [number, number][], pressure: number): Promise<void> {
  await tp.page.evaluate(
    async ({ path, pressure }) => {
      const view = document.getElementById('view')!;
      const fire = (type: string, x: number, y: number, buttons: number, button: number) =>
        view.dispatchEvent(
          new PointerEvent(type, {
            pointerId: 9,
            pointerType: 'pen',
            isPrimary: true,
            clientX: x,
            clientY: y,
            buttons,
            button,
            pressure: buttons ? pressure : 0,
            bubbles: true,
            cancelable: true,
            composed: true,
          }),
        );
      const [x0, y0] = path[0]!;
      fire('pointerdown', x0, y0, 32, 5);
      await new Promise((r) => setTimeout(r, 30));
      fire('pointerup', x0, y0, 0, 5);
      await new Promise((r) => setTimeout(r, 30));
      fire('pointerdown', x0, y0, 32, 5);
      for (let i = 1; i < path.length; i++) {
        fire('pointermove', path[i]![0], path[i]![1], 32, -1);
        if (i % 4 === 0) await new Promise((r) => setTimeout(r, 4));
      }
      const [xe, ye] = path[path.length - 1]!;
      fire('pointerup', xe, ye, 0, 5);
    },
    { path: path.map((q) => [q[0], q[1]] as [number, number]), pressure },
  );
}

/** A cluster rooted on the crown at (x, z), lying over the head towards `dir` 0.5 cm above it. */
function lying(id: number, x: number, z: number, dir: Vec3, segments = 8): Cluster {
  const hit = surface.raycast([x, 60, z], [0, -1, 0])!;
  const pts: Vec3[] = [hit.point];
  const g = [0, 0, 0];
  for (let k = 0; k < segments; k++) {
    const a = pts[k]!;
    let q = addScaled(a, normalize(dir), 2);
    for (let i = 0; i < 4; i++) {
      const d = field.gradient(q[0], q[1], q[2], g);
      q = addScaled(q, [g[0]!, g[1]!, g[2]!], 0.5 - d);
      q = addScaled(a, normalize(sub(q, a)), 2);
    }
    pts.push(q);
  }
  return makeCluster({ id, points: pts, rootNormal: hit.normal, density: 0.4 });
}

/** Mean distance of a cluster's strand tips from its curve's end (cm). */
function tipSpread(c: Cluster): number {
  const g = generateClusterStrands(c, field);
  const n = g.pointsPerStrand;
  const e = c.points[n - 1]!;
  let sum = 0;
  for (let s = 0; s < g.strandCount; s++) {
    const o = (s * n + n - 1) * 3;
    sum += Math.hypot(g.positions[o]! - e[0], g.positions[o + 1]! - e[1], g.positions[o + 2]! - e[2]);
  }
  return sum / g.strandCount;
}
