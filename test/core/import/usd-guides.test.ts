// Opening a .usda guides file: hairsketch's own USD guides come back as the same clusters
// (within 1e-4 cm, parameters exact), Blender's hair curves come in as clusters on their mesh,
// and a file the reader does not take gives one line that says why.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { type Cluster, makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { sampleHairstyle } from '../../../src/core/hair/sample-style.ts';
import { addScaled, normalize, type Vec3 } from '../../../src/core/math/vec3.ts';
import { exportUsd } from '../../../src/core/export/usd.ts';
import { DEFAULT_HEAD_COUNTS, importUsdGuides } from '../../../src/core/import/usd-guides.ts';
import { readUsda, UsdaError } from '../../../src/core/import/usda-reader.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { createDefaultHead } from '../../../src/core/surface/first-head.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { createMannequinHead } from '../../../src/core/surface/mannequin-head.ts';
import { runs } from '../../support/fc-runs.ts';
import { ROOT } from '../../support/paths.ts';
import { CENTRE, RADIUS, sphereMesh, sphereSurface } from '../../support/tools-fixtures.ts';

const decode = (b: Uint8Array): string => new TextDecoder().decode(b);

/** Largest distance between matching control points; fails on any other difference. */
function expectSameClusters(got: readonly Cluster[], want: readonly Cluster[]): number {
  expect(got.map((c) => [c.id, c.points.length])).toEqual(want.map((c) => [c.id, c.points.length]));
  let worst = 0;
  want.forEach((w, i) => {
    const g = got[i]!;
    const { points: gp, ...gRest } = g;
    const { points: wp, ...wRest } = w;
    expect(gRest).toEqual(wRest); // twist, pins, radius, density, frizz, clump, colour, root normal, seed
    wp.forEach((p, k) => {
      for (let j = 0; j < 3; j++) worst = Math.max(worst, Math.abs(p[j]! - gp[k]![j]!));
    });
  });
  return worst;
}

describe('hairsketch guides -> .usda -> hairsketch', () => {
  it('the same clusters on the same default head, within 1e-4 cm', () => {
    const d = defaultSurface('first');
    const base = sampleHairstyle(d.surface, d.field, 10, { points: 7, density: 0.1 });
    // every parameter away from its default, so each one has to come back
    const style: Hairstyle = {
      ...base,
      clusters: base.clusters.map((c, i) =>
        makeCluster({
          ...c,
          twist: c.points.map((_, k) => k * 17.25 * (i % 2 ? -1 : 1)),
          pins: i % 3 ? [2, 5] : [],
          radius: 0.5 + i / 7,
          density: 0.1 + i / 31,
          frizz: i / 13,
          clump: i % 2 ? i / 11 : 0,
          colour: [i / 65535, 0.3 + i / 97, 0.987654321],
          seed: 4294967295 - i * 1e8,
        }),
      ),
    };
    const back = importUsdGuides(decode(exportUsd({ style, mesh: d.mesh, mode: 'guides' })), 'g.usda');
    expect(back.project.style.surface).toEqual({ kind: 'default-head' });
    expect(back.project.mesh).toBeUndefined();
    expect(back.project.style.nextId).toBe(style.nextId);
    expect(expectSameClusters(back.project.style.clusters, style.clusters)).toBeLessThanOrEqual(1e-4);
    // and it is a project that saves and loads
    const again = loadProject(saveProject(back.project));
    expect(again.ok).toBe(true);
  });

  it('property: random hairstyles on an embedded mesh come back within 1e-4 cm', () => {
    const mesh = sphereMesh();
    const surface = sphereSurface();
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const vec = fc.tuple(unit, unit, unit);
    const clusterArb = fc.record({
      root: vec,
      steps: fc.array(vec, { minLength: 1, maxLength: 12 }),
      tip: fc.double({ min: 0.1, max: 2 }),
      radius: fc.double({ min: 0.1, max: 5, noNaN: true }),
      density: fc.double({ min: 0, max: 1, noNaN: true }),
      frizz: fc.double({ min: 0, max: 1, noNaN: true }),
      clump: fc.double({ min: 0, max: 1, noNaN: true }),
      twist: fc.double({ min: -3600, max: 3600, noNaN: true }),
      colour: fc.tuple(
        ...([0, 1, 2].map(() => fc.double({ min: 0, max: 1, noNaN: true })) as [
          fc.Arbitrary<number>,
          fc.Arbitrary<number>,
          fc.Arbitrary<number>,
        ]),
      ),
      seed: fc.nat(),
      pin: fc.nat(),
    });
    fc.assert(
      fc.property(fc.array(clusterArb, { minLength: 1, maxLength: 6 }), (specs) => {
        const clusters = specs.map((s, i) => {
          const n = normalize(s.root.every((v) => Math.abs(v) < 1e-3) ? [0, 1, 0] : (s.root as Vec3));
          const root = surface.closestPoint(addScaled(CENTRE, n, RADIUS)).point;
          const pts: Vec3[] = [[root[0], root[1], root[2]]];
          s.steps.forEach((d, k) => {
            // outwards first, then anywhere in the outer half-space: 2 cm segments, the last one `tip` long
            const dir = normalize(k === 0 ? n : addScaled(n, d as Vec3, 0.5)); // never zero: |0.5 d| < 1
            pts.push(addScaled(pts[pts.length - 1]!, dir, k === s.steps.length - 1 ? s.tip : 2));
          });
          return makeCluster({
            id: i * 3 + 1,
            points: pts,
            radius: s.radius,
            density: s.density,
            frizz: s.frizz,
            clump: s.clump,
            twist: pts.map((_, k) => (k * s.twist) / pts.length),
            pins: [1 + (s.pin % (pts.length - 1))],
            colour: s.colour,
            rootNormal: n,
            seed: s.seed,
          });
        });
        const style: Hairstyle = { surface: { kind: 'mesh', name: 'sphere', hash: '0' }, clusters, nextId: 99 };
        const back = importUsdGuides(decode(exportUsd({ style, mesh, mode: 'guides' })), 'sphere.usda');
        expect(back.project.style.surface.kind).toBe('mesh');
        expect(back.project.mesh!.mesh.indices.length).toBe(surface.mesh.indices.length); // its degenerate poles dropped
        expect(expectSameClusters(back.project.style.clusters, clusters)).toBeLessThanOrEqual(1e-4);
      }),
      { numRuns: runs(12) },
    );
  });

  it("the default heads are recognised by their counts, which are the generators'", () => {
    for (const [v, make] of [
      ['first', createDefaultHead],
      ['mannequin', createMannequinHead],
    ] as const) {
      const m = make();
      expect([m.positions.length / 3, m.indices.length / 3]).toEqual([...DEFAULT_HEAD_COUNTS[v]]);
    }
  });
});

