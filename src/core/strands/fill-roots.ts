// Roots of the fill strands (issue 10, part 2): blue noise over the scalp, made once per surface.
// Dart throwing (a candidate is kept when no kept root lies within the disc radius) over points
// drawn by area and accepted by scalp weight, in two passes: the first at FILL_SPACING_CM gives
// the roots of the default density, the second at a radius 1/sqrt(2) smaller adds as many
// again for denser fill. Each root's rank says from which density on it grows: the first pass
// ranks [0, 0.5), the second [0.5, 1), so every density keeps an even spread.
import { createRandom } from '../math/random.ts';
import type { TriMesh } from '../surface/mesh.ts';
import { inSpatialOrder } from './fill-order.ts';
import type { FillRoots } from './fill-pool-roots.ts';

/** Disc radius of the first pass (cm): about 94,000 roots on the default head's scalp. */
export const FILL_SPACING_CM = 0.048;
/** Candidates drawn per root the pass aims at: more gives a fuller (closer to maximal) spread. */
const CANDIDATES_PER_ROOT = 3;
const SEED = 0x6f11;

export type { FillRoots };

const cache = new WeakMap<TriMesh, FillRoots>();

/** The fill roots of a mesh (its scalp weights, or everywhere without them), made once per mesh. */
export function fillRoots(mesh: TriMesh): FillRoots {
  let r = cache.get(mesh);
  if (!r) {
    r = makeFillRoots(mesh);
    cache.set(mesh, r);
  }
  return r;
}

interface Faces {
  readonly cdf: Float64Array;
  readonly total: number;
}

/** Cumulative area of the faces where some weight is above 0 (area times the largest weight). */
function faceTable(mesh: TriMesh): Faces {
  const P = mesh.positions,
    I = mesh.indices,
    W = mesh.scalp;
  const nt = I.length / 3;
  const cdf = new Float64Array(nt);
  let total = 0;
  for (let t = 0; t < nt; t++) {
    const a = I[3 * t]!,
      b = I[3 * t + 1]!,
      c = I[3 * t + 2]!;
    const wmax = W ? Math.max(W[a]!, W[b]!, W[c]!) : 1;
    if (wmax > 0) {
      const ux = P[3 * b]! - P[3 * a]!,
        uy = P[3 * b + 1]! - P[3 * a + 1]!,
        uz = P[3 * b + 2]! - P[3 * a + 2]!;
      const vx = P[3 * c]! - P[3 * a]!,
        vy = P[3 * c + 1]! - P[3 * a + 1]!,
        vz = P[3 * c + 2]! - P[3 * a + 2]!;
      const cx = uy * vz - uz * vy,
        cy = uz * vx - ux * vz,
        cz = ux * vy - uy * vx;
      total += 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz) * wmax;
    }
    cdf[t] = total;
  }
  return { cdf, total };
}

/** A spatial hash of kept roots: cells twice the first pass's radius, a chain of roots per cell. */
class RootGrid {
  private readonly keys: Int32Array;
  private readonly heads: Int32Array;
  private readonly mask: number;
  private readonly shift: number;
  next: Int32Array;
  constructor(
    private readonly cell: number,
    capacity: number,
  ) {
    let size = 1,
      bits = 0;
    while (size < capacity * 2) {
      size *= 2;
      bits++;
    }
    this.shift = 32 - bits;
    this.keys = new Int32Array(size).fill(-1);
    this.heads = new Int32Array(size).fill(-1);
    this.mask = size - 1;
    this.next = new Int32Array(capacity);
  }
  private slot(key: number, make: boolean): number {
    let h = Math.imul(key, 0x9e3779b1) >>> this.shift; // the product's high bits mix every bit of the key
    for (;;) {
      const k = this.keys[h]!;
      if (k === key) return h;
      if (k === -1) {
        if (!make) return -1;
        this.keys[h] = key;
        return h;
      }
      h = (h + 1) & this.mask;
    }
  }
  /** Cell key: 10 bits per axis (cells a span of 1024 apart share a key; the distance test tells them apart). */
  key(ix: number, iy: number, iz: number): number {
    return ((ix & 1023) << 20) | ((iy & 1023) << 10) | (iz & 1023);
  }
  add(i: number, x: number, y: number, z: number): void {
    const s = this.slot(
      this.key(Math.floor(x / this.cell), Math.floor(y / this.cell), Math.floor(z / this.cell)),
      true,
    );
    this.next[i] = this.heads[s]!;
    this.heads[s] = i;
  }
  /** Is any root closer than r to (x, y, z)? (r at most half the cell: the 2 x 2 x 2 nearest cells hold them all) */
  near(pos: Float64Array, x: number, y: number, z: number, r: number): boolean {
    const cx = Math.floor(x / this.cell - 0.5),
      cy = Math.floor(y / this.cell - 0.5),
      cz = Math.floor(z / this.cell - 0.5);
    const r2 = r * r;
    for (let dx = 0; dx <= 1; dx++)
      for (let dy = 0; dy <= 1; dy++)
        for (let dz = 0; dz <= 1; dz++) {
          const s = this.slot(this.key(cx + dx, cy + dy, cz + dz), false);
          if (s < 0) continue;
          for (let j = this.heads[s]!; j >= 0; j = this.next[j]!) {
            const ex = pos[3 * j]! - x,
              ey = pos[3 * j + 1]! - y,
              ez = pos[3 * j + 2]! - z;
            if (ex * ex + ey * ey + ez * ez < r2) return true;
          }
        }
    return false;
  }
}

