// Any mesh as a surface: OBJ, glTF/GLB, PLY and STL through three.js's loaders (they parse
// from text or an ArrayBuffer, so this runs in Node as well as the page). Everything becomes
// one welded TriMesh in centimetres with +Y up, so the paper's 2 cm segments and 1 cm cluster
// radius keep their real size on the model.
import { type BufferGeometry, Matrix4, Mesh, type Object3D, Vector3, type InstancedMesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { MeshError, validateMesh, type TriMesh } from '../surface/mesh.ts';
import { decodeBase64 } from '../formats/base64.ts';
import { parseJsonText } from '../formats/json-text.ts';
import { quote } from '../formats/project.ts';
import { CM_PER_UNIT, type Units, type UpAxis } from '../formats/units.ts';

export const MESH_LIMITS = {
  maxFileBytes: 200 * 1024 * 1024,
  maxTriangles: 1_000_000,
} as const;

export type MeshFormat = 'obj' | 'gltf' | 'glb' | 'ply' | 'stl';
export const MESH_EXTENSIONS = ['.obj', '.gltf', '.glb', '.ply', '.stl'] as const;

export interface ReadOptions {
  /** Units of the file's numbers; 'auto' (default) guesses from the model's height. */
  readonly units?: Units | 'auto';
  /** Which axis of the file points up (default +Y; +Z for Blender-style files). */
  readonly upAxis?: UpAxis;
}

export interface LoadedMesh {
  /** Welded triangles in cm, +Y up, in the file's own placement (so exports line up with it). */
  readonly mesh: TriMesh;
  readonly name: string;
  readonly format: MeshFormat;
  readonly units: Units;
  /** True when the units were guessed from the height rather than given. */
  readonly unitsGuessed: boolean;
  readonly upAxis: UpAxis;
  /** Height along +Y in cm, after conversion. */
  readonly heightCm: number;
  /** What was repaired on the way (dropped NaN triangles, welded vertices, ...), for the page to show. */
  readonly notes: readonly string[];
}

export function formatOf(name: string, bytes: Uint8Array): MeshFormat | null {
  const lower = name.toLowerCase();
  for (const ext of MESH_EXTENSIONS) if (lower.endsWith(ext)) return ext.slice(1) as MeshFormat;
  const head = new TextDecoder().decode(bytes.subarray(0, 5));
  if (head.startsWith('glTF')) return 'glb';
  if (head.startsWith('ply')) return 'ply';
  if (head.startsWith('solid') || isBinaryStl(bytes)) return 'stl';
  if (/^\s*[#vfogs]/.test(head)) return 'obj';
  return null;
}

const own = (bytes: Uint8Array): ArrayBuffer =>
  (bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength
    ? bytes.buffer
    : bytes.slice().buffer) as ArrayBuffer;

function parseGltf(data: ArrayBuffer | string): Promise<Object3D> {
  return new Promise((resolve, reject) => {
    const loader = new GLTFLoader();
    // Belt and braces behind refuseExternalUris: any URL the loader still asks for resolves to nothing.
    loader.manager.setURLModifier((url) => (url.startsWith('data:') || url.startsWith('blob:') ? url : 'data:,'));
    // A parse that never calls back (a resource it cannot reach) must not hang the page.
    const timer = setTimeout(() => reject(new Error('it did not finish reading within 30 s')), 30_000);
    const done =
      <T>(f: (v: T) => void) =>
      (v: T) => {
        clearTimeout(timer);
        f(v);
      };
    try {
      loader.parse(
        data,
        '',
        done((gltf: { scene: Object3D }) => resolve(gltf.scene)),
        done((e: unknown) => reject(e instanceof Error ? e : new Error(String(e)))),
      );
    } catch (e) {
      done(reject)(e);
    }
  });
}

/** Files given beside a .gltf (its .bin, its pictures), by file name. */
export type GltfResources = ReadonlyMap<string, Uint8Array>;

/**
 * The file a glTF URI names among the files given, or null when it names none. Decided on the
 * URI text alone: a bare relative file name (percent-decoded; no folders, no scheme, no query),
 * never a path or a place to fetch.
 */
export function resourceName(uri: string): string | null {
  let name: string;
  try {
    name = decodeURIComponent(uri);
  } catch {
    return null;
  }
  // biome-ignore lint/suspicious/noControlCharactersInRegex: control characters are what is refused
  if (!name || name === '.' || name === '..' || /[/\\:?#\u0000-\u001f]/.test(name)) return null;
  return name;
}

/**
 * A .gltf whose buffers are data: URIs or files given beside it, repacked as GLB (one binary
 * chunk): three's FileLoader needs browser-only classes to fetch data URIs, and this path is the
 * same everywhere. Pictures in separate files are left out (the surface needs no textures).
 */
function embeddedGltfAsGlb(text: string, resources: GltfResources): ArrayBuffer {
  const json = JSON.parse(text) as {
    buffers?: { uri?: string; byteLength: number }[];
    bufferViews?: { buffer: number; byteOffset?: number }[];
    images?: { uri?: string }[];
    textures?: unknown;
    samplers?: unknown;
    materials?: unknown;
    meshes?: { primitives?: { material?: number }[] }[];
  };
  const chunks: Uint8Array[] = [];
  const offsets: number[] = [];
  let total = 0;
  for (const b of json.buffers ?? []) {
    const m = /^data:[^,]*;base64,(.*)$/s.exec(b.uri ?? '');
    let bytes: Uint8Array | null | undefined;
    if (m) {
      bytes = decodeBase64(m[1]!);
      if (!bytes) throw new MeshError('a glTF buffer holds invalid base64');
    } else {
      const name = b.uri === undefined ? null : resourceName(b.uri);
      bytes = name === null ? undefined : resources.get(name);
      if (!bytes) throw new MeshError('a glTF buffer is neither embedded base64 nor a file given with it');
      if (bytes.length < b.byteLength)
        throw new MeshError(`${name} has ${bytes.length} bytes, but the glTF says its buffer has ${b.byteLength}`);
    }
    offsets.push(total);
    chunks.push(bytes);
    total += (bytes.length + 3) & ~3;
  }
  for (const v of json.bufferViews ?? []) {
    v.byteOffset = (v.byteOffset ?? 0) + (offsets[v.buffer] ?? 0);
    v.buffer = 0;
  }
  json.buffers = total ? [{ byteLength: total }] : [];
  if ((json.images ?? []).some((im) => im?.uri !== undefined && !im.uri.startsWith('data:'))) {
    // textures in their own files: the geometry is all the surface needs
    delete json.images;
    delete json.textures;
    delete json.samplers;
    delete json.materials;
    for (const mesh of json.meshes ?? []) for (const p of mesh?.primitives ?? []) delete p.material;
  }
  const jsonText = JSON.stringify(json);
  const jsonBytes = new TextEncoder().encode(
    jsonText + ' '.repeat((4 - (new TextEncoder().encode(jsonText).length % 4)) % 4),
  );
  const size = 12 + 8 + jsonBytes.length + (total ? 8 + total : 0);
  const out = new Uint8Array(size);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true); // 'glTF'
  dv.setUint32(4, 2, true);
  dv.setUint32(8, size, true);
  dv.setUint32(12, jsonBytes.length, true);
  dv.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(jsonBytes, 20);
  if (total) {
    const b = 20 + jsonBytes.length;
    dv.setUint32(b, total, true);
    dv.setUint32(b + 4, 0x004e4942, true); // 'BIN'
    chunks.forEach((c, i) => {
      out.set(c, b + 8 + offsets[i]!);
    });
  }
  return out.buffer;
}

async function parseToObject(format: MeshFormat, bytes: Uint8Array, resources: GltfResources): Promise<Object3D> {
  switch (format) {
    case 'obj':
      return new OBJLoader().parse(new TextDecoder().decode(bytes));
    case 'ply':
      return new Mesh(new PLYLoader().parse(own(bytes)));
    case 'stl':
      return new Mesh(new STLLoader().parse(own(bytes)));
    case 'glb':
      return parseGltf(own(bytes));
    case 'gltf':
      return parseGltf(embeddedGltfAsGlb(new TextDecoder().decode(bytes), resources));
  }
}

/** The JSON of a .gltf, or of a .glb's first chunk (its header checked against the file's length). */
function gltfJson(format: 'gltf' | 'glb', bytes: Uint8Array): Record<string, unknown> {
  let text: string;
  if (format === 'gltf') text = new TextDecoder().decode(bytes);
  else {
    const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.length < 20) throw new MeshError('the GLB is shorter than its 20-byte header');
    const total = dv.getUint32(8, true),
      jsonLength = dv.getUint32(12, true);
    if (total !== bytes.length)
      throw new MeshError(`the GLB says it is ${total} bytes long, but the file has ${bytes.length} (damaged?)`);
    if (dv.getUint32(16, true) !== 0x4e4f534a || 20 + jsonLength > bytes.length)
      throw new MeshError('the GLB does not start with a JSON chunk that fits in the file');
    text = new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength));
  }
  const r = parseJsonText(text);
  if (!r.ok) throw new MeshError(`its glTF JSON: ${r.error}`);
  if (r.value === null || typeof r.value !== 'object' || Array.isArray(r.value))
    throw new MeshError('its glTF JSON is not an object');
  return r.value as Record<string, unknown>;
}

/**
 * Refuses a glTF that refers to anything but its own bytes and the files given with it: a
 * buffer or image URI that is not `data:` or a bare file name would make the loader fetch it
 * (from the page's origin, or anywhere). A buffer file that was not given is named, so the
 * person can pick it too; a picture file that was not given is left out.
 */
function refuseExternalUris(json: Record<string, unknown>, resources: GltfResources | null): void {
  for (const list of ['buffers', 'images'] as const) {
    const items = json[list];
    if (items === undefined) continue;
    if (!Array.isArray(items)) throw new MeshError(`its glTF "${list}" is not a list`);
    items.forEach((item, i) => {
      const uri = (item as { uri?: unknown } | null)?.uri;
      if (uri === undefined || (typeof uri === 'string' && uri.startsWith('data:'))) return;
      // a .glb carries its own data: it has no files beside it
      const name = typeof uri === 'string' && resources ? resourceName(uri) : null;
      if (name === null)
        throw new MeshError(
          `its glTF ${list}[${i}] refers to a separate file ${typeof uri === 'string' ? quote(uri) : '(not text)'}; load a .glb, a .gltf with embedded data: buffers, or a .gltf together with its .bin`,
        );
      if (list === 'buffers' && !resources!.has(name))
        throw new MeshError(
          `its glTF keeps its data in a separate file ${quote(name)}: choose or drop that file together with the .gltf`,
        );
    });
  }
}

/** Triangles a glTF's primitives claim (indices, or positions when unindexed), before parsing them. */
function gltfTriangles(json: Record<string, unknown>): number {
  const accessors = Array.isArray(json.accessors) ? (json.accessors as { count?: unknown }[]) : [];
  const count = (i: unknown): number => {
    const c = typeof i === 'number' ? accessors[i]?.count : undefined;
    return typeof c === 'number' && Number.isFinite(c) ? c : 0;
  };
  let tris = 0;
  for (const m of Array.isArray(json.meshes) ? json.meshes : [])
    for (const p of Array.isArray(m?.primitives) ? m.primitives : [])
      tris += Math.floor((p?.indices !== undefined ? count(p.indices) : count(p?.attributes?.POSITION)) / 3);
  return tris;
}

/** Triangles a mesh file claims, counted from its header or its lines without parsing it. */
export function claimedTriangles(format: MeshFormat, bytes: Uint8Array, resources: GltfResources = new Map()): number {
  switch (format) {
    case 'gltf':
    case 'glb': {
      const json = gltfJson(format, bytes);
      refuseExternalUris(json, format === 'gltf' ? resources : null);
      return gltfTriangles(json);
    }
    case 'stl': {
      const ascii = new TextDecoder().decode(bytes.subarray(0, 5)) === 'solid' && !isBinaryStl(bytes);
      if (!ascii) {
        if (bytes.length < 84) throw new MeshError('the binary STL is shorter than its 84-byte header');
        const n = new DataView(bytes.buffer, bytes.byteOffset).getUint32(80, true);
        if (84 + 50 * n !== bytes.length)
          throw new MeshError(
            `the STL says it holds ${n} triangles (${84 + 50 * n} bytes), but the file has ${bytes.length}`,
          );
        return n;
      }
      return countLinesStarting(bytes, 'facet');
    }
    case 'obj':
      return countLinesStarting(bytes, 'f ');
    case 'ply': {
      const head = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.length, 4096)));
      const end = head.indexOf('end_header');
      if (end < 0) throw new MeshError('the PLY has no end_header in its first 4 KB');
      const face = /element\s+face\s+(\d+)/.exec(head.slice(0, end));
      const vertex = /element\s+vertex\s+(\d+)/.exec(head.slice(0, end));
      const faces = face ? Number(face[1]) : 0;
      const vertices = vertex ? Number(vertex[1]) : 0;
      // every vertex is at least 3 values and every face a count and 3 indices: bytes of a binary body, characters of text
      const least = /format\s+ascii/.test(head) ? vertices * 6 + faces * 8 : vertices * 3 + faces * 4;
      if (least > bytes.length - end)
        throw new MeshError(
          `the PLY claims ${vertices} vertices and ${faces} faces, more than its ${bytes.length} bytes can hold`,
        );
      return faces;
    }
  }
}

