// The head: matte skin with the scalp and footprint overlays, plus its depth and opacity
// stand-ins for the shadow passes. One geometry, three meshes.
import * as THREE from 'three';
import type { TriMesh } from '../core/surface/mesh.ts';
import type { Overlay } from './types.ts';
import { DEPTH_FRAG, HEAD_FRAG, HEAD_VERT, OPACITY_FRAG } from './shaders.ts';
import { ADDITIVE, opacityCommon, type Lighting } from './lighting.ts';
import { emptyBounds, type Bounds } from './strand-buffer.ts';

export class HeadLayer {
  /** Centre the hair's volume shading turns around: a little above the middle of the head. */
  readonly centre = new THREE.Vector3(0, 6, 0);
  bounds: Bounds = emptyBounds();
  private readonly uniforms;
  private readonly materials: THREE.RawShaderMaterial[];
  private geometry: THREE.BufferGeometry | null = null;
  private meshes: THREE.Mesh[] = [];

  constructor(
    lighting: Lighting,
    private readonly scenes: readonly [
      colour: THREE.Scene,
      depth: THREE.Scene,
      opacity: THREE.Scene,
      occluder: THREE.Scene,
    ],
  ) {
    this.uniforms = {
      ...lighting.shadows.uniforms,
      ...lighting.uniforms,
      uSkin: { value: new THREE.Vector3(0.72, 0.5, 0.4) },
      uShowScalp: { value: 0 },
      uFootCentre: { value: new THREE.Vector3() },
      uFootNormal: { value: new THREE.Vector3(0, 1, 0) },
      uFootRadius: { value: 0 },
    };
    const raw = (p: THREE.ShaderMaterialParameters): THREE.RawShaderMaterial =>
      new THREE.RawShaderMaterial({ glslVersion: THREE.GLSL3, vertexShader: HEAD_VERT, side: THREE.DoubleSide, ...p });
    this.materials = [
      raw({ fragmentShader: HEAD_FRAG, uniforms: this.uniforms }),
      raw({ fragmentShader: DEPTH_FRAG, uniforms: {} }),
      // The head blocks the light entirely, counted half a cm under its surface so that hair
      // lying on it is not darkened by it.
      raw({
        fragmentShader: OPACITY_FRAG,
        ...ADDITIVE,
        uniforms: { ...opacityCommon(lighting.shadows), uAlpha: { value: 6 }, uDepthOffset: { value: 0.5 } },
      }),
      // Depth only, in the view: hides the hair behind the head in the transparent hair pass.
      raw({ fragmentShader: DEPTH_FRAG, uniforms: {}, colorWrite: false }),
    ];
  }

  /** Replaces the surface; a mesh without a triangle shows no head. */
  set(mesh: TriMesh): void {
    this.clear();
    if (mesh.positions.length < 9 || mesh.indices.length < 3) return;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    geometry.computeVertexNormals();
    const nv = mesh.positions.length / 3;
    const scalp = mesh.scalp && mesh.scalp.length === nv ? mesh.scalp : new Float32Array(nv);
    geometry.setAttribute('scalp', new THREE.BufferAttribute(scalp, 1));
    const hb = emptyBounds();
    const p = mesh.positions;
    for (let i = 0; i < p.length; i += 3) {
      const x = p[i]!,
        y = p[i + 1]!,
        z = p[i + 2]!;
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
      hb.valid = true;
      hb.min[0] = Math.min(hb.min[0], x);
      hb.min[1] = Math.min(hb.min[1], y);
      hb.min[2] = Math.min(hb.min[2], z);
      hb.max[0] = Math.max(hb.max[0], x);
      hb.max[1] = Math.max(hb.max[1], y);
      hb.max[2] = Math.max(hb.max[2], z);
    }
    if (hb.valid)
      this.centre.set(
        (hb.min[0] + hb.max[0]) / 2,
        (hb.min[1] + hb.max[1]) / 2 + 0.1 * (hb.max[1] - hb.min[1]),
        (hb.min[2] + hb.max[2]) / 2,
      );
    this.geometry = geometry;
    this.bounds = hb;
    this.meshes = this.materials.map((m, i) => {
      const mesh = new THREE.Mesh(geometry, m);
      mesh.frustumCulled = false;
      mesh.renderOrder = -1;
      this.scenes[i]!.add(mesh);
      return mesh;
    });
  }

  /** The head's share of the overlays: the scalp outline and a new cluster's footprint. */
  setOverlay(o: Partial<Overlay>): void {
    const u = this.uniforms;
    if (o.showScalp !== undefined) u.uShowScalp.value = o.showScalp ? 1 : 0;
    if (o.footprint !== undefined) {
      const f = o.footprint;
      if (f && Number.isFinite(f.radius) && f.radius > 0) {
        u.uFootCentre.value.set(f.centre[0], f.centre[1], f.centre[2]);
        u.uFootNormal.value.set(f.normal[0], f.normal[1], f.normal[2]).normalize();
        u.uFootRadius.value = f.radius;
      } else u.uFootRadius.value = 0;
    }
  }

  private clear(): void {
    for (const m of this.meshes) m.removeFromParent();
    this.geometry?.dispose();
    this.geometry = null;
    this.meshes = [];
    this.bounds = emptyBounds();
  }

  dispose(): void {
    this.clear();
    for (const m of this.materials) m.dispose();
  }
}
