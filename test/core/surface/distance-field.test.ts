import { existsSync, readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import {
  buildDistanceField,
  exactSignedDistance,
  GridDistanceField,
  type DistanceField,
} from '../../../src/core/surface/distance-field.ts';
import type { TriMesh } from '../../../src/core/surface/mesh.ts';
import { buildPseudoNormals } from '../../../src/core/surface/pseudo-normals.ts';
import { Surface } from '../../../src/core/surface/surface.ts';
import { HEADS } from '../../support/paths.ts';
import { runs } from '../../support/fc-runs.ts';

/** A UV sphere of radius r; `upTo` < PI leaves it open at the bottom (a cap, like a head without neck). */
function sphereMesh(r: number, upTo = Math.PI, rings = 40, segs = 64): TriMesh {
  const pos: number[] = [],
    idx: number[] = [];
  pos.push(0, r, 0);
  for (let i = 1; i <= rings; i++) {
    const th = (upTo * i) / rings;
    for (let j = 0; j < segs; j++) {
      const ph = (2 * Math.PI * j) / segs;
      pos.push(r * Math.sin(th) * Math.sin(ph), r * Math.cos(th), r * Math.sin(th) * Math.cos(ph));
    }
  }
  const closed = upTo >= Math.PI;
  const ringStart = (i: number): number => 1 + (i - 1) * segs;
  for (let j = 0; j < segs; j++) idx.push(0, ringStart(1) + j, ringStart(1) + ((j + 1) % segs));
  const last = closed ? rings - 1 : rings;
  for (let i = 1; i < last; i++)
    for (let j = 0; j < segs; j++) {
      const a = ringStart(i) + j,
        b = ringStart(i) + ((j + 1) % segs),
        c = ringStart(i + 1) + j,
        d = ringStart(i + 1) + ((j + 1) % segs);
      idx.push(a, c, d, a, d, b);
    }
  if (closed) {
    // the last ring sits at the south pole: drop it and close the fan
    pos.length = ringStart(rings) * 3;
    pos.push(0, -r, 0);
    const s = pos.length / 3 - 1;
    for (let j = 0; j < segs; j++) idx.push(ringStart(rings - 1) + j, s, ringStart(rings - 1) + ((j + 1) % segs));
  }
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(idx) };
}

function readObj(path: string): TriMesh {
  const pos: number[] = [],
    idx: number[] = [];
  for (const line of readFileSync(path, 'utf8').split('\n')) {
    const p = line.trim().split(/\s+/);
    if (p[0] === 'v') pos.push(Number(p[1]), Number(p[2]), Number(p[3]));
    else if (p[0] === 'f') {
      const v = p.slice(1).map((t) => parseInt(t, 10) - 1);
      for (let i = 1; i + 1 < v.length; i++) idx.push(v[0]!, v[i]!, v[i + 1]!);
    }
  }
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(idx) };
}

interface Case {
  readonly name: string;
  readonly surface: Surface;
  readonly field: GridDistanceField;
}

function makeCase(name: string, mesh: TriMesh): Case {
  const surface = new Surface(mesh);
  return { name, surface, field: buildDistanceField(surface) };
}

/**
 * The field against the exact signed distance (closest point by BVH, sign by pseudo-normal) at
 * random points of its box. Near where the sign itself jumps (beyond a hole's rim the inside and
 * outside meet off the surface) trilinear interpolation cannot follow, so points whose cell
 * corners disagree in sign are left out.
 */
function checkAgainstExact(c: Case, count = 150): void {
  const pn = buildPseudoNormals(c.surface.mesh);
  const exact = (x: number, y: number, z: number): number => exactSignedDistance(c.surface, pn, x, y, z, null);
  const { min, max } = c.field.bounds;
  const h = c.field.grid.cell;
  const u = fc.double({ min: 0, max: 1, noNaN: true });
  fc.assert(
    fc.property(u, u, u, (a, b, cc) => {
      const x = min[0] + (max[0] - min[0]) * a,
        y = min[1] + (max[1] - min[1]) * b,
        z = min[2] + (max[2] - min[2]) * cc;
      const ref = exact(x, y, z);
      const got = c.field.distance(x, y, z);
      const i = Math.floor((x - min[0]) / h),
        j = Math.floor((y - min[1]) / h),
        k = Math.floor((z - min[2]) / h);
      const corners = [0, 1].flatMap((di) =>
        [0, 1].flatMap((dj) =>
          [0, 1].map((dk) => exact(min[0] + (i + di) * h, min[1] + (j + dj) * h, min[2] + (k + dk) * h)),
        ),
      );
      fc.pre(corners.every((d) => d > 0) || corners.every((d) => d < 0));
      expect(Math.sign(got)).toBe(Math.sign(ref));
      // exact in the band, propagated closest points further out: within half a cell
      expect(Math.abs(got - ref)).toBeLessThan(0.5 * h);
    }),
    { numRuns: runs(count) },
  );
}

