// The light rig shared by head and hair, and when the deep opacity maps must be re-rendered.
// The key light turns with the camera (above, left and in front of the viewer), so the side
// being edited is always lit; the maps depend on the light only.
import * as THREE from 'three';
import type { Bounds } from './strand-buffer.ts';
import { DeepOpacityMaps } from './shadow.ts';

export class Lighting {
  readonly lightDir = new THREE.Vector3(0, 1, 0);
  readonly eye = new THREE.Vector3();
  readonly shadows: DeepOpacityMaps;
  /** Uniforms every lit material shares. */
  readonly uniforms = {
    uEye: { value: this.eye },
    uLightDir: { value: this.lightDir },
    uLightColour: { value: new THREE.Vector3(1.25, 1.2, 1.12) },
    uAmbient: { value: new THREE.Vector3(0.22, 0.23, 0.26) },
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
    const k = (i: number): number => -0.45 * m[i]! + 0.75 * m[i + 4]! + 0.55 * m[i + 8]!;
    d.set(k(0), k(1), k(2)).normalize();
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