describe('curves from elsewhere', () => {
  const mesh = (mpu: number, up: string) => `#usda 1.0
(
    metersPerUnit = ${mpu}
    upAxis = "${up}"
)
def Xform "root" (
    customData = { dictionary Blender = { bool generated = 1 } }
)
{
    def Mesh "plane"
    {
        int[] faceVertexCounts = [4]
        int[] faceVertexIndices = [0, 1, 2, 3]
        point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    }
    def Xform "hair"
    {
        double3 xformOp:translate = (0.5, 0, 0)
        float3 xformOp:rotateXYZ = (0, 0, 90)
        uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:rotateXYZ"]
        def BasisCurves "curves"
        {
            uniform token type = "linear"
            int[] curveVertexCounts = [3]
            point3f[] points = [(0.1, 0, 0.001), (0.1, 0, 0.2), (0.1, 0.3, 0.2)]
            color3f[] primvars:displayColor = [(0.5, 0.25, 0.125)] (
                interpolation = "constant"
            )
        }
    }
}
`;

  it('Blender-style metres, +Z up and transforms: roots on the surface, 2 cm segments, the colour', () => {
    const r = importUsdGuides(mesh(1, 'Z'), 'hair.usda');
    const [c] = r.project.style.clusters;
    expect(r.project.style.clusters).toHaveLength(1);
    // (0.1, 0, 0.001) m turned 90 degrees about Z, moved 0.5 m along X, in cm with +Y up: (50, 0.1, -10)
    expect(c!.points[0]![0]).toBeCloseTo(50, 9);
    expect(c!.points[0]![1]).toBeCloseTo(0, 9); // snapped onto the plane (y = 0 after the turn to +Y up)
    expect(c!.points[0]![2]).toBeCloseTo(-10, 9);
    for (let i = 1; i < c!.points.length; i++) {
      const a = c!.points[i - 1]!,
        b = c!.points[i]!;
      expect(Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2])).toBeCloseTo(2, 9);
    }
    expect(c!.points.length).toBe(26); // 20 cm up then 30 cm across: 50 cm in 2 cm segments
    expect(c!.colour).toEqual([0.5, 0.25, 0.125]);
    expect(r.project.mesh).toMatchObject({ sourceUnits: 'm', sourceUpAxis: '+Z' });
    expect(r.notes.join('; ')).toMatch(/resampled to 2 cm/);
  });

  const PY = resolve(ROOT, '.venv', 'bin', 'python');
  const hasBpy = existsSync(PY) && spawnSync(PY, ['-c', 'import bpy'], { stdio: 'ignore' }).status === 0;
  if (!hasBpy && process.env.CI === 'true') throw new Error(`CI needs the bpy module in ${PY} (.ci/run installs it)`);
  if (!hasBpy) console.warn('usd-guides: the Blender-made file is skipped, no bpy in .venv');
  const dir = mkdtempSync(join(tmpdir(), 'hairsketch-guides-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it.skipIf(!hasBpy)('a file Blender 5.0 wrote (a head sphere and hair curves) opens as clusters on it', () => {
    const file = join(dir, 'blender.usda');
    const r = spawnSync(PY, [resolve(ROOT, 'test', 'support', 'blender_hair_usd.py'), file], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`blender_hair_usd.py failed: ${r.stderr}`);
    const back = importUsdGuides(readFileSync(file, 'utf8'), 'blender.usda');
    const s = back.project.style;
    expect(s.clusters).toHaveLength(2);
    const surface = importUsdGuides(readFileSync(file, 'utf8'), 'blender.usda').project.mesh!.mesh;
    expect(surface.positions.length).toBeGreaterThan(100);
    // the sphere (radius 10 cm at 150 cm up in Blender's Z, so y = 150 here): roots on it
    for (const c of s.clusters) {
      const [x, y, z] = c.points[0]!;
      expect(Math.abs(Math.hypot(x, y - 150, z) - 10)).toBeLessThan(0.2);
      expect(c.points.length).toBeGreaterThan(2);
    }
    expect(back.notes.join('; ')).toMatch(/1 m per unit, \+Z up/);
  });
});

