// Records test/fixtures/logs/: one seeded random session per profile a session log can name (each
// version of the recognizer, picking, view turns, mirroring and mesh maths, the new-work
// features), and pins what each replays to (test/fixtures/logs/digests.json). The logs stand for
// work made by earlier releases: `test/core/profile-logs.test.ts` replays every one under its own
// profile and compares the bytes. Run it again only to add a profile (npx tsx
// scripts/record-profile-logs.ts --write); rewriting the digests of an existing log defeats them.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Engine } from '../src/core/engine/engine.ts';
import { stringifySessionLog, type SessionLog } from '../src/core/formats/session-log.ts';
import { DEFAULT_FILL, emptyHairstyle, NEW_HEAD } from '../src/core/hair/hairstyle.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { createDefaultHead } from '../src/core/surface/first-head.ts';
import { defaultCamera } from '../src/core/view/camera.ts';
import { createRandom } from '../src/core/math/random.ts';
import { buildSurface } from '../src/core/surface/built-surface.ts';
import { TOOLS } from '../src/core/tools/index.ts';
import { dragCamera, feed, H, step, stepsFor, tick, W } from '../test/support/sessions.ts';
import { synthStroke } from '../test/support/synth.ts';
import { project } from '../src/core/view/camera.ts';
import type { Random } from '../src/core/math/random.ts';
import { logDigests } from '../test/support/log-digests.ts';
import type { Level } from '../src/core/sketch/pressure.ts';
import type { Stroke } from '../src/core/sketch/sample.ts';
import { recognize } from '../src/core/sketch/gestures/recognize.ts';
import { saveProject } from '../src/core/formats/project.ts';
import { engineProject, replaySession } from '../src/core/open/replay.ts';
import { type TestEngineOptions, testEngine } from '../test/support/engine.ts';

const DIR = resolve(import.meta.dirname, '..', 'test', 'fixtures', 'logs');

interface Profile {
  readonly name: string;
  /** Engine settings the session ran with. */
  readonly opts: Partial<TestEngineOptions>;
  /** Settings the log leaves out (as logs made before them do). */
  readonly drop: readonly string[];
  readonly seed: number;
  /** Open a mesh first (a coarse sphere-like head), recorded as a surface event. */
  readonly mesh?: boolean;
  readonly mirror?: boolean;
  /**
   * The behaviour this profile is for, and the version it differs from: after the random part,
   * strokes that exercise it are added until the log replays differently under the other
   * version, so the pinned bytes can only be met with this profile's behaviour.
   */
  readonly differsFrom?: { readonly key: 'recognizer' | 'picking' | 'mirroring'; readonly to: number };
}

const PROFILES: readonly Profile[] = [
  {
    name: 'first',
    opts: { recognizer: 1, picking: 1, trackball: 1, mirroring: 1, meshMath: 1 },
    drop: ['recognizer', 'picking'],
    seed: 11,
    differsFrom: { key: 'recognizer', to: 2 },
  },
  {
    name: 'recognizer-2',
    opts: { recognizer: 2, picking: 1, trackball: 1, mirroring: 1, meshMath: 1 },
    drop: ['picking'],
    seed: 12,
    differsFrom: { key: 'recognizer', to: 1 },
  },
  {
    name: 'picking-2',
    opts: { recognizer: 2, picking: 2, trackball: 1, mirroring: 1, meshMath: 1 },
    drop: [],
    seed: 13,
    differsFrom: { key: 'picking', to: 1 },
  },
  {
    name: 'picking-3-fill',
    opts: { recognizer: 2, picking: 3, trackball: 1, mirroring: 1, meshMath: 1, fill: true, followHead: true },
    drop: [],
    seed: 14,
    differsFrom: { key: 'picking', to: 2 },
  },
  {
    name: 'trackball-2',
    opts: { recognizer: 2, picking: 3, trackball: 2, mirroring: 1, meshMath: 1 },
    drop: [],
    seed: 15,
  },
  {
    name: 'trackball-3',
    opts: { recognizer: 2, picking: 3, trackball: 3, mirroring: 1, meshMath: 1, followHead: true },
    drop: [],
    seed: 16,
  },
  {
    name: 'mirroring-1',
    opts: {
      recognizer: 2,
      picking: 3,
      trackball: 3,
      mirroring: 1,
      meshMath: 1,
      followHead: true,
      comb: { falloff: 0.5 },
      strandCuts: true,
    },
    drop: [],
    seed: 17,
    mirror: true,
    differsFrom: { key: 'mirroring', to: 2 },
  },
  {
    name: 'mirroring-2',
    opts: {
      recognizer: 2,
      picking: 3,
      trackball: 3,
      mirroring: 2,
      meshMath: 1,
      followHead: true,
      comb: { falloff: 0.5 },
      strandCuts: true,
    },
    drop: [],
    seed: 18,
    mirror: true,
    differsFrom: { key: 'mirroring', to: 1 },
  },
  {
    name: 'mesh-math-1',
    opts: { recognizer: 2, picking: 3, trackball: 3, mirroring: 2, meshMath: 1, followHead: true },
    drop: [],
    seed: 19,
    mesh: true,
  },
  {
    name: 'mesh-math-2',
    opts: { recognizer: 2, picking: 3, trackball: 3, mirroring: 2, meshMath: 2, followHead: true, fill: true },
    drop: [],
    seed: 20,
    mesh: true,
  },
  {
    name: 'new-work',
    opts: {
      recognizer: 2,
      picking: 3,
      trackball: 3,
      mirroring: 2,
      meshMath: 2,
      followHead: true,
      fill: true,
      comb: { falloff: 0.5 },
      strandCuts: true,
      style: { ...emptyHairstyle(NEW_HEAD), fill: { ...DEFAULT_FILL, density: 0.1 } },
    },
    drop: [],
    seed: 21,
    mirror: true,
  },
];

