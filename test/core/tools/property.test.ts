// Long random sessions through the engine on the default head: strokes of every kind (synthesized
// as people draw them), at every level, from random views, with undo and redo mixed in. After each
// stroke the hairstyle must be valid; undoing everything must give back the starting hairstyle.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { writeFileSync } from 'node:fs';
import { Engine } from '../../../src/core/engine.ts';
import type { PointerInput } from '../../../src/core/io/session.ts';
import { defaultSurface } from '../../../src/core/surface/default.ts';
import { defaultCamera, project, type Camera } from '../../../src/core/view/camera.ts';
import { synthStroke } from '../../support/synth.ts';
import type { Gesture } from '../../../src/core/sketch/gestures/recognize.ts';
import type { Stroke } from '../../../src/core/sketch/sample.ts';
import { createRandom, type Random } from '../../../src/core/math/random.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { strandCount } from '../../../src/core/hair/cluster.ts';
import { MAX_CONTROL_POINTS, MAX_STRANDS, SEGMENT_CM } from '../../../src/core/hair/constants.ts';
import { distance } from '../../../src/core/math/vec3.ts';

const { surface, field, mesh } = defaultSurface();
const W = 800,
  H = 600;

/** Tolerances of the checks (cm): the distance field is trilinear on a grid, relaxation is iterative. */
const INSIDE_TOL_CM = 0.05;
const SEGMENT_TOL_CM = 0.1;
const ROOT_TOL_CM = 1e-3;

/** The largest difference from 2 cm of any inner segment seen (printed at the end). */
let worstSegment = 0;

/** Every way a hairstyle can be wrong, as messages (empty: valid). */
function problems(style: Hairstyle): string[] {
  const out: string[] = [];
  const ids = new Set<number>();
  for (const c of style.clusters) {
    const tag = `cluster ${c.id}`;
    if (ids.has(c.id)) out.push(`${tag}: duplicate id`);
    ids.add(c.id);
    const n = c.points.length;
    if (n < 2 || n > MAX_CONTROL_POINTS) out.push(`${tag}: ${n} control points`);
    if (!c.points.every((p) => p.every(Number.isFinite))) {
      out.push(`${tag}: non-finite point`);
      continue;
    }
    if (c.twist.length !== n || !c.twist.every(Number.isFinite) || c.twist[0] !== 0) out.push(`${tag}: bad twist`);
    for (const [k, v] of [
      ['density', c.density],
      ['frizz', c.frizz],
      ...c.colour.map((x, i) => [`colour${i}`, x] as const),
    ] as const) {
      if (!(v >= 0 && v <= 1)) out.push(`${tag}: ${k} ${v}`);
    }
    if (!(c.radius > 0 && Number.isFinite(c.radius))) out.push(`${tag}: radius ${c.radius}`);
    if (!c.pins.every((p, i) => Number.isInteger(p) && p > 0 && p < n && (i === 0 || p > c.pins[i - 1]!)))
      out.push(`${tag}: pins ${c.pins}`);
    if (strandCount(c.density) > MAX_STRANDS) out.push(`${tag}: too many strands`);
    const root = surface.closestPoint(c.points[0]!);
    if (root.distance > ROOT_TOL_CM) out.push(`${tag}: root ${root.distance} cm off the surface`);
    for (let i = 1; i < n; i++) {
      const p = c.points[i]!;
      const d = field.distance(p[0], p[1], p[2]);
      if (d < -INSIDE_TOL_CM) out.push(`${tag}: point ${i} is ${(-d).toFixed(3)} cm inside the head`);
      const l = distance(p, c.points[i - 1]!);
      // Every segment of every cluster is 2 cm within SEGMENT_TOL_CM (implanted, lengthened and
      // styled alike); the last may be shorter (a cut ends where the stroke crossed).
      if (i < n - 1) worstSegment = Math.max(worstSegment, Math.abs(l - SEGMENT_CM));
      const ok = i === n - 1 ? l > 0 && l <= SEGMENT_CM + SEGMENT_TOL_CM : Math.abs(l - SEGMENT_CM) <= SEGMENT_TOL_CM;
      if (!ok) out.push(`${tag}: segment ${i} is ${l.toFixed(4)} cm`);
    }
  }
  return out;
}

// ---- driving the engine --------------------------------------------------------------------

