// The Alembic export: its bytes walked by a strict reader (container, schema, values), and the
// file opened by Blender (the bpy module in .venv; the Blender tests skip without it).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { strandCount } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../../../src/core/hair/sample-style.ts';
import { exportAbc } from '../../../src/core/export/alembic.ts';
import {
  collectCurves,
  FIRST_ROOT_WIDTH_CM,
  FIRST_TIP_WIDTH_CM,
  GUIDE_WIDTH_CM,
} from '../../../src/core/export/curves.ts';
import { strandWidthCm } from '../../../src/core/hair/strand-width.ts';
import { NEW_FILL } from '../../../src/core/profile/profile.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { prop, type ReadObject, readAbc, values } from '../../support/abc-read.ts';
import { ROOT } from '../../support/paths.ts';

const PY = resolve(ROOT, '.venv', 'bin', 'python');
const BLENDER = resolve(ROOT, 'test', 'support', 'abc_blender.py');
const hasBpy = existsSync(PY) && spawnSync(PY, ['-c', 'import bpy'], { stdio: 'ignore' }).status === 0;
if (!hasBpy && process.env.CI === 'true') throw new Error(`CI needs the bpy module in ${PY} (.ci/run installs it)`);
if (!hasBpy)
  console.warn(`io-abc: Blender checks skipped, no bpy in ${PY} (.venv/bin/pip install bpy==5.0.1, Python 3.11)`);

const { surface, field, mesh } = defaultSurface('first');
const dir = mkdtempSync(join(tmpdir(), 'hairsketch-abc-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function child(top: ReadObject, name: string): ReadObject {
  const c = top.children.find((o) => o.name === name);
  if (!c) throw new Error(`no object ${name}`);
  return c;
}

/** What the file says of one curves object, as plain arrays. */
function curvesOf(o: ReadObject) {
  const g = ['.geom'];
  return {
    P: values(prop(o.props, ...g, 'P'), Float32Array),
    counts: values(prop(o.props, ...g, 'nVertices'), Int32Array),
    width: values(prop(o.props, ...g, 'width'), Float32Array),
    basis: [...prop(o.props, ...g, 'curveBasisAndType').bytes],
    bounds: values(prop(o.props, ...g, '.selfBnds'), Float64Array),
    group: values(prop(o.props, ...g, '.arbGeomParams', 'groom_group_id'), Int32Array),
    colour: values(prop(o.props, ...g, '.arbGeomParams', 'groom_color'), Float32Array),
    groomWidth: values(prop(o.props, ...g, '.arbGeomParams', 'groom_width'), Float32Array),
    guide: o.props.get('.geom')?.kind === 'compound' ? guideFlag(o) : null,
  };
}

function guideFlag(o: ReadObject): number | null {
  try {
    return values(prop(o.props, '.geom', '.arbGeomParams', 'groom_guide'), Int16Array)[0]!;
  } catch {
    return null;
  }
}

const style12 = sampleHairstyle(surface, field, 12, { points: 7, density: 0.1 });
const strands12 = hairStrands(style12, field);

describe('Alembic export, read back byte by byte', () => {
  it('strands and guides as two Catmull-Rom curves objects whose points are the strands and control points', () => {
    const bytes = exportAbc({ style: style12, mesh, mode: 'strands', strands: strands12 });
    const a = readAbc(bytes);
    expect(a.fileVersion).toBe(0);
    expect(a.meta).toContain('_ai_Application=hairsketch');
    expect(a.top.children.map((c) => c.name)).toEqual(['hair', 'guides']);
    const hair = child(a.top, 'hair');
    expect(hair.meta).toContain('schema=AbcGeom_Curve_v2');
    const h = curvesOf(hair);
    const want = collectCurves(style12, 'strands', strands12);
    const n = style12.clusters.reduce((s, c) => s + strandCount(c.density), 0);
    expect(h.counts.length).toBe(n);
    expect([...h.counts]).toEqual([...want.counts]);
    expect(h.P).toEqual(want.points);
    expect(h.basis).toEqual([0, 0, 3, 3]); // cubic, non-periodic, Catmull-Rom
    // a hairstyle from before fill version 2: the first files' widths
    expect(h.width[0]).toBeCloseTo(FIRST_ROOT_WIDTH_CM, 7);
    expect(h.width[6]).toBeCloseTo(FIRST_TIP_WIDTH_CM, 7);
    // made with fill version 2: the widths the page's strands cover, point by point
    const made = { ...style12, fill: { ...NEW_FILL, on: false } };
    const v2 = curvesOf(
      child(readAbc(exportAbc({ style: made, mesh, mode: 'strands', strands: strands12 })).top, 'hair'),
    );
    for (let j = 0; j < 7; j++) expect(v2.width[j]).toBeCloseTo(strandWidthCm(j / 6), 7);
    expect(h.groomWidth).toEqual(h.width);
    expect([...h.group]).toEqual([...want.clusterIndex]);
    expect(h.guide).toBeNull();
    for (let c = 0; c < n; c++) {
      const col = style12.clusters[want.clusterIndex[c]!]!.colour;
      expect([...h.colour.subarray(c * 3, c * 3 + 3)]).toEqual([...Float32Array.from(col)]);
    }
    for (let i = 0; i < h.P.length; i++) {
      expect(h.P[i]).toBeGreaterThanOrEqual(h.bounds[i % 3]!);
      expect(h.P[i]).toBeLessThanOrEqual(h.bounds[3 + (i % 3)]!);
    }
    const g = curvesOf(child(a.top, 'guides'));
    expect(g.guide).toBe(1);
    expect(g.counts.length).toBe(12);
    expect([...g.group]).toEqual(style12.clusters.map((_, i) => i));
    expect(g.P).toEqual(Float32Array.from(style12.clusters.flatMap((c) => c.points.flat())));
    expect([...new Set(g.width)]).toEqual([Math.fround(GUIDE_WIDTH_CM)]);
  });

  it('guides mode writes only the guides; a bald hairstyle writes an empty archive', () => {
    const a = readAbc(exportAbc({ style: style12, mesh, mode: 'guides' }));
    expect(a.top.children.map((c) => c.name)).toEqual(['guides']);
    const bald: Hairstyle = { ...style12, clusters: [] };
    const e = readAbc(
      exportAbc({ style: bald, mesh, mode: 'strands', strands: { clusters: new Map(), fill: new Map() } }),
    );
    expect(e.top.children).toEqual([]);
  });

  it('the same hairstyle gives the same bytes', () => {
    const a = exportAbc({ style: style12, mesh, mode: 'strands', strands: strands12 });
    const b = exportAbc({ style: style12, mesh, mode: 'strands', strands: hairStrands(style12, field) });
    expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);
  });

  it('property: any number of clusters and control points reads back exactly', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 9 }), fc.integer({ min: 2, max: 12 }), (k, points) => {
        const style = sampleHairstyle(surface, field, k, { points, density: 0.05 });
        const a = readAbc(exportAbc({ style, mesh, mode: 'guides' }));
        const g = curvesOf(child(a.top, 'guides'));
        expect([...g.counts]).toEqual(style.clusters.map((c) => c.points.length));
        expect(g.P).toEqual(Float32Array.from(style.clusters.flatMap((c) => c.points.flat())));
      }),
      { numRuns: Number(process.env.FC_RUNS ?? 15) },
    );
  });

  it('the reader itself refuses a truncated file and a file not marked complete', () => {
    const bytes = exportAbc({ style: style12, mesh, mode: 'guides' });
    expect(() => readAbc(bytes.subarray(0, bytes.length - 40))).toThrow();
    const open = bytes.slice();
    open[5] = 0;
    expect(() => readAbc(open)).toThrow(/complete/);
  });
});

