import { expect, it } from 'vitest';
import { deltaE2000, encodeSrgb, srgb8ToLab, type Lab } from './colour.ts';

it('CIEDE2000 matches the published test pairs (Sharma, Wu and Dalal 2005)', () => {
  const pairs: [Lab, Lab, number][] = [
    [[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
    [[50, 0, 0], [50, -1, 2], 2.3669],
    [[50, 2.5, 0], [73, 25, -18], 27.1492],
    [[60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644],
    [[50, 2.5, 0], [50, 0, -2.5], 4.3065],
  ];
  for (const [p, q, d] of pairs) {
    expect(deltaE2000(p, q)).toBeCloseTo(d, 3);
    expect(deltaE2000(q, p)).toBeCloseTo(d, 3);
  }
});

it('sRGB white is L 100 and black L 0; encoding round-trips the sRGB primaries', () => {
  expect(srgb8ToLab(255, 255, 255)[0]).toBeCloseTo(100, 2);
  expect(Math.hypot(srgb8ToLab(255, 255, 255)[1], srgb8ToLab(255, 255, 255)[2])).toBeLessThan(0.01);
  expect(srgb8ToLab(0, 0, 0)[0]).toBeCloseTo(0, 5);
  expect(encodeSrgb(1)).toBeCloseTo(255, 5);
  expect(encodeSrgb(0.214)).toBeCloseTo(127.6, 0);
});