let clock = 0;
function feed(e: Engine, s: Stroke): void {
  const dt = clock + 400 - (s.samples[0]?.t ?? 0);
  s.samples.forEach((p, i) => {
    const phase: PointerInput['phase'] = i === 0 ? 'down' : i === s.samples.length - 1 ? 'up' : 'move';
    e.handle({
      type: 'pointer',
      phase,
      x: p.x,
      y: p.y,
      pressure: p.pressure,
      pointerType: 'pen',
      eraser: s.eraser,
      barrel: false,
      buttons: phase === 'up' ? 0 : s.eraser ? 32 : 1,
      t: p.t + dt,
    });
  });
  clock = (s.samples[s.samples.length - 1]?.t ?? 0) + dt;
}

function dragCamera(e: Engine, dx: number, dy: number): void {
  const x = W / 2,
    y = H / 2;
  const ev = (phase: PointerInput['phase'], px: number, py: number): PointerInput => ({
    type: 'pointer',
    phase,
    x: px,
    y: py,
    pressure: 0,
    pointerType: 'pen',
    eraser: false,
    barrel: true,
    buttons: phase === 'up' ? 0 : 2,
    t: (clock += 16),
  });
  e.handle(ev('down', x, y));
  for (let k = 1; k <= 4; k++) e.handle(ev('move', x + (dx * k) / 4, y + (dy * k) / 4));
  e.handle(ev('up', x + dx, y + dy));
}

/** A stroke of `kind` moved so that its first sample (or its middle, for a cut) lands on (x, y). */
function placed(
  kind: Gesture,
  r: Random,
  x: number,
  y: number,
  opts: { level: 1 | 2 | 3; eraser: boolean; size: number },
): Stroke {
  const s = synthStroke(kind, r, { ...opts, origin: [0, 0] });
  const anchor = kind === 'straight' || kind === 'circle' ? s.samples[s.samples.length >> 1]! : s.samples[0]!;
  const dx = x - anchor.x,
    dy = y - anchor.y;
  return { ...s, samples: s.samples.map((p) => ({ ...p, x: p.x + dx, y: p.y + dy })) };
}

const scalpVertices: number[] = [];
for (let i = 0; i < mesh.positions.length / 3; i++) if ((mesh.scalp?.[i] ?? 1) > 0.6) scalpVertices.push(i);

/** A pixel on a visible scalp point, or null. */
function scalpPixel(cam: Camera, r: Random): [number, number] | null {
  for (let k = 0; k < 20; k++) {
    const v = scalpVertices[Math.floor(r.next() * scalpVertices.length)]!;
    const p: [number, number, number] = [
      mesh.positions[v * 3]!,
      mesh.positions[v * 3 + 1]!,
      mesh.positions[v * 3 + 2]!,
    ];
    const q = project(cam, p);
    if (q.depth <= cam.near || q.x < 0 || q.y < 0 || q.x > W || q.y > H) continue;
    const hit = surface.raycast(cam.eye, [p[0] - cam.eye[0], p[1] - cam.eye[1], p[2] - cam.eye[2]]);
    if (hit && distance(hit.point, p) < 0.3) return [q.x, q.y];
  }
  return null;
}

/** A pixel on a random cluster's control point (not the root), or on the scalp. */
function hairPixel(e: Engine, r: Random): [number, number] | null {
  const cs = e.style.clusters;
  if (cs.length === 0 || r.next() < 0.1) return scalpPixel(e.camera, r);
  const c = cs[Math.floor(r.next() * cs.length)]!;
  const p = c.points[1 + Math.floor(r.next() * (c.points.length - 1))]!;
  const q = project(e.camera, p);
  return q.depth > e.camera.near ? [q.x + (r.next() - 0.5) * 10, q.y + (r.next() - 0.5) * 10] : null;
}

type Step =
  | 'cut'
  | 'density'
  | 'twist'
  | 'frizz'
  | 'comb'
  | 'implant'
  | 'lengthen'
  | 'pin'
  | 'colour'
  | 'view'
  | 'undo'
  | 'redo';
const STEPS: readonly Step[] = [
  'cut',
  'density',
  'twist',
  'frizz',
  'comb',
  'implant',
  'lengthen',
  'pin',
  'colour',
  'view',
  'undo',
  'redo',
];

