// The house rules that keep the core portable and the data flowing one way, checked on the
// import statements themselves.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { ROOT } from './support/paths.ts';

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** Every module a file imports: repository-relative paths for local ones, bare names otherwise. */
function importsOf(file: string): string[] {
  const text = readFileSync(file, 'utf8');
  return [...text.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)].map(
    (m) => {
      const spec = (m[1] ?? m[2])!;
      return spec.startsWith('.') ? relative(ROOT, resolve(dirname(file), spec)) : spec;
    },
  );
}

const core = files(resolve(ROOT, 'src', 'core')).map((f) => ({ file: relative(ROOT, f), imports: importsOf(f) }));

describe('the core', () => {
  it('imports neither the page, the renderer, the command line, nor test code', () => {
    const bad = core.flatMap((f) =>
      f.imports
        .filter((i) => /^(src\/(app|render|cli)|test|e2e|bench|scripts)\//.test(i))
        .map((i) => `${f.file} -> ${i}`),
    );
    expect(bad).toEqual([]);
  });

  it('touches node:fs only in io adapters, and no DOM or WebGL anywhere', () => {
    const fs = core.filter((f) => f.imports.some((i) => /^(node:)?fs/.test(i)) && !f.file.startsWith('src/core/io/'));
    expect(fs.map((f) => f.file)).toEqual([]);
    for (const f of core) {
      const text = readFileSync(resolve(ROOT, f.file), 'utf8');
      expect(/\b(document|window|HTMLElement|WebGL2?RenderingContext)\b\s*[.(]/.test(text), f.file).toBe(false);
    }
  });

  it('keeps the stroke pipeline one way: sketch/ never imports tools/', () => {
    const back = core
      .filter((f) => f.file.startsWith('src/core/sketch/'))
      .flatMap((f) => f.imports.filter((i) => i.startsWith('src/core/tools/')).map((i) => `${f.file} -> ${i}`));
    expect(back).toEqual([]);
  });

  it('the engine imports no tool file, only the tool list and the tool interface', () => {
    const engine = core.filter((f) => f.file === 'src/core/engine.ts' || f.file.startsWith('src/core/engine/'));
    const tools = engine.flatMap((f) => f.imports.filter((i) => i.startsWith('src/core/tools/')));
    expect(new Set(tools)).toEqual(new Set(['src/core/tools/index.ts', 'src/core/tools/tool.ts']));
  });
});
