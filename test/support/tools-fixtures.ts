// Shared scene for the styling-tool tests: a sphere "head" with an exact distance field, the
// default camera, clusters built on it with exact 2 cm segments, and strokes from pixel lists.
import type { Cluster } from '../../src/core/hair/cluster.ts';
import { makeCluster, DEFAULT_COLOUR } from '../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import { addScaled, normalize } from '../../src/core/math/vec3.ts';
import type { TriMesh } from '../../src/core/surface/mesh.ts';
import { Surface } from '../../src/core/surface/surface.ts';
import { sphereField as sketchSphereField, sphereMesh as sketchSphereMesh } from './sketch-fixtures.ts';
import type { DistanceField } from '../../src/core/surface/distance-field.ts';
import type { Stroke, Sample } from '../../src/core/sketch/sample.ts';
import type { Tool, ToolContext, ToolResult } from '../../src/core/tools/tool.ts';
import { NEWEST_PROFILE } from '../../src/core/profile/profile.ts';
import { recognize } from '../../src/core/sketch/gestures/recognize.ts';
import { Targets } from '../../src/core/sketch/targets.ts';
import { pointsOf } from '../../src/core/sketch/gestures/geometry.ts';
import type { Camera } from '../../src/core/view/camera.ts';
import { defaultCamera, project } from '../../src/core/view/camera.ts';

export const CENTRE: Vec3 = [0, 6, 0];
export const RADIUS = 8;

// the same analytic sphere as the sketch tests, centred and sized for these scenes
export const sphereMesh = (c: Vec3 = CENTRE, r = RADIUS, nu = 64, nv = 40): TriMesh => sketchSphereMesh(r, c, nv, nu);
export const sphereField = (c: Vec3 = CENTRE, r = RADIUS): DistanceField => sketchSphereField(r, c);

let cachedSurface: Surface | null = null;
export const sphereSurface = (): Surface => (cachedSurface ??= new Surface(sphereMesh()));

/** What a tool reads, but the gesture: applyTool reads it from the stroke, as the engine does. */
export type TestContext = Omit<ToolContext, 'gesture'> & { readonly gesture?: ToolContext['gesture'] };

export function context(camera: Camera = defaultCamera(1024, 768)): TestContext {
  return { camera, surface: sphereSurface(), field: sphereField(), activeColour: DEFAULT_COLOUR };
}

export const onSphere = (n: Vec3): Vec3 => addScaled(CENTRE, normalize(n), RADIUS);

/** A straight cluster from the sphere point in direction n, growing along dir in 2 cm steps. */
export function straight(id: number, n: Vec3, dir: Vec3, segments = 8, extra: Partial<Cluster> = {}): Cluster {
  const root = onSphere(n);
  const d = normalize(dir);
  const points: Vec3[] = [];
  for (let i = 0; i <= segments; i++) points.push(addScaled(root, d, 2 * i));
  return makeCluster({ id, points, rootNormal: normalize(n), ...extra });
}

/** A cluster rooted at n on the front of the sphere: one 2 cm step out along the normal, then straight down. */
export function hanging(id: number, n: Vec3, segments = 8, extra: Partial<Cluster> = {}): Cluster {
  const root = onSphere(n);
  const nn = normalize(n);
  const points: Vec3[] = [root, addScaled(root, nn, 2)];
  for (let i = 1; i < segments; i++) points.push(addScaled(points[i]!, [0, -1, 0], 2));
  return makeCluster({ id, points, rootNormal: nn, ...extra });
}

export const styleOf = (clusters: Cluster[]): Hairstyle => ({
  surface: { kind: 'default-head' },
  clusters,
  nextId: Math.max(0, ...clusters.map((c) => c.id)) + 1,
});

const LEVEL_PRESSURE = { 1: 0.2, 2: 0.5, 3: 0.85 } as const;

export function stroke(pts: readonly (readonly [number, number])[], level: 1 | 2 | 3 = 1, eraser = false): Stroke {
  const samples: Sample[] = pts.map(([x, y], i) => ({
    x,
    y,
    pressure: LEVEL_PRESSURE[level],
    pointerType: 'pen',
    eraser,
    t: i * 8,
  }));
  return { samples, eraser, level };
}

