// Editing feedback (paper, Section 4): hair opacity at level 3, highlighted clusters, hairpin
// markers, the scalp outline and a new cluster's footprint. Each lands on the layer that draws it.
import type * as THREE from 'three';
import type { Overlay } from './types.ts';
import type { HeadLayer } from './head.ts';
import type { StrandLayer } from './strands.ts';
import { PinMarkers } from './pins.ts';

export class Overlays {
  private readonly pins = new PinMarkers();

  constructor(
    scene: THREE.Scene,
    private readonly head: HeadLayer,
    private readonly hair: StrandLayer,
  ) {
    scene.add(this.pins.mesh);
  }

  set(o: Partial<Overlay>): void {
    if (o.hairOpacity !== undefined && Number.isFinite(o.hairOpacity))
      this.hair.setOpacity(Math.min(1, Math.max(0, o.hairOpacity)));
    if (o.highlightIds !== undefined) this.hair.setHighlight(o.highlightIds);
    if (o.pins !== undefined) this.pins.set(o.pins);
    this.head.setOverlay(o);
  }

  dispose(): void {
    this.pins.dispose();
  }
}
