// Whatever replaces the hairstyle (open a project, a session log or a mesh, New) asks the same
// question first when there is work, and saying no keeps the work.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { demoProject } from '../test/support/demo-project.ts';
import { saveProject } from '../src/core/formats/project.ts';
import { stringifySessionLog } from '../src/core/formats/session-log.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera } from '../src/core/view/camera.ts';
import { startHarness, type Harness } from './harness.ts';
import { testEngine } from '../test/support/engine.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

describe('replacing the work', () => {
  it('asks first, the same way for a project, a log, a mesh and New; no keeps the work', async () => {
    const page = await h.newPage('/', { width: 640, height: 480 });
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
    const asked: string[] = [];
    let answer = false;
    page.on('dialog', (d) => {
      asked.push(d.message());
      void (answer ? d.accept() : d.dismiss());
    });
    const count = () => page.evaluate(() => (window as any).hairsketch.state().style.clusters.length as number);
    const open = async (name: string, text: string) => {
      const chooser = page.waitForEvent('filechooser');
      await page.click('#btn-load');
      await (await chooser).setFiles({ name, mimeType: 'application/octet-stream', buffer: Buffer.from(text) });
    };
    const project = saveProject(demoProject({ clusters: 4, points: 4, density: 0.05 }));
    await open('work.hairsketch.json', project);
    await page.waitForFunction(() => (window as any).hairsketch.state().style.clusters.length === 4);
    expect(asked).toEqual([]); // nothing to lose yet

    const log = stringifySessionLog(
      testEngine({ ...defaultSurface('first'), camera: defaultCamera(640, 480) }).sessionLog(),
    );
    const tetra = 'v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
    const steps: [string, () => Promise<void>][] = [
      ['Open other.hairsketch.json', () => open('other.hairsketch.json', project)],
      ['Replay empty.session.json', () => open('empty.session.json', log)],
      ['Start a new hairstyle on tetra.obj', () => open('tetra.obj', tetra)],
      ['Start a new hairstyle', () => page.click('#btn-new')],
    ];
    for (const [question, act] of steps) {
      const before = asked.length;
      await act();
      await expect.poll(() => asked.length, { timeout: 30_000 }).toBe(before + 1);
      expect(asked[before]).toBe(
        `${question}? The current hairstyle (4 clusters) will be replaced; save first to keep it.`,
      );
      expect(await count()).toBe(4);
    }
    answer = true;
    await page.click('#btn-new');
    await expect.poll(count, { timeout: 30_000 }).toBe(0);
    await page.close();
  });

  it('a damaged autosave is kept aside and offered as a download, not overwritten', async () => {
    const page = await h.newPage('/', { width: 640, height: 480 });
    await page.waitForFunction(() => (window as any).hairsketch?.autosave?.writes >= 1, null, { timeout: 120_000 });
    const broken = '{"format":"hairsketch","version":1,"clusters":[{"id":';
    // Damage the record in place, as a crash mid-write or a bad disk would.
    await page.evaluate(
      (text) =>
        new Promise<void>((resolve, reject) => {
          const req = indexedDB.open('hairsketch', 1);
          req.onsuccess = () => {
            const tx = req.result.transaction('autosave', 'readwrite');
            tx.objectStore('autosave').put({ savedAt: 1, project: text, history: '' }, 'current');
            tx.oncomplete = () => resolve();
            tx.onerror = () => reject(tx.error);
          };
        }),
      broken,
    );
    await page.reload();
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 120_000 });
    await page.waitForFunction(() => (window as any).hairsketch.files.message?.text.includes('could not be restored'));
    expect(await page.evaluate(() => (window as any).hairsketch.files.message.text)).toMatch(
      /Autosaved work could not be restored: the autosaved work is damaged: not valid JSON/,
    );
    const kept = await page.evaluate(
      () =>
        new Promise<string>((resolve) => {
          const req = indexedDB.open('hairsketch', 1);
          req.onsuccess = () => {
            const get = req.result.transaction('autosave').objectStore('autosave').get('damaged');
            get.onsuccess = () => resolve(get.result?.project);
          };
        }),
    );
    expect(kept).toBe(broken);
    const download = page.waitForEvent('download');
    await page.click('#btn-damaged-autosave');
    const file = await (await download).path();
    expect(readFileSync(file!, 'utf8')).toBe(broken);
    await page.close();
  });
});
