// A seeded mutation fuzzer over project files and session logs, run through the command line as
// a person would run it: every case ends with exit code 0 or 1, one printable line of at most
// 300 characters, a complete output file or none (and no temporary file), and bounded memory.
// HAIRSKETCH_FUZZ_RUNS sets the number of cases (default 300); FC_SEED picks another seed.
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { demoProject } from '../../support/demo-project.ts';
import { saveProject } from '../../../src/core/formats/project.ts';
import { stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { runCli } from '../../support/run-cli.ts';
import { testEngine } from '../../support/engine.ts';

const RUNS = Number(process.env.HAIRSKETCH_FUZZ_RUNS ?? 300);
const dir = mkdtempSync(join(tmpdir(), 'hairsketch-fuzz-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const demo = demoProject({ clusters: 3, points: 6, density: 0.02 });
const PROJECT = saveProject(demo);
const LOG = (() => {
  const e = testEngine({ ...defaultSurface('first'), camera: defaultCamera(640, 480), style: demo.style });
  let t = 0;
  const ptr = (phase: 'down' | 'move' | 'up', x: number, y: number) =>
    e.handle({
      type: 'pointer',
      phase,
      x,
      y,
      pressure: 0.5,
      pointerType: 'pen',
      eraser: false,
      barrel: false,
      buttons: phase === 'up' ? 0 : 1,
      t: (t += 8),
    });
  ptr('down', 300, 200);
  for (let k = 1; k < 12; k++) ptr('move', 300 + k * 4, 200 + k * 6);
  ptr('up', 350, 270);
  e.handle({ type: 'key', key: 'z', ctrl: true, shift: false, alt: false, t: (t += 8) });
  return stringifySessionLog(e.sessionLog());
})();

/** Values a hostile or careless file might hold, as JSON text. */
const NASTY = [
  '1e309',
  '-1e309',
  '-0',
  'NaN',
  'null',
  'true',
  '""',
  '"\\u001b[2J\\n\\u0085"',
  '{}',
  '[]',
  `"${'x'.repeat(5000)}"`,
  `[${'"x",'.repeat(20_000)}"x"]`,
  `${'['.repeat(5000)}${']'.repeat(5000)}`,
  '1500',
  '4294967296',
  '0.5',
  '{"uri":"http://example.invalid/"}',
];

type Mutation = { kind: number; at: number; len: number; pick: number; bytes: string };
const mutation = fc.record({
  kind: fc.integer({ min: 0, max: 6 }),
  at: fc.nat(),
  len: fc.integer({ min: 1, max: 200 }),
  pick: fc.nat(),
  bytes: fc.string({ unit: 'binary', maxLength: 12 }),
});

/** Where values start in JSON text: after a colon, a bracket or a comma. */
function valueStarts(text: string): number[] {
  const out: number[] = [];
  for (let i = 0; i < text.length; i++) if (':[,'.includes(text[i]!)) out.push(i + 1);
  return out;
}

/** The end of the JSON value starting at i (a number, literal, string, or bracketed value). */
function valueEnd(text: string, i: number): number {
  let depth = 0,
    inStr = false;
  for (let j = i; j < text.length; j++) {
    const c = text[j]!;
    if (inStr) {
      if (c === '\\') j++;
      else if (c === '"') {
        inStr = false;
        if (depth === 0) return j + 1;
      }
    } else if (c === '"') inStr = true;
    else if (c === '[' || c === '{') depth++;
    else if (c === ']' || c === '}') {
      if (depth === 0) return j;
      if (--depth === 0) return j + 1;
    } else if (c === ',' && depth === 0) return j;
  }
  return text.length;
}

function mutate(text: string, m: Mutation): string {
  const at = m.at % (text.length + 1);
  switch (m.kind) {
    case 0: // replace a value with a nasty one
    case 1: {
      const starts = valueStarts(text);
      const s = starts[m.pick % starts.length]!;
      return text.slice(0, s) + NASTY[m.pick % NASTY.length]! + text.slice(valueEnd(text, s));
    }
    case 2: // duplicate a key and its value
      return text.replace(/"(\w+)":("[^"]*"|-?[\d.e+-]+)/, (all) => `${all},${all}`);
    case 3: // cut the file short
      return text.slice(0, at);
    case 4: // delete a stretch
      return text.slice(0, at) + text.slice(at + m.len);
    case 5: // insert raw bytes (control characters, quotes, a byte-order mark)
      return `${text.slice(0, at)}${m.pick % 3 === 0 ? '\ufeff' : ''}${m.bytes}${text.slice(at)}`;
    default: // repeat a stretch
      return text.slice(0, at) + text.slice(at, at + m.len).repeat(1 + (m.pick % 50)) + text.slice(at);
  }
}

const cli = (args: string[]) => runCli(...args);

function checkOutcome(r: { code: number; err: string }, out: string | null, complete: (text: string) => boolean) {
  expect([0, 1]).toContain(r.code);
  if (r.code === 1) {
    const lines = r.err.split('\n').filter((l) => l !== '');
    expect(lines.length).toBe(1);
    expect(lines[0]!.length).toBeLessThanOrEqual(300);
    expect(
      [...lines[0]!].every((c) => c.charCodeAt(0) >= 0x20 && (c.charCodeAt(0) < 0x7f || c.charCodeAt(0) > 0x9f)),
    ).toBe(true);
    if (out) expect(existsSync(out)).toBe(false);
  } else if (out) expect(complete(readFileSync(out, 'utf8'))).toBe(true);
  expect(readdirSync(dir).filter((f) => f.endsWith('.tmp'))).toEqual([]);
}

describe('mutation fuzzer', () => {
  it(`${RUNS} mutated projects and session logs end cleanly`, async () => {
    let n = 0;
    await fc.assert(
      fc.asyncProperty(fc.boolean(), fc.array(mutation, { minLength: 1, maxLength: 3 }), async (isLog, ms) => {
        const text = ms.reduce(mutate, isLog ? LOG : PROJECT);
        const input = join(dir, isLog ? 'in.session.json' : 'in.hairsketch.json');
        writeFileSync(input, text);
        const out = join(dir, isLog ? 'out.json' : 'out.obj');
        rmSync(out, { force: true });
        n++;
        if (isLog) {
          const r = await cli(['replay', input, '-o', out]);
          checkOutcome(r, out, (t) => JSON.parse(t).clusters !== undefined);
        } else {
          checkOutcome(await cli(['info', input]), null, () => true);
          // export too, on every third project (it is the slower path)
          if (n % 3 === 0)
            checkOutcome(await cli(['export', input, '--guides', '--format', 'obj', '-o', out]), out, (t) =>
              t.endsWith('\n'),
            );
        }
        expect(process.memoryUsage().heapUsed).toBeLessThan(1.5 * 2 ** 30);
      }),
      { numRuns: RUNS },
    );
  }, 600_000);
});
