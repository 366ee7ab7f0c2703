// Random sessions through the engine on the default head: strokes of every tool's trigger
// (synthesized as people draw them, started where the trigger says), camera moves, undo and
// redo, and the checks every hairstyle must pass. The steps come from the tool list, so a newly
// registered tool joins the property test without editing it.
import { expect } from 'vitest';
import fc from 'fast-check';
import type { Engine } from '../../src/core/engine/engine.ts';
import type { PointerInput } from '../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../src/core/surface/default-heads.ts';
import { defaultCamera, project, type Camera } from '../../src/core/view/camera.ts';
import { synthStroke } from './synth.ts';
import type { Gesture } from '../../src/core/sketch/gestures/recognize.ts';
import type { Stroke } from '../../src/core/sketch/sample.ts';
import { createRandom, type Random } from '../../src/core/math/random.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { strandCount } from '../../src/core/hair/cluster.ts';
import { MAX_CONTROL_POINTS, MAX_STRANDS, SEGMENT_CM } from '../../src/core/hair/constants.ts';
import { distance } from '../../src/core/math/vec3.ts';
import type { Tool } from '../../src/core/tools/tool.ts';
import type { Level } from '../../src/core/sketch/pressure.ts';
import { COMB_FALLOFFS } from '../../src/core/engine/commands.ts';
import { type TestEngineOptions, testEngine } from './engine.ts';

export const scene = defaultSurface('first');
const { surface, field, mesh } = scene;
export const W = 800,
  H = 600;

/** Tolerances of the checks (cm): the distance field is trilinear on a grid, relaxation is iterative. */
const INSIDE_TOL_CM = 0.05;
const SEGMENT_TOL_CM = 0.1;
const ROOT_TOL_CM = 1e-3;

/** The largest difference from 2 cm of any inner segment seen. */
export const worst = { segment: 0 };

/** Every way a hairstyle can be wrong, as messages (empty: valid). */
export function problems(style: Hairstyle): string[] {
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
      ['clump', c.clump ?? 0],
      ...(c.strandLengths ?? []).map((f, i) => [`strand length ${i}`, f] as const),
      ...c.colour.map((x, i) => [`colour${i}`, x] as const),
    ] as const) {
      if (!(v >= 0 && v <= 1)) out.push(`${tag}: ${k} ${v}`);
    }
    if (!(c.radius > 0 && Number.isFinite(c.radius))) out.push(`${tag}: radius ${c.radius}`);
    if (!c.pins.every((p, i) => Number.isInteger(p) && p > 0 && p < n && (i === 0 || p > c.pins[i - 1]!)))
      out.push(`${tag}: pins ${c.pins}`);
    if (strandCount(c.density) > MAX_STRANDS) out.push(`${tag}: too many strands`);
    if (c.strandLengths && (c.strandLengths.length > MAX_STRANDS || !c.strandLengths.some((f) => f < 1)))
      out.push(`${tag}: strand lengths ${c.strandLengths.length} long, none cut`);
    const root = surface.closestPoint(c.points[0]!);
    if (root.distance > ROOT_TOL_CM) out.push(`${tag}: root ${root.distance} cm off the surface`);
    for (let i = 1; i < n; i++) {
      const p = c.points[i]!;
      const d = field.distance(p[0], p[1], p[2]);
      if (d < -INSIDE_TOL_CM) out.push(`${tag}: point ${i} is ${(-d).toFixed(3)} cm inside the head`);
      const l = distance(p, c.points[i - 1]!);
      // Every segment of every cluster is 2 cm within SEGMENT_TOL_CM (implanted, lengthened and
      // styled alike); the last may be shorter (a cut ends where the stroke crossed).
      if (i < n - 1) worst.segment = Math.max(worst.segment, Math.abs(l - SEGMENT_CM));
      const ok = i === n - 1 ? l > 0 && l <= SEGMENT_CM + SEGMENT_TOL_CM : Math.abs(l - SEGMENT_CM) <= SEGMENT_TOL_CM;
      if (!ok) out.push(`${tag}: segment ${i} is ${l.toFixed(4)} cm`);
    }
  }
  return out;
}

