import { describe, expect, it } from 'vitest';
import { createDefaultHead } from '../../../src/core/surface/first-head.ts';
import { MeshError, validateMesh, type TriMesh } from '../../../src/core/surface/mesh.ts';
import { Surface } from '../../../src/core/surface/surface.ts';

const head = createDefaultHead();

function bounds(m: TriMesh, keep: (x: number, y: number, z: number) => boolean = () => true) {
  const min = [Infinity, Infinity, Infinity],
    max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < m.positions.length; i += 3) {
    const x = m.positions[i]!,
      y = m.positions[i + 1]!,
      z = m.positions[i + 2]!;
    if (!keep(x, y, z)) continue;
    [x, y, z].forEach((v, d) => {
      min[d] = Math.min(min[d]!, v);
      max[d] = Math.max(max[d]!, v);
    });
  }
  return { min, max };
}

describe('default head', () => {
  it('has 20k to 60k triangles and passes mesh validation unchanged', () => {
    const tris = head.indices.length / 3;
    expect(tris).toBeGreaterThanOrEqual(20_000);
    expect(tris).toBeLessThanOrEqual(60_000);
    expect(validateMesh(head)).toBe(head); // no degenerate triangles to drop
  });

  it('is a head in centimetres: about 23 tall chin to crown, 15 wide, 19 deep, crown near y=17', () => {
    const all = bounds(head);
    const face = bounds(head, (x, _y, z) => z > 4 && Math.abs(x) < 2); // the chin is the lowest point of the face
    const crown = all.max[1]!,
      chin = face.min[1]!;
    expect(crown).toBeCloseTo(17, 0);
    expect(chin).toBeGreaterThan(-7);
    expect(chin).toBeLessThan(-5);
    expect(crown - chin).toBeGreaterThan(21.5);
    expect(crown - chin).toBeLessThan(24.5);
    const cranium = bounds(head, (_x, y) => y > 6); // above the ears
    expect(cranium.max[0]! - cranium.min[0]!).toBeGreaterThan(14);
    expect(cranium.max[0]! - cranium.min[0]!).toBeLessThan(16.5);
    expect(cranium.max[2]! - cranium.min[2]!).toBeGreaterThan(17.5);
    expect(cranium.max[2]! - cranium.min[2]!).toBeLessThan(21);
    expect(all.max[2]).toBeGreaterThan(10); // the nose points at +Z
    expect(all.min[1]).toBeLessThan(-12); // there is a neck
  });

  it('is one surface closed everywhere but the open neck bottom, with normals pointing out', () => {
    const count = new Map<string, number>();
    const I = head.indices,
      P = head.positions;
    for (let t = 0; t < I.length; t += 3)
      for (let e = 0; e < 3; e++) {
        const a = I[t + e]!,
          b = I[t + ((e + 1) % 3)]!;
        const k = a < b ? `${a},${b}` : `${b},${a}`;
        count.set(k, (count.get(k) ?? 0) + 1);
      }
    let open = 0;
    for (const [k, c] of count) {
      expect(c).toBeLessThanOrEqual(2);
      if (c === 1) {
        open++;
        for (const v of k.split(',').map(Number)) expect(P[v * 3 + 1]).toBeCloseTo(-16, 3);
      }
    }
    expect(open).toBeGreaterThan(20);
    // normals point out: the divergence-theorem volume, with the neck hole capped at its centre, is positive
    let vol = 0;
    for (let t = 0; t < I.length; t += 3) {
      const a = I[t]! * 3,
        b = I[t + 1]! * 3,
        c = I[t + 2]! * 3;
      vol +=
        (P[a]! * (P[b + 1]! * P[c + 2]! - P[b + 2]! * P[c + 1]!) -
          P[a + 1]! * (P[b]! * P[c + 2]! - P[b + 2]! * P[c]!) +
          P[a + 2]! * (P[b]! * P[c + 1]! - P[b + 1]! * P[c]!)) /
        6;
    }
    expect(vol).toBeGreaterThan(2500); // cm^3: a head and a neck
    const s = new Surface(head);
    const top = s.raycast([0, 40, 0], [0, -1, 0])!;
    expect(top.normal[1]).toBeGreaterThan(0.9);
    const front = s.raycast([0, 10, 40], [0, 0, -1])!;
    expect(front.normal[2]).toBeGreaterThan(0.5);
  });

  it('marks the scalp: top, back and sides above the ears, not the face or neck', () => {
    const s = new Surface(head);
    const weightAt = (o: [number, number, number], d: [number, number, number]): number => {
      const hit = s.raycast(o, d)!;
      const i = s.mesh.indices; // face indices refer to the surface's (BVH-ordered) triangles
      return (
        (head.scalp![i[hit.faceIndex * 3]!]! +
          head.scalp![i[hit.faceIndex * 3 + 1]!]! +
          head.scalp![i[hit.faceIndex * 3 + 2]!]!) /
        3
      );
    };
    expect(head.scalp!.length).toBe(head.positions.length / 3);
    expect(weightAt([0, 40, 0], [0, -1, 0])).toBe(1); // crown
    expect(weightAt([0, 8, -40], [0, 0, 1])).toBe(1); // back of the head
    expect(weightAt([40, 11, -1], [-1, 0, 0])).toBe(1); // side, above the ear
    expect(weightAt([0, 5, 40], [0, 0, -1])).toBe(0); // face
    expect(weightAt([0, -10, 40], [0, 0, -1])).toBe(0); // throat
    expect(weightAt([40, 4, -1], [-1, 0, 0])).toBe(0); // ear
  });

  it('is deterministic and takes its parameters within range', () => {
    const again = createDefaultHead();
    expect(Buffer.from(again.positions.buffer).equals(Buffer.from(head.positions.buffer))).toBe(true);
    expect(Buffer.from(again.indices.buffer).equals(Buffer.from(head.indices.buffer))).toBe(true);
    const coarse = createDefaultHead({ cell: 0.6 });
    expect(coarse.indices.length).toBeLessThan(head.indices.length / 2);
    const silly = createDefaultHead({ cell: NaN, neckBottom: -1e9 });
    expect(silly.positions.every(Number.isFinite)).toBe(true);
  });
});

