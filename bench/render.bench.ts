// Render benchmark: /bench.html?strands=N in headless Chromium (SwiftShader, software WebGL2:
// only the ratios between the figures mean anything). Median ms per frame with the GPU work
// finished, for a still frame (shadow maps reused) and, at 100k, a frame that re-renders the
// shadow maps as an edit or a camera turn does.
import { startHarness } from '../e2e/harness.ts';
import type { BenchResult } from '../src/render/bench-page.ts';

// [name, strands, still frames, shadow frames, transparency]: few frames, since software WebGL
// is slow. The hair blends with weighted blended OIT; 100k_msaa is the same scene drawn as
// opaque MSAA ribbons (the renderer before OIT), for the cost of the transparency.
const SIZES: [string, number, number, number, 'oit' | 'msaa'][] = [
  ['10k', 10_000, 3, 0, 'oit'],
  ['50k', 50_000, 1, 0, 'oit'],
  ['100k', 100_000, 1, 1, 'oit'],
  ['100k_msaa', 100_000, 1, 0, 'msaa'],
];

export async function run(): Promise<Record<string, number>> {
  const h = await startHarness();
  const out: Record<string, number> = {};
  try {
    for (const [name, n, frames, shadowFrames, transparency] of SIZES) {
      const page = await h.newPage(
        `/bench.html?strands=${n}&frames=${frames}&shadowFrames=${shadowFrames}&w=320&h=240&transparency=${transparency}`,
        { width: 320, height: 280 },
      );
      await page.waitForFunction(() => window.benchResult || window.benchError, null, { timeout: 600_000 });
      const r = await page.evaluate(() => window.benchResult ?? window.benchError);
      if (!r || typeof r === 'string') throw new Error(`render bench at ${n} strands: ${r}`);
      const res = r as BenchResult;
      out[`render${name}_ms`] = res.frameMs;
      if (name === '100k') out.render100k_shadowed_ms = res.shadowedFrameMs;
      await page.close();
    }
  } finally {
    await h.close();
  }
  return out;
}
