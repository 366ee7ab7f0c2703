// A one-triangle glTF as .gltf text or .glb bytes, with room to add fields (uris, images).

export function triangleGltf(extra: (json: Record<string, unknown>) => void = () => {}): {
  json: Record<string, unknown>;
  bin: Uint8Array;
} {
  const pos = new Float32Array([0, 0, 0, 10, 0, 0, 0, 10, 0]);
  const bin = new Uint8Array(pos.buffer);
  const json: Record<string, unknown> = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [10, 10, 0] }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: bin.length }],
    buffers: [{ byteLength: bin.length }],
  };
  extra(json);
  return { json, bin };
}

/** GLB bytes: a JSON chunk (padded with spaces) and a BIN chunk. */
export function glbOf(json: unknown, bin: Uint8Array, jsonText = JSON.stringify(json)): Uint8Array {
  const text = jsonText + ' '.repeat((4 - (new TextEncoder().encode(jsonText).length % 4)) % 4);
  const j = new TextEncoder().encode(text);
  const total = 20 + j.length + 8 + bin.length;
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true);
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, j.length, true);
  dv.setUint32(16, 0x4e4f534a, true);
  out.set(j, 20);
  dv.setUint32(20 + j.length, bin.length, true);
  dv.setUint32(24 + j.length, 0x004e4942, true);
  out.set(bin, 28 + j.length);
  return out;
}
