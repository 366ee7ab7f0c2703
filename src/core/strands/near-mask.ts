// Which cells of a grid distance field may hold points closer to the surface than a margin: a
// trilinear field never goes below the smallest of its cell's 8 corners, so a point in a cell
// whose corners are all at least `margin` out needs no lookup. One byte read instead of a
// gradient for most strand points that lie near, but not on, the head.
import type { DistanceField, FieldGrid } from '../surface/distance-field.ts';

export interface NearMask {
  /** True when a point at (x, y, z) may be closer than the margin (always true outside the grid). */
  near(x: number, y: number, z: number): boolean;
  /**
   * The mask itself, for loops that read it inline: one byte per cell (1: may be near), cells of
   * `cell` from `origin`, `cells` per axis. Null for a field without a grid (near everywhere).
   */
  readonly grid: {
    readonly bits: Uint8Array;
    readonly origin: readonly [number, number, number];
    readonly inv: number;
    readonly cells: readonly [number, number, number];
  } | null;
}

const masks = new WeakMap<FieldGrid, Map<number, NearMask>>();
const ALWAYS: NearMask = { near: () => true, grid: null };

/** The mask of a field for a margin (made once per grid and margin); fields without a grid check everywhere. */
export function nearMask(field: DistanceField, margin: number): NearMask {
  const grid = (field as { grid?: FieldGrid }).grid;
  if (!grid?.values || !grid.dims) return ALWAYS;
  let byMargin = masks.get(grid);
  if (!byMargin) masks.set(grid, (byMargin = new Map()));
  let m = byMargin.get(margin);
  if (!m) byMargin.set(margin, (m = buildMask(grid, margin)));
  return m;
}

function buildMask(grid: FieldGrid, margin: number): NearMask {
  const [nx, ny, nz] = grid.dims;
  const v = grid.values;
  const cx = nx - 1,
    cy = ny - 1,
    cz = nz - 1;
  const bits = new Uint8Array(cx * cy * cz);
  const sy = nx,
    sz = nx * ny;
  for (let k = 0; k < cz; k++)
    for (let j = 0; j < cy; j++)
      for (let i = 0; i < cx; i++) {
        const o = i + sy * j + sz * k;
        const lo = Math.min(
          v[o]!,
          v[o + 1]!,
          v[o + sy]!,
          v[o + sy + 1]!,
          v[o + sz]!,
          v[o + sz + 1]!,
          v[o + sz + sy]!,
          v[o + sz + sy + 1]!,
        );
        if (lo < margin) bits[i + cx * (j + cy * k)] = 1;
      }
  const [ox, oy, oz] = grid.origin;
  const inv = 1 / grid.cell;
  return {
    grid: { bits, origin: [ox, oy, oz], inv, cells: [cx, cy, cz] },
    near(x, y, z) {
      const fx = (x - ox) * inv,
        fy = (y - oy) * inv,
        fz = (z - oz) * inv;
      if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < cx && fy < cy && fz < cz)) return true;
      return bits[Math.floor(fx) + cx * (Math.floor(fy) + cy * Math.floor(fz))] === 1;
    },
  };
}
