// Records docs/picture/session.json, the session behind the README's picture: real pen strokes in
// the page (headless Chromium, pointer events through CDP) that implant hair from the crown down
// all round the head, turning the view with the barrel button between rounds. Run it again only
// to change the hairstyle itself (npx tsx scripts/picture-record.ts); `npm run picture` replays it.
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Page } from 'playwright-core';
import { startHarness } from '../e2e/harness.ts';
import { pen } from '../e2e/sketch-pen.ts';

export const VIEWPORT = { width: 900, height: 700 };
/** The picture's view: turned this many degrees from the front. */
export const PICTURE_YAW = 40;
const OUT = resolve(import.meta.dirname, '..', 'docs', 'picture', 'session.json');

type XY = [number, number];
interface Hs {
  pixelOf(p: readonly number[]): XY;
  surfaceHit(o: readonly number[], d: readonly number[]): number[] | null;
  state(): { style: { clusters: unknown[] } };
  sessionLog(): unknown;
}

/** Where the scalp point straight below (x, top, z) shows on screen, or null off the head. */
const scalpPixel = (page: Page, x: number, z: number): Promise<XY | null> =>
  page.evaluate(
    ([x, z]) => {
      const h = (window as unknown as { hairsketch: Hs }).hairsketch;
      const p = h.surfaceHit([x, 40, z], [0, -1, 0]);
      return p ? h.pixelOf(p) : null;
    },
    [x, z] as const,
  );

/** Turns the view about its vertical by `deg` degrees with horizontal barrel drags through the middle. */
export async function turn(page: Page, deg: number): Promise<void> {
  const p = await pen(page);
  const { width, height } = page.viewportSize() ?? VIEWPORT;
  const r = Math.min(width, height) / 2;
  const cx = width / 2,
    cy = height / 2;
  // a drag from -s to +s (in trackball radii) through the centre turns by 2 asin(s)
  for (let left = deg; Math.abs(left) > 1e-6; ) {
    const step = Math.sign(left) * Math.min(40, Math.abs(left));
    const s = Math.sin(((step / 2) * Math.PI) / 180);
    await p.rightDrag([cx - s * r, cy], [cx + s * r, cy], 8);
    left -= step;
  }
}

/**
 * One round of implants seen from the current view: roots along a line of scalp points (x, z),
 * each stroke falling `fall` px and swaying `sway` px sideways as it goes.
 */
async function round(page: Page, roots: [number, number][], fall: number, sway: (i: number) => number): Promise<void> {
  const p = await pen(page);
  for (let i = 0; i < roots.length; i++) {
    const at = await scalpPixel(page, roots[i]![0], roots[i]![1]);
    if (!at) continue;
    const [x, y] = at;
    const dx = sway(i);
    await p.stroke(
      [
        [x, y],
        [x + dx * 0.35, y + fall * 0.3],
        [x + dx * 0.8, y + fall * 0.7],
        [x + dx, y + fall],
      ],
      0.9,
    );
  }
}

const line = (a: [number, number], b: [number, number], n: number): [number, number][] =>
  Array.from({ length: n }, (_, i) => [a[0] + ((b[0] - a[0]) * i) / (n - 1), a[1] + ((b[1] - a[1]) * i) / (n - 1)]);

async function main(): Promise<void> {
  const h = await startHarness();
  try {
    const page = await h.newPage('/', VIEWPORT);
    await page.waitForFunction(() => (window as unknown as { hairsketch?: { ready?: boolean } }).hairsketch?.ready);
    // front: a fringe swept to the sides from a parting
    await round(page, line([-5, 5], [5, 5], 7), 170, (i) => (i - 3) * 35);
    await turn(page, 90);
    // the head's right side (seen from the right)
    await round(page, line([6, 3], [6, -7], 5), 300, (i) => -10 + i * 6);
    await turn(page, 90);
    // the back: long hair from the crown
    await round(page, line([-6, -5], [6, -5], 7), 330, (i) => (i - 3) * 14);
    await round(page, line([-5, -9], [5, -9], 5), 320, (i) => (i - 2) * 18);
    await turn(page, 90);
    // the head's left side
    await round(page, line([-6, -7], [-6, 3], 5), 300, (i) => 10 - i * 6);
    // round to a three-quarter view of the face for the picture
    await turn(page, 90 + PICTURE_YAW);
    const log = await page.evaluate(() => (window as unknown as { hairsketch: Hs }).hairsketch.sessionLog());
    writeFileSync(OUT, `${JSON.stringify(log)}\n`);
    const n = await page.evaluate(
      () => (window as unknown as { hairsketch: Hs }).hairsketch.state().style.clusters.length,
    );
    console.log(`wrote ${OUT}: ${n} clusters`);
  } finally {
    await h.close();
  }
}

if (import.meta.url === `file://${process.argv[1]}`) await main();
