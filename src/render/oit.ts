// Weighted blended order-independent transparency (McGuire and Bavoil 2013) for the hair, in
// WebGL2: the hair draws into two half-float targets (colour x weight with the revealage, and
// the weights), depth-tested against the head's depth, then one full-screen pass lays the
// average over the opaque frame. No sorting, so an edit costs nothing here.
import * as THREE from 'three';
import { OIT_COMPOSITE_FRAG, OIT_VERT } from './shaders.ts';

export class OitPass {
  private target: THREE.WebGLRenderTarget;
  private readonly quad: THREE.Mesh;
  private readonly quadScene = new THREE.Scene();
  private readonly quadCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly saved = new THREE.Color();

  constructor() {
    this.target = this.make(1, 1);
    const material = new THREE.RawShaderMaterial({
      glslVersion: THREE.GLSL3,
      vertexShader: OIT_VERT,
      fragmentShader: OIT_COMPOSITE_FRAG,
      uniforms: { uAccum: { value: null }, uWeight: { value: null } },
      depthTest: false,
      depthWrite: false,
      transparent: true,
      // Premultiplied "over" for colour and alpha alike, so a transparent background keeps it.
      blending: THREE.CustomBlending,
      blendSrc: THREE.OneFactor,
      blendDst: THREE.OneMinusSrcAlphaFactor,
      blendSrcAlpha: THREE.OneFactor,
      blendDstAlpha: THREE.OneMinusSrcAlphaFactor,
    });
    this.quad = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
    this.quad.frustumCulled = false;
    this.quadScene.add(this.quad);
  }

  private make(width: number, height: number): THREE.WebGLRenderTarget {
    const t = new THREE.WebGLRenderTarget(width, height, {
      count: 2,
      type: THREE.HalfFloatType,
      minFilter: THREE.NearestFilter,
      magFilter: THREE.NearestFilter,
      depthBuffer: true,
    });
    return t;
  }

  /**
   * Draws `hair` over what `out` holds: `occluders` (depth only) hide the hair behind them.
   * `coverage` first adds every strand's alpha to the revealage (against the occluders alone),
   * then `hair` (its depth prepass and colour) the front layer's colour: the hair covers what all
   * of it covers, in the colour of what is seen first. The camera's viewport is the whole of `out`.
   */
  render(
    renderer: THREE.WebGLRenderer,
    out: THREE.WebGLRenderTarget | null,
    width: number,
    height: number,
    occluders: THREE.Scene,
    coverage: THREE.Scene,
    hair: THREE.Scene,
    camera: THREE.Camera,
  ): void {
    if (this.target.width !== width || this.target.height !== height) this.target.setSize(width, height);
    const clear = renderer.getClearColor(this.saved);
    const alpha = renderer.getClearAlpha();
    renderer.setRenderTarget(this.target);
    // Revealage (accum.a) starts at 1, the weight sum at 0.
    renderer.setClearColor(0x000000, 1);
    renderer.clear(true, true, false);
    renderer.render(occluders, camera);
    renderer.render(coverage, camera);
    renderer.render(hair, camera);
    renderer.setRenderTarget(out);
    renderer.setClearColor(clear, alpha);
    const u = (this.quad.material as THREE.RawShaderMaterial).uniforms;
    u.uAccum!.value = this.target.textures[0];
    u.uWeight!.value = this.target.textures[1];
    renderer.render(this.quadScene, this.quadCamera);
  }

  dispose(): void {
    this.target.dispose();
    this.quad.geometry.dispose();
    (this.quad.material as THREE.Material).dispose();
  }
}
