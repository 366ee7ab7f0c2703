// Opens a .usda guides file as clusters on its mesh: hairsketch's own `USD guides` export, or
// hair curves from Blender (any BasisCurves with a Mesh beside them). Points go to cm and +Y up
// (the stage's metersPerUnit and upAxis, every prim's transform), each curve's root snaps to
// the surface, control points are resampled to 2 cm (a curve already in 2 cm segments is kept
// as it is), and colours and cluster parameters come from hairsketch's primvars when present.
import { type Cluster, type ClusterInput, type Colour, DEFAULT_COLOUR, makeCluster } from '../hair/cluster.ts';
import {
  clusterFromData,
  clusterSchema,
  HAIR_BUDGET,
  MAX_CLUSTER_ID,
  overBudget,
  strandTotals,
} from '../hair/cluster-schema.ts';
import { MAX_CLUSTERS, MAX_CONTROL_POINTS, MAX_COORDINATE_CM, MAX_STRANDS, SEGMENT_CM } from '../hair/constants.ts';
import { resample } from '../hair/curve.ts';
import { DEFAULT_FILL, type FillSetting, type Hairstyle, type SurfaceRef } from '../hair/hairstyle.ts';
import { MAX_ROOT_OFFSET_CM, movedRoot, ROOT_SLACK_CM, rootsNote } from '../hair/roots.ts';
import { sincos } from '../math/trig.ts';
import type { Vec3 } from '../math/vec3.ts';
import { defaultSurface } from '../surface/default-heads.ts';
import { headRef } from '../profile/profile.ts';
import { type MeshError, type TriMesh, validateMesh } from '../surface/mesh.ts';
import { Surface } from '../surface/surface.ts';
import { type Camera, defaultCamera } from '../view/camera.ts';
import { meshHash } from '../formats/mesh-hash.ts';
import {
  type EmbeddedMesh,
  issuesText,
  loadProject,
  PROJECT_LIMITS,
  type Project,
  saveProject,
} from '../formats/project.ts';
import {
  ACTIVE_COLOUR_PROPERTY,
  CLUSTER_PRIMVARS,
  type ClusterPrimvar,
  FILL_PREFIX,
  NEXT_ID_PROPERTY,
  PRIMVAR_FIELDS,
  primvarNames,
  propertyNames,
  RECORD_PROPERTY,
  readClusterRecord,
  sameAtFloat,
} from '../formats/usd-hair.ts';
import { framingCamera } from '../surface/built-surface.ts';
import type { Units, UpAxis } from '../formats/units.ts';
import { numbersOf, readUsda, textOf, tokensOf, type UsdaAttribute, UsdaError, type UsdaPrim } from './usda-reader.ts';

export interface GuidesImport {
  readonly project: Project;
  /** What was assumed or left out on the way, for the person to read. */
  readonly notes: readonly string[];
}

/** A segment counts as 2 cm when within this of it (the file's numbers are rounded). */
const SEGMENT_SLACK_CM = 1e-3;

// ---- transforms: 3x4 affine, column vectors, row-major [r0 | t0; r1 | t1; r2 | t2] ----------

type Affine = number[];
const IDENTITY: Affine = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0];

function mul(a: Affine, b: Affine): Affine {
  const o = new Array<number>(12);
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 4; c++) {
      let v = a[r * 4]! * b[c]! + a[r * 4 + 1]! * b[4 + c]! + a[r * 4 + 2]! * b[8 + c]!;
      if (c === 3) v += a[r * 4 + 3]!;
      o[r * 4 + c] = v;
    }
  }
  return o;
}

const apply = (m: Affine, x: number, y: number, z: number): Vec3 => [
  m[0]! * x + m[1]! * y + m[2]! * z + m[3]!,
  m[4]! * x + m[5]! * y + m[6]! * z + m[7]!,
  m[8]! * x + m[9]! * y + m[10]! * z + m[11]!,
];

function rotation(axis: 0 | 1 | 2, degrees: number): Affine {
  const sc = [0, 0];
  sincos((degrees * Math.PI) / 180, sc);
  const [s, c] = sc as [number, number];
  if (axis === 0) return [1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0];
  if (axis === 1) return [c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0];
  return [c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0];
}

