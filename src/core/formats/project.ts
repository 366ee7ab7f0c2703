// Project files (`name.hairsketch.json`): the whole of a person's work as one JSON text.
// Numbers are written by JSON.stringify (shortest text that parses back to the same double),
// and -0 as "-0" (JSON.stringify would write 0), so a loaded hairstyle is bit-exact. Mesh buffers are base64
// of little-endian Float32/Uint32 arrays: exact as well, and a third of the size of number lists.
import { z } from '../math/schema.ts';
import type { Cluster, Colour } from '../hair/cluster.ts';
import {
  clusterFields,
  clusterFromData,
  clusterSchema,
  HAIR_BUDGET,
  overBudget,
  oversizedClusters,
  rgbSchema,
  vec3Schema,
} from '../hair/cluster-schema.ts';
import { MAX_CLUSTERS, MAX_CONTROL_POINTS, MAX_COORDINATE_CM } from '../hair/constants.ts';
import type { FillSetting, Hairstyle, SurfaceRef } from '../hair/hairstyle.ts';
import { type TriMesh, validateMesh } from '../surface/mesh.ts';
import type { Camera } from '../view/camera.ts';
import { decodeFloat32, decodeUint32, encodeFloat32, encodeUint32 } from './base64.ts';
import { formatPath, parseJsonText } from './json-text.ts';
import { meshHash } from './mesh-hash.ts';
import { UNITS, UP_AXES, type Units, type UpAxis } from './units.ts';

export const PROJECT_FORMAT = 'hairsketch';
export const PROJECT_VERSION = 1;
export const PROJECT_EXTENSION = '.hairsketch.json';

/** Limits on what a project file may hold; anything over them is refused with a message. */
export const PROJECT_LIMITS = {
  /** Characters of JSON text (about bytes: the file is ASCII). */
  maxFileChars: 64 * 1024 * 1024,
  maxClusters: MAX_CLUSTERS,
  maxControlPoints: MAX_CONTROL_POINTS,
  maxVertices: 1_000_000,
  maxTriangles: 1_000_000,
  /** Largest absolute coordinate, cm (10 m). */
  maxCoordinate: MAX_COORDINATE_CM,
  /** Strands and strand points the hairstyle generates (what export and display must hold). */
  ...HAIR_BUDGET,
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
const vec3 = vec3Schema;
const rgb = rgbSchema;

const defaultHeadSchema = z
  .object({
    kind: z.literal('default-head'),
    version: z.literal(2).optional(),
    params: z.record(z.string().max(64), z.number()).optional(),
  })
  .strict()
  .refine((s) => !s.params || Object.keys(s.params).length <= 64, {
    message: 'too many head parameters (limit 64)',
    path: ['params'],
  });

/** An embedded mesh as project files (and session logs) hold it. */
export const meshSurfaceSchema = z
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

/** A fill setting (hair/hairstyle.ts): on and density; version, reach and fade for fill version 2. */
export const fillSchema = z
  .object({
    on: z.boolean(),
    density: z.number().min(0).max(1),
    version: z.literal(2).optional(),
    reach: z.number().min(1).max(20).optional(),
    fade: z.number().min(0).max(50).optional(),
  })
  .strict();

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
    /** Fill between the clusters (absent in older projects: off). */
    fill: fillSchema.optional(),
  })
  .strict();

/** A fill setting as saved: on and density, then version 2's fields where set (older fills: as before). */
const fillJson = (f: FillSetting): FillSetting => ({
  on: f.on,
  density: f.density,
  ...(f.version !== undefined ? { version: f.version } : {}),
  ...(f.reach !== undefined ? { reach: f.reach } : {}),
  ...(f.fade !== undefined ? { fade: f.fade } : {}),
});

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

/** One cluster as JSON text, fields in file order. */
export const clusterJson = (c: Cluster): string => exactJson(clusterFields(c));

/** A default-head ref with only the keys it has (an old project's ref keeps its old bytes). */
function headRef(version: 2 | undefined, params: Readonly<Record<string, number>> | undefined): SurfaceRef {
  return { kind: 'default-head', ...(version ? { version } : {}), ...(params ? { params } : {}) };
}

function surfaceJson(p: Project): Record<string, unknown> {
  const s = p.style.surface;
  if (s.kind === 'default-head') return headRef(s.version, s.params);
  const m = p.mesh;
  if (!m) throw new Error('saveProject: the hairstyle grows on a mesh, but no mesh was given');
  const hash = meshHash(m.mesh);
  if (hash !== s.hash) throw new Error(`saveProject: the mesh's hash ${hash} is not the surface's ${s.hash}`);
  return embeddedMeshJson(m, s.name);
}

export type MeshSurfaceJson = z.infer<typeof meshSurfaceSchema>;

