import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { describeLoadedMesh, guessUnits, readMesh } from '../../../src/core/import/meshes.ts';
import { MeshError } from '../../../src/core/surface/mesh.ts';
import { HEADS } from '../../support/paths.ts';

// A UV sphere as quads (triangles at the poles), radius r, centred at (0, cy, 0), in file units.
function sphere(r: number, cy: number, rings = 8, segs = 12, zUp = false) {
  const v: number[][] = [];
  const faces: number[][] = [];
  v.push([0, cy + r, 0]);
  for (let i = 1; i < rings; i++) {
    const th = (Math.PI * i) / rings;
    for (let j = 0; j < segs; j++) {
      const ph = (2 * Math.PI * j) / segs;
      v.push([r * Math.sin(th) * Math.cos(ph), cy + r * Math.cos(th), r * Math.sin(th) * Math.sin(ph)]);
    }
  }
  v.push([0, cy - r, 0]);
  const at = (i: number, j: number) => 1 + (i - 1) * segs + (j % segs);
  for (let j = 0; j < segs; j++) faces.push([0, at(1, j + 1), at(1, j)]);
  for (let i = 1; i < rings - 1; i++)
    for (let j = 0; j < segs; j++) faces.push([at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)]);
  const last = v.length - 1;
  for (let j = 0; j < segs; j++) faces.push([last, at(rings - 1, j), at(rings - 1, j + 1)]);
  const verts = zUp ? v.map(([x, y, z]) => [x, -z, y]) : v; // +Z up: file y = -our z, file z = our y
  return { verts, faces, triangles: faces.reduce((a, f) => a + f.length - 2, 0) };
}

const toObj = (s: ReturnType<typeof sphere>) =>
  s.verts.map((p) => `v ${p.join(' ')}`).join('\n') +
  '\n' +
  s.faces.map((f) => `f ${f.map((i) => i + 1).join(' ')}`).join('\n') +
  '\n';

const toPly = (s: ReturnType<typeof sphere>) =>
  `ply\nformat ascii 1.0\nelement vertex ${s.verts.length}\nproperty float x\nproperty float y\nproperty float z\n` +
  `element face ${s.faces.length}\nproperty list uchar int vertex_indices\nend_header\n` +
  s.verts.map((p) => p.join(' ')).join('\n') +
  '\n' +
  s.faces.map((f) => `${f.length} ${f.join(' ')}`).join('\n') +
  '\n';

function triangles(s: ReturnType<typeof sphere>): number[][][] {
  const out: number[][][] = [];
  for (const f of s.faces)
    for (let k = 1; k + 1 < f.length; k++) out.push([s.verts[f[0]!]!, s.verts[f[k]!]!, s.verts[f[k + 1]!]!]);
  return out;
}

function toBinaryStl(s: ReturnType<typeof sphere>): Uint8Array {
  const tris = triangles(s);
  const buf = new ArrayBuffer(84 + 50 * tris.length);
  const dv = new DataView(buf);
  dv.setUint32(80, tris.length, true);
  tris.forEach((t, i) => {
    const o = 84 + 50 * i;
    for (const [k, p] of t.entries()) for (const [c, x] of p.entries()) dv.setFloat32(o + 12 + k * 12 + c * 4, x, true);
  });
  return new Uint8Array(buf);
}

const toAsciiStl = (s: ReturnType<typeof sphere>) =>
  'solid ball\n' +
  triangles(s)
    .map(
      (t) =>
        ` facet normal 0 0 0\n  outer loop\n${t.map((p) => `   vertex ${p.join(' ')}`).join('\n')}\n  endloop\n endfacet`,
    )
    .join('\n') +
  '\nendsolid ball\n';