/** A prim's own transform from its xformOpOrder (USD: the first op is the outermost). */
function localTransform(p: UsdaPrim): { m: Affine; reset: boolean } {
  const order = tokensOf(p.attributes.get('xformOpOrder'));
  let m = IDENTITY;
  let reset = false;
  for (const op of order) {
    if (op === '!resetXformStack!') {
      reset = true;
      m = IDENTITY;
      continue;
    }
    if (op.startsWith('!invert!')) throw new UsdaError(`${p.path}: inverted transform ops (${op}) are not read`);
    const a = p.attributes.get(op);
    const kind = op.split(':')[1] ?? '';
    const need = (n: number): number[] => {
      const v = numbersOf(a, n);
      if (!v || v.length !== n || !v.every(Number.isFinite))
        throw new UsdaError(`${p.path}: ${op} needs ${n} finite numbers`);
      return v;
    };
    let t: Affine;
    if (kind === 'translate') {
      const [x, y, z] = need(3);
      t = [1, 0, 0, x!, 0, 1, 0, y!, 0, 0, 1, z!];
    } else if (kind === 'scale') {
      const [x, y, z] = need(3);
      t = [x!, 0, 0, 0, 0, y!, 0, 0, 0, 0, z!, 0];
    } else if (kind === 'rotateX' || kind === 'rotateY' || kind === 'rotateZ') {
      t = rotation((kind.charCodeAt(6) - 88) as 0 | 1 | 2, need(1)[0]!);
    } else if (/^rotate[XYZ]{3}$/.test(kind) && new Set(kind.slice(6)).size === 3) {
      // rotateXYZ turns about X first: R = Rz Ry Rx
      const angles = need(3);
      t = IDENTITY;
      for (let k = 0; k < 3; k++) {
        const axis = (kind.charCodeAt(6 + k) - 88) as 0 | 1 | 2;
        t = mul(rotation(axis, angles[k]!), t);
      }
    } else if (kind === 'orient') {
      const [w, x, y, z] = need(4) as [number, number, number, number];
      const l = Math.sqrt(w * w + x * x + y * y + z * z) || 1;
      const [qw, qx, qy, qz] = [w / l, x / l, y / l, z / l];
      t = [
        1 - 2 * (qy * qy + qz * qz),
        2 * (qx * qy - qz * qw),
        2 * (qx * qz + qy * qw),
        0,
        2 * (qx * qy + qz * qw),
        1 - 2 * (qx * qx + qz * qz),
        2 * (qy * qz - qx * qw),
        0,
        2 * (qx * qz - qy * qw),
        2 * (qy * qz + qx * qw),
        1 - 2 * (qx * qx + qy * qy),
        0,
      ];
    } else if (kind === 'transform') {
      // USD writes matrices for row vectors: the translation is the last row
      const v = need(16);
      if (v[3] !== 0 || v[7] !== 0 || v[11] !== 0 || v[15] !== 1)
        throw new UsdaError(`${p.path}: ${op} is not an affine matrix`);
      t = [v[0]!, v[4]!, v[8]!, v[12]!, v[1]!, v[5]!, v[9]!, v[13]!, v[2]!, v[6]!, v[10]!, v[14]!];
    } else throw new UsdaError(`${p.path}: the transform op ${op} is not read`);
    m = mul(m, t);
  }
  return { m, reset };
}

// ---- what the stage holds -------------------------------------------------------------------

interface Found {
  meshes: { prim: UsdaPrim; world: Affine }[];
  curves: { prim: UsdaPrim; world: Affine }[];
  skipped: string[];
}

function collect(prims: readonly UsdaPrim[], parent: Affine, found: Found): void {
  for (const p of prims) {
    if (p.meta.active === false || p.specifier === 'class') continue;
    const { m, reset } = localTransform(p);
    const world = reset ? m : mul(parent, m);
    if (p.type === 'Mesh') found.meshes.push({ prim: p, world });
    else if (p.type === 'BasisCurves') found.curves.push({ prim: p, world });
    else if (p.type === 'NurbsCurves' || p.type === 'HermiteCurves') found.skipped.push(`${p.type} ${p.path}`);
    collect(p.children, world, found);
  }
}

const UNIT_OF_MPU: Record<number, Units> = { 0.001: 'mm', 0.01: 'cm', 0.1: 'dm', 1: 'm', 0.0254: 'in' };

function stageFrame(meta: Readonly<Record<string, unknown>>): {
  frame: Affine;
  note: string;
  units: Units;
  upAxis: UpAxis;
} {
  const mpu = meta.metersPerUnit === undefined ? 0.01 : meta.metersPerUnit;
  if (typeof mpu !== 'number' || !(mpu > 0) || !Number.isFinite(mpu))
    throw new UsdaError('the stage metersPerUnit is not a positive number');
  const up = meta.upAxis === undefined ? 'Y' : meta.upAxis;
  if (up !== 'Y' && up !== 'Z') throw new UsdaError(`the stage upAxis ${JSON.stringify(up)} is neither Y nor Z`);
  const s = mpu * 100;
  // +Z up turns as a mesh file's +Z does: (x, y, z) -> (x, z, -y)
  const frame = up === 'Z' ? [s, 0, 0, 0, 0, 0, s, 0, 0, -s, 0, 0] : [s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0];
  return {
    frame,
    note: `read as ${mpu === 0.01 ? 'centimetres' : `${mpu} m per unit`}, +${up} up`,
    units: UNIT_OF_MPU[mpu] ?? 'cm',
    upAxis: up === 'Z' ? '+Z' : '+Y',
  };
}

