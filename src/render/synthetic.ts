// Synthetic scenes for the render benchmark and the render tests: an ellipsoid head and strands
// that fall from its crown, built without the strand generator so the renderer can be measured
// and tested on its own (fixed, seeded, cheap to build for any strand count).
import type { TriMesh } from '../core/surface/mesh.ts';
import type { ClusterStrands } from '../core/strands/types.ts';
import type { Vec3 } from '../core/math/vec3.ts';
import { createRandom } from '../core/math/random.ts';

export const SYNTH_CENTRE: Vec3 = [0, 7, 0];
export const SYNTH_RADII: Vec3 = [7.5, 10, 9.5];

/** A UV-sphere ellipsoid standing in for a head; scalp weight 1 on the upper back part. */
export function ellipsoidHead(
  rings = 48,
  segments = 64,
  centre: Vec3 = SYNTH_CENTRE,
  radii: Vec3 = SYNTH_RADII,
): TriMesh {
  const nv = (rings + 1) * (segments + 1);
  const positions = new Float32Array(nv * 3);
  const scalp = new Float32Array(nv);
  let v = 0;
  for (let i = 0; i <= rings; i++) {
    const th = (i / rings) * Math.PI; // 0 at the top
    for (let j = 0; j <= segments; j++) {
      const ph = (j / segments) * Math.PI * 2;
      const dx = Math.sin(th) * Math.sin(ph),
        dy = Math.cos(th),
        dz = Math.sin(th) * Math.cos(ph);
      positions[v * 3] = centre[0] + radii[0] * dx;
      positions[v * 3 + 1] = centre[1] + radii[1] * dy;
      positions[v * 3 + 2] = centre[2] + radii[2] * dz;
      scalp[v] = dy > 0.25 - 0.45 * Math.min(0, dz) ? 1 : 0;
      v++;
    }
  }
  const indices = new Uint32Array(rings * segments * 6);
  let k = 0;
  for (let i = 0; i < rings; i++) {
    for (let j = 0; j < segments; j++) {
      const a = i * (segments + 1) + j,
        b = a + segments + 1;
      indices[k++] = a;
      indices[k++] = b;
      indices[k++] = a + 1;
      indices[k++] = a + 1;
      indices[k++] = b;
      indices[k++] = b + 1;
    }
  }
  return { positions, indices, scalp };
}

export interface SynthOptions {
  /** Control points per strand (2 cm apart). */
  readonly points?: number;
  readonly perCluster?: number;
  readonly seed?: number;
  readonly centre?: Vec3;
  readonly radii?: Vec3;
}

/** Moves p out of the ellipsoid (plus margin) along the ellipsoid's radial direction. */
function pushOut(p: number[], c: Vec3, r: Vec3, margin: number): void {
  const x = (p[0]! - c[0]) / (r[0] + margin),
    y = (p[1]! - c[1]) / (r[1] + margin),
    z = (p[2]! - c[2]) / (r[2] + margin);
  const d = Math.hypot(x, y, z);
  if (d < 1 && d > 1e-9) {
    p[0] = c[0] + (x / d) * (r[0] + margin);
    p[1] = c[1] + (y / d) * (r[1] + margin);
    p[2] = c[2] + (z / d) * (r[2] + margin);
  }
}

/**
 * `total` strands in clusters of `perCluster` (512 by default), rooted over the crown and falling
 * down the back and sides. Cluster ids start at 1.
 */
export function syntheticStrands(total: number, opts: SynthOptions = {}): ClusterStrands[] {
  const P = opts.points ?? 12;
  const per = opts.perCluster ?? 512;
  const c = opts.centre ?? SYNTH_CENTRE,
    r = opts.radii ?? SYNTH_RADII;
  const rnd = createRandom(opts.seed ?? 7);
  const out: ClusterStrands[] = [];
  const nClusters = Math.ceil(Math.max(0, total) / per);
  for (let ci = 0; ci < nClusters; ci++) {
    const n = Math.min(per, total - ci * per);
    // Cluster roots on a golden-angle spiral over the scalp (upper cap, not the face).
    const f = (ci + 0.5) / Math.max(1, nClusters);
    const th = Math.acos(1 - 1.15 * f); // polar angle from the top
    const ph = ci * 2.39996323;
    let dir: Vec3 = [Math.sin(th) * Math.sin(ph), Math.cos(th), Math.sin(th) * Math.cos(ph)];
    if (dir[2] > 0.2 && dir[1] < 0.8) dir = [dir[0], dir[1], -dir[2]]; // keep the face free
    const positions = new Float32Array(n * P * 3);
    const curve: number[][] = [];
    let p = [c[0] + r[0] * dir[0], c[1] + r[1] * dir[1], c[2] + r[2] * dir[2]];
    // Start along the surface, downhill and a little backwards (at the crown: backwards).
    const want = [0, -1, -0.35];
    const dn = want[0]! * dir[0] + want[1]! * dir[1] + want[2]! * dir[2];
    let g = [
      want[0]! - dn * dir[0] + 0.25 * dir[0],
      want[1]! - dn * dir[1] + 0.25 * dir[1],
      want[2]! - dn * dir[2] + 0.25 * dir[2],
    ];
    if (Math.hypot(g[0]!, g[1]!, g[2]!) < 0.3) g = [0, 0.1, -1];
    for (let k = 0; k < P; k++) {
      curve.push([p[0]!, p[1]!, p[2]!]);
      // Each step turns the direction towards -Y; points that would enter the head slide along it.
      if (k > 0) g = [g[0]! * 0.7, g[1]! * 0.7 - 0.3, g[2]! * 0.7 - 0.03];
      const gl = Math.hypot(g[0]!, g[1]!, g[2]!) || 1;
      g = [g[0]! / gl, g[1]! / gl, g[2]! / gl];
      const prev = p;
      p = [p[0]! + 2 * g[0]!, p[1]! + 2 * g[1]!, p[2]! + 2 * g[2]!];
      pushOut(p, c, r, 0.5);
      const dx = p[0]! - prev[0]!,
        dy = p[1]! - prev[1]!,
        dz = p[2]! - prev[2]!;
      const dl = Math.hypot(dx, dy, dz) || 1;
      p = [prev[0]! + (2 * dx) / dl, prev[1]! + (2 * dy) / dl, prev[2]! + (2 * dz) / dl];
      pushOut(p, c, r, 0.5);
      g = [dx / dl, dy / dl, dz / dl];
    }
    for (let s = 0; s < n; s++) {
      const a = rnd.next() * Math.PI * 2,
        rad = Math.sqrt(rnd.next());
      const ox = Math.cos(a) * rad,
        oz = Math.sin(a) * rad,
        oy = (rnd.next() - 0.5) * 0.6;
      const wob = rnd.next() * 6.28;
      for (let k = 0; k < P; k++) {
        const q = curve[k]!;
        const spread = 1 + 0.04 * k;
        const pt = [q[0]! + ox * spread + 0.15 * Math.sin(k + wob), q[1]! + oy * spread, q[2]! + oz * spread];
        if (k > 0) pushOut(pt, c, r, 0.15);
        positions.set(pt, (s * P + k) * 3);
      }
    }
    out.push({ clusterId: ci + 1, strandCount: n, pointsPerStrand: P, positions });
  }
  return out;
}
