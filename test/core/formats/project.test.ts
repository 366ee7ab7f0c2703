import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { demoProject } from '../../support/demo-project.ts';
import { meshHash } from '../../../src/core/formats/mesh-hash.ts';
import { loadProject, PROJECT_LIMITS, saveProject, type Project } from '../../../src/core/formats/project.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { FIXTURES } from '../../support/paths.ts';
import { runs } from '../../support/fc-runs.ts';

const BAD = join(FIXTURES, 'bad-projects');

function mustLoad(text: string): Project {
  const r = loadProject(text);
  if (!r.ok) throw new Error(r.error);
  return r.project;
}

const num = fc.double({ min: -500, max: 500, noNaN: true, noDefaultInfinity: true });
const point = fc.tuple(num, num, num) as fc.Arbitrary<Vec3>;
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const cluster = (id: number) =>
  fc
    .record({
      points: fc.array(point, { minLength: 2, maxLength: 20 }),
      twist: fc.array(fc.double({ min: -720, max: 720, noNaN: true }), { maxLength: 20 }),
      radius: fc.double({ min: 0.01, max: 5, noNaN: true }),
      density: unit,
      frizz: unit,
      colour: fc.tuple(unit, unit, unit),
      pins: fc.array(fc.integer({ min: 1, max: 19 }), { maxLength: 5 }),
      rootNormal: point.filter((p) => Math.hypot(...p) > 1e-3),
      seed: fc.nat(),
    })
    .map((r) => makeCluster({ id, ...r }));
const project = fc.integer({ min: 0, max: 6 }).chain((n) =>
  fc.tuple(...Array.from({ length: n }, (_, i) => cluster(i + 1)), unit).map((arr) => {
    const clusters = arr.slice(0, n) as ReturnType<typeof makeCluster>[];
    return {
      style: { surface: { kind: 'default-head' as const }, clusters, nextId: n + 1 },
      camera: defaultCamera(800, 600),
      activeColour: [arr[n] as number, 0.2, 0.3],
    } as Project;
  }),
);

describe('project files', () => {
  it('save -> load reproduces every number bit for bit (-0 included), and save again gives the same bytes', () => {
    fc.assert(
      fc.property(project, (p) => {
        const text = saveProject(p);
        const q = mustLoad(text);
        expect(q).toEqual(p);
        for (let i = 0; i < p.style.clusters.length; i++) {
          const a = p.style.clusters[i]!,
            b = q.style.clusters[i]!;
          for (let j = 0; j < a.points.length; j++)
            for (let k = 0; k < 3; k++) expect(Object.is(a.points[j]![k], b.points[j]![k])).toBe(true);
        }
        expect(saveProject(q)).toBe(text);
      }),
      { numRuns: runs(60) },
    );
  });

  it('keeps an embedded mesh exactly, with its name, source units and scalp weights', () => {
    const positions = new Float32Array([0, 0, 0, 10.1, 0, 0, 0, 10.3, 0, 0, 0, 10.7]);
    const indices = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
    const mesh = { positions, indices, scalp: new Float32Array([0, 0.5, 1, 0.25]) };
    const base = demoProject({ clusters: 3, points: 5 });
    const p: Project = {
      ...base,
      style: { ...base.style, surface: { kind: 'mesh', name: 'head.obj', hash: meshHash(mesh) } },
      mesh: { mesh, name: 'head.obj', sourceUnits: 'dm', sourceUpAxis: '+Z' },
    };
    const text = saveProject(p);
    const q = mustLoad(text);
    expect(q.mesh!.mesh.positions).toEqual(positions);
    expect(q.mesh!.mesh.indices).toEqual(indices);
    expect(q.mesh!.mesh.scalp).toEqual(mesh.scalp);
    expect(q.mesh!.sourceUnits).toBe('dm');
    expect(q.style).toEqual(p.style);
    expect(saveProject(q)).toBe(text);
  });

  it('keeps default-head parameters', () => {
    const base = demoProject({ clusters: 1, points: 3 });
    const p: Project = {
      ...base,
      style: { ...base.style, surface: { kind: 'default-head', params: { width: 15.5 } } },
    };
    expect(mustLoad(saveProject(p)).style.surface).toEqual(p.style.surface);
  });

  it('has a corpus of at least 25 broken files, each refused with its own message', () => {
    const expected = JSON.parse(readFileSync(join(BAD, 'expected.json'), 'utf8')) as Record<string, string>;
    const files = readdirSync(BAD)
      .filter((f) => f.endsWith('.hairsketch.json'))
      .sort();
    expect(files.length).toBeGreaterThanOrEqual(25);
    expect(Object.keys(expected).sort()).toEqual(files);
    const current = demoProject({ clusters: 4, points: 6 });
    const before = saveProject(current);
    const messages = new Set<string>();
    for (const f of files) {
      const r = loadProject(readFileSync(join(BAD, f), 'utf8'));
      expect(r.ok, f).toBe(false);
      if (!r.ok) {
        expect(r.error, f).toContain(expected[f]);
        messages.add(r.error);
      }
    }
    expect(messages.size).toBe(files.length);
    expect(saveProject(current)).toBe(before);
  });

  it('refuses 200 MB of nothing before parsing it', () => {
    const big = ' '.repeat(200 * 1024 * 1024);
    const r = loadProject(big);
    expect(r).toEqual({
      ok: false,
      error: `the file is 200.0 MB; the limit for a project is ${PROJECT_LIMITS.maxFileChars / 1048576} MB`,
    });
  });

  it('refuses a million clusters by count, not by walking them', () => {
    const text = saveProject(demoProject({ clusters: 1, points: 3 })).replace(
      /"clusters":\[[\s\S]*\]\}/,
      `"clusters":[${'0,'.repeat(999_999)}0]}`,
    );
    const r = loadProject(text);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toBe('clusters: 1000000 clusters; the limit is 10000');
  });

  it('reports at most three problems and counts the rest', () => {
    const j = JSON.parse(saveProject(demoProject({ clusters: 5, points: 3 })));
    for (const c of j.clusters) c.density = 7;
    const r = loadProject(JSON.stringify(j));
    expect(r.ok).toBe(false);
    if (!r.ok)
      expect(r.error).toMatch(
        /^clusters\[0\]\.density: .*; clusters\[1\]\.density: .*; clusters\[2\]\.density: .*; and 2 more problems$/,
      );
  });
});
