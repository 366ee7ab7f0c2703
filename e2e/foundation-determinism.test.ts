// The same cluster and seed give the same strand bytes in the browser as in Node, and the
// default head is the same mesh in both.
import { afterAll, beforeAll, expect, it } from 'vitest';
import { makeCluster } from '../src/core/hair/cluster.ts';
import { generateClusterStrands } from '../src/core/strands/generate.ts';
import { createDefaultHead } from '../src/core/surface/first-head.ts';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** FNV-1a over the bytes of a typed array, as hex. */
function fnv(a: ArrayBufferView): string {
  const b = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  let x = 0x811c9dc5;
  for (let i = 0; i < b.length; i++) x = Math.imul(x ^ b[i]!, 0x01000193) >>> 0;
  return x.toString(16);
}

const CLUSTERS = [
  { id: 1, seed: 12345, frizz: 0.7, twist: 25, density: 1 },
  { id: 2, seed: 99, frizz: 0, twist: -40, density: 0.3 },
  { id: 3, seed: 7, frizz: 1, twist: 0, density: 0.5 },
];

it('generates bit-identical strands and the same default head in Chromium and Node', async () => {
  const plane = {
    distance: (_x: number, y: number) => y,
    gradient: (_x: number, y: number, _z: number, o: Float64Array | number[]) => {
      o[0] = 0;
      o[1] = 1;
      o[2] = 0;
      return y;
    },
  };
  const node = CLUSTERS.map((p) => {
    const points = Array.from({ length: 15 }, (_, k) => [Math.sin(k * 0.4) * 3, 2 * k * 0.9, k * 0.8] as const);
    const c = makeCluster({ ...p, points, twist: points.map(() => p.twist) });
    return fnv(generateClusterStrands(c, plane).positions);
  });
  const head = createDefaultHead({ cell: 0.6 });
  const nodeHead = fnv(head.positions) + fnv(head.indices);

  const page = await h.newPage('/src/core/hair/constants.ts'); // any same-origin document
  // a string, so the test runner does not rewrite the page's dynamic imports
  const browser = (await page.evaluate(`(async (clusters) => {
    const cl = await import('/src/core/hair/cluster.ts');
    const gen = await import('/src/core/strands/generate.ts');
    const dh = await import('/src/core/surface/first-head.ts');
    const fnvIn = (a) => {
      const b = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
      let x = 0x811c9dc5;
      for (let i = 0; i < b.length; i++) x = Math.imul(x ^ b[i], 0x01000193) >>> 0;
      return x.toString(16);
    };
    const planeIn = {
      distance: (_x, y) => y,
      gradient: (_x, y, _z, o) => { o[0] = 0; o[1] = 1; o[2] = 0; return y; },
    };
    const strands = clusters.map((p) => {
      const points = Array.from({ length: 15 }, (_, k) => [Math.sin(k * 0.4) * 3, 2 * k * 0.9, k * 0.8]);
      const c = cl.makeCluster({ ...p, points, twist: points.map(() => p.twist) });
      return fnvIn(gen.generateClusterStrands(c, planeIn).positions);
    });
    const m = dh.createDefaultHead({ cell: 0.6 });
    return { strands, head: fnvIn(m.positions) + fnvIn(m.indices) };
  })(${JSON.stringify(CLUSTERS)})`)) as { strands: string[]; head: string };
  expect(browser.strands).toEqual(node);
  expect(browser.head).toBe(nodeHead);
});

it('runs the strand pool on Web Workers with the same bytes as the page itself', async () => {
  const page = await h.newPage('/src/core/hair/constants.ts');
  const result = (await page.evaluate(`(async () => {
    const { Surface } = await import('/src/core/surface/surface.ts');
    const { buildDistanceField } = await import('/src/core/surface/distance-field.ts');
    const { createDefaultHead } = await import('/src/core/surface/first-head.ts');
    const { sampleHairstyle } = await import('/src/core/hair/sample-style.ts');
    const { generateClusterStrands } = await import('/src/core/strands/generate.ts');
    const { StrandPool, webWorkerLike } = await import('/src/core/strands/pool.ts');
    const surface = new Surface(createDefaultHead({ cell: 0.6 }));
    const field = buildDistanceField(surface, { maxNodes: 200000 });
    const style = sampleHairstyle(surface, field, 8, { density: 0.25, frizz: 0.5, twist: 15 });
    const pool = new StrandPool(field.grid, () => webWorkerLike(new Worker('/src/core/strands/web-worker.ts', { type: 'module' })), 2);
    const par = await pool.generate(style.clusters);
    pool.close();
    let same = par.length === style.clusters.length;
    style.clusters.forEach((c, i) => {
      const one = generateClusterStrands(c, field).positions;
      const got = par[i].positions;
      if (par[i].clusterId !== c.id || got.length !== one.length || got.some((v, j) => v !== one[j])) same = false;
    });
    return { same, strands: par.reduce((a, s) => a + s.strandCount, 0) };
  })()`)) as { same: boolean; strands: number };
  expect(result.strands).toBe(8 * 128);
  expect(result.same).toBe(true);
});
