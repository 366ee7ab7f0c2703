import type { TriMesh } from './mesh.ts';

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

/** Approximate signed distance to an axis-aligned ellipsoid centred at the origin. */
function ellipsoid(x: number, y: number, z: number, a: number, b: number, c: number): number {
  const px = x / a,
    py = y / b,
    pz = z / c;
  const k0 = Math.sqrt(px * px + py * py + pz * pz);
  const qx = px / a,
    qy = py / b,
    qz = pz / c;
  const k1 = Math.sqrt(qx * qx + qy * qy + qz * qz);
  return k1 > 1e-12 ? (k0 * (k0 - 1)) / k1 : -Math.min(a, b, c);
}

/** Polynomial smooth minimum (blends two shapes over a band of width k). */
function smin(a: number, b: number, k: number): number {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return Math.min(a, b) - (h * h * k) / 4;
}

/** Distance to the segment (x0,y0,z0)-(x1,y1,z1) minus a radius growing from r0 to r1. */
function taperedCapsule(
  x: number,
  y: number,
  z: number,
  x0: number,
  y0: number,
  z0: number,
  x1: number,
  y1: number,
  z1: number,
  r0: number,
  r1: number,
): number {
  const ux = x1 - x0,
    uy = y1 - y0,
    uz = z1 - z0;
  const wx = x - x0,
    wy = y - y0,
    wz = z - z0;
  const t = Math.min(1, Math.max(0, (wx * ux + wy * uy + wz * uz) / (ux * ux + uy * uy + uz * uz)));
  const dx = wx - ux * t,
    dy = wy - uy * t,
    dz = wz - uz * t;
  return Math.sqrt(dx * dx + dy * dy + dz * dz) - (r0 + (r1 - r0) * t);
}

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

/** Scalp weight at a surface point: 1 where hair grows (top, back, sides above the ears), 0 elsewhere. */
export function scalpWeight(x: number, y: number, z: number): number {
  const deg = (Math.abs(Math.atan2(x, z + 1)) * 180) / Math.PI;
  const h = hairlineAt(deg);
  const t = Math.min(1, Math.max(0, (y - h + 0.6) / 1.2));
  let w = t * t * (3 - 2 * t);
  // never on the ears themselves
  const ear = ellipsoid(Math.abs(x) - 7.0, y - 4.0, z + 0.9, 0.85, 2.9, 1.6);
  if (ear < 0.4) w = 0;
  return w;
}

// --- meshing (surface nets) --------------------------------------------------------------------

export function createDefaultHead(params: HeadParams = {}): TriMesh {
  const h =
    params.cell !== undefined && Number.isFinite(params.cell)
      ? Math.min(1, Math.max(0.12, params.cell))
      : DEFAULT_HEAD_PARAMS.cell;
  const bottom =
    params.neckBottom !== undefined && Number.isFinite(params.neckBottom)
      ? Math.min(-8, Math.max(-40, params.neckBottom))
      : DEFAULT_HEAD_PARAMS.neckBottom;
  const x0 = -9.6,
    y0 = bottom,
    z0 = -12;
  const nx = Math.ceil(19.2 / h) + 1,
    ny = Math.ceil((18.4 - bottom) / h) + 1,
    nz = Math.ceil(24.6 / h) + 1;
  const F = new Float64Array(nx * ny * nz);
  const node = (i: number, j: number, k: number): number => i + nx * (j + ny * k);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) F[node(i, j, k)] = headShape(x0 + i * h, y0 + j * h, z0 + k * h);

  // One vertex per cell that the surface crosses, at the mean of its edge crossings.
  const cx = nx - 1,
    cy = ny - 1,
    cz = nz - 1;
  const cellVertex = new Int32Array(cx * cy * cz).fill(-1);
  const pos: number[] = [];
  const bottomRow: boolean[] = [];
  const corner = [
    [0, 0, 0],
    [1, 0, 0],
    [0, 1, 0],
    [1, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
  ] as const;
  const edges = [
    [0, 1],
    [2, 3],
    [4, 5],
    [6, 7],
    [0, 2],
    [1, 3],
    [4, 6],
    [5, 7],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
  ] as const;
  const v = new Float64Array(8);
  for (let k = 0; k < cz; k++)
    for (let j = 0; j < cy; j++)
      for (let i = 0; i < cx; i++) {
        let inside = 0;
        for (let c = 0; c < 8; c++) {
          const o = corner[c]!;
          v[c] = F[node(i + o[0], j + o[1], k + o[2])]!;
          if (v[c]! < 0) inside++;
        }
        if (inside === 0 || inside === 8) continue;
        let sx = 0,
          sy = 0,
          sz = 0,
          n = 0;
        for (const [a, b] of edges) {
          const va = v[a]!,
            vb = v[b]!;
          if (va < 0 === vb < 0) continue;
          const t = va / (va - vb);
          const oa = corner[a]!,
            ob = corner[b]!;
          sx += oa[0] + (ob[0] - oa[0]) * t;
          sy += oa[1] + (ob[1] - oa[1]) * t;
          sz += oa[2] + (ob[2] - oa[2]) * t;
          n++;
        }
        cellVertex[i + cx * (j + cy * k)] = pos.length / 3;
        pos.push(x0 + (i + sx / n) * h, y0 + (j + sy / n) * h, z0 + (k + sz / n) * h);
        bottomRow.push(j === 0);
      }

  // One quad per grid edge that the surface crosses, joining the four cells around that edge,
  // wound so that its normal points out of the shape.
  const tris: number[] = [];
  const quad = (a: number, b: number, c: number, d: number, flip: boolean): void => {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) [b, d] = [d, b];
    // split along the shorter diagonal
    const dac = dist2(pos, a, c),
      dbd = dist2(pos, b, d);
    if (dac <= dbd) tris.push(a, b, c, a, c, d);
    else tris.push(a, b, d, b, c, d);
  };
  const cell = (i: number, j: number, k: number): number => cellVertex[i + cx * (j + cy * k)]!;
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const f0 = F[node(i, j, k)]! < 0;
        if (i + 1 < nx && j > 0 && k > 0 && j < cy && k < cz && f0 !== F[node(i + 1, j, k)]! < 0)
          quad(cell(i, j - 1, k - 1), cell(i, j, k - 1), cell(i, j, k), cell(i, j - 1, k), !f0);
        if (j + 1 < ny && i > 0 && k > 0 && i < cx && k < cz && f0 !== F[node(i, j + 1, k)]! < 0)
          quad(cell(i - 1, j, k - 1), cell(i - 1, j, k), cell(i, j, k), cell(i, j, k - 1), !f0);
        if (k + 1 < nz && i > 0 && j > 0 && i < cx && j < cy && f0 !== F[node(i, j, k + 1)]! < 0)
          quad(cell(i - 1, j - 1, k), cell(i, j - 1, k), cell(i, j, k), cell(i - 1, j, k), !f0);
      }

  const positions = new Float32Array(pos.length);
  smoothOntoShape(pos, tris, bottomRow, bottom);
  for (let i = 0; i < pos.length; i++) positions[i] = pos[i]!;
  const scalp = new Float32Array(pos.length / 3);
  for (let i = 0; i < scalp.length; i++) scalp[i] = scalpWeight(pos[i * 3]!, pos[i * 3 + 1]!, pos[i * 3 + 2]!);
  return { positions, indices: Uint32Array.from(tris), scalp };
}

