// Projects, meshes and autosave in the page: work survives a reload (undo included), a bad
// file is refused with a message and changes nothing, and the two real heads carry hair (and
// the page's session log on them replays to the same hairstyle).
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadProject } from '../src/core/formats/project.ts';
import { parseSessionLog } from '../src/core/formats/session-log.ts';
import { engineProject, replaySession } from '../src/core/open/replay.ts';
import { startHarness, type Harness } from './harness.ts';
import { implantAt } from './sketch-pen.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
  mkdirSync('/tmp/shots', { recursive: true });
});
afterAll(async () => {
  await h?.close();
});

const ready = (page: Page) =>
  page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });

async function openApp(): Promise<Page> {
  const page = await h.newPage('/', { width: 960, height: 720 });
  page.on('dialog', (d) => void d.accept());
  await ready(page);
  return page;
}

/** The committed clusters as JSON (what must survive). */
const clustersJson = (page: Page) =>
  page.evaluate(() => JSON.stringify((window as any).hairsketch.state().style.clusters));
const clusterCount = (page: Page) =>
  page.evaluate(() => (window as any).hairsketch.state().style.clusters.length as number);

async function openFile(page: Page, name: string, buffer: Buffer): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.click('#btn-load');
  await (await chooser).setFiles({ name, mimeType: 'application/octet-stream', buffer });
}

describe('autosave', () => {
  it('edit, reload: the hairstyle is back and undo still works', async () => {
    const page = await openApp();
    await implantAt(page, [0, 60, 6], [10, 150]);
    await page.evaluate(() => (window as any).hairsketch.autosave.flush());
    const one = await clustersJson(page);
    await implantAt(page, [-5, 60, 2], [-60, 120]);
    expect(await clusterCount(page)).toBe(2);
    await page.evaluate(() => (window as any).hairsketch.autosave.flush());
    const two = await clustersJson(page);

    await page.reload();
    await ready(page);
    expect(await clustersJson(page)).toBe(two);
    expect(await page.evaluate(() => (window as any).hairsketch.resumed)).toBe('resumed');
    await page.screenshot({ path: '/tmp/shots/io-resumed.png' });
    await page.click('#btn-undo');
    expect(await clustersJson(page)).toBe(one);
    await page.click('#btn-redo');
    expect(await clustersJson(page)).toBe(two);
    await page.close();
  }, 300_000);
});

describe('opening files', () => {
  it('a bad project or mesh: a message in the page, the work untouched', async () => {
    const page = await openApp();
    await implantAt(page, [0, 60, 6], [10, 150]);
    const before = await clustersJson(page);
    const bad = resolve(import.meta.dirname, '..', 'test', 'fixtures', 'bad-projects');
    await openFile(page, 'broken.hairsketch.json', readFileSync(resolve(bad, 'truncated.hairsketch.json')));
    await page.waitForSelector('#io-message.error:not([hidden])');
    const msg = await page.textContent('#io-message');
    expect(msg).toContain('Could not open broken.hairsketch.json: not valid JSON');
    expect(msg).toContain('looks truncated');
    expect(msg).toContain('Your work is unchanged');
    await page.screenshot({ path: '/tmp/shots/io-bad-file.png' });
    expect(await clustersJson(page)).toBe(before);

    await openFile(page, 'ids.hairsketch.json', readFileSync(resolve(bad, 'mesh-index-out-of-range.hairsketch.json')));
    await page.waitForFunction(() => (window as any).hairsketch.files.message?.text.includes('uses vertex 9'));
    await openFile(page, 'nan.obj', Buffer.from('v nan 0 0\nv 0 nan 0\nv 0 0 nan\nf 1 2 3\n'));
    await page.waitForFunction(() =>
      (window as any).hairsketch.files.message?.text.includes('every triangle has a NaN'),
    );
    expect(await clustersJson(page)).toBe(before);

    // and the good path: save, then open what was saved
    const download = page.waitForEvent('download');
    await page.click('#btn-save');
    const file = await (await download).path();
    const saved = readFileSync(file!);
    expect((await download).suggestedFilename()).toBe('hairstyle.hairsketch.json');
    await page.click('#btn-new');
    expect(await clusterCount(page)).toBe(0);
    await openFile(page, 'hairstyle.hairsketch.json', saved);
    await page.waitForFunction(() => (window as any).hairsketch.files.message?.text.startsWith('Opened'));
    expect(await clustersJson(page)).toBe(before);

    // a picture of the full hair at its default size takes SwiftShader a while on a busy machine
    const png = page.waitForEvent('download', { timeout: 180_000 });
    await page.click('#btn-export-png');
    expect((await png).suggestedFilename()).toBe('hairstyle.png');
    const usd = page.waitForEvent('download');
    await page.click('#btn-export-usd-strands');
    const usdText = readFileSync((await (await usd).path())!, 'utf8');
    expect(usdText).toContain('uniform token basis = "catmullRom"');
    await page.close();
  }, 300_000);
});

