// Issue 21 on the command line: info counts what a strands export writes (the clusters' strands and
// the fill's), roots off the surface are moved with a line saying so (or the file is refused), and
// import turns a strands file back into its clusters and never writes a project info would refuse.
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { loadProject, type Project, saveProject } from '../../src/core/formats/project.ts';
import { sampleHairstyle } from '../../src/core/hair/sample-style.ts';
import { defaultSurface } from '../../src/core/surface/default-heads.ts';
import { defaultCamera } from '../../src/core/view/camera.ts';
import { runCli } from '../support/run-cli.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-info-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const head = defaultSurface('first');
const base = sampleHairstyle(head.surface, head.field, 4, { points: 6, density: 0.05 });
const project: Project = {
  style: { ...base, fill: { on: true, density: 0.03 } },
  camera: defaultCamera(),
  activeColour: [0.3, 0.2, 0.1],
};
const file = join(dir, 'fill.hairsketch.json');
writeFileSync(file, saveProject(project));
const usdCurves = (path: string): number =>
  /int\[\] curveVertexCounts = \[([^\]]*)\]/.exec(readFileSync(path, 'utf8'))![1]!.split(',').length;

describe('hairsketch info', () => {
  it("counts the clusters' strands, the fill's and the total a strands export writes", async () => {
    const info = await runCli('info', file, '--json');
    expect(info.code).toBe(0);
    expect(info.err).toBe('');
    const j = JSON.parse(info.out);
    expect(j).toMatchObject({ clusters: 4, clusterStrands: 4 * 26, fill: { on: true, density: 0.03 } });
    expect(j.fillStrands).toBeGreaterThan(100);
    expect(j.strands).toBe(j.clusterStrands + j.fillStrands);
    const out = join(dir, 'hair.usda');
    const ex = await runCli('export', file, '-o', out);
    expect(ex.err).toContain(`wrote ${out}: ${j.strands} strands`);
    expect(usdCurves(out)).toBe(j.strands);
    const text = await runCli('info', file);
    expect(text.out).toContain(`strands   ${j.strands} (104 of the clusters, ${j.fillStrands} fill)\n`);
    expect(text.out).toContain('fill      on, density 0.03\n');
  });

  it('roots off the surface: moved, and a line says so; 50 cm off: refused, nothing written', async () => {
    const off = (by: number): string => {
      const p = join(dir, `off${by}.hairsketch.json`);
      const clusters = base.clusters.map((c, i) =>
        i === 1 ? { ...c, points: c.points.map((q) => [q[0], q[1] + by, q[2]] as const) } : c,
      );
      writeFileSync(p, saveProject({ ...project, style: { ...project.style, clusters } }));
      return p;
    };
    const near = await runCli('info', off(5.5), '--json');
    expect(near.code).toBe(0);
    expect(near.err).toMatch(
      /^hairsketch info: .*off5\.5\.hairsketch\.json: 1 cluster's root was [\d.]+ cm off the surface: moved onto it\n$/,
    );
    const far = off(50);
    const out = join(dir, 'far.usda');
    for (const r of [await runCli('info', far), await runCli('export', far, '--guides', '-o', out)]) {
      expect(r.code).toBe(1);
      expect(r.err).toMatch(
        /clusters\[1\]: the root is [\d.]+ cm from the surface \(more than 10 cm\): this hair was not made on this surface\n$/,
      );
    }
    expect(existsSync(out)).toBe(false);
  });
});

describe('hairsketch import of a strands file', () => {
  it('opens our strands file as its clusters and fill, exactly: info says the same as for the project', async () => {
    const usd = join(dir, 'strands.usda');
    expect((await runCli('export', file, '--strands', '-o', usd)).code).toBe(0);
    const back = join(dir, 'back.hairsketch.json');
    const r = await runCli('import', usd, '-o', back);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/4 clusters from the record hairsketch wrote with these \d+ strands/);
    const a = JSON.parse((await runCli('info', file, '--json')).out);
    const b = JSON.parse((await runCli('info', back, '--json')).out);
    expect(b).toEqual(a);
    const p = loadProject(readFileSync(back, 'utf8'));
    expect(p.ok && p.project.style.clusters).toEqual(project.style.clusters);
  });

  it("refuses one it cannot hold (another program's curves over the strand budget), writing nothing", async () => {
    const usd = join(dir, 'strands.usda');
    // hair curves with nothing of ours: each curve one cluster of the default density
    const text = readFileSync(usd, 'utf8');
    const n = 2100;
    const roots = base.clusters.map((c) => c.points[0]!);
    const pts = Array.from({ length: n }, (_, i) => {
      const r = roots[i % roots.length]!;
      return `(${r[0]}, ${r[1]}, ${r[2]}), (${r[0]}, ${r[1] + 2}, ${r[2]})`;
    });
    const theirs = text
      .slice(0, text.indexOf('    def BasisCurves'))
      .concat(
        `    def BasisCurves "theirs"\n    {\n        uniform token type = "linear"\n        int[] curveVertexCounts = [${new Array(n).fill(2).join(', ')}]\n        point3f[] points = [${pts.join(', ')}]\n    }\n}\n`,
      );
    const big = join(dir, 'theirs.usda');
    writeFileSync(big, theirs);
    const out = join(dir, 'theirs.hairsketch.json');
    const r = await runCli('import', big, '-o', out);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(
      /its 2100 curves, as clusters of 256 strands each, make 537600 strands; a hairstyle holds at most 500000/,
    );
    expect(existsSync(out)).toBe(false);
  });
});
