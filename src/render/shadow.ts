// Deep opacity maps (Yuksel and Keyser 2008) for the key light: pass 1 renders the nearest
// occluder depth from the light, pass 2 adds up hair opacity in 4 layers behind it. Both are
// rendered only when hair, surface or light change; every frame just samples them.
import * as THREE from 'three';
import type { Bounds } from './strand-buffer.ts';

export const SHADOW_SIZE = 1024;
/** Layer ends in cm behind the first occluder as seen from the light. */
export const LAYERS = new THREE.Vector4(0.4, 1.2, 3.0, 7.0);

export class DeepOpacityMaps {
  readonly camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 10);
  readonly depthTarget: THREE.WebGLRenderTarget;
  readonly opacityTarget: THREE.WebGLRenderTarget;
  /** Uniforms shared by every material that receives the shadow. */
  readonly uniforms = {
    uDepthMap: { value: null as THREE.Texture | null },
    uOpacityMap: { value: null as THREE.Texture | null },
    uLightViewProj: { value: new THREE.Matrix4() },
    uLayers: { value: LAYERS },
    uDepthRange: { value: 10 },
    uKappa: { value: 0.9 },
    uShadowOn: { value: 1 },
    /** Light-space x and y axes (unit, world) and the map's extent along them, cm. */
    uLightX: { value: new THREE.Vector3(1, 0, 0) },
    uLightY: { value: new THREE.Vector3(0, 1, 0) },
    uMapCm: { value: new THREE.Vector2(40, 40) },
    /** Radius of the head's soft shadow filter, cm: a broad studio key light, not a point. */
    uSoftCm: { value: 0.45 },
  };
  readonly mapSize = new THREE.Vector2(SHADOW_SIZE, SHADOW_SIZE);
  private readonly centre = new THREE.Vector3();
  private readonly savedClear = new THREE.Color();

  constructor(size = SHADOW_SIZE, floatBlend = true) {
    this.mapSize.set(size, size);
    const depthTexture = new THREE.DepthTexture(size, size, THREE.UnsignedIntType);
    depthTexture.minFilter = THREE.NearestFilter;
    depthTexture.magFilter = THREE.NearestFilter;
    this.depthTarget = new THREE.WebGLRenderTarget(size, size, {
      depthBuffer: true,
      depthTexture,
      type: THREE.UnsignedByteType,
    });
    this.opacityTarget = new THREE.WebGLRenderTarget(size, size, {
      depthBuffer: false,
      type: floatBlend ? THREE.HalfFloatType : THREE.UnsignedByteType,
      minFilter: THREE.LinearFilter,
      magFilter: THREE.LinearFilter,
    });
    this.uniforms.uDepthMap.value = depthTexture;
    this.uniforms.uOpacityMap.value = this.opacityTarget.texture;
  }

  /**
   * Points the orthographic light camera along -lightDir and fits it to `b` as seen from the
   * light (the box's corners in light space, not its bounding sphere), so that the map's texels
   * are as small as the scene allows.
   */
  fit(b: Bounds, lightDir: THREE.Vector3): void {
    const lo = new THREE.Vector3(-10, -10, -10),
      hi = new THREE.Vector3(10, 10, 10);
    if (b.valid) {
      lo.set(b.min[0], b.min[1], b.min[2]);
      hi.set(b.max[0], b.max[1], b.max[2]);
    }
    this.centre.addVectors(lo, hi).multiplyScalar(0.5);
    const r = Math.max(1, 0.5 * lo.distanceTo(hi));
    const cam = this.camera;
    cam.position.copy(this.centre).addScaledVector(lightDir, 2 * r);
    cam.up.set(0, 1, 0);
    if (Math.abs(lightDir.y) > 0.99) cam.up.set(0, 0, 1);
    cam.lookAt(this.centre);
    cam.updateMatrixWorld(true);
    // Extent of the box's corners along the light camera's axes (square texels: one half-size).
    const x = new THREE.Vector3().setFromMatrixColumn(cam.matrixWorld, 0);
    const y = new THREE.Vector3().setFromMatrixColumn(cam.matrixWorld, 1);
    let half = 0;
    const c = new THREE.Vector3();
    for (let i = 0; i < 8; i++) {
      c.set(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z).sub(this.centre);
      half = Math.max(half, Math.abs(c.dot(x)), Math.abs(c.dot(y)));
    }
    // A margin for the soft filter's reach and for ribbons wider than a texel at the edge.
    half = Math.max(1, half + 1);
    cam.left = -half;
    cam.right = half;
    cam.top = half;
    cam.bottom = -half;
    cam.near = r * 0.9;
    cam.far = r * 3.1;
    cam.updateProjectionMatrix();
    this.uniforms.uLightViewProj.value.multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse);
    this.uniforms.uDepthRange.value = cam.far - cam.near;
    this.uniforms.uLightX.value.copy(x);
    this.uniforms.uLightY.value.copy(y);
    this.uniforms.uMapCm.value.set(2 * half, 2 * half);
  }

  render(renderer: THREE.WebGLRenderer, depthScene: THREE.Scene, opacityScene: THREE.Scene): void {
    const prevTarget = renderer.getRenderTarget();
    const prevClear = renderer.getClearColor(this.savedClear);
    const prevAlpha = renderer.getClearAlpha();
    renderer.setRenderTarget(this.depthTarget);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, true, false);
    renderer.render(depthScene, this.camera);
    renderer.setRenderTarget(this.opacityTarget);
    renderer.clear(true, false, false);
    renderer.render(opacityScene, this.camera);
    renderer.setRenderTarget(prevTarget);
    renderer.setClearColor(prevClear, prevAlpha);
  }

  dispose(): void {
    this.depthTarget.depthTexture?.dispose();
    this.depthTarget.dispose();
    this.opacityTarget.dispose();
  }
}
