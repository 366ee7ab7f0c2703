// The page builds a full fill on two threads (this one and a Web Worker) and shows the same
// strands the command line makes in Node from the same hairstyle: the README picture's session,
// fill on. The hairstyle is taken from the page (as a project) rather than replayed in Node: the
// picture's log predates the exact camera math, so the page and Node replay it to clusters that
// agree only within 1e-13 cm, and a fill coordinate near zero can then round to another float.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { logScene } from '../src/core/open/replay.ts';
import { loadProject } from '../src/core/formats/project.ts';
import { generateFill } from '../src/core/strands/fill-cache.ts';
import { startHarness, type Harness } from './harness.ts';
import { settle } from './sketch-pen.ts';

interface Hs {
  ready: boolean;
  load(log: unknown): void;
  fillPending(): boolean;
  strands(): { fill: Map<number, { strandCount: number; positions: Float32Array }> };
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
    for (const [id, g] of window.hairsketch.strands().fill) out[id] = [g.strandCount, hash(g.positions)];
    return out;
  })()`);
  // the page's hairstyle, saved as a project in the page
  const text: string = await page.evaluate(`(async () => {
    const { saveProject } = await import('/src/core/formats/project.ts');
    const s = window.hairsketch.state();
    return saveProject({ style: s.style, camera: s.camera, activeColour: s.activeColour });
  })()`);
  const loaded = loadProject(text);
  if (!loaded.ok) throw new Error(loaded.error);
  const style = loaded.project.style;
  expect(style.fill?.on).toBe(true);
  const scene = logScene(parseSessionLog(LOG));
  const fill = generateFill(style, scene.mesh, scene.field);
  expect(fill.size).toBeGreaterThan(5);
  const want: Record<string, [number, number]> = {};
  for (const [id, g] of fill) want[id] = [g.strandCount, hashOf(g.positions)];
  expect(shown).toEqual(want);
}, 300_000);
