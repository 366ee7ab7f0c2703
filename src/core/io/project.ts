// Project files (`name.hairsketch.json`): the whole of a person's work as one JSON text.
// Numbers are written by JSON.stringify (shortest text that parses back to the same double),
// and -0 as "-0" (JSON.stringify would write 0), so a loaded hairstyle is bit-exact. Mesh buffers are base64
// of little-endian Float32/Uint32 arrays: exact as well, and a third of the size of number lists.
import { z } from 'zod';
import type { Cluster, Colour } from '../hair/cluster.ts';
import { clumpField, MAX_RADIUS_CM, MAX_TWIST_DEG, MIN_RADIUS_CM } from '../hair/cluster.ts';
import { MAX_CONTROL_POINTS } from '../hair/constants.ts';
import type { Hairstyle, SurfaceRef } from '../hair/hairstyle.ts';
import type { TriMesh } from '../surface/mesh.ts';
import type { Camera } from '../view/camera.ts';
import { decodeFloat32, decodeUint32, encodeFloat32, encodeUint32 } from './base64.ts';
import { meshHash } from './mesh-hash.ts';
import { UNITS, UP_AXES, type Units, type UpAxis } from './units.ts';

export const PROJECT_FORMAT = 'hairsketch';
export const PROJECT_VERSION = 1;
export const PROJECT_EXTENSION = '.hairsketch.json';

/** Limits on what a project file may hold; anything over them is refused with a message. */
export const PROJECT_LIMITS = {
  /** Characters of JSON text (about bytes: the file is ASCII). */
  maxFileChars: 64 * 1024 * 1024,
  maxClusters: 10_000,
  maxControlPoints: MAX_CONTROL_POINTS,
  maxVertices: 1_000_000,
  maxTriangles: 1_000_000,
  /** Largest absolute coordinate, cm (10 m). */
  maxCoordinate: 1000,
} as const;

/** The mesh a hairstyle grows on when it is not the default head, as embedded in the file. */
export interface EmbeddedMesh {
  /** In cm, +Y up (units and up axis already converted). */
  readonly mesh: TriMesh;
  readonly name: string;
  /** What the source file was read as (for the record; the data is already converted). */
  readonly sourceUnits: Units;
  readonly sourceUpAxis: UpAxis;
}

/** Everything a project file holds. */
export interface Project {
  readonly style: Hairstyle;
  readonly camera: Camera;
  readonly activeColour: Colour;
  /** Present exactly when style.surface.kind === 'mesh'. */
  readonly mesh?: EmbeddedMesh;
}

export type LoadResult =
  | { readonly ok: true; readonly project: Project }
  | { readonly ok: false; readonly error: string };

// ---- schema -------------------------------------------------------------------------------

const L = PROJECT_LIMITS;
const coord = z.number().min(-L.maxCoordinate).max(L.maxCoordinate);
const vec3 = z.tuple([coord, coord, coord]);
const unit = z.number().min(0).max(1);
const rgb = z.tuple([unit, unit, unit]);

export const clusterSchema = z
  .object({
    id: z
      .number()
      .int()
      .min(1)
      .max(2 ** 31),
    points: z.array(vec3).min(2).max(L.maxControlPoints),
    twist: z.array(z.number().min(-MAX_TWIST_DEG).max(MAX_TWIST_DEG)).max(L.maxControlPoints),
    radius: z.number().min(MIN_RADIUS_CM).max(MAX_RADIUS_CM),
    density: unit,
    frizz: unit,
    colour: rgb,
    pins: z.array(z.number().int().min(1)).max(L.maxControlPoints),
    rootNormal: vec3,
    seed: z.number().int().min(0).max(0xffffffff),
    clump: unit.optional(),
  })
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

const defaultHeadSchema = z
  .object({
    kind: z.literal('default-head'),
    params: z.record(z.string().max(64), z.number()).optional(),
  })
  .strict()
  .refine((s) => !s.params || Object.keys(s.params).length <= 64, {
    message: 'too many head parameters (limit 64)',
    path: ['params'],
  });

const meshSurfaceSchema = z
  .object({
    kind: z.literal('mesh'),
    name: z.string().max(256),
    hash: z.string().regex(/^[0-9a-f]{16}$/, 'expected 16 hex digits'),
    units: z.literal('cm'),
    upAxis: z.literal('+Y'),
    source: z.object({ units: z.enum(UNITS), upAxis: z.enum(UP_AXES) }).strict(),
    vertexCount: z.number().int().min(3).max(L.maxVertices),
    triangleCount: z.number().int().min(1).max(L.maxTriangles),
    positions: z.string(),
    indices: z.string(),
    scalp: z.string().optional(),
  })
  .strict();