function readMeshes(found: Found, frame: Affine): TriMesh {
  const pos: number[] = [];
  const idx: number[] = [];
  for (const { prim, world } of found.meshes) {
    const m = mul(frame, world);
    const pts = numbersOf(prim.attributes.get('points'), 3);
    const counts = numbersOf(prim.attributes.get('faceVertexCounts'), 1);
    const fvi = numbersOf(prim.attributes.get('faceVertexIndices'), 1);
    if (!pts || !counts || !fvi)
      throw new UsdaError(`${prim.path}: a Mesh needs points, faceVertexCounts and faceVertexIndices`);
    const nv = pts.length / 3;
    const base = pos.length / 3;
    for (let i = 0; i < pts.length; i += 3) {
      const p = apply(m, pts[i]!, pts[i + 1]!, pts[i + 2]!);
      if (!within(p))
        throw new UsdaError(
          `${prim.path}: vertex ${i / 3} is at (${p.map((v) => +v.toPrecision(6)).join(', ')}) cm; coordinates are within ±${MAX_COORDINATE_CM} cm`,
        );
      pos.push(...p);
    }
    let o = 0;
    for (const n of counts) {
      if (!Number.isInteger(n) || n < 0 || o + n > fvi.length)
        throw new UsdaError(`${prim.path}: faceVertexCounts do not match faceVertexIndices`);
      for (let k = 1; k + 1 < n; k++)
        for (const v of [fvi[o]!, fvi[o + k]!, fvi[o + k + 1]!]) {
          if (!Number.isInteger(v) || v < 0 || v >= nv)
            throw new UsdaError(`${prim.path}: a face uses vertex ${v}, but the mesh has ${nv}`);
          idx.push(base + v);
        }
      o += n;
    }
    if (idx.length / 3 > PROJECT_LIMITS.maxTriangles)
      throw new UsdaError(
        `the meshes have more than ${PROJECT_LIMITS.maxTriangles.toLocaleString('en')} triangles (the limit)`,
      );
    if (pos.length / 3 > PROJECT_LIMITS.maxVertices)
      throw new UsdaError(
        `the meshes have more than ${PROJECT_LIMITS.maxVertices.toLocaleString('en')} vertices (the limit)`,
      );
  }
  try {
    return validateMesh(
      { positions: new Float32Array(pos), indices: new Uint32Array(idx) },
      PROJECT_LIMITS.maxTriangles,
    );
  } catch (e) {
    throw new UsdaError(`its mesh: ${(e as MeshError).message}`);
  }
}

/** Vertex and triangle counts of the default heads (a test holds them to the generators). */
export const DEFAULT_HEAD_COUNTS = { first: [24436, 48732], mannequin: [26712, 53420] } as const;

/**
 * The default head this mesh is (same vertices within 1e-4 cm), if it is one: then the project
 * names that head, as the exported one did, rather than embedding its rounded copy.
 */
function defaultHeadOf(mesh: TriMesh): { ref: SurfaceRef; surface: Surface } | null {
  const n = mesh.positions.length;
  for (const head of ['first', 'mannequin'] as const) {
    const [nv, nt] = DEFAULT_HEAD_COUNTS[head];
    if (n !== nv * 3 || mesh.indices.length !== nt * 3) continue; // only build a head that may match
    const built = defaultSurface(head);
    const at = built.mesh.positions;
    let same = true;
    for (let i = 0; i < n && same; i++) same = Math.abs(at[i]! - mesh.positions[i]!) <= 1e-4;
    if (same) return { ref: headRef(head), surface: built.surface };
  }
  return null;
}

/** Per-curve values of a uniform (or constant) primvar with `tuple` numbers each, or null. */
function perCurve(a: UsdaAttribute | undefined, curves: number, tuple: number): number[] | null {
  const v = numbersOf(a, tuple);
  if (!v) return null;
  const interp = a!.meta.interpolation;
  // a primvar without interpolation is constant (USD's default): one value for every curve
  if (interp === 'constant' || interp === undefined) {
    if (v.length < tuple) return null;
    const out: number[] = [];
    for (let c = 0; c < curves; c++) out.push(...v.slice(0, tuple));
    return out;
  }
  return v.length === curves * tuple ? v : null;
}

/** The first of these attributes the prim has, and its name. */
function firstOf(p: UsdaPrim, names: readonly string[]): { name: string; attr: UsdaAttribute } | undefined {
  for (const name of names) {
    const attr = p.attributes.get(name);
    if (attr) return { name, attr };
  }
  return undefined;
}

const primvarOf = (p: UsdaPrim, f: ClusterPrimvar<keyof Cluster>) =>
  firstOf(p, f.plain ? [`primvars:${f.name}`] : primvarNames(f.name));
const propertyOf = (p: UsdaPrim, name: string) => firstOf(p, propertyNames(name))?.attr;
const hasIds = (p: UsdaPrim): boolean => primvarOf(p, CLUSTER_PRIMVARS.id) !== undefined;
const hasRecord = (p: UsdaPrim): boolean => propertyOf(p, RECORD_PROPERTY) !== undefined;

function isTwoCm(pts: readonly Vec3[]): boolean {
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1]!,
      b = pts[i]!;
    const d = Math.sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2 + (b[2] - a[2]) ** 2);
    const last = i === pts.length - 1;
    if (last ? d > SEGMENT_CM + SEGMENT_SLACK_CM || d < 1e-6 : Math.abs(d - SEGMENT_CM) > SEGMENT_SLACK_CM)
      return false;
  }
  return true;
}

/** A curves prim's curves in cm and +Y up: each curve's points, and the file's indices of them. */
interface CurvesRead {
  readonly prim: UsdaPrim;
  /** The world transform's linear part (directions turn by it). */
  readonly lin: Affine;
  /** Number of points in the file (per-vertex primvars have one value each). */
  readonly filePoints: number;
  readonly curves: readonly { readonly points: Vec3[]; readonly at: readonly number[] }[];
}

