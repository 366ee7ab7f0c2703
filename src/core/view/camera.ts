import type { Vec3 } from '../math/vec3.ts';
import { add, addScaled, cross, distance, dot, normalize, rotateAbout, scale, sub } from '../math/vec3.ts';

/**
 * A perspective camera as a plain value (recorded in session logs and project files).
 * Pixels are CSS pixels of the viewport, origin top-left, y down.
 */
export interface Camera {
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly up: Vec3;
  /** Vertical field of view in degrees. */
  readonly fovY: number;
  readonly near: number;
  readonly far: number;
  readonly width: number;
  readonly height: number;
}

export const defaultCamera = (width = 1024, height = 768): Camera => ({
  eye: [0, 8, 62],
  target: [0, 6, 0],
  up: [0, 1, 0],
  fovY: 35,
  near: 1,
  far: 500,
  width,
  height,
});

export interface Basis {
  readonly right: Vec3;
  readonly up: Vec3;
  /** Unit vector from eye towards target. */
  readonly forward: Vec3;
  /** Focal length in pixels. */
  readonly focal: number;
}

export function basis(cam: Camera): Basis {
  const forward = normalize(sub(cam.target, cam.eye));
  let right = normalize(cross(forward, cam.up));
  if (right[0] === 0 && right[1] === 0 && right[2] === 0) right = normalize(cross(forward, [0, 0, 1]));
  const up = cross(right, forward);
  const focal = cam.height / 2 / Math.tan((cam.fovY * Math.PI) / 360);
  return { right, up, forward, focal };
}

export interface Projected {
  readonly x: number;
  readonly y: number;
  /** View depth: distance along the view direction (positive in front of the eye). */
  readonly depth: number;
}

export function project(cam: Camera, p: Vec3, b: Basis = basis(cam)): Projected {
  const d = sub(p, cam.eye);
  const z = dot(d, b.forward);
  const zz = Math.abs(z) < 1e-9 ? 1e-9 : z;
  return {
    x: cam.width / 2 + (dot(d, b.right) * b.focal) / zz,
    y: cam.height / 2 - (dot(d, b.up) * b.focal) / zz,
    depth: z,
  };
}

/** The world point at pixel (x, y) and view depth `depth` (inverse of project). */
export function unproject(cam: Camera, x: number, y: number, depth: number, b: Basis = basis(cam)): Vec3 {
  const u = ((x - cam.width / 2) * depth) / b.focal;
  const v = ((cam.height / 2 - y) * depth) / b.focal;
  return add(add(add(cam.eye, scale(b.forward, depth)), scale(b.right, u)), scale(b.up, v));
}

/** The ray from the eye through pixel (x, y); dir is unit. */
export function pixelRay(cam: Camera, x: number, y: number, b: Basis = basis(cam)): { origin: Vec3; dir: Vec3 } {
  const p = unproject(cam, x, y, 1, b);
  return { origin: cam.eye, dir: normalize(sub(p, cam.eye)) };
}

export const withViewport = (cam: Camera, width: number, height: number): Camera => ({
  ...cam,
  width: Math.max(1, width),
  height: Math.max(1, height),
});

/** Hultquist's virtual trackball: a pixel mapped onto a unit sphere (hyperbola outside it). */
function trackballPoint(cam: Camera, x: number, y: number): Vec3 {
  const r = Math.min(cam.width, cam.height) / 2;
  const px = (x - cam.width / 2) / r;
  const py = (cam.height / 2 - y) / r;
  const d2 = px * px + py * py;
  const pz = d2 < 0.5 ? Math.sqrt(1 - d2) : 0.5 / Math.sqrt(d2);
  return normalize([px, py, pz]);
}

/** Rodrigues rotation of v about the unit axis k, by the angle whose cosine and sine are given. */
function rotateCS(v: Vec3, k: Vec3, c: number, s: number): Vec3 {
  const kv = cross(k, v),
    kd = dot(k, v) * (1 - c);
  return [v[0] * c + kv[0] * s + k[0] * kd, v[1] * c + kv[1] * s + k[1] * kd, v[2] * c + kv[2] * s + k[2] * kd];
}

/**
 * Rotates the camera about its target as the pointer drags from (x0, y0) to (x1, y1). `exact`
 * (the session profile's exactTurns): the rotation's cosine and sine straight from the two
 * trackball points with + - * / and sqrt only, the same bits in every engine; otherwise through
 * Math.atan2, Math.cos and Math.sin, which Chromium and Node round differently in the last bit
 * (a page log with turns replayed in Node drifts by about 1e-15 cm), as logs made before kept.
 */
export function trackball(cam: Camera, x0: number, y0: number, x1: number, y1: number, exact: boolean): Camera {
  const a = trackballPoint(cam, x0, y0);
  const c = trackballPoint(cam, x1, y1);
  const axisView = cross(a, c);
  const s = exact
    ? Math.sqrt(axisView[0] * axisView[0] + axisView[1] * axisView[1] + axisView[2] * axisView[2])
    : Math.hypot(axisView[0], axisView[1], axisView[2]);
  if (s < 1e-9) return cam;
  const b = basis(cam);
  // The view-space axis in world space; the scene turns with the pointer, so the camera turns back.
  const back = scale(b.forward, -1);
  const axis = normalize(add(add(scale(b.right, axisView[0]), scale(b.up, axisView[1])), scale(back, axisView[2])));
  const from = sub(cam.eye, cam.target);
  if (!exact) {
    const angle = Math.atan2(s, dot(a, c));
    return {
      ...cam,
      eye: add(cam.target, rotateAbout(from, axis, -angle)),
      up: normalize(rotateAbout(b.up, axis, -angle)),
    };
  }
  // by -angle: cos = dot / n, sin = -s / n, with n the length of (s, dot), about 1
  const d = dot(a, c),
    n = Math.sqrt(s * s + d * d);
  const cs = d / n,
    sn = -s / n;
  return { ...cam, eye: add(cam.target, rotateCS(from, axis, cs, sn)), up: normalize(rotateCS(b.up, axis, cs, sn)) };
}

/** Moves the eye towards (factor < 1) or away from (factor > 1) the target. */
export function zoom(cam: Camera, factor: number): Camera {
  if (!Number.isFinite(factor) || factor <= 0) return cam;
  const dist = distance(cam.eye, cam.target);
  const next = Math.min(400, Math.max(3, dist * factor));
  return { ...cam, eye: addScaled(cam.target, normalize(sub(cam.eye, cam.target)), next) };
}

/** Slides eye and target in the view plane so the point under the pointer follows it. */
export function pan(cam: Camera, dx: number, dy: number): Camera {
  const b = basis(cam);
  const dist = distance(cam.eye, cam.target);
  const k = dist / b.focal;
  const shift = add(scale(b.right, -dx * k), scale(b.up, dy * k));
  return { ...cam, eye: add(cam.eye, shift), target: add(cam.target, shift) };
}
