// Strand cuts (issue 11): a cut strand keeps its own length, stored in its cluster as the
// fraction of the control curve it covers (Cluster.strandLengths). Generation grows every strand
// full length and then shortens it: its n points are put evenly (in curve parameter) along the
// part it keeps, on the same Catmull-Rom curve the renderer draws through the full strand, so a
// cut strand is the same hair ending at its cut, with as many points as every other strand
// (renderer and exports keep one point count per cluster). Fill strands take the lengths of the
// strands at the edge of the clusters they follow, sector by sector round the root (see
// rimLengths in hair/strand-lengths.ts), so an oblique cut carries on into the fill beside it.
//
// Only + - * / and sqrt: the same bytes in every engine.

/** A strand's fraction below this much of full is a cut strand; at or above, full length. */
const FULL = 1 - 1e-12;

const scratch = { p: new Float64Array(64 * 3) };

/**
 * Shortens the strand of n points at out[start..] to curve parameter u (0..n-1): point j moves
 * to the uniform Catmull-Rom point at j u / (n - 1), ends mirrored as tessellation does.
 */
export function trimStrand(out: Float32Array, start: number, n: number, fraction: number): void {
  if (!(fraction < FULL) || n < 2) return;
  const f = Number.isNaN(fraction) ? 0 : Math.max(fraction, 0);
  if (scratch.p.length < n * 3) scratch.p = new Float64Array(n * 3);
  const P = scratch.p;
  for (let i = 0; i < n * 3; i++) P[i] = out[start + i]!;
  const u = f * (n - 1);
  for (let j = 1; j < n; j++) {
    const s = (u * j) / (n - 1);
    let k = Math.floor(s);
    if (k > n - 2) k = n - 2;
    const t = s - k,
      t2 = t * t,
      t3 = t2 * t;
    const w0 = 0.5 * (-t + 2 * t2 - t3),
      w1 = 0.5 * (2 - 5 * t2 + 3 * t3),
      w2 = 0.5 * (t + 4 * t2 - 3 * t3),
      w3 = 0.5 * (-t2 + t3);
    for (let d = 0; d < 3; d++) {
      const p1 = P[k * 3 + d]!,
        p2 = P[(k + 1) * 3 + d]!;
      const p0 = k > 0 ? P[(k - 1) * 3 + d]! : 2 * p1 - p2;
      const p3 = k + 2 < n ? P[(k + 2) * 3 + d]! : 2 * p2 - p1;
      out[start + j * 3 + d] = w0 * p0 + w1 * p1 + w2 * p2 + w3 * p3;
    }
  }
}
