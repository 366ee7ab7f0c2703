// Control-curve helpers every tool needs (paper, Sections 3, 4.1, 4.5, 4.6): resample to equal
// 2 cm segments, relax (uniform segments, no sharp angles, held points fixed), keep out of the head.
import type { Vec3 } from '../math/vec3.ts';
import { isFiniteVec } from '../math/vec3.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import { SEGMENT_CM } from './constants.ts';

/**
 * Resamples a polyline into a chain whose segments are all exactly `segment` long (chord length,
 * so the result is a polyline with equal segments as the paper assumes), starting at points[0]
 * and following the input: each next point is where the input first leaves the sphere of
 * radius `segment` around the previous one.
 *
 * Rule for the end: the leftover piece after the last whole segment is kept as one more whole
 * segment (pointing at the input's end) when it is at least half a segment long, and dropped
 * otherwise; so the result's length is the input's rounded to whole segments. An input shorter
 * than half a segment gives just [start]. Non-finite points are skipped; no points gives [].
 */
export function resample(points: readonly Vec3[], segment: number = SEGMENT_CM): Vec3[] {
  const pts = points.filter(isFiniteVec);
  if (pts.length === 0) return [];
  const seg = Number.isFinite(segment) && segment > 0 ? segment : SEGMENT_CM;
  const out: Vec3[] = [[pts[0]![0], pts[0]![1], pts[0]![2]]];
  let cx = pts[0]![0],
    cy = pts[0]![1],
    cz = pts[0]![2];
  let s = 0; // current input segment index
  let t = 0; // parameter on it where the search resumes
  const r2 = seg * seg;
  while (s < pts.length - 1) {
    const a = pts[s]!,
      b = pts[s + 1]!;
    const ex = b[0] - a[0],
      ey = b[1] - a[1],
      ez = b[2] - a[2];
    const fx = a[0] - cx,
      fy = a[1] - cy,
      fz = a[2] - cz;
    // |a + u e - c|^2 = seg^2, the exit root u >= t
    const A = ex * ex + ey * ey + ez * ez;
    if (A < 1e-24) {
      s++;
      t = 0;
      continue;
    }
    const B = 2 * (ex * fx + ey * fy + ez * fz);
    const C = fx * fx + fy * fy + fz * fz - r2;
    const disc = B * B - 4 * A * C;
    if (disc >= 0) {
      let u = (-B + Math.sqrt(disc)) / (2 * A);
      // a little slack at the ends, or rounding can skip a point at an input vertex
      if (u >= t - 1e-9 && u <= 1 + 1e-9) {
        u = Math.min(1, Math.max(t, u));
        cx = a[0] + ex * u;
        cy = a[1] + ey * u;
        cz = a[2] + ez * u;
        out.push([cx, cy, cz]);
        t = u;
        continue;
      }
    }
    s++;
    t = 0;
  }
  // the leftover piece
  const end = pts[pts.length - 1]!;
  const lx = end[0] - cx,
    ly = end[1] - cy,
    lz = end[2] - cz;
  const left = Math.sqrt(lx * lx + ly * ly + lz * lz);
  if (left >= seg / 2) out.push([cx + (lx / left) * seg, cy + (ly / left) * seg, cz + (lz / left) * seg]);
  return out;
}

export interface RelaxOptions {
  /** Target segment length; default 2 cm. */
  readonly segment?: number;
  /** Largest bend between consecutive segments at a free point, degrees; default 45. */
  readonly maxAngleDeg?: number;
  /** Smoothing iterations; default 12. */
  readonly iterations?: number;
  /** Margin kept from the surface when a field is given (cm); default 0.05. */
  readonly margin?: number;
}

const isField = (x: unknown): x is DistanceField =>
  typeof x === 'object' && x !== null && typeof (x as DistanceField).distance === 'function';

/**
 * Relaxes a control polyline (paper 4.1 smoothing, 4.5 after combing): segments become
 * approximately `segment` long and no free point bends more than maxAngleDeg. The root
 * (index 0) and every index in `held` are put back at their input positions at every
 * iteration, as the paper does with hairpins, so they end exactly where they were. With a
 * field, free points are also kept out of the surface. Returns a new array.
 *
 * When the held points are a prefix (the root up to the last pin), every free segment ends
 * exactly `segment` long and every free bend is within the limit.
 */
