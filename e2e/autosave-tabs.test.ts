// Autosave when more than one tab is open, and when the page goes away in the middle of a
// stroke: two tabs never both write (the second says so and may take over, the first then stops
// and says so), and a reload mid-stroke brings back the last finished edit even when the page's
// pagehide write never runs.
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadProject } from '../src/core/formats/project.ts';
import { startHarness, type Harness } from './harness.ts';
import { pen } from './sketch-pen.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

const ready = (page: Page) =>
  page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });

async function tab(ctx: BrowserContext): Promise<Page> {
  const page = await ctx.newPage();
  page.on('pageerror', (e) => console.error('[page error]', e.message));
  page.on('dialog', (d) => void d.accept());
  await page.goto(`${h.baseUrl}/`, { timeout: 120_000 });
  await ready(page);
  return page;
}

const clustersJson = (page: Page) =>
  page.evaluate(() => JSON.stringify((window as any).hairsketch.state().style.clusters));
const writes = (page: Page) => page.evaluate(() => (window as any).hairsketch.autosave.writes as number);
const tabState = (page: Page) => page.evaluate(() => (window as any).hairsketch.tabs.state as string);

/** The clusters of the hairstyle stored in IndexedDB, as the page's state writes them. */
async function stored(page: Page): Promise<string> {
  const text = await page.evaluate(
    () =>
      new Promise<string>((resolve, reject) => {
        const req = indexedDB.open('hairsketch', 1);
        req.onerror = () => reject(req.error);
        req.onsuccess = () => {
          const get = req.result.transaction('autosave').objectStore('autosave').get('current');
          get.onsuccess = () => {
            resolve(get.result?.project ?? '');
            req.result.close();
          };
          get.onerror = () => reject(get.error);
        };
      }),
  );
  const r = loadProject(text);
  if (!r.ok) throw new Error(`the autosave does not load: ${r.error}`);
  return JSON.stringify(r.project.style.clusters);
}

/** Where a downward ray from `above` meets the head, on screen. */
async function startOf(page: Page, above: [number, number, number]): Promise<[number, number]> {
  const xy = await page.evaluate((o) => {
    const w = (window as any).hairsketch;
    const hit = w.surfaceHit(o, [0, -1, 0]);
    return hit ? w.pixelOf(hit) : null;
  }, above);
  if (!xy) throw new Error(`no surface below ${above}`);
  return xy as [number, number];
}

/** A level-3 implant from the scalp under `above`, dragged by `drag` px; waits for it to be committed. */
async function implant(page: Page, above: [number, number, number], drag: [number, number]): Promise<void> {
  const before = await page.evaluate(() => (window as any).hairsketch.state().style.clusters.length);
  const [x, y] = await startOf(page, above);
  await (await pen(page)).stroke(
    [
      [x, y],
      [x + drag[0] * 0.3, y + drag[1] * 0.4],
      [x + drag[0], y + drag[1]],
    ],
    0.9,
  );
  await page.waitForFunction((n) => (window as any).hairsketch.state().style.clusters.length > n, before, {
    timeout: 60_000,
  });
}

