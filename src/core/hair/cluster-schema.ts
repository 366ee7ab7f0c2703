// The one definition of a cluster's fields and their limits. The Cluster type is checked
// against it (below), project files, autosave history and session logs all validate with it,
// and the field list (`CLUSTER_FIELDS`) drives saving and the copy sent to strand workers.
// A new per-cluster parameter goes into the Cluster type, this schema, makeCluster's default,
// and the code that uses it.
import { z } from '../math/schema.ts';
import { type Cluster, MAX_RADIUS_CM, MAX_TWIST_DEG, MIN_RADIUS_CM, strandCount } from './cluster.ts';
import { MAX_CLUSTERS, MAX_CONTROL_POINTS, MAX_COORDINATE_CM, MAX_STRANDS } from './constants.ts';
import type { Hairstyle } from './hairstyle.ts';

/** Largest cluster id (ids are positive int32 so they fit a GPU attribute and a pick buffer). */
export const MAX_CLUSTER_ID = 2 ** 31;

const coord = z.number().min(-MAX_COORDINATE_CM).max(MAX_COORDINATE_CM);
export const vec3Schema = z.tuple([coord, coord, coord]);
const unit = z.number().min(0).max(1);
export const rgbSchema = z.tuple([unit, unit, unit]);

const clusterShape = {
  id: z.number().int().min(1).max(MAX_CLUSTER_ID),
  points: z.array(vec3Schema).min(2).max(MAX_CONTROL_POINTS),
  twist: z.array(z.number().min(-MAX_TWIST_DEG).max(MAX_TWIST_DEG)).max(MAX_CONTROL_POINTS),
  radius: z.number().min(MIN_RADIUS_CM).max(MAX_RADIUS_CM),
  density: unit,
  frizz: unit,
  colour: rgbSchema,
  pins: z.array(z.number().int().min(1)).max(MAX_CONTROL_POINTS),
  rootNormal: vec3Schema,
  seed: z.number().int().min(0).max(0xffffffff),
  /** Absent means 0 (files from before it); makeCluster writes it only above 0. */
  clump: unit.optional(),
  /** Absent means every strand full length (files from before strand cuts); see Cluster. */
  strandLengths: z.array(unit).max(MAX_STRANDS).optional(),
};

/** The fields whose lists are per strand (up to MAX_STRANDS), not per control point. */
const PER_STRAND: readonly string[] = ['strandLengths'];

/** The fields of a cluster, in the order files write them. */
export const CLUSTER_FIELDS = Object.keys(clusterShape) as (keyof typeof clusterShape)[];

/** Cross-field rules: one twist per point with the root's 0, a unit root normal, pins sorted inside the curve. */
export const clusterSchema = z
  .object(clusterShape)
  .strict()
  .superRefine((c, ctx) => {
    const n = c.points.length;
    if (c.twist.length !== n)
      ctx.addIssue({
        code: 'custom',
        path: ['twist'],
        message: `expected ${n} values (one per control point), got ${c.twist.length}`,
      });
    else if (c.twist[0] !== 0)
      ctx.addIssue({ code: 'custom', path: ['twist', 0], message: 'the root twist must be 0' });
    const [nx, ny, nz] = c.rootNormal;
    if (!(Math.abs(Math.hypot(nx, ny, nz) - 1) < 1e-9))
      ctx.addIssue({
        code: 'custom',
        path: ['rootNormal'],
        message: `expected a unit vector, got length ${Math.hypot(nx, ny, nz)}`,
      });
    for (let i = 0; i < c.pins.length; i++) {
      const p = c.pins[i]!;
      if (p >= n)
        ctx.addIssue({
          code: 'custom',
          path: ['pins', i],
          message: `pin ${p} is not a control point (the cluster has ${n})`,
        });
      else if (i > 0 && p <= c.pins[i - 1]!)
        ctx.addIssue({ code: 'custom', path: ['pins', i], message: 'pins must be sorted and unique' });
    }
  });

export type ClusterData = z.infer<typeof clusterSchema>;

// Compile-time check that the type and the schema list the same fields with compatible types:
// adding a field to one and not the other fails `tsc`.
type SameKeys<A, B> = [keyof A] extends [keyof B] ? ([keyof B] extends [keyof A] ? true : false) : false;
const fieldsMatch: SameKeys<Cluster, ClusterData> & (ClusterData extends Cluster ? true : false) = true;
void fieldsMatch;

