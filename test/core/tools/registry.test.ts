// Adding a tool is one new module and one entry in the list: the grammar, the help overlay, the
// engine and the random-session property test all pick it up from the list alone.
import { describe, expect, it } from 'vitest';
import { chooseRow, grammarOf } from '../../../src/core/sketch/grammar.ts';
import { TOOLS } from '../../../src/core/tools/index.ts';
import { defaultCamera, project } from '../../../src/core/view/camera.ts';
import { helpHtml } from '../../../src/app/help.ts';
import { fairShares, feed, H, randomSessions, scene, W } from '../../support/sessions.ts';
import { thinTool } from '../../support/thin-tool.ts';
import { createRandom } from '../../../src/core/math/random.ts';
import { synthStroke } from '../../support/synth.ts';
import { makeCluster } from '../../../src/core/hair/cluster.ts';
import type { Vec3 } from '../../../src/core/math/vec3.ts';
import { testEngine } from '../../support/engine.ts';

// the thin tool takes the eraser scribble, which the built-in clump tool holds: leave clump out
const builtIn = TOOLS.filter((t) => t.name !== 'clump');
const tools = [...builtIn, thinTool];

describe('registering a tool', () => {
  it('puts its trigger in the grammar at its precedence, and in the help overlay', () => {
    const grammar = grammarOf(tools);
    const row = grammar.find((r) => r.tool === 'thin');
    expect(row?.says).toMatch(/halve the density/);
    const f = { gesture: 'scribble' as const, end: 'eraser' as const, level: 2 as const, afterTap: false };
    expect(chooseRow({ ...f, under: new Set(['cluster', 'surface'] as const) }, grammar)?.tool).toBe('thin');
    // empty space still belongs to the colour wheel
    expect(chooseRow({ ...f, under: new Set(['nothing'] as const) }, grammar)?.tool).toBe('colour');
    // without it, an eraser scribble means nothing
    expect(chooseRow({ ...f, under: new Set(['cluster'] as const) }, grammarOf(builtIn))).toBeNull();
    expect(helpHtml(grammar)).toContain('halve the density');
    expect(helpHtml(grammarOf(builtIn))).not.toContain('halve the density');
  });

  it('lets the engine route strokes to it', () => {
    const cam = defaultCamera(W, H);
    const points: Vec3[] = [];
    for (let i = 0; i < 8; i++) points.push([0, 10 - 2 * i, 11]);
    const lock = makeCluster({ id: 1, points, density: 0.8 });
    const e = testEngine({
      ...scene,
      camera: cam,
      level: 1,
      tools,
      style: { surface: { kind: 'default-head' }, clusters: [lock], nextId: 2 },
    });
    const at = project(cam, points[3]!);
    const s = synthStroke('scribble', createRandom(3), { level: 1, eraser: true, size: 40, origin: [0, 0] });
    const dx = at.x - s.samples[0]!.x,
      dy = at.y - s.samples[0]!.y;
    feed(e, { ...s, samples: s.samples.map((p) => ({ ...p, x: p.x + dx, y: p.y + dy })) });
    expect(e.lastStroke).toMatchObject({ gesture: 'scribble', tool: 'thin', changed: true, clusters: 1 });
    expect(e.committed.clusters[0]!.density).toBeCloseTo(0.4, 12);
  });

  it('joins the random-session property test with the same invariants', () => {
    const stats = randomSessions(tools, 2, [90, 120]);
    expect(stats.byTool.get('thin')?.chosen).toBeGreaterThan(0);
    expect(fairShares(stats, [thinTool], 0.15)).toEqual([]);
  });
});
