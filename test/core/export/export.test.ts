import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { strandCount } from '../../../src/core/hair/cluster.ts';
import { ByteWriter } from '../../../src/core/export/byte-writer.ts';
import { demoProject } from '../../support/demo-project.ts';
import { exportObj } from '../../../src/core/export/obj.ts';
import type { ClusterStrands } from '../../../src/core/strands/types.ts';
import { runs } from '../../support/fc-runs.ts';

describe('number writing', () => {
  it('writes any number to within half a micrometre, and integers exactly', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), fc.integer({ min: -2e9, max: 2e9 }), (x, i) => {
        const w = new ByteWriter(4);
        w.num(x).byte(32).int(i);
        const [a, b] = w.toString().split(' ');
        expect(Math.abs(Number(a) - x)).toBeLessThanOrEqual(0.00005 + Math.abs(x) * 1e-15);
        expect(a).toMatch(/^-?\d+(\.\d{0,3}[1-9])?$/);
        expect(Number(b)).toBe(i);
      }),
      { numRuns: runs(2000) },
    );
  });
  it('a run of points writes the same text as point after point', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -3e5, max: 3e5, noNaN: true }), { minLength: 3, maxLength: 60 }), (xs) => {
        const a = xs.slice(0, xs.length - (xs.length % 3));
        const one = new ByteWriter(8),
          each = new ByteWriter(8);
        one.vec3s(a, 0, a.length / 3);
        for (let i = 0; i < a.length; i += 3) {
          if (i) each.text(', ');
          each.vec3(a[i]!, a[i + 1]!, a[i + 2]!);
        }
        expect(one.toString()).toBe(each.toString());
      }),
    );
  });
  it('falls back to String() for huge or non-finite numbers', () => {
    expect(new ByteWriter().num(1e12).byte(32).num(-Infinity).toString()).toBe('1000000000000 -Infinity');
    expect(new ByteWriter().num(-0.00001).byte(32).num(-0.25).toString()).toBe('0 -0.25');
  });
});

describe('OBJ export', () => {
  const p = demoProject({ clusters: 5, points: 4, density: 0.02 });
  const mesh = {
    positions: new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10]),
    indices: new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]),
  };
  const strands = new Map<number, ClusterStrands>(
    p.style.clusters.map((c) => {
      const n = strandCount(c.density),
        m = c.points.length;
      const positions = new Float32Array(n * m * 3).map(
        (_, k) => c.points[Math.floor(k / 3) % m]![k % 3] + Math.floor(k / (3 * m)) * 0.01,
      );
      return [c.id, { clusterId: c.id, strandCount: n, pointsPerStrand: m, positions }];
    }),
  );

  function parse(text: string) {
    const v: number[][] = [],
      f: number[][] = [],
      l: number[][] = [],
      g: string[] = [];
    for (const line of text.split('\n')) {
      const [k, ...rest] = line.split(' ');
      if (k === 'v') v.push(rest.map(Number));
      else if (k === 'f') f.push(rest.map(Number));
      else if (k === 'l') l.push(rest.map(Number));
      else if (k === 'g') g.push(rest[0]!);
    }
    return { v, f, l, g };
  }

  it('writes the mesh as faces and every strand as a polyline in its cluster group', () => {
    const o = parse(
      new TextDecoder().decode(
        exportObj({ style: p.style, mesh, mode: 'strands', strands: { clusters: strands, fill: new Map() } }),
      ),
    );
    const n = p.style.clusters.reduce((a, c) => a + strandCount(c.density), 0);
    expect(o.f.length).toBe(4);
    expect(o.l.length).toBe(n);
    expect(o.v.length).toBe(4 + n * 4);
    expect(o.g).toEqual(p.style.clusters.map((c) => `cluster_${c.id}`));
    // Every polyline runs through its own 4 fresh vertices, and they are the strand's points.
    let next = 5;
    for (const line of o.l) {
      expect(line).toEqual([next, next + 1, next + 2, next + 3]);
      next += 4;
    }
    const s0 = strands.get(p.style.clusters[0]!.id)!;
    for (let k = 0; k < 3; k++) expect(Math.abs(o.v[4]![k]! - s0.positions[k]!)).toBeLessThanOrEqual(0.00005);
    for (const face of o.f) for (const i of face) expect(i >= 1 && i <= 4).toBe(true);
  });

  it('guides: one polyline per cluster through its control points', () => {
    const o = parse(new TextDecoder().decode(exportObj({ style: p.style, mesh, mode: 'guides' })));
    expect(o.l.length).toBe(5);
    const c = p.style.clusters[2]!;
    const line = o.l[2]!;
    for (const [j, vi] of line.entries())
      for (const [k, x] of c.points[j]!.entries()) expect(Math.abs(o.v[vi - 1]![k]! - x)).toBeLessThanOrEqual(0.00005);
  });

  it('says its units; in metres every number is the centimetre value / 100, to a micrometre', () => {
    const cm = new TextDecoder().decode(exportObj({ style: p.style, mesh, mode: 'guides' }));
    const m = new TextDecoder().decode(exportObj({ style: p.style, mesh, mode: 'guides', units: 'm' }));
    expect(cm.split('\n')[1]).toMatch(/^# units: cm\b/);
    expect(m.split('\n')[1]).toMatch(/^# units: m\b/);
    const a = parse(cm),
      b = parse(m);
    expect(b.l).toEqual(a.l);
    expect(b.v.length).toBe(a.v.length);
    for (let i = 0; i < a.v.length; i++)
      for (let k = 0; k < 3; k++) expect(Math.abs(b.v[i]![k]! * 100 - a.v[i]![k]!)).toBeLessThanOrEqual(0.00005 + 1e-9);
  });

  it('refuses strands that were not generated', () => {
    expect(() =>
      exportObj({ style: p.style, mesh, mode: 'strands', strands: { clusters: new Map(), fill: new Map() } }),
    ).toThrow(/no strands were generated for cluster 1/);
  });
});
