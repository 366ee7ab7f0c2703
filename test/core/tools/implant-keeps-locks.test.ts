// A parting drawn as two implants rooted on one line (issue 29, item 2): new work keeps both locks;
// a log from before (no `implanting` setting) still replaces the first, and replays to its bytes.
import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { parseSessionLog, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { testEngine } from '../../support/engine.ts';
import { penStrokeThrough, SWEEP_LEFT, SWEEP_RIGHT } from '../../support/pen-events.ts';

const { surface, field } = defaultSurface('first');
const camera = defaultCamera(1280, 800);
const draw = (e: Engine, pts: readonly (readonly [number, number])[]) => penStrokeThrough(e, pts, 0.9);

/** The repro: from (590,200) sweeping right, then from (585,205) sweeping left. */
function parting(e: Engine): void {
  draw(e, SWEEP_RIGHT);
  draw(e, SWEEP_LEFT);
}

describe('implant beside a lock', () => {
  it('new work: both sides of a parting stay, the second rooted within the first one’s footprint', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true });
    parting(e);
    const [a, b] = e.style.clusters;
    expect(e.style.clusters.length).toBe(2);
    const d = Math.hypot(...([0, 1, 2] as const).map((k) => a!.points[0]![k] - b!.points[0]![k]));
    expect(d).toBeLessThan(a!.radius);
    // they part: one lock ends to the person's right of the root, the other to the left
    expect(Math.sign(a!.points.at(-1)![0] - a!.points[0]![0])).not.toBe(
      Math.sign(b!.points.at(-1)![0] - b!.points[0]![0]),
    );
    const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
  });

  it('a log from before the setting replaces the first lock, as it did', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true, implanting: 1 });
    parting(e);
    expect(e.style.clusters.length).toBe(1);
    const log = e.sessionLog();
    expect(log.settings.implanting).toBe(1);
    const { implanting: _, ...older } = log.settings;
    const again = replay(parseSessionLog(stringifySessionLog({ ...log, settings: older })), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
  });
});
