// Hairpins as small green markers, drawn over the hair so that a pin under strands still shows.
import * as THREE from 'three';
import type { Vec3 } from '../core/math/vec3.ts';

export class PinMarkers {
  readonly mesh: THREE.InstancedMesh;
  private readonly geometry = new THREE.SphereGeometry(0.35, 16, 12);
  private readonly material = new THREE.MeshBasicMaterial({
    color: 0x33ee55,
    depthTest: false,
    transparent: true,
    opacity: 0.9,
  });
  private readonly m = new THREE.Matrix4();

  constructor(private capacity = 64) {
    this.mesh = this.make(capacity);
  }

  private make(capacity: number): THREE.InstancedMesh {
    const mesh = new THREE.InstancedMesh(this.geometry, this.material, capacity);
    mesh.count = 0;
    mesh.frustumCulled = false;
    mesh.renderOrder = 1e9;
    return mesh;
  }

  set(points: readonly Vec3[]): void {
    const finite = points.filter((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]) && Number.isFinite(p[2]));
    if (finite.length > this.capacity) {
      // Grow by doubling; the old instance buffer is released with the mesh's dispose.
      while (this.capacity < finite.length) this.capacity *= 2;
      const parent = this.mesh.parent;
      const next = this.make(this.capacity);
      this.mesh.dispose();
      parent?.remove(this.mesh);
      parent?.add(next);
      (this as { mesh: THREE.InstancedMesh }).mesh = next;
    }
    finite.forEach((p, i) => {
      this.m.makeTranslation(p[0], p[1], p[2]);
      this.mesh.setMatrixAt(i, this.m);
    });
    this.mesh.count = finite.length;
    this.mesh.instanceMatrix.needsUpdate = true;
  }

  dispose(): void {
    this.mesh.dispose();
    this.geometry.dispose();
    this.material.dispose();
  }
}
