import type { Camera } from '../core/view/camera.ts';
import type { TriMesh } from '../core/surface/mesh.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import type { HairStrands } from '../core/strands/hair-strands.ts';
import type { Vec3 } from '../core/math/vec3.ts';

/** Editing feedback drawn over the hair (paper, Section 4). */
export interface Overlay {
  /** 1 = opaque hair; level 3 shows hair semi-transparent (e.g. 0.25) so the scalp is visible. */
  readonly hairOpacity: number;
  /** Clusters tinted green (lengthening target). */
  readonly highlightIds: readonly number[];
  /** Hairpins: world positions drawn as green highlights. */
  readonly pins: readonly Vec3[];
  /** Outline of the footprint a new cluster would have (circle on the surface), or null. */
  readonly footprint: { readonly centre: Vec3; readonly normal: Vec3; readonly radius: number } | null;
  /** Outline the scalp region of the surface. */
  readonly showScalp: boolean;
}

/** A picture for export: the hair opaque, no overlays, rendered apart from the view. */
export interface PictureOptions {
  /** Longest side in px, 16 to 4096 (the view's size when absent). */
  readonly size?: number;
  /** Transparent background instead of the view's grey. */
  readonly transparent?: boolean;
  /** Front, side, back and three-quarter views in a 2 x 2 sheet instead of the current view. */
  readonly sheet?: boolean;
}

/** The renderer as the app sees it. Lives in src/render, uses three.js and WebGL2. */
export interface HairView {
  setSurface(mesh: TriMesh): void;
  setCamera(cam: Camera): void;
  /**
   * Shows these clusters. Clusters are immutable values: only clusters whose ClusterStrands
   * object changed since the last call are re-uploaded; ids no longer present are dropped.
   */
  setHair(style: Hairstyle, strands: HairStrands): void;
  setOverlay(overlay: Partial<Overlay>): void;
  resize(width: number, height: number, pixelRatio?: number): void;
  render(): void;
  /** PNG of the current view, as it is on screen. */
  toPNG(): Promise<Blob>;
  /** PNG for export (see PictureOptions); throws a RangeError for a size out of range. */
  picture(options?: PictureOptions): Promise<Blob>;
  /**
   * While a stroke is drawn or the view turns: a fraction of the strands, widened to keep the
   * coverage; false returns to the full hair on the next render.
   */
  setMoving(moving: boolean): void;
  dispose(): void;
}