function blender(bytes: Uint8Array): {
  result: string[];
  objects: Record<string, Record<string, unknown> & { positions: number[]; radius: number[]; counts: number[] }>;
} {
  const file = join(dir, `t${Math.random().toString(36).slice(2)}.abc`);
  writeFileSync(file, bytes);
  const r = spawnSync(PY, [BLENDER, file], { encoding: 'utf8', maxBuffer: 1 << 28 });
  const line = r.stdout.trim().split('\n').pop() ?? '';
  if (r.status !== 0 || !line.startsWith('{')) throw new Error(`abc_blender.py failed (${r.status}): ${r.stderr}`);
  return JSON.parse(line);
}

describe.skipIf(!hasBpy)('Alembic export, opened by Blender 5.0', () => {
  it('same curve and point counts, points within 1e-4 cm, radius half the width, Catmull-Rom curves', () => {
    const bytes = exportAbc({ style: style12, mesh, mode: 'strands', strands: strands12 });
    const b = blender(bytes);
    expect(b.result).toEqual(['FINISHED']);
    const want = {
      hair: collectCurves(style12, 'strands', strands12),
      guides: collectCurves(style12, 'guides'),
    };
    expect(Object.keys(b.objects).sort()).toEqual(['guides', 'hair']);
    for (const [name, c] of Object.entries(want)) {
      const o = b.objects[name]!;
      expect(o.type).toBe('CURVES');
      expect(o.identity).toBe(true);
      expect(o.curves).toBe(c.counts.length);
      expect(o.points).toBe(c.points.length / 3);
      expect(o.counts).toEqual([...c.counts]);
      // Blender holds no curve_type attribute when every curve is Catmull-Rom (its type 0)
      expect(o.curveTypes === null || JSON.stringify(o.curveTypes) === '[0]').toBe(true);
      let worst = 0;
      for (let i = 0; i < c.points.length; i++) worst = Math.max(worst, Math.abs(o.positions[i]! - c.points[i]!));
      expect(worst).toBeLessThan(1e-4);
      const file = curvesOf(child(readAbc(bytes).top, name)).width;
      for (let i = 0; i < file.length; i++) expect(o.radius[i]).toBeCloseTo(file[i]! / 2, 7);
    }
  });

  it('guides only: one curves object with one curve per cluster', () => {
    const b = blender(exportAbc({ style: style12, mesh, mode: 'guides' }));
    expect(Object.keys(b.objects)).toEqual(['guides']);
    expect(b.objects.guides!.curves).toBe(12);
    expect(b.objects.guides!.points).toBe(12 * 7);
  });
});