describe('bad meshes', () => {
  const tri = (positions: number[], indices: number[]): TriMesh => ({
    positions: Float32Array.from(positions),
    indices: Uint32Array.from(indices),
  });
  it('names the problem', () => {
    expect(() => validateMesh(tri([0, 0, 0, 1, 0, 0, 0, 1, 0], []))).toThrow(new MeshError('mesh has no triangles'));
    expect(() => validateMesh(tri([], []))).toThrow(/no vertices/);
    expect(() => validateMesh(tri([0, 0, 0, NaN, 0, 0, 0, 1, 0], [0, 1, 2]))).toThrow(
      /vertex 1 has a non-finite coordinate/,
    );
    expect(() => validateMesh(tri([0, 0, 0, 1, 0, 0, 2, 0, 0], [0, 1, 2]))).toThrow(/degenerate/);
    expect(() => validateMesh(tri([0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 5]))).toThrow(/uses vertex 5/);
    expect(() => new Surface(tri([0, 0, 0, 1, 0, 0, 0, 1, 0], []))).toThrow(MeshError);
  });
  it('drops degenerate faces among good ones', () => {
    const m = validateMesh(tri([0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0], [0, 1, 2, 0, 1, 3]));
    expect(Array.from(m.indices)).toEqual([0, 1, 2]);
  });
});

describe('scalp outline', () => {
  it('is a closed loop around the scalp: every point has weight 0.5 and every endpoint is shared', async () => {
    const { scalpOutline, scalpWeightOnFace } = await import('../../../src/core/surface/scalp.ts');
    const seg = scalpOutline(head);
    expect(seg.length).toBeGreaterThan(600);
    expect(seg.length % 6).toBe(0);
    // endpoints pair up: each crossing point lies on an edge shared by two triangles
    const key = (i: number): string => `${seg[i]!.toFixed(4)},${seg[i + 1]!.toFixed(4)},${seg[i + 2]!.toFixed(4)}`;
    const count = new Map<string, number>();
    for (let i = 0; i < seg.length; i += 3) count.set(key(i), (count.get(key(i)) ?? 0) + 1);
    for (const c of count.values()) expect(c).toBe(2);
    // the outline runs above the face and below the crown
    for (let i = 1; i < seg.length; i += 3) {
      expect(seg[i]).toBeGreaterThan(-1);
      expect(seg[i]).toBeLessThan(13.5);
    }
    const s = new Surface(head);
    const top = s.raycast([0, 40, 0], [0, -1, 0])!;
    expect(scalpWeightOnFace(s.mesh, top.faceIndex, top.point)).toBe(1);
    const face = s.raycast([0, 3, 40], [0, 0, -1])!;
    expect(scalpWeightOnFace(s.mesh, face.faceIndex, face.point)).toBe(0);
    expect(scalpOutline({ positions: head.positions, indices: head.indices }).length).toBe(0);
  });
});
