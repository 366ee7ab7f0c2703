// The USD export, opened by Pixar's own library (usd-core in .venv): validators pass and the
// counts are the model's. CI must have .venv (.ci/run makes it); locally the test may skip.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { strandCount } from '../../../src/core/hair/cluster.ts';
import { sampleHairstyle } from '../../../src/core/hair/sample-style.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { exportUsd } from '../../../src/core/export/usd.ts';
import { collectCurves } from '../../../src/core/export/curves.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { ROOT } from '../../support/paths.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';

const PY = resolve(ROOT, '.venv', 'bin', 'python');
const CHECK = resolve(ROOT, 'test', 'support', 'usd_check.py');
const hasUsd = existsSync(PY) && spawnSync(PY, ['-c', 'import pxr'], { stdio: 'ignore' }).status === 0;
if (!hasUsd && process.env.CI === 'true') throw new Error(`CI needs usd-core in ${PY} (.ci/run creates it)`);
if (!hasUsd)
  console.warn(`io-usd: skipped, no usd-core at ${PY} (python3 -m venv .venv && .venv/bin/pip install usd-core)`);

const mesh = {
  positions: new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10, 5, 5, 5]),
  indices: new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4, 2, 3, 4, 1, 4, 3]),
};
const dir = mkdtempSync(join(tmpdir(), 'hairsketch-usd-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function check(bytes: Uint8Array, expected: object): { status: number; found: Record<string, unknown> } {
  const file = join(dir, `t${Math.random().toString(36).slice(2)}.usda`);
  writeFileSync(file, bytes);
  const r = spawnSync(PY, [CHECK, file, JSON.stringify(expected)], { encoding: 'utf8' });
  if (!r.stdout.trim()) throw new Error(`usd_check.py printed nothing: ${r.stderr}`);
  return { status: r.status ?? -1, found: JSON.parse(r.stdout.trim().split('\n').pop()!) };
}

describe.skipIf(!hasUsd)('USD export, checked by usd-core', () => {
  const p = {
    style: sampleHairstyle(defaultSurface('first').surface, defaultSurface('first').field, 12, {
      points: 7,
      density: 0.1,
    }),
  };
  const nStrands = p.style.clusters.reduce((a, c) => a + strandCount(c.density), 0);

  it('every strand on the default head: validators pass, one curve per strand, one point per control point', () => {
    const head = defaultSurface('first').mesh;
    const strands = hairStrands(p.style, defaultSurface('first').field);
    const r = check(exportUsd({ style: p.style, mesh: head, mode: 'strands', strands }), {
      meshPoints: head.positions.length / 3,
      meshFaces: head.indices.length / 3,
      curvesPrim: '/hairsketch/hair',
      curves: nStrands,
      curvePoints: nStrands * 7,
    });
    expect(r.found.validationErrors).toEqual([]);
    expect(r.found.problems).toEqual([]);
    expect(r.status).toBe(0);
    expect(nStrands).toBe(12 * 51);
  });

  it('guides only: one curve per cluster', () => {
    const r = check(exportUsd({ style: p.style, mesh, mode: 'guides' }), {
      meshPoints: 5,
      meshFaces: 6,
      curvesPrim: '/hairsketch/guides',
      curves: 12,
      curvePoints: 12 * 7,
    });
    expect(r.found.problems).toEqual([]);
    expect(r.status).toBe(0);
  });

  it('a bald hairstyle is the mesh alone', () => {
    const r = check(
      exportUsd({
        style: { ...p.style, clusters: [] },
        mesh,
        mode: 'strands',
        strands: { clusters: new Map(), fill: new Map() },
      }),
      {
        meshPoints: 5,
        meshFaces: 6,
        curvesPrim: null,
      },
    );
    expect(r.found.problems).toEqual([]);
  });

  it('the check itself fails a stage without units and a wrong count', () => {
    const text = new TextDecoder()
      .decode(exportUsd({ style: p.style, mesh, mode: 'guides' }))
      .replace('    metersPerUnit = 0.01\n', '');
    const r = check(new TextEncoder().encode(text), {
      meshPoints: 5,
      meshFaces: 6,
      curvesPrim: '/hairsketch/guides',
      curves: 13,
      curvePoints: 84,
    });
    expect(r.status).toBe(1);
    expect(r.found.problems).toEqual(expect.arrayContaining(['stage units or up axis', 'curve counts']));
  });

  it('writes positions to 1 micrometre and colours per cluster', () => {
    const text = new TextDecoder().decode(exportUsd({ style: p.style, mesh, mode: 'guides' }));
    const pts = /guides"[\s\S]*?point3f\[\] points = \[\(([^)]*)\)/.exec(text)![1]!.split(', ').map(Number);
    const root = p.style.clusters[0]!.points[0]!;
    for (let k = 0; k < 3; k++) expect(Math.abs(pts[k]! - root[k])).toBeLessThanOrEqual(0.00005);
    const col = /displayColor = \[\(([^)]*)\)/.exec(text)![1]!.split(', ').map(Number);
    for (const [k, v] of p.style.clusters[0]!.colour.entries())
      expect(Math.abs(col[k]! - v)).toBeLessThanOrEqual(0.00005);
  });
});

const BLENDER = resolve(ROOT, 'test', 'support', 'abc_blender.py');
const hasBpy = hasUsd && spawnSync(PY, ['-c', 'import bpy'], { stdio: 'ignore' }).status === 0;
if (!hasBpy && process.env.CI === 'true') throw new Error(`CI needs the bpy module in ${PY} (.ci/run installs it)`);
if (!hasBpy) console.warn(`io-usd: Blender check skipped, no bpy in ${PY} (.venv/bin/pip install bpy==5.0.1)`);

describe.skipIf(!hasBpy)('USD export, opened by Blender 5.0', () => {
  it('the mesh and one curve per strand, points within 1e-4 cm, cluster index and colour read as attributes', () => {
    const { mesh: head, field } = defaultSurface('first');
    const style = sampleHairstyle(defaultSurface('first').surface, field, 3, { points: 7, density: 0.1 });
    const strands = hairStrands(style, field);
    const file = join(dir, 'blender.usda');
    writeFileSync(file, exportUsd({ style, mesh: head, mode: 'strands', strands }));
    const r = spawnSync(PY, [BLENDER, file], { encoding: 'utf8', maxBuffer: 1 << 28 });
    const line = r.stdout.trim().split('\n').pop() ?? '';
    if (r.status !== 0 || !line.startsWith('{')) throw new Error(`abc_blender.py failed (${r.status}): ${r.stderr}`);
    const objects = JSON.parse(line).objects;
    expect(objects.surface).toMatchObject({ type: 'MESH', vertices: head.positions.length / 3 });
    expect(objects.surface.faces).toBe(head.indices.length / 3);
    const want = collectCurves(style, 'strands', strands);
    const hair = objects.hair;
    expect(hair.curves).toBe(want.counts.length);
    expect(hair.points).toBe(want.points.length / 3);
    expect(hair.attributes).toEqual(expect.arrayContaining(['clusterIndex', 'displayColor', 'radius']));
    let worst = 0;
    for (let i = 0; i < want.points.length; i++) worst = Math.max(worst, Math.abs(hair.positions[i] - want.points[i]!));
    expect(worst).toBeLessThan(1e-4);
    // each strand's root on the surface, a curve-domain vector attribute in Blender
    expect(hair.rootPosition).toMatchObject({ domain: 'CURVE', type: 'FLOAT_VECTOR' });
    const roots: number[] = hair.rootPosition.values;
    expect(roots).toHaveLength(want.counts.length * 3);
    let o = 0,
      worstRoot = 0,
      offSurface = 0;
    for (let c = 0; c < want.counts.length; c++) {
      const r: Vec3 = [roots[c * 3]!, roots[c * 3 + 1]!, roots[c * 3 + 2]!];
      for (let k = 0; k < 3; k++) worstRoot = Math.max(worstRoot, Math.abs(r[k]! - want.points[o * 3 + k]!));
      offSurface = Math.max(offSurface, Math.abs(field.distance(r[0], r[1], r[2])));
      o += want.counts[c]!;
    }
    expect(worstRoot).toBeLessThan(1e-4);
    expect(offSurface).toBeLessThan(0.05); // on the scalp, as far as the distance field can tell
  });

  it("guides: the root positions and hairsketch's cluster parameters arrive as attributes", () => {
    const { mesh: head, field } = defaultSurface('first');
    const style = sampleHairstyle(defaultSurface('first').surface, field, 3, { points: 7, density: 0.1 });
    const file = join(dir, 'blender-guides.usda');
    writeFileSync(file, exportUsd({ style, mesh: head, mode: 'guides' }));
    const r = spawnSync(PY, [BLENDER, file], { encoding: 'utf8', maxBuffer: 1 << 28 });
    const line = r.stdout.trim().split('\n').pop() ?? '';
    if (r.status !== 0 || !line.startsWith('{')) throw new Error(`abc_blender.py failed (${r.status}): ${r.stderr}`);
    const guides = JSON.parse(line).objects.guides;
    expect(guides.attributes).toEqual(
      expect.arrayContaining(['rootPosition', 'hairsketch:clusterId', 'hairsketch:twist', 'hairsketch:radius']),
    );
    const roots: number[] = guides.rootPosition.values;
    style.clusters.forEach((c, i) => {
      for (let k = 0; k < 3; k++) expect(Math.abs(roots[i * 3 + k]! - c.points[0]![k]!)).toBeLessThan(1e-4);
    });
  });
});
