import type { TriMesh } from './mesh.ts';
import { ellipsoid, smin, taperedCapsule } from './sdf.ts';
import { meshImplicit } from './surface-nets.ts';

/**
 * The default head: a smooth mannequin head with neck, in centimetres, +Y up, facing +Z, crown at
 * about y = 17 and chin at about y = -6. It is sculpted as an implicit shape (a smooth union of
 * ellipsoids and a neck tube, with eye sockets carved out) and meshed with surface nets on a
 * regular grid; the grid stops at the bottom of the neck, which leaves the neck open there.
 * Everything is plain arithmetic on a fixed grid, so the mesh is the same on every machine.
 */
export interface HeadParams {
  /** Meshing cell size in cm: smaller gives more triangles (0.3 gives about 45k). */
  readonly cell?: number;
  /** Bottom of the neck (the open end), in cm. */
  readonly neckBottom?: number;
}

export const DEFAULT_HEAD_PARAMS = { cell: 0.3, neckBottom: -16 } as const;

/**
 * Bump on any change to the head this file makes: the page caches the built head and its
 * distance field under this number, so a new head replaces the cached one.
 */
export const DEFAULT_HEAD_VERSION = 1;

// --- the shape -------------------------------------------------------------------------------

// Ellipsoids of the head, in blending order: centre x (applied to |x| when mirrored), y, z,
// radii a, b, c, blend width k, and +1 to add (smooth union) or -1 to carve (smooth difference).
// A table walked in one loop keeps the 600k evaluations of meshing free of calls.
const ELLIPSOIDS_BEFORE_NOSE = new Float64Array([
  // x, y, z, a, b, c, k, mirrored, op
  0,
  8,
  -1,
  7.4,
  9.0,
  9.4,
  0,
  0,
  1, // cranium (first: no blend)
  0,
  2.8,
  2.0,
  6.2,
  8.0,
  7.2,
  3.0,
  0,
  1, // face
  0,
  -1.3,
  2.4,
  5.6,
  4.6,
  6.2,
  2.2,
  0,
  1, // jaw
  0,
  -4.8,
  7.0,
  2.6,
  1.5,
  1.7,
  1.4,
  0,
  1, // chin
  3.7,
  1.8,
  5.4,
  2.5,
  2.3,
  2.5,
  1.6,
  1,
  1, // cheeks
  0,
  6.7,
  7.0,
  5.0,
  1.2,
  1.7,
  1.3,
  0,
  1, // brow ridge
  3.1,
  5.0,
  8.7,
  1.8,
  1.2,
  1.3,
  0.9,
  1,
  -1, // eye sockets
  3.1,
  4.95,
  7.15,
  1.25,
  1.05,
  1.25,
  0.4,
  1,
  1, // closed eyes
]);
const ELLIPSOIDS_AFTER_NOSE = new Float64Array([
  0,
  -1.5,
  8.4,
  2.1,
  0.75,
  0.8,
  0.6,
  0,
  1, // lips
  7.0,
  4.0,
  -0.9,
  0.85,
  2.9,
  1.6,
  0.6,
  1,
  1, // ears
]);

function blendTable(t: Float64Array, d: number, x: number, ax: number, y: number, z: number): number {
  for (let o = 0; o < t.length; o += 9) {
    const px = ((t[o + 7]! ? ax : x) - t[o]!) / t[o + 3]!,
      py = (y - t[o + 1]!) / t[o + 4]!,
      pz = (z - t[o + 2]!) / t[o + 5]!;
    const k0 = Math.sqrt(px * px + py * py + pz * pz);
    const qx = px / t[o + 3]!,
      qy = py / t[o + 4]!,
      qz = pz / t[o + 5]!;
    const k1 = Math.sqrt(qx * qx + qy * qy + qz * qz);
    const e = k1 > 1e-12 ? (k0 * (k0 - 1)) / k1 : -Math.min(t[o + 3]!, t[o + 4]!, t[o + 5]!);
    const k = t[o + 6]!;
    if (k === 0) {
      d = e;
      continue;
    }
    // smooth union, or smooth difference as -smin(-d, e)
    const a = t[o + 8]! > 0 ? d : -d;
    const hh = Math.max(k - Math.abs(a - e), 0) / k;
    const m = Math.min(a, e) - (hh * hh * k) / 4;
    d = t[o + 8]! > 0 ? m : -m;
  }
  return d;
}

