// Lengthening from just past a lock's tip (issue 29, item 5): in new work (picking 4) a light stroke
// begun up to 30 px beyond the end, on from its last segment, lengthens the lock; before, only a
// start within 16 px did, and 20 px below read as a comb. Beside the end it stays a comb.
import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { parseSessionLog, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { nearestClusterEnd } from '../../../src/core/sketch/picking.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { testEngine } from '../../support/engine.ts';
import { penStrokeThrough, SWEEP_RIGHT } from '../../support/pen-events.ts';

const { surface, field } = defaultSurface('first');
const camera = defaultCamera(1280, 800);

/** A lock from the crown down the right side, then a light stroke begun `below` px under its end. */
function lengthenFrom(e: Engine, below: number): { before: number; end: [number, number] } {
  penStrokeThrough(e, SWEEP_RIGHT, 0.9);
  const c = e.style.clusters[0]!;
  const q = project(e.camera, c.points.at(-1)!);
  penStrokeThrough(
    e,
    [
      [q.x, q.y + below],
      [q.x + 10, q.y + below + 80],
      [q.x + 20, q.y + below + 160],
    ],
    0.15,
  );
  return { before: c.points.length, end: [q.x, q.y] };
}

describe('lengthening from past the end', () => {
  it('new work: 25 px below the tip lengthens the lock, and the log replays', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true });
    const { before } = lengthenFrom(e, 25);
    expect(e.lastStroke).toMatchObject({ tool: 'lengthen', level: 1, changed: true });
    expect(e.style.clusters[0]!.points.length).toBeGreaterThan(before);
    const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
  });

  it('a log from before (picking 3) combs there, as it did', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true, picking: 3 });
    lengthenFrom(e, 25);
    expect(e.lastStroke).toMatchObject({ tool: 'comb', level: 1 });
  });

  it('only past the end: as far beside it or back along the lock, the end does not count', () => {
    // a lock hanging straight down the screen from y = 10 to y = 2 (cm), seen from the front
    const points: Vec3[] = [0, 1, 2, 3, 4].map((i) => [12, 10 - 2 * i, 8]);
    const style: Hairstyle = {
      surface: { kind: 'default-head' },
      clusters: [makeCluster({ id: 7, points })],
      nextId: 8,
    };
    const tip = project(camera, points[4]!);
    const at = (dx: number, dy: number) => nearestClusterEnd(style, camera, tip.x + dx, tip.y + dy, 16, 30);
    expect(at(0, 25)?.clusterId).toBe(7); // below the tip: on from the last segment
    expect(at(25, 0)).toBeNull(); // beside it
    expect(at(0, -25)).toBeNull(); // back up the lock (that is the lock itself: a comb)
    expect(at(0, 12)?.clusterId).toBe(7); // within 16 px, any side, as before
    expect(at(12, 0)?.clusterId).toBe(7);
    expect(at(0, 35)).toBeNull();
  });
});