describe('two tabs on the same work', () => {
  it('the second says so and does not write; taking over moves the writing and the work to it', async () => {
    const ctx = await h.browser.newContext({ viewport: { width: 960, height: 720 } });
    const a = await tab(ctx);
    await implant(a, [0, 60, 6], [10, 150]);
    await a.evaluate(() => (window as any).hairsketch.autosave.flush());
    expect(await tabState(a)).toBe('writer');

    const b = await tab(ctx);
    expect(await tabState(b)).toBe('open-elsewhere');
    await b.waitForSelector('#tab-banner:not([hidden])');
    expect(await b.textContent('#tab-banner')).toContain('This work is open in another tab');
    expect(await clustersJson(b)).toBe(await clustersJson(a)); // it opened the stored work
    // frames take seconds on a software renderer now that new work has fill on
    await b.screenshot({ path: '/tmp/shots/tabs-open-elsewhere.png', timeout: 150_000 });

    // an edit in the second tab is not stored; the first keeps writing
    await implant(b, [-5, 60, 2], [-60, 120]);
    await b.evaluate(() => (window as any).hairsketch.autosave.flush());
    expect(await writes(b)).toBe(0);
    await implant(a, [5, 60, 2], [60, 120]);
    await a.evaluate(() => (window as any).hairsketch.autosave.flush());
    const aWork = await clustersJson(a);
    expect(await stored(a)).toBe(aWork);
    expect(await a.isHidden('#tab-banner')).toBe(true);

    // take over in the second tab: it continues from the first tab's last edit
    await b.click('#btn-take-over');
    await b.waitForFunction(() => (window as any).hairsketch.tabs.state === 'writer', null, { timeout: 60_000 });
    expect(await tabState(a)).toBe('taken-over');
    await a.waitForSelector('#tab-banner:not([hidden])');
    expect(await a.textContent('#tab-banner')).toContain('Another tab took over this work');
    expect(await b.isHidden('#tab-banner')).toBe(true);
    expect(await clustersJson(b)).toBe(aWork);
    await a.screenshot({ path: '/tmp/shots/tabs-taken-over.png', timeout: 150_000 });

    // now the first tab's edits are not stored and the second tab's are
    const aWrites = await writes(a);
    await implant(a, [0, 60, -4], [0, 160]);
    await a.evaluate(() => (window as any).hairsketch.autosave.flush());
    expect(await writes(a)).toBe(aWrites);
    expect(await stored(b)).toBe(aWork);
    await implant(b, [-3, 60, -3], [-40, 140]);
    await b.evaluate(() => (window as any).hairsketch.autosave.flush());
    const bWork = await clustersJson(b);
    expect(bWork).not.toBe(aWork);
    expect(await stored(b)).toBe(bWork);

    // and a tab opened now finds the second one's work, and the lock held
    const c = await tab(ctx);
    expect(await tabState(c)).toBe('open-elsewhere');
    expect(await clustersJson(c)).toBe(bWork);
    await ctx.close();
  }, 600_000);
});

describe('a reload in the middle of a stroke', () => {
  it('brings back the last finished edit, with the pagehide write switched off', async () => {
    const ctx = await h.browser.newContext({ viewport: { width: 960, height: 720 } });
    const page = await tab(ctx);
    // the page's own pagehide and visibilitychange writes never run from here on
    await page.evaluate(() => {
      const stop = (e: Event) => e.stopImmediatePropagation();
      addEventListener('pagehide', stop, { capture: true });
      document.addEventListener('visibilitychange', stop, { capture: true });
    });
    const w0 = await writes(page);
    await implant(page, [0, 60, 6], [10, 150]);
    // the finished edit is stored on its own, with no flush asked for
    await page.waitForFunction((n) => (window as any).hairsketch.autosave.writes > n, w0, { timeout: 30_000 });
    const finished = await clustersJson(page);

    // a second stroke, pen down and moving, never lifted
    const [x, y] = await startOf(page, [-5, 60, 2]);
    const p = await pen(page);
    await p.cdp.send('Input.dispatchMouseEvent', {
      type: 'mousePressed',
      x,
      y,
      button: 'left',
      buttons: 1,
      clickCount: 1,
      force: 0.9,
      pointerType: 'pen',
    } as never);
    for (let k = 1; k <= 12; k++)
      await p.cdp.send('Input.dispatchMouseEvent', {
        type: 'mouseMoved',
        x: x - k * 4,
        y: y + k * 10,
        button: 'left',
        buttons: 1,
        force: 0.9,
        pointerType: 'pen',
      } as never);
    expect(await page.evaluate(() => (window as any).hairsketch.engine.feedback.ink.length)).toBeGreaterThan(0);

    await page.reload();
    await ready(page);
    expect(await page.evaluate(() => (window as any).hairsketch.resumed)).toBe('resumed');
    expect(await clustersJson(page)).toBe(finished);
    expect(await stored(page)).toBe(finished);
    // the reloaded page is the writer again: its next edit is stored
    expect(await tabState(page)).toBe('writer');
    await implant(page, [5, 60, 2], [60, 120]);
    await page.evaluate(() => (window as any).hairsketch.autosave.flush());
    expect(await stored(page)).toBe(await clustersJson(page));
    await ctx.close();
  }, 300_000);
});