/** A small closed head-like mesh (the first head's generator, coarse), for the mesh profiles. */
const smallHead = () => createDefaultHead({ cell: 1.2 });

/** A firm (level 3) pen stroke from a visible scalp point of the engine's surface, falling away from the crown. */
function implant(e: Engine, r: Random): void {
  const m = e.surface.mesh;
  const n = m.positions.length / 3;
  for (let k = 0; k < 40; k++) {
    const v = Math.floor(r.next() * n);
    if ((m.scalp?.[v] ?? 1) < 0.6) continue;
    const p: [number, number, number] = [m.positions[3 * v]!, m.positions[3 * v + 1]!, m.positions[3 * v + 2]!];
    const cam = e.camera;
    const q = project(cam, p);
    if (q.depth <= cam.near || q.x < 20 || q.y < 20 || q.x > W - 20 || q.y > H - 20) continue;
    const hit = e.surface.raycast(cam.eye, [p[0] - cam.eye[0], p[1] - cam.eye[1], p[2] - cam.eye[2]]);
    if (!hit || Math.hypot(hit.point[0] - p[0], hit.point[1] - p[1], hit.point[2] - p[2]) > 0.3) continue;
    const s = synthStroke('smooth', r, { level: 3, eraser: false, size: 120 + 160 * r.next(), origin: [0, 0] });
    const a = s.samples[0]!;
    // strokes fall downwards on screen (hair hangs), whatever way the generator drew them
    const down = s.samples[s.samples.length - 1]!.y - a.y < 0 ? -1 : 1;
    feed(e, {
      ...s,
      samples: s.samples.map((c) => ({ ...c, x: q.x + (c.x - a.x), y: q.y + down * (c.y - a.y), pressure: 0.9 })),
    });
    return;
  }
}

function record(p: Profile): SessionLog {
  const style = p.opts.style;
  const scene =
    style?.surface.kind === 'default-head' && style.surface.version === 2
      ? defaultSurface('mannequin')
      : defaultSurface('first');
  const e = testEngine({ ...scene, camera: defaultCamera(W, H), level: 3, ...p.opts });
  if (p.mesh) {
    const mesh = smallHead();
    const built = buildSurface(mesh, p.opts.meshMath === 2);
    e.loadMesh({ mesh, name: 'small-head.obj', sourceUnits: 'cm', sourceUpAxis: '+Y' }, built, tick());
  }
  if (p.mirror) e.handle({ type: 'key', key: 'm', ctrl: false, shift: false, alt: false, t: tick() });
  const r = createRandom(p.seed);
  // a few locks from several views, then every tool, view moves, undo and redo
  for (let k = 0; k < 12; k++) {
    if (k % 3 === 2) dragCamera(e, (r.next() - 0.5) * 300, (r.next() - 0.5) * 100);
    implant(e, r);
  }
  // every tool and view move once in a while, undo and redo now and then
  const steps = [...stepsFor(TOOLS).filter((s) => s !== 'undo' && s !== 'redo' && s !== 'implant'), 'implant'];
  for (let k = 0; k < 30; k++) {
    const kind = r.next() < 0.06 ? (r.next() < 0.6 ? 'undo' : 'redo') : steps[Math.floor(r.next() * steps.length)]!;
    const level = (1 + Math.floor(r.next() * 3)) as Level;
    if (kind === 'implant') implant(e, r);
    else step(e, kind, level, r);
    if (p.opts.comb && r.next() < 0.08)
      e.handle({ type: 'command', name: 'comb', falloff: r.next() < 0.5 ? 0 : 1, t: tick() });
  }
  const logOf = (): SessionLog => {
    const log = e.sessionLog();
    const settings: Record<string, unknown> = { ...log.settings };
    for (const k of p.drop) delete settings[k];
    return { ...log, settings: settings as SessionLog['settings'] };
  };
  const d = p.differsFrom;
  if (d) {
    const projectOf = (log: SessionLog) => saveProject(engineProject(replaySession(log)));
    for (let tries = 0; ; tries++) {
      if (tries === 40) throw new Error(`${p.name}: no stroke told ${d.key} ${d.to} apart`);
      const log = logOf();
      if (projectOf(log) !== projectOf({ ...log, settings: { ...log.settings, [d.key]: d.to } })) break;
      probe(e, d.key, r);
    }
  }
  console.log(`${p.name}: ${e.committed.clusters.length} clusters, ${e.sessionLog().events.length} events`);
  return logOf();
}

