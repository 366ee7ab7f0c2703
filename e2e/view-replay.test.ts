// Turning and zooming the view in the page, then replaying the page's log in Node, gives the
// same camera to the last bit (settings.trackball 3: turns and the wheel's zoom factor from
// + - * / and sqrt only), so hair drawn after a zoom lands on the same bytes too.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { startHarness, type Harness } from './harness.ts';
import { pen } from './sketch-pen.ts';
import { replay } from '../src/core/open/replay.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

it('wheel zooms and view turns in the page replay in Node to the same camera, bit for bit', async () => {
  const page = await h.newPage('/', { width: 640, height: 480 });
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
  const p = await pen(page);
  await page.mouse.move(320, 240);
  for (const [i, d] of [120, -53, 240, -97, 31, 500, -333].entries()) {
    await page.mouse.wheel(0, d);
    if (i % 2) await p.rightDrag([250, 240], [330 + 10 * i, 200], 6);
  }
  await page.waitForFunction(() => (window as any).hairsketch.sessionLog().events.some((e: any) => e.type === 'wheel'));
  const log = parseSessionLog(
    JSON.parse(await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog()))),
  );
  expect(log.settings.trackball).toBe(3);
  const wheels = log.events.filter((e) => e.type === 'wheel');
  expect(wheels.length).toBeGreaterThanOrEqual(7);
  const inPage = await page.evaluate(() => JSON.stringify((window as any).hairsketch.state().camera));
  const inNode = JSON.stringify(replay(log, defaultSurface('first')).camera);
  expect(inNode).toBe(inPage);
  // and the wheel's zoom factors themselves: the page's exactExp gives Node's bits
  const xs = wheels.map((w) => Math.max(-500, Math.min(500, w.deltaY)) * 0.0015);
  const { exactExp } = await import('../src/core/math/exact.ts');
  // (as text: the test runner would rewrite a dynamic import in a function)
  const pageExp: number[] = await page.evaluate(
    `import('/src/core/math/exact.ts').then((m) => ${JSON.stringify(xs)}.map((x) => m.exactExp(x)))`,
  );
  expect(pageExp).toEqual(xs.map((x) => exactExp(x)));
}, 600_000);