describe('distance field', () => {
  const head = defaultSurface('first');
  const headCase: Case = { name: 'default head', surface: head.surface, field: head.field };

  it('matches exact signed distances on the default head (open at the neck)', () => {
    checkAgainstExact(headCase);
  });

  it('matches on a closed sphere and on an open cap, and the cap is open: below it is outside', () => {
    const closed = makeCase('sphere', sphereMesh(8));
    checkAgainstExact(closed);
    // the centre is a kink of the distance (every direction is closest): trilinear rounds it off by up to a cell
    expect(Math.abs(closed.field.distance(0, 0, 0) + 8)).toBeLessThan(closed.field.grid.cell);
    expect(closed.field.distance(0, 12, 0)).toBeCloseTo(4, 1);
    const cap = makeCase('cap', sphereMesh(8, Math.PI * 0.6));
    checkAgainstExact(cap);
    expect(cap.field.distance(0, 5, 0)).toBeLessThan(0); // under the dome
    expect(cap.field.distance(0, -9, 0)).toBeGreaterThan(0); // below the opening
  });

  it('scales with the mesh: a head in millimetres or metres gives the same field in its units', () => {
    const s = new Surface(sphereMesh(8));
    const f = buildDistanceField(s);
    for (const k of [0.01, 10]) {
      const m = sphereMesh(8 * k);
      const fk = buildDistanceField(new Surface(m));
      expect(fk.grid.dims).toEqual(f.grid.dims);
      for (const p of [
        [0, 0, 0],
        [3, 4, 5],
        [0, 10, 1],
        [-7, 2, 2],
      ] as const)
        expect(fk.distance(p[0] * k, p[1] * k, p[2] * k) / k).toBeCloseTo(f.distance(p[0], p[1], p[2]), 3);
    }
  });

  it('caps its node count and follows options', () => {
    const s = new Surface(sphereMesh(8));
    const f = buildDistanceField(s, { maxNodes: 20_000 });
    expect(f.grid.dims[0] * f.grid.dims[1] * f.grid.dims[2]).toBeLessThanOrEqual(20_000);
    const fine = buildDistanceField(s, { cell: 0.01, maxNodes: 100_000 });
    expect(fine.grid.values.length).toBeLessThanOrEqual(100_000);
    expect(f.distance(0, 12, 0)).toBeCloseTo(4, 0);
  });

  it('has a unit gradient pointing away from the surface, and falls back to exact queries outside its box', () => {
    const f: DistanceField = head.field;
    const g = [0, 0, 0];
    const d = f.gradient(0, 25, -1, g);
    expect(d).toBeGreaterThan(5);
    expect(Math.hypot(g[0]!, g[1]!, g[2]!)).toBeCloseTo(1, 6);
    expect(g[1]).toBeGreaterThan(0.9);
    f.gradient(0, 10, -1, g); // deep inside: the gradient points out, to the nearest surface
    expect(Math.hypot(g[0]!, g[1]!, g[2]!)).toBeCloseTo(1, 6);
    const far = f.distance(0, 200, 0);
    expect(far).toBeCloseTo(200 - 17, 0);
    const gf = [0, 0, 0];
    f.gradient(300, 0, 0, gf);
    expect(gf[0]).toBeGreaterThan(0.99);
    expect(f.distance(NaN, 0, 0)).toBe(Infinity);
  });

  it('rebuilt from its grid alone (as a worker does) gives the same values inside the box', () => {
    const copy = new GridDistanceField(head.field.grid);
    const pts: [number, number, number][] = [
      [0, 17, 0],
      [3, 2, 9],
      [-6, -10, -3],
      [0, 0, 0],
    ];
    for (const p of pts) expect(copy.distance(...p)).toBe(head.field.distance(...p));
    expect(copy.distance(0, 500, 0)).toBeGreaterThan(0);
  });

  const fixtures = HEADS;
  for (const name of ['ict-facekit-head.obj', 'makehuman-head.obj']) {
    it.skipIf(!existsSync(`${fixtures}/${name}`))(`matches on the real mesh ${name} (quads, open, own units)`, () => {
      checkAgainstExact(makeCase(name, readObj(`${fixtures}/${name}`)), 100);
    });
  }
});
