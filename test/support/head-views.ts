// Views of the default head from the front, both sides and the back, and locks drawn in them
// from the crown down as a person does (head-following depth and fill tests share them).
import { basis, defaultCamera, type Camera } from '../../src/core/view/camera.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { implantTool } from '../../src/core/tools/implant.ts';
import type { TestContext } from './tools-fixtures.ts';
import { run, stroke } from './tools-fixtures.ts';

export const W = 1024,
  H = 768;

export const viewFrom = (eye: Vec3, target: Vec3 = [0, 6, 0]): Camera => ({ ...defaultCamera(W, H), eye, target });
/** Each view with the pixel columns its locks are drawn down (side views: the crown and behind the ear). */
export const VIEWS: readonly { cam: Camera; columns: readonly number[] }[] = [
  { cam: viewFrom([0, 8, 62]), columns: [W / 2 - 90, W / 2, W / 2 + 90] },
  { cam: viewFrom([-62, 8, 0]), columns: [W / 2 - 90, W / 2] },
  { cam: viewFrom([62, 8, 0]), columns: [W / 2, W / 2 + 90] },
  { cam: viewFrom([0, 8, -62]), columns: [W / 2 - 90, W / 2, W / 2 + 90] },
];

/** The first pixel row down column x whose ray meets the head, or null. */
export function topOfHead(ctx: TestContext, x: number): number | null {
  for (let y = 0; y < H; y += 2) {
    const b = basis(ctx.camera);
    const dir = [
      b.forward[0] * b.focal + b.right[0] * (x - W / 2) - b.up[0] * (y - H / 2),
      b.forward[1] * b.focal + b.right[1] * (x - W / 2) - b.up[1] * (y - H / 2),
      b.forward[2] * b.focal + b.right[2] * (x - W / 2) - b.up[2] * (y - H / 2),
    ] as Vec3;
    if (ctx.surface.raycast(ctx.camera.eye, dir, ctx.camera.near)) return y;
  }
  return null;
}

/** Locks drawn from the crown straight down the screen, `drop` px long, at the given columns. */
export function drawLocks(style: Hairstyle, ctx: TestContext, columns: readonly number[], drop = 440, below = 24) {
  const locks: { id: number; view: Camera }[] = [];
  for (const x of columns) {
    const top = topOfHead(ctx, x);
    if (top === null) continue;
    const y0 = top + below;
    const pts: [number, number][] = [];
    for (let i = 0; i <= 60; i++) pts.push([x, y0 + (drop * i) / 60]);
    const next = run(implantTool, style, stroke(pts, 3), ctx);
    locks.push({ id: style.nextId, view: ctx.camera });
    style = next;
  }
  return { style, locks };
}

/** The camera at `deg` degrees round the head from the front (towards +x), at the default distance. */
export const around = (deg: number): Camera => {
  const a = (deg * Math.PI) / 180;
  return viewFrom([62 * Math.sin(a), 8, 62 * Math.cos(a)]);
};

/**
 * 24 locks over the whole scalp, drawn from the crown down from eight views round the head: two
 * near the top of each view and one lower down (the back and sides: above the nape and the ears).
 */
export function scalpLocks(style: Hairstyle, ctx: Omit<TestContext, 'camera'>): Hairstyle {
  for (let v = 0; v < 8; v++) {
    const ctxV = { ...ctx, camera: around(v * 45) };
    const shift = v % 2 ? 40 : 0; // the diagonal views' locks would meet the front and back ones
    style = drawLocks(style, ctxV, [W / 2 - 110 + shift, W / 2 + 110 + shift], 440, 30).style;
    const below = v === 0 || v === 1 || v === 7 ? 40 : v >= 3 && v <= 5 ? 220 : 150;
    style = drawLocks(style, ctxV, [W / 2], 440, below).style;
  }
  return style;
}
