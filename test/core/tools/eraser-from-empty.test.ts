// An eraser stroke begun in empty space (issue 29, item 5): in new work (picking 4) it cuts the
// lock it crosses, where before it opened the colour wheel and changed nothing; an older log keeps
// that reading and replays to its bytes.
import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { parseSessionLog, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { testEngine } from '../../support/engine.ts';
import { penStrokeThrough, SWEEP_RIGHT } from '../../support/pen-events.ts';

const { surface, field } = defaultSurface('first');
const camera = defaultCamera(1280, 800);
/** A lock from the crown sweeping right, then an eraser line across it begun 90 px beyond it. */
function cutFromOutside(e: Engine): void {
  penStrokeThrough(e, SWEEP_RIGHT, 0.9, false);
  penStrokeThrough(
    e,
    [
      [850, 330],
      [600, 330],
    ],
    0.5,
    true,
  );
}

describe('an eraser stroke begun in empty space', () => {
  it('new work: it cuts the lock it crosses', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true, strandCuts: true });
    cutFromOutside(e);
    expect(e.lastStroke).toMatchObject({ tool: 'cut', level: 2, changed: true });
    const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
  });

  it('a log from before (picking 3) read it as a colour stroke (its start is empty space), and still does', () => {
    const e = testEngine({ surface, field, camera, level: 3, followHead: true, strandCuts: true, picking: 3 });
    cutFromOutside(e);
    expect(e.lastStroke).toMatchObject({ tool: 'colour', changed: false });
    const again = replay(parseSessionLog(stringifySessionLog(e.sessionLog())), { surface, field });
    expect(JSON.stringify(again.style)).toBe(JSON.stringify(e.style));
  });
});