function readCurves(prim: UsdaPrim, world: Affine, frame: Affine, before: number): CurvesRead {
  const m = mul(frame, world);
  const counts = numbersOf(prim.attributes.get('curveVertexCounts'), 1);
  const pts = numbersOf(prim.attributes.get('points'), 3);
  if (!counts || !pts) throw new UsdaError(`${prim.path}: BasisCurves need curveVertexCounts and points`);
  const total = counts.reduce((a, b) => a + b, 0);
  if (!counts.every((n) => Number.isInteger(n) && n >= 0) || total * 3 !== pts.length)
    throw new UsdaError(`${prim.path}: curveVertexCounts add up to ${total} points, but it has ${pts.length / 3}`);
  if (before + counts.length > MAX_CLUSTERS && (hasIds(prim) || !prim.attributes.has('primvars:clusterIndex')))
    throw new UsdaError(
      `it holds more than ${MAX_CLUSTERS.toLocaleString('en')} curves, the most clusters a hairstyle has; export guides, not every strand`,
    );
  const type = textOf(prim.attributes.get('type')) ?? 'cubic';
  const basis = textOf(prim.attributes.get('basis')) ?? 'bezier';
  const wrap = textOf(prim.attributes.get('wrap')) ?? 'nonperiodic';
  if (wrap === 'periodic') throw new UsdaError(`${prim.path}: closed (periodic) curves are not hair`);
  const curves: { points: Vec3[]; at: number[] }[] = [];
  let o = 0;
  for (const n of counts) {
    const start = o;
    o += n;
    let at = Array.from({ length: n }, (_, k) => start + k);
    if (type === 'cubic' && basis === 'bezier') at = at.filter((_, k) => k % 3 === 0);
    else if (type === 'cubic' && wrap === 'nonperiodic' && basis === 'catmullRom' && n >= 4) at = at.slice(1, -1);
    curves.push({ points: at.map((i) => apply(m, pts[i * 3]!, pts[i * 3 + 1]!, pts[i * 3 + 2]!)), at });
  }
  return {
    prim,
    lin: [m[0]!, m[1]!, m[2]!, 0, m[4]!, m[5]!, m[6]!, 0, m[8]!, m[9]!, m[10]!, 0],
    filePoints: total,
    curves,
  };
}

const finite = (pts: readonly Vec3[]): boolean => pts.every((p) => p.every(Number.isFinite));
/** Within the coordinates a project holds (finite). */
const within = (p: Vec3): boolean => p.every((v) => Math.abs(v) <= MAX_COORDINATE_CM);

/** Refuses a curve with a point outside the coordinates a project holds (before anything is made of it). */
function checkWithin(pts: readonly Vec3[], where: string): void {
  const bad = pts.findIndex((p) => !within(p));
  if (bad >= 0)
    throw new UsdaError(
      `${where}: point ${bad} is at (${pts[bad]!.map((v) => +v.toPrecision(6)).join(', ')}) cm; coordinates are within ±${MAX_COORDINATE_CM} cm`,
    );
}

function unit(v: Vec3): Vec3 {
  const l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 1e-12 && Number.isFinite(l) ? [v[0] / l, v[1] / l, v[2] / l] : v;
}

/** Each curve's points within this of the record's (cm): the record's exact points are taken. */
const RECORD_POINT_SLACK_CM = 1e-3;

function samePoints(exact: unknown, read: readonly Vec3[]): exact is Vec3[] {
  return (
    Array.isArray(exact) &&
    exact.length === read.length &&
    exact.every(
      (p, i) =>
        Array.isArray(p) &&
        p.length === 3 &&
        p.every((v, k) => typeof v === 'number' && Math.abs(v - read[i]![k]!) <= RECORD_POINT_SLACK_CM),
    )
  );
}

/** A cluster from fields that may be exact (the record's, a file of ours): taken as they are when
 * they obey every rule a project file enforces, otherwise repaired by makeCluster. */
function clusterOf(fields: Record<string, unknown>): Cluster {
  const f = { ...fields };
  if (f.clump === 0) delete f.clump; // absent is 0, as makeCluster writes it
  if (Array.isArray(f.strandLengths) && !f.strandLengths.some((x) => x < 1)) delete f.strandLengths;
  const r = clusterSchema.safeParse(f);
  return r.success ? clusterFromData(r.data) : makeCluster(f as unknown as ClusterInput);
}

/** How far the roots were moved, and where the first refused one is. */
class RootRule {
  moved = 0;
  nearest = Infinity;
  farthest = 0;
  constructor(private readonly surface: Surface) {}

  /**
   * The curve with its root on the surface: within ROOT_SLACK_CM the root point alone is put on
   * it (a file's rounding; `exact` curves are kept as they are), further off the whole curve is
   * moved (its segments, twist and pins stay), beyond MAX_ROOT_OFFSET_CM it is refused.
   */
  onto(curve: Vec3[], where: string, exact: boolean): { points: Vec3[]; normal: Vec3 } {
    const hit = this.surface.closestPoint(curve[0]!);
    const p: Vec3 = [hit.point[0], hit.point[1], hit.point[2]];
    if (hit.distance <= ROOT_SLACK_CM) {
      if (!exact) curve[0] = p;
      return { points: curve, normal: [...hit.normal] as Vec3 };
    }
    if (!(hit.distance <= MAX_ROOT_OFFSET_CM))
      throw new UsdaError(
        `${where}: its root is ${hit.distance.toFixed(2)} cm from the surface (more than ${MAX_ROOT_OFFSET_CM} cm): this hair was not made on this mesh`,
      );
    this.moved++;
    this.nearest = Math.min(this.nearest, hit.distance);
    this.farthest = Math.max(this.farthest, hit.distance);
    const cl = movedRoot({ points: curve }, p);
    return { points: cl.points as Vec3[], normal: [...hit.normal] as Vec3 };
  }

