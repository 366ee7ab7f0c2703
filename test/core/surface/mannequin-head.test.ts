// The mannequin (default head version 2): its size and scalp region are the first head's, it is
// closed, and its eyes, ears and neck have the forms an artist expects.
import { describe, expect, it } from 'vitest';
import { createDefaultHead } from '../../../src/core/surface/first-head.ts';
import { createMannequinHead, mannequinShape } from '../../../src/core/surface/mannequin-head.ts';
import { validateMesh, type TriMesh } from '../../../src/core/surface/mesh.ts';
import { scalpWeightOnFace } from '../../../src/core/surface/scalp.ts';
import { Surface } from '../../../src/core/surface/surface.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';

const head = createMannequinHead();
const surface = new Surface(head);
const old = new Surface(createDefaultHead());

function bounds(m: TriMesh, keep: (x: number, y: number, z: number) => boolean = () => true) {
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < m.positions.length; i += 3) {
    const p = [m.positions[i]!, m.positions[i + 1]!, m.positions[i + 2]!] as const;
    if (!keep(p[0], p[1], p[2])) continue;
    for (let d = 0; d < 3; d++) {
      min[d] = Math.min(min[d]!, p[d]!);
      max[d] = Math.max(max[d]!, p[d]!);
    }
  }
  return { min, max };
}

const hit = (s: Surface, o: Vec3, d: Vec3) => s.raycast(o, d)!;

describe('mannequin head', () => {
  it('has the first head size: 23 cm chin to crown, about 15 wide and 20 deep above the ears', () => {
    expect(validateMesh(head)).toBe(head);
    const tris = head.indices.length / 3;
    expect(tris).toBeGreaterThan(20_000);
    expect(tris).toBeLessThan(70_000);
    const all = bounds(head);
    const chin = bounds(head, (x, _y, z) => z > 4 && Math.abs(x) < 2).min[1]!;
    expect(all.max[1]).toBeCloseTo(17, 0);
    expect(all.max[1]! - chin).toBeGreaterThan(22);
    expect(all.max[1]! - chin).toBeLessThan(24);
    const cranium = bounds(head, (_x, y) => y > 6);
    expect(cranium.max[0]! - cranium.min[0]!).toBeGreaterThan(14.3);
    expect(cranium.max[0]! - cranium.min[0]!).toBeLessThan(16.3);
    expect(cranium.max[2]! - cranium.min[2]!).toBeGreaterThan(18.8);
    expect(cranium.max[2]! - cranium.min[2]!).toBeLessThan(20.8);
  });

  it('is closed (the neck ends in a flat cut) with normals pointing out', () => {
    const count = new Map<number, number>();
    const I = head.indices,
      n = head.positions.length / 3;
    for (let t = 0; t < I.length; t += 3)
      for (let e = 0; e < 3; e++) {
        const a = I[t + e]!,
          b = I[t + ((e + 1) % 3)]!;
        const k = Math.min(a, b) * n + Math.max(a, b);
        count.set(k, (count.get(k) ?? 0) + 1);
      }
    for (const c of count.values()) expect(c).toBe(2);
    // the cut: seen from below, a flat disc at y = -16 facing down, wider than the neck above it
    const base = hit(surface, [0, -40, -2], [0, 1, 0]);
    expect(base.point[1]).toBeCloseTo(-16, 1);
    expect(base.normal[1]).toBeLessThan(-0.99);
    const width = (y: number) => hit(surface, [30, y, -2], [-1, 0, 0]).point[0];
    expect(width(-15)).toBeGreaterThan(width(-9) + 0.8); // the neck widens towards the shoulders
    expect(hit(surface, [0, 40, 0], [0, -1, 0]).normal[1]).toBeGreaterThan(0.9);
    expect(hit(surface, [0, 10, 40], [0, 0, -1]).normal[2]).toBeGreaterThan(0.5);
  });

  it('has open eyes: the eyeball lies behind the lids, with the opening wider than tall', () => {
    for (const side of [-1, 1]) {
      const ball = hit(surface, [side * 3.05, 4.95, 40], [0, 0, -1]).point[2];
      for (const dy of [0.95, -0.9])
        expect(hit(surface, [side * 3.05, 4.95 + dy, 40], [0, 0, -1]).point[2]).toBeGreaterThan(ball + 0.1);
      // across the opening the eyeball shows over 2 cm; up and down only about 1 cm
      const open = (dx: number, dy: number) =>
        Math.abs(hit(surface, [side * (3.05 + dx), 4.95 + dy, 40], [0, 0, -1]).point[2] - ball) < 0.2;
      expect(open(0.8, 0)).toBe(true);
      expect(open(-0.8, 0)).toBe(true);
      expect(open(0, 0.8)).toBe(false);
    }
  });

  it('has ears with a rim around a bowl, standing off the head', () => {
    for (const side of [-1, 1]) {
      const out = (y: number, z: number) => Math.abs(hit(surface, [side * 30, y, z], [-side, 0, 0]).point[0]);
      const bowl = out(4, -1);
      // the rim at the back stands further out than the bowl in front of it
      expect(out(4, -2.5)).toBeGreaterThan(bowl + 0.3);
      // and off the head: behind the ear, the head is well inside the rim
      expect(out(4, -3.5)).toBeLessThan(out(4, -2.5) - 0.8);
    }
  });

  it('marks the same scalp region as the first head', () => {
    // rays from all around at the head's centre: the scalp (weight over a half) agrees
    let agree = 0,
      total = 0;
    for (let i = 0; i < 400; i++) {
      const y = 1 - (2 * (i + 0.5)) / 400,
        r = Math.sqrt(1 - y * y),
        a = i * 2.399963;
      const dir: Vec3 = [-r * Math.cos(a), -y, -r * Math.sin(a)];
      const o: Vec3 = [-dir[0] * 40, 6 - dir[1] * 40, -dir[2] * 40];
      const w = (s: Surface) => {
        const h = s.raycast(o, dir);
        return h ? scalpWeightOnFace(s.mesh, h.faceIndex, h.point) > 0.5 : false;
      };
      total++;
      if (w(surface) === w(old)) agree++;
    }
    expect(agree / total).toBeGreaterThan(0.97);
    const w = (o: Vec3, d: Vec3) => {
      const h = hit(surface, o, d);
      return scalpWeightOnFace(surface.mesh, h.faceIndex, h.point);
    };
    expect(w([0, 40, 0], [0, -1, 0])).toBe(1);
    expect(w([0, 8, -40], [0, 0, 1])).toBe(1);
    expect(w([0, 5, 40], [0, 0, -1])).toBe(0);
    expect(w([40, 4, -1], [-1, 0, 0])).toBe(0); // the ear
  });

  it('is deterministic, takes its parameters within range, and its shape is negative inside', () => {
    const again = createMannequinHead();
    expect(Buffer.from(again.positions.buffer).equals(Buffer.from(head.positions.buffer))).toBe(true);
    expect(Buffer.from(again.indices.buffer).equals(Buffer.from(head.indices.buffer))).toBe(true);
    const coarse = createMannequinHead({ cell: 0.6, neckBottom: -12 });
    expect(coarse.indices.length).toBeLessThan(head.indices.length / 2);
    expect(bounds(coarse).min[1]).toBeCloseTo(-12, 1);
    expect(createMannequinHead({ cell: Number.NaN, neckBottom: -1e9 }).positions.every(Number.isFinite)).toBe(true);
    expect(mannequinShape(0, 5, 0)).toBeLessThan(0);
    expect(mannequinShape(0, 30, 0)).toBeGreaterThan(0);
  });
});
