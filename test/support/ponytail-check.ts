// Measures of a ponytail shared by the browser test that records it and the Node test that replays it.
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { distance } from '../../src/core/math/vec3.ts';

/** Largest distance (cm) between two cluster tips. */
export function tipSpread(style: Hairstyle): number {
  const tips = style.clusters.map((c) => c.points[c.points.length - 1]!);
  let d = 0;
  for (const a of tips) for (const b of tips) d = Math.max(d, distance(a, b));
  return d;
}
