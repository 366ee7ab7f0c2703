// The command line writes safely: whole files or none, never over its input, quiet on a closed
// pipe, and messages that are one short printable line whatever the file held.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { escapeControl, oneLine, streamFileAtomic, writeFileAtomic } from '../../src/cli/output.ts';
import { demoProject, onFirstHead } from '../support/demo-project.ts';
import { meshHash } from '../../src/core/formats/mesh-hash.ts';
import { saveProject } from '../../src/core/formats/project.ts';
import { ROOT } from '../support/paths.ts';
import { runCli } from '../support/run-cli.ts';

const dir = mkdtempSync(join(tmpdir(), 'hairsketch-writes-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const file = join(dir, 'p.hairsketch.json');
const text = saveProject(demoProject({ clusters: 2, points: 4, density: 0.02, root: onFirstHead }));
writeFileSync(file, text);

const cli = runCli;

describe('the command line writes safely', () => {
  it('refuses -o naming the input, and leaves it as it was', async () => {
    const r = await cli('export', file, '--guides', '-o', join(dir, '.', 'p.hairsketch.json'), '--format', 'obj');
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/the output file is the project itself/);
    expect(readFileSync(file, 'utf8')).toBe(text);
    const log = join(dir, 'log.json');
    writeFileSync(log, '{}');
    expect((await cli('replay', log, '-o', log)).code).toBe(2);
    expect(readFileSync(log, 'utf8')).toBe('{}');
  });

  it('refuses a --format that contradicts the extension, and hints .usda for .usdc', async () => {
    const r = await cli('export', file, '--guides', '--format', 'obj', '-o', join(dir, 'x.usda'));
    expect(r.code).toBe(2);
    expect(r.err).toMatch(/--format obj does not match the output file's extension \(usd\)/);
    const c = await cli('export', file, '--guides', '-o', join(dir, 'x.usdc'));
    expect(c.code).toBe(2);
    expect(c.err).toMatch(/name the file \.usda/);
    expect(readdirSync(dir).filter((f) => f.startsWith('x.'))).toEqual([]);
  });

  it('replaces a file whole, or leaves the old one and no temporary file behind', async () => {
    const out = join(dir, 'guides.obj');
    writeFileSync(out, 'old');
    expect((await cli('export', file, '--guides', '-o', out)).code).toBe(0);
    expect(readFileSync(out, 'utf8')).toMatch(/^# hairsketch/m);
    // a rename that fails (the target is a directory that is not empty) keeps the target
    const busy = join(dir, 'busy');
    mkdirSync(busy);
    writeFileSync(join(busy, 'keep'), 'k');
    expect(() => writeFileAtomic(busy, 'new')).toThrow();
    expect(readFileSync(join(busy, 'keep'), 'utf8')).toBe('k');
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('a stream that fails half-way leaves the old file and no temporary file', () => {
    const out = join(dir, 'half.usda');
    writeFileSync(out, 'old');
    expect(() =>
      streamFileAtomic(out, (f) => {
        f.write(Buffer.from('#usda 1.0\n'));
        f.writeAt(0, Buffer.from('#'));
        throw Object.assign(new Error('no space left on device'), { code: 'ENOSPC' });
      }),
    ).toThrow(/no space/);
    expect(readFileSync(out, 'utf8')).toBe('old');
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('streams every strand to stdout as the same bytes it writes to a file (Alembic too)', async () => {
    const bin = resolve(ROOT, 'bin', 'hairsketch.mjs');
    const many = join(dir, 'many.hairsketch.json');
    writeFileSync(many, saveProject(demoProject({ clusters: 6, points: 6, density: 0.5, root: onFirstHead })));
    for (const ext of ['usda', 'obj', 'abc']) {
      const file = join(dir, `many.${ext}`);
      const w = await cli('export', many, '-o', file);
      expect(w.code, w.err).toBe(0);
      const fmt = ext === 'usda' ? 'usd' : ext;
      const s = spawnSync(process.execPath, [bin, 'export', many, '--format', fmt, '-o', '-'], {
        maxBuffer: 1 << 28,
      });
      expect(s.status, String(s.stderr)).toBe(0);
      expect(Buffer.compare(s.stdout, readFileSync(file)), ext).toBe(0);
    }
    expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
  });

  it('ends quietly when the reader of stdout goes away', () => {
    const bin = resolve(ROOT, 'bin', 'hairsketch.mjs');
    const r = spawnSync(
      'sh',
      ['-c', `"${process.execPath}" "${bin}" export "${file}" --guides --format obj -o - | head -c 10`],
      {
        encoding: 'utf8',
      },
    );
    expect(r.stdout.length).toBe(10);
    expect(r.stderr).toBe('');
    // and when it goes away while every strand of a file of many megabytes is still streaming
    const big = join(dir, 'big.hairsketch.json');
    writeFileSync(big, saveProject(demoProject({ clusters: 12, points: 10, density: 1, root: onFirstHead })));
    const s = spawnSync(
      'sh',
      ['-c', `"${process.execPath}" "${bin}" export "${big}" --format obj -o - | head -c 10; echo " $?"`],
      { encoding: 'utf8' },
    );
    expect(s.stdout).toBe('# hairsket 0\n');
    expect(s.stderr).toBe('');
  });

  it('escapes control characters from the file and caps a message at 300 characters', async () => {
    const positions = new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10]);
    const indices = new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]);
    const name = '\u001b[2Jevil\nname\u0085';
    const mesh = { positions, indices };
    const p = demoProject({ clusters: 0, points: 2, density: 0, root: onFirstHead });
    const meshFile = join(dir, 'mesh.hairsketch.json');
    writeFileSync(
      meshFile,
      saveProject({
        ...p,
        style: { ...p.style, surface: { kind: 'mesh', name, hash: meshHash(mesh) } },
        mesh: { mesh, name, sourceUnits: 'cm', sourceUpAxis: '+Y' },
      }),
    );
    const r = await cli('info', meshFile);
    expect(r.code).toBe(0);
    expect(r.out).toContain('mesh "\\x1b[2Jevil\\x0aname\\x85"');
    const cut = oneLine(`a${'\n'.repeat(1000)}`);
    expect(cut.startsWith('a\\x0a')).toBe(true);
    expect(cut.endsWith('... (4001 characters)')).toBe(true);
    expect(cut.length).toBe(300);
    expect(oneLine('x'.repeat(10_000)).length).toBe(300);
    expect(escapeControl('tab\there\u2028')).toBe('tab\\x09here\\u2028');
  });
});