const cameraSchema = z
  .object({
    eye: vec3,
    target: vec3,
    up: vec3,
    fovY: z.number().gt(0).lt(180),
    near: z.number().gt(0),
    far: z.number().gt(0),
    width: z.number().int().min(1).max(16384),
    height: z.number().int().min(1).max(16384),
  })
  .strict()
  .refine((c) => c.far > c.near, { message: 'far must be greater than near', path: ['far'] })
  .refine((c) => c.eye.some((v, i) => v !== c.target[i]), {
    message: 'eye and target are the same point',
    path: ['target'],
  });

const projectSchema = z
  .object({
    format: z.literal(PROJECT_FORMAT),
    version: z.literal(PROJECT_VERSION),
    surface: z.discriminatedUnion('kind', [defaultHeadSchema, meshSurfaceSchema]),
    camera: cameraSchema,
    activeColour: rgb,
    nextId: z
      .number()
      .int()
      .min(1)
      .max(2 ** 31 + 1),
    clusters: z.array(clusterSchema).max(L.maxClusters),
  })
  .strict();

type ProjectJson = z.infer<typeof projectSchema>;

/**
 * A checked cluster as a Cluster, every number exactly as written. Not through makeCluster:
 * it re-normalizes the root normal, which can move its last bit; the schema has already
 * enforced every rule makeCluster would.
 */
export function clusterFromJson(c: z.infer<typeof clusterSchema>): Cluster {
  return {
    id: c.id,
    points: c.points.map((p) => [p[0], p[1], p[2]] as const),
    twist: c.twist.slice(),
    radius: c.radius,
    density: c.density,
    frizz: c.frizz,
    colour: [c.colour[0], c.colour[1], c.colour[2]],
    pins: c.pins.slice(),
    rootNormal: [c.rootNormal[0], c.rootNormal[1], c.rootNormal[2]],
    seed: c.seed,
    ...clumpField(c.clump),
  };
}

// ---- save ---------------------------------------------------------------------------------

// JSON.stringify writes -0 as 0; mark it and put "-0" back (JSON.parse reads that as -0).
const NEG0 = '\u0000-0';
const NEG0_TEXT = JSON.stringify(NEG0);
let sawNeg0 = false;
const markNeg0 = (_k: string, v: unknown): unknown => {
  if (v !== 0 || !Object.is(v, -0)) return v;
  sawNeg0 = true;
  return NEG0;
};
/** JSON text with every double exact, -0 included. */
export function exactJson(v: unknown): string {
  sawNeg0 = false;
  const s = JSON.stringify(v, markNeg0);
  return sawNeg0 ? s.replaceAll(NEG0_TEXT, '-0') : s;
}

export const clusterJson = (c: Cluster): string =>
  exactJson({
    id: c.id,
    points: c.points,
    twist: c.twist,
    radius: c.radius,
    density: c.density,
    frizz: c.frizz,
    colour: c.colour,
    pins: c.pins,
    rootNormal: c.rootNormal,
    seed: c.seed,
    ...clumpField(c.clump),
  });

function surfaceJson(p: Project): Record<string, unknown> {
  const s = p.style.surface;
  if (s.kind === 'default-head') return s.params ? { kind: s.kind, params: s.params } : { kind: s.kind };
  const m = p.mesh;
  if (!m) throw new Error('saveProject: the hairstyle grows on a mesh, but no mesh was given');
  const hash = meshHash(m.mesh);
  if (hash !== s.hash) throw new Error(`saveProject: the mesh's hash ${hash} is not the surface's ${s.hash}`);
  const out: Record<string, unknown> = {
    kind: 'mesh',
    name: s.name,
    hash,
    units: 'cm',
    upAxis: '+Y',
    source: { units: m.sourceUnits, upAxis: m.sourceUpAxis },
    vertexCount: m.mesh.positions.length / 3,
    triangleCount: m.mesh.indices.length / 3,
    positions: encodeFloat32(m.mesh.positions),
    indices: encodeUint32(m.mesh.indices),
  };
  if (m.mesh.scalp) out.scalp = encodeFloat32(m.mesh.scalp);
  return out;
}