export function relax(
  points: readonly Vec3[],
  held: readonly number[] = [],
  fieldOrOpts?: DistanceField | RelaxOptions,
  maybeOpts?: RelaxOptions,
): Vec3[] {
  const field = isField(fieldOrOpts) ? fieldOrOpts : undefined;
  const opts = (isField(fieldOrOpts) ? maybeOpts : fieldOrOpts) ?? {};
  const n = points.length;
  if (n < 2 || !points.every(isFiniteVec)) return points.map((p) => [p[0], p[1], p[2]] as Vec3);
  const seg = opts.segment !== undefined && opts.segment > 0 ? opts.segment : SEGMENT_CM;
  const maxAngle = (Math.min(180, Math.max(1, opts.maxAngleDeg ?? 45)) * Math.PI) / 180;
  const iters = Math.min(200, Math.max(0, Math.floor(opts.iterations ?? 12)));
  const margin = opts.margin ?? 0.05;
  const fixed = new Uint8Array(n);
  fixed[0] = 1;
  for (const i of held) if (Number.isInteger(i) && i >= 0 && i < n) fixed[i] = 1;
  const p = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    p[i * 3] = points[i]![0];
    p[i * 3 + 1] = points[i]![1];
    p[i * 3 + 2] = points[i]![2];
  }
  const restore = (): void => {
    for (let i = 0; i < n; i++)
      if (fixed[i]) {
        p[i * 3] = points[i]![0];
        p[i * 3 + 1] = points[i]![1];
        p[i * 3 + 2] = points[i]![2];
      }
  };
  for (let it = 0; it < iters; it++) {
    // Laplacian smoothing of free interior points takes out sharp angles
    for (let i = 1; i < n - 1; i++) {
      if (fixed[i]) continue;
      for (let d = 0; d < 3; d++)
        p[i * 3 + d] = 0.5 * p[i * 3 + d]! + 0.25 * (p[(i - 1) * 3 + d]! + p[(i + 1) * 3 + d]!);
    }
    lengthsFromRoot(p, n, fixed, seg);
    if (field) pushOut(p, n, fixed, field, margin);
    restore();
  }
  limitAngles(p, n, fixed, seg, maxAngle);
  if (field) pushOut(p, n, fixed, field, margin);
  restore();
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) out.push([p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!]);
  return out;
}

/** Follow-the-leader: each free point is put `seg` from its predecessor, along its current direction. */
function lengthsFromRoot(p: Float64Array, n: number, fixed: Uint8Array, seg: number): void {
  let px = 0,
    py = -1,
    pz = 0; // direction of the previous segment (hair hangs down by default)
  for (let i = 1; i < n; i++) {
    const o = i * 3,
      q = o - 3;
    let dx = p[o]! - p[q]!,
      dy = p[o + 1]! - p[q + 1]!,
      dz = p[o + 2]! - p[q + 2]!;
    let l = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (l < 1e-9) {
      dx = px;
      dy = py;
      dz = pz;
      l = 1;
    }
    dx /= l;
    dy /= l;
    dz /= l;
    if (!fixed[i]) {
      p[o] = p[q]! + dx * seg;
      p[o + 1] = p[q + 1]! + dy * seg;
      p[o + 2] = p[q + 2]! + dz * seg;
    }
    px = dx;
    py = dy;
    pz = dz;
  }
}

/**
 * Bends sharper than maxAngle at a free point are opened up by turning the next segment towards
 * the previous one; the rest of the curve follows rigidly (translated), so its shape is kept.
 */
function limitAngles(p: Float64Array, n: number, fixed: Uint8Array, seg: number, maxAngle: number): void {
  lengthsFromRoot(p, n, fixed, seg);
  const cosMax = Math.cos(maxAngle);
  for (let i = 1; i < n - 1; i++) {
    if (fixed[i + 1]) continue;
    const a = (i - 1) * 3,
      b = i * 3,
      c = (i + 1) * 3;
    let ux = p[b]! - p[a]!,
      uy = p[b + 1]! - p[a + 1]!,
      uz = p[b + 2]! - p[a + 2]!;
    let vx = p[c]! - p[b]!,
      vy = p[c + 1]! - p[b + 1]!,
      vz = p[c + 2]! - p[b + 2]!;
    const lu = Math.sqrt(ux * ux + uy * uy + uz * uz),
      lv = Math.sqrt(vx * vx + vy * vy + vz * vz);
    if (lu < 1e-12 || lv < 1e-12) continue;
    ux /= lu;
    uy /= lu;
    uz /= lu;
    vx /= lv;
    vy /= lv;
    vz /= lv;
    const cos = ux * vx + uy * vy + uz * vz;
    if (cos >= cosMax) continue;
    // w: unit vector perpendicular to u in the plane of u and v (towards v)
    let wx = vx - cos * ux,
      wy = vy - cos * uy,
      wz = vz - cos * uz;
    let lw = Math.sqrt(wx * wx + wy * wy + wz * wz);
    if (lw < 1e-9) {
      // a full reversal: bend in any plane
      wx = Math.abs(ux) < 0.9 ? 0 : -uy;
      wy = Math.abs(ux) < 0.9 ? -uz : ux;
      wz = Math.abs(ux) < 0.9 ? uy : 0;
      lw = Math.sqrt(wx * wx + wy * wy + wz * wz);
    }
    wx /= lw;
    wy /= lw;
    wz /= lw;
    const cm = cosMax,
      sm = Math.sin(maxAngle);
    const nx = p[b]! + (ux * cm + wx * sm) * lv,
      ny = p[b + 1]! + (uy * cm + wy * sm) * lv,
      nz = p[b + 2]! + (uz * cm + wz * sm) * lv;
    const tx = nx - p[c]!,
      ty = ny - p[c + 1]!,
      tz = nz - p[c + 2]!;
    for (let j = i + 1; j < n && !fixed[j]; j++) {
      p[j * 3] += tx;
      p[j * 3 + 1] += ty;
      p[j * 3 + 2] += tz;
    }
  }
}