  note(): string | null {
    return rootsNote({ clusters: [], moved: this.moved, nearest: this.nearest, farthest: this.farthest });
  }
}

/** What the reading of one file found, beside its clusters. */
interface Findings {
  readonly notes: string[];
  /** Cluster fields of ours no curve had (defaults used). */
  readonly missing: Set<string>;
  /** Fields a curve had that differ from the record (changed in another program: the file's value used). */
  readonly changed: Set<string>;
  /** Cluster ids the file gave, so far. */
  readonly ids: Set<number>;
  /** Clusters whose seed the file did not give (a renumbered one gets its new id's). */
  readonly unseeded: WeakSet<Cluster>;
  resampled: number;
  dropped: number;
  /** Curves cut at MAX_CONTROL_POINTS. */
  cut: number;
  blenderSpelling: boolean;
}

/** The record of a prim, by cluster id; null (with a note) when there is none or it cannot be read. */
function recordOf(prim: UsdaPrim, f: Findings): Map<number, Cluster> | null {
  const all = recordClusters(prim, f);
  if (!all) return null;
  const byId = new Map<number, Cluster>();
  const bad: string[] = [];
  all.forEach((raw, i) => {
    const r = clusterSchema.safeParse(raw);
    if (!r.success) bad.push(`cluster ${i}: ${issuesText(raw, r.error.issues)}`);
    else if (!byId.has(r.data.id)) byId.set(r.data.id, clusterFromData(r.data));
  });
  if (bad.length)
    f.notes.push(
      `${bad.length} of the clusters in its record are not read (${bad[0]}${bad.length > 1 ? '; ...' : ''}): their curves' own values used`,
    );
  return byId;
}

function recordClusters(prim: UsdaPrim, f: Findings): Record<string, unknown>[] | null {
  const a = propertyOf(prim, RECORD_PROPERTY);
  if (!a) return null;
  const text = textOf(a);
  const r = text === undefined ? 'it is not a string' : readClusterRecord(text);
  if (typeof r === 'string') {
    f.notes.push(`the cluster record of ${prim.path} (hairsketch:clusters) is not read: ${r}`);
    return null;
  }
  if (r.unknown.length)
    f.notes.push(`the cluster record holds fields this hairsketch does not know (${r.unknown.join(', ')}): left out`);
  return r.clusters;
}

/** Clusters from a curves prim with one curve per cluster: our guides (exact, or through Blender), or anyone's hair curves. */
function guideClusters(c: CurvesRead, ours: boolean, rule: RootRule, f: Findings, out: Cluster[]): void {
  const { prim } = c;
  const nc = c.curves.length;
  // every primvar of ours the prim has, checked for size
  const values = new Map<string, number[]>();
  for (const k of PRIMVAR_FIELDS) {
    const spec = CLUSTER_PRIMVARS[k] as ClusterPrimvar<keyof Cluster>;
    const found = primvarOf(prim, spec);
    if (!found) continue;
    if (found.name.startsWith('primvars:hairsketch_')) f.blenderSpelling = true;
    const v =
      spec.per === 'vertex'
        ? ((n) => (n && n.length === c.filePoints * spec.tuple ? n : null))(numbersOf(found.attr, spec.tuple))
        : perCurve(found.attr, nc, spec.tuple);
    if (v) values.set(k, v);
    else {
      const n = numbersOf(found.attr)?.length;
      f.notes.push(
        `${found.name.slice(9)} is not read: ${n === undefined ? 'not numbers' : `${n} values`} for ${spec.per === 'vertex' ? `${c.filePoints} points` : `${nc} curves`}${spec.tuple > 1 ? ` (${spec.tuple} each)` : ''}`,
      );
    }
  }
  const record = recordOf(prim, f);
  if (ours && !record && f.blenderSpelling)
    f.notes.push(
      'no exact record of the clusters in the file (hairsketch:clusters): parameters read at float precision',
    );

  for (let ci = 0; ci < nc; ci++) {
    const { points: read, at } = c.curves[ci]!;
    if (read.length < 2 || !finite(read)) {
      f.dropped++;
      continue;
    }
    checkWithin(read, `${prim.path} curve ${ci}`);
    // what the file says for each field of ours
    const file: Partial<Record<keyof Cluster, unknown>> = {};
    for (const [k, v] of values) {
      const spec = CLUSTER_PRIMVARS[k as keyof typeof CLUSTER_PRIMVARS] as ClusterPrimvar<keyof Cluster>;
      const raw = spec.per === 'vertex' ? at.map((i) => v[i]!) : v.slice(ci * spec.tuple, (ci + 1) * spec.tuple);
      let value = spec.read(raw);
      if (spec.direction) {
        const d = value as Vec3;
        value = unit(apply(c.lin, d[0], d[1], d[2]));
      }
      file[k as keyof Cluster] = value;
    }
    const fileId = file.id as number | undefined;
    const rec = fileId !== undefined ? record?.get(fileId) : undefined;
    const where = `${prim.path} curve ${ci}`;
    // points: the record's exact ones while the curve still says them
    const exact = rec !== undefined && samePoints(rec.points, read);
    const placed = rule.onto(exact ? rec.points.map((p) => [p[0], p[1], p[2]] as Vec3) : read, where, exact);
    let points = placed.points;
    let perPoint = true; // twist and pins still belong to these points
    if (!exact && !isTwoCm(points)) {
      points = resample(points);
      f.resampled++;
      perPoint = false;
    }
    if (points.length < 2) {
      f.dropped++;
      continue;
    }
    if (points.length > MAX_CONTROL_POINTS) f.cut++;
    const fields: Record<string, unknown> = { points: points.slice(0, MAX_CONTROL_POINTS) };
    for (const k of PRIMVAR_FIELDS) {
      if (k === 'id' || (!perPoint && (k === 'twist' || k === 'pins'))) continue;
      const fv = file[k];
      const rv: unknown = rec ? (rec[k] ?? (k === 'clump' ? 0 : undefined)) : undefined;
      if (rv !== undefined && (fv === undefined || sameAtFloat(rv, fv))) fields[k] = rv;
      else if (fv !== undefined) {
        fields[k] = fv;
        if (rv !== undefined) f.changed.add(CLUSTER_PRIMVARS[k].name);
      } else if (ours) f.missing.add(CLUSTER_PRIMVARS[k].name);
    }
    if (rec?.strandLengths !== undefined) fields.strandLengths = rec.strandLengths;
    fields.rootNormal ??= placed.normal;
    fields.colour ??= DEFAULT_COLOUR;
    let cid = fileId ?? 0;
    if (!Number.isInteger(cid) || cid < 1 || cid > MAX_CLUSTER_ID || f.ids.has(cid)) cid = 0;
    const cluster = clusterOf({ ...fields, id: cid || 1 });
    if (fields.seed === undefined) f.unseeded.add(cluster);
    if (cid) f.ids.add(cid);
    out.push(cid ? cluster : { ...cluster, id: -1 - out.length }); // numbered once every file id is known
  }
}

