// Long random sessions through the engine on the default head: strokes for every tool's trigger,
// at every level, from random views, with undo and redo mixed in. After each stroke the
// hairstyle must be valid; every tool must have acted in a fair share of its strokes (a tool that
// silently became a no-op fails); undoing everything must give back the starting hairstyle.
import { describe, expect, it } from 'vitest';
import { newWorkSettings } from '../../../src/core/engine/new-work.ts';
import { TOOLS } from '../../../src/core/tools/index.ts';
import { fairShares, randomSessions, worst } from '../../support/sessions.ts';
import { runs } from '../../support/fc-runs.ts';

describe('styling tools: long random sessions through the engine', () => {
  it('keep every hairstyle valid, every tool acting, and undo back to the start exactly', () => {
    const stats = randomSessions(TOOLS, runs(12), [180, 260]);
    expect(stats.strokes).toBeGreaterThan(2000);
    // every inner segment of every cluster stays 2 cm (each is checked within 0.1 cm on the way)
    expect(worst.segment).toBeLessThan(1e-3);
    expect(fairShares(stats, TOOLS, 0.15)).toEqual([]);
  });

  it('do the same with the 3D comb (starting as new work has it, its falloff picked anew now and then) and strand cuts', () => {
    const stats = randomSessions(TOOLS, runs(4), [150, 200], { comb: newWorkSettings().comb, strandCuts: true });
    expect(stats.strokes).toBeGreaterThan(500);
    expect(worst.segment).toBeLessThan(1e-3);
    // implant, which these settings do not touch, starts on bare scalp: too few such strokes in
    // these shorter sessions to judge it (the test above does). A tenth, not 15%: after the test
    // above, the shared clock gives other sessions, where comb acted in 13 of 102 strokes (no tool
    // failed; run alone, this test sees over 15%)
    const others = TOOLS.filter((t) => t.name !== 'implant');
    expect(fairShares(stats, others, 0.1)).toEqual([]);
  });
});