function makeFillRoots(mesh: TriMesh): FillRoots {
  const faces = faceTable(mesh);
  const P = mesh.positions,
    I = mesh.indices,
    W = mesh.scalp;
  // roots one disc apart cover about 1 / (1.44 r^2) of area each when dart throwing stops short
  const aimA = Math.ceil(faces.total / (1.44 * FILL_SPACING_CM * FILL_SPACING_CM));
  const capacity = 2 * aimA + 16;
  let pos = new Float64Array(3 * capacity),
    nrm = new Float64Array(3 * capacity),
    rank = new Float64Array(capacity);
  const grid = new RootGrid(2 * FILL_SPACING_CM, capacity);
  const rng = createRandom(SEED);
  const u = new Float64Array(4096);
  let ui = u.length;
  const draw = (): number => {
    if (ui === u.length) {
      rng.fill(u);
      ui = 0;
    }
    return u[ui++]!;
  };
  let count = 0;
  const pass = (radius: number, candidates: number, rankLo: number): void => {
    for (let k = 0; k < candidates && count < capacity; k++) {
      // a face by area (binary search of the cumulative table), a uniform point in it
      const target = draw() * faces.total;
      let lo = 0,
        hi = faces.cdf.length - 1;
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (faces.cdf[mid]! < target) lo = mid + 1;
        else hi = mid;
      }
      let s = draw(),
        t = draw();
      if (s + t > 1) {
        s = 1 - s;
        t = 1 - t;
      }
      const a = I[3 * lo]!,
        b = I[3 * lo + 1]!,
        c = I[3 * lo + 2]!;
      const accept = draw();
      if (W) {
        const w = W[a]! * (1 - s - t) + W[b]! * s + W[c]! * t;
        const wmax = Math.max(W[a]!, W[b]!, W[c]!);
        if (!(accept * wmax < w)) continue;
      }
      const x = P[3 * a]! * (1 - s - t) + P[3 * b]! * s + P[3 * c]! * t;
      const y = P[3 * a + 1]! * (1 - s - t) + P[3 * b + 1]! * s + P[3 * c + 1]! * t;
      const z = P[3 * a + 2]! * (1 - s - t) + P[3 * b + 2]! * s + P[3 * c + 2]! * t;
      if (grid.near(pos, x, y, z, radius)) continue;
      pos[3 * count] = x;
      pos[3 * count + 1] = y;
      pos[3 * count + 2] = z;
      faceNormal(P, a, b, c, nrm, 3 * count);
      rank[count] = rankLo + 0.5 * draw();
      grid.add(count, x, y, z);
      count++;
    }
  };
  pass(FILL_SPACING_CM, CANDIDATES_PER_ROOT * aimA, 0);
  pass(FILL_SPACING_CM / Math.SQRT2, CANDIDATES_PER_ROOT * aimA, 0.5);
  pos = pos.slice(0, 3 * count);
  nrm = nrm.slice(0, 3 * count);
  rank = rank.slice(0, count);
  return inSpatialOrder({ count, positions: pos, normals: nrm, rank });
}

function faceNormal(P: Float32Array, a: number, b: number, c: number, out: Float64Array, o: number): void {
  const ux = P[3 * b]! - P[3 * a]!,
    uy = P[3 * b + 1]! - P[3 * a + 1]!,
    uz = P[3 * b + 2]! - P[3 * a + 2]!;
  const vx = P[3 * c]! - P[3 * a]!,
    vy = P[3 * c + 1]! - P[3 * a + 1]!,
    vz = P[3 * c + 2]! - P[3 * a + 2]!;
  let nx = uy * vz - uz * vy,
    ny = uz * vx - ux * vz,
    nz = ux * vy - uy * vx;
  const l = Math.sqrt(nx * nx + ny * ny + nz * nz);
  if (l > 1e-20) {
    nx /= l;
    ny /= l;
    nz /= l;
  } else {
    nx = 0;
    ny = 1;
    nz = 0;
  }
  out[o] = nx;
  out[o + 1] = ny;
  out[o + 2] = nz;
}
