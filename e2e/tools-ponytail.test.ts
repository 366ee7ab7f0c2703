// A ponytail built in the page with the pen: implant four clusters, comb them together, pin
// each where they meet (double taps), comb the tails. The session log is kept as
// test/fixtures/ponytail.session.json (rewritten with UPDATE_FIXTURES=1, or when missing), and
// must replay in Node to exactly the page's hairstyle.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { startHarness, type Harness } from './harness.ts';
import { openToolPage } from './tools-page.ts';
import { camera, startingLog } from './tools-scene.ts';
import { GATHERING, IMPLANTS, TAILS, TAIL_END, pinTaps, type Pt } from './tools-ponytail-plan.ts';
import { emptyHairstyle, type Hairstyle } from '../src/core/hair/hairstyle.ts';
import { project } from '../src/core/view/camera.ts';
import { parseSessionLog, stringifySessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { tipSpread } from '../test/support/ponytail-check.ts';
import { replay } from '../src/core/open/replay.ts';

const FIXTURE = resolve(import.meta.dirname, '../test/fixtures/ponytail.session.json');
let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync('/tmp/shots', { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

const px = (p: readonly [number, number, number]): Pt => {
  const q = project(camera, p);
  return [q.x, q.y];
};

it('a ponytail: combed together, pinned, tails combed; the pinned parts hold and the log replays exactly', async () => {
  const tp = await openToolPage(h, startingLog(emptyHairstyle()));
  for (const s of IMPLANTS) await tp.pen.stroke(s.points, s.force, 6);
  const implanted: Hairstyle = await tp.style();
  expect(implanted.clusters.length).toBe(4);
  for (let k = 0; k < 3; k++) for (const s of GATHERING) await tp.pen.stroke(s.points, s.force, 6);
  for (const t of pinTaps((await tp.style()).clusters, px)) await tp.doubleTap(t.at[0], t.at[1], 0.2);
  const pinned: Hairstyle = await tp.style();
  expect(pinned.clusters.map((c) => c.pins.length)).toEqual([1, 1, 1, 1]);
  // comb each tail, below its pin, towards one point under the band, then all on the ray at level 2
  for (let k = 0; k < 2; k++)
    for (const c of pinned.clusters) {
      const [x, y] = px(c.points[Math.min(c.points.length - 1, c.pins[0]! + 1)]!);
      await tp.pen.stroke([[x, y], [(x + TAIL_END[0]) / 2, (y + TAIL_END[1]) / 2], TAIL_END], 0.2, 6);
    }
  await tp.pen.stroke(TAILS.points, TAILS.force, 6);
  const done: Hairstyle = await tp.style();
  await tp.shot('/tmp/shots/ponytail.png');
  for (const c of done.clusters) {
    const before = pinned.clusters.find((b) => b.id === c.id)!;
    expect(c.pins).toEqual(before.pins);
    expect(c.points.slice(0, c.pins[0]! + 1)).toEqual(before.points.slice(0, c.pins[0]! + 1));
  }
  expect(
    done.clusters.some(
      (c, i) => c !== pinned.clusters[i] && JSON.stringify(c.points) !== JSON.stringify(pinned.clusters[i]!.points),
    ),
  ).toBe(true);
  // the tips end up within half of the spread they had when implanted
  expect(tipSpread(pinned)).toBeLessThan(0.5 * tipSpread(implanted));
  expect(tipSpread(done)).toBeLessThan(0.5 * tipSpread(implanted));

  const log = parseSessionLog(await tp.log());
  const node = replay(log, defaultSurface('first'));
  expect(JSON.parse(JSON.stringify(node.committed))).toEqual(done);
  if (process.env.UPDATE_FIXTURES === '1' || !existsSync(FIXTURE)) writeFileSync(FIXTURE, stringifySessionLog(log));
});
