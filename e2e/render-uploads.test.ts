// GPU uploads follow edits: each cluster has its own strand texture, and a changed ClusterStrands
// object re-uploads only that cluster. Counted through the view's upload counter (bufferData,
// bufferSubData, texImage2D and texSubImage2D calls that carry data).
import { afterAll, beforeAll, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

it('an edit near 100,000 strands uploads only the edited cluster', async () => {
  const page = await h.newPage('/bench.html', { width: 64, height: 64 });
  await page.waitForFunction(() => !!window.hairRender);
  const r = await page.evaluate(() => {
    const R = window.hairRender!;
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    const view = R.createHairView(canvas);
    view.resize(64, 64, 1);
    view.setShadows(false); // keeps the software-rendered frames short; uploads do not depend on it
    view.setCamera(R.defaultCamera(64, 64));
    const style = R.emptyHairstyle();
    const clusters = R.syntheticStrands(196 * 512);
    const map = new Map(clusters.map((c) => [c.clusterId, c]));
    // Textures are uploaded by setHair itself; the first frame adds each cluster's small index
    // buffer. Later steps need no (slow, software) frame until the last.
    const gl = view.renderer.getContext();
    const finish = (): void => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    view.setHair(style, { clusters: map, fill: new Map() });
    view.render();
    finish();
    const full = view.stats();
    // Same map again: nothing to upload.
    view.setHair(style, { clusters: new Map(map), fill: new Map() });
    const same = view.stats();
    // One cluster edited (a new object of the same size), as the strand cache hands it over.
    const old = map.get(100)!;
    const moved = old.positions.map((v, i) => (i % 3 === 1 ? v - 0.5 : v));
    map.set(100, { ...old, positions: moved });
    view.setHair(style, { clusters: new Map(map), fill: new Map() });
    const edit = view.stats();
    // One cluster thinned (fewer strands: a new, smaller texture for that cluster only).
    const thin = map.get(50)!;
    map.set(50, { ...thin, strandCount: 256, positions: thin.positions.slice(0, 256 * thin.pointsPerStrand * 3) });
    view.setHair(style, { clusters: new Map(map), fill: new Map() });
    const thinned = view.stats();
    // One cluster removed: nothing uploaded.
    map.delete(7);
    view.setHair(style, { clusters: new Map(map), fill: new Map() });
    view.render();
    finish();
    const removed = view.stats();
    const bytesPerCluster = 512 * old.pointsPerStrand * 16;
    view.dispose();
    return { full, same, edit, thinned, removed, bytesPerCluster };
  });
  expect(r.full.strands).toBe(196 * 512);
  expect(r.full.clusters).toBe(196);
  // The first frame uploads every cluster: at least 196 textures and all their bytes.
  expect(r.full.uploads).toBeGreaterThanOrEqual(196);
  expect(r.full.uploadBytes).toBeGreaterThanOrEqual(196 * r.bytesPerCluster);
  expect(r.same.uploads - r.full.uploads).toBe(0);
  // The edit: exactly one upload, of exactly one cluster's bytes (not the head's ~20 MB).
  expect(r.edit.uploads - r.same.uploads).toBe(1);
  expect(r.edit.uploadBytes - r.same.uploadBytes).toBe(r.bytesPerCluster);
  expect(r.thinned.uploads - r.edit.uploads).toBe(1);
  expect(r.thinned.uploadBytes - r.edit.uploadBytes).toBe(256 * 12 * 16);
  expect(r.removed.uploads - r.thinned.uploads).toBe(0);
  expect(r.removed.clusters).toBe(195);
  // Three draws per cluster, the coverage pass, the depth prepass and the blended pass of the
  // transparency (and the pin markers, when there are pins): never more than that.
  expect(r.removed.drawCalls).toBeLessThanOrEqual(3 * 195 + 1);
  await page.close();
});

it('shadow maps are re-rendered only when the hair or the light changes', async () => {
  const page = await h.newPage('/bench.html', { width: 64, height: 64 });
  await page.waitForFunction(() => !!window.hairRender);
  const r = await page.evaluate(() => {
    const R = window.hairRender!;
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    const view = R.createHairView(canvas);
    view.resize(64, 64, 1);
    const cam = R.defaultCamera(64, 64);
    view.setCamera(cam);
    const style = R.emptyHairstyle();
    const clusters = R.syntheticStrands(1024);
    const map = new Map(clusters.map((c) => [c.clusterId, c]));
    view.setHair(style, { clusters: map, fill: new Map() });
    view.render();
    const counts: number[] = [view.stats().shadowUpdates];
    // What the app does on every pointer move: same camera, new overlay, same hair.
    for (let i = 0; i < 3; i++) {
      view.setCamera({ ...cam });
      view.setOverlay({
        highlightIds: [i + 1],
        footprint: { centre: [0, 17, 0], normal: [0, 1, 0], radius: 1 + i * 0.1 },
      });
      view.setHair(style, { clusters: new Map(map), fill: new Map() });
      view.render();
    }
    counts.push(view.stats().shadowUpdates);
    view.setCamera({ ...cam, eye: [0, 7.2, 37.2] }); // a zoom towards the target: the light keeps its direction
    view.render();
    counts.push(view.stats().shadowUpdates);
    view.setCamera({ ...cam, eye: [40, 8, 30] }); // a turn: the light turns with the camera
    view.render();
    counts.push(view.stats().shadowUpdates);
    const c1 = map.get(1)!;
    map.set(1, { ...c1, positions: c1.positions.map((v) => v + 0.1) }); // an edit
    view.setHair(style, { clusters: new Map(map), fill: new Map() });
    view.render();
    counts.push(view.stats().shadowUpdates);
    view.dispose();
    return counts;
  });
  expect(r).toEqual([1, 1, 1, 2, 3]);
  await page.close();
});
