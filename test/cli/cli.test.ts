// hairsketch info | export, run as a child process the way a person runs them.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { demoProject, onFirstHead } from '../support/demo-project.ts';
import { saveProject } from '../../src/core/formats/project.ts';
import { prop, readAbc, values } from '../support/abc-read.ts';
import { FIXTURES, ROOT } from '../support/paths.ts';

const BIN = resolve(ROOT, 'bin', 'hairsketch.mjs');
const dir = mkdtempSync(join(tmpdir(), 'hairsketch-cli-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const run = (...args: string[]) => {
  const r = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', cwd: dir });
  return { code: r.status, out: r.stdout, err: r.stderr };
};

const project = demoProject({ clusters: 3, points: 6, density: 0.05, root: onFirstHead }); // 26 strands per cluster
const file = join(dir, 'p.hairsketch.json');
writeFileSync(file, saveProject(project));

describe('hairsketch info', () => {
  it('reports clusters, strands, points and the surface', () => {
    const r = run('info', file, '--json');
    expect(r.err).toBe('');
    expect(r.code).toBe(0);
    const info = JSON.parse(r.out);
    expect(info).toMatchObject({
      clusters: 3,
      strands: 78,
      clusterStrands: 78,
      fillStrands: 0,
      points: 78 * 6,
      controlPoints: 18,
      fill: null,
      surface: 'default head',
    });
    expect(info.surfaceTriangles).toBeGreaterThan(1000);
  });

  it('a bad file: its message and exit code 1; bad usage: exit code 2', () => {
    const bad = resolve(FIXTURES, 'bad-projects', 'mesh-index-out-of-range.hairsketch.json');
    const r = run('info', bad);
    expect(r.code).toBe(1);
    expect(r.err).toContain('surface.indices: triangle 2 uses vertex 9, but the mesh has 4 vertices');
    expect(r.out).toBe('');
    const missing = run('info', join(dir, 'nope.json'));
    expect(missing.code).toBe(1);
    expect(missing.err).toContain('cannot read it (ENOENT)');
    expect(run('info').code).toBe(2);
  });
});

describe('hairsketch export', () => {
  it('USD with every strand, and OBJ guides', () => {
    const usd = run('export', file, '--format', 'usd', '--strands', '-o', 'hair.usda');
    expect(usd.code).toBe(0);
    expect(usd.err).toContain('wrote hair.usda: 78 strands');
    const text = readFileSync(join(dir, 'hair.usda'), 'utf8');
    const counts = /int\[\] curveVertexCounts = \[([^\]]*)\]/.exec(text)![1]!.split(',').map(Number);
    expect(counts).toEqual(new Array(78).fill(6));
    expect(text).toContain('metersPerUnit = 0.01');

    const obj = run('export', file, '--format', 'obj', '--guides', '-o', 'guides.obj');
    expect(obj.code).toBe(0);
    const lines = readFileSync(join(dir, 'guides.obj'), 'utf8').split('\n');
    expect(lines.filter((l) => l.startsWith('l ')).length).toBe(3);
    expect(lines.filter((l) => l.startsWith('g cluster_')).length).toBe(3);
    expect(run('export', file, '--guides', '--units', 'm', '-o', 'guides-m.obj').code).toBe(0);
    expect(readFileSync(join(dir, 'guides-m.obj'), 'utf8')).toContain('\n# units: m ');
  });

  it('Alembic, by --format abc or by the .abc extension: strands and guides as curves', () => {
    for (const args of [
      ['--format', 'abc', '-o', 'hair.abc'],
      ['-o', 'same.abc'],
    ]) {
      const r = run('export', file, ...args);
      expect(r.code).toBe(0);
      expect(r.err).toContain('78 strands');
      const a = readAbc(readFileSync(join(dir, args[args.length - 1]!)));
      expect(a.top.children.map((c) => c.name)).toEqual(['hair', 'guides']);
      expect(values(prop(a.top.children[0]!.props, '.geom', 'nVertices'), Int32Array)).toEqual(
        new Int32Array(78).fill(6),
      );
    }
  });

  it('--units takes cm or m, and only for OBJ', () => {
    for (const args of [
      [file, '--units', 'ft', '-o', 'x.obj'],
      [file, '--units', 'm', '-o', 'x.usda'],
    ]) {
      const r = run('export', ...args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.err).toMatch(/units/);
    }
  });

  it('refuses bad arguments with exit code 2 and a bad project or output with 1', () => {
    for (const args of [
      [file, '--guides', '--strands', '-o', 'x.usda'],
      [file, '--format', 'fbx', '-o', 'x.fbx'],
      [file, '--format', 'usd'],
      [file, '-o', 'x.dat'],
      [file, '--colour', '-o', 'x.usda'],
      ['--format', 'usd', '-o', 'x.usda'],
    ]) {
      const r = run('export', ...args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.err, args.join(' ')).toMatch(/^hairsketch export: \S/);
    }
    const bad = resolve(FIXTURES, 'bad-projects', 'truncated.hairsketch.json');
    const r = run('export', bad, '-o', 'x.usda');
    expect(r.code).toBe(1);
    expect(r.err).toContain('looks truncated');
    const w = run('export', file, '--guides', '-o', join(dir, 'no', 'such', 'dir', 'x.usda'));
    expect(w.code).toBe(1);
    expect(w.err).toContain('cannot write');
  });
});
