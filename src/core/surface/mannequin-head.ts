import { EAR_MARGIN_CM, hairlineWeight } from './first-head.ts';
import type { TriMesh } from './mesh.ts';
import { ellipsoid, smin, taperedCapsule } from './sdf.ts';
import { meshImplicit } from './surface-nets.ts';

/**
 * The mannequin head (head version 2): the same size and scalp region as the first default head
 * (crown at about y = 17, chin at about y = -6, +Y up, facing +Z, cm), sculpted with more care:
 * open eyes with eyeballs, lids and a carved iris, ears with a rim, a bowl and a lobe, parted
 * lips, and a neck that flares towards the shoulders and ends in a flat, rounded cut, so the mesh
 * is closed. Like the first head it is an implicit shape meshed with surface nets on a fixed grid.
 */
export interface MannequinParams {
  /** Meshing cell size in cm: smaller gives more triangles. */
  readonly cell?: number;
  /** Height of the flat cut under the neck, in cm. */
  readonly neckBottom?: number;
}

export const MANNEQUIN_PARAMS = { cell: 0.3, neckBottom: -16 } as const;

/** Bump when the mannequin's mesh changes: cached copies (the page's IndexedDB) are then rebuilt. */
export const MANNEQUIN_GENERATOR_VERSION = 1;

/** Smooth maximum (smooth intersection, or difference as smax(a, -b)). */
const smax = (a: number, b: number, k: number): number => -smin(-a, -b, k);

const sphere = (x: number, y: number, z: number, r: number): number => Math.sqrt(x * x + y * y + z * z) - r;

// The eye: centre of the eyeball (right eye, +x) and its radius.
const EYE = { x: 3.05, y: 4.95, z: 6.64, r: 1.22 } as const;

function eye(ax: number, y: number, z: number, d: number): number {
  const ex = ax - EYE.x,
    ey = y - EYE.y,
    ez = z - EYE.z;
  // a gentle hollow under the brow and above the cheek
  d = smax(d, -ellipsoid(ex, ey + 0.1, ez - 1.9, 1.9, 1.3, 1.2), 1.0);
  // the upper lid's fold, a soft roll above the opening
  d = smin(d, ellipsoid(ex, ey - 0.8, ez - 1.0, 1.5, 0.42, 0.5), 0.35);
  // and the lower lid's, smaller
  d = smin(d, ellipsoid(ex, ey + 0.74, ez - 0.98, 1.3, 0.28, 0.42), 0.3);
  // the opening between the lids: an almond, wider than tall, cut through to the eyeball (and
  // narrower than the eyeball, so no corner of it opens into the socket)
  const top = 0.62 - 0.42 * ex * ex,
    bottom = -0.52 + 0.34 * ex * ex;
  const slot = Math.max(ey - top, bottom - ey, -ez);
  d = smax(d, -slot, 0.16);
  // the eyeball, with a shallow carved iris (as in sculpture, not painted)
  let ball = sphere(ex, ey, ez, EYE.r);
  ball = smax(ball, -sphere(ex, ey + 0.02, ez - EYE.r - 0.4, 0.6), 0.1);
  return smin(d, ball, 0.12);
}

// The ear in its own frame: u out of the head, v up along the ear, w towards the face; the ear
// leans back at the top and stands a little off the head.
const EAR = { x: 7.0, y: 4.0, z: -1.0, lean: 0.26, flare: 0.3 } as const;

function earFrame(ax: number, y: number, z: number): [number, number, number] {
  const px = ax - EAR.x,
    py = y - EAR.y,
    pz = z - EAR.z;
  const cl = Math.cos(EAR.lean),
    sl = Math.sin(EAR.lean);
  const v = cl * py + sl * pz,
    w0 = -sl * py + cl * pz;
  const cf = Math.cos(EAR.flare),
    sf = Math.sin(EAR.flare);
  return [cf * px + sf * w0, v, -sf * px + cf * w0];
}

function ear(ax: number, y: number, z: number, d: number): number {
  const [u, v, w] = earFrame(ax, y, z);
  // the shell: a flat oval
  let e = ellipsoid(u, v, w, 0.6, 3.0, 1.8);
  // the bowl (concha and the fossa above it), carved from the outside, leaving the helix as a rim
  e = smax(e, -ellipsoid(u - 0.55, v + 0.1, w - 0.1, 0.55, 2.45, 1.4), 0.16);
  // the antihelix: a ridge inside the rim, and the lobe below
  e = smin(e, ellipsoid(u - 0.05, v - 0.5, w + 0.2, 0.34, 1.6, 0.3), 0.18);
  e = smin(e, ellipsoid(u, v + 2.45, w - 0.15, 0.4, 0.8, 0.85), 0.3);
  // the deep bowl at the ear hole, in front of the antihelix
  e = smax(e, -ellipsoid(u - 0.4, v + 0.9, w - 0.5, 0.45, 0.7, 0.45), 0.12);
  return smin(d, e, 0.4);
}

/** Distance to the ear alone (the scalp stays off it). */
export function mannequinEar(x: number, y: number, z: number): number {
  const [u, v, w] = earFrame(Math.abs(x), y, z);
  return ellipsoid(u, v, w, 0.6, 3.0, 1.8);
}

function nose(x: number, ax: number, y: number, z: number, d: number): number {
  // a bridge narrowing between the eyes, a tip, and two wings with carved nostrils
  let n = taperedCapsule(x, y, z, 0, 6.1, 8.1, 0, 2.5, 10.0, 0.5, 0.8);
  n = smin(n, ellipsoid(x, y - 2.15, z - 9.85, 0.9, 0.8, 0.85), 0.5);
  n = smin(n, ellipsoid(ax - 0.95, y - 1.95, z - 9.05, 0.62, 0.55, 0.68), 0.45);
  n = smax(n, -ellipsoid(ax - 0.55, y - 1.45, z - 9.4, 0.28, 0.22, 0.42), 0.12);
  return smin(d, n, 0.75);
}