/**
 * Clusters from a strands file of ours (one curve per strand, `clusterIndex` per curve) without a
 * cluster record: each cluster's strands are the run of curves with its index (clusters first, in
 * order; the fill's strands follow), its curve their mean, its radius how far their roots spread,
 * its density their number. Returns how many fill strands there were.
 */
function strandClusters(c: CurvesRead, rule: RootRule, f: Findings, out: Cluster[]): number {
  const nc = c.curves.length;
  const index = perCurve(c.prim.attributes.get('primvars:clusterIndex'), nc, 1)!;
  const colour = perCurve(c.prim.attributes.get('primvars:displayColor'), nc, 3);
  const runs: { index: number; curves: number[] }[] = [];
  let fill = 0;
  for (let k = 0; k < nc; k++) {
    const i = index[k]!;
    const last = runs[runs.length - 1];
    if (fill === 0 && last && i === last.index) last.curves.push(k);
    else if (fill === 0 && (!last || i > last.index) && Number.isInteger(i) && i >= 0)
      runs.push({ index: i, curves: [k] });
    else fill++;
  }
  if (runs.length > MAX_CLUSTERS)
    throw new UsdaError(
      `its strands belong to ${runs.length} clusters; the limit is ${MAX_CLUSTERS.toLocaleString('en')}`,
    );
  for (const run of runs) {
    const n = c.curves[run.curves[0]!]!.points.length;
    const strands = run.curves.map((k) => c.curves[k]!.points).filter((p) => p.length === n && finite(p));
    for (const s of strands) checkWithin(s, `${c.prim.path} cluster ${run.index}`);
    if (n < 2 || strands.length === 0) {
      f.dropped++;
      continue;
    }
    const mean: Vec3[] = [];
    for (let j = 0; j < n; j++) {
      let x = 0,
        y = 0,
        z = 0;
      for (const s of strands) {
        x += s[j]![0];
        y += s[j]![1];
        z += s[j]![2];
      }
      mean.push([x / strands.length, y / strands.length, z / strands.length]);
    }
    const placed = rule.onto(mean, `${c.prim.path} cluster ${run.index}`, false);
    const root = placed.points[0]!;
    // roots lie uniformly in the disc of the radius: their mean squared distance is r^2 / 2
    let d2 = 0;
    for (const s of strands) d2 += (s[0]![0] - root[0]) ** 2 + (s[0]![1] - root[1]) ** 2 + (s[0]![2] - root[2]) ** 2;
    const spread = Math.sqrt((2 * d2) / strands.length);
    const points = resample(placed.points);
    if (points.length < 2) {
      f.dropped++;
      continue;
    }
    const k0 = run.curves[0]!;
    out.push(
      makeCluster({
        id: run.index + 1,
        points,
        radius: spread,
        density: Math.min(1, strands.length / MAX_STRANDS),
        rootNormal: placed.normal,
        colour: colour ? [colour[k0 * 3]!, colour[k0 * 3 + 1]!, colour[k0 * 3 + 2]!] : DEFAULT_COLOUR,
      }),
    );
  }
  f.notes.push(
    `${out.length} clusters rebuilt from the ${nc - fill} strands of ${c.prim.path} (no guides or cluster record in it): curves from the strands' mean, radius and density estimated; no twist, frizz, clump, pins, seeds or strand cuts`,
  );
  return fill;
}

