// Editing feedback (paper, Section 4): hair opacity at level 3, highlighted clusters, hairpin
// markers, the scalp outline and a new cluster's footprint. Each lands on the layer that draws it.
import type * as THREE from 'three';
import type { Overlay } from './types.ts';
import type { HeadLayer } from './head.ts';
import type { StrandLayer } from './strands.ts';
import { PinMarkers } from './pins.ts';

export class Overlays {
  private readonly pins = new PinMarkers();
  /** What was last asked for, so a clean picture can put it back. */
  private state: Partial<Overlay> = {};

  constructor(
    scene: THREE.Scene,
    private readonly head: HeadLayer,
    private readonly hair: StrandLayer,
  ) {
    scene.add(this.pins.mesh);
  }

  set(o: Partial<Overlay>): void {
    this.state = { ...this.state, ...o };
    if (o.hairOpacity !== undefined && Number.isFinite(o.hairOpacity))
      this.hair.setOpacity(Math.min(1, Math.max(0, o.hairOpacity)));
    if (o.highlightIds !== undefined) this.hair.setHighlight(o.highlightIds);
    if (o.pins !== undefined) this.pins.set(o.pins);
    this.head.setOverlay(o);
  }

  /** Hair opaque, nothing highlighted or outlined (pins are left out by the caller) until restore(). */
  clean(): { restore(): void } {
    const saved = this.state;
    const { pins: _pins, ...rest } = saved;
    this.set({ hairOpacity: 1, highlightIds: [], showScalp: false, footprint: null });
    return {
      restore: () => {
        this.set({ hairOpacity: 1, highlightIds: [], showScalp: false, footprint: null, ...rest });
        this.state = saved;
      },
    };
  }

  dispose(): void {
    this.pins.dispose();
  }
}
