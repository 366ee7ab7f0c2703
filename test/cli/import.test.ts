// hairsketch import guides.usda -o x.hairsketch.json, and info / export taking a .usda directly.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { sampleHairstyle } from '../../src/core/hair/sample-style.ts';
import { defaultSurface } from '../../src/core/surface/default-heads.ts';
import { defaultCamera } from '../../src/core/view/camera.ts';
import { loadProject } from '../../src/core/formats/project.ts';
import { surfaceMesh } from '../../src/core/open/project-scene.ts';
import { exportUsd } from '../../src/core/export/usd.ts';
import { runCli } from '../support/run-cli.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-import-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
// clusters rooted on the default head itself (a demo project's stand-in sphere would be snapped)
const head = defaultSurface('first');
const project = {
  style: sampleHairstyle(head.surface, head.field, 3, { points: 6, density: 0.05 }),
  camera: defaultCamera(),
  activeColour: [0.3, 0.2, 0.1] as const,
};
const guides = join(dir, 'guides.usda');
writeFileSync(guides, exportUsd({ style: project.style, mesh: surfaceMesh(project), mode: 'guides' }));

describe('hairsketch import', () => {
  it('writes a project with the same clusters on the default head', async () => {
    const out = join(dir, 'back.hairsketch.json');
    const r = await runCli('import', guides, '-o', out);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(
      /^wrote .*back\.hairsketch\.json: 3 clusters on the default head\nhairsketch import: .*guides\.usda: read as centimetres, \+Y up\n$/,
    );
    const p = loadProject(readFileSync(out, 'utf8'));
    if (!p.ok) throw new Error(p.error);
    expect(p.project.style.clusters.map((c) => c.id)).toEqual(project.style.clusters.map((c) => c.id));
    expect(p.project.style.clusters.map((c) => c.seed)).toEqual(project.style.clusters.map((c) => c.seed));
  });

  it('info and export take the .usda as they take a project', async () => {
    const info = await runCli('info', guides, '--json');
    expect(info.code).toBe(0);
    expect(JSON.parse(info.out)).toMatchObject({ clusters: 3, controlPoints: 18, surface: 'default head' });
    const abc = join(dir, 'hair.abc');
    const ex = await runCli('export', guides, '-o', abc, '--guides');
    expect(ex.code).toBe(0);
    expect(readFileSync(abc).subarray(0, 5).toString()).toBe('Ogawa');
  });

  it('bad usage says so (exit 2); a bad file says why in one line and writes nothing (exit 1)', async () => {
    expect((await runCli('import', guides)).code).toBe(2);
    expect((await runCli('import', guides, '-o', join(dir, 'x.json'))).err).toMatch(/name it \.\.\.\.hairsketch\.json/);
    expect((await runCli('import', join(dir, 'p.json'), '-o', join(dir, 'y.hairsketch.json'))).code).toBe(2);
    const bad = join(dir, 'bad.usda');
    writeFileSync(bad, '#usda 1.0\ndef Xform "a" {\n  float3 xformOp:translate = (1, 2\n}\n');
    const out = join(dir, 'bad.hairsketch.json');
    const r = await runCli('import', bad, '-o', out);
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/^hairsketch import: .*bad\.usda: line 4: expected "," between tuple elements, found "}"\n$/);
    expect(() => readFileSync(out)).toThrow();
  });
});