const HEADS = resolve(import.meta.dirname, '..', '..', 'shared', 'fixtures', 'heads');
describe.skipIf(!existsSync(HEADS))('the two real heads', () => {
  for (const [file, shot] of [
    ['ict-facekit-head.obj', 'io-ict'],
    ['makehuman-head.obj', 'io-makehuman'],
  ] as const) {
    it(`${file}: opened by dropping it, hair implanted on it`, async () => {
      const page = await openApp();
      const bytes = readFileSync(resolve(HEADS, file));
      // a real drop event carrying the file
      await page.evaluate(
        async ({ name, b64 }) => {
          const bin = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
          const dt = new DataTransfer();
          dt.items.add(new File([bin], name));
          dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
        },
        { name: file, b64: bytes.toString('base64') },
      );
      await page.waitForFunction((n) => (window as any).hairsketch.files.message?.text.startsWith(n), file, {
        timeout: 60_000,
      });
      const message = await page.textContent('#io-message');
      console.log(message);
      // the top of the head, from the mesh the page now uses
      const top = await page.evaluate(() => {
        const hs = (window as any).hairsketch;
        const cam = hs.state().camera;
        return [cam.target[0], cam.target[1] + 200, cam.target[2]] as [number, number, number];
      });
      for (const [dx, dz, drag] of [
        [0, 0, [0, 140]],
        [-4, 1, [-70, 120]],
        [4, 1, [70, 120]],
        [-2, -3, [-30, 150]],
        [2, -3, [30, 150]],
      ] as const) {
        await implantAt(page, [top[0] + dx, top[1], top[2] + dz], drag as unknown as [number, number]);
      }
      const n = await clusterCount(page);
      await page.waitForTimeout(500);
      await page.screenshot({ path: `/tmp/shots/${shot}.png` });
      expect(n).toBeGreaterThanOrEqual(3);
      expect(await page.evaluate(() => (window as any).hairsketch.state().style.surface.kind)).toBe('mesh');
      // the project file carries the mesh and the hair, and reads back
      const download = page.waitForEvent('download');
      await page.click('#btn-save');
      const savedText = readFileSync((await (await download).path())!, 'utf8');
      const saved = loadProject(savedText);
      if (!saved.ok) throw new Error(saved.error);
      // the page's session log (default head, the mesh opened, the strokes) is complete: replayed
      // in the page it gives the same hairstyle, byte for byte; replayed in Node, the same clusters
      // to the last bits that Node's and Chromium's Math.acos/atan2/tan may round differently
      const log = await page.evaluate(() => JSON.stringify((window as any).hairsketch.sessionLog()));
      const fromNode = engineProject(replaySession(parseSessionLog(log)));
      expect(fromNode.mesh?.name).toBe(file);
      expect(fromNode.style.clusters.map((c) => c.id)).toEqual(saved.project.style.clusters.map((c) => c.id));
      let worst = 0;
      fromNode.style.clusters.forEach((c, i) => {
        const q = saved.project.style.clusters[i]!.points;
        expect(c.points.length).toBe(q.length);
        c.points.forEach((p, j) => {
          for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(p[k]! - q[j]![k]!));
        });
      });
      console.log(`${file}: Node replay of the page's log differs from the page by at most ${worst} cm`);
      expect(worst).toBeLessThan(1e-9);
      const inPage = await page.evaluate((l) => {
        const hs = (window as any).hairsketch;
        const live = JSON.stringify(hs.state().style);
        hs.load(l);
        return { live, replayed: JSON.stringify(hs.state().style) };
      }, log);
      expect(inPage.replayed).toBe(inPage.live);
      expect(saved.project.style.clusters.length).toBe(n);
      expect(saved.project.mesh?.name).toBe(file);
      expect(saved.project.mesh?.mesh.positions.length).toBe(file.startsWith('ict') ? 11_248 * 3 : 4_244 * 3);
      // and the autosave brings it back after a reload
      await page.evaluate(() => (window as any).hairsketch.autosave.flush());
      const before = await clustersJson(page);
      // the page rebuilds the mesh's field before its load event; ready() is what says it is back
      await page.reload({ waitUntil: 'domcontentloaded' });
      await ready(page);
      expect(await page.evaluate(() => (window as any).hairsketch.resumed)).toBe('resumed');
      expect(await clusterCount(page)).toBe(n);
      expect(JSON.parse(await clustersJson(page))).toEqual(JSON.parse(before));
      expect(await page.evaluate(() => (window as any).hairsketch.state().style.surface.name)).toBe(file);
      await page.close();
    }, 300_000);
  }
});
