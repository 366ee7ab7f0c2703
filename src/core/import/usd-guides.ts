// Opens a .usda guides file as clusters on its mesh: hairsketch's own `USD guides` export, or
// hair curves from Blender (any BasisCurves with a Mesh beside them). Points go to cm and +Y up
// (the stage's metersPerUnit and upAxis, every prim's transform), each curve's root snaps to
// the surface, control points are resampled to 2 cm (a curve already in 2 cm segments is kept
// as it is), and colours and cluster parameters come from hairsketch's primvars when present.
import { type Cluster, type Colour, DEFAULT_COLOUR, makeCluster } from '../hair/cluster.ts';
import { MAX_CLUSTERS, MAX_CONTROL_POINTS, SEGMENT_CM } from '../hair/constants.ts';
import { resample } from '../hair/curve.ts';
import type { Hairstyle, SurfaceRef } from '../hair/hairstyle.ts';
import { sincos } from '../math/trig.ts';
import type { Vec3 } from '../math/vec3.ts';
import { defaultSurface } from '../surface/default-heads.ts';
import { headRef } from '../profile/profile.ts';
import { type MeshError, type TriMesh, validateMesh } from '../surface/mesh.ts';
import { Surface } from '../surface/surface.ts';
import { defaultCamera } from '../view/camera.ts';
import { meshHash } from '../formats/mesh-hash.ts';
import type { EmbeddedMesh, Project } from '../formats/project.ts';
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
    for (let i = 0; i < pts.length; i += 3) pos.push(...apply(m, pts[i]!, pts[i + 1]!, pts[i + 2]!));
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
    if (idx.length / 3 > 1_000_000) throw new UsdaError('the meshes have more than 1,000,000 triangles (the limit)');
  }
  try {
    return validateMesh({ positions: new Float32Array(pos), indices: new Uint32Array(idx) }, 1_000_000);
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
  if (interp === 'constant' || v.length === tuple) {
    const out: number[] = [];
    for (let c = 0; c < curves; c++) out.push(...v.slice(0, tuple));
    return out;
  }
  return v.length === curves * tuple ? v : null;
}

const pv = (p: UsdaPrim, name: string): UsdaAttribute | undefined => p.attributes.get(`primvars:${name}`);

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