/** One step of a session; returns how many strokes it drew. */
function step(e: Engine, kind: Step, level: 1 | 2 | 3, r: Random): number {
  const size = (a: number, b: number) => a + (b - a) * r.next();
  switch (kind) {
    case 'view':
      if (r.next() < 0.7) dragCamera(e, size(-150, 150), size(-100, 100));
      else e.handle({ type: 'wheel', x: W / 2, y: H / 2, deltaY: size(-150, 150), t: (clock += 16) });
      return 0;
    case 'undo':
    case 'redo':
      e.handle({ type: 'command', name: kind, t: (clock += 16) });
      return 0;
    case 'colour':
      feed(e, placed('smooth', r, size(5, 40), size(5, 40), { level, eraser: false, size: size(10, 70) }));
      return 1;
    case 'implant': {
      const at = scalpPixel(e.camera, r);
      if (!at) return 0;
      feed(e, placed('smooth', r, at[0], at[1], { level: 3, eraser: false, size: size(60, 260) }));
      return 1;
    }
    case 'lengthen': {
      const cs = e.style.clusters;
      if (cs.length === 0) return 0;
      const c = cs[Math.floor(r.next() * cs.length)]!;
      const q = project(e.camera, c.points[c.points.length - 1]!);
      feed(e, placed('smooth', r, q.x, q.y, { level: 1, eraser: false, size: size(40, 160) }));
      return 1;
    }
    case 'pin': {
      const at = hairPixel(e, r);
      if (!at) return 0;
      feed(e, placed('tap', r, at[0], at[1], { level, eraser: false, size: 4 }));
      clock -= 250; // the second tap follows closely
      feed(e, placed('tap', r, at[0], at[1], { level, eraser: false, size: 4 }));
      return 2;
    }
    default: {
      const at = hairPixel(e, r);
      if (!at) return 0;
      const shape: Gesture = { cut: 'straight', density: 'circle', twist: 'twirl', frizz: 'scribble', comb: 'smooth' }[
        kind
      ] as Gesture;
      const eraser = kind === 'cut' || kind === 'density';
      const sz = { cut: [60, 220], density: [30, 90], twist: [15, 40], frizz: [15, 80], comb: [60, 300] }[kind]!;
      feed(e, placed(shape, r, at[0], at[1], { level, eraser, size: size(sz[0]!, sz[1]!) }));
      return 1;
    }
  }
}

/** A starting hairstyle: clusters implanted from a few views. */
function startingStyle(seed: number): Hairstyle {
  const e = new Engine({ surface, field, camera: defaultCamera(W, H), level: 3 });
  const r = createRandom(seed);
  for (let k = 0; k < 14; k++) {
    if (k % 4 === 3) dragCamera(e, (r.next() - 0.5) * 300, (r.next() - 0.5) * 100);
    step(e, 'implant', 3, r);
  }
  return e.committed;
}

describe('styling tools: long random sessions through the engine', () => {
  it('keep every hairstyle valid, and undo back to the start exactly', () => {
    let strokes = 0;
    const stats = new Map<string, number>();
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 2 ** 31 - 1 }),
        fc.array(
          fc.record({ kind: fc.constantFrom(...STEPS), level: fc.constantFrom(1, 2, 3) as fc.Arbitrary<1 | 2 | 3> }),
          { minLength: 180, maxLength: 260 },
        ),
        (seed, plan) => {
          const start = startingStyle(seed);
          expect(problems(start)).toEqual([]);
          const e = new Engine({ surface, field, camera: defaultCamera(W, H), style: start, level: 1 });
          const r = createRandom(seed ^ 0x5bd1e995);
          let lastSeen = e.lastStroke;
          for (const s of plan) {
            const before = e.committed,
              nEvents = e.events.length,
              cam = e.camera;
            strokes += step(e, s.kind, s.level, r);
            const last = e.lastStroke;
            if (last && last !== lastSeen) {
              const k = `${last.tool ?? 'none'}${last.changed ? '' : ' (no change)'}`;
              stats.set(k, (stats.get(k) ?? 0) + 1);
              lastSeen = last;
            }
            const bad = problems(e.committed);
            if (bad.length && process.env.TOOLS_DUMP)
              writeFileSync(
                process.env.TOOLS_DUMP,
                JSON.stringify({ before, after: e.committed, cam, events: e.events.slice(nEvents) }),
              );
            if (bad.length)
              throw new Error(
                `after ${s.kind} at level ${s.level} (${JSON.stringify(last)}): ${bad.slice(0, 4).join('; ')}`,
              );
          }
          while (e.history.canUndo) e.handle({ type: 'command', name: 'undo', t: (clock += 16) });
          expect(e.committed).toBe(start);
          expect(e.committed).toEqual(startingStyle(seed));
        },
      ),
      { numRuns: 12, seed: 20261214, endOnFailure: true },
    );
    console.log(
      `strokes: ${strokes}; outcomes: ${JSON.stringify(Object.fromEntries([...stats].sort()))}; worst inner segment off 2 cm by ${worstSegment.toFixed(4)} cm`,
    );
    expect(strokes).toBeGreaterThan(2000);
  });
});