function mouth(ax: number, y: number, z: number, d: number): number {
  // upper and lower lips, the philtrum's groove above, and the line where they part
  const upper = ellipsoid(ax, y + 0.85, z - 8.15, 2.1, 0.55, 0.8);
  const lower = ellipsoid(ax, y + 1.8, z - 7.95, 1.8, 0.6, 0.8);
  d = smin(d, upper, 0.45);
  d = smin(d, lower, 0.45);
  d = smax(d, -ellipsoid(ax, y - 0.2, z - 8.95, 0.22, 0.7, 0.2), 0.15);
  d = smax(d, -ellipsoid(ax, y + 1.28, z - 8.9, 2.2, 0.09, 1.0), 0.12);
  return d;
}

function neck(y: number, x: number, z: number, d: number, bottom: number): number {
  // leans forward, and widens towards the shoulders (the trapezius) over its last 5 cm
  const t = Math.min(1, Math.max(0, (bottom + 5 - y) / 5));
  const flare = t * t * (3 - 2 * t);
  const zc = -1.9 + 0.1 * y;
  const rx = 5.2 + 2.0 * flare,
    rz = 5.1 + 0.6 * flare;
  const nx = x / rx,
    nz = (z - zc) / rz;
  const tube = (Math.sqrt(nx * nx + nz * nz) - 1) * Math.min(rx, rz);
  const n = smax(Math.max(tube, y - 3), bottom - y, 0.8); // a flat cut, its edge rounded
  return smin(d, n, 1.4);
}

/**
 * Smooth union with an ellipsoid, skipped where it cannot change d: smin(d, e, k) is d once
 * e >= d + k, and e is at least the distance to the centre less the largest radius (a little
 * slack covers the approximate ellipsoid distance). Most grid points are far from most parts.
 */
function blend(d: number, x: number, y: number, z: number, a: number, b: number, c: number, k: number): number {
  const reach = Math.sqrt(x * x + y * y + z * z) - Math.max(a, b, c);
  return reach >= d + k + 0.5 ? d : smin(d, ellipsoid(x, y, z, a, b, c), k);
}

/** The mannequin as an implicit function: negative inside, roughly the distance in cm. */
export function mannequinShape(x: number, y: number, z: number, bottom: number = MANNEQUIN_PARAMS.neckBottom): number {
  const ax = Math.abs(x);
  let d = ellipsoid(x, y - 8.1, z + 1, 7.35, 9.0, 9.35); // cranium
  d = blend(d, x, y - 3, z - 1.9, 6.1, 7.9, 7.0, 3.0); // face
  d = blend(d, x, y + 1.2, z - 2.3, 5.4, 4.6, 6.0, 2.2); // jaw
  d = blend(d, ax - 4.0, y + 1.7, z + 0.4, 1.5, 2.4, 2.4, 2.4); // the jaw's angles
  d = blend(d, x, y + 4.75, z - 6.85, 2.4, 1.45, 1.6, 1.4); // chin
  d = blend(d, ax - 3.8, y - 2.4, z - 5.2, 2.3, 1.6, 2.2, 1.6); // cheekbones
  d = blend(d, x, y - 6.75, z - 6.7, 5.0, 1.15, 1.6, 1.3); // brow
  // the small parts only where they are (and only near the surface)
  if (d < 3) {
    if (y > 2.5 && y < 7.5 && z > 4 && ax > 0.8 && ax < 5.5) d = eye(ax, y, z, d);
    if (y > -0.5 && y < 7 && z > 6.5 && ax < 2.5) d = nose(x, ax, y, z, d);
    if (y > -3.5 && y < 0.5 && z > 5.5 && ax < 3) d = mouth(ax, y, z, d);
    if (ax > 5 && y > -0.5 && y < 8.5 && z > -4.5 && z < 3) d = ear(ax, y, z, d);
  }
  return neck(y, x, z, d, bottom);
}

/** Scalp weight: the first head's hairline, and never on the ears. */
export function mannequinScalpWeight(x: number, y: number, z: number): number {
  const w = hairlineWeight(x, y, z);
  return w > 0 && mannequinEar(x, y, z) < EAR_MARGIN_CM ? 0 : w;
}

export function createMannequinHead(params: MannequinParams = {}): TriMesh {
  const h =
    params.cell !== undefined && Number.isFinite(params.cell)
      ? Math.min(1, Math.max(0.12, params.cell))
      : MANNEQUIN_PARAMS.cell;
  const bottom =
    params.neckBottom !== undefined && Number.isFinite(params.neckBottom)
      ? Math.min(-8, Math.max(-40, params.neckBottom))
      : MANNEQUIN_PARAMS.neckBottom;
  // the box holds the whole shape (the cut under the neck included): the mesh is closed
  const shape = (x: number, y: number, z: number): number => mannequinShape(x, y, z, bottom);
  const { pos, tris } = meshImplicit(
    shape,
    { x0: -9.9, y0: bottom - 0.6, z0: -12 },
    [19.8, 19 - bottom, 24.6],
    h,
    false,
  );
  const scalp = new Float32Array(pos.length / 3);
  for (let i = 0; i < scalp.length; i++) scalp[i] = mannequinScalpWeight(pos[i * 3]!, pos[i * 3 + 1]!, pos[i * 3 + 2]!);
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(tris), scalp };
}