/** The hairstyle's settings a file of ours carries (next id, active colour, fill), each checked. */
function settingsOf(prim: UsdaPrim | undefined, ours: boolean, f: Findings) {
  const num = (name: string): number | undefined => {
    const v = prim ? propertyOf(prim, name)?.value : undefined;
    return typeof v === 'number' ? v : undefined;
  };
  const nextId = num(NEXT_ID_PROPERTY);
  const colourAttr = prim ? propertyOf(prim, ACTIVE_COLOUR_PROPERTY) : undefined;
  const col = numbersOf(colourAttr, 3);
  let activeColour: Colour | undefined;
  if (col && col.length === 3 && col.every((v) => v >= 0 && v <= 1)) activeColour = [col[0]!, col[1]!, col[2]!];
  else if (colourAttr) f.notes.push('hairsketch:activeColour is not read (expected 3 numbers from 0 to 1)');
  // every key under fill:, booleans and numbers
  const fill: Record<string, boolean | number> = {};
  for (const [name, a] of prim?.attributes ?? []) {
    const key = propertyNames(FILL_PREFIX)
      .map((p) => (name.startsWith(p) ? name.slice(p.length) : null))
      .find((k) => k);
    if (!key || key in fill) continue;
    if (a.type === 'bool' && (typeof a.value === 'boolean' || typeof a.value === 'number'))
      fill[key] = a.value === true || a.value === 1;
    else if (typeof a.value === 'number' && Number.isFinite(a.value)) fill[key] = a.value;
    else f.notes.push(`hairsketch:fill:${key} is not read (expected a number or a bool)`);
  }
  let setting: FillSetting | undefined;
  if (Object.keys(fill).length) {
    if (typeof fill.on !== 'boolean' || typeof fill.density !== 'number' || !(fill.density >= 0 && fill.density <= 1))
      f.notes.push('the fill setting is not read (it needs fill:on, a bool, and fill:density, 0 to 1): fill off');
    else setting = fill as unknown as FillSetting;
  } else if (ours && prim && nextId === undefined)
    f.notes.push('the file holds no fill setting (an older hairsketch wrote it): fill off');
  return { nextId, activeColour, fill: setting };
}