/** Opens a .usda text as a project: its mesh (or the default head it is) and one cluster per curve. */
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
  const ours = found.curves.some(({ prim }) => pv(prim, 'hairsketch:clusterId'));

  const clusters: Cluster[] = [];
  const usedIds = new Set<number>();
  let resampled = 0,
    dropped = 0;
  for (const { prim, world } of found.curves) {
    // hairsketch's own file: its guides hold the clusters; its strands prim is not more clusters
    if (ours && !pv(prim, 'hairsketch:clusterId')) continue;
    const m = mul(frame, world);
    const counts = numbersOf(prim.attributes.get('curveVertexCounts'), 1);
    const pts = numbersOf(prim.attributes.get('points'), 3);
    if (!counts || !pts) throw new UsdaError(`${prim.path}: BasisCurves need curveVertexCounts and points`);
    if (counts.reduce((a, b) => a + b, 0) * 3 !== pts.length)
      throw new UsdaError(
        `${prim.path}: curveVertexCounts add up to ${counts.reduce((a, b) => a + b, 0)} points, but it has ${pts.length / 3}`,
      );
    if (clusters.length + counts.length > MAX_CLUSTERS)
      throw new UsdaError(
        `it holds more than ${MAX_CLUSTERS.toLocaleString('en')} curves, the most clusters a hairstyle has; export guides, not every strand`,
      );
    const type = textOf(prim.attributes.get('type')) ?? 'cubic';
    const basis = textOf(prim.attributes.get('basis')) ?? 'bezier';
    const wrap = textOf(prim.attributes.get('wrap')) ?? 'nonperiodic';
    if (wrap === 'periodic') throw new UsdaError(`${prim.path}: closed (periodic) curves are not hair`);
    const nc = counts.length;
    const id = perCurve(pv(prim, 'hairsketch:clusterId'), nc, 1);
    const colour = perCurve(pv(prim, 'displayColor'), nc, 3);
    const normal = perCurve(pv(prim, 'hairsketch:rootNormal'), nc, 3);
    const num = (name: string) => perCurve(pv(prim, `hairsketch:${name}`), nc, 1);
    const [radius, density, frizz, clump, seed] = ['radius', 'density', 'frizz', 'clump', 'seed'].map(num);
    const twist = numbersOf(pv(prim, 'hairsketch:twist'), 1);
    const pinned = numbersOf(pv(prim, 'hairsketch:pinned'), 1);
    const perVertex = (v: number[] | null) => (v && v.length === pts.length / 3 ? v : null);
    const tw = perVertex(twist),
      pin = perVertex(pinned);
    const lin = [m[0]!, m[1]!, m[2]!, 0, m[4]!, m[5]!, m[6]!, 0, m[8]!, m[9]!, m[10]!, 0];
    let o = 0;
    for (let c = 0; c < nc; c++) {
      const n = counts[c]!;
      const start = o;
      o += n;
      let idxs = Array.from({ length: n }, (_, k) => start + k);
      if (type === 'cubic' && basis === 'bezier') idxs = idxs.filter((_, k) => k % 3 === 0);
      else if (type === 'cubic' && wrap === 'nonperiodic' && basis === 'catmullRom' && n >= 4) idxs = idxs.slice(1, -1);
      let curve = idxs.map((i) => apply(m, pts[i * 3]!, pts[i * 3 + 1]!, pts[i * 3 + 2]!));
      if (curve.length < 2 || !curve.every((p) => p.every(Number.isFinite))) {
        dropped++;
        continue;
      }
      const hit = surface.closestPoint(curve[0]!);
      curve[0] = [hit.point[0], hit.point[1], hit.point[2]];
      let twists = tw ? idxs.map((i) => tw[i]!) : undefined;
      let pins = pin ? idxs.flatMap((i, k) => (pin[i] ? [k] : [])) : undefined;
      if (!isTwoCm(curve)) {
        curve = resample(curve);
        resampled++;
        twists = undefined; // they were per old point
        pins = undefined;
      }
      if (curve.length < 2) {
        dropped++;
        continue;
      }
      if (curve.length > MAX_CONTROL_POINTS)
        notes.push(`a curve of ${prim.path} was cut at ${MAX_CONTROL_POINTS} points`);
      let cid = id ? id[c]! : 0;
      if (!Number.isInteger(cid) || cid < 1 || cid > 2 ** 31 || usedIds.has(cid)) cid = 0;
      const rn = normal
        ? apply(lin, normal[c * 3]!, normal[c * 3 + 1]!, normal[c * 3 + 2]!)
        : ([...hit.normal] as Vec3);
      const col: Colour = colour ? [colour[c * 3]!, colour[c * 3 + 1]!, colour[c * 3 + 2]!] : DEFAULT_COLOUR;
      clusters.push(
        makeCluster({
          id: cid || -1 - clusters.length, // numbered below once every file id is known
          points: curve,
          ...(twists ? { twist: twists } : {}),
          ...(pins ? { pins } : {}),
          ...(radius ? { radius: radius[c]! } : {}),
          ...(density ? { density: density[c]! } : {}),
          ...(frizz ? { frizz: frizz[c]! } : {}),
          ...(clump ? { clump: clump[c]! } : {}),
          ...(seed ? { seed: seed[c]! >>> 0 } : {}),
          colour: col,
          rootNormal: rn,
        }),
      );
      if (cid) usedIds.add(cid);
    }
  }
  if (clusters.length === 0) throw new UsdaError('none of its curves has two points 1 cm apart or more');
  let next = Math.max(0, ...usedIds) + 1;
  const numbered = clusters.map((c) => (c.id > 0 ? c : { ...c, id: next++, seed: ours ? c.seed : seedOf(next - 1) }));
  if (resampled) notes.push(`${resampled} curve${resampled > 1 ? 's' : ''} resampled to 2 cm segments`);
  if (dropped) notes.push(`${dropped} curve${dropped > 1 ? 's' : ''} shorter than 1 cm left out`);

  const style: Hairstyle = {
    surface: head ? head.ref : { kind: 'mesh', name: fileName, hash: meshHash(mesh) },
    clusters: numbered,
    nextId: next,
  };
  const embedded: EmbeddedMesh | undefined = head
    ? undefined
    : { mesh, name: fileName, sourceUnits: units, sourceUpAxis: upAxis };
  const camera = framingCamera(surface.mesh, defaultCamera());
  const project: Project = {
    style,
    camera,
    activeColour: numbered[0]!.colour,
    ...(embedded ? { mesh: embedded } : {}),
  };
  return { project, notes };
}

/** The seed makeCluster gives a cluster of this id (curves from other tools carry none). */
const seedOf = (id: number): number => Math.imul(id, 2654435761) >>> 0;
