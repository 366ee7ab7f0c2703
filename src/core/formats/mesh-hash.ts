import type { TriMesh } from '../surface/mesh.ts';

/**
 * A content hash of a mesh's positions, indices and scalp weights (two 32-bit FNV-1a lanes over the raw words,
 * 16 hex digits): names the surface in a SurfaceRef and lets a project file detect a mesh
 * that was changed by hand.
 */
export function meshHash(mesh: TriMesh): string {
  let h1 = 0x811c9dc5,
    h2 = 0x01000193 ^ 0x5bd1e995;
  const mixWords = (w: Uint32Array): void => {
    for (let i = 0; i < w.length; i++) {
      const x = w[i]!;
      h1 = Math.imul(h1 ^ x, 0x01000193);
      h2 = Math.imul(h2 ^ ((x >>> 16) | (x << 16)), 0x01000193) ^ (h1 >>> 13);
    }
  };
  const p = mesh.positions;
  mixWords(new Uint32Array(p.buffer, p.byteOffset, p.length));
  h1 = Math.imul(h1 ^ p.length, 0x01000193);
  mixWords(mesh.indices);
  h2 = Math.imul(h2 ^ mesh.indices.length, 0x01000193);
  // Scalp weights are covered too; a mesh without them hashes as it always did (old files keep loading).
  const w = mesh.scalp;
  if (w) {
    mixWords(new Uint32Array(w.buffer, w.byteOffset, w.length));
    h1 = Math.imul(h1 ^ w.length ^ 0x5ca1, 0x01000193);
  }
  return (h1 >>> 0).toString(16).padStart(8, '0') + (h2 >>> 0).toString(16).padStart(8, '0');
}
