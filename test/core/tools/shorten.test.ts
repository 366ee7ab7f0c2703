// The walk-through of docs/architecture.md: a tool added as a file, its test and one line in a
// tool list. Its first try clashes with copying, and the grammar check says so.
import { describe, expect, it } from 'vitest';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { distance } from '../../../src/core/math/vec3.ts';
import { checkGrammar, grammarOf } from '../../../src/core/sketch/grammar.ts';
import { TOOLS } from '../../../src/core/tools/index.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { testEngine } from '../../support/engine.ts';
import { fairShares, H, randomSessions, scene, W } from '../../support/sessions.ts';
import { naiveShortenTool, SHORTEN_CM, shortenTool } from '../../support/shorten-tool.ts';

const tools = [...TOOLS, shortenTool];
const lengthOf = (ps: readonly Vec3[]): number => ps.slice(1).reduce((n, p, i) => n + distance(p, ps[i]!), 0);

describe('adding a tool: an eraser double tap shortens by 1 cm', () => {
  it('is refused on a plain eraser tap, which is the first half of copying', () => {
    const clash = checkGrammar(grammarOf([...TOOLS, naiveShortenTool]));
    expect(clash.join()).toMatch(/shorten: .*first half of copy's tap then drag/);
    expect(checkGrammar(grammarOf(tools))).toEqual([]);
  });

  const cam = defaultCamera(W, H);
  const points: Vec3[] = [];
  for (let i = 0; i < 8; i++) points.push([0, 10 - 2 * i, 11]);
  const lock = makeCluster({ id: 1, points, density: 0.8 });
  const start = { surface: { kind: 'default-head' as const }, clusters: [lock], nextId: 2 };
  let t = 0;
  const tap = (x: number, y: number) =>
    (['down', 'up'] as const).map((phase) => ({
      type: 'pointer' as const,
      phase,
      x,
      y,
      pressure: 0.2,
      pointerType: 'pen' as const,
      eraser: true,
      barrel: false,
      buttons: phase === 'up' ? 0 : 32,
      t: (t += 30),
    }));

  it('takes 1 cm off the lock under a double tap, and a tap then drag still copies it', () => {
    const e = testEngine({ ...scene, camera: cam, level: 1, tools, style: start });
    const at = project(cam, points[3]!);
    for (const ev of [...tap(at.x, at.y), ...tap(at.x + 1, at.y)]) e.handle(ev);
    expect(e.lastStroke).toMatchObject({ gesture: 'tap', tool: 'shorten', changed: true });
    const shorter = e.committed.clusters[0]!;
    expect(lengthOf(lock.points) - lengthOf(shorter.points)).toBeCloseTo(SHORTEN_CM, 6);
    // an eraser tap, then a drag begun there at once: a copy, the source as it was
    const c = testEngine({ ...scene, camera: cam, level: 1, tools, style: start });
    for (const ev of tap(at.x, at.y)) c.handle(ev);
    const drag = Array.from({ length: 20 }, (_, k) => ({
      type: 'pointer' as const,
      phase: k === 0 ? ('down' as const) : k === 19 ? ('up' as const) : ('move' as const),
      x: at.x + 1 + 8 * k,
      y: at.y,
      pressure: 0.2,
      pointerType: 'pen' as const,
      eraser: true,
      barrel: false,
      buttons: k === 19 ? 0 : 32,
      t: (t += 8),
    }));
    for (const ev of drag) c.handle(ev);
    expect(c.lastStroke?.tool).toBe('copy');
    expect(c.committed.clusters[0]).toBe(lock);
  });

  it('joins the random-session property test with the same invariants', () => {
    const stats = randomSessions(tools, 2, [90, 120]);
    expect(fairShares(stats, [shortenTool], 0.15)).toEqual([]);
  });
});
