// Surface nets: meshes an implicit shape (negative inside, roughly a distance in cm) sampled on a
// regular grid, then evens the vertices out and puts them back on the shape. Plain arithmetic on a
// fixed grid, so the mesh is the same on every machine.

export type Shape = (x: number, y: number, z: number) => number;

/**
 * Vertex positions (x y z each) and triangle indices of the shape's zero set inside the box from
 * `origin` of `size`, cell `h`. With `openBottom`, the shape is cut at the box's bottom plane and
 * the mesh is left open there (a clean ring); otherwise the shape must lie inside the box.
 */
export function meshImplicit(
  shape: Shape,
  origin: { readonly x0: number; readonly y0: number; readonly z0: number },
  size: readonly [number, number, number],
  h: number,
  openBottom: boolean,
): { pos: number[]; tris: number[] } {
  const { x0, y0, z0 } = origin;
  const nx = Math.ceil(size[0] / h) + 1,
    ny = Math.ceil(size[1] / h) + 1,
    nz = Math.ceil(size[2] / h) + 1;
  const F = new Float64Array(nx * ny * nz);
  const node = (i: number, j: number, k: number): number => i + nx * (j + ny * k);
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) F[node(i, j, k)] = shape(x0 + i * h, y0 + j * h, z0 + k * h);

  // One vertex per cell that the surface crosses, at the mean of its edge crossings.
  const cx = nx - 1,
    cy = ny - 1,
    cz = nz - 1;
  const cellVertex = new Int32Array(cx * cy * cz).fill(-1);
  const pos: number[] = [];
  const bottomRow: boolean[] = [];
  const corner = [
    [0, 0, 0],
    [1, 0, 0],
    [0, 1, 0],
    [1, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
  ] as const;
  const edges = [
    [0, 1],
    [2, 3],
    [4, 5],
    [6, 7],
    [0, 2],
    [1, 3],
    [4, 6],
    [5, 7],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
  ] as const;
  const v = new Float64Array(8);
  for (let k = 0; k < cz; k++)
    for (let j = 0; j < cy; j++)
      for (let i = 0; i < cx; i++) {
        let inside = 0;
        for (let c = 0; c < 8; c++) {
          const o = corner[c]!;
          v[c] = F[node(i + o[0], j + o[1], k + o[2])]!;
          if (v[c]! < 0) inside++;
        }
        if (inside === 0 || inside === 8) continue;
        let sx = 0,
          sy = 0,
          sz = 0,
          n = 0;
        for (const [a, b] of edges) {
          const va = v[a]!,
            vb = v[b]!;
          if (va < 0 === vb < 0) continue;
          const t = va / (va - vb);
          const oa = corner[a]!,
            ob = corner[b]!;
          sx += oa[0] + (ob[0] - oa[0]) * t;
          sy += oa[1] + (ob[1] - oa[1]) * t;
          sz += oa[2] + (ob[2] - oa[2]) * t;
          n++;
        }
        cellVertex[i + cx * (j + cy * k)] = pos.length / 3;
        pos.push(x0 + (i + sx / n) * h, y0 + (j + sy / n) * h, z0 + (k + sz / n) * h);
        bottomRow.push(j === 0);
      }

  // One quad per grid edge that the surface crosses, joining the four cells around that edge,
  // wound so that its normal points out of the shape.
  const tris: number[] = [];
  const quad = (a: number, b: number, c: number, d: number, flip: boolean): void => {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) [b, d] = [d, b];
    // split along the shorter diagonal
    const dac = dist2(pos, a, c),
      dbd = dist2(pos, b, d);
    if (dac <= dbd) tris.push(a, b, c, a, c, d);
    else tris.push(a, b, d, b, c, d);
  };
  const cell = (i: number, j: number, k: number): number => cellVertex[i + cx * (j + cy * k)]!;
  for (let k = 0; k < nz; k++)
    for (let j = 0; j < ny; j++)
      for (let i = 0; i < nx; i++) {
        const f0 = F[node(i, j, k)]! < 0;
        if (i + 1 < nx && j > 0 && k > 0 && j < cy && k < cz && f0 !== F[node(i + 1, j, k)]! < 0)
          quad(cell(i, j - 1, k - 1), cell(i, j, k - 1), cell(i, j, k), cell(i, j - 1, k), !f0);
        if (j + 1 < ny && i > 0 && k > 0 && i < cx && k < cz && f0 !== F[node(i, j + 1, k)]! < 0)
          quad(cell(i - 1, j, k - 1), cell(i - 1, j, k), cell(i, j, k), cell(i, j, k - 1), !f0);
        if (k + 1 < nz && i > 0 && j > 0 && i < cx && j < cy && f0 !== F[node(i, j, k + 1)]! < 0)
          quad(cell(i - 1, j - 1, k), cell(i, j - 1, k), cell(i, j, k), cell(i - 1, j, k), !f0);
      }

  smoothOntoShape(shape, pos, tris, openBottom ? bottomRow : null, y0);
  return { pos, tris };
}

