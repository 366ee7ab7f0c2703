// The page builds a full fill on two threads (this one and a Web Worker) and shows the same
// strands the command line makes in Node: the README picture's session, fill on.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { parseSessionLog } from '../src/core/io/session.ts';
import { logScene, replaySession } from '../src/core/io/session-scene.ts';
import { generateFill } from '../src/core/strands/fill-cache.ts';
import { startHarness, type Harness } from './harness.ts';
import { settle } from './sketch-pen.ts';

interface Hs {
  ready: boolean;
  load(log: unknown): void;
  fillPending(): boolean;
  strands(): { byCluster: Map<number, { strandCount: number; positions: Float32Array }> };
}

const LOG = JSON.parse(readFileSync('docs/picture/session.json', 'utf8'));
let h: Harness;
let page: Page;
beforeAll(async () => {
  h = await startHarness();
  page = await h.newPage('/', LOG.viewport);
  await page.waitForFunction(() => (window as unknown as { hairsketch?: Hs }).hairsketch?.ready === true, null, {
    timeout: 150_000,
  });
}, 200_000);
afterAll(async () => {
  await h?.close();
});

/** FNV-1a over the float bits: a group's bytes in one number. */
function hashOf(a: Float32Array): number {
  const u = new Uint32Array(a.buffer, a.byteOffset, a.length);
  let x = 0x811c9dc5;
  for (let i = 0; i < u.length; i++) x = Math.imul(x ^ u[i]!, 0x01000193);
  return x >>> 0;
}

it('builds the fill of a loaded session on the worker and shows the bytes Node makes', async () => {
  await page.evaluate((l) => (window as unknown as { hairsketch: Hs }).hairsketch.load(l), LOG);
  // until the view shows the loaded hairstyle with its fill (the build starts with the first frame of it)
  await settle(page);
  const shown = await page.evaluate(`(() => {
    const hash = ${hashOf.toString()};
    const out = {};
    for (const [id, g] of window.hairsketch.strands().byCluster) if (id < 0) out[id] = [g.strandCount, hash(g.positions)];
    return out;
  })()`);
  const log = parseSessionLog(LOG);
  const scene = logScene(log);
  const engine = replaySession(log);
  const fill = generateFill(engine.committed, scene.mesh, scene.field);
  expect(fill.size).toBeGreaterThan(5);
  const want: Record<string, [number, number]> = {};
  for (const [id, g] of fill) want[id] = [g.strandCount, hashOf(g.positions)];
  expect(shown).toEqual(want);
}, 300_000);
