// Issue 21: the page's preview is the export. Hairstyles replayed from their session logs,
// exported by the page's USD button and rendered by Blender (Cycles) from the page's camera and
// lights: in the front, side and back views the hair covers the same pixels (IoU >= 0.9) and has
// the same mean colour (CIEDE2000 <= 10). The bob and the long hair were drawn with the pen in new
// page sessions (fill version 2, e2e/fill-scenes.test.ts). Skips only where Python cannot import bpy.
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

/**
 * Each scene costs minutes (the page's pictures on SwiftShader, then Cycles on the CPU): 8 to 10
 * each on a busy 2-core machine. Work from before fill version 2 keeps its files' first,
 * narrower widths and is not compared.
 */
const SCENES = [
  { name: 'bob-fill2', what: 'the bob drawn with fill version 2', file: 'test/fixtures/bob-fill2.session.json' },
  { name: 'long-hair', what: 'the long hair (fill version 2)', file: 'test/fixtures/long-hair.session.json' },
];

for (const scene of SCENES)
  it.skipIf(bpyMissing !== null)(
    `${scene.what} in Blender covers the pixels the page shows, in its colour`,
    async () => {
      const c = await compareWithBlender(h, log(scene.file), scene.name);
      console.log(`${scene.name}: ${c.strands} strands, seconds ${JSON.stringify(c.seconds)}`);
      console.log(describeComparison(c));
      for (const v of c.views) {
        expect(v.iou, `${v.view}: hair masks`).toBeGreaterThanOrEqual(0.9);
        expect(v.deltaE2000, `${v.view}: mean hair colour`).toBeLessThanOrEqual(10);
      }
    },
    1_500_000,
  );