function pushOut(p: Float64Array, n: number, fixed: Uint8Array, field: DistanceField, margin: number): void {
  const g = new Float64Array(3);
  for (let i = 1; i < n; i++) {
    if (fixed[i]) continue;
    for (let it = 0; it < 4; it++) {
      const d = field.gradient(p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!, g);
      if (!(d < margin)) break;
      const s = margin - d + 1e-4;
      p[i * 3] += g[0]! * s;
      p[i * 3 + 1] += g[1]! * s;
      p[i * 3 + 2] += g[2]! * s;
    }
  }
}

/**
 * Pushes control points that are inside the surface (or closer than `margin`) out along the
 * field's gradient (paper, Section 3). The root (index 0) is never moved. Returns the input
 * array itself when nothing had to move, else a new array.
 */
export function keepOutside(points: readonly Vec3[], field: DistanceField, margin = 0.05): readonly Vec3[] {
  const n = points.length;
  let moved = false;
  const p = new Float64Array(n * 3);
  for (let i = 0; i < n; i++) {
    p[i * 3] = points[i]![0];
    p[i * 3 + 1] = points[i]![1];
    p[i * 3 + 2] = points[i]![2];
  }
  for (let i = 1; i < n; i++) {
    if (!isFiniteVec(points[i]!)) continue;
    if (field.distance(p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!) < margin) moved = true;
  }
  if (!moved) return points;
  const fixed = new Uint8Array(n);
  fixed[0] = 1;
  pushOut(p, n, fixed, field, margin);
  const out: Vec3[] = [];
  for (let i = 0; i < n; i++) out.push([p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!]);
  return out;
}

/**
 * Makes every segment exactly `segment` long while keeping each point at least `margin` outside
 * the field, walking out from the root (which stays): each point goes `segment` from the new
 * position of its predecessor, towards where it was; one that lands closer than `margin` to the
 * surface is turned about its predecessor, along the field's gradient, until it is out (keepOutside
 * alone pushes straight out and so stretches the segment). Where turning cannot get it out (a
 * segment aimed straight into the head), it points straight away from the surface. The shape
 * follows the input; points after a turned one are carried with it.
 */
export function chainOutside(
  points: readonly Vec3[],
  field: DistanceField,
  segment: number = SEGMENT_CM,
  margin = 0.05,
): Vec3[] {
  const pts = points.filter(isFiniteVec);
  if (pts.length === 0) return [];
  const seg = Number.isFinite(segment) && segment > 0 ? segment : SEGMENT_CM;
  const out: Vec3[] = [[pts[0]![0], pts[0]![1], pts[0]![2]]];
  const g = new Float64Array(3);
  let ux = 0,
    uy = -1,
    uz = 0; // direction of the previous segment (hair hangs down by default)
  for (let i = 1; i < pts.length; i++) {
    const a = out[i - 1]!,
      p = pts[i]!;
    let dx = p[0] - a[0],
      dy = p[1] - a[1],
      dz = p[2] - a[2];
    let l = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (l < 1e-9) {
      dx = ux;
      dy = uy;
      dz = uz;
      l = 1;
    }
    ux = dx / l;
    uy = dy / l;
    uz = dz / l;
    let inside = true;
    for (let it = 0; it < 24; it++) {
      const d = field.gradient(a[0] + ux * seg, a[1] + uy * seg, a[2] + uz * seg, g);
      if (!(d < margin)) {
        inside = false;
        break;
      }
      // move the end out along the gradient by the shortfall, then back onto the sphere
      const s = margin - d + 1e-3;
      dx = ux * seg + g[0]! * s;
      dy = uy * seg + g[1]! * s;
      dz = uz * seg + g[2]! * s;
      l = Math.sqrt(dx * dx + dy * dy + dz * dz);
      if (l < 1e-9) break;
      ux = dx / l;
      uy = dy / l;
      uz = dz / l;
    }
    if (inside) {
      field.gradient(a[0], a[1], a[2], g);
      const gl = Math.hypot(g[0]!, g[1]!, g[2]!);
      if (gl > 1e-9) {
        ux = g[0]! / gl;
        uy = g[1]! / gl;
        uz = g[2]! / gl;
      }
    }
    out.push([a[0] + ux * seg, a[1] + uy * seg, a[2] + uz * seg]);
  }
  return out;
}