const isBinaryStl = (bytes: Uint8Array): boolean =>
  bytes.length >= 84 && 84 + 50 * new DataView(bytes.buffer, bytes.byteOffset).getUint32(80, true) === bytes.length;

/** Lines that start (after spaces) with `word`, counted over the raw bytes. */
function countLinesStarting(bytes: Uint8Array, word: string): number {
  const w = new TextEncoder().encode(word);
  let n = 0,
    lineStart = true;
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i]!;
    if (b === 10) {
      lineStart = true;
      continue;
    }
    if (!lineStart || b === 32 || b === 9) continue;
    lineStart = false;
    let k = 0;
    while (k < w.length && bytes[i + k] === w[k]) k++;
    if (k === w.length) n++;
  }
  return n;
}

/** Every mesh triangle in world space, as a flat xyz-per-corner array (soup), NaN included. */
function triangleSoup(root: Object3D, maxTriangles: number): Float64Array {
  root.updateMatrixWorld(true);
  const parts: { g: BufferGeometry; m: Matrix4[] }[] = [];
  let total = 0;
  root.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh || !mesh.geometry?.getAttribute('position')) return;
    const g = mesh.geometry;
    const inst = (o as InstancedMesh).isInstancedMesh ? (o as InstancedMesh) : null;
    const matrices: Matrix4[] = [];
    if (inst) {
      for (let i = 0; i < inst.count; i++) {
        const m = new Matrix4();
        inst.getMatrixAt(i, m);
        matrices.push(m.premultiply(o.matrixWorld));
      }
    } else matrices.push(o.matrixWorld.clone());
    const tris = (g.index ? g.index.count : g.getAttribute('position').count) / 3;
    total += Math.floor(tris) * matrices.length;
    if (total > maxTriangles)
      throw new MeshError(
        `the mesh has more than ${maxTriangles.toLocaleString('en')} triangles (the limit); decimate it first`,
      );
    parts.push({ g, m: matrices });
  });
  const out = new Float64Array(total * 9);
  const v = new Vector3();
  let o = 0;
  for (const { g, m } of parts) {
    const pos = g.getAttribute('position');
    const idx = g.index;
    const n = Math.floor((idx ? idx.count : pos.count) / 3) * 3;
    for (const mat of m) {
      for (let k = 0; k < n; k++) {
        const i = idx ? idx.getX(k) : k;
        if (i >= pos.count) throw new MeshError(`a triangle uses vertex ${i}, but its mesh has ${pos.count} vertices`);
        v.set(pos.getX(i), pos.getY(i), pos.getZ(i)).applyMatrix4(mat);
        out[o++] = v.x;
        out[o++] = v.y;
        out[o++] = v.z;
      }
    }
  }
  return out;
}