describe('files it does not read: one line each, nothing else happens', () => {
  const cases: [string, string, RegExp][] = [
    ['not usda', 'hello', /not a USD text file/],
    ['binary', 'PXR-USDC\0\0\0', /binary USD/],
    ['usdz', 'PK\x03\x04', /USDZ/],
    ['unclosed string', '#usda 1.0\n(\n doc = "abc\n)\n', /line 3: a string runs past the end of its line/],
    ['deep values', `#usda 1.0\n(\n x = ${'['.repeat(20)}${']'.repeat(20)}\n)\n`, /nested more than 8 deep/],
    ['deep prims', `#usda 1.0\n${'def "a" {\n'.repeat(70)}${'}\n'.repeat(70)}`, /prims nested more than 64 deep/],
    ['garbage in a prim', '#usda 1.0\ndef Xform "a" {\n  = 3\n}\n', /line 3: expected a property or a prim in \/a/],
    ['no mesh', '#usda 1.0\ndef BasisCurves "c" {\n int[] curveVertexCounts = [2]\n}\n', /no Mesh/],
    [
      'references',
      '#usda 1.0\ndef Xform "a" (\n references = @other.usda@\n) {\n}\n',
      /no Mesh.*not read: references on \/a/,
    ],
    [
      'variants',
      '#usda 1.0\ndef Xform "a" {\n variantSet "v" = {\n }\n}\n',
      /line 3: variant sets \(in \/a\) are not read/,
    ],
    [
      'bad counts',
      `#usda 1.0\ndef Mesh "m" {\n int[] faceVertexCounts = [3]\n int[] faceVertexIndices = [0, 1, 2]\n point3f[] points = [(0,0,0), (1,0,0), (0,1,0)]\n}\ndef BasisCurves "c" {\n int[] curveVertexCounts = [5]\n point3f[] points = [(0,0,0), (0,0,1)]\n}\n`,
      /curveVertexCounts add up to 5 points, but it has 2/,
    ],
    [
      'a face past the vertices',
      `#usda 1.0\ndef Mesh "m" {\n int[] faceVertexCounts = [3]\n int[] faceVertexIndices = [0, 1, 9]\n point3f[] points = [(0,0,0), (1,0,0), (0,1,0)]\n}\n`,
      /uses vertex 9, but the mesh has 3/,
    ],
    ['bad units', '#usda 1.0\n(\n metersPerUnit = -1\n)\n', /metersPerUnit is not a positive number/],
  ];
  for (const [what, text, message] of cases)
    it(what, () => {
      let error: unknown;
      try {
        importUsdGuides(text, 'x.usda');
      } catch (e) {
        error = e;
      }
      expect(error).toBeInstanceOf(UsdaError);
      const m = (error as Error).message;
      expect(m).toMatch(message);
      expect(m).not.toMatch(/\n/);
      expect(m.length).toBeLessThan(300);
    });

  it('reads comments, dictionaries, time samples (the first) and list-edited metadata', () => {
    const l = readUsda(`#usda 1.0
( # the layer
    customLayerData = { string a = "x" int b = 2 }
)
def Xform "a" (
    prepend apiSchemas = ["GeomModelAPI"]
    kind = "component"
)
{
    float3 xformOp:translate.timeSamples = { 2: (2, 2, 2), 1: (1, 1, 1) }
    custom string note = """two
lines"""
    rel material:binding = </a/m>
}
`);
    const a = l.prims[0]!;
    expect(a.meta.kind).toBe('component');
    expect(a.attributes.get('xformOp:translate')!.value).toEqual({ kind: 'numbers', data: [1, 1, 1], tuple: 3 });
    expect(a.attributes.get('note')!.value).toBe('two\nlines');
    expect(l.unread).toEqual(['time samples of /a.xformOp:translate after the first']);
  });
});