/** A GLB: a parent node (translate, scale) over a child node (translate) holding the mesh. */
function toGlb(s: ReturnType<typeof sphere>, embedAsGltf = false): Uint8Array {
  const pos = new Float32Array(s.verts.flat());
  const idx = new Uint32Array(triangles(s).length * 3);
  let o = 0;
  for (const f of s.faces)
    for (let k = 1; k + 1 < f.length; k++) {
      idx[o++] = f[0]!;
      idx[o++] = f[k]!;
      idx[o++] = f[k + 1]!;
    }
  const bin = new Uint8Array(pos.byteLength + idx.byteLength);
  bin.set(new Uint8Array(pos.buffer), 0);
  bin.set(new Uint8Array(idx.buffer), pos.byteLength);
  const min = [0, 1, 2].map((c) => Math.min(...s.verts.map((p) => p[c]!)));
  const max = [0, 1, 2].map((c) => Math.max(...s.verts.map((p) => p[c]!)));
  const json: Record<string, unknown> = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [
      { translation: [0, 10, 0], scale: [2, 2, 2], children: [1] },
      { mesh: 0, translation: [1, 0, 0] },
    ],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: pos.length / 3, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5125, count: idx.length, type: 'SCALAR' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: pos.byteLength },
      { buffer: 0, byteOffset: pos.byteLength, byteLength: idx.byteLength },
    ],
    buffers: [{ byteLength: bin.length }],
  };
  if (embedAsGltf) {
    (json.buffers as Record<string, unknown>[])[0]!.uri =
      'data:application/octet-stream;base64,' + Buffer.from(bin).toString('base64');
    return new TextEncoder().encode(JSON.stringify(json));
  }
  let jsonBytes = new TextEncoder().encode(JSON.stringify(json));
  const jpad = (4 - (jsonBytes.length % 4)) % 4;
  jsonBytes = new TextEncoder().encode(JSON.stringify(json) + ' '.repeat(jpad));
  const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true); // 'glTF'
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, jsonBytes.length, true);
  dv.setUint32(16, 0x4e4f534a, true); // 'JSON'
  out.set(jsonBytes, 20);
  const b = 20 + jsonBytes.length;
  dv.setUint32(b, bin.length, true);
  dv.setUint32(b + 4, 0x004e4942, true); // 'BIN\0'
  out.set(bin, b + 8);
  return out;
}

function bounds(p: Float32Array) {
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k]!, p[i + k]!);
      hi[k] = Math.max(hi[k]!, p[i + k]!);
    }
  return { lo, hi };
}
const enc = (s: string) => new TextEncoder().encode(s);
const ball = sphere(1.2, 0.5); // a 2.4 dm "head"