/** Opens a .usda text as a project: its mesh (or the default head it is) and its hair as clusters. */
export function importUsdGuides(text: string, fileName: string): GuidesImport {
  const layer = readUsda(text);
  const found: Found = { meshes: [], curves: [], skipped: [] };
  const { frame, note, units, upAxis } = stageFrame(layer.meta);
  collect(layer.prims, IDENTITY, found);
  const notes: string[] = [note];
  const unread = [...layer.unread, ...found.skipped.map((s) => `${s} (only BasisCurves are read)`)];
  const unreadText = unread.length
    ? `; not read: ${unread.slice(0, 3).join(', ')}${unread.length > 3 ? ', ...' : ''}`
    : '';
  if (found.meshes.length === 0)
    throw new UsdaError(`it holds no Mesh to grow the hair on (export the head with the curves)${unreadText}`);
  const mesh = readMeshes(found, frame);
  if (found.curves.length === 0) throw new UsdaError(`it holds no BasisCurves (hair curves)${unreadText}`);
  if (unread.length) notes.push(`not read: ${unread.join(', ')}`);
  const head = defaultHeadOf(mesh);
  const surface = head ? head.surface : new Surface(mesh);
  const rule = new RootRule(surface);
  const f: Findings = {
    notes,
    missing: new Set(),
    changed: new Set(),
    ids: new Set(),
    unseeded: new WeakSet(),
    resampled: 0,
    dropped: 0,
    cut: 0,
    blenderSpelling: false,
  };

  // What the file is: guides of ours (a curve per cluster with its id), a strands file of ours
  // (its cluster record, or one curve per strand with its cluster's index), or anyone's hair curves.
  const guides = found.curves.filter(({ prim }) => hasIds(prim));
  const recorded = found.curves.find(({ prim }) => hasRecord(prim));
  const indexed = found.curves.filter(({ prim }) => prim.attributes.has('primvars:clusterIndex'));
  const kind = guides.length ? 'guides' : recorded ? 'recorded' : indexed.length ? 'strands' : 'curves';
  const clusters: Cluster[] = [];
  let fillStrands = 0;
  let settingsPrim: UsdaPrim | undefined;
  if (kind === 'recorded') {
    // a strands file of ours: the clusters are in its record, exactly (the strands are made from them)
    const { prim } = recorded!;
    settingsPrim = prim;
    const all = recordClusters(prim, f);
    if (!all)
      throw new UsdaError(`${prim.path}: its cluster record cannot be read, and a strands file holds no guides`);
    if (all.length > MAX_CLUSTERS)
      throw new UsdaError(
        `its cluster record holds ${all.length} clusters; the limit is ${MAX_CLUSTERS.toLocaleString('en')}`,
      );
    all.forEach((raw, i) => {
      const r = clusterSchema.safeParse(raw);
      if (!r.success)
        throw new UsdaError(
          `${prim.path}: its cluster record's ${issuesText(raw, r.error.issues).replace(/^/, `cluster ${i}: `)}`,
        );
      const c = clusterFromData(r.data);
      const placed = rule.onto(
        c.points.map((p) => [p[0], p[1], p[2]] as Vec3),
        `${prim.path} cluster ${i}`,
        true,
      );
      clusters.push(placed.points[0] === c.points[0] ? c : { ...c, points: placed.points });
    });
    const strands = numbersOf(prim.attributes.get('curveVertexCounts'), 1)?.length ?? 0;
    notes.push(
      `${clusters.length} clusters from the record hairsketch wrote with these ${strands} strands (the strands themselves are made again from them)`,
    );
  } else {
    const prims = kind === 'guides' ? guides : kind === 'strands' ? indexed.slice(0, 1) : found.curves;
    settingsPrim = prims[0]?.prim;
    for (const { prim, world } of prims) {
      const c = readCurves(prim, world, frame, clusters.length);
      if (kind === 'strands') fillStrands += strandClusters(c, rule, f, clusters);
      else guideClusters(c, kind === 'guides', rule, f, clusters);
    }
    if (kind === 'strands' && indexed.length > 1) notes.push(`only the strands of ${indexed[0]!.prim.path} are read`);
  }
  if (clusters.length === 0) throw new UsdaError('none of its curves has two points 1 cm apart or more');
  if (kind === 'curves')
    notes.push('hair curves from another program: each curve is a cluster with the default parameters');

  // cluster ids: the file's where it has them, the rest numbered after them
  let next = Math.max(0, ...clusters.map((c) => c.id)) + 1;
  const numbered = clusters.map((c) => {
    if (c.id > 0) return c;
    const id = next++;
    return { ...c, id, seed: f.unseeded.has(c) ? seedOf(id) : c.seed };
  });
  const settings = settingsOf(settingsPrim, kind === 'guides' || kind === 'recorded', f);
  if (settings.nextId !== undefined) {
    if (Number.isInteger(settings.nextId) && settings.nextId >= next && settings.nextId <= MAX_CLUSTER_ID + 1)
      next = settings.nextId;
    else notes.push(`hairsketch:nextId ${settings.nextId} is not read (it must be an integer above every cluster id)`);
  }
  let fill = settings.fill;
  if (!fill && fillStrands > 0) {
    fill = DEFAULT_FILL;
    notes.push(`its ${fillStrands} fill strands are not read: fill turned on at density ${DEFAULT_FILL.density}`);
  }
  if (f.missing.size) notes.push(`not in the file, so the defaults are used: ${[...f.missing].join(', ')}`);
  if (f.changed.size)
    notes.push(
      `changed since hairsketch wrote the file (the file's values used, at its precision): ${[...f.changed].join(', ')}`,
    );
  const moved = rule.note();
  if (moved) notes.push(moved);
  if (f.resampled)
    notes.push(
      `${f.resampled} curve${f.resampled > 1 ? 's' : ''} resampled to 2 cm segments${kind === 'guides' ? ' (their twist and pins dropped)' : ''}`,
    );
  if (f.cut)
    notes.push(
      `${f.cut} curve${f.cut > 1 ? 's' : ''} cut at ${MAX_CONTROL_POINTS} control points (the most a cluster has)`,
    );
  if (f.dropped) notes.push(`${f.dropped} curve${f.dropped > 1 ? 's' : ''} shorter than 1 cm left out`);

  // the limits a project load checks, said for what this file is
  const budget = overBudget(numbered);
  if (budget) {
    const t = strandTotals(numbered);
    throw new UsdaError(
      kind === 'curves'
        ? `its ${numbered.length} curves, as clusters of ${Math.round(t.strands / numbered.length)} strands each, make ${t.strands} strands; a hairstyle holds at most ${HAIR_BUDGET.maxStrands} (and ${HAIR_BUDGET.maxStrandPoints} strand points): open guide curves (one per lock), not every strand`
        : budget.replace(/^clusters: /, ''),
    );
  }

  const style: Hairstyle = {
    surface: head ? head.ref : { kind: 'mesh', name: fileName, hash: meshHash(mesh) },
    clusters: numbered,
    nextId: next,
    ...(fill ? { fill } : {}),
  };
  const embedded: EmbeddedMesh | undefined = head
    ? undefined
    : { mesh, name: fileName, sourceUnits: units, sourceUpAxis: upAxis };
  const camera = nearEnough(framingCamera(surface.mesh, defaultCamera()));
  const project: Project = {
    style,
    camera,
    activeColour: settings.activeColour ?? numbered[0]!.colour,
    ...(embedded ? { mesh: embedded } : {}),
  };
  // never a project that Load would refuse: it must save and load again
  const again = loadProject(saveProject(project));
  if (!again.ok) throw new UsdaError(`the hairstyle it holds is not one hairsketch can open: ${again.error}`);
  const lost = Object.keys(fill ?? {}).filter((k) => !(k in (again.project.style.fill ?? {})));
  if (lost.length) notes.push(`fill ${lost.join(', ')}: not kept in project files by this hairsketch`);
  return { project, notes };
}

/** The camera, its eye moved towards the target until within the coordinates a project holds (a huge mesh). */
function nearEnough(c: Camera): Camera {
  const d = c.eye.map((v, i) => v - c.target[i]!) as unknown as Vec3;
  let s = 1;
  for (let i = 0; i < 3; i++)
    if (Math.abs(c.eye[i]!) > MAX_COORDINATE_CM && d[i] !== 0)
      s = Math.min(s, (Math.sign(d[i]) * MAX_COORDINATE_CM - c.target[i]!) / d[i]!);
  if (s === 1) return c;
  const eye: Vec3 = [c.target[0] + d[0] * s, c.target[1] + d[1] * s, c.target[2] + d[2] * s];
  return { ...c, eye };
}

/** The seed makeCluster gives a cluster of this id (curves from other tools carry none). */
const seedOf = (id: number): number => Math.imul(id, 2654435761) >>> 0;
