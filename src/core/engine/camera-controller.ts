// The view: the virtual trackball (paper, Section 4) on the barrel button or the right button,
// pan on Shift+barrel or the middle button, zoom on the wheel, the viewport's size, and Home
// (back to the view the session started with). How exactly a turn and a zoom are computed is the
// session profile's.
import type { Profile } from '../profile/profile.ts';
import { exactExp } from '../math/exact.ts';
import { type Camera, pan, trackball, withViewport, zoom } from '../view/camera.ts';

/** Wheel zoom: factor e^(deltaY * this). */
const WHEEL_ZOOM = 0.0015;

export class CameraController {
  camera: Camera;
  private home: Camera;
  private drag: { readonly kind: 'rotate' | 'pan'; x: number; y: number } | null = null;

  constructor(
    start: Camera,
    private readonly profile: Pick<Profile, 'exactTurns' | 'exactZoom' | 'homeFramesMesh'>,
  ) {
    this.camera = start;
    this.home = start;
  }

  get dragging(): 'rotate' | 'pan' | null {
    return this.drag?.kind ?? null;
  }

  startDrag(kind: 'rotate' | 'pan', x: number, y: number): void {
    this.drag = { kind, x, y };
  }

  /** The pointer moved to (x, y) during a drag (null: a position that is not a number). */
  dragTo(x: number | null, y: number | null): void {
    const d = this.drag;
    if (!d || x === null || y === null) return;
    this.camera =
      d.kind === 'rotate'
        ? trackball(this.camera, d.x, d.y, x, y, this.profile.exactTurns)
        : pan(this.camera, x - d.x, y - d.y);
    d.x = x;
    d.y = y;
  }

  endDrag(): void {
    this.drag = null;
  }

  wheel(deltaY: number): void {
    const x = Math.max(-500, Math.min(500, deltaY)) * WHEEL_ZOOM;
    // exactly the same bits in the page and in Node with exactZoom
    this.camera = zoom(this.camera, this.profile.exactZoom ? exactExp(x) : Math.exp(x));
  }

  resize(width: number, height: number): void {
    this.camera = withViewport(this.camera, Math.round(width), Math.round(height));
  }

  /**
   * A new mesh's framing: the view now, and where Home goes from now on (in work from before
   * homing 2, Home kept the view the session started with, which can miss a mesh off the origin).
   */
  frame(camera: Camera): void {
    this.camera = camera;
    if (this.profile.homeFramesMesh) this.home = camera;
  }

  /** Back to the view the session started with (or the loaded mesh's framing), in today's viewport (a drag in progress ends). */
  goHome(): void {
    this.drag = null;
    this.camera = withViewport(this.home, this.camera.width, this.camera.height);
  }
}
