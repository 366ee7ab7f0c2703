// The light rig shared by head and hair, and when the deep opacity maps must be re-rendered.
// Key, fill and rim turn with the camera (the key above, left and in front of the viewer), so
// the side being edited is always lit; the maps depend on the key only. Strengths: key, fill
// and ambient add up to about 1 on hair facing the viewer, so a colour renders as itself.
import * as THREE from 'three';
import type { Bounds } from './strand-buffer.ts';
import { DeepOpacityMaps } from './shadow.ts';

export class Lighting {
  readonly lightDir = new THREE.Vector3(0, 1, 0);
  readonly fillDir = new THREE.Vector3(1, 0, 0);
  readonly rimDir = new THREE.Vector3(0, 0, -1);
  readonly eye = new THREE.Vector3();
  /** A key light fixed in the world instead of following the camera (tests: back lighting). */
  keyOverride: THREE.Vector3 | null = null;
  readonly shadows: DeepOpacityMaps;
  /** Uniforms every lit material shares. */
  readonly uniforms = {
    uEye: { value: this.eye },
    uLightDir: { value: this.lightDir },
    uLightColour: { value: new THREE.Vector3(1.1, 1.06, 1.0) },
    uFillDir: { value: this.fillDir },
    uFillColour: { value: new THREE.Vector3(0.22, 0.24, 0.28) },
    uRimDir: { value: this.rimDir },
    uRimColour: { value: new THREE.Vector3(0.55, 0.55, 0.6) },
    uAmbient: { value: new THREE.Vector3(0.15, 0.16, 0.18) },
  };
  dirty = true;
  on = true;
  updates = 0;

  constructor(floatBlend: boolean) {
    this.shadows = new DeepOpacityMaps(undefined, floatBlend);
  }

  /** Follows the camera; marks the maps dirty only when the light really turned. */
  follow(camera: THREE.PerspectiveCamera): void {
    this.eye.copy(camera.position);
    const m = camera.matrixWorld.elements;
    const d = this.lightDir;
    const lx = d.x,
      ly = d.y,
      lz = d.z;
    // Camera axes: right m[0..2], up m[4..6], back (towards the viewer) m[8..10].
    const rig = (v: THREE.Vector3, right: number, up: number, back: number): THREE.Vector3 =>
      v
        .set(
          right * m[0]! + up * m[4]! + back * m[8]!,
          right * m[1]! + up * m[5]! + back * m[9]!,
          right * m[2]! + up * m[6]! + back * m[10]!,
        )
        .normalize();
    if (this.keyOverride) d.copy(this.keyOverride).normalize();
    else rig(d, -0.45, 0.75, 0.55);
    rig(this.fillDir, 0.75, -0.1, 0.65);
    rig(this.rimDir, 0.25, 0.55, -0.8);
    if (Math.abs(d.x - lx) + Math.abs(d.y - ly) + Math.abs(d.z - lz) > 1e-7) this.dirty = true;
  }

  setShadows(on: boolean): void {
    this.on = on;
    this.shadows.uniforms.uShadowOn.value = on ? 1 : 0;
    this.dirty = true;
  }

  /** Renders the maps when something they show changed. */
  update(renderer: THREE.WebGLRenderer, bounds: Bounds, depthScene: THREE.Scene, opacityScene: THREE.Scene): void {
    if (!this.dirty || !this.on) return;
    this.shadows.fit(bounds, this.lightDir);
    this.shadows.render(renderer, depthScene, opacityScene);
    this.dirty = false;
    this.updates++;
  }

  dispose(): void {
    this.shadows.dispose();
  }
}

/** Additive blending without depth: how every pass into the opacity layers draws. */
export const ADDITIVE = {
  blending: THREE.CustomBlending,
  blendEquation: THREE.AddEquation,
  blendSrc: THREE.OneFactor,
  blendDst: THREE.OneFactor,
  depthTest: false,
  depthWrite: false,
} as const;

/** Uniforms of the opacity pass that any occluder (head or hair) needs. */
export function opacityCommon(shadows: DeepOpacityMaps): Record<string, THREE.IUniform> {
  return {
    uDepthMap: shadows.uniforms.uDepthMap,
    uMapSize: { value: shadows.mapSize },
    uLayers: shadows.uniforms.uLayers,
    uDepthRange: shadows.uniforms.uDepthRange,
  };
}

export function mergeBounds(into: Bounds, b: Bounds): void {
  if (!b.valid) return;
  for (let i = 0; i < 3; i++) {
    into.min[i] = Math.min(into.min[i]!, b.min[i]!);
    into.max[i] = Math.max(into.max[i]!, b.max[i]!);
  }
  into.valid = true;
}
