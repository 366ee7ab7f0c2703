// Round trips that lose nothing (issue 21): a hairstyle written as USD guides or strands and read
// back, as hairsketch wrote it or as Blender 5.0 writes it back (primvars renamed `hairsketch_x`,
// numbers at float precision, custom properties without `userProperties:`), keeps every cluster
// field exactly and its settings; what cannot be read is said; every project limit is checked;
// roots stay on the surface.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Cluster, makeCluster } from '../../../src/core/hair/cluster.ts';
import { MAX_STRANDS } from '../../../src/core/hair/constants.ts';
import type { FillSetting, Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { addScaled, normalize, type Vec3 } from '../../../src/core/math/vec3.ts';
import { exportUsd } from '../../../src/core/export/usd.ts';
import { importUsdGuides } from '../../../src/core/import/usd-guides.ts';
import { UsdaError } from '../../../src/core/import/usda-reader.ts';
import { clusterJson, loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { Surface } from '../../../src/core/surface/surface.ts';
import { demoClusters } from '../../support/demo-project.ts';
import { runs } from '../../support/fc-runs.ts';
import { CENTRE, RADIUS, sphereField, sphereMesh, sphereSurface } from '../../support/tools-fixtures.ts';

const decode = (b: Uint8Array): string => new TextDecoder().decode(b);

/** Largest difference between two lists of numbers (or of points) of the same shape. */
function worst(a: readonly (number | readonly number[])[], b: readonly (number | readonly number[])[]): number {
  expect(a.length).toBe(b.length);
  let w = 0;
  a.forEach((x, i) => {
    const y = b[i]!;
    if (typeof x === 'number') w = Math.max(w, Math.abs(x - (y as number)));
    else
      x.forEach((v, k) => {
        w = Math.max(w, Math.abs(v - (y as readonly number[])[k]!));
      });
  });
  return w;
}
const mesh = sphereMesh();
const surface = sphereSurface();
const SPHERE = { kind: 'mesh', name: 'sphere', hash: '0' } as const;

/** The shortest text that reads back as the float32 nearest to v, as USD writes a float. */
function float32Text(v: number): string {
  const f = Math.fround(v);
  for (let p = 1; p < 17; p++) {
    const s = Number(f.toPrecision(p));
    if (Math.fround(s) === f) return String(s);
  }
  return String(f);
}
const roundNumbers = (s: string): string =>
  s.replace(/-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/gi, (m) => (/^-?0+$/.test(m) ? m : float32Text(Number(m))));

/**
 * What Blender 5.0.1 does to our file on its way through (measured with bpy, see
 * test/support/blender_usd_round_trip.py): our primvars come back as `primvars:hairsketch_x` at
 * float precision, points at float precision, custom properties as `hairsketch:x` (exactly).
 */
function likeBlender(text: string, keepRecord = true): string {
  // int attributes stay exact; float ones are float32
  let t = text.replace(
    /(\w+)\[\] primvars:hairsketch:(\w+) = \[([^\]]*)\]/g,
    (_, type, name, v) => `${type}[] primvars:hairsketch_${name} = [${type === 'int' ? v : roundNumbers(v)}]`,
  );
  t = t.replace(/(point3f\[\] points = \[)([^\]]*)\]/g, (_, a, v) => `${a}${roundNumbers(v)}]`);
  t = t.replace(/(color3f\[\] primvars:displayColor = \[)([^\]]*)\]/g, (_, a, v) => `${a}${roundNumbers(v)}]`);
  t = t.replaceAll('userProperties:hairsketch:', 'hairsketch:');
  if (!keepRecord) t = t.replace(/ *custom string hairsketch:clusters = '''[^']*'''\n/, '');
  return t;
}

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const dir = fc.tuple(
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
);
const clusterArb = fc.record({
  root: dir,
  steps: fc.array(dir, { minLength: 1, maxLength: 10 }),
  tip: fc.double({ min: 0.1, max: 2, noNaN: true }),
  radius: fc.double({ min: 0.1, max: 5, noNaN: true }),
  density: unit,
  frizz: unit,
  clump: unit,
  twist: fc.double({ min: -3600, max: 3600, noNaN: true }),
  colour: fc.tuple(unit, unit, unit),
  seed: fc.nat({ max: 0xffffffff }),
  pin: fc.nat(),
  lengths: fc.option(fc.array(unit, { minLength: 1, maxLength: 40 }), { nil: undefined }),
});
type Spec = typeof clusterArb extends fc.Arbitrary<infer T> ? T : never;

