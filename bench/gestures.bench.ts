// Stroke recognition speed: recognize_us is the median time per stroke (microseconds) over a
// mixed set of realistic strokes of about 100 samples (all six kinds, seeded).
import { medianMs } from './util.ts';
import { recognize, type Gesture } from '../src/core/sketch/gestures/recognize.ts';
import { synthStrokes } from '../src/core/sketch/gestures/synth.ts';
import { circles, selfIntersections } from '../src/core/sketch/gestures/analysis.ts';
import { pointsOf } from '../src/core/sketch/gestures/geometry.ts';
import type { Stroke } from '../src/core/sketch/sample.ts';

const KINDS: readonly Gesture[] = ['straight', 'smooth', 'circle', 'twirl', 'scribble'];

/** Strokes with 80..120 samples, 20 of each shape. */
function strokes(): Stroke[] {
  const out: Stroke[] = [];
  KINDS.forEach((kind, k) => {
    for (const s of synthStrokes(kind, 400, 9000 + k)) {
      if (s.samples.length >= 80 && s.samples.length <= 120 && out.filter((x) => x === s).length === 0) out.push(s);
      if (out.length >= 20 * (k + 1)) break;
    }
  });
  return out;
}

export async function run(): Promise<Record<string, number>> {
  const set = strokes();
  const per = async (fn: (s: Stroke) => unknown): Promise<number> => {
    const times: number[] = [];
    for (const s of set) times.push(await medianMs(() => fn(s), 15, 3));
    times.sort((a, b) => a - b);
    return times[times.length >> 1] * 1000;
  };
  return {
    recognize_us: await per(recognize),
    self_intersections_us: await per((s) => selfIntersections(pointsOf(s))),
    circles_us: await per((s) => circles(pointsOf(s))),
  };
}
