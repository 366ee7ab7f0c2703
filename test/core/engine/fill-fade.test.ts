// The fill's fade is the person's (issue 21): Shift+F or the Fade button steps how far fill fades
// out beyond the outermost clusters (3 cm, 6 cm, none, 1.5 cm), as an undo step saved with the
// hairstyle; a wider fade keeps more fill around a mohawk, none keeps it full to its reach.
import { describe, expect, it } from 'vitest';
import { commandForKey, engineKey, FILL_FADES, nextFillFade } from '../../../src/core/engine/commands.ts';
import { loadProject, saveProject } from '../../../src/core/formats/project.ts';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { NEW_FILL } from '../../../src/core/profile/profile.ts';
import { generateFill } from '../../../src/core/strands/fill-cache.ts';
import { replay } from '../../../src/core/open/replay.ts';
import { defaultCamera } from '../../../src/core/view/camera.ts';
import { testEngine } from '../../support/engine.ts';
import { head, mohawkScene } from '../../support/fill-scenes.ts';

const { surface, field, mesh } = head();
const camera = defaultCamera(800, 600);
const press = (key: string, shift: boolean) => ({ key, ctrl: false, shift, alt: false });

describe('the fill fade', () => {
  it('steps 3 cm -> 6 cm -> none -> 1.5 cm -> 3 cm, Shift+F its key while F stays fill', () => {
    expect(FILL_FADES.map((f) => nextFillFade(f))).toEqual([6, 0, 1.5, 3]);
    expect(nextFillFade(null)).toBe(3);
    expect(commandForKey(press('F', true))?.command.name).toBe('fill fade');
    expect(commandForKey(press('f', false))?.command.name).toBe('fill');
    // a Shift+F recorded as a key press before the fade existed still toggles fill on replay
    expect(engineKey(press('F', true))?.command.name).toBe('fill');
  });

  it('is an undo step, saved with the hairstyle, and replays from the log', () => {
    const { style } = mohawkScene(NEW_FILL);
    const e = testEngine({ surface, field, camera, style });
    expect(e.feedback.fillFade).toBe(3);
    const ev = commandForKey(press('F', true))!.command.event!(e.state);
    expect(ev).toEqual({ type: 'command', name: 'fill fade', fade: 6 });
    e.handle({ ...ev, t: 1 } as never);
    expect(e.style.fill).toEqual({ ...NEW_FILL, fade: 6 });
    expect(e.feedback.fillFade).toBe(6);
    const again = loadProject(saveProject({ style: e.style, camera, activeColour: [0.2, 0.1, 0.05] }));
    expect(again.ok && again.project.style.fill).toEqual({ ...NEW_FILL, fade: 6 });
    const log = parseSessionLog(JSON.stringify(e.sessionLog()));
    expect(replay(log, { surface, field }).style).toEqual(e.style);
    e.handle({ type: 'command', name: 'undo', t: 2 });
    expect(e.style.fill).toEqual(NEW_FILL);
  });

  it('turns a first-shaping fill into version 2, which alone fades; the same fade twice is no step', () => {
    const { style } = mohawkScene({ on: true, density: 0.3 });
    const e = testEngine({ surface, field, camera, style });
    expect(e.feedback.fillFade).toBeNull();
    e.handle({ type: 'command', name: 'fill fade', fade: 1.5, t: 1 });
    expect(e.style.fill).toEqual({ on: true, density: 0.3, version: 2, reach: 7, fade: 1.5 });
    const before = e.style;
    e.handle({ type: 'command', name: 'fill fade', fade: 1.5, t: 2 });
    expect(e.style).toBe(before);
  });

  it('keeps more fill around a mohawk the wider it fades, and most with none', () => {
    const strands = (fade: number) => {
      const { style } = mohawkScene({ ...NEW_FILL, density: 0.2, fade });
      let n = 0;
      for (const g of generateFill(style, mesh, field).values()) n += g.strandCount;
      return n;
    };
    const [tight, normal, wide, none] = [1.5, 3, 6, 0].map(strands);
    expect(tight!).toBeLessThan(normal!);
    expect(normal!).toBeLessThan(wide!);
    expect(wide!).toBeLessThanOrEqual(none!);
  });

  it('refuses a fade outside 0..50 cm in a log', () => {
    const log = testEngine({ surface, field, camera }).sessionLog();
    const bad = { ...log, events: [{ type: 'command', name: 'fill fade', fade: 80, t: 0 }] };
    expect(() => parseSessionLog(JSON.stringify(bad))).toThrow(/events\[0\]\.fade/);
  });
});