/** A checked cluster as a Cluster, every number exactly as written (the schema enforced every rule). */
export function clusterFromData(c: ClusterData): Cluster {
  const out: Record<string, unknown> = {};
  for (const k of CLUSTER_FIELDS) if (c[k] !== undefined) out[k] = c[k]; // an absent optional stays absent
  return out as unknown as Cluster;
}

/** The cluster's fields, in file order, as a fresh plain object (for JSON and worker messages). */
export function clusterFields<K extends keyof Cluster = never>(
  c: Omit<Cluster, K>,
  skip: readonly K[] = [],
): Omit<Cluster, K> {
  const out: Record<string, unknown> = {};
  for (const k of CLUSTER_FIELDS)
    if (!skip.includes(k as K) && (c as Cluster)[k] !== undefined) out[k] = (c as Cluster)[k];
  return out as Omit<Cluster, K>;
}

// Clusters already checked: tools return mostly the same objects, so only changed ones are parsed.
const checked = new WeakSet<Cluster>();

/** Whether one cluster obeys every rule a project file enforces. */
export function isValidCluster(c: Cluster): boolean {
  if (checked.has(c)) return true;
  if (!clusterSchema.safeParse(c).success) return false;
  checked.add(c);
  return true;
}

/**
 * Strands and strand points one hairstyle may generate: what keeps export, the strand cache
 * and the GPU buffers bounded even when every other limit is at its maximum (10,000 clusters
 * of 64 points at density 1 would be 5.1 M strands). Exports stream, so at the budget an export
 * peaks at about 340 MB of memory, most of it the strands and the head (docs/safety.md).
 */
export const HAIR_BUDGET = { maxStrands: 500_000, maxStrandPoints: 8_000_000 } as const;

/** Strands and strand points a hairstyle generates (one strand point per control point). */
export function strandTotals(clusters: readonly Pick<Cluster, 'density' | 'points'>[]): {
  strands: number;
  points: number;
} {
  let strands = 0,
    points = 0;
  for (const c of clusters) {
    const n = strandCount(c.density);
    strands += n;
    points += n * c.points.length;
  }
  return { strands, points };
}

/** Why a hairstyle is over the strand budget, or null. */
export function overBudget(clusters: readonly Pick<Cluster, 'density' | 'points'>[]): string | null {
  const t = strandTotals(clusters);
  if (t.strands > HAIR_BUDGET.maxStrands)
    return `clusters: the hairstyle has ${t.strands} strands; the limit is ${HAIR_BUDGET.maxStrands} (lower some densities)`;
  if (t.points > HAIR_BUDGET.maxStrandPoints)
    return `clusters: the hairstyle has ${t.points} strand points; the limit is ${HAIR_BUDGET.maxStrandPoints} (lower some densities or cut some hair)`;
  return null;
}

/**
 * Refuses over-long arrays in raw clusters before a schema walks them: one field holding
 * millions of bad values would otherwise give millions of issues.
 */
export function oversizedClusters(raw: unknown, where: string, maxClusters: number = MAX_CLUSTERS): string | null {
  if (!Array.isArray(raw)) return null;
  if (raw.length > maxClusters) return `${where}: ${raw.length} clusters; the limit is ${maxClusters}`;
  for (let i = 0; i < raw.length; i++) {
    const c = raw[i] as Record<string, unknown> | null;
    if (c === null || typeof c !== 'object') continue;
    for (const k of CLUSTER_FIELDS) {
      const v = c[k];
      const most = PER_STRAND.includes(k) ? MAX_STRANDS : MAX_CONTROL_POINTS;
      if (Array.isArray(v) && v.length > most)
        return `${where}[${i}].${k}: Too big: expected array to have <=${most} items, got ${v.length}`;
    }
  }
  return null;
}

/** Whether a hairstyle could be saved and loaded again: every cluster valid, ids unique and below nextId, within budget. */
export function validStyle(s: Hairstyle): boolean {
  const ids = new Set<number>();
  for (const c of s.clusters) {
    if (ids.has(c.id) || c.id >= s.nextId || !isValidCluster(c)) return false;
    ids.add(c.id);
  }
  return overBudget(s.clusters) === null;
}