function dist2(p: readonly number[], a: number, b: number): number {
  const dx = p[a * 3]! - p[b * 3]!,
    dy = p[a * 3 + 1]! - p[b * 3 + 1]!,
    dz = p[a * 3 + 2]! - p[b * 3 + 2]!;
  return dx * dx + dy * dy + dz * dz;
}

/**
 * Newton steps that move a point onto the zero set of the shape. The gradient is taken once
 * (central differences): the point moves by a fraction of a cell, where it hardly changes.
 */
function project(p: number[], o: number): void {
  const e = 1e-3;
  let x = p[o]!,
    y = p[o + 1]!,
    z = p[o + 2]!;
  let f = headShape(x, y, z);
  if (Math.abs(f) < 1e-5) return;
  const gx = (headShape(x + e, y, z) - headShape(x - e, y, z)) / (2 * e);
  const gy = (headShape(x, y + e, z) - headShape(x, y - e, z)) / (2 * e);
  const gz = (headShape(x, y, z + e) - headShape(x, y, z - e)) / (2 * e);
  const g2 = gx * gx + gy * gy + gz * gz;
  if (g2 < 1e-12) return;
  for (let it = 0; it < 4 && Math.abs(f) >= 1e-5; it++) {
    x -= (f * gx) / g2;
    y -= (f * gy) / g2;
    z -= (f * gz) / g2;
    f = headShape(x, y, z);
  }
  p[o] = x;
  p[o + 1] = y;
  p[o + 2] = z;
}

/**
 * Evens out the surface-nets vertices (a few Laplacian steps) and puts them back on the shape,
 * so triangles are well shaped and the head is smooth. Vertices of the bottom cell row form the
 * open rim of the neck: they are set to the bottom plane so the rim is a clean ring.
 */
function smoothOntoShape(pos: number[], tris: readonly number[], bottomRow: readonly boolean[], bottom: number): void {
  const nv = pos.length / 3;
  const sum = new Float64Array(nv * 3);
  const cnt = new Uint16Array(nv);
  for (let it = 0; it < 3; it++) {
    sum.fill(0);
    cnt.fill(0);
    for (let t = 0; t < tris.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const a = tris[t + e]!,
          b = tris[t + ((e + 1) % 3)]!;
        sum[a * 3] += pos[b * 3]!;
        sum[a * 3 + 1] += pos[b * 3 + 1]!;
        sum[a * 3 + 2] += pos[b * 3 + 2]!;
        sum[b * 3] += pos[a * 3]!;
        sum[b * 3 + 1] += pos[a * 3 + 1]!;
        sum[b * 3 + 2] += pos[a * 3 + 2]!;
        cnt[a]++;
        cnt[b]++;
      }
    }
    for (let i = 0; i < nv; i++) {
      const c = cnt[i]!;
      if (c === 0) continue;
      for (let d = 0; d < 3; d++) pos[i * 3 + d] = 0.5 * pos[i * 3 + d]! + (0.5 * sum[i * 3 + d]!) / c;
    }
    for (let i = 0; i < nv; i++) {
      project(pos, i * 3);
      if (bottomRow[i]) pos[i * 3 + 1] = bottom;
    }
  }
}
