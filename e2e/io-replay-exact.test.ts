// A session recorded in the page on a loaded mesh (the ICT head) replays in Node to the same
// hairstyle, byte for byte: every Math function whose last bit differs between Chromium and
// Node, and whose result reaches the hairstyle, has an exact-arithmetic stand-in (math/exact.ts),
// switched on by the log's `meshMath: 2` setting. Skips where ../shared is absent.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { buildSurface } from '../src/core/surface/built-surface.ts';
import { replaySession } from '../src/core/open/replay.ts';
import { startHarness, type Harness } from './harness.ts';
import { implantAt } from './sketch-pen.ts';

const HEADS = resolve(import.meta.dirname, '..', '..', 'shared', 'fixtures', 'heads');
if (!existsSync(HEADS)) console.warn(`io-replay-exact: skipped, no ${HEADS}`);

let h: Harness;
beforeAll(async () => {
  if (existsSync(HEADS)) h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** The distinct Math.acos and Math.cbrt calls `run` makes (name, arguments, Node's answer). */
function recordMath(run: () => void): { fn: 'acos' | 'cbrt'; args: number[]; out: number }[] {
  const seen = new Map<string, { fn: 'acos' | 'cbrt'; args: number[]; out: number }>();
  const saved = { acos: Math.acos, cbrt: Math.cbrt };
  for (const fn of ['acos', 'cbrt'] as const)
    Math[fn] = (x: number) => {
      const out = saved[fn](x);
      seen.set(`${fn}(${x})`, { fn, args: [x], out });
      return out;
    };
  try {
    run();
  } finally {
    Object.assign(Math, saved);
  }
  return [...seen.values()];
}

describe.skipIf(!existsSync(HEADS))('exact replay on the ICT head', () => {
  it('the page log replays in Node to the same hairstyle JSON, byte for byte', async () => {
    const file = 'ict-facekit-head.obj';
    const page = await h.newPage('/', { width: 960, height: 720 });
    page.on('dialog', (d) => void d.accept());
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
    await page.evaluate(
      async ({ name, b64 }) => {
        const bin = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const dt = new DataTransfer();
        dt.items.add(new File([bin], name));
        dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      },
      { name: file, b64: readFileSync(resolve(HEADS, file)).toString('base64') },
    );
    await page.waitForFunction((n) => (window as any).hairsketch.files.message?.text.startsWith(n), file, {
      timeout: 60_000,
    });
    const top = await page.evaluate(() => {
      const cam = (window as any).hairsketch.state().camera;
      return [cam.target[0], cam.target[1] + 200, cam.target[2]] as [number, number, number];
    });
    for (const [dx, dz, drag] of [
      [0, 0, [0, 140]],
      [-4, 1, [-70, 120]],
      [4, 1, [70, 120]],
      [-2, -3, [-30, 150]],
      [2, -3, [30, 150]],
      [-6, -1, [-90, 60]],
    ] as const)
      await implantAt(page, [top[0] + dx, top[1], top[2] + dz], drag as unknown as [number, number]);
    const log = await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog()));
    const inPage = await page.evaluate(() => JSON.stringify((window as any).hairsketch.state().style));
    const parsed = parseSessionLog(log);
    const engine = replaySession(parsed);
    const inNode = JSON.stringify(engine.committed);
    // Why the setting is needed: the engines' own acos and cbrt, on this mesh's field, answer
    // differently in Chromium and Node (so a field built with them differs between the two).
    const calls = recordMath(() => buildSurface(engine.embedded!.mesh, false));
    let differ = 0;
    for (let i = 0; i < calls.length; i += 20_000) {
      const part = calls.slice(i, i + 20_000);
      const outs: number[] = await page.evaluate(
        (cs) => cs.map(({ fn, args }) => (Math as any)[fn](...args)),
        part.map(({ fn, args }) => ({ fn, args })),
      );
      part.forEach((c, k) => {
        if (!Object.is(outs[k], c.out)) differ++;
      });
    }
    console.log(`ICT field: ${differ} of ${calls.length} acos/cbrt calls round differently in Chromium`);
    expect(differ).toBeGreaterThan(0);
    expect(parsed.settings.meshMath).toBe(2);
    expect(JSON.parse(inNode).clusters.length).toBeGreaterThanOrEqual(4);
    expect(inNode).toBe(inPage);
    await page.close();
  }, 900_000);
});