function clusterFrom(s: Spec, id: number): Cluster {
  const n = normalize(s.root.every((v) => Math.abs(v) < 1e-3) ? [0, 1, 0] : (s.root as Vec3));
  const root = surface.closestPoint(addScaled(CENTRE, n, RADIUS)).point;
  const pts: Vec3[] = [[root[0], root[1], root[2]]];
  s.steps.forEach((d, k) => {
    const step = normalize(k === 0 ? n : addScaled(n, d as Vec3, 0.5));
    pts.push(addScaled(pts[pts.length - 1]!, step, k === s.steps.length - 1 ? s.tip : 2));
  });
  return makeCluster({
    id,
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
    ...(s.lengths ? { strandLengths: s.lengths } : {}),
  });
}

/** A fill setting with every key a project may hold (the first shaping's, or version 2's). */
const fillArb = fc.record({
  on: fc.boolean(),
  density: unit,
  extra: fc.oneof(
    fc.constant({}),
    fc.record(
      {
        version: fc.constant(2 as const),
        reach: fc.double({ min: 1, max: 20, noNaN: true }),
        fade: fc.double({ min: 0, max: 50, noNaN: true }),
      },
      { requiredKeys: ['version'] },
    ),
  ),
});

const styleArb = fc
  .record({
    clusters: fc.array(clusterArb, { minLength: 1, maxLength: 5 }),
    ids: fc.uniqueArray(fc.integer({ min: 1, max: 2 ** 31 - 2 }), { minLength: 5, maxLength: 5 }),
    fill: fc.option(fillArb, { nil: undefined }),
    gap: fc.nat({ max: 1000 }),
    active: fc.tuple(unit, unit, unit),
  })
  .map(({ clusters, ids, fill, gap, active }) => {
    const cl = clusters.map((s, i) => clusterFrom(s, ids[i]!));
    const style: Hairstyle = {
      surface: SPHERE,
      clusters: cl,
      nextId: Math.min(2 ** 31, Math.max(...cl.map((c) => c.id)) + 1 + gap),
      ...(fill ? { fill: { on: fill.on, density: fill.density, ...fill.extra } as FillSetting } : {}),
    };
    return { style, active: active as readonly [number, number, number] };
  });

const guidesOf = (style: Hairstyle, active?: readonly [number, number, number]) =>
  decode(exportUsd({ style, mesh, mode: 'guides', ...(active ? { activeColour: active } : {}) }));

