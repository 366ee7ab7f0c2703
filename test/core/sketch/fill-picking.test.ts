// Fill is hair for picking (issue 10, picking version 3): a stroke that starts on fill strands,
// far from every cluster and from the head, is on hair (an eraser stroke there is a cut, not the
// colour wheel); logs made before (picking 1 and 2) replay as they were read.
import { describe, expect, it } from 'vitest';
import { DEFAULT_COLOUR } from '../../../src/core/hair/cluster.ts';
import { emptyHairstyle, type Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import type { PointerInput } from '../../../src/core/formats/session-log.ts';
import { CELL_PX, fillNear } from '../../../src/core/sketch/fill-screen.ts';
import { Targets } from '../../../src/core/sketch/targets.ts';
import { FillCache } from '../../../src/core/strands/fill-cache.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { basis, project } from '../../../src/core/view/camera.ts';
import { around, scalpLocks } from '../../support/head-views.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';
import { NEWEST_PROFILE } from '../../../src/core/profile/profile.ts';

const scene = defaultSurface('first');
const { surface, field, mesh } = scene;
const full = scalpLocks(
  { ...emptyHairstyle(), fill: { on: true, density: 0.5 } },
  { surface, field, activeColour: DEFAULT_COLOUR, followHead: true },
);
const cache = new FillCache(mesh, field);
const fillOf = (s: Hairstyle) => cache.update(s);
const cam = around(0);

/** Starts on a coarse grid below the crown where clusters and head are farther than 30 px but fill is not. */
function fillOnlyStarts(): [number, number][] {
  const out: [number, number][] = [];
  for (let y = 300; y < 700; y += 20)
    for (let x = 100; x < 924; x += 20) {
      if (
        !new Targets(full, cam, surface, x, y, 1, { silhouettePicking: true, fillIsHair: false }).under.has('nothing')
      )
        continue;
      if (!new Targets(full, cam, surface, x, y, 1, NEWEST_PROFILE, fillOf).under.has('nothing')) out.push([x, y]);
    }
  return out;
}
const starts = fillOnlyStarts();

/** The nearest projected fill strand point to (x, y), by brute force. */
function nearestFillPx(x: number, y: number): number {
  const b = basis(cam);
  let best = Infinity;
  for (const g of cache.update(full).values())
    for (let i = 0; i < g.positions.length; i += 3) {
      const p = project(cam, [g.positions[i]!, g.positions[i + 1]!, g.positions[i + 2]!], b);
      if (p.depth > cam.near) best = Math.min(best, Math.hypot(p.x - x, p.y - y));
    }
  return best;
}

let clock = 0;
const ev = (phase: PointerInput['phase'], x: number, y: number): PointerInput => ({
  type: 'pointer',
  phase,
  x,
  y,
  pressure: 0.5,
  pointerType: 'mouse',
  eraser: false,
  barrel: false,
  buttons: phase === 'up' ? 0 : 1,
  t: (clock += 8),
});

describe('fill is hair for picking (version 3)', () => {
  it('finds starts on fill that the clusters alone leave empty, and each lies within 30 px of a fill strand', () => {
    expect(starts.length).toBeGreaterThan(5);
    for (const [x, y] of starts.slice(0, 4)) expect(nearestFillPx(x, y)).toBeLessThanOrEqual(30 + CELL_PX * Math.SQRT2);
  });

  it('says no fill is near where no fill strand point lies within 30 px', () => {
    // beside the head, well away from the hair: empty with fill too
    const far: [number, number][] = [
      [20, 20],
      [1000, 40],
      [30, 740],
    ];
    for (const [x, y] of far) {
      expect(nearestFillPx(x, y)).toBeGreaterThan(30);
      expect(fillNear(full, fillOf, cam, x, y, 30)).toBe(false);
      expect(new Targets(full, cam, surface, x, y, 1, NEWEST_PROFILE, fillOf).under.has('nothing')).toBe(true);
    }
  });

  it('with fill off, fill does not count (picking 3 reads as 2)', () => {
    const off = { ...full, fill: { on: false, density: 0.5 } };
    const [x, y] = starts[0]!;
    expect(new Targets(off, cam, surface, x, y, 1, NEWEST_PROFILE, fillOf).under.has('nothing')).toBe(true);
  });

  it('an eraser stroke starting on fill is a cut in new logs, and the colour wheel in logs made before', () => {
    const [x, y] = starts[0]!;
    const e = testEngine({ ...scene, camera: cam, style: full, level: 1, eraser: true });
    expect(e.sessionLog().settings.picking).toBe(4);
    e.handle(ev('down', x, y));
    for (let k = 1; k <= 30; k++) e.handle(ev('move', x + 10 * k, y + 1));
    e.handle(ev('up', x + 300, y + 1));
    expect(e.lastStroke?.tool).toBe('cut');
    const log = e.sessionLog();
    expect(replay(log, scene).committed).toEqual(e.committed);
    expect(replay({ ...log, settings: { ...log.settings, picking: 2 } }, scene).lastStroke?.tool).toBe('colour');
  });
});
