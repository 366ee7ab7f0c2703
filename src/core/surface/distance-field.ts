import type { Vec3 } from '../math/vec3.ts';
import type { Surface } from './surface.ts';
import { buildPseudoNormals, featureId, sideOf, type PseudoNormals } from './pseudo-normals.ts';
import { closestOnTriangle } from './triangle.ts';
import { exactCbrt } from '../math/exact.ts';

/**
 * Signed distance to a surface (paper, Section 3, after [JS01]): negative inside. Used to put
 * strand roots on the scalp (p_new = p0 - d * gradient) and to keep points out of the head.
 */
export interface DistanceField {
  /** Signed distance in cm (negative inside the surface) at a world point, trilinear. */
  distance(x: number, y: number, z: number): number;
  /** Writes the unit gradient (pointing away from the surface) into out, returns the distance. */
  gradient(x: number, y: number, z: number, out: Float64Array | number[]): number;
  /**
   * The box the field is tabulated in, when it has one. The whole surface lies inside it, so a
   * point outside the box is outside the surface by at least its distance to the box.
   */
  readonly bounds?: { readonly min: Vec3; readonly max: Vec3 };
}

/** Bump on any change to the values buildDistanceField computes (the page caches the head's field). */
export const DISTANCE_FIELD_VERSION = 1;

/** A field's grid as plain data: what a worker needs to rebuild the field (transferable). */
export interface FieldGrid {
  readonly origin: Vec3;
  readonly cell: number;
  readonly dims: readonly [number, number, number];
  /** dims[0] * dims[1] * dims[2] signed distances, x fastest. */
  readonly values: Float32Array;
}

export interface DistanceFieldOptions {
  /** Grid cell size; default: from the mesh size and maxNodes. */
  readonly cell?: number;
  /** Upper bound on grid nodes (memory and build time). Default 1.5 million. */
  readonly maxNodes?: number;
  /** Margin around the mesh bounds, as a fraction of the bounds' diagonal. Default 0.15. */
  readonly pad?: number;
  /**
   * Exact arithmetic for the grid size and the pseudo-normals (math/exact.ts): the same field in
   * every engine. Loaded meshes of logs with meshMath 2; absent: Math.cbrt and Math.acos, as before.
   */
  readonly exactMath?: boolean;
}

/**
 * A signed distance field on a regular grid with trilinear lookup. Outside the grid it asks
 * `outside` (the exact closest-point query when built from a surface); without one it returns
 * the distance to the grid box, a lower bound that is enough to know the point is clear.
 */
export class GridDistanceField implements DistanceField {
  readonly grid: FieldGrid;
  readonly bounds: { readonly min: Vec3; readonly max: Vec3 };
  private readonly v: Float32Array;
  private readonly ox: number;
  private readonly oy: number;
  private readonly oz: number;
  private readonly inv: number;
  private readonly nx: number;
  private readonly ny: number;
  private readonly nz: number;
  private readonly outside:
    | ((x: number, y: number, z: number, grad: Float64Array | number[] | null) => number)
    | undefined;

  constructor(
    grid: FieldGrid,
    outside?: (x: number, y: number, z: number, grad: Float64Array | number[] | null) => number,
  ) {
    this.grid = grid;
    this.v = grid.values;
    [this.ox, this.oy, this.oz] = grid.origin;
    [this.nx, this.ny, this.nz] = grid.dims;
    this.inv = 1 / grid.cell;
    const h = grid.cell;
    this.bounds = {
      min: [this.ox, this.oy, this.oz],
      max: [this.ox + (this.nx - 1) * h, this.oy + (this.ny - 1) * h, this.oz + (this.nz - 1) * h],
    };
    this.outside = outside;
  }