/** An embedded mesh as JSON (the `surface` of a project file on a mesh), under `name`. */
export function embeddedMeshJson(m: EmbeddedMesh, name = m.name): MeshSurfaceJson {
  const out: MeshSurfaceJson = {
    kind: 'mesh',
    name,
    hash: meshHash(m.mesh),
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
    (p.style.fill ? `"fill":${exactJson(fillJson(p.style.fill))},\n` : '') +
    `"clusters":[`;
  const body = p.style.clusters.map(clusterJson).join(',\n');
  return head + (body ? '\n' + body + '\n' : '') + ']}\n';
}

// ---- load ---------------------------------------------------------------------------------

const fail = (error: string): LoadResult => ({ ok: false, error });

export { formatPath };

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

/** A value as JSON text for a message, cut at `max` characters (saying how long it was). */
export function quote(v: unknown, max = 60): string {
  const s = JSON.stringify(v) ?? 'nothing';
  return s.length > max ? `${s.slice(0, max)}... (${s.length} characters)` : s;
}

export function issueText(raw: unknown, issue: z.core.$ZodIssue): string {
  const where = formatPath(issue.path);
  const value = valueAt(raw, issue.path);
  if (issue.code === 'invalid_type' && typeof value === 'number' && !Number.isFinite(value))
    return `${where}: expected a finite number, got ${value}`;
  if (issue.code === 'invalid_union' && issue.discriminator === 'kind')
    return `${where}: expected "default-head" or "mesh", got ${quote(value)}`;
  if (issue.code === 'invalid_type')
    return `${where}: expected ${issue.expected === 'int' ? 'an integer' : issue.expected}, got ${describe(valueAt(raw, issue.path))}`;
  if (issue.code === 'unrecognized_keys')
    return `${where}: unknown field${issue.keys.length > 1 ? 's' : ''} ${issue.keys
      .slice(0, 3)
      .map((k) => quote(k))
      .join(', ')}${issue.keys.length > 3 ? ` and ${issue.keys.length - 3} more` : ''}`;
  if (issue.code === 'invalid_value')
    return `${where}: expected ${issue.values.map((v) => quote(v)).join(' or ')}, got ${quote(valueAt(raw, issue.path))}`;
  return `${where}: ${issue.message.replace(/^Invalid input: /, '')}`;
}

/** The first three problems, and how many more there were. */
export function issuesText(raw: unknown, issues: readonly z.core.$ZodIssue[]): string {
  const shown = issues.slice(0, 3).map((i) => issueText(raw, i));
  return shown.join('; ') + (issues.length > 3 ? `; and ${issues.length - 3} more problems` : '');
}

function checkHeader(raw: unknown): string | null {
  if (raw === null || typeof raw !== 'object' || Array.isArray(raw))
    return `expected a JSON object at the top level, got ${describe(raw)}`;
  const o = raw as Record<string, unknown>;
  if (o.format !== PROJECT_FORMAT)
    return `not a hairsketch project: "format" is ${o.format === undefined ? 'missing' : quote(o.format)}, expected "${PROJECT_FORMAT}"`;
  if (typeof o.version !== 'number')
    return `"version" is ${o.version === undefined ? 'missing' : quote(o.version)}, expected ${PROJECT_VERSION}`;
  if (o.version > PROJECT_VERSION)
    return `the file is version ${o.version}, made by a newer hairsketch; this one reads version ${PROJECT_VERSION}`;
  if (o.version !== PROJECT_VERSION)
    return `unknown version ${o.version}; this hairsketch reads version ${PROJECT_VERSION}`;
  // Refuse huge arrays before the schema walks them.
  return oversizedClusters(o.clusters, 'clusters');
}

/** Decodes and checks an embedded mesh; a message saying what is wrong otherwise. */
export function readMesh(s: MeshSurfaceJson): (EmbeddedMesh & { hash: string }) | string {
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
  try {
    validateMesh(mesh, L.maxTriangles); // what export and the page will do with it
  } catch (e) {
    return `surface: ${(e as Error).message}`;
  }
  const hash = meshHash(mesh);
  // Files written before the hash covered scalp weights carry the hash of positions and indices alone.
  const legacy = scalp !== undefined && hash !== s.hash && meshHash({ positions, indices }) === s.hash;
  if (hash !== s.hash && !legacy)
    return `surface.hash: the mesh data hashes to ${hash}, not ${s.hash} (the file was changed or damaged)`;
  return { mesh, hash, name: s.name, sourceUnits: s.source.units, sourceUpAxis: s.source.upAxis };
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
  const json = parseJsonText(text);
  if (!json.ok) return fail(json.error);
  const raw = json.value;
  const header = checkHeader(raw);
  if (header) return fail(header);
  const parsed = projectSchema.safeParse(raw);
  if (!parsed.success) {
    return fail(issuesText(raw, parsed.error.issues));
  }
  const j = parsed.data;

  const ids = new Set<number>();
  const clusters: Cluster[] = [];
  for (let i = 0; i < j.clusters.length; i++) {
    const c = j.clusters[i]!;
    if (ids.has(c.id)) return fail(`clusters[${i}].id: id ${c.id} is used by an earlier cluster`);
    if (c.id >= j.nextId) return fail(`clusters[${i}].id: id ${c.id} is not below nextId ${j.nextId}`);
    ids.add(c.id);
    clusters.push(clusterFromData(c));
  }
  const budget = overBudget(clusters);
  if (budget) return fail(budget);

  let surface: SurfaceRef;
  let mesh: EmbeddedMesh | undefined;
  if (j.surface.kind === 'mesh') {
    const m = readMesh(j.surface);
    if (typeof m === 'string') return fail(m);
    const { hash, ...embedded } = m;
    mesh = embedded;
    surface = { kind: 'mesh', name: j.surface.name, hash };
  } else {
    surface = headRef(j.surface.version, j.surface.params);
  }
  const style: Hairstyle = j.fill
    ? { surface, clusters, nextId: j.nextId, fill: fillJson(j.fill) }
    : { surface, clusters, nextId: j.nextId };
  const camera: Camera = { ...j.camera };
  const activeColour = [...j.activeColour] as unknown as Colour;
  return { ok: true, project: mesh ? { style, camera, activeColour, mesh } : { style, camera, activeColour } };
}