/** The project as JSON text: deterministic (same project, same bytes), one cluster per line. */
export function saveProject(p: Project): string {
  const c = p.camera;
  const camera = {
    eye: c.eye,
    target: c.target,
    up: c.up,
    fovY: c.fovY,
    near: c.near,
    far: c.far,
    width: c.width,
    height: c.height,
  };
  const head =
    `{"format":${JSON.stringify(PROJECT_FORMAT)},"version":${PROJECT_VERSION},\n` +
    `"surface":${exactJson(surfaceJson(p))},\n` +
    `"camera":${exactJson(camera)},\n` +
    `"activeColour":${exactJson(p.activeColour)},\n` +
    `"nextId":${JSON.stringify(p.style.nextId)},\n` +
    `"clusters":[`;
  const body = p.style.clusters.map(clusterJson).join(',\n');
  return head + (body ? '\n' + body + '\n' : '') + ']}\n';
}

// ---- load ---------------------------------------------------------------------------------

const fail = (error: string): LoadResult => ({ ok: false, error });

/** `clusters[3].points[1][0]` from a zod path. */
export function formatPath(path: readonly PropertyKey[]): string {
  let s = '';
  for (const k of path) s += typeof k === 'number' ? `[${k}]` : s ? `.${String(k)}` : String(k);
  return s || '(top level)';
}

function valueAt(root: unknown, path: readonly PropertyKey[]): unknown {
  let v = root;
  for (const k of path) {
    if (v === null || typeof v !== 'object') return undefined;
    v = (v as Record<PropertyKey, unknown>)[k];
  }
  return v;
}

const describe = (v: unknown): string =>
  v === undefined
    ? 'nothing'
    : v === null
      ? 'null'
      : Array.isArray(v)
        ? `an array of ${v.length}`
        : typeof v === 'string'
          ? `a string`
          : typeof v === 'object'
            ? 'an object'
            : `${typeof v} ${String(v)}`;

export function issueText(raw: unknown, issue: z.core.$ZodIssue): string {
  const where = formatPath(issue.path);
  const value = valueAt(raw, issue.path);
  if (issue.code === 'invalid_type' && typeof value === 'number' && !Number.isFinite(value))
    return `${where}: expected a finite number, got ${value}`;
  if (issue.code === 'invalid_union' && issue.discriminator === 'kind')
    return `${where}: expected "default-head" or "mesh", got ${JSON.stringify(value) ?? 'nothing'}`;
  if (issue.code === 'invalid_type')
    return `${where}: expected ${issue.expected === 'int' ? 'an integer' : issue.expected}, got ${describe(valueAt(raw, issue.path))}`;
  if (issue.code === 'unrecognized_keys')
    return `${where}: unknown field${issue.keys.length > 1 ? 's' : ''} ${issue.keys.map((k) => `"${k}"`).join(', ')}`;
  if (issue.code === 'invalid_value')
    return `${where}: expected ${issue.values.map((v) => JSON.stringify(v)).join(' or ')}, got ${JSON.stringify(valueAt(raw, issue.path)) ?? 'nothing'}`;
  return `${where}: ${issue.message.replace(/^Invalid input: /, '')}`;
}

function checkHeader(raw: unknown): string | null {
  if (raw === null || typeof raw !== 'object' || Array.isArray(raw))
    return `expected a JSON object at the top level, got ${describe(raw)}`;
  const o = raw as Record<string, unknown>;
  if (o.format !== PROJECT_FORMAT)
    return `not a hairsketch project: "format" is ${JSON.stringify(o.format) ?? 'missing'}, expected "${PROJECT_FORMAT}"`;
  if (typeof o.version !== 'number')
    return `"version" is ${JSON.stringify(o.version) ?? 'missing'}, expected ${PROJECT_VERSION}`;
  if (o.version > PROJECT_VERSION)
    return `the file is version ${o.version}, made by a newer hairsketch; this one reads version ${PROJECT_VERSION}`;
  if (o.version !== PROJECT_VERSION)
    return `unknown version ${o.version}; this hairsketch reads version ${PROJECT_VERSION}`;
  // Refuse huge arrays before the schema walks them.
  if (Array.isArray(o.clusters) && o.clusters.length > L.maxClusters)
    return `clusters: ${o.clusters.length} clusters; the limit is ${L.maxClusters}`;
  return null;
}

