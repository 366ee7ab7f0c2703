// Hostile and careless inputs to the loaders: each is refused with a message naming the place,
// or (a byte-order mark) accepted.
import { describe, expect, it } from 'vitest';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import { HAIR_BUDGET } from '../../../src/core/hair/cluster-schema.ts';
import { decodeHistory, encodeHistory } from '../../../src/core/formats/history-file.ts';
import { MAX_JSON_DEPTH, parseJsonText } from '../../../src/core/formats/json-text.ts';
import { loadProject, saveProject, type Project } from '../../../src/core/formats/project.ts';
import { parseSessionLog, SESSION_FORMAT, SESSION_VERSION } from '../../../src/core/formats/session-log.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';

const cluster = (id: number, n = 3, density = 0.5) =>
  makeCluster({ id, density, points: Array.from({ length: n }, (_, i) => [0, 10 - i * 2, 0] as const) });
const project = (clusters = [cluster(1)]): Project => ({
  style: { surface: { kind: 'default-head' }, clusters, nextId: clusters.length + 1 },
  camera: defaultCamera(800, 600),
  activeColour: [0.1, 0.2, 0.3],
});
const error = (text: string): string => {
  const r = loadProject(text);
  return r.ok ? 'accepted' : r.error;
};
const log = (extra: Record<string, unknown> = {}) => ({
  format: SESSION_FORMAT,
  version: SESSION_VERSION,
  viewport: { width: 800, height: 600 },
  camera: defaultCamera(800, 600),
  settings: { level: 1, eraser: false, activeColour: [0.1, 0.1, 0.1] },
  events: [],
  ...extra,
});
const logError = (text: string): string => {
  try {
    parseSessionLog(text);
    return 'accepted';
  } catch (e) {
    return (e as Error).message;
  }
};

describe('JSON text from outside', () => {
  it('accepts a UTF-8 byte-order mark before a project', () => {
    const text = saveProject(project());
    expect(loadProject(`\ufeff${text}`)).toEqual(loadProject(text));
    expect(logError(`\ufeff${JSON.stringify(log())}`)).toBe('accepted');
  });

  it('refuses a key repeated in one object, naming the place, however the key is spelt', () => {
    const text = saveProject(project());
    expect(error(text.replace('"radius":1,', '"radius":1,"radius":2,'))).toBe(
      'clusters[0]: the key "radius" appears twice',
    );
    expect(error(text.replace('"radius":1,', '"radius":1,"r\\u0061dius":2,'))).toBe(
      'clusters[0]: the key "radius" appears twice',
    );
    expect(logError(JSON.stringify(log()).replace('"eraser":false', '"eraser":false,"eraser":true'))).toMatch(
      /settings: the key "eraser" appears twice/,
    );
    // the same key in different objects is fine
    expect(parseJsonText('[{"a":1},{"a":2}]').ok).toBe(true);
  });

  it('refuses nesting deeper than the limit without walking it', () => {
    const deep = `${'['.repeat(100_000)}${']'.repeat(100_000)}`;
    expect(error(`{"format":${deep}}`)).toMatch(new RegExp(`nested deeper than ${MAX_JSON_DEPTH} levels`));
    expect(logError(`{"format":${deep}}`)).toMatch(/nested deeper/);
    expect(parseJsonText(`${'['.repeat(MAX_JSON_DEPTH)}${']'.repeat(MAX_JSON_DEPTH)}`).ok).toBe(true);
  });

  it('refuses a field of millions of bad values by its length, at the first problem', () => {
    const raw = JSON.parse(saveProject(project()));
    raw.clusters[0].points = Array(4_000_000).fill('x');
    expect(error(JSON.stringify(raw))).toBe(
      'clusters[0].points: Too big: expected array to have <=64 items, got 4000000',
    );
    const style = { surface: { kind: 'default-head' }, clusters: raw.clusters, nextId: 2 };
    expect(logError(JSON.stringify(log({ style })))).toBe(
      'session log is malformed: style.clusters[0].points: Too big: expected array to have <=64 items, got 4000000',
    );
  });

  it('names only the first bad event of many', () => {
    const events = Array(200_000).fill({ type: 'key', key: 'z', ctrl: 'no', shift: false, alt: false, t: 0 });
    expect(logError(JSON.stringify(log({ events })))).toBe(
      'session log is malformed: events[0].ctrl: expected boolean, got a string',
    );
  });

  it('says "finite number" for a number JSON cannot hold', () => {
    const text = JSON.stringify(log({ events: [{ type: 'wheel', x: 1, y: 2, deltaY: 0, t: 0 }] }));
    expect(logError(text.replace('"deltaY":0', '"deltaY":1e309'))).toBe(
      'session log is malformed: events[0].deltaY: expected a finite number, got Infinity',
    );
  });

  it('caps quoted text from the file and keeps its control characters escaped', () => {
    const raw = JSON.parse(saveProject(project()));
    raw.surface.kind = `\u001b[31m${'x'.repeat(100_000)}\n`;
    const msg = error(JSON.stringify(raw));
    expect(msg.length).toBeLessThan(300);
    expect(msg).toMatch(/\.\.\. \(100014 characters\)/);
    expect([...msg].every((c) => c.charCodeAt(0) >= 0x20)).toBe(true);
  });
});

describe('the strand budget', () => {
  // 977 two-point clusters at density 1 = 500,224 strands; 245 of 64 points = 8,028,160 strand points.
  const manyStrands = Array.from({ length: 977 }, (_, i) => cluster(i + 1, 2, 1));
  const manyPoints = Array.from({ length: 245 }, (_, i) => cluster(i + 1, 64, 1));

  it('is checked when a project loads, with a message; one cluster less loads', () => {
    expect(error(saveProject(project(manyStrands)))).toBe(
      `clusters: the hairstyle has 500224 strands; the limit is ${HAIR_BUDGET.maxStrands} (lower some densities)`,
    );
    expect(error(saveProject(project(manyPoints)))).toBe(
      `clusters: the hairstyle has 8028160 strand points; the limit is ${HAIR_BUDGET.maxStrandPoints} (lower some densities or cut some hair)`,
    );
    expect(loadProject(saveProject(project(manyStrands.slice(0, -1)))).ok).toBe(true);
    expect(loadProject(saveProject(project(manyPoints.slice(0, -1)))).ok).toBe(true);
  });

  it('is checked for a session log and an autosaved history, with the same message', () => {
    const style = { surface: { kind: 'default-head' as const }, clusters: manyStrands, nextId: manyStrands.length + 1 };
    expect(logError(JSON.stringify(log({ style })))).toBe(
      `session log is malformed: style.clusters: the hairstyle has 500224 strands; the limit is ${HAIR_BUDGET.maxStrands} (lower some densities)`,
    );
    const h = decodeHistory(encodeHistory({ past: [], present: style, future: [] }), style.surface);
    expect(h.ok ? 'accepted' : h.error).toMatch(/history step 0: clusters: the hairstyle has 500224 strands/);
  });
});
