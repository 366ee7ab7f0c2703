// Mesh files that try to fetch, or claim more than they hold: refused before a loader parses them.
import { describe, expect, it } from 'vitest';
import { claimedTriangles, readMesh } from '../../../src/core/import/meshes.ts';
import { glbOf, triangleGltf } from '../../support/glb.ts';

const enc = (s: string) => new TextEncoder().encode(s);
const refusal = async (bytes: Uint8Array, name: string): Promise<string> => {
  try {
    await readMesh(bytes, name);
    return 'accepted';
  } catch (e) {
    return (e as Error).message;
  }
};

describe('a mesh file never makes the reader fetch', () => {
  it('refuses a buffer or image URI that is not data:, in a .glb or a .gltf, however the key is spelt', async () => {
    const withUri = triangleGltf((j) => {
      (j.buffers as Record<string, unknown>[]).push({ uri: 'http://example.invalid/x.bin', byteLength: 4 });
      j.images = [{ uri: 'http://example.invalid/skin.png' }];
    });
    expect(await refusal(glbOf(withUri.json, withUri.bin), 'a.glb')).toMatch(
      /^a\.glb: its glTF buffers\[1\] refers to a separate file "http:\/\/example\.invalid\/x\.bin"/,
    );
    const image = triangleGltf((j) => {
      j.images = [{ uri: 'https://example.invalid/skin.png' }];
    });
    expect(await refusal(glbOf(image.json, image.bin), 'b.glb')).toMatch(/images\[0\] refers to a separate file/);
    const gltf = triangleGltf();
    (gltf.json.buffers as Record<string, unknown>[])[0]!.uri = '//example.invalid/x.bin';
    const spelt = JSON.stringify(gltf.json).replace('"uri"', '"\\u0075ri"');
    expect(await refusal(enc(spelt), 'c.gltf')).toMatch(/buffers\[0\] refers to a separate file/);
  });

  it('reads a .glb and a .gltf whose data is inside them', async () => {
    const { json, bin } = triangleGltf();
    expect((await readMesh(glbOf(json, bin), 'ok.glb')).mesh.indices.length).toBe(3);
    (json.buffers as Record<string, unknown>[])[0]!.uri =
      `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}`;
    expect((await readMesh(enc(JSON.stringify(json)), 'ok.gltf')).mesh.indices.length).toBe(3);
  });

  it('reads a .gltf with its .bin given beside it, and only a bare name that was given', async () => {
    const { json, bin } = triangleGltf((j) => {
      (j.buffers as Record<string, unknown>[])[0]!.uri = 'my%20head.bin';
      j.images = [{ uri: 'skin.png' }]; // a picture file: the surface needs none, it is left out
      j.textures = [{ source: 0 }];
      j.materials = [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }];
      (j.meshes as { primitives: Record<string, unknown>[] }[])[0]!.primitives[0]!.material = 0;
    });
    const text = enc(JSON.stringify(json));
    const given = new Map([['my head.bin', bin]]);
    const m = await readMesh(text, 'head.gltf', {}, given);
    expect([...m.mesh.positions]).toEqual([0, 0, 0, 10, 0, 0, 0, 10, 0]);
    // not given: it says which file to pick with it
    expect(await refusal(text, 'head.gltf')).toMatch(
      /^head\.gltf: its glTF keeps its data in a separate file "my head\.bin": choose or drop that file together with the \.gltf$/,
    );
    // a given file named through a path, a scheme or a parent folder is never matched
    for (const uri of ['../my%20head.bin', 'sub/my head.bin', 'file:my head.bin', 'C:\\my head.bin', 'my head.bin?x']) {
      (json.buffers as Record<string, unknown>[])[0]!.uri = uri;
      const r = await readMesh(enc(JSON.stringify(json)), 'head.gltf', {}, given).then(
        () => 'accepted',
        (e: Error) => e.message,
      );
      expect(r, uri).toMatch(/refers to a separate file/);
    }
    // a short .bin is said, not read past its end
    (json.buffers as Record<string, unknown>[])[0]!.uri = 'my%20head.bin';
    const short = await readMesh(
      enc(JSON.stringify(json)),
      'head.gltf',
      {},
      new Map([['my head.bin', bin.slice(0, 20)]]),
    ).then(
      () => 'accepted',
      (e: Error) => e.message,
    );
    expect(short).toMatch(/my head\.bin has 20 bytes, but the glTF says its buffer has 36/);
  });

  it('refuses a glTF with a repeated key or a header that disagrees with the file', async () => {
    const { json, bin } = triangleGltf();
    const dup = JSON.stringify(json).replace('"scene":0', '"scene":0,"scene":0');
    expect(await refusal(glbOf(json, bin, dup), 'd.glb')).toMatch(/the key "scene" appears twice/);
    const cut = glbOf(json, bin).subarray(0, 60);
    expect(await refusal(cut, 'cut.glb')).toMatch(/says it is \d+ bytes long, but the file has 60/);
  });
});

describe('sizes are checked before parsing', () => {
  it('counts what a file claims from its header or its lines', () => {
    expect(claimedTriangles('obj', enc('v 0 0 0\n  f 1 2 3\nf 1 2 3 4\n# f 9\n'))).toBe(2);
    const stl = new Uint8Array(84 + 50 * 2);
    new DataView(stl.buffer).setUint32(80, 2, true);
    expect(claimedTriangles('stl', stl)).toBe(2);
    expect(claimedTriangles('stl', enc('solid x\n facet normal 0 0 1\n endfacet\n facet normal 0 0 1\n'))).toBe(2);
    const { json, bin } = triangleGltf();
    expect(claimedTriangles('glb', glbOf(json, bin))).toBe(1);
  });

  it('refuses a claim over the limit, or more than the bytes can hold, before reading', async () => {
    const huge = triangleGltf((j) => {
      (j.accessors as Record<string, unknown>[])[0]!.count = 3_000_003;
    });
    expect(await refusal(glbOf(huge.json, huge.bin), 'huge.glb')).toMatch(
      /claims 1,000,001 faces, more than 1,000,000 triangles, the limit \(refused before reading it\)/,
    );
    const ply =
      'ply\nformat binary_little_endian 1.0\nelement vertex 2000000\nproperty float x\nelement face 5\nend_header\n';
    expect(await refusal(enc(ply), 'liar.ply')).toMatch(/claims 2000000 vertices and 5 faces, more than its \d+ bytes/);
    const stl = new Uint8Array(84 + 50);
    new DataView(stl.buffer).setUint32(80, 2_000_000, true);
    expect(await refusal(stl, 'liar.stl')).toMatch(/says it holds 2000000 triangles/);
  });
});
