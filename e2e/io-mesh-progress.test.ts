// A large mesh that is accepted shows its progress while it opens: reading (a bar by bytes),
// parsing, then building its surface and distance field, each on screen before it runs; the
// line goes once the mesh is shown. A small mesh opens without it.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { startHarness, type Harness } from './harness.ts';

let h: Harness;
beforeAll(async () => {
  h = await startHarness();
});
afterAll(async () => {
  await h?.close();
});

/** A UV sphere of radius 12 cm as OBJ text: rings x segments x 2 triangles. */
function sphereObj(rings: number, segments: number): string {
  const lines: string[] = ['# sphere'];
  for (let i = 0; i <= rings; i++) {
    const t = (Math.PI * i) / rings;
    for (let j = 0; j < segments; j++) {
      const p = (2 * Math.PI * j) / segments;
      lines.push(
        `v ${(12 * Math.sin(t) * Math.cos(p)).toFixed(5)} ${(12 * Math.cos(t) + 12).toFixed(5)} ${(12 * Math.sin(t) * Math.sin(p)).toFixed(5)}`,
      );
    }
  }
  const v = (i: number, j: number) => i * segments + (j % segments) + 1;
  for (let i = 0; i < rings; i++)
    for (let j = 0; j < segments; j++) {
      lines.push(`f ${v(i, j)} ${v(i + 1, j)} ${v(i + 1, j + 1)}`);
      lines.push(`f ${v(i, j)} ${v(i + 1, j + 1)} ${v(i, j + 1)}`);
    }
  return `${lines.join('\n')}\n`;
}

/** Records every state the progress line shows (step, text, bar value) from now on. */
const watchProgress = (page: Page) =>
  page.evaluate(() => {
    const el = document.getElementById('mesh-progress')!;
    const seen: { step: string | null; text: string; value: number; hidden: boolean; laidOut: boolean }[] = [];
    // laid out: taking room on the page (CSS could hide what is not [hidden]), read as it changes,
    // since the page's thread is then held by the step itself and nothing can look at it later
    const note = () => {
      const box = el.getBoundingClientRect();
      seen.push({
        step: el.dataset.step ?? null,
        text: el.querySelector('span')!.textContent ?? '',
        value: el.querySelector('progress')!.value,
        hidden: el.hidden === true,
        laidOut: box.width > 0 && box.height > 0 && getComputedStyle(el).visibility !== 'hidden',
      });
    };
    new MutationObserver(note).observe(el, { attributes: true, childList: true, subtree: true, characterData: true });
    (window as any).progressSeen = seen;
  });

async function openMesh(page: Page, name: string, text: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.click('#btn-load');
  await (await chooser).setFiles({ name, mimeType: 'text/plain', buffer: Buffer.from(text) });
  await page.waitForFunction((n) => (window as any).hairsketch.files.message?.text.startsWith(n), name, {
    timeout: 240_000,
  });
}

describe('opening a large mesh', () => {
  it('shows reading, parsing and building the distance field, in order, then goes', async () => {
    const page = await h.newPage('/', { width: 960, height: 720 });
    page.on('dialog', (d) => void d.accept());
    await page.waitForFunction(() => (window as any).hairsketch?.ready === true, null, { timeout: 150_000 });
    // 64,000 triangles, about 2 MB; the 400 at the poles have no area and are dropped
    const big = sphereObj(160, 200);
    expect(big.length).toBeGreaterThan(1024 * 1024);
    await watchProgress(page);
    await openMesh(page, 'sphere.obj', big);
    expect(await page.textContent('#io-message')).toContain('sphere.obj: 63,600 triangles');

    const seen = (await page.evaluate(() => (window as any).progressSeen)) as {
      step: string | null;
      text: string;
      value: number;
      hidden: boolean;
      laidOut: boolean;
    }[];
    const shown = seen.filter((s) => !s.hidden && s.step);
    // every step shown was laid out on the page, the field's included
    expect(shown.every((s) => s.laidOut)).toBe(true);
    const steps = shown.map((s) => s.step).filter((s, i, a) => s !== a[i - 1]);
    expect(steps).toEqual(['reading', 'parsing', 'field']);
    expect(shown.find((s) => s.step === 'reading')!.text).toMatch(/^Reading sphere\.obj \(\d+\.\d MB\)/);
    expect(shown.find((s) => s.step === 'field')!.text).toBe(
      'Building the surface and distance field of 63,600 triangles…',
    );
    // the bar only moves forward, and reading reached the whole file
    const values = shown.map((s) => s.value);
    for (let i = 1; i < values.length; i++) expect(values[i]!).toBeGreaterThanOrEqual(values[i - 1]!);
    expect(shown.some((s) => s.text.endsWith('100%'))).toBe(true);
    expect(await page.isHidden('#mesh-progress')).toBe(true);
    // what it looks like (a screenshot cannot be taken while the build holds the page's thread)
    await page.evaluate((text) => {
      const el = document.getElementById('mesh-progress')!;
      el.querySelector('span')!.textContent = text;
      el.querySelector('progress')!.value = 0.7;
      el.hidden = false;
    }, shown.at(-1)!.text);
    await page.screenshot({ path: '/tmp/shots/mesh-progress.png' });
    await page.evaluate(() => (document.getElementById('mesh-progress')!.hidden = true));

    // a small mesh opens without the line
    await page.evaluate(() => ((window as any).progressSeen.length = 0));
    await openMesh(page, 'small.obj', sphereObj(8, 10));
    const small = (await page.evaluate(() => (window as any).progressSeen)) as { hidden: boolean }[];
    expect(small.filter((s) => !s.hidden)).toEqual([]);
    await page.close();
  }, 600_000);
});
