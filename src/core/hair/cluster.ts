import type { Vec3 } from '../math/vec3.ts';
import { isFiniteVec } from '../math/vec3.ts';
import { CLUSTER_RADIUS_CM, DEFAULT_DENSITY, MAX_CONTROL_POINTS, MAX_STRANDS } from './constants.ts';

/** Linear RGB in [0, 1]. */
export type Colour = readonly [number, number, number];

/**
 * A hair cluster (paper, Section 3): a control curve through `points` (Catmull-Rom, equal 2 cm
 * polyline segments), rooted on the surface at points[0], with the generalized cylinder of
 * `radius` around it. A Cluster is an immutable value: tools return new clusters, so
 * "what changed" is "which objects are no longer the same" (history and GPU upload rely on it).
 */
export interface Cluster {
  /** Stable identity across edits of the same cluster (GPU buffers, picking, pins). */
  readonly id: number;
  /** Control points; points[0] is the root on the surface. At least 2 points. */
  readonly points: readonly Vec3[];
  /** Twist in degrees per control point; twist[0] (the root) is always 0. Same length as points. */
  readonly twist: readonly number[];
  /** Cylinder radius in cm (1 cm in the paper). */
  readonly radius: number;
  /** 0 = no strands, 1 = MAX_STRANDS strands. */
  readonly density: number;
  /** 0 = strands parallel to the control curve, 1 = highest shape variance. */
  readonly frizz: number;
  readonly colour: Colour;
  /** Indices of pinned control points (sorted, unique, never 0: the root is always fixed). */
  readonly pins: readonly number[];
  /** Outward surface normal at the root (strand roots are spread in the plane it defines). */
  readonly rootNormal: Vec3;
  /** Seed of this cluster's strands (uint32). */
  readonly seed: number;
  /**
   * How far the strands gather toward the control curve toward the tip, 0..1 (a lock). Absent
   * means 0: only set when above 0, so clusters, files and logs from before it stay byte for byte.
   */
  readonly clump?: number;
  /**
   * Each strand's length after strand cuts (issue 11), in strand order (the order generation
   * grows them: the first strands stay when density changes), as the fraction of the control
   * curve it covers, 0..1. Strands past the end of the list, and every strand when it is absent
   * (clusters, files and logs from before it), are full length. Only set when one is below 1.
   */
  readonly strandLengths?: readonly number[];
}

/**
 * How each field of a cluster goes across the mirror (hair/mirror.ts): `twin` for the mirror image
 * of a new cluster, `change` for a change to a cluster carried to its partner. 'reflect' (points
 * across the plane), 'reflect-direction', 'negate' (twist: a reflection reverses handedness),
 * 'copy', 'lengths' (strand cuts, their edge mirrored), 'new' (a twin's own seed) or 'keep' (the
 * partner keeps its own). `withPoints`: carried whenever the points change too (their indices
 * follow the points); `onlyWith`: carried only with that behaviour of the session's profile.
 * Every field is listed, so a new field cannot be added without saying how it mirrors.
 */
export const CLUSTER_FIELDS: {
  readonly [K in Exclude<keyof Cluster, 'id'>]-?: {
    readonly twin: 'reflect' | 'reflect-direction' | 'negate' | 'copy' | 'lengths' | 'new';
    readonly change: 'reflect' | 'negate' | 'copy' | 'lengths' | 'keep';
    readonly withPoints?: true;
    readonly onlyWith?: 'mirrorClump';
  };
} = {
  points: { twin: 'reflect', change: 'reflect' },
  twist: { twin: 'negate', change: 'negate', withPoints: true },
  radius: { twin: 'copy', change: 'copy' },
  density: { twin: 'copy', change: 'copy' },
  frizz: { twin: 'copy', change: 'copy' },
  colour: { twin: 'copy', change: 'copy' },
  pins: { twin: 'copy', change: 'copy', withPoints: true },
  rootNormal: { twin: 'reflect-direction', change: 'keep' },
  seed: { twin: 'new', change: 'keep' },
  clump: { twin: 'copy', change: 'copy', onlyWith: 'mirrorClump' },
  strandLengths: { twin: 'lengths', change: 'lengths' },
};

/** v limited to [lo, hi]; NaN gives lo, infinities give the nearer end. */
export const clamp = (v: number, lo: number, hi: number): number =>
  Number.isNaN(v) ? lo : Math.min(hi, Math.max(lo, v));

/** Radius range accepted for a cluster (cm); the paper uses 1. */
export const MIN_RADIUS_CM = 0.1;
export const MAX_RADIUS_CM = 5;
/** Twist range per control point (degrees): ten turns either way. */
export const MAX_TWIST_DEG = 3600;