describe('mesh readers', () => {
  it('OBJ with quads: triangulated, welded to one vertex per OBJ vertex, decimetres guessed and converted', async () => {
    const m = await readMesh(enc(toObj(ball)), 'ball.obj');
    expect(m.format).toBe('obj');
    expect(m.units).toBe('dm');
    expect(m.unitsGuessed).toBe(true);
    expect(m.mesh.indices.length / 3).toBe(ball.triangles);
    expect(m.mesh.positions.length / 3).toBe(ball.verts.length);
    expect(m.heightCm).toBeCloseTo(24, 4);
    const { lo, hi } = bounds(m.mesh.positions);
    expect(lo[1]).toBeCloseTo(-7, 4);
    expect(hi[1]).toBeCloseTo(17, 4);
    expect(describeLoadedMesh(m)).toContain('units guessed as dm');
  });

  it('PLY, binary STL and ASCII STL give the same surface', async () => {
    const ply = await readMesh(enc(toPly(ball)), 'ball.ply');
    const stl = await readMesh(toBinaryStl(ball), 'ball.stl');
    const astl = await readMesh(enc(toAsciiStl(ball)), 'ball-ascii.stl');
    for (const m of [ply, stl, astl]) {
      expect(m.mesh.indices.length / 3).toBe(ball.triangles);
      expect(m.mesh.positions.length / 3).toBe(ball.verts.length);
      expect(m.heightCm).toBeCloseTo(24, 4);
    }
  });

  it('GLB and embedded glTF apply the node transforms', async () => {
    for (const [bytes, name] of [
      [toGlb(ball), 'ball.glb'],
      [toGlb(ball, true), 'ball.gltf'],
    ] as const) {
      const m = await readMesh(bytes, name, { units: 'cm' });
      // world = T(0,10,0) S(2) T(1,0,0) p: y in [10 + 2*(0.5-1.2), 10 + 2*(0.5+1.2)], x centre at 2
      const { lo, hi } = bounds(m.mesh.positions);
      expect(lo[1]).toBeCloseTo(8.6, 4);
      expect(hi[1]).toBeCloseTo(13.4, 4);
      expect((lo[0]! + hi[0]!) / 2).toBeCloseTo(2, 4);
      expect(m.mesh.indices.length / 3).toBe(ball.triangles);
      expect(m.unitsGuessed).toBe(false);
    }
  });

  it('+Z up files are turned so +Y is up, and the front stays the front', async () => {
    const z = sphere(12, 0, 8, 12, true); // cm, Z up
    const text =
      toObj(z) + 'v 0 -30 0\nv 0.1 -30 0\nv 0 -30 0.1\nf ' + [1, 2, 3].map((k) => z.verts.length + k).join(' ') + '\n';
    const m = await readMesh(enc(text), 'zup.obj', { upAxis: '+Z' });
    const { lo, hi } = bounds(m.mesh.positions);
    expect(hi[1]! - lo[1]!).toBeCloseTo(24, 3);
    expect(hi[2]).toBeCloseTo(30, 3); // the little triangle at file -Y (Blender's front) is now at +Z
    expect(m.units).toBe('cm');
  });

  it('explicit units win over the guess', async () => {
    const m = await readMesh(enc(toObj(ball)), 'ball.obj', { units: 'in' });
    expect(m.units).toBe('in');
    expect(m.heightCm).toBeCloseTo(2.4 * 2.54, 4);
  });

  it('an open mesh works; NaN triangles are dropped and said so', async () => {
    const open = 'v 0 0 0\nv 20 0 0\nv 20 25 0\nv 0 25 0\nv nan 1 1\nf 1 2 3 4\nf 1 2 5\n';
    const m = await readMesh(enc(open), 'sheet.obj');
    expect(m.mesh.indices.length).toBe(6);
    expect(m.notes.join()).toContain('dropped 1 triangle with NaN');
  });

  it('guesses units from the height: heads of 20 to 30 cm in mm, cm, dm or m', () => {
    for (const h of [20, 25, 30]) {
      expect(guessUnits(h * 10)).toBe('mm');
      expect(guessUnits(h)).toBe('cm');
      expect(guessUnits(h / 10)).toBe('dm');
      expect(guessUnits(h / 100)).toBe('m');
    }
  });

  const refuses = async (bytes: Uint8Array, name: string, msg: RegExp) => {
    const err = await readMesh(bytes, name).then(
      () => null,
      (e: unknown) => e,
    );
    expect(err).toBeInstanceOf(MeshError);
    expect((err as Error).message).toMatch(msg);
  };

  it('refuses empty, unknown, NaN-only, line-only, external-buffer, oversized and over-limit meshes with a message', async () => {
    await refuses(new Uint8Array(0), 'empty.obj', /^empty\.obj is empty$/);
    await refuses(enc('\u0000\u0001garbage'), 'thing.bin', /not a mesh format hairsketch reads/);
    await refuses(enc('v nan 0 0\nv 1 nan 0\nv 0 0 nan\nf 1 2 3\n'), 'nan.obj', /every triangle has a NaN/);
    await refuses(enc('v 0 0 0\nv 1 0 0\nl 1 2\n'), 'lines.obj', /has no triangles/);
    await refuses(
      enc('{"asset":{"version":"2.0"},"buffers":[{"uri":"head.bin","byteLength":12}]}'),
      'head.gltf',
      /separate file "head\.bin"/,
    );
    await refuses(
      enc('ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n'),
      'bad.ply',
      /bad\.ply/,
    );
    await refuses(new Uint8Array(201 * 1024 * 1024), 'huge.stl', /201 MB; the limit for a mesh is 200 MB/);
    await refuses(
      enc('v 0 0 0\nv 1 0 0\nv 0 1 0\n' + 'f 1 2 3\n'.repeat(1_000_001)),
      'many.obj',
      /more than 1,000,000 triangles/,
    );
  });
});

describe.skipIf(!existsSync(HEADS))('the two real heads in ../shared', () => {
  it('ICT-FaceKit head: centimetres, 11,248 vertices, quads triangulated', async () => {
    const m = await readMesh(readFileSync(resolve(HEADS, 'ict-facekit-head.obj')), 'ict-facekit-head.obj');
    expect(m.units).toBe('cm');
    expect(m.mesh.positions.length / 3).toBe(11_248);
    expect(m.mesh.indices.length / 3).toBe(22_288);
    expect(m.heightCm).toBeGreaterThan(20);
    expect(m.heightCm).toBeLessThan(40);
  });
  it('MakeHuman head: decimetres, converted to a head-sized surface', async () => {
    const m = await readMesh(readFileSync(resolve(HEADS, 'makehuman-head.obj')), 'makehuman-head.obj');
    expect(m.units).toBe('dm');
    expect(m.mesh.positions.length / 3).toBe(4_244);
    expect(m.heightCm).toBeGreaterThan(20);
    expect(m.heightCm).toBeLessThan(30);
  });
});
