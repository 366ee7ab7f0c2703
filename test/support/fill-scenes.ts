// Hairstyles on the mannequin (defaultSurface('mannequin')) that fill has to get right (issue 21): a parting,
// one cut lock, the bob, long hair with a centre parting, ponytails and a mohawk. Locks are built
// as control curves directly (2 cm segments, kept off the head as drawn locks are), mirrored
// across x = 0 where the scene is symmetric.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { type Cluster, makeCluster } from '../../src/core/hair/cluster.ts';
import { resample, chainOutside } from '../../src/core/hair/curve.ts';
import type { FillSetting, Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { NEW_HEAD } from '../../src/core/hair/hairstyle.ts';
import { DEFAULT_MIRROR, mirrorEffect } from '../../src/core/hair/mirror.ts';
import { parseSessionLog } from '../../src/core/formats/session-log.ts';
import { replay, replaySession } from '../../src/core/open/replay.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import { trimAt } from '../../src/core/hair/trim.ts';
import { defaultSurface } from '../../src/core/surface/default-heads.ts';
import type { DistanceField } from '../../src/core/surface/distance-field.ts';
import type { Surface } from '../../src/core/surface/surface.ts';
import { FIXTURES } from './paths.ts';

export const head = () => defaultSurface('mannequin');

/** How far drawn locks lie off the head (the sketch's head shell). */
const SHELL_CM = 0.5;

const norm = (v: Vec3): Vec3 => {
  const l = Math.hypot(v[0], v[1], v[2]);
  return l > 1e-12 ? [v[0] / l, v[1] / l, v[2] / l] : [0, -1, 0];
};

/** A lock rooted on the head nearest guides[0], through the other guides, 2 cm segments, off the head. */
export function lockThrough(
  surface: Surface,
  field: DistanceField,
  id: number,
  guides: readonly Vec3[],
  extra: Partial<Cluster> = {},
): Cluster {
  const hit = surface.closestPoint(guides[0]!);
  const root = hit.point,
    n = hit.normal;
  const path: Vec3[] = [root, [root[0] + n[0], root[1] + n[1], root[2] + n[2]], ...guides.slice(1)];
  const points = chainOutside(resample(path), field, 2, SHELL_CM);
  return makeCluster({ id, points, rootNormal: n, seed: Math.imul(id, 2654435761) >>> 0, ...extra });
}

/**
 * A lock that leaves its root along `start` (tangent to the head), flows over the head towards
 * hanging straight down, and hangs to `endY`.
 */
export function flowLock(
  surface: Surface,
  field: DistanceField,
  id: number,
  at: Vec3,
  start: Vec3,
  endY: number,
  extra: Partial<Cluster> = {},
): Cluster {
  const hit = surface.closestPoint(at);
  const root = hit.point,
    nrm = hit.normal;
  const pts: Vec3[] = [root];
  const g = [0, 0, 0];
  let p = root;
  const s0 = norm(start);
  for (let k = 1; k < 60 && p[1] > endY; k++) {
    const t = Math.min(1, (k - 1) / 6);
    const fall = norm([s0[0] * (1 - t), s0[1] * (1 - t) - t, s0[2] * (1 - t)]);
    const d0 = field.gradient(p[0], p[1], p[2], g);
    const into = Math.min(0, fall[0] * g[0]! + fall[1] * g[1]! + fall[2] * g[2]!);
    const hug = d0 < 3 ? 1 : 0;
    const lift = k === 1 ? 0.6 : 0;
    const dir = norm([
      fall[0] - g[0]! * into * hug + nrm[0] * lift,
      fall[1] - g[1]! * into * hug + nrm[1] * lift,
      fall[2] - g[2]! * into * hug + nrm[2] * lift,
    ]);
    const q: Vec3 = [p[0] + 2 * dir[0], p[1] + 2 * dir[1], p[2] + 2 * dir[2]];
    pts.push(q);
    p = q;
  }
  const points = chainOutside(pts, field, 2, SHELL_CM);
  return makeCluster({ id, points, rootNormal: nrm, seed: Math.imul(id, 2654435761) >>> 0, ...extra });
}

/** The style with every cluster's mirror twin across x = 0 added (as mirror mode makes them). */
export function withMirror(style: Hairstyle): Hairstyle {
  return mirrorEffect({ ...style, clusters: [] }, style, DEFAULT_MIRROR, { mirrorClump: true });
}

const styleOf = (clusters: readonly Cluster[], fill: FillSetting): Hairstyle => ({
  surface: NEW_HEAD,
  clusters,
  nextId: Math.max(0, ...clusters.map((c) => c.id)) + 1,
  fill,
});

/** The cluster cut where its curve first goes below y (the cut tool's cut at that crossing). */
export function cutBelow(c: Cluster, y: number, field: DistanceField): Cluster {
  for (let k = 0; k + 1 < c.points.length; k++) {
    const a = c.points[k]!,
      b = c.points[k + 1]!;
    if (a[1] >= y && b[1] < y) return trimAt(c, { k, t: (a[1] - y) / (a[1] - b[1]) }, field);
  }
  return c;
}

export interface Scene {
  readonly name: string;
  readonly style: Hairstyle;
  /** Fill strands rooted above this and below... must end within 1 cm of it (a cut line), if any. */
  readonly cutY?: number;
}

/** (a) One lock from beside the crown over the right side, and its mirror twin over the left. */
export function partingScene(fill: FillSetting): Scene {
  const { surface, field } = head();
  const lock = lockThrough(surface, field, 1, [
    [1.2, 17, -1],
    [5, 15.8, -1],
    [8.2, 10, -1],
    [8.8, 3, -1],
    [8.6, -8, -1],
  ]);
  return { name: 'parting', style: withMirror(styleOf([lock], fill)) };
}

/** (b) One lock down the side of the head, cut at y = -4. */
export function cutLockScene(fill: FillSetting): Scene {
  const { surface, field } = head();
  const lock = lockThrough(surface, field, 1, [
    [-4, 15, 0],
    [-8, 9, 0],
    [-8.6, 0, 0],
    [-8.2, -14, 0],
  ]);
  return { name: 'cut lock', style: styleOf([cutBelow(lock, -4, field)], fill), cutY: -4 };
}

/** (c) The bob of e2e/tools-bob-plan.ts, as recorded (test/fixtures/bob.session.json), cut at the jaw. */
export function bobScene(fill: FillSetting): Scene {
  const log = parseSessionLog(readFileSync(resolve(FIXTURES, 'bob.session.json'), 'utf8'));
  const style = replaySession(log).committed;
  return { name: 'bob', style: { ...style, fill }, cutY: -4 };
}

/** (d) Long hair parted in the centre: 11 locks a side falling to the shoulders. */
export function longPartedScene(fill: FillSetting): Scene {
  const { surface, field } = head();
  const right: [Vec3, Vec3][] = [
    // along the parting, combed out sideways
    [
      [1.4, 16, 4],
      [1, -0.2, 0.3],
    ],
    [
      [1.4, 17, 0],
      [1, -0.3, 0],
    ],
    [
      [1.4, 16.2, -4],
      [1, -0.3, -0.3],
    ],
    // the side, further down
    [
      [4.5, 15, 3],
      [0.8, -0.6, 0.2],
    ],
    [
      [5, 15, -1],
      [0.8, -0.6, 0],
    ],
    [
      [4.5, 14, -5],
      [0.7, -0.6, -0.3],
    ],
    // the temple, above and behind the ear, the back and the nape
    [
      [6.3, 12, 4],
      [0.3, -1, 0.1],
    ],
    [
      [7.2, 8, -2],
      [0.1, -1, 0],
    ],
    [
      [6, 6, -6.5],
      [0.1, -1, -0.2],
    ],
    [
      [2.5, 12, -9],
      [0.3, -1, -0.2],
    ],
    [
      [2.8, 4, -8.5],
      [0, -1, -0.2],
    ],
  ];
  const locks = right.map(([at, dir], i) => flowLock(surface, field, i + 1, at, dir, -20));
  return { name: 'long parted', style: withMirror(styleOf(locks, fill)) };
}

/**
 * (e) The ponytail of e2e/tools-ponytail-plan.ts: the recorded session's pen events replayed on
 * the mannequin (four locks on the right gathered, pinned and combed).
 */
export function planPonytailScene(fill: FillSetting): Scene {
  const log = parseSessionLog(readFileSync(resolve(FIXTURES, 'ponytail.session.json'), 'utf8'));
  const style = replay(log, head()).committed;
  // the log's taps were placed for the first head's locks: one can miss on the mannequin, and
  // that lock is pinned where the plan's tap would have, its point nearest the other pins
  const pins = style.clusters.filter((c) => c.pins.length > 0).map((c) => c.points[c.pins[0]!]!);
  const mean: Vec3 = [0, 1, 2].map((k) => pins.reduce((a, p) => a + p[k]!, 0) / pins.length) as unknown as Vec3;
  const clusters = style.clusters.map((c) => {
    if (c.pins.length > 0) return c;
    let best = 1,
      bestD = Infinity;
    c.points.forEach((p, k) => {
      const e = Math.hypot(p[0] - mean[0], p[1] - mean[1], p[2] - mean[2]);
      if (k > 0 && e < bestD) {
        best = k;
        bestD = e;
      }
    });
    return makeCluster({ ...c, pins: [best] });
  });
  return { name: 'ponytail (plan)', style: { ...style, clusters, surface: NEW_HEAD, fill } };
}

/** (e') A full ponytail: locks over the whole scalp drawn to one point at the back, pinned there, a tail below. */
export function ponytailScene(fill: FillSetting): Scene {
  const { surface, field } = head();
  const band: Vec3 = [0, 9, -12.2];
  const roots: Vec3[] = [
    [1.5, 14, 6],
    [4.5, 13, 4.5],
    [1.5, 17, 1],
    [5.5, 14, 0],
    [7, 9, 1],
    [3, 16, -3],
    [6.5, 10, -4],
    [2.5, 12, -8.5],
    [5.5, 5, -7.5],
    [2, 3.5, -9],
  ];
  const locks = roots.map((at, i) => {
    const hit = surface.closestPoint(at);
    // over the head to the band: the middle guide pushed out so the path hugs the head
    const mid: Vec3 = [(at[0] + band[0]) / 2, (at[1] + band[1]) / 2, (at[2] + band[2]) / 2];
    const g = [0, 0, 0];
    const d = field.gradient(mid[0], mid[1], mid[2], g);
    const out: Vec3 = [
      mid[0] + g[0]! * (SHELL_CM - d),
      mid[1] + g[1]! * (SHELL_CM - d),
      mid[2] + g[2]! * (SHELL_CM - d),
    ];
    let c = lockThrough(surface, field, i + 1, [
      hit.point,
      out,
      band,
      [band[0], band[1] - 4, band[2] - 1.2],
      [0, -14, -11],
    ]);
    // pinned at the control point nearest the band
    let best = 1,
      bestD = Infinity;
    c.points.forEach((p, k) => {
      const e = Math.hypot(p[0] - band[0], p[1] - band[1], p[2] - band[2]);
      if (k > 0 && e < bestD) {
        best = k;
        bestD = e;
      }
    });
    c = makeCluster({ ...c, pins: [best] });
    return c;
  });
  return { name: 'ponytail', style: withMirror(styleOf(locks, fill)) };
}

/** (f) A mohawk: locks standing straight out of the head along the mid-line, forehead to nape, no mirror. */
export function mohawkScene(fill: FillSetting): Scene {
  const { surface, field } = head();
  const at: Vec3[] = [
    [0, 14, 6.5],
    [0, 16, 3.5],
    [0, 17, 0.5],
    [0, 16.6, -2.5],
    [0, 15.2, -5.5],
    [0, 12.8, -8],
    [0, 9.5, -9.8],
    [0, 6, -10],
  ];
  const locks = at.map((p, i) => {
    const hit = surface.closestPoint(p);
    const n = hit.normal;
    const r = hit.point;
    // 14 cm straight out, a little towards up
    const d = norm([n[0], n[1] + 0.3, n[2]]);
    const pts: Vec3[] = [];
    for (let k = 0; k <= 7; k++) pts.push([r[0] + 2 * k * d[0], r[1] + 2 * k * d[1], r[2] + 2 * k * d[2]]);
    return makeCluster({ id: i + 1, points: chainOutside(pts, field, 2, SHELL_CM), rootNormal: n });
  });
  return { name: 'mohawk', style: styleOf(locks, fill) };
}

export const allScenes = (fill: FillSetting): Scene[] => {
  const out = [
    partingScene(fill),
    cutLockScene(fill),
    bobScene(fill),
    longPartedScene(fill),
    ponytailScene(fill),
    mohawkScene(fill),
  ];
  out.splice(5, 0, planPonytailScene(fill));
  return out;
};