/** A stroke of this gesture begun on a random cluster's second control point, at one pressure. */
function onCluster(e: Engine, r: Random, make: (x: number, y: number) => Stroke | null, pressure: number): void {
  const cs = e.committed.clusters;
  if (cs.length === 0) {
    implant(e, r);
    return;
  }
  const c = cs[Math.floor(r.next() * cs.length)]!;
  const q = project(e.camera, c.points[Math.min(1, c.points.length - 1)]!);
  const s = make(q.x, q.y);
  if (!s) return;
  const a = s.samples[0]!;
  feed(e, { ...s, samples: s.samples.map((p) => ({ ...p, x: p.x - a.x + q.x, y: p.y - a.y + q.y, pressure })) });
}

/** A stroke that the behaviour `key` reads one way or the other. */
function probe(e: Engine, key: 'recognizer' | 'picking' | 'mirroring', r: Random): void {
  if (key === 'mirroring') {
    // an eraser scribble on a lock: clump, which only the second mirroring carries across
    onCluster(e, r, () => synthStroke('scribble', r, { level: 1, eraser: true, size: 30, origin: [0, 0] }), 0.2);
    return;
  }
  if (key === 'picking') {
    // a copy (tap then drag), or an eraser stroke begun on hair away from the control curves
    if (r.next() < 0.5) step(e, 'copy', 1, r);
    else step(e, 'cut', 1, r);
    return;
  }
  // a curly brace over a cluster, which the first recognizer read as a scribble
  onCluster(
    e,
    r,
    () => {
      for (let k = 0; k < 200; k++) {
        const s = synthStroke('comb', r, { comb: 'brace', origin: [0, 0], size: 200 });
        if (recognize(s, 'hooks-counted') === 'scribble' && recognize(s, 'hooks-off') === 'smooth') return s;
      }
      return null;
    },
    0.5,
  );
}

const write = process.argv.includes('--write');
mkdirSync(DIR, { recursive: true });
const digestsPath = resolve(DIR, 'digests.json');
const pinned: Record<string, unknown> = existsSync(digestsPath) ? JSON.parse(readFileSync(digestsPath, 'utf8')) : {};
const ROOT = resolve(import.meta.dirname, '..');
for (const p of PROFILES) {
  const key = `test/fixtures/logs/${p.name}.session.json`;
  const file = resolve(ROOT, key);
  if (existsSync(file) && pinned[key]) {
    console.log(`${key}: kept (already pinned)`);
    continue;
  }
  const text = stringifySessionLog(record(p));
  const d = logDigests(text);
  console.log(`${key}: ${(text.length / 1024).toFixed(0)} KB, ${JSON.stringify(d)}`);
  if (write) {
    writeFileSync(file, text);
    pinned[key] = d;
  }
}
// the logs recorded earlier for other tests (the README's picture, the bob and the ponytail)
for (const key of [
  'docs/picture/session.json',
  'test/fixtures/bob.session.json',
  'test/fixtures/ponytail.session.json',
]) {
  if (pinned[key]) continue;
  const d = logDigests(readFileSync(resolve(ROOT, key), 'utf8'));
  console.log(`${key}: ${JSON.stringify(d)}`);
  if (write) pinned[key] = d;
}
if (write) writeFileSync(digestsPath, `${JSON.stringify(pinned, null, 2)}\n`);
