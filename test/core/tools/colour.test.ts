import { describe, expect, it } from 'vitest';
import {
  colourAt,
  hsvToRgb,
  hiddenWheel,
  nextWheel,
  WHEEL_HOLE_PX,
  WHEEL_RADIUS_PX,
} from '../../../src/core/sketch/colour-wheel.ts';
import { colourTool, pickColour } from '../../../src/core/tools/colour.ts';
import { context, line, stroke, styleOf, hanging, run } from '../../support/tools-fixtures.ts';

describe('colour wheel (paper 4.7)', () => {
  it('hue goes round the wheel, saturation grows outwards; the hole and the outside choose nothing', () => {
    expect(colourAt(0, 0)).toBeNull();
    expect(colourAt(WHEEL_HOLE_PX - 1, 0)).toBeNull();
    expect(colourAt(WHEEL_RADIUS_PX + 1, 0)).toBeNull();
    expect(colourAt(NaN, 0)).toBeNull();
    const red = colourAt(WHEEL_RADIUS_PX, 0)!; // rim, to the right: full saturation, hue 0
    expect(red[0]).toBeGreaterThan(0.2);
    expect(red[1]).toBeCloseTo(0, 12);
    expect(red[2]).toBeCloseTo(0, 12);
    const up = colourAt(0, -WHEEL_RADIUS_PX)!; // hue 90, counter-clockwise as seen: yellow-green
    expect(up[1]).toBeGreaterThan(up[2]);
    const inner = colourAt(WHEEL_HOLE_PX + 1, 0)!;
    expect(Math.max(...inner) - Math.min(...inner)).toBeLessThan(0.05); // nearly grey
    for (let a = 0; a < 2 * Math.PI; a += 0.1)
      for (let r = WHEEL_HOLE_PX + 0.5; r <= WHEEL_RADIUS_PX; r += 5) {
        const c = colourAt(r * Math.cos(a), r * Math.sin(a))!;
        for (const v of c) {
          expect(v).toBeGreaterThanOrEqual(0);
          expect(v).toBeLessThanOrEqual(1);
        }
      }
    expect(hsvToRgb(120, 1, 1)).toEqual([0, 1, 0]);
    expect(hsvToRgb(240, 1, 0.5)).toEqual([0, 0, 0.5]);
  });

  it('follows the cursor at level 1 and away from geometry, fixes itself at level 2 or 3', () => {
    let w = nextWheel(hiddenWheel, { x: 50, y: 60, level: null, nearGeometry: false });
    expect(w).toEqual({ visible: true, x: 50, y: 60, fixed: false });
    w = nextWheel(w, { x: 55, y: 62, level: 1, nearGeometry: false });
    expect(w).toEqual({ visible: true, x: 55, y: 62, fixed: false });
    expect(nextWheel(w, { x: 300, y: 300, level: null, nearGeometry: true }).visible).toBe(false);
    w = nextWheel(w, { x: 55, y: 62, level: 2, nearGeometry: false });
    expect(w).toEqual({ visible: true, x: 55, y: 62, fixed: true });
    // While pressed it stays put, even over geometry.
    expect(nextWheel(w, { x: 90, y: 70, level: 2, nearGeometry: true })).toEqual(w);
    // Lifted: it follows again.
    expect(nextWheel(w, { x: 90, y: 70, level: null, nearGeometry: false }).fixed).toBe(false);
    expect(nextWheel(hiddenWheel, { x: 10, y: 10, level: 3, nearGeometry: true }).visible).toBe(false);
    expect(nextWheel(w, { x: NaN, y: 1, level: null, nearGeometry: false })).toBe(w);
  });

  it('a level 2 or 3 colour stroke chooses the colour under its end, relative to where it started', () => {
    const s = stroke(line([100, 100], [100 + 40, 100 - 20], 10), 2);
    expect(pickColour(s)).toEqual(colourAt(40, -20));
    expect(pickColour(stroke(line([100, 100], [100 + 40, 100 - 20], 10), 3))).toEqual(colourAt(40, -20));
    expect(pickColour(stroke(line([100, 100], [140, 80], 10), 1))).toBeNull();
    expect(pickColour(stroke(line([100, 100], [102, 101], 3), 2))).toBeNull(); // in the hole
    expect(pickColour(stroke(line([100, 100], [400, 100], 10), 2))).toBeNull(); // off the wheel
    expect(pickColour(stroke([], 2))).toBeNull();
    const style = styleOf([hanging(1, [0, 0.5, 0.866])]);
    expect(run(colourTool, style, s, context())).toBe(style);
  });
});
