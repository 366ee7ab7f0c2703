// The bob of issue 10's "done when", drawn in the page with the pen (17 strokes, mirror and fill
// on, from the front, the side and the back), then pictured from the front, the side and the
// back: no bald scalp above the ears (pixels over the visible scalp differ from the bald head's)
// and the hair's lowest edge at the jaw. The session log is kept as test/fixtures/bob.session.json
// (rewritten with UPDATE_FIXTURES=1, or when missing) and must replay in Node to exactly the
// page's hairstyle; test/core/tools/bob.test.ts checks its coverage there.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { startHarness, type Harness } from './harness.ts';
import { cameraOf, cutAtHeight, implantLock, openToolPage, turnView } from './tools-page.ts';
import { settle } from './sketch-pen.ts';
import { BOB, BOB_VIEW, bobStartLog, EAR_TOP_Y, JAW_Y } from './tools-bob-plan.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { type Camera, defaultCamera, project } from '../src/core/view/camera.ts';
import { parseSessionLog, stringifySessionLog } from '../src/core/formats/session-log.ts';
import { replaySession } from '../src/core/open/replay.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';

const FIXTURE = resolve(import.meta.dirname, '../test/fixtures/bob.session.json');
const SHOTS = '/tmp/shots';
let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

type P2 = [number, number];
const base = defaultCamera(BOB_VIEW.width, BOB_VIEW.height);
/** The pictures' views, round the head at the page's distance. */
const VIEWS: Record<'front' | 'side' | 'back', Camera> = {
  front: base,
  side: { ...base, eye: [-62, 8, 0] },
  back: { ...base, eye: [0, 8, -62] },
};
/** Where the hair hangs beside the head at the jaw in each view (for the cm per px there). */
const BESIDE: Record<keyof typeof VIEWS, Vec3> = { front: [8, JAW_Y, 3], side: [-8, JAW_Y, -8], back: [8, JAW_Y, -8] };

/** Scalp points above the ears (weight >= 0.5) that a view sees, as pixels (one per pixel). */
function visibleScalp(cam: Camera): P2[] {
  const { surface, mesh } = defaultSurface('mannequin');
  const P = mesh.positions,
    W = mesh.scalp!;
  const seen = new Set<string>();
  const out: P2[] = [];
  for (let v = 0; v < W.length; v++) {
    if (W[v]! < 0.5 || P[3 * v + 1]! < EAR_TOP_Y) continue;
    const p: Vec3 = [P[3 * v]!, P[3 * v + 1]!, P[3 * v + 2]!];
    const d: Vec3 = [p[0] - cam.eye[0], p[1] - cam.eye[1], p[2] - cam.eye[2]];
    const len = Math.hypot(...d);
    const hit = surface.raycast(cam.eye, d);
    // seen: the first hit is this point, not at a grazing angle
    if (!hit || hit.distance < len - 0.05) continue;
    if (-(hit.normal[0] * d[0] + hit.normal[1] * d[1] + hit.normal[2] * d[2]) / len < 0.3) continue;
    const q = project(cam, p);
    const px: P2 = [Math.round(q.x), Math.round(q.y)];
    if (seen.has(`${px}`)) continue;
    seen.add(`${px}`);
    out.push(px);
  }
  return out;
}

