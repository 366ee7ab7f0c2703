// Where the fill strands lie on screen (picking version 3: fill is hair). The colour wheel opens
// only where no hair lies within 30 px (paper, 4.7); with fill on, the hair between and below the
// clusters is hair too. A hundred thousand strands are projected once per hairstyle and view into
// a grid of CELL_PX cells (each strand segment marks the cells it passes through), so a hover or a
// stroke's start asks a few cells instead of a million points.
import type { Hairstyle } from '../hair/hairstyle.ts';
import type { FillGroup } from '../strands/fill.ts';
import { basis, type Camera } from '../view/camera.ts';

/** Side of a grid cell (px): a cell counts as hair when any strand passes through it. */
export const CELL_PX = 4;

interface ScreenGrid {
  readonly camera: Camera;
  readonly cols: number;
  readonly rows: number;
  readonly bits: Uint8Array;
}

const grids = new WeakMap<Hairstyle, ScreenGrid>();

function gridOf(style: Hairstyle, groups: ReadonlyMap<number, FillGroup>, cam: Camera): ScreenGrid {
  const had = grids.get(style);
  if (had && had.camera === cam) return had;
  const b = basis(cam);
  const cols = Math.max(1, Math.ceil(cam.width / CELL_PX)),
    rows = Math.max(1, Math.ceil(cam.height / CELL_PX));
  const bits = new Uint8Array(cols * rows);
  const [ex, ey, ez] = cam.eye;
  const [fx, fy, fz] = b.forward,
    [rx, ry, rz] = b.right,
    [ux, uy, uz] = b.up;
  const hw = cam.width / 2,
    hh = cam.height / 2,
    focal = b.focal;
  const mark = (x: number, y: number): void => {
    const c = Math.floor(x / CELL_PX),
      r = Math.floor(y / CELL_PX);
    if (c >= 0 && r >= 0 && c < cols && r < rows) bits[c + cols * r] = 1;
  };
  for (const g of groups.values()) {
    const P = g.positions,
      n = g.pointsPerStrand;
    for (let s = 0; s < g.strandCount; s++) {
      let px = 0,
        py = 0,
        prev = false;
      for (let k = 0; k < n; k++) {
        const o = (s * n + k) * 3;
        const dx = P[o]! - ex,
          dy = P[o + 1]! - ey,
          dz = P[o + 2]! - ez;
        const z = dx * fx + dy * fy + dz * fz;
        if (!(z > cam.near)) {
          prev = false;
          continue;
        }
        const x = hw + ((dx * rx + dy * ry + dz * rz) * focal) / z,
          y = hh - ((dx * ux + dy * uy + dz * uz) * focal) / z;
        if (prev) {
          // the segment from the previous point, in steps of at most half a cell
          const steps = Math.min(4096, Math.ceil(Math.hypot(x - px, y - py) / (CELL_PX / 2)));
          for (let i = 1; i <= steps; i++) mark(px + ((x - px) * i) / steps, py + ((y - py) * i) / steps);
        } else mark(x, y);
        px = x;
        py = y;
        prev = true;
      }
    }
  }
  const grid = { camera: cam, cols, rows, bits };
  grids.set(style, grid);
  return grid;
}

/**
 * Whether a fill strand passes within radiusPx of (x, y) on screen (to within a cell). `fill`
 * gives the style's fill groups; it is asked only once per hairstyle and view.
 */
export function fillNear(
  style: Hairstyle,
  fill: (style: Hairstyle) => ReadonlyMap<number, FillGroup>,
  cam: Camera,
  x: number,
  y: number,
  radiusPx: number,
): boolean {
  if (!Number.isFinite(x) || !Number.isFinite(y)) return false;
  const had = grids.get(style);
  const grid = had && had.camera === cam ? had : gridOf(style, fill(style), cam);
  const reach = radiusPx + CELL_PX; // a cell counts when its nearest corner could be within the radius
  const c0 = Math.max(0, Math.floor((x - reach) / CELL_PX)),
    c1 = Math.min(grid.cols - 1, Math.floor((x + reach) / CELL_PX));
  const r0 = Math.max(0, Math.floor((y - reach) / CELL_PX)),
    r1 = Math.min(grid.rows - 1, Math.floor((y + reach) / CELL_PX));
  for (let r = r0; r <= r1; r++)
    for (let c = c0; c <= c1; c++) {
      if (grid.bits[c + grid.cols * r] !== 1) continue;
      // distance from (x, y) to the cell's box
      const bx = Math.max(c * CELL_PX - x, 0, x - (c + 1) * CELL_PX),
        by = Math.max(r * CELL_PX - y, 0, y - (r + 1) * CELL_PX);
      if (bx * bx + by * by <= radiusPx * radiusPx) return true;
    }
  return false;
}
