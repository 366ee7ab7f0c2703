// The session behind the README's picture (docs/picture/session.json, replayed by npm run
// picture) still loads and replays to hair all round the head, front, sides and back.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, it } from 'vitest';
import { parseSessionLog } from '../../src/core/formats/session-log.ts';
import { defaultSurface } from '../../src/core/surface/default-heads.ts';
import { replay } from '../../src/core/open/replay.ts';

it('the picture session replays to hair all round the head', () => {
  const text = readFileSync(resolve(import.meta.dirname, '../../docs/picture/session.json'), 'utf8');
  const engine = replay(parseSessionLog(text), defaultSurface('first'));
  const roots = engine.committed.clusters.map((c) => c.points[0]!);
  expect(roots.length).toBeGreaterThanOrEqual(40);
  const count = (f: (p: readonly number[]) => boolean): number => roots.filter(f).length;
  expect(count((p) => p[2]! > 3)).toBeGreaterThanOrEqual(5); // the fringe
  expect(count((p) => p[2]! < -3)).toBeGreaterThanOrEqual(10); // the back
  expect(count((p) => p[0]! > 3)).toBeGreaterThanOrEqual(5); // right side
  expect(count((p) => p[0]! < -3)).toBeGreaterThanOrEqual(5); // left side
  // the strands hang: every tip lies below its root
  for (const c of engine.committed.clusters) expect(c.points.at(-1)![1]).toBeLessThan(c.points[0]![1]);
  // the picture's view is a three-quarter one, with the level back at 1 so the hair is opaque
  expect(engine.feedback.hairOpacity).toBe(1);
  expect(Math.abs(engine.camera.eye[0])).toBeGreaterThan(10);
});
