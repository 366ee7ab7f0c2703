// Every third node of a grid distance field along each axis: 27 times smaller, so that it stays
// in cache while fill version 2 asks it for the height over the head of every point on the
// head (fill2-shape.ts). A signed distance is smooth away from the head's creases, so a cell of
// about a centimetre reads it within a fraction of a millimetre on the scalp's curves; the fine
// field still keeps every point out of the head.
import type { FieldGrid } from '../surface/distance-field.ts';

export interface CoarseField {
  readonly values: Float32Array;
  readonly origin: readonly [number, number, number];
  readonly cell: number;
  readonly dims: readonly [number, number, number];
}

/** How many fine cells make a coarse one along each axis. */
export const COARSE_STEP = 3;

const made = new WeakMap<FieldGrid, CoarseField>();

/** The coarse field of a grid (made once per grid). */
export function coarseField(grid: FieldGrid): CoarseField {
  let c = made.get(grid);
  if (c) return c;
  const [nx, ny, nz] = grid.dims;
  const S = COARSE_STEP;
  const cx = Math.floor((nx - 1) / S) + 1,
    cy = Math.floor((ny - 1) / S) + 1,
    cz = Math.floor((nz - 1) / S) + 1;
  const values = new Float32Array(cx * cy * cz);
  const v = grid.values;
  for (let k = 0; k < cz; k++)
    for (let j = 0; j < cy; j++)
      for (let i = 0; i < cx; i++) values[i + cx * (j + cy * k)] = v[S * i + nx * (S * j + ny * S * k)]!;
  c = { values, origin: [grid.origin[0], grid.origin[1], grid.origin[2]], cell: grid.cell * S, dims: [cx, cy, cz] };
  made.set(grid, c);
  return c;
}