/**
 * Joins corners closer than `tol` into one vertex (OBJ and STL arrive as triangle soup after
 * the loaders, glTF is split at UV seams): the distance field and the closest-point queries
 * want one connected surface.
 */
export function weld(soup: Float64Array, tol: number): { positions: Float32Array; indices: Uint32Array } {
  const n = soup.length / 3;
  const inv = 1 / tol;
  let cap = 1024;
  while (cap < n * 2) cap *= 2;
  const table = new Int32Array(cap).fill(-1); // open addressing on the quantized corner
  const keys = new Float64Array(n * 3);
  const pos = new Float32Array(n * 3);
  const indices = new Uint32Array(n);
  let count = 0;
  for (let i = 0; i < n; i++) {
    const x = soup[i * 3]!,
      y = soup[i * 3 + 1]!,
      z = soup[i * 3 + 2]!;
    const qx = Math.round(x * inv),
      qy = Math.round(y * inv),
      qz = Math.round(z * inv);
    let h = (Math.imul(qx | 0, 73856093) ^ Math.imul(qy | 0, 19349663) ^ Math.imul(qz | 0, 83492791)) & (cap - 1);
    let id = -1;
    for (;;) {
      const t = table[h]!;
      if (t < 0) break;
      if (keys[t * 3] === qx && keys[t * 3 + 1] === qy && keys[t * 3 + 2] === qz) {
        id = t;
        break;
      }
      h = (h + 1) & (cap - 1);
    }
    if (id < 0) {
      id = count++;
      table[h] = id;
      keys[id * 3] = qx;
      keys[id * 3 + 1] = qy;
      keys[id * 3 + 2] = qz;
      pos[id * 3] = x;
      pos[id * 3 + 1] = y;
      pos[id * 3 + 2] = z;
    }
    indices[i] = id;
  }
  return { positions: pos.slice(0, count * 3), indices };
}

