// A ready-made hairstyle over the scalp: clusters rooted evenly over the scalp, combed outward
// and falling down. Used by the benchmarks and tests, and handy as a demo for the page.
import type { Vec3 } from '../math/vec3.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { scalpWeightOnFace } from '../surface/scalp.ts';
import type { Surface } from '../surface/surface.ts';
import { makeCluster, type Cluster } from './cluster.ts';
import { SEGMENT_CM } from './constants.ts';
import { emptyHairstyle, type Hairstyle } from './hairstyle.ts';

export interface ScalpRoot {
  readonly point: Vec3;
  readonly normal: Vec3;
}

/**
 * `count` root points spread evenly over the scalp (weight >= 0.5): rays from `centre` along a
 * Fibonacci spiral of directions, kept where they hit scalp. Deterministic.
 */
export function scalpRoots(surface: Surface, count: number, centre: Vec3 = [0, 7, -1]): ScalpRoot[] {
  const want = Math.max(0, Math.floor(count));
  if (want === 0) return [];
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let m = want; m < want * 40; m = Math.ceil(m * 1.05) + 1) {
    const roots: ScalpRoot[] = [];
    for (let i = 0; i < m; i++) {
      const y = 1 - (2 * (i + 0.5)) / m;
      const rr = Math.sqrt(1 - y * y),
        a = golden * i;
      const dir: Vec3 = [rr * Math.sin(a), y, rr * Math.cos(a)];
      const far: Vec3 = [centre[0] + dir[0] * 60, centre[1] + dir[1] * 60, centre[2] + dir[2] * 60];
      // from outside in, so the first hit is the outer surface
      const hit = surface.raycast(far, [-dir[0], -dir[1], -dir[2]]);
      if (!hit || scalpWeightOnFace(surface.mesh, hit.faceIndex) < 0.5) continue;
      const n = hit.normal;
      roots.push({
        point: hit.point,
        normal: n[0] * dir[0] + n[1] * dir[1] + n[2] * dir[2] < 0 ? [-n[0], -n[1], -n[2]] : n,
      });
    }
    if (roots.length >= want) {
      // drop evenly down to the wanted count
      const out: ScalpRoot[] = [];
      for (let k = 0; k < want; k++) out.push(roots[Math.floor((k * roots.length) / want)]!);
      return out;
    }
  }
  return [];
}

/**
 * A control curve that lifts off the root, flows over the head along its surface (the fall
 * direction with the component into the head taken out) and hangs down once past it.
 */
export function fallingCurve(root: ScalpRoot, field: DistanceField, points = 15, clearance = 1.1): Vec3[] {
  const [x0, , z0] = root.point;
  const h = Math.hypot(x0, z0 + 1) || 1;
  // hang outward and down; hair from the front half is first combed back over the head, off the face
  const hang = normalize3([(x0 / h) * 0.35, -1, z0 > 0 ? -0.3 : ((z0 + 1) / h) * 0.35]);
  const start = z0 > 0 ? normalize3([(x0 / h) * 0.35, -0.2, -1]) : hang;
  const pts: Vec3[] = [root.point];
  const g = new Float64Array(3);
  let p = root.point;
  for (let k = 1; k < points; k++) {
    const fall = normalize3(lerp3(start, hang, Math.min(1, (k - 1) / 6)));
    const d0 = field.gradient(p[0], p[1], p[2], g);
    // near the head, keep only the part of the fall that runs along the surface
    const into = Math.min(0, fall[0] * g[0]! + fall[1] * g[1]! + fall[2] * g[2]!);
    const hug = d0 < 3 ? 1 : 0;
    const along: Vec3 = [fall[0] - g[0]! * into * hug, fall[1] - g[1]! * into * hug, fall[2] - g[2]! * into * hug];
    const lift = k === 1 ? 0.8 : 0;
    const dir = normalize3([
      along[0] + root.normal[0] * lift,
      along[1] + root.normal[1] * lift,
      along[2] + root.normal[2] * lift,
    ]);
    let q: Vec3 = [p[0] + dir[0] * SEGMENT_CM, p[1] + dir[1] * SEGMENT_CM, p[2] + dir[2] * SEGMENT_CM];
    // hold the curve off the head, then restore the 2 cm step
    for (let it = 0; it < 4; it++) {
      const d = field.gradient(q[0], q[1], q[2], g);
      if (d >= clearance) break;
      q = [q[0] + g[0]! * (clearance - d), q[1] + g[1]! * (clearance - d), q[2] + g[2]! * (clearance - d)];
    }
    const s = normalize3([q[0] - p[0], q[1] - p[1], q[2] - p[2]]);
    q = [p[0] + s[0] * SEGMENT_CM, p[1] + s[1] * SEGMENT_CM, p[2] + s[2] * SEGMENT_CM];
    pts.push(q);
    p = q;
  }
  return pts;
}

/** A full-density hairstyle of `count` clusters over the scalp (196 clusters is 100,352 strands). */
export function sampleHairstyle(
  surface: Surface,
  field: DistanceField,
  count = 196,
  opts: { points?: number; density?: number; frizz?: number; twist?: number } = {},
): Hairstyle {
  const roots = scalpRoots(surface, count);
  const clusters: Cluster[] = roots.map((root, i) => {
    const points = fallingCurve(root, field, opts.points ?? 15);
    return makeCluster({
      id: i + 1,
      points,
      rootNormal: root.normal,
      density: opts.density ?? 1,
      frizz: opts.frizz ?? 0.1,
      twist: points.map((_, k) => (k === 0 ? 0 : (opts.twist ?? 0))),
      seed: (i + 1) * 2654435761,
    });
  });
  return { ...emptyHairstyle(), clusters, nextId: clusters.length + 1 };
}

const lerp3 = (a: Vec3, b: Vec3, t: number): Vec3 => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

function normalize3(v: Vec3): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 1e-12 ? [v[0] / l, v[1] / l, v[2] / l] : [0, -1, 0];
}