function dist2(p: readonly number[], a: number, b: number): number {
  const dx = p[a * 3]! - p[b * 3]!,
    dy = p[a * 3 + 1]! - p[b * 3 + 1]!,
    dz = p[a * 3 + 2]! - p[b * 3 + 2]!;
  return dx * dx + dy * dy + dz * dz;
}

/**
 * Newton steps that move a point onto the zero set of the shape. The gradient is taken once
 * (central differences): the point moves by a fraction of a cell, where it hardly changes.
 */
function project(shape: Shape, p: number[], o: number): void {
  const e = 1e-3;
  let x = p[o]!,
    y = p[o + 1]!,
    z = p[o + 2]!;
  let f = shape(x, y, z);
  if (Math.abs(f) < 1e-5) return;
  const gx = (shape(x + e, y, z) - shape(x - e, y, z)) / (2 * e);
  const gy = (shape(x, y + e, z) - shape(x, y - e, z)) / (2 * e);
  const gz = (shape(x, y, z + e) - shape(x, y, z - e)) / (2 * e);
  const g2 = gx * gx + gy * gy + gz * gz;
  if (g2 < 1e-12) return;
  for (let it = 0; it < 4 && Math.abs(f) >= 1e-5; it++) {
    x -= (f * gx) / g2;
    y -= (f * gy) / g2;
    z -= (f * gz) / g2;
    f = shape(x, y, z);
  }
  p[o] = x;
  p[o + 1] = y;
  p[o + 2] = z;
}

/**
 * Evens out the surface-nets vertices (a few Laplacian steps) and puts them back on the shape,
 * so triangles are well shaped and the surface is smooth. With an open bottom, vertices of the
 * bottom cell row form the rim there: they are set to the bottom plane so the rim is a clean ring.
 */
function smoothOntoShape(
  shape: Shape,
  pos: number[],
  tris: readonly number[],
  bottomRow: readonly boolean[] | null,
  bottom: number,
): void {
  const nv = pos.length / 3;
  const sum = new Float64Array(nv * 3);
  const cnt = new Uint16Array(nv);
  for (let it = 0; it < 3; it++) {
    sum.fill(0);
    cnt.fill(0);
    for (let t = 0; t < tris.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const a = tris[t + e]!,
          b = tris[t + ((e + 1) % 3)]!;
        sum[a * 3] += pos[b * 3]!;
        sum[a * 3 + 1] += pos[b * 3 + 1]!;
        sum[a * 3 + 2] += pos[b * 3 + 2]!;
        sum[b * 3] += pos[a * 3]!;
        sum[b * 3 + 1] += pos[a * 3 + 1]!;
        sum[b * 3 + 2] += pos[a * 3 + 2]!;
        cnt[a]++;
        cnt[b]++;
      }
    }
    for (let i = 0; i < nv; i++) {
      const c = cnt[i]!;
      if (c === 0) continue;
      for (let d = 0; d < 3; d++) pos[i * 3 + d] = 0.5 * pos[i * 3 + d]! + (0.5 * sum[i * 3 + d]!) / c;
    }
    for (let i = 0; i < nv; i++) {
      project(shape, pos, i * 3);
      if (bottomRow?.[i]) pos[i * 3 + 1] = bottom;
    }
  }
}
