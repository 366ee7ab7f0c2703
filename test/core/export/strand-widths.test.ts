// One strand width for the page and the files (issue 21): the USD and Alembic exports write, at
// each point, the width the page's strand covers there (hair/strand-width.ts), and the shaders
// draw the ribbon and the tip fade from the same numbers.
import { describe, expect, it } from 'vitest';
import { exportUsd } from '../../../src/core/export/usd.ts';
import { strandWidths } from '../../../src/core/export/curves.ts';
import { ribbonWidthCm, STRAND_WIDTH, strandWidthCm, tipFade } from '../../../src/core/hair/strand-width.ts';
import { HAIR_FRAG, HAIR_VERT } from '../../../src/render/shaders.ts';
import { handMadeExport } from '../../support/export-inputs.ts';
import { NEW_FILL } from '../../../src/core/profile/profile.ts';

describe('strand widths', () => {
  it('taper from 0.04 cm at the root to a fifth over the outer half, the tip fades to 15 %, a fibre is 82 % opaque', () => {
    expect(ribbonWidthCm(0)).toBe(0.04);
    expect(strandWidthCm(0)).toBeCloseTo(0.04 * 0.82, 12);
    expect(strandWidthCm(0.45)).toBeCloseTo(0.04 * 0.82, 12);
    expect(ribbonWidthCm(1)).toBeCloseTo(0.008, 12);
    expect(tipFade(0.82)).toBe(1);
    expect(strandWidthCm(1)).toBeCloseTo(0.04 * 0.2 * 0.15 * 0.82, 12);
    for (let u = 0; u < 1; u += 0.01) expect(strandWidthCm(u + 0.01)).toBeLessThanOrEqual(strandWidthCm(u));
  });

  it('the USD file of hair made with fill version 2 carries them at every point, to 4 decimals; older hair the first widths', () => {
    const { style: older, strands, mesh } = handMadeExport(9, 3);
    const made = { ...older, fill: { ...NEW_FILL, on: false } };
    const widthsOf = (style: typeof older) => {
      const text = new TextDecoder().decode(exportUsd({ style, mesh, mode: 'strands', strands }));
      const counts = /int\[\] curveVertexCounts = \[([^\]]*)\]/.exec(text)![1]!.split(',').map(Number);
      const widths = /float\[\] widths = \[([^\]]*)\]/.exec(text)![1]!.split(',').map(Number);
      expect(widths).toHaveLength(counts.reduce((a, b) => a + b, 0));
      return { counts, widths };
    };
    for (const [style, page] of [
      [made, true],
      [older, false],
    ] as const) {
      const { counts, widths } = widthsOf(style);
      let o = 0;
      for (const n of counts) {
        const row = strandWidths(n, page);
        for (let j = 0; j < n; j++) expect(Math.abs(widths[o + j]! - row[j]!)).toBeLessThanOrEqual(0.00005);
        o += n;
      }
      expect(widths[0]).toBeCloseTo(page ? 0.0328 : 0.008, 6);
    }
  });

  it('the shaders draw the same taper, tip fade and opacity', () => {
    const W = STRAND_WIDTH;
    expect(HAIR_VERT).toContain(`uWidth * (1.0 - ${1 - W.tipShare} * smoothstep(${W.taperFrom}, 1.0, u))`);
    expect(HAIR_FRAG).toContain(`float tip = 1.0 - ${1 - W.fadeTo} * smoothstep(${W.fadeFrom}, 1.0, u);`);
    expect(HAIR_FRAG).toContain(`return clamp(${W.opacity} * coverage * tip * edge, 0.0, 1.0);`);
  });
});
