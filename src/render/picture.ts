// Pictures for export: rendered in tiles of at most TILE px (camera view offsets), so that a
// 4096 px picture needs no 4096 px drawing buffer, and laid out on a 2D canvas; a contact sheet
// is four such pictures (front, side, back, three-quarter) around the current view's target.
import * as THREE from 'three';
import type { PictureOptions } from './types.ts';

export const TILE = 1024;
export const MAX_PICTURE = 4096;
/** Sheet views: angle about the vertical through the target, from the front (+z), degrees. */
export const SHEET_VIEWS = [0, 90, 180, 35] as const;

/** Renders the whole picture, or the tile (x, y, w, h) of it, into `target`. */
export type TileRenderer = (
  target: THREE.WebGLRenderTarget,
  camera: THREE.PerspectiveCamera,
  fullWidth: number,
  fullHeight: number,
) => void;

/** Width and height of a picture whose longest side is `size`, at the view's aspect. */
export function pictureSize(size: number, aspect: number): { width: number; height: number } {
  if (!Number.isInteger(size) || size < 16 || size > MAX_PICTURE)
    throw new RangeError(`picture size must be a whole number of pixels from 16 to ${MAX_PICTURE}, not ${size}`);
  return aspect >= 1
    ? { width: size, height: Math.max(1, Math.round(size / aspect)) }
    : { width: Math.max(1, Math.round(size * aspect)), height: size };
}

/** One picture into `ctx` at (ox, oy): tile by tile, straight (not premultiplied) alpha. */
export function renderTiled(
  renderer: THREE.WebGLRenderer,
  render: TileRenderer,
  camera: THREE.PerspectiveCamera,
  width: number,
  height: number,
  ctx: CanvasRenderingContext2D,
  ox: number,
  oy: number,
): void {
  const target = new THREE.WebGLRenderTarget(Math.min(TILE, width), Math.min(TILE, height), { samples: 4 });
  try {
    for (let y = 0; y < height; y += TILE) {
      for (let x = 0; x < width; x += TILE) {
        const w = Math.min(TILE, width - x),
          h = Math.min(TILE, height - y);
        target.setSize(w, h);
        camera.setViewOffset(width, height, x, y, w, h);
        camera.updateProjectionMatrix();
        render(target, camera, width, height);
        const px = new Uint8Array(w * h * 4);
        renderer.readRenderTargetPixels(target, 0, 0, w, h, px);
        const img = ctx.createImageData(w, h);
        // GL rows run bottom up; the blend left colour premultiplied by alpha.
        for (let r = 0; r < h; r++) {
          const src = (h - 1 - r) * w * 4;
          for (let i = 0; i < w * 4; i += 4) {
            const a = px[src + i + 3]!;
            const k = a > 0 && a < 255 ? 255 / a : 1;
            const o = r * w * 4 + i;
            img.data[o] = Math.min(255, Math.round(px[src + i]! * k));
            img.data[o + 1] = Math.min(255, Math.round(px[src + i + 1]! * k));
            img.data[o + 2] = Math.min(255, Math.round(px[src + i + 2]! * k));
            img.data[o + 3] = a;
          }
        }
        ctx.putImageData(img, ox + x, oy + y);
      }
    }
  } finally {
    camera.clearViewOffset();
    target.dispose();
  }
}

/** Cameras of the sheet: the current one turned about the vertical through its target. */
export function sheetCameras(camera: THREE.PerspectiveCamera, target: THREE.Vector3): THREE.PerspectiveCamera[] {
  const d = camera.position.clone().sub(target);
  const r = Math.hypot(d.x, d.z);
  return SHEET_VIEWS.map((deg) => {
    const a = (deg * Math.PI) / 180;
    const c = camera.clone();
    c.up.set(0, 1, 0);
    c.position.set(target.x + r * Math.sin(a), camera.position.y, target.z + r * Math.cos(a));
    c.lookAt(target);
    c.updateMatrixWorld(true);
    return c;
  });
}

export async function encodePng(canvas: HTMLCanvasElement): Promise<Blob> {
  return await new Promise<Blob>((resolve, reject) =>
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'),
  );
}

export type { PictureOptions };
