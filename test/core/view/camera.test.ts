import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { defaultCamera, pixelRay, project, trackball, unproject } from '../../../src/core/view/camera.ts';

describe('camera', () => {
  it('unproject inverts project', () => {
    const cam = defaultCamera(800, 600);
    fc.assert(
      fc.property(
        fc.double({ min: -20, max: 20, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
        (x, y, z) => {
          const p = project(cam, [x, y, z]);
          const q = unproject(cam, p.x, p.y, p.depth);
          expect(Math.hypot(q[0] - x, q[1] - y, q[2] - z)).toBeLessThan(1e-9);
        },
      ),
    );
  });
  it('the ray through a projected point passes through it', () => {
    const cam = defaultCamera(800, 600);
    const p = project(cam, [3, 4, 5]);
    const r = pixelRay(cam, p.x, p.y);
    const t = Math.hypot(3 - r.origin[0], 4 - r.origin[1], 5 - r.origin[2]);
    const q = [r.origin[0] + r.dir[0] * t, r.origin[1] + r.dir[1] * t, r.origin[2] + r.dir[2] * t];
    expect(Math.hypot(q[0]! - 3, q[1]! - 4, q[2]! - 5)).toBeLessThan(1e-9);
  });
  it('trackball keeps the distance to the target and turns the view', () => {
    const cam = defaultCamera(800, 600);
    const c2 = trackball(cam, 400, 300, 500, 300, false);
    const d0 = Math.hypot(...(cam.eye.map((v, i) => v - cam.target[i]!) as [number, number, number]));
    const d1 = Math.hypot(...(c2.eye.map((v, i) => v - c2.target[i]!) as [number, number, number]));
    expect(d1).toBeCloseTo(d0, 9);
    // dragging right turns the head to the right: the camera moves to the head's left (-x)
    expect(c2.eye[0]).toBeLessThan(-1);
  });

  it('trackball version 2 turns as version 1 does, to within rounding, using no Math trig', () => {
    const cam = defaultCamera(800, 600);
    const px = fc.double({ min: -200, max: 1000, noNaN: true });
    fc.assert(
      fc.property(px, px, px, px, (x0, y0, x1, y1) => {
        const a = trackball(cam, x0, y0, x1, y1, false),
          b = trackball(cam, x0, y0, x1, y1, true);
        for (const k of ['eye', 'up'] as const)
          for (let i = 0; i < 3; i++) expect(Math.abs(a[k][i]! - b[k][i]!)).toBeLessThan(1e-12 * 62);
      }),
    );
    // Math.atan2, cos and sin round differently in Chromium and Node; version 2 never calls them
    const saved = { atan2: Math.atan2, cos: Math.cos, sin: Math.sin };
    try {
      Object.assign(Math, { atan2: () => NaN, cos: () => NaN, sin: () => NaN });
      const t = trackball(cam, 400, 300, 520, 280, true);
      expect(t.eye.every(Number.isFinite) && t.up.every(Number.isFinite)).toBe(true);
    } finally {
      Object.assign(Math, saved);
    }
  });
});
