// The bob recorded in the browser (e2e/tools-bob.test.ts), replayed in Node: at most 30 strokes with
// mirror and fill on make a full head of hair cut at the jaw. The browser drew it with fill at 0.15
// (so SwiftShader frames stay short); the same clusters cover the scalp at the default 0.5 too.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { DEFAULT_FILL } from '../../../src/core/hair/hairstyle.ts';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { replaySession } from '../../../src/core/open/replay.ts';
import { generateFill } from '../../../src/core/strands/fill-cache.ts';
import type { FillGroup } from '../../../src/core/strands/fill.ts';
import { defaultSurface } from '../../../src/core/surface/default-heads.ts';
import { allRoots, scalpCoverage } from '../../support/fill-coverage.ts';
import { FIXTURES } from '../../support/paths.ts';

const JAW_Y = -4; // the mannequin's jaw line (its jaw's angles)
const EAR_Y = 4; // the middle of its ears

const text = readFileSync(resolve(FIXTURES, 'bob.session.json'), 'utf8');
const log = parseSessionLog(text);
const { mesh, field } = defaultSurface('mannequin');

/** The lowest point of every strand. */
function lowest(groups: ReadonlyMap<number, FillGroup>): number[] {
  const out: number[] = [];
  for (const g of groups.values()) {
    const n = g.pointsPerStrand;
    for (let s = 0; s < g.strandCount; s++) {
      let m = Infinity;
      for (let k = 0; k < n; k++) m = Math.min(m, g.positions[(s * n + k) * 3 + 1]!);
      out.push(m);
    }
  }
  return out.sort((a, b) => a - b);
}

describe('the bob session log', () => {
  const replayed = replaySession(log);
  const style = replayed.committed;
  const mirror = replayed.feedback.mirror;
  // pen-tip presses: the strokes (view turns are right-button drags)
  const strokes = log.events.filter((e) => e.type === 'pointer' && e.phase === 'down' && e.buttons === 1).length;

  it('was drawn in at most 30 pen strokes on the mannequin with mirror and fill on', () => {
    expect(strokes).toBeLessThanOrEqual(30);
    expect(style.surface).toEqual({ kind: 'default-head', version: 2 });
    expect(log.settings.followHead).toBe(true);
    expect(mirror).toEqual({ axis: 'x', at: 0 });
    expect(style.fill?.on).toBe(true);
    // mirror doubled every lock off the mid-plane
    expect(style.clusters.length).toBeGreaterThan(strokes);
  });

  it('replays to the same bytes every time', () => {
    expect(JSON.stringify(replaySession(log).committed)).toBe(JSON.stringify(style));
  });

  it('covers 95% of the scalp with a root within 0.3 cm, at its own fill density and at the default', () => {
    const own = generateFill(style, mesh, field);
    expect(scalpCoverage(mesh, allRoots(style, own, field))).toBeGreaterThanOrEqual(0.95);
    const full = { ...style, fill: DEFAULT_FILL };
    const dense = generateFill(full, mesh, field);
    expect(scalpCoverage(mesh, allRoots(full, dense, field))).toBeGreaterThanOrEqual(0.95);
    const n = [...dense.values()].reduce((k, g) => k + g.strandCount, 0);
    expect(n).toBeGreaterThan(3 * [...own.values()].reduce((k, g) => k + g.strandCount, 0));
  });

  it('is cut at the jaw: the long locks end there, and the fill hangs to it but not below', () => {
    const long = style.clusters.filter((c) => c.points[c.points.length - 1]![1] < EAR_Y);
    expect(long.length).toBeGreaterThanOrEqual(20);
    for (const c of long) expect(Math.abs(c.points[c.points.length - 1]![1] - JAW_Y)).toBeLessThan(1);
    const ends = lowest(generateFill(style, mesh, field));
    // a quarter of the fill reaches the jaw line; fill rooted lower than its neighbouring locks
    // hangs a little lower, but 99% ends within 2.5 cm of the line and none 3 cm below it
    expect(ends[Math.floor(ends.length / 4)]!).toBeLessThan(JAW_Y + 0.5);
    expect(ends[Math.floor(ends.length / 100)]!).toBeGreaterThan(JAW_Y - 2.5);
    expect(ends[0]!).toBeGreaterThan(JAW_Y - 3);
  });
});