it('a bob from 17 strokes with mirror and fill: full from every side, cut at the jaw, replays exactly', async () => {
  const tp = await openToolPage(h, bobStartLog());
  const page = tp.page;
  // the bald head from each view, to tell hair from scalp and background later
  await page.evaluate((views) => {
    const hs = (window as any).hairsketch;
    hs.bald = {};
    hs.view.render = hs.realRender;
    // the full hair and fresh shadows: while moving (a new hairstyle just shown) the view keeps
    // the last shadow maps, cast for the light of another view
    hs.view.setMoving(false);
    for (const [name, cam] of Object.entries(views)) {
      hs.view.setCamera(cam);
      hs.bald[name] = hs.view.readPixels().data;
    }
    hs.view.render = () => {};
  }, VIEWS);

  await page.keyboard.press('m');
  expect(await page.evaluate(() => (window as any).hairsketch.state().feedback.mirror)).toEqual({ axis: 'x', at: 0 });
  let strokes = 0;
  for (const step of BOB) {
    if ('turn' in step) {
      await turnView(tp, step.turn, BOB_VIEW);
      continue;
    }
    const cam = await cameraOf(page);
    strokes++;
    if ('implant' in step) await implantLock(tp, cam, step.implant);
    else await cutAtHeight(tp, cam, step.cut.y, step.cut.leftToRight);
  }
  expect(strokes).toBeLessThanOrEqual(30);
  const done: Hairstyle = await tp.style();
  expect(done.fill).toEqual({ on: true, density: 0.15 });
  // mirror made the other side: every lock off the mid-plane has a twin
  expect(done.clusters.length).toBeGreaterThanOrEqual(26);

  // a full fill build runs on a worker and frames are drawn in the background: wait until the
  // view holds the finished hair (two animation frames are not enough on a loaded machine)
  await settle(page);
  await page.addStyleTag({ content: '#app > :not(#view) { display: none !important; }' });
  for (const [name, cam] of Object.entries(VIEWS) as [keyof typeof VIEWS, Camera][]) {
    const scalp = visibleScalp(cam);
    const stats = await page.evaluate(
      ([name, cam, scalp]) => {
        const hs = (window as any).hairsketch;
        hs.view.render = hs.realRender;
        hs.view.setMoving(false); // the full hair, not the level of detail drawn while moving
        hs.view.setCamera(cam);
        const { width, height, data } = hs.view.readPixels();
        hs.view.render = () => {};
        const bald: Uint8Array = hs.bald[name];
        const diff = (i: number): number =>
          Math.abs(data[i] - bald[i]) + Math.abs(data[i + 1] - bald[i + 1]) + Math.abs(data[i + 2] - bald[i + 2]);
        // scalp pixels the hair covers: they look different from the bald head there
        let covered = 0;
        for (const [x, y] of scalp) if (diff((y * width + x) * 4) > 48) covered++;
        // hair against the background: the lowest row with some of it (shadows fall only on the head)
        const bg = [bald[0], bald[1], bald[2]];
        let lowest = -1;
        for (let y = height - 1; y >= 0 && lowest < 0; y--) {
          let n = 0;
          for (let x = 0; x < width; x++) {
            const i = (y * width + x) * 4;
            const onBg =
              Math.abs(bald[i] - bg[0]!) + Math.abs(bald[i + 1] - bg[1]!) + Math.abs(bald[i + 2] - bg[2]!) < 6;
            if (onBg && diff(i) > 48) n++;
          }
          if (n >= 4) lowest = y;
        }
        return { covered: covered / scalp.length, lowest };
      },
      [name, cam, scalp] as const,
    );
    await page.locator('#view').screenshot({ path: `${SHOTS}/bob-${name}.png` });
    const beside = project(cam, BESIDE[name]);
    const pxPerCm = beside.y - project(cam, [BESIDE[name][0], JAW_Y + 1, BESIDE[name][2]]).y;
    const edgeCm = JAW_Y - (stats.lowest - beside.y) / pxPerCm;
    console.log(
      `bob ${name}: ${scalp.length} scalp pixels, ${(100 * stats.covered).toFixed(1)}% covered; lowest edge y = ${edgeCm.toFixed(2)} cm`,
    );
    expect(scalp.length).toBeGreaterThan(500);
    expect(stats.covered, `${name}: scalp above the ears covered`).toBeGreaterThanOrEqual(0.97);
    expect(Math.abs(edgeCm - JAW_Y), `${name}: the cut line at the jaw`).toBeLessThan(1.5);
  }

  const log = parseSessionLog(await tp.log());
  writeFileSync(`${SHOTS}/bob.session.json`, stringifySessionLog(log));
  const node = replaySession(log);
  expect(JSON.stringify(node.committed)).toBe(JSON.stringify(done));
  if (process.env.UPDATE_FIXTURES === '1' || !existsSync(FIXTURE)) writeFileSync(FIXTURE, stringifySessionLog(log));
}, 1_500_000);
