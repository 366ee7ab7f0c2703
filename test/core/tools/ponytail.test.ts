// The ponytail session recorded in the browser (e2e/tools-ponytail.test.ts), replayed in Node:
// four clusters combed together, each pinned where they meet, the tails combed afterwards.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { withViewport } from '../../../src/core/view/camera.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { tipSpread } from '../../support/ponytail-check.ts';
import { FIXTURES } from '../../support/paths.ts';
import { testEngine } from '../../support/engine.ts';

const log = parseSessionLog(readFileSync(resolve(FIXTURES, 'ponytail.session.json'), 'utf8'));

describe('ponytail session log', () => {
  it('replays to a ponytail whose pins held while the tails were combed', () => {
    const scene = defaultSurface('first');
    const e = testEngine({
      ...scene,
      camera: withViewport(log.camera, log.viewport.width, log.viewport.height),
      style: log.style,
      level: log.settings.level,
      eraser: log.settings.eraser,
      activeColour: log.settings.activeColour,
    });
    let implanted: Hairstyle | null = null;
    let pinned: Hairstyle | null = null;
    const tools: string[] = [];
    let seen = e.lastStroke;
    for (const ev of log.events) {
      e.handle(ev);
      if (e.lastStroke !== seen && e.lastStroke) {
        seen = e.lastStroke;
        if (e.lastStroke.changed) tools.push(e.lastStroke.tool!);
        if (e.lastStroke.tool === 'implant') implanted = e.committed;
        if (e.lastStroke.tool === 'hairpin') pinned = e.committed;
      }
    }
    const done = e.committed;
    expect(tools.filter((t) => t === 'implant').length).toBe(4);
    expect(tools.filter((t) => t === 'hairpin').length).toBe(4);
    expect(tools.filter((t) => t === 'comb').length).toBeGreaterThanOrEqual(8);
    // every cluster pinned once; nothing from the root to its pin moved after pinning
    expect(done.clusters.map((c) => c.pins.length)).toEqual([1, 1, 1, 1]);
    for (const c of done.clusters) {
      const p = pinned!.clusters.find((b) => b.id === c.id)!;
      expect(c.pins).toEqual(p.pins);
      expect(c.points.slice(0, c.pins[0]! + 1)).toEqual(p.points.slice(0, c.pins[0]! + 1));
    }
    // the tails were combed after pinning, and the tips are gathered
    expect(done.clusters.some((c, i) => JSON.stringify(c.points) !== JSON.stringify(pinned!.clusters[i]!.points))).toBe(
      true,
    );
    expect(tipSpread(done)).toBeLessThan(0.5 * tipSpread(implanted!));
    // undoing every step gives the bald head back
    while (e.state.history.canUndo) e.handle({ type: 'command', name: 'undo', t: 1e9 });
    expect(e.committed.clusters).toEqual([]);
  });
});