function readMesh(s: Extract<ProjectJson['surface'], { kind: 'mesh' }>): EmbeddedMesh | string {
  const positions = decodeFloat32(s.positions);
  if (!positions) return 'surface.positions: expected base64 of little-endian float32 values';
  if (positions.length !== s.vertexCount * 3)
    return `surface.positions: holds ${positions.length / 3} vertices, but vertexCount is ${s.vertexCount}`;
  for (let i = 0; i < positions.length; i++) {
    const v = positions[i]!;
    if (!(Math.abs(v) <= L.maxCoordinate))
      return `surface.positions: vertex ${Math.floor(i / 3)} has coordinate ${v}; expected a finite number within ±${L.maxCoordinate} cm`;
  }
  const indices = decodeUint32(s.indices);
  if (!indices) return 'surface.indices: expected base64 of little-endian uint32 values';
  if (indices.length !== s.triangleCount * 3)
    return `surface.indices: holds ${indices.length / 3} triangles, but triangleCount is ${s.triangleCount}`;
  for (let i = 0; i < indices.length; i++) {
    if (indices[i]! >= s.vertexCount)
      return `surface.indices: triangle ${Math.floor(i / 3)} uses vertex ${indices[i]}, but the mesh has ${s.vertexCount} vertices`;
  }
  let scalp: Float32Array | undefined;
  if (s.scalp !== undefined) {
    const w = decodeFloat32(s.scalp);
    if (!w) return 'surface.scalp: expected base64 of little-endian float32 values';
    if (w.length !== s.vertexCount)
      return `surface.scalp: holds ${w.length} weights, but the mesh has ${s.vertexCount} vertices`;
    for (let i = 0; i < w.length; i++)
      if (!(w[i]! >= 0 && w[i]! <= 1)) return `surface.scalp: weight ${i} is ${w[i]}; expected 0 to 1`;
    scalp = w;
  }
  const mesh: TriMesh = scalp ? { positions, indices, scalp } : { positions, indices };
  const hash = meshHash(mesh);
  if (hash !== s.hash)
    return `surface.hash: the mesh data hashes to ${hash}, not ${s.hash} (the file was changed or damaged)`;
  return { mesh, name: s.name, sourceUnits: s.source.units, sourceUpAxis: s.source.upAxis };
}

/**
 * Parses and checks a project file. Never throws and never touches any state: on any problem
 * it returns a message naming where in the file and what was expected.
 */
export function loadProject(text: string): LoadResult {
  if (typeof text !== 'string') return fail('expected the text of a project file');
  if (text.length === 0) return fail('the file is empty');
  if (text.length > L.maxFileChars)
    return fail(
      `the file is ${(text.length / 1048576).toFixed(1)} MB; the limit for a project is ${L.maxFileChars / 1048576} MB`,
    );
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    const msg = (e as Error).message;
    const at = /position (\d+)/.exec(msg);
    const atEnd = /end of JSON|Unterminated/i.test(msg) || (at !== null && Number(at[1]) >= text.trimEnd().length);
    const hint = /\b(NaN|-?Infinity)\b/.test(text)
      ? ' (NaN and Infinity are not numbers in JSON)'
      : atEnd
        ? ' (the file looks truncated)'
        : '';
    return fail(`not valid JSON: ${msg}${hint}`);
  }
  const header = checkHeader(raw);
  if (header) return fail(header);
  const parsed = projectSchema.safeParse(raw);
  if (!parsed.success) {
    const issues = parsed.error.issues;
    const shown = issues.slice(0, 3).map((i) => issueText(raw, i));
    return fail(shown.join('; ') + (issues.length > 3 ? `; and ${issues.length - 3} more problems` : ''));
  }
  const j = parsed.data;

  const ids = new Set<number>();
  const clusters: Cluster[] = [];
  for (let i = 0; i < j.clusters.length; i++) {
    const c = j.clusters[i]!;
    if (ids.has(c.id)) return fail(`clusters[${i}].id: id ${c.id} is used by an earlier cluster`);
    if (c.id >= j.nextId) return fail(`clusters[${i}].id: id ${c.id} is not below nextId ${j.nextId}`);
    ids.add(c.id);
    clusters.push(clusterFromJson(c));
  }

  let surface: SurfaceRef;
  let mesh: EmbeddedMesh | undefined;
  if (j.surface.kind === 'mesh') {
    const m = readMesh(j.surface);
    if (typeof m === 'string') return fail(m);
    mesh = m;
    surface = { kind: 'mesh', name: j.surface.name, hash: j.surface.hash };
  } else {
    surface = j.surface.params ? { kind: 'default-head', params: j.surface.params } : { kind: 'default-head' };
  }
  const style: Hairstyle = { surface, clusters, nextId: j.nextId };
  const camera: Camera = { ...j.camera };
  const activeColour = [...j.activeColour] as unknown as Colour;
  return { ok: true, project: mesh ? { style, camera, activeColour, mesh } : { style, camera, activeColour } };
}
