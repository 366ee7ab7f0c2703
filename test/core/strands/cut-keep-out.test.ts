// Every strand point of hair made with fill version 2 stays out of the head, as drawn in the page:
// a strand cut moves a strand's points along its spline, which can dip into a curved head (a lock
// cut below the ear: 14 strands 0.1-0.19 cm inside), and behind an ear three pushes along the
// field's gradient can leave a point inside (long hair: 0.15 cm). Older work keeps its bytes.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { parseSessionLog } from '../../../src/core/formats/session-log.ts';
import { replaySession } from '../../../src/core/open/replay.ts';
import { hairStrands } from '../../../src/core/scene/hair-scene.ts';
import { StrandCache } from '../../../src/core/strands/cache.ts';
import { generateClusterStrands } from '../../../src/core/strands/generate.ts';
import type { ClusterStrands } from '../../../src/core/strands/types.ts';
import type { DistanceField } from '../../../src/core/surface/distance-field.ts';
import { ROOT } from '../../support/paths.ts';

const log = parseSessionLog(readFileSync(resolve(ROOT, 'test/fixtures/cut-lock.session.json'), 'utf8'));
const engine = replaySession(log);
const style = engine.style;
const field = (engine as unknown as { field: DistanceField }).field;

/** Points after the root more than 0.1 cm inside the head. */
function inside(g: ClusterStrands): number {
  const n = g.pointsPerStrand,
    P = g.positions;
  let bad = 0;
  for (let s = 0; s < g.strandCount; s++)
    for (let k = 1; k < n; k++) {
      const o = (s * n + k) * 3;
      if (field.distance(P[o]!, P[o + 1]!, P[o + 2]!) < -0.1) bad++;
    }
  return bad;
}

describe('long hair behind the ear', () => {
  const long = replaySession(
    parseSessionLog(readFileSync(resolve(ROOT, 'test/fixtures/long-hair.session.json'), 'utf8')),
  );
  const f = (long as unknown as { field: DistanceField }).field;
  it('keeps every point of every cluster strand out of the head (three pushes did not)', () => {
    const count = (g: ClusterStrands) => {
      let bad = 0;
      for (let i = 3; i < g.positions.length; i += 3)
        if (
          i % (3 * g.pointsPerStrand) !== 0 &&
          f.distance(g.positions[i]!, g.positions[i + 1]!, g.positions[i + 2]!) < -0.1
        )
          bad++;
      return bad;
    };
    const older = long.style.clusters.reduce((n, c) => n + count(generateClusterStrands(c, f)), 0);
    expect(older).toBeGreaterThan(0);
    for (const g of hairStrands(long.style, f).clusters.values()) expect(count(g)).toBe(0);
  });
});

describe('a strand cut keeps the hair out of the head', () => {
  const lock = style.clusters[0]!;

  it('is a lock cut strand by strand, made with fill version 2', () => {
    expect(lock.strandLengths).toBeDefined();
    expect(style.fill?.version).toBe(2);
  });

  it('leaves no point of a cut strand inside the head, in what the export and the page draw', () => {
    expect(inside(generateClusterStrands(lock, field))).toBeGreaterThan(0); // the older generation
    expect(inside(hairStrands(style, field).clusters.get(lock.id)!)).toBe(0);
    expect(inside(new StrandCache(field).update(style).get(lock.id)!)).toBe(0);
  });

  it('keeps older hairstyles (no fill version) byte for byte, and regenerates when the version comes', () => {
    const older = { ...style, fill: { on: true, density: 0.15 } };
    const old = generateClusterStrands(lock, field).positions;
    expect(hairStrands(older, field).clusters.get(lock.id)!.positions).toEqual(old);
    const cache = new StrandCache(field);
    expect(cache.update(older).get(lock.id)!.positions).toEqual(old);
    expect(inside(cache.update(style).get(lock.id)!)).toBe(0);
    expect(cache.changed).toEqual([lock.id]);
  });
});
