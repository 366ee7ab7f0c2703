import { describe, expect, it } from 'vitest';
import { DRAWN, GESTURES, confusion, formatConfusion } from '../../../support/confusion.ts';

// Held-out seeds: the thresholds were set while looking at seeds 2026 and 77 (see README,
// "Stroke grammar", and docs/gestures.md); these test other strokes from the same generator.
describe('confusion of the recognizer on realistic synthetic strokes', () => {
  it('recognizes each kind at least 95% of the time, combing strokes 98% as smooth (200 per kind, realistic noise)', () => {
    const c = confusion(200, 31337, 1);
    for (const g of GESTURES) expect(c.accuracy[g], `${g}\n${formatConfusion(c)}`).toBeGreaterThanOrEqual(0.95);
    // Braces, S-curves with cusps and hooked waves read as smooth, hardly ever as a scribble.
    expect(c.accuracy.comb, formatConfusion(c)).toBeGreaterThanOrEqual(0.98);
    expect(c.counts.comb.scribble, formatConfusion(c)).toBeLessThanOrEqual(2);
    // Rows add up: every stroke got exactly one gesture.
    for (const g of DRAWN) expect(Object.values(c.counts[g]).reduce((a, b) => a + b, 0)).toBe(200);
  });

  it('under doubled noise, loops and scribbles stay above 85%, straight strokes above 70%, combing strokes 90%', () => {
    const c = confusion(200, 4242, 2);
    const floors: Record<string, number> = {
      tap: 0.9,
      straight: 0.7,
      smooth: 0.9,
      circle: 0.85,
      twirl: 0.85,
      scribble: 0.85,
      comb: 0.9,
    };
    for (const g of DRAWN) expect(c.accuracy[g], `${g}\n${formatConfusion(c)}`).toBeGreaterThanOrEqual(floors[g]);
  });
});
