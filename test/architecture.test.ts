// The house rules that keep the core portable and the data flowing one way, checked on the import
// statements themselves: the core's rooms in layers (a room imports only its own files and rooms
// below it), no circle of files anywhere, the page and the command line above the core and apart
// from each other, tools reached only through their list, and version numbers read only by the
// session profile.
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

const src = files(resolve(ROOT, 'src')).map((f) => ({ file: relative(ROOT, f), imports: importsOf(f) }));
const core = src.filter((f) => f.file.startsWith('src/core/'));

/**
 * The core's rooms, lowest first. A file imports only files of its own room or of rooms below:
 * maths, the view, the surface, the hair model, the session profile, file formats, strands, the
 * hair scene, then the stroke pipeline (sketch), export writers and import readers side by side,
 * the tools, the engine, and opening work (replay, a project's surface) on top.
 */
const LAYERS: Record<string, number> = {
  math: 0,
  view: 1,
  surface: 2,
  hair: 3,
  profile: 4,
  formats: 5,
  strands: 6,
  scene: 7,
  sketch: 8,
  export: 8,
  import: 8,
  tools: 9,
  engine: 10,
  open: 11,
};

const room = (file: string): string => file.split('/')[2]!;

describe('the core', () => {
  it('has every file in a room of the layers', () => {
    expect(core.filter((f) => !(room(f.file) in LAYERS)).map((f) => f.file)).toEqual([]);
  });

  it('imports no room above its own, nor a sibling room of the same layer', () => {
    const up = core.flatMap((f) =>
      f.imports
        .filter((i) => i.startsWith('src/core/'))
        .filter((i) => room(i) !== room(f.file) && !(LAYERS[room(i)]! < LAYERS[room(f.file)]!))
        .map((i) => `${f.file} -> ${i}`),
    );
    expect(up).toEqual([]);
  });

  it('imports neither the page, the renderer, the command line, nor test code', () => {
    const bad = core.flatMap((f) =>
      f.imports
        .filter((i) => /^(src\/(app|render|cli)|test|e2e|bench|scripts)\//.test(i))
        .map((i) => `${f.file} -> ${i}`),
    );
    expect(bad).toEqual([]);
  });

  it('uses no Node module but in the Node worker pool, and no DOM or WebGL anywhere', () => {
    const node = core.filter(
      (f) =>
        f.imports.some((i) => /^node:|^(fs|path|os|worker_threads)$/.test(i)) &&
        !/strands\/(parallel|node-worker)\.ts$/.test(f.file),
    );
    expect(node.map((f) => f.file)).toEqual([]);
    for (const f of core) {
      const text = readFileSync(resolve(ROOT, f.file), 'utf8');
      expect(/\b(document|window|HTMLElement|WebGL2?RenderingContext)\b\s*[.(]/.test(text), f.file).toBe(false);
    }
  });

  it('reads version numbers only in the session profile (no comparison with a version, no default one)', () => {
    const bad: string[] = [];
    for (const f of core) {
      if (f.file === 'src/core/profile/profile.ts') continue;
      const text = readFileSync(resolve(ROOT, f.file), 'utf8');
      const lines = text.split('\n');
      lines.forEach((line, i) => {
        if (/^\s*(\/\/|\*|\/\*)/.test(line)) return;
        if (
          /\b(recognizer|picking|trackball|mirroring|meshMath|version|Version)\s*(===|!==|>=|<=|>|<)\s*\d/.test(line) ||
          /\b(recognizer|picking|trackball|mirroring|meshMath)\s*\?\?\s*\d/.test(line) ||
          /\bsettings\.(recognizer|picking|trackball|mirroring|meshMath|tools)\b/.test(line)
        )
          bad.push(`${f.file}:${i + 1}: ${line.trim()}`);
      });
    }
    expect(bad).toEqual([]);
  });

  it('keeps the stroke pipeline one way: sketch/ never imports tools/', () => {
    const back = core
      .filter((f) => f.file.startsWith('src/core/sketch/'))
      .flatMap((f) => f.imports.filter((i) => i.startsWith('src/core/tools/')).map((i) => `${f.file} -> ${i}`));
    expect(back).toEqual([]);
  });

  it('the engine imports no tool file, only the tool list and the tool interface', () => {
    const engine = core.filter((f) => f.file.startsWith('src/core/engine/'));
    const tools = engine.flatMap((f) => f.imports.filter((i) => i.startsWith('src/core/tools/')));
    expect(new Set(tools)).toEqual(new Set(['src/core/tools/index.ts', 'src/core/tools/tool.ts']));
  });
});

describe('around the core', () => {
  it('the page, the renderer and the command line reach tools only through the list', () => {
    const bad = src
      .filter((f) => !f.file.startsWith('src/core/'))
      .flatMap((f) =>
        f.imports
          .filter((i) => i.startsWith('src/core/tools/') && i !== 'src/core/tools/index.ts')
          .map((i) => `${f.file} -> ${i}`),
      );
    expect(bad).toEqual([]);
  });

  it('the renderer knows neither the page nor the command line, and the command line not the page or renderer', () => {
    const bad = src.flatMap((f) =>
      f.imports
        .filter(
          (i) =>
            (f.file.startsWith('src/render/') && /^src\/(app|cli)\//.test(i)) ||
            (f.file.startsWith('src/cli/') && /^src\/(app|render)\//.test(i)),
        )
        .map((i) => `${f.file} -> ${i}`),
    );
    expect(bad).toEqual([]);
  });

  it('has no circle of files: every import graph of src is a tree of layers', () => {
    const graph = new Map(src.map((f) => [f.file, f.imports.filter((i) => i.startsWith('src/'))]));
    // Tarjan's strongly connected components: any with more than one file is a circle
    const index = new Map<string, number>(),
      low = new Map<string, number>(),
      stack: string[] = [],
      on = new Set<string>(),
      circles: string[][] = [];
    let n = 0;
    const visit = (v: string): void => {
      index.set(v, n);
      low.set(v, n++);
      stack.push(v);
      on.add(v);
      for (const w of graph.get(v) ?? []) {
        if (!index.has(w)) {
          visit(w);
          low.set(v, Math.min(low.get(v)!, low.get(w)!));
        } else if (on.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
      }
      if (low.get(v) === index.get(v)) {
        const c: string[] = [];
        for (;;) {
          const w = stack.pop()!;
          on.delete(w);
          c.push(w);
          if (w === v) break;
        }
        if (c.length > 1) circles.push(c.sort());
      }
    };
    for (const v of graph.keys()) if (!index.has(v)) visit(v);
    expect(circles).toEqual([]);
  });
});