  distance(x: number, y: number, z: number): number {
    const fx = (x - this.ox) * this.inv,
      fy = (y - this.oy) * this.inv,
      fz = (z - this.oz) * this.inv;
    const nx = this.nx,
      ny = this.ny;
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx <= nx - 1 && fy <= ny - 1 && fz <= this.nz - 1))
      return this.far(x, y, z, null);
    const i = Math.min(Math.floor(fx), nx - 2),
      j = Math.min(Math.floor(fy), ny - 2),
      k = Math.min(Math.floor(fz), this.nz - 2);
    const tx = fx - i,
      ty = fy - j,
      tz = fz - k;
    const v = this.v,
      sy = nx,
      sz = nx * ny;
    const o = i + sy * j + sz * k;
    const c00 = v[o]! + (v[o + 1]! - v[o]!) * tx;
    const c10 = v[o + sy]! + (v[o + sy + 1]! - v[o + sy]!) * tx;
    const c01 = v[o + sz]! + (v[o + sz + 1]! - v[o + sz]!) * tx;
    const c11 = v[o + sz + sy]! + (v[o + sz + sy + 1]! - v[o + sz + sy]!) * tx;
    const c0 = c00 + (c10 - c00) * ty,
      c1 = c01 + (c11 - c01) * ty;
    return c0 + (c1 - c0) * tz;
  }

  gradient(x: number, y: number, z: number, out: Float64Array | number[]): number {
    const fx = (x - this.ox) * this.inv,
      fy = (y - this.oy) * this.inv,
      fz = (z - this.oz) * this.inv;
    const nx = this.nx,
      ny = this.ny;
    if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx <= nx - 1 && fy <= ny - 1 && fz <= this.nz - 1))
      return this.far(x, y, z, out);
    const i = Math.min(Math.floor(fx), nx - 2),
      j = Math.min(Math.floor(fy), ny - 2),
      k = Math.min(Math.floor(fz), this.nz - 2);
    const tx = fx - i,
      ty = fy - j,
      tz = fz - k;
    const v = this.v,
      sy = nx,
      sz = nx * ny;
    const o = i + sy * j + sz * k;
    const v000 = v[o]!,
      v100 = v[o + 1]!,
      v010 = v[o + sy]!,
      v110 = v[o + sy + 1]!;
    const v001 = v[o + sz]!,
      v101 = v[o + sz + 1]!,
      v011 = v[o + sz + sy]!,
      v111 = v[o + sz + sy + 1]!;
    // derivative of the trilinear interpolant
    const ux = 1 - tx,
      uy = 1 - ty,
      uz = 1 - tz;
    let gx = (v100 - v000) * uy * uz + (v110 - v010) * ty * uz + (v101 - v001) * uy * tz + (v111 - v011) * ty * tz;
    let gy = (v010 - v000) * ux * uz + (v110 - v100) * tx * uz + (v011 - v001) * ux * tz + (v111 - v101) * tx * tz;
    let gz = (v001 - v000) * ux * uy + (v101 - v100) * tx * uy + (v011 - v010) * ux * ty + (v111 - v110) * tx * ty;
    const l = Math.sqrt(gx * gx + gy * gy + gz * gz);
    if (l > 1e-12) {
      gx /= l;
      gy /= l;
      gz /= l;
    } else {
      gx = 0;
      gy = 1;
      gz = 0;
    }
    out[0] = gx;
    out[1] = gy;
    out[2] = gz;
    const c00 = v000 + (v100 - v000) * tx,
      c10 = v010 + (v110 - v010) * tx;
    const c01 = v001 + (v101 - v001) * tx,
      c11 = v011 + (v111 - v011) * tx;
    const c0 = c00 + (c10 - c00) * ty,
      c1 = c01 + (c11 - c01) * ty;
    return c0 + (c1 - c0) * tz;
  }

  private far(x: number, y: number, z: number, grad: Float64Array | number[] | null): number {
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
      if (grad) {
        grad[0] = 0;
        grad[1] = 1;
        grad[2] = 0;
      }
      return Infinity;
    }
    if (this.outside) return this.outside(x, y, z, grad);
    // distance to the box: the surface is inside it
    const { min, max } = this.bounds;
    const dx = x < min[0] ? x - min[0] : x > max[0] ? x - max[0] : 0;
    const dy = y < min[1] ? y - min[1] : y > max[1] ? y - max[1] : 0;
    const dz = z < min[2] ? z - min[2] : z > max[2] ? z - max[2] : 0;
    const d = Math.sqrt(dx * dx + dy * dy + dz * dz);
    if (grad) {
      if (d > 0) {
        grad[0] = dx / d;
        grad[1] = dy / d;
        grad[2] = dz / d;
      } else {
        grad[0] = 0;
        grad[1] = 1;
        grad[2] = 0;
      }
    }
    return d;
  }
}

/** Exact signed distance by closest-point query (BVH) and the pseudo-normal of the closest feature. */
export function exactSignedDistance(
  surface: Surface,
  pn: PseudoNormals,
  x: number,
  y: number,
  z: number,
  grad: Float64Array | number[] | null,
): number {
  const hit = surface.closestPoint([x, y, z]);
  const P = surface.mesh.positions,
    I = surface.mesh.indices;
  const t = hit.faceIndex,
    a = I[t * 3]! * 3,
    b = I[t * 3 + 1]! * 3,
    c = I[t * 3 + 2]! * 3;
  const out = new Float64Array(5);
  closestOnTriangle(
    x,
    y,
    z,
    P[a]!,
    P[a + 1]!,
    P[a + 2]!,
    P[b]!,
    P[b + 1]!,
    P[b + 2]!,
    P[c]!,
    P[c + 1]!,
    P[c + 2]!,
    out,
  );
  const d2 = out[4]!;
  const s = sideOf(pn, featureId(pn, t, out[3]!), x, y, z, out[0]!, out[1]!, out[2]!);
  const d = Math.sqrt(d2);
  if (grad) {
    if (d > 1e-12) {
      grad[0] = ((x - out[0]!) / d) * s;
      grad[1] = ((y - out[1]!) / d) * s;
      grad[2] = ((z - out[2]!) / d) * s;
    } else {
      const n = surface.faceNormal(t);
      grad[0] = n[0];
      grad[1] = n[1];
      grad[2] = n[2];
    }
  }
  return d * s;
}