/** The head as an implicit function: negative inside, roughly the distance in cm. */
export function headShape(x: number, y: number, z: number): number {
  const ax = Math.abs(x); // the head is symmetric in x
  let d = blendTable(ELLIPSOIDS_BEFORE_NOSE, 0, x, ax, y, z);
  // nose: a tapered bridge ending in a round tip with two wings
  let n = taperedCapsule(x, y, z, 0, 6.0, 8.6, 0, 2.4, 10.3, 0.55, 0.85);
  n = smin(n, ellipsoid(x, y - 2.0, z - 10.1, 0.95, 0.85, 0.9), 0.5);
  n = smin(n, ellipsoid(ax - 0.95, y - 1.9, z - 9.35, 0.7, 0.6, 0.7), 0.4);
  d = smin(d, n, 0.7);
  d = blendTable(ELLIPSOIDS_AFTER_NOSE, d, x, ax, y, z);
  // neck: an elliptic tube leaning slightly forward, ending inside the head
  const zc = -1.8 + 0.05 * y;
  const nx = x / 5.0,
    nz = (z - zc) / 5.3;
  const tube = (Math.sqrt(nx * nx + nz * nz) - 1) * 5.1;
  d = smin(d, Math.max(tube, y - 3), 2.2);
  return d;
}

/** Hairline height (cm) by angle around the vertical axis, 0 = front, 180 = back (degrees). */
const HAIRLINE: readonly (readonly [number, number])[] = [
  [0, 12.2],
  [30, 11.7],
  [55, 10.2],
  [75, 8.6],
  [90, 7.6],
  [105, 7.2],
  [125, 3.6],
  [150, 0.8],
  [180, 0.0],
];

function hairlineAt(deg: number): number {
  for (let i = 1; i < HAIRLINE.length; i++) {
    const [a0, h0] = HAIRLINE[i - 1]!,
      [a1, h1] = HAIRLINE[i]!;
    if (deg <= a1) return h0 + ((h1 - h0) * (deg - a0)) / (a1 - a0);
  }
  return HAIRLINE[HAIRLINE.length - 1]![1];
}

/** The hairline alone: 1 above it (top, back, sides), 0 below, a smooth step 1.2 cm wide between. */
export function hairlineWeight(x: number, y: number, z: number): number {
  const deg = (Math.abs(Math.atan2(x, z + 1)) * 180) / Math.PI;
  const h = hairlineAt(deg);
  const t = Math.min(1, Math.max(0, (y - h + 0.6) / 1.2));
  return t * t * (3 - 2 * t);
}

/** Hair keeps this far (cm, roughly) off the ears. */
export const EAR_MARGIN_CM = 0.4;

/** Scalp weight at a surface point: 1 where hair grows (top, back, sides above the ears), 0 elsewhere. */
export function scalpWeight(x: number, y: number, z: number): number {
  // never on the ears themselves
  const ear = ellipsoid(Math.abs(x) - 7.0, y - 4.0, z + 0.9, 0.85, 2.9, 1.6);
  return ear < EAR_MARGIN_CM ? 0 : hairlineWeight(x, y, z);
}

// --- meshing ----------------------------------------------------------------------------------

export function createDefaultHead(params: HeadParams = {}): TriMesh {
  const h =
    params.cell !== undefined && Number.isFinite(params.cell)
      ? Math.min(1, Math.max(0.12, params.cell))
      : DEFAULT_HEAD_PARAMS.cell;
  const bottom =
    params.neckBottom !== undefined && Number.isFinite(params.neckBottom)
      ? Math.min(-8, Math.max(-40, params.neckBottom))
      : DEFAULT_HEAD_PARAMS.neckBottom;
  // the grid stops at the bottom of the neck, which leaves the neck open there
  const { pos, tris } = meshImplicit(
    headShape,
    { x0: -9.6, y0: bottom, z0: -12 },
    [19.2, 18.4 - bottom, 24.6],
    h,
    true,
  );
  const positions = Float32Array.from(pos);
  const scalp = new Float32Array(pos.length / 3);
  for (let i = 0; i < scalp.length; i++) scalp[i] = scalpWeight(pos[i * 3]!, pos[i * 3 + 1]!, pos[i * 3 + 2]!);
  return { positions, indices: Uint32Array.from(tris), scalp };
}