export const DEFAULT_COLOUR: Colour = [0.16, 0.1, 0.06];

export type ClusterInput = Partial<Omit<Cluster, 'points' | 'id'>> & {
  readonly id: number;
  readonly points: readonly Vec3[];
};

/**
 * Builds a valid cluster: clamps parameters into range, fills defaults, pads/truncates twist,
 * cleans pins. Throws on geometry that cannot be repaired (NaN points, fewer than 2 points),
 * so a bad value never gets into a hairstyle.
 */
export function makeCluster(input: ClusterInput): Cluster {
  if (!Number.isInteger(input.id)) throw new Error(`cluster id must be an integer, got ${input.id}`);
  const pts = input.points.slice(0, MAX_CONTROL_POINTS);
  if (pts.length < 2) throw new Error(`cluster ${input.id}: needs at least 2 control points, got ${pts.length}`);
  for (const p of pts) {
    if (!isFiniteVec(p)) throw new Error(`cluster ${input.id}: control point is not finite (${p.join(', ')})`);
  }
  const n = pts.length;
  const twist: number[] = new Array(n).fill(0);
  if (input.twist)
    for (let i = 1; i < n && i < input.twist.length; i++) {
      const t = input.twist[i]!;
      twist[i] = Number.isFinite(t) ? clamp(t, -MAX_TWIST_DEG, MAX_TWIST_DEG) : 0;
    }
  const pins = [...new Set(input.pins ?? [])]
    .filter((i) => Number.isInteger(i) && i > 0 && i < n)
    .sort((a, b) => a - b);
  const colour = [0, 1, 2].map((i) => clamp((input.colour ?? DEFAULT_COLOUR)[i] ?? 0, 0, 1)) as unknown as Colour;
  return {
    id: input.id,
    points: pts.map((p) => [p[0], p[1], p[2]] as Vec3),
    twist,
    radius:
      input.radius !== undefined && Number.isFinite(input.radius) && input.radius > 0
        ? clamp(input.radius, MIN_RADIUS_CM, MAX_RADIUS_CM)
        : CLUSTER_RADIUS_CM,
    density: input.density === undefined || Number.isNaN(input.density) ? DEFAULT_DENSITY : clamp(input.density, 0, 1),
    frizz: input.frizz === undefined || Number.isNaN(input.frizz) ? 0 : clamp(input.frizz, 0, 1),
    colour,
    pins,
    rootNormal: unitOr(input.rootNormal, [0, 1, 0]),
    seed: Number.isFinite(input.seed) ? input.seed! >>> 0 : Math.imul(input.id, 2654435761) >>> 0,
    ...clumpField(input.clump),
    ...strandLengthsField(input.strandLengths),
  };
}

/** `{ strandLengths }` when a strand is shorter than full, each clamped to 0..1, else nothing. */
export function strandLengthsField(lengths: readonly number[] | undefined): { strandLengths?: readonly number[] } {
  if (!lengths?.some((f) => f < 1)) return {};
  const out = lengths.slice(0, MAX_STRANDS).map((f) => (Number.isFinite(f) ? clamp(f, 0, 1) : 1));
  // trailing full-length strands say nothing: drop them so equal cuts give equal lists
  let n = out.length;
  while (n > 0 && out[n - 1] === 1) n--;
  return { strandLengths: out.slice(0, n) };
}

/** `{ clump }` when it is above 0, else nothing (absent is 0). */
export const clumpField = (clump: number | undefined): { clump?: number } =>
  clump !== undefined && clump > 0 ? { clump: clamp(clump, 0, 1) } : {};

/** A unit vector along v, or the fallback when v is missing, zero or not finite. */
function unitOr(v: Vec3 | undefined, fallback: Vec3): Vec3 {
  if (!v || !isFiniteVec(v)) return fallback;
  const l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); // sqrt, not hypot: the same bits in every engine
  return l > 1e-12 && Number.isFinite(l) ? [v[0] / l, v[1] / l, v[2] / l] : fallback;
}

/** A copy of c with some fields changed, re-validated. Keeps id. */
export function withChanges(c: Cluster, changes: Partial<Omit<Cluster, 'id'>>): Cluster {
  return makeCluster({ ...c, ...changes, id: c.id });
}

/** Strand count for a density (paper: 0 -> none, 1 -> 512). */
export const strandCount = (density: number): number => Math.round(clamp(density, 0, 1) * MAX_STRANDS);
