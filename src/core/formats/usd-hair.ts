// What hairsketch writes into a USD file about its hair beside the curves, in one place for the
// writer (export/usd.ts) and the reader (import/usd-guides.ts):
// - every cluster parameter as a primvar of the curves (`primvars:hairsketch:radius`...), which
//   Blender turns into attributes of its hair curves and writes back as `primvars:hairsketch_radius`
//   (':' becomes '_'), at float precision;
// - an exact record of every cluster (`userProperties:hairsketch:clusters`, a JSON string, every
//   field of every cluster, numbers as the shortest text that reads back as the same double), which
//   Blender keeps as a custom property of the curves and writes back as `hairsketch:clusters`;
// - the hairstyle's settings (`userProperties:hairsketch:nextId`, `activeColour`, and one
//   property per key of the fill setting, `fill:on`, `fill:density`...), kept by Blender the same way.
// The reader takes a parameter from the record where the primvar still says the same within float
// precision, and the primvar's value where it was changed in another program.
import type { Cluster, Colour } from '../hair/cluster.ts';
import { CLUSTER_FIELDS } from '../hair/cluster-schema.ts';

/** The names one of our primvars may have in a file: ours, then Blender 5.0's spelling. */
export const primvarNames = (name: string): readonly string[] => [
  `primvars:hairsketch:${name}`,
  `primvars:hairsketch_${name}`,
];

/** The names one of our custom properties may have: ours (USD's userProperties), then as Blender writes it back. */
export const propertyNames = (name: string): readonly string[] => [
  `userProperties:hairsketch:${name}`,
  `hairsketch:${name}`,
];

/** The exact record of the clusters (a string property). */
export const RECORD_PROPERTY = 'clusters';
/** The hairstyle's settings (properties beside the record); the fill's keys go under `fill:`. */
export const NEXT_ID_PROPERTY = 'nextId';
export const ACTIVE_COLOUR_PROPERTY = 'activeColour';
export const FILL_PREFIX = 'fill:';

/** How one cluster field goes into a primvar and comes back. */
export interface ClusterPrimvar<K extends keyof Cluster> {
  /** After `primvars:hairsketch:` (or the whole name after `primvars:` when `plain`). */
  readonly name: string;
  /** USD's own primvar (displayColor), written by the curves writer for every export. */
  readonly plain?: true;
  readonly type: 'int' | 'float' | 'normal3f' | 'color3f';
  /** One value (tuple) per curve, or one per control point. */
  readonly per: 'curve' | 'vertex';
  readonly tuple: 1 | 3;
  /** A direction: turned by the file's transforms (not moved), then made unit length. */
  readonly direction?: true;
  /** The values written for a cluster: `tuple` numbers per curve, or one per control point. */
  readonly write: (c: Cluster) => readonly number[];
  /** The field from the values read back (not yet checked: makeCluster repairs what is out of range). */
  readonly read: (v: readonly number[]) => Cluster[K];
}

type PrimvarFields = Exclude<keyof Cluster, 'points' | 'strandLengths'>;

/**
 * Every field of a cluster but its points (the curve itself) and its strand lengths (per strand,
 * any number: no primvar interpolation fits; the record carries them): a new field does not
 * compile until it says how a file carries it.
 */
export const CLUSTER_PRIMVARS: { readonly [K in PrimvarFields]-?: ClusterPrimvar<K> } = {
  id: { name: 'clusterId', type: 'int', per: 'curve', tuple: 1, write: (c) => [c.id], read: (v) => v[0]! },
  radius: { name: 'radius', type: 'float', per: 'curve', tuple: 1, write: (c) => [c.radius], read: (v) => v[0]! },
  density: { name: 'density', type: 'float', per: 'curve', tuple: 1, write: (c) => [c.density], read: (v) => v[0]! },
  frizz: { name: 'frizz', type: 'float', per: 'curve', tuple: 1, write: (c) => [c.frizz], read: (v) => v[0]! },
  // absent is 0
  clump: { name: 'clump', type: 'float', per: 'curve', tuple: 1, write: (c) => [c.clump ?? 0], read: (v) => v[0]! },
  // uint32 written as int32 (USD's int, Blender's INT): read back with >>> 0
  seed: { name: 'seed', type: 'int', per: 'curve', tuple: 1, write: (c) => [c.seed | 0], read: (v) => v[0]! >>> 0 },
  rootNormal: {
    name: 'rootNormal',
    type: 'normal3f',
    per: 'curve',
    tuple: 3,
    direction: true,
    write: (c) => c.rootNormal,
    read: (v) => [v[0]!, v[1]!, v[2]!],
  },
  twist: { name: 'twist', type: 'float', per: 'vertex', tuple: 1, write: (c) => c.twist, read: (v) => [...v] },
  pins: {
    name: 'pinned',
    type: 'int',
    per: 'vertex',
    tuple: 1,
    write: (c) => c.points.map((_, i) => (c.pins.includes(i) ? 1 : 0)),
    read: (v) => v.flatMap((x, i) => (x ? [i] : [])),
  },
  colour: {
    name: 'displayColor',
    plain: true,
    type: 'color3f',
    per: 'curve',
    tuple: 3,
    write: (c) => c.colour,
    read: (v) => [v[0]!, v[1]!, v[2]!] as Colour,
  },
};

/** The primvar fields in the order the guides write them (the order they always had). */
export const PRIMVAR_FIELDS = Object.keys(CLUSTER_PRIMVARS) as PrimvarFields[];

/** The record's clusters as plain objects of known fields, and the names of fields this version does not know. */
export function readClusterRecord(text: string): { clusters: Record<string, unknown>[]; unknown: string[] } | string {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch {
    return 'it is not JSON';
  }
  if (!Array.isArray(raw)) return 'it is not a list of clusters';
  const unknown = new Set<string>();
  const known = new Set<string>(CLUSTER_FIELDS);
  const clusters: Record<string, unknown>[] = [];
  for (let i = 0; i < raw.length; i++) {
    const c = raw[i] as unknown;
    if (c === null || typeof c !== 'object' || Array.isArray(c)) return `its cluster ${i} is not an object`;
    const out: Record<string, unknown> = {};
    for (const [k, v] of Object.entries(c)) {
      if (known.has(k)) out[k] = v;
      else unknown.add(k);
    }
    clusters.push(out);
  }
  return { clusters, unknown: [...unknown] };
}

/** Whether a value read at float precision (or turned by float transforms) still says `exact`. */
export function sameAtFloat(exact: unknown, read: unknown): boolean {
  if (typeof exact === 'number' && typeof read === 'number')
    return exact === read || Math.abs(exact - read) <= 1e-5 * Math.max(1, Math.abs(exact));
  if (Array.isArray(exact) && Array.isArray(read))
    return exact.length === read.length && exact.every((v, i) => sameAtFloat(v, read[i]));
  return false;
}
