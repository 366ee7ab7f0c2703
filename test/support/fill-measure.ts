// Per-strand measures of a fill (issue 21): every strand's longest segment, how deep it goes
// into the head by the distance field, where it ends, how far it rises, and which pins it passes.
import { createHash } from 'node:crypto';
import { scalpCoverage } from './fill-coverage.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import type { FillGroup } from '../../src/core/strands/fill.ts';
import { generateClusterStrands } from '../../src/core/strands/generate.ts';
import type { DistanceField } from '../../src/core/surface/distance-field.ts';
import type { TriMesh } from '../../src/core/surface/mesh.ts';

export interface StrandStats {
  readonly root: readonly [number, number, number];
  /** Longest segment (cm). */
  readonly maxSeg: number;
  /** Deepest point inside the head (cm, 0 when none is inside), by the field, roots included. */
  readonly depth: number;
  /** Lowest y of any point. */
  readonly lowY: number;
  /** Largest height above the root along the root's outward normal (estimated from the field's gradient). */
  readonly rise: number;
  /** Polyline length. */
  readonly length: number;
  /** Group and strand index. */
  readonly group: number;
  readonly index: number;
}

const g = new Float64Array(3);

export function strandStats(fill: ReadonlyMap<number, FillGroup>, field: DistanceField): StrandStats[] {
  const out: StrandStats[] = [];
  for (const grp of fill.values()) {
    const n = grp.pointsPerStrand,
      P = grp.positions;
    for (let s = 0; s < grp.strandCount; s++) {
      const o = s * n * 3;
      const rx = P[o]!,
        ry = P[o + 1]!,
        rz = P[o + 2]!;
      field.gradient(rx, ry, rz, g);
      const nx = g[0]!,
        ny = g[1]!,
        nz = g[2]!;
      let maxSeg = 0,
        depth = 0,
        lowY = ry,
        rise = 0,
        length = 0;
      for (let k = 0; k < n; k++) {
        const x = P[o + 3 * k]!,
          y = P[o + 3 * k + 1]!,
          z = P[o + 3 * k + 2]!;
        const d = field.distance(x, y, z);
        if (-d > depth) depth = -d;
        if (y < lowY) lowY = y;
        rise = Math.max(rise, (x - rx) * nx + (y - ry) * ny + (z - rz) * nz);
        if (k > 0) {
          const l = Math.hypot(x - P[o + 3 * k - 3]!, y - P[o + 3 * k - 2]!, z - P[o + 3 * k - 1]!);
          length += l;
          if (l > maxSeg) maxSeg = l;
        }
      }
      out.push({ root: [rx, ry, rz], maxSeg, depth, lowY, rise, length, group: grp.clusterId, index: s });
    }
  }
  return out;
}

/** Closest distance from point q to any point or segment of strand s of a group. */
export function strandDistance(grp: FillGroup, s: number, q: readonly [number, number, number]): number {
  const n = grp.pointsPerStrand,
    P = grp.positions,
    o = s * n * 3;
  let best = Infinity;
  for (let k = 0; k + 1 < n; k++) {
    const ax = P[o + 3 * k]!,
      ay = P[o + 3 * k + 1]!,
      az = P[o + 3 * k + 2]!;
    const ex = P[o + 3 * k + 3]! - ax,
      ey = P[o + 3 * k + 4]! - ay,
      ez = P[o + 3 * k + 5]! - az;
    const l2 = ex * ex + ey * ey + ez * ez;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((q[0] - ax) * ex + (q[1] - ay) * ey + (q[2] - az) * ez) / l2)) : 0;
    best = Math.min(best, Math.hypot(ax + ex * t - q[0], ay + ey * t - q[1], az + ez * t - q[2]));
  }
  if (n === 1) best = Math.hypot(P[o]! - q[0], P[o + 1]! - q[1], P[o + 2]! - q[2]);
  return best;
}

export interface PinCheck {
  /** Fill strands rooted within `near` cm of a pinned lock's root. */
  readonly near: number;
  /** Of those, how many pass within `within` cm of the (first) pin of the nearest such lock. */
  readonly through: number;
}

