import { it } from 'vitest';
import { readFileSync } from 'node:fs';
import { defaultSurface } from '../src/core/surface/default.ts';
import { combCluster, combSegments, combTargets } from '../src/core/tools/comb.ts';
import { viewOf } from '../src/core/tools/screen.ts';
import { pointsOf } from '../src/core/sketch/gestures/geometry.ts';
import { distance } from '../src/core/math/vec3.ts';
it('dbg', () => {
  const { surface, field } = defaultSurface();
  const d = JSON.parse(readFileSync('/tmp/fail.json', 'utf8'));
  const pts = d.events.filter((e: any) => e.type === 'pointer').map((e: any) => [e.x, e.y]);
  const v = viewOf(d.cam);
  const ctx = { camera: d.cam, surface, field, activeColour: [0, 0, 0] } as any;
  const targets = combTargets(d.before, v, ctx, pts[0][0], pts[0][1], 1);
  for (const c of targets) {
    const out = combCluster(c, combSegments(pts), v, field);
    console.log('id', c.id, 'pins', c.pins, 'n', c.points.length);
    console.log('before', c.points.slice(1).map((p: any, i: number) => distance(p, c.points[i]).toFixed(3)).join(' '));
    console.log('after ', out.points.slice(1).map((p: any, i: number) => distance(p, out.points[i]).toFixed(3)).join(' '));
    console.log('dist', out.points.map((p: any) => field.distance(p[0], p[1], p[2]).toFixed(3)).join(' '));
  }
});