/** Units that make a model of this height (in file units) about a head's 25 cm tall. */
export function guessUnits(height: number): Units {
  // Nearest of mm/cm/dm/m to 25 cm on a log scale: boundaries at 25 cm * sqrt(10) and / sqrt(10).
  const cm = [
    ['m', 100],
    ['dm', 10],
    ['cm', 1],
    ['mm', 0.1],
  ] as const;
  let best: Units = 'cm',
    bestErr = Infinity;
  for (const [u, s] of cm) {
    const err = Math.abs(Math.log10((height * s) / 25));
    if (err < bestErr) {
      bestErr = err;
      best = u;
    }
  }
  return best;
}

/** Reads a mesh file into a TriMesh; throws MeshError with a message for the person on any problem. */
export async function readMesh(
  data: ArrayBuffer | Uint8Array,
  name: string,
  opts: ReadOptions = {},
  /** For a .gltf: the files chosen with it (its .bin), by name. Nothing else is ever read. */
  resources: GltfResources = new Map(),
): Promise<LoadedMesh> {
  const bytes = data instanceof Uint8Array ? data : new Uint8Array(data);
  if (bytes.length === 0) throw new MeshError(`${name} is empty`);
  if (bytes.length > MESH_LIMITS.maxFileBytes)
    throw new MeshError(
      `${name} is ${(bytes.length / 1048576).toFixed(0)} MB; the limit for a mesh is ${MESH_LIMITS.maxFileBytes / 1048576} MB`,
    );
  const format = formatOf(name, bytes);
  if (!format) throw new MeshError(`${name}: not a mesh format hairsketch reads (OBJ, glTF, GLB, PLY, STL)`);

  let claimed: number;
  try {
    claimed = claimedTriangles(format, bytes, resources);
  } catch (e) {
    throw new MeshError(`${name}: ${(e as Error).message}`);
  }
  if (claimed > MESH_LIMITS.maxTriangles)
    throw new MeshError(
      `${name} claims ${claimed.toLocaleString('en')} faces, more than ${MESH_LIMITS.maxTriangles.toLocaleString('en')} triangles, the limit (refused before reading it)`,
    );
  let root: Object3D;
  try {
    root = await parseToObject(format, bytes, resources);
  } catch (e) {
    if (e instanceof MeshError) throw e;
    throw new MeshError(`${name}: could not read it as ${format.toUpperCase()} (${(e as Error).message ?? e})`);
  }
  const soup = triangleSoup(root, MESH_LIMITS.maxTriangles);
  const notes: string[] = [];
  if (soup.length === 0) throw new MeshError(`${name} has no triangles (points and lines cannot carry hair)`);

  // Drop triangles with a non-finite corner.
  let kept = 0,
    dropped = 0;
  for (let t = 0; t < soup.length; t += 9) {
    let ok = true;
    for (let k = 0; k < 9; k++) if (!Number.isFinite(soup[t + k]!)) ok = false;
    if (!ok) {
      dropped++;
      continue;
    }
    if (kept !== t) soup.copyWithin(kept, t, t + 9);
    kept += 9;
  }
  if (kept === 0) throw new MeshError(`${name}: every triangle has a NaN or infinite coordinate`);
  if (dropped) notes.push(`dropped ${dropped} triangle${dropped > 1 ? 's' : ''} with NaN or infinite coordinates`);
  const tris = soup.subarray(0, kept);

  // Up axis: +Z files turn -90 degrees about X, so Blender's front (-Y) faces +Z.
  const upAxis = opts.upAxis ?? '+Y';
  if (upAxis === '+Z') {
    for (let i = 0; i < tris.length; i += 3) {
      const y = tris[i + 1]!;
      tris[i + 1] = tris[i + 2]!;
      tris[i + 2] = -y;
    }
  }
  let y0 = Infinity,
    y1 = -Infinity,
    big = 0;
  for (let i = 0; i < tris.length; i += 3) {
    y0 = Math.min(y0, tris[i + 1]!);
    y1 = Math.max(y1, tris[i + 1]!);
    big = Math.max(big, Math.abs(tris[i]!), Math.abs(tris[i + 1]!), Math.abs(tris[i + 2]!));
  }
  const height = y1 - y0;
  if (!(height > 0)) throw new MeshError(`${name} is flat along its up axis (${upAxis}); try the other up axis`);
  const unitsGuessed = !opts.units || opts.units === 'auto';
  const units: Units = unitsGuessed ? guessUnits(height) : (opts.units as Units);
  const s = CM_PER_UNIT[units];
  if (s !== 1) for (let i = 0; i < tris.length; i++) tris[i] = tris[i]! * s;
  const heightCm = height * s;
  if (heightCm > 2000 || big * s > 1e5)
    throw new MeshError(`${name} is ${heightCm.toFixed(0)} cm tall in ${units}; choose smaller units`);

  const welded = weld(tris, Math.max(1e-6, heightCm * 1e-6));
  const before = tris.length / 3;
  if (welded.positions.length / 3 < before)
    notes.push(`welded ${before} corners into ${welded.positions.length / 3} vertices`);
  let mesh: TriMesh;
  try {
    mesh = validateMesh(welded, MESH_LIMITS.maxTriangles);
  } catch (e) {
    throw new MeshError(`${name}: ${(e as Error).message}`);
  }
  const degenerate = welded.indices.length / 3 - mesh.indices.length / 3;
  if (degenerate) notes.push(`dropped ${degenerate} zero-area triangle${degenerate > 1 ? 's' : ''}`);
  return { mesh, name, format, units, unitsGuessed, upAxis, heightCm, notes };
}

/** One line for the page: what was read and what was assumed. */
export function describeLoadedMesh(m: LoadedMesh): string {
  const tri = (m.mesh.indices.length / 3).toLocaleString('en');
  const unitText = m.unitsGuessed ? `units guessed as ${m.units} from its height` : `units ${m.units}`;
  return (
    `${m.name}: ${tri} triangles, ${m.heightCm.toFixed(1)} cm tall (${unitText}, ${m.upAxis} up)` +
    (m.notes.length ? `; ${m.notes.join('; ')}` : '')
  );
}