describe('guides through Blender and back', () => {
  it('property: every cluster field exactly (points too), the fill setting with all its keys, next id and active colour', () => {
    fc.assert(
      fc.property(styleArb, ({ style, active }) => {
        const text = guidesOf(style, active);
        for (const file of [text, likeBlender(text)]) {
          const back = importUsdGuides(file, 'sphere.usda');
          const s = back.project.style;
          expect(s.clusters.map(clusterJson)).toEqual(style.clusters.map(clusterJson));
          expect(s.fill).toEqual(style.fill);
          expect(s.nextId).toBe(style.nextId);
          expect(back.project.activeColour).toEqual(active);
          expect(back.notes.join('; ')).not.toMatch(/not read|defaults|changed|moved/);
        }
      }),
      { numRuns: runs(25) },
    );
  });

  it('without the record (custom properties not exported): parameters at float precision, points within 1e-4 cm, and it says so', () => {
    fc.assert(
      fc.property(styleArb, ({ style }) => {
        const back = importUsdGuides(likeBlender(guidesOf(style), false), 'sphere.usda');
        expect(back.notes.join('; ')).toMatch(/no exact record of the clusters.*float precision/);
        const got = back.project.style.clusters;
        expect(got.map((c) => c.id)).toEqual(style.clusters.map((c) => c.id));
        got.forEach((g, i) => {
          const w = style.clusters[i]!;
          expect(g.seed).toBe(w.seed);
          expect(g.pins).toEqual(w.pins);
          for (const k of ['radius', 'density', 'frizz'] as const)
            expect(Math.abs(g[k] - w[k])).toBeLessThan(1e-6 * Math.max(1, w[k]));
          expect(Math.abs((g.clump ?? 0) - (w.clump ?? 0))).toBeLessThan(1e-6);
          expect(worst(g.twist, w.twist)).toBeLessThan(1e-3);
          expect(worst(g.points, w.points)).toBeLessThan(1e-4);
          expect(worst(g.colour, w.colour)).toBeLessThan(1e-6);
        });
      }),
      { numRuns: runs(10) },
    );
  });

  it('a guides file from before the record (no custom properties): parameters exact from its primvars, points within 1e-4 cm, fill off with a note', () => {
    fc.assert(
      fc.property(styleArb, ({ style }) => {
        const old = guidesOf(style).replace(
          /^ {8}custom \w+ userProperties:hairsketch:\S+ = (?:'''[\s\S]*?'''|[^\n]*)\n/gm,
          '',
        );
        expect(old).not.toContain('userProperties');
        const back = importUsdGuides(old, 'sphere.usda');
        // every field exact but the points (4 decimals) and the strand lengths (not in such a file)
        const rest = (c: Cluster) => clusterJson({ ...c, points: [], strandLengths: undefined });
        const got = back.project.style.clusters;
        expect(got.map(rest)).toEqual(style.clusters.map(rest));
        got.forEach((g, i) => {
          expect(worst(g.points, style.clusters[i]!.points)).toBeLessThanOrEqual(1e-4);
        });
        expect(back.project.style.fill).toBeUndefined();
        expect(back.notes.join('; ')).toMatch(
          /the file holds no fill setting \(an older hairsketch wrote it\): fill off/,
        );
      }),
      { numRuns: runs(10) },
    );
  });

  it('a value changed in Blender is taken from the file, and the note names the parameter', () => {
    const style: Hairstyle = {
      surface: SPHERE,
      clusters: [clusterFrom(base(0.37), 1), clusterFrom(base(0.55), 2)],
      nextId: 3,
    };
    const text = likeBlender(guidesOf(style)).replace(/(primvars:hairsketch_radius = \[)[^,]*,/, '$12.5,');
    const back = importUsdGuides(text, 'sphere.usda');
    expect(back.project.style.clusters.map((c) => c.radius)).toEqual([2.5, style.clusters[1]!.radius]);
    expect(back.notes.join('; ')).toMatch(
      /changed since hairsketch wrote the file \(the file's values used, at its precision\): radius/,
    );
  });

  it('every parameter it cannot read is named: a primvar of the wrong size, one that is missing, a broken record', () => {
    const style: Hairstyle = {
      surface: SPHERE,
      clusters: [clusterFrom(base(0.4), 1), clusterFrom(base(0.6), 2), clusterFrom(base(0.8), 3)],
      nextId: 4,
    };
    const plain = likeBlender(guidesOf(style), false);
    for (const [name, tuple] of [
      ['twist', 1],
      ['pinned', 1],
      ['radius', 1],
      ['density', 1],
      ['frizz', 1],
      ['clump', 1],
      ['seed', 1],
      ['rootNormal', 3],
      ['clusterId', 1],
    ] as const) {
      const shortened = plain.replace(
        new RegExp(`(primvars:hairsketch_${name} = \\[)${tuple > 1 ? '\\([^)]*\\)' : '[^,]*'}, `),
        '$1',
      );
      const r = importUsdGuides(shortened, 'sphere.usda');
      expect(r.notes.join('; '), name).toMatch(
        new RegExp(
          `hairsketch_${name} is not read: \\d+ values for \\d+ (points|curves)${tuple > 1 ? ' \\(3 each\\)' : ''}`,
        ),
      );
      const missing = importUsdGuides(
        plain.replace(new RegExp(`\\n[^\\n]*primvars:hairsketch_${name} = \\[[^\\]]*\\] \\(\\n[^)]*\\)\\n`), '\n'),
        'sphere.usda',
      );
      if (name !== 'clusterId')
        expect(missing.notes.join('; '), name).toMatch(
          new RegExp(`not in the file, so the defaults are used: .*${name}`),
        );
    }
    const broken = importUsdGuides(guidesOf(style).replace("'''[\n{", "'''[\n{]"), 'sphere.usda');
    expect(broken.notes.join('; ')).toMatch(
      /the cluster record of \/hairsketch\/guides \(hairsketch:clusters\) is not read: it is not JSON/,
    );
    // the primvars still give the clusters, exactly as hairsketch wrote them
    expect(broken.project.style.clusters.map((c) => c.radius)).toEqual(style.clusters.map((c) => c.radius));
    const future = importUsdGuides(guidesOf(style).replace('"seed":', '"curl":0.5,"seed":'), 'sphere.usda');
    expect(future.notes.join('; ')).toMatch(/fields this hairsketch does not know \(curl\)/);
  });

  it('a bad fill setting, next id or colour is named and left out', () => {
    const style: Hairstyle = {
      surface: SPHERE,
      clusters: [clusterFrom(base(0.4), 5)],
      nextId: 9,
      fill: { on: true, density: 0.3 },
    };
    const text = guidesOf(style, [0.1, 0.2, 0.3]);
    const bad = importUsdGuides(
      text
        .replace('fill:density = 0.3', 'fill:density = 3')
        .replace('nextId = 9', 'nextId = 2')
        .replace('activeColour = (0.1', 'activeColour = (7'),
      'sphere.usda',
    );
    expect(bad.project.style.fill).toBeUndefined();
    expect(bad.project.style.nextId).toBe(6);
    expect(bad.project.activeColour).toEqual(style.clusters[0]!.colour);
    const said = bad.notes.join('; ');
    expect(said).toMatch(/the fill setting is not read .*fill off/);
    expect(said).toMatch(/hairsketch:nextId 2 is not read/);
    expect(said).toMatch(/hairsketch:activeColour is not read/);
  });
});

const base = (d: number): Spec => ({
  root: [d, 1, 0.2],
  steps: [
    [0, 0, 0],
    [0.3, -1, 0],
    [0, -1, 0],
  ],
  tip: 1,
  radius: 1.3,
  density: 0.03 + d / 50,
  frizz: d / 3,
  clump: d / 2,
  twist: 40,
  colour: [d, 0.2, 0.1],
  seed: 12345 + Math.round(d * 100),
  pin: 1,
  lengths: undefined,
});

describe('strands files', () => {
  const field = sphereField();
  const style: Hairstyle = {
    surface: SPHERE,
    clusters: [0.2, 0.4, 0.6].map((d, i) =>
      clusterFrom({ ...base(d), lengths: i === 1 ? [0.5, 1, 0.25] : undefined }, i + 1),
    ),
    nextId: 7,
    fill: { on: true, density: 0.02 },
  };
  const strands = hairStrands(style, field, mesh);
  const text = decode(exportUsd({ style, mesh, mode: 'strands', strands, activeColour: [0.5, 0.5, 0.5] }));

  it('ours opens as its clusters, exactly, from the record it carries (as written and through Blender)', () => {
    for (const file of [text, likeBlender(text)]) {
      const back = importUsdGuides(file, 'hair.usda');
      expect(back.project.style.clusters.map(clusterJson)).toEqual(style.clusters.map(clusterJson));
      expect(back.project.style.fill).toEqual(style.fill);
      expect(back.project.style.nextId).toBe(7);
      expect(back.project.activeColour).toEqual([0.5, 0.5, 0.5]);
      expect(back.notes.join('; ')).toMatch(/3 clusters from the record hairsketch wrote with these \d+ strands/);
    }
  });

  it('without its record: one cluster per cluster index, rebuilt from its strands; the fill as the file says, or on', () => {
    const back = importUsdGuides(likeBlender(text, false), 'hair.usda');
    const got = back.project.style.clusters;
    expect(got.map((c) => c.id)).toEqual([1, 2, 3]);
    got.forEach((g, i) => {
      const w = style.clusters[i]!;
      expect(Math.round(g.density * MAX_STRANDS)).toBe(Math.round(w.density * MAX_STRANDS)); // the strand count
      expect(Math.hypot(...([0, 1, 2] as const).map((k) => g.points[0]![k] - w.points[0]![k]))).toBeLessThan(0.5);
      expect(g.radius).toBeGreaterThan(0.5);
      expect(g.radius).toBeLessThan(w.radius * 1.1);
      expect(worst(g.colour, w.colour)).toBeLessThan(1e-4);
    });
    expect(back.project.style.fill).toEqual(style.fill);
    expect(back.notes.join('; ')).toMatch(/3 clusters rebuilt from the \d+ strands of \/hairsketch\/hair/);
    expect(loadProject(saveProject(back.project)).ok).toBe(true);
    // a strands file from before (no custom properties at all): the fill it shows turns fill on
    const old = importUsdGuides(likeBlender(text, false).replace(/ *custom \w+ hairsketch:[^\n]*\n/g, ''), 'hair.usda');
    expect(old.project.style.clusters.map(clusterJson)).toEqual(back.project.style.clusters.map(clusterJson));
    expect(old.project.style.fill).toEqual({ on: true, density: 0.5 });
    expect(old.notes.join('; ')).toMatch(/its \d+ fill strands are not read: fill turned on at density 0\.5/);
  });
});

describe('a large hairstyle', () => {
  it('2,000 clusters of 20 points: a record of megabytes, read back exactly', () => {
    const clusters = demoClusters({
      clusters: 2000,
      points: 20,
      density: 0.1,
      root: (d) => {
        const h = surface.closestPoint(addScaled(CENTRE, d, RADIUS));
        return { point: h.point, normal: h.normal };
      },
    });
    const style: Hairstyle = { surface: SPHERE, clusters, nextId: clusters.length + 1 };
    const text = guidesOf(style);
    expect(/hairsketch:clusters = '''([^']*)'''/.exec(text)![1]!.length).toBeGreaterThan(1 << 21);
    const back = importUsdGuides(likeBlender(text), 'sphere.usda');
    expect(back.project.style.clusters.map(clusterJson)).toEqual(clusters.map(clusterJson));
  });
});

describe('limits: never a project that Load refuses', () => {
  const curves = (n: number, extra = '') => {
    const pts: string[] = [];
    for (let i = 0; i < n; i++) {
      const a = (i / n) * Math.PI;
      const r = surface.closestPoint(addScaled(CENTRE, [Math.cos(a), Math.sin(a), 0.3], RADIUS)).point;
      pts.push(`(${r.join(', ')}), (${r[0]}, ${r[1] + 2}, ${r[2]}), (${r[0]}, ${r[1] + 4}, ${r[2]})`);
    }
    const sphere = exportUsd({ style: { surface: SPHERE, clusters: [], nextId: 1 }, mesh, mode: 'guides' });
    return decode(sphere).replace(
      /\n}\n$/,
      `\n    def BasisCurves "theirs"\n    {\n        uniform token type = "linear"\n        int[] curveVertexCounts = [${new Array(n).fill(3).join(', ')}]\n        point3f[] points = [${pts.join(', ')}]\n${extra}    }\n}\n`,
    );
  };

  it("another program's curves, one cluster each, over the strand budget: refused, saying why", () => {
    expect(importUsdGuides(curves(50), 'theirs.usda').project.style.clusters).toHaveLength(50);
    expect(() => importUsdGuides(curves(2000), 'theirs.usda')).toThrow(
      /its 2000 curves, as clusters of 256 strands each, make 512000 strands; a hairstyle holds at most 500000/,
    );
  });

  it('a coordinate beyond ±1000 cm (of a curve or of the mesh): refused, saying where; 64 control points at most', () => {
    const text = curves(3);
    const at = text.indexOf('"theirs"');
    const far = text.slice(0, at) + text.slice(at).replace(/(point3f\[\] points = \[\([^)]*\), \()([^,]*)/, '$11500');
    expect(() => importUsdGuides(far, 'theirs.usda')).toThrow(
      /^\/hairsketch\/theirs curve 0: point 1 is at \(1500, [-\d.]+, [-\d.]+\) cm; coordinates are within ±1000 cm$/,
    );
    const farMesh = text.replace(/(point3f\[\] points = \[\()([^,]*)/, '$1-2000');
    expect(() => importUsdGuides(farMesh, 'theirs.usda')).toThrow(/\/hairsketch\/surface: vertex 0 is at \(-2000, /);
    const one = curves(1);
    const long =
      one.slice(0, one.indexOf('"theirs"')) +
      one.slice(one.indexOf('"theirs"')).replace(/, \(([^()]*)\)\]/, (_, p) => {
        const [x, y, z] = p.split(', ').map(Number);
        return `, (${x}, ${y + 300}, ${z})]`;
      });
    const r = importUsdGuides(long, 'theirs.usda');
    expect(r.project.style.clusters[0]!.points).toHaveLength(64);
    expect(r.notes.join('; ')).toMatch(/1 curve cut at 64 control points/);
  });

  it('property: whatever its numbers are changed to, a guides file opens as a project Load takes, or is refused', () => {
    const style: Hairstyle = {
      surface: SPHERE,
      clusters: [clusterFrom(base(0.3), 1), clusterFrom(base(0.7), 2)],
      nextId: 3,
      fill: { on: true, density: 0.4 },
    };
    const text = guidesOf(style);
    const numbers = [...text.matchAll(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g)].filter(
      (m) => m.index! > text.indexOf('BasisCurves'),
    );
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.nat(numbers.length - 1),
            fc.constantFrom('-1', '0', '1e9', '2147483648', '-0', '0.5', '7', 'nan', '3600.5'),
          ),
          { minLength: 1, maxLength: 4 },
        ),
        (edits) => {
          let t = text;
          for (const [i, v] of [...edits].sort((a, b) => b[0] - a[0])) {
            const m = numbers[i]!;
            t = t.slice(0, m.index!) + v + t.slice(m.index! + m[0].length);
          }
          let r: ReturnType<typeof importUsdGuides>;
          try {
            r = importUsdGuides(t, 'sphere.usda');
          } catch (e) {
            expect(e).toBeInstanceOf(UsdaError);
            expect((e as Error).message).not.toMatch(/\n/);
            return;
          }
          const again = loadProject(saveProject(r.project));
          expect(again.ok ? '' : again.error).toBe('');
        },
      ),
      { numRuns: runs(60) },
    );
  });
});