// ---- driving the engine --------------------------------------------------------------------

let clock = 0;
export const tick = (dt = 16): number => (clock += dt);

export function feed(e: Engine, s: Stroke): void {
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

export function dragCamera(e: Engine, dx: number, dy: number): void {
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

/** A stroke of `kind` moved so that its first sample (or its middle, for a cut or a circle) lands on (x, y). */
function placed(
  kind: Gesture,
  r: Random,
  x: number,
  y: number,
  opts: { level: Level; eraser: boolean; size: number },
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

/** A pixel at a random cluster's projected end. */
function endPixel(e: Engine, r: Random): [number, number] | null {
  const cs = e.style.clusters;
  if (cs.length === 0) return null;
  const c = cs[Math.floor(r.next() * cs.length)]!;
  const q = project(e.camera, c.points[c.points.length - 1]!);
  return [q.x, q.y];
}

/** Stroke sizes (px) by gesture, and by where a smooth stroke starts. */
const SIZES: Record<string, [number, number]> = {
  straight: [60, 220],
  circle: [30, 90],
  twirl: [15, 40],
  scribble: [15, 80],
  smooth: [60, 300],
  'smooth@scalp': [60, 260],
  'smooth@cluster-end': [40, 160],
  'smooth@empty': [10, 70],
};

/** A step of a session: one tool's first trigger, or a camera move, undo or redo. */
export type Step = string;
export const stepsFor = (tools: readonly Tool[]): Step[] => [...tools.map((t) => t.name), 'view', 'undo', 'redo'];

/** One step of a session; returns how many strokes it drew. */
export function step(e: Engine, kind: Step, level: Level, r: Random): number {
  const size = (a: number, b: number) => a + (b - a) * r.next();
  if (kind === 'view') {
    if (r.next() < 0.7) dragCamera(e, size(-150, 150), size(-100, 100));
    else e.handle({ type: 'wheel', x: W / 2, y: H / 2, deltaY: size(-150, 150), t: (clock += 16) });
    return 0;
  }
  if (kind === 'undo' || kind === 'redo') {
    e.handle({ type: 'command', name: kind, t: (clock += 16) });
    return 0;
  }
  const tool = e.tools.find((t) => t.name === kind);
  const trigger = tool?.when[0];
  if (!trigger) throw new Error(`no tool ${kind}`);
  const gesture: Gesture = trigger.gestures === 'any' ? 'smooth' : trigger.gestures[0]!;
  const eraser = trigger.end === 'eraser';
  const lv = trigger.levels.length === 1 ? trigger.levels[0]! : level;
  if (trigger.startsOn === 'empty') {
    const [a, b] = SIZES['smooth@empty']!;
    feed(e, placed(gesture, r, size(5, 40), size(5, 40), { level: lv, eraser, size: size(a, b) }));
    return 1;
  }
  const at =
    trigger.startsOn === 'scalp'
      ? scalpPixel(e.camera, r)
      : trigger.startsOn === 'cluster-end'
        ? endPixel(e, r)
        : hairPixel(e, r);
  if (!at) return 0;
  if (gesture === 'tap') {
    feed(e, placed('tap', r, at[0], at[1], { level: lv, eraser, size: 4 }));
    if (trigger.after !== 'tap') return 1;
    clock -= 250; // the second tap follows closely
    feed(e, placed('tap', r, at[0], at[1], { level: lv, eraser, size: 4 }));
    return 2;
  }
  const [a, b] = SIZES[`${gesture}@${trigger.startsOn}`] ?? SIZES[gesture] ?? [30, 150];
  if (trigger.after === 'tap') {
    // a tap, then the drag begins there at once
    feed(e, placed('tap', r, at[0], at[1], { level: lv, eraser, size: 4 }));
    clock -= 250;
  }
  feed(e, placed(gesture, r, at[0], at[1], { level: lv, eraser, size: size(a, b) }));
  return trigger.after === 'tap' ? 2 : 1;
}

// ---- whole sessions --------------------------------------------------------------------

/** A starting hairstyle: clusters implanted from a few views. */
function startingStyle(seed: number, tools: readonly Tool[], settings: SessionSettings = {}): Hairstyle {
  const e = testEngine({ ...scene, camera: defaultCamera(W, H), level: 3, tools, ...settings });
  const r = createRandom(seed);
  for (let k = 0; k < 14; k++) {
    if (k % 4 === 3) dragCamera(e, (r.next() - 0.5) * 300, (r.next() - 0.5) * 100);
    step(e, 'implant', 3, r);
  }
  return e.committed;
}

export interface SessionStats {
  strokes: number;
  /** Per tool: strokes it was chosen for, and strokes in which it changed the hairstyle or the colour. */
  byTool: Map<string, { chosen: number; acted: number }>;
}

/** Random sessions with these tools; throws on the first invalid hairstyle or inexact undo. */
/** Engine settings a session runs with (the new work's, or none: a log from before them). */
export type SessionSettings = Pick<TestEngineOptions, 'followHead' | 'comb' | 'strandCuts'>;

export function randomSessions(
  tools: readonly Tool[],
  numRuns: number,
  planLength: [number, number],
  settings: SessionSettings = {},
): SessionStats {
  const stats: SessionStats = { strokes: 0, byTool: new Map() };
  const steps = stepsFor(tools);
  fc.assert(
    fc.property(
      fc.integer({ min: 1, max: 2 ** 31 - 1 }),
      fc.array(fc.record({ kind: fc.constantFrom(...steps), level: fc.constantFrom(1, 2, 3) as fc.Arbitrary<Level> }), {
        minLength: planLength[0],
        maxLength: planLength[1],
      }),
      (seed, plan) => {
        const start = startingStyle(seed, tools, settings);
        expect(problems(start)).toEqual([]);
        const e = testEngine({ ...scene, camera: defaultCamera(W, H), style: start, level: 1, tools, ...settings });
        const r = createRandom(seed ^ 0x5bd1e995);
        let lastSeen = e.lastStroke;
        for (const s of plan) {
          // with the 3D comb, the person now and then picks another falloff (key C in the page)
          if (settings.comb && r.next() < 0.05) {
            const pick = COMB_FALLOFFS[Math.floor(r.next() * COMB_FALLOFFS.length)]!.falloff;
            e.handle({ type: 'command', name: 'comb', falloff: pick, t: tick() });
          }
          const colour = e.activeColour;
          stats.strokes += step(e, s.kind, s.level, r);
          const last = e.lastStroke;
          if (last && last !== lastSeen && last.tool) {
            const t = stats.byTool.get(last.tool) ?? { chosen: 0, acted: 0 };
            t.chosen++;
            if (last.changed || e.activeColour !== colour) t.acted++;
            stats.byTool.set(last.tool, t);
          }
          lastSeen = last;
          const bad = problems(e.committed);
          if (bad.length)
            throw new Error(
              `after ${s.kind} at level ${s.level} (${JSON.stringify(last)}): ${bad.slice(0, 4).join('; ')}`,
            );
        }
        while (e.state.history.canUndo) e.handle({ type: 'command', name: 'undo', t: tick() });
        expect(e.committed).toBe(start);
        expect(e.committed).toEqual(startingStyle(seed, tools, settings));
      },
    ),
    { numRuns, endOnFailure: true },
  );
  return stats;
}

/** Each tool was chosen and acted in at least `share` of the strokes it was chosen for. */
export function fairShares(stats: SessionStats, tools: readonly Tool[], share: number): string[] {
  const out: string[] = [];
  for (const t of tools) {
    const s = stats.byTool.get(t.name);
    if (!s || s.chosen < 5) out.push(`${t.name}: chosen for ${s?.chosen ?? 0} strokes`);
    else if (s.acted < share * s.chosen) out.push(`${t.name}: acted in ${s.acted} of ${s.chosen} strokes`);
  }
  return out;
}