/**
 * Builds the signed distance field of a surface. Exact distances (closest point on each nearby
 * triangle) in a narrow band around the surface, then closest points are carried outward by two
 * raster sweeps over the 26-neighbourhood; the sign comes from the angle-weighted pseudo-normal
 * of the closest feature, with points whose closest feature is a hole's rim counted outside.
 * The grid is sized from the mesh bounds, so any unit works; its node count is capped.
 */
export function buildDistanceField(surface: Surface, opts: DistanceFieldOptions = {}): GridDistanceField {
  const mesh = surface.mesh;
  const P = mesh.positions,
    I = mesh.indices;
  const pn = buildPseudoNormals(mesh, opts.exactMath === true);
  const cbrt = opts.exactMath ? exactCbrt : Math.cbrt;
  let mnx = Infinity,
    mny = Infinity,
    mnz = Infinity,
    mxx = -Infinity,
    mxy = -Infinity,
    mxz = -Infinity;
  for (let i = 0; i < P.length; i += 3) {
    const x = P[i]!,
      y = P[i + 1]!,
      z = P[i + 2]!;
    if (x < mnx) mnx = x;
    if (x > mxx) mxx = x;
    if (y < mny) mny = y;
    if (y > mxy) mxy = y;
    if (z < mnz) mnz = z;
    if (z > mxz) mxz = z;
  }
  const diag = Math.max(Math.sqrt((mxx - mnx) ** 2 + (mxy - mny) ** 2 + (mxz - mnz) ** 2), 1e-6);
  const pad = diag * (opts.pad ?? 0.15);
  const maxNodes = Math.max(1000, opts.maxNodes ?? 1_500_000);
  const sx = mxx - mnx + 2 * pad,
    sy = mxy - mny + 2 * pad,
    sz = mxz - mnz + 2 * pad;
  let h = opts.cell !== undefined && opts.cell > 0 ? opts.cell : Math.max(diag / 200, cbrt((sx * sy * sz) / maxNodes));
  // honour the cap also for a requested cell size
  while ((Math.ceil(sx / h) + 1) * (Math.ceil(sy / h) + 1) * (Math.ceil(sz / h) + 1) > maxNodes) h *= 1.05;
  const nx = Math.ceil(sx / h) + 1,
    ny = Math.ceil(sy / h) + 1,
    nz = Math.ceil(sz / h) + 1;
  const x0 = mnx - pad,
    y0 = mny - pad,
    z0 = mnz - pad;
  const N = nx * ny * nz,
    sxy = nx * ny;

  const best = new Float64Array(N).fill(1e30); // squared distance (below the unknown points' 1e36)
  // closest point; far away until known, so unknown neighbours never win a comparison
  const cq = new Float32Array(N * 3).fill(1e18);
  const feat = new Int32Array(N).fill(-1); // feature id of the closest point
  const tmp = new Float64Array(5);

  // 1. narrow band: every node within ~1.5 cells of a triangle gets its exact distance to it
  const band = 1.5 * h;
  const F = I.length / 3;
  for (let t = 0; t < F; t++) {
    const a = I[t * 3]! * 3,
      b = I[t * 3 + 1]! * 3,
      c = I[t * 3 + 2]! * 3;
    const ax = P[a]!,
      ay = P[a + 1]!,
      az = P[a + 2]!;
    const bx = P[b]!,
      by = P[b + 1]!,
      bz = P[b + 2]!;
    const cx = P[c]!,
      cy = P[c + 1]!,
      cz = P[c + 2]!;
    const i0 = Math.max(0, Math.ceil((Math.min(ax, bx, cx) - band - x0) / h));
    const i1 = Math.min(nx - 1, Math.floor((Math.max(ax, bx, cx) + band - x0) / h));
    const j0 = Math.max(0, Math.ceil((Math.min(ay, by, cy) - band - y0) / h));
    const j1 = Math.min(ny - 1, Math.floor((Math.max(ay, by, cy) + band - y0) / h));
    const k0 = Math.max(0, Math.ceil((Math.min(az, bz, cz) - band - z0) / h));
    const k1 = Math.min(nz - 1, Math.floor((Math.max(az, bz, cz) + band - z0) / h));
    // nodes further than the band from the triangle's plane are further from the triangle too
    let tnx = (by - ay) * (cz - az) - (bz - az) * (cy - ay);
    let tny = (bz - az) * (cx - ax) - (bx - ax) * (cz - az);
    let tnz = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    const tl = Math.sqrt(tnx * tnx + tny * tny + tnz * tnz);
    tnx /= tl;
    tny /= tl;
    tnz /= tl;
    const toff = tnx * ax + tny * ay + tnz * az;
    for (let k = k0; k <= k1; k++) {
      const pz = z0 + k * h;
      for (let j = j0; j <= j1; j++) {
        const py = y0 + j * h;
        const partial = tny * py + tnz * pz - toff;
        let n = i0 + nx * j + sxy * k;
        for (let i = i0; i <= i1; i++, n++) {
          const px = x0 + i * h;
          const pd = partial + tnx * px;
          if (pd > band || pd < -band) continue;
          closestOnTriangle(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz, tmp);
          const d2 = tmp[4]!;
          if (d2 < best[n]!) {
            best[n] = d2;
            cq[n * 3] = tmp[0]!;
            cq[n * 3 + 1] = tmp[1]!;
            cq[n * 3 + 2] = tmp[2]!;
            feat[n] = featureId(pn, t, tmp[3]!);
          }
        }
      }
    }
  }

  // 2. carry closest points outward: a forward and a backward raster sweep, each looking at the
  // 13 neighbours already visited in its order
  const offs: number[][] = [];
  for (let dk = -1; dk <= 1; dk++)
    for (let dj = -1; dj <= 1; dj++)
      for (let di = -1; di <= 1; di++)
        if (dk < 0 || (dk === 0 && dj < 0) || (dk === 0 && dj === 0 && di < 0)) offs.push([di, dj, dk]);
  const exact2 = band * band;
  const sweep = (dir: 1 | -1): void => {
    const list = offs.map(([di, dj, dk]) => [di! * dir, dj! * dir, dk! * dir] as const);
    const lin = Int32Array.from(list.map(([di, dj, dk]) => di + nx * dj + sxy * dk));
    const ldi = Int8Array.from(list.map((o) => o[0])),
      ldj = Int8Array.from(list.map((o) => o[1])),
      ldk = Int8Array.from(list.map((o) => o[2]));
    const kStart = dir > 0 ? 0 : nz - 1,
      jStart = dir > 0 ? 0 : ny - 1,
      iStart = dir > 0 ? 0 : nx - 1;
    for (let k = kStart; k >= 0 && k < nz; k += dir) {
      const pz = z0 + k * h;
      const kIn = k > 0 && k < nz - 1;
      for (let j = jStart; j >= 0 && j < ny; j += dir) {
        const py = y0 + j * h;
        const jIn = j > 0 && j < ny - 1;
        for (let i = iStart; i >= 0 && i < nx; i += dir) {
          const n = i + nx * j + sxy * k;
          if (best[n]! <= exact2) continue; // in the band: already exact
          const px = x0 + i * h;
          const inner = kIn && jIn && i > 0 && i < nx - 1;
          let bd = best[n]!,
            bn = -1;
          for (let m = 0; m < 13; m++) {
            if (!inner) {
              const ii = i + ldi[m]!,
                jj = j + ldj[m]!,
                kk = k + ldk[m]!;
              if (ii < 0 || jj < 0 || kk < 0 || ii >= nx || jj >= ny || kk >= nz) continue;
            }
            const o = n + lin[m]!;
            const dx = px - cq[o * 3]!,
              dy = py - cq[o * 3 + 1]!,
              dz = pz - cq[o * 3 + 2]!;
            const d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < bd) {
              bd = d2;
              bn = o;
            }
          }
          if (bn >= 0) {
            best[n] = bd;
            cq[n * 3] = cq[bn * 3]!;
            cq[n * 3 + 1] = cq[bn * 3 + 1]!;
            cq[n * 3 + 2] = cq[bn * 3 + 2]!;
            feat[n] = feat[bn]!;
          }
        }
      }
    }
  };
  sweep(1);
  sweep(-1);

  // 3. signed values
  const values = new Float32Array(N);
  for (let k = 0, n = 0; k < nz; k++) {
    const pz = z0 + k * h;
    for (let j = 0; j < ny; j++) {
      const py = y0 + j * h;
      for (let i = 0; i < nx; i++, n++) {
        const d = Math.sqrt(best[n]!);
        values[n] = d * sideOf(pn, feat[n]!, x0 + i * h, py, pz, cq[n * 3]!, cq[n * 3 + 1]!, cq[n * 3 + 2]!);
      }
    }
  }
  const grid: FieldGrid = { origin: [x0, y0, z0], cell: h, dims: [nx, ny, nz], values };
  return new GridDistanceField(grid, (x, y, z, g) => exactSignedDistance(surface, pn, x, y, z, g));
}