export function pinCheck(style: Hairstyle, fill: ReadonlyMap<number, FillGroup>, near = 3, within = 1.5): PinCheck {
  const pinned = style.clusters.filter((c) => c.pins.length > 0);
  let count = 0,
    ok = 0;
  for (const grp of fill.values()) {
    const n = grp.pointsPerStrand;
    for (let s = 0; s < grp.strandCount; s++) {
      const o = s * n * 3;
      const r = [grp.positions[o]!, grp.positions[o + 1]!, grp.positions[o + 2]!] as const;
      let lock = null,
        best = near;
      for (const c of pinned) {
        const p = c.points[0]!;
        const d = Math.hypot(p[0] - r[0], p[1] - r[1], p[2] - r[2]);
        if (d < best) {
          best = d;
          lock = c;
        }
      }
      if (!lock) continue;
      count++;
      if (strandDistance(grp, s, lock.points[lock.pins[0]!]!) < within) ok++;
    }
  }
  return { near: count, through: ok };
}

/** The summary printed per scene: counts of strands breaking each rule. */
export function summary(
  style: Hairstyle,
  fill: ReadonlyMap<number, FillGroup>,
  field: DistanceField,
  cutY?: number,
): Record<string, number> {
  const st = strandStats(fill, field);
  const r: Record<string, number> = {
    strands: st.length,
    points: [...fill.values()].reduce((a, x) => a + x.strandCount * x.pointsPerStrand, 0),
    segOver2_5: st.filter((s) => s.maxSeg > 2.5).length,
    maxSeg: Math.max(0, ...st.map((s) => s.maxSeg)),
    inside0_1: st.filter((s) => s.depth > 0.1).length,
    maxDepth: Math.max(0, ...st.map((s) => s.depth)),
    medianLength: st.map((s) => s.length).sort((a, b) => a - b)[st.length >> 1] ?? 0,
  };
  if (cutY !== undefined) {
    const above = st.filter((s) => s.root[1] > cutY - 1);
    r.belowCut1 = above.filter((s) => s.lowY < cutY - 1).length;
    r.lowestY = Math.min(...above.map((s) => s.lowY));
  }
  if (style.clusters.some((c) => c.pins.length > 0)) {
    const p = pinCheck(style, fill);
    r.nearPin = p.near;
    r.missPin = p.near - p.through;
  }
  return r;
}

/** Mohawk: strands rising `rise` cm or more, and the farthest of their roots from x = 0. */
export function crest(fill: ReadonlyMap<number, FillGroup>, field: DistanceField, rise = 8) {
  const tall = strandStats(fill, field).filter((s) => s.rise >= rise);
  return {
    tall: tall.length,
    offMid3: tall.filter((s) => Math.abs(s.root[0]) > 3).length,
    maxX: Math.max(0, ...tall.map((s) => Math.abs(s.root[0]))),
  };
}

/** A digest of a fill's bytes: every group in id order, its point count, positions and colours. */
export function fillDigest(fill: ReadonlyMap<number, FillGroup>): string {
  const h = createHash('sha256');
  for (const [id, g] of [...fill.entries()].sort((a, b) => a[0] - b[0])) {
    h.update(`${id}:${g.strandCount}:${g.pointsPerStrand};`);
    h.update(new Uint8Array(g.positions.buffer, g.positions.byteOffset, g.positions.byteLength));
    h.update(new Uint8Array(g.colours.buffer, g.colours.byteOffset, g.colours.byteLength));
  }
  return h.digest('hex');
}

/**
 * Share of `samples` scalp points (weight >= 0.5, spread by area) at or above `minY` with the root
 * of a cluster strand or of a fill strand at least `minLength` cm long within `within` cm: the
 * scalp that shows no hair, not just no root.
 */
export function visibleCoverage(
  mesh: TriMesh,
  style: Hairstyle,
  fill: ReadonlyMap<number, FillGroup>,
  field: DistanceField,
  minY: number,
  minLength = 1,
  samples = 2000,
  within = 0.3,
): number {
  const roots: number[] = [];
  for (const s of strandStats(fill, field)) if (s.length >= minLength) roots.push(...s.root);
  for (const c of style.clusters) {
    const cs = generateClusterStrands(c, field);
    for (let s = 0; s < cs.strandCount; s++) {
      const o = s * cs.pointsPerStrand * 3;
      roots.push(cs.positions[o]!, cs.positions[o + 1]!, cs.positions[o + 2]!);
    }
  }
  return scalpCoverage(mesh, roots, samples, within, 11, minY);
}
