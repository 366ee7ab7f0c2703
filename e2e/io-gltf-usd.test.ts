// Opening what other tools write, in the page: a .gltf picked together with its .bin (and no
// request leaves the page for either), and a .usda guides file opening as clusters on its mesh.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { glbOf, triangleGltf } from '../test/support/glb.ts';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

async function openApp(): Promise<{ page: Page; requests: string[] }> {
  const page = await h.newPage('/', { width: 960, height: 720 });
  page.on('dialog', (d) => void d.accept());
  const requests: string[] = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
  requests.length = 0; // from here on, only what opening the files asks for
  return { page, requests };
}

const message = (page: Page, start: string) =>
  page
    .waitForFunction((s) => (window as any).hairsketch.files.message?.text.includes(s), start, { timeout: 60_000 })
    .then(() => page.evaluate(() => (window as any).hairsketch.files.message.text as string));

async function pick(page: Page, files: { name: string; buffer: Buffer }[]): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.click('#btn-load');
  await (await chooser).setFiles(files.map((f) => ({ ...f, mimeType: 'application/octet-stream' })));
}

/** A tetrahedron 20 cm across, as a .gltf that keeps its data in head.bin. */
function tetra(): { json: Record<string, unknown>; bin: Uint8Array } {
  const pos = new Float32Array([0, 0, 0, 20, 0, 0, 0, 20, 0, 0, 0, 20]);
  const idx = new Uint16Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
  const bin = new Uint8Array(pos.byteLength + idx.byteLength);
  bin.set(new Uint8Array(pos.buffer), 0);
  bin.set(new Uint8Array(idx.buffer), pos.byteLength);
  const { json } = triangleGltf((j) => {
    j.meshes = [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }];
    j.accessors = [
      { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3', min: [0, 0, 0], max: [20, 20, 20] },
      { bufferView: 1, componentType: 5123, count: 12, type: 'SCALAR' },
    ];
    j.bufferViews = [
      { buffer: 0, byteOffset: 0, byteLength: pos.byteLength },
      { buffer: 0, byteOffset: pos.byteLength, byteLength: idx.byteLength },
    ];
    j.buffers = [{ uri: 'head.bin', byteLength: bin.length }];
  });
  return { json, bin };
}

describe('a .gltf with its .bin', () => {
  it('picked alone it names the .bin to add; picked with it, it opens; nothing is requested', async () => {
    const { page, requests } = await openApp();
    const { json, bin } = tetra();
    const gltf = Buffer.from(JSON.stringify(json));
    await pick(page, [{ name: 'head.gltf', buffer: gltf }]);
    expect(await message(page, 'head.bin')).toMatch(
      /keeps its data in a separate file "head\.bin": choose or drop that file together/,
    );
    await pick(page, [
      { name: 'head.bin', buffer: Buffer.from(bin) },
      { name: 'head.gltf', buffer: gltf },
    ]);
    const text = await message(page, 'triangles');
    expect(text).toMatch(/^head\.gltf: 4 triangles/);
    const surface = await page.evaluate(() => (window as any).hairsketch.state().style.surface);
    expect(surface).toMatchObject({ kind: 'mesh', name: 'head.gltf' });
    // two files that are not a .gltf and its resources: refused, the mesh stays
    await pick(page, [
      { name: 'a.glb', buffer: Buffer.from(glbOf(json, bin)) },
      { name: 'b.obj', buffer: Buffer.from('v 0 0 0\n') },
    ]);
    expect(await message(page, 'one file at a time')).toMatch(/got a\.glb, b\.obj/);
    expect(await page.evaluate(() => (window as any).hairsketch.state().style.surface.name)).toBe('head.gltf');
    expect(requests.filter((u) => !u.startsWith('data:') && !u.startsWith('blob:'))).toEqual([]);
    await page.close();
  });
});

describe('USD guides in the page', () => {
  it('a .usda with a mesh and curves opens as clusters on that mesh', async () => {
    const { page } = await openApp();
    const usda = `#usda 1.0
(
    metersPerUnit = 0.01
    upAxis = "Y"
)
def Mesh "plane"
{
    int[] faceVertexCounts = [4]
    int[] faceVertexIndices = [0, 1, 2, 3]
    point3f[] points = [(-20, 0, -20), (-20, 0, 20), (20, 0, 20), (20, 0, -20)]
}
def BasisCurves "guides"
{
    uniform token type = "linear"
    int[] curveVertexCounts = [3, 2]
    point3f[] points = [(0, 0.01, 0), (0, 4, 0), (4, 4, 0), (10, 0, 0), (10, 2, 0)]
    color3f[] primvars:displayColor = [(0.9, 0.1, 0.1), (0.1, 0.1, 0.9)] (
        interpolation = "uniform"
    )
}
`;
    await pick(page, [{ name: 'plane.usda', buffer: Buffer.from(usda) }]);
    expect(await message(page, 'Opened plane.usda')).toMatch(/^Opened plane\.usda: 2 clusters on "plane\.usda"/);
    const style = await page.evaluate(() => (window as any).hairsketch.state().style);
    expect(style.surface.kind).toBe('mesh');
    expect(style.clusters.map((c: { colour: number[] }) => c.colour)).toEqual([
      [0.9, 0.1, 0.1],
      [0.1, 0.1, 0.9],
    ]);
    expect(style.clusters[0].points[0][1]).toBeCloseTo(0, 9); // the root snapped onto the plane
    // a broken one: one line, the clusters stay
    await pick(page, [{ name: 'bad.usda', buffer: Buffer.from('#usda 1.0\ndef Mesh "m" {\n') }]);
    expect(await message(page, 'bad.usda')).toMatch(
      /^Could not open bad\.usda: line 3: the prim \/m is not closed\. Your work is unchanged\.$/,
    );
    expect(await page.evaluate(() => (window as any).hairsketch.state().style.clusters.length)).toBe(2);
    await page.screenshot({ path: '/tmp/shots/io-usd-guides.png' });
    await page.close();
  });
});