/** Pixel position of a world point under the context's camera. */
export const px = (ctx: TestContext, p: Vec3): { x: number; y: number; depth: number } => project(ctx.camera, p);

/** Straight pixel line from a to b in n steps (n + 1 samples). */
export function line(a: readonly [number, number], b: readonly [number, number], n = 40): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i <= n; i++) out.push([a[0] + ((b[0] - a[0]) * i) / n, a[1] + ((b[1] - a[1]) * i) / n]);
  return out;
}

/** Circles of radius r about (cx, cy): `turns` full turns, clockwise on screen when dir = 1. */
export function circle(
  cx: number,
  cy: number,
  r: number,
  turns: number,
  dir: 1 | -1 = 1,
  perTurn = 48,
): [number, number][] {
  const out: [number, number][] = [];
  const n = Math.round(turns * perTurn);
  for (let i = 0; i <= n; i++) {
    const a = (2 * Math.PI * i) / perTurn;
    // Screen y points down, so increasing angle with +sin is clockwise as seen.
    out.push([cx + r * Math.cos(a), cy + dir * r * Math.sin(a)]);
  }
  return out;
}

export function allFinite(style: Hairstyle): boolean {
  return style.clusters.every(
    (c) =>
      c.points.every((p) => p.every(Number.isFinite)) &&
      c.twist.every(Number.isFinite) &&
      [c.density, c.frizz, c.radius, ...c.colour].every(Number.isFinite),
  );
}

/** A twirl: loops of radius r drifting down by `drift` px a loop, clockwise when dir = 1. */
export function twirl(cx: number, cy: number, r: number, loops: number, dir: 1 | -1, drift = 10): [number, number][] {
  const out: [number, number][] = [];
  const per = 40;
  for (let i = 0; i <= loops * per; i++) {
    const a = (2 * Math.PI * i) / per;
    out.push([cx + dir * r * Math.sin(a), cy - r * Math.cos(a) + r + (drift * i) / per]);
  }
  return out;
}

/** A zigzag across the travel direction: `legs` strokes of half-amplitude a (peak to peak 2a). */
export function zigzag(cx: number, cy: number, a: number, legs = 8, step = 6): [number, number][] {
  const out: [number, number][] = [[cx, cy]];
  for (let i = 1; i <= legs; i++) {
    const [x0, y0] = out[out.length - 1]!;
    const x1 = cx + (i % 2 ? a : -a),
      y1 = cy + i * step;
    for (let k = 1; k <= 8; k++) out.push([x0 + ((x1 - x0) * k) / 8, y0 + ((y1 - y0) * k) / 8]);
  }
  return out;
}

/**
 * A tool applied as the engine applies it, with the newest profile: targets from the stroke's
 * first finite sample, the gesture the recognizer reads (unless the context names one).
 */
export function applyTool(tool: Tool, style: Hairstyle, s: Stroke, ctx: TestContext): ToolResult {
  const p = pointsOf(s)[0] ?? [Number.NaN, Number.NaN];
  const targets = new Targets(style, ctx.camera, ctx.surface, p[0], p[1], s.level, NEWEST_PROFILE);
  return tool.apply(style, s, targets, { ...ctx, gesture: ctx.gesture ?? recognize(s, NEWEST_PROFILE.recognizer) });
}

/** The hairstyle after a tool's stroke. */
export const run = (tool: Tool, style: Hairstyle, s: Stroke, ctx: TestContext): Hairstyle =>
  applyTool(tool, style, s, ctx).style;

/** The message of a stroke the tool refuses; fails when the tool changed the hairstyle or said nothing. */
export function refusal(tool: Tool, style: Hairstyle, s: Stroke, ctx: TestContext): string {
  const out = applyTool(tool, style, s, ctx);
  if (out.style !== style) throw new Error(`${tool.name} changed the hairstyle instead of refusing`);
  if (!out.message) throw new Error(`${tool.name} refused without a message`);
  return out.message;
}
