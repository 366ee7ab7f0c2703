// Issue 21: the page's preview is the export. The README's bob, replayed from its session log,
// exported by the page's USD button and rendered by Blender (Cycles) from the page's camera and
// lights: in the front, side and back views the hair covers the same pixels (IoU >= 0.9) and has
// the same mean colour (CIEDE2000 <= 10). Skips only where Python cannot import bpy.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { startHarness, type Harness } from './harness.ts';
import { bpyMissing, compareWithBlender, describeComparison } from './blender-compare.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';

if (bpyMissing && process.env.CI === 'true') throw new Error(`CI needs Blender's bpy: ${bpyMissing}`);
if (bpyMissing) console.warn(`blender-compare skipped: ${bpyMissing}`);

let h: Harness;
beforeAll(async () => {
  if (!bpyMissing) h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

const log = (file: string) => parseSessionLog(readFileSync(resolve(import.meta.dirname, '..', file), 'utf8'));

it.skipIf(bpyMissing !== null)(
  'the bob in Blender covers the pixels the page shows, in its colour',
  async () => {
    const c = await compareWithBlender(h, log('test/fixtures/bob.session.json'), 'bob');
    console.log(describeComparison(c));
    for (const v of c.views) {
      expect(v.iou, `${v.view}: hair masks`).toBeGreaterThanOrEqual(0.9);
      expect(v.deltaE2000, `${v.view}: mean hair colour`).toBeLessThanOrEqual(10);
    }
  },
  600_000,
);