describe('roots on the surface', () => {
  const style: Hairstyle = {
    surface: SPHERE,
    clusters: [clusterFrom(base(0.3), 1), clusterFrom(base(0.7), 2)],
    nextId: 3,
  };
  const shifted = (by: number, only?: number): Hairstyle => ({
    ...style,
    clusters: style.clusters.map((c, i) =>
      only !== undefined && i !== only ? c : { ...c, points: c.points.map((p) => addScaled(p, c.rootNormal, by)) },
    ),
  });

  it('roots 5.5 cm off: each whole cluster moved back onto it (its shape kept), and the note says how many and how far', () => {
    const back = importUsdGuides(guidesOf(shifted(5.5)), 'sphere.usda');
    const got = back.project.style.clusters;
    const onIt = new Surface(back.project.mesh!.mesh); // the file's mesh, at its 4 decimals
    got.forEach((g, i) => {
      const w = style.clusters[i]!;
      expect(g.twist).toEqual(w.twist); // not resampled: the 2 cm segments stayed
      expect(g.pins).toEqual(w.pins);
      // moved as a whole: the same curve, shifted
      const d = g.points[0]!.map((v, k) => v - w.points[0]![k]!);
      expect(Math.hypot(...d)).toBeLessThan(0.1);
      g.points.forEach((p, k) => {
        for (let j = 0; j < 3; j++)
          expect(p[j]! - g.points[0]![j]!).toBeCloseTo(w.points[k]![j]! - w.points[0]![j]!, 9);
      });
      expect(onIt.closestPoint(g.points[0]!).distance).toBeLessThan(1e-9);
    });
    expect(back.notes.join('; ')).toMatch(
      /2 clusters' roots were 5\.\d\d cm to 5\.\d\d cm off the surface: moved onto it/,
    );
  });

  it('within 0.05 cm: on it (kept exactly as the record has it, or put on it), nothing said; 50 cm off: refused', () => {
    const near = shifted(0.03, 0);
    const back = importUsdGuides(guidesOf(near), 'sphere.usda');
    expect(back.notes.join('; ')).not.toMatch(/moved/);
    expect(back.project.style.clusters.map(clusterJson)).toEqual(near.clusters.map(clusterJson));
    const plain = importUsdGuides(likeBlender(guidesOf(near), false), 'sphere.usda');
    expect(plain.notes.join('; ')).not.toMatch(/moved/);
    const root = plain.project.style.clusters[0]!.points[0]!;
    expect(new Surface(plain.project.mesh!.mesh).closestPoint(root).distance).toBeLessThan(1e-9);
    expect(() => importUsdGuides(guidesOf(shifted(50, 1)), 'sphere.usda')).toThrow(
      /\/hairsketch\/guides curve 1: its root is 50\.\d\d cm from the surface \(more than 10 cm\): this hair was not made on this mesh/,
    );
  });
});
