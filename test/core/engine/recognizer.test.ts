import { describe, expect, it } from 'vitest';
import type { Engine } from '../../../src/core/engine/engine.ts';
import { parseSessionLog, stringifySessionLog } from '../../../src/core/formats/session-log.ts';
import { createRandom } from '../../../src/core/math/random.ts';
import { recognize } from '../../../src/core/sketch/gestures/recognize.ts';
import type { Stroke } from '../../../src/core/sketch/sample.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { sphereScene } from '../../support/sketch-fixtures.ts';
import { synthStroke } from '../../support/synth.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { testEngine } from '../../support/engine.ts';

const scene = sphereScene();

/** A curly brace that the first recognizer read as a scribble and the second reads as smooth. */
function misreadBrace(): Stroke {
  const r = createRandom(16);
  for (;;) {
    const s = synthStroke('comb', r, { comb: 'brace', origin: [500, 380], size: 200 });
    if (recognize(s, 'hooks-counted') === 'scribble' && recognize(s, 'hooks-off') === 'smooth') return s;
  }
}

function draw(e: Engine, s: Stroke): void {
  s.samples.forEach((p, k) => {
    const phase = k === 0 ? 'down' : k === s.samples.length - 1 ? 'up' : 'move';
    e.handle({
      type: 'pointer',
      phase,
      x: p.x,
      y: p.y,
      pressure: 0.5,
      pointerType: 'pen',
      eraser: false,
      barrel: false,
      buttons: phase === 'up' ? 0 : 1,
      t: p.t,
    });
  });
}

describe('which recognizer a session log was made with', () => {
  it('a new log names version 2, and replays reading the brace as smooth', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(1024, 768), level: 2 });
    draw(e, misreadBrace());
    expect(e.lastStroke?.gesture).toBe('smooth');
    const log = parseSessionLog(stringifySessionLog(e.sessionLog()));
    expect(log.settings.recognizer).toBe(2);
    const again = replay(log, scene);
    expect(again.lastStroke?.gesture).toBe('smooth');
    expect(JSON.stringify(again.committed)).toBe(JSON.stringify(e.committed));
  });

  it('a log from before (no version named) replays with version 1, as it was recorded', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(1024, 768), level: 2 });
    draw(e, misreadBrace());
    const { recognizer: _, ...old } = e.sessionLog().settings;
    const log = parseSessionLog(stringifySessionLog({ ...e.sessionLog(), settings: old }));
    expect(log.settings.recognizer).toBeUndefined();
    expect(replay(log, scene).lastStroke?.gesture).toBe('scribble');
  });

  it('an unknown version is refused with a clear message', () => {
    const e = testEngine({ ...scene, camera: defaultCamera(1024, 768) });
    const text = stringifySessionLog({
      ...e.sessionLog(),
      settings: { ...e.sessionLog().settings, recognizer: 3 as 2 },
    });
    expect(() => parseSessionLog(text)).toThrow(/settings\.recognizer/);
  });
});
