// Stroke recognition speed: recognize_us is the median time per stroke (microseconds) over a
// mixed set of realistic strokes of about 100 samples (all six kinds, seeded); recognize_long_us
// the same over long strokes of exactly 1000 samples (circles, twirls, scribbles, curves drawn
// for several seconds); recognize_comb_us over combing strokes (braces, S-curves with cusps, hooked
// waves) of 80..120 samples, where the scribble test has to look at every leg.
import { medianMs } from './util.ts';
import { recognize, type Gesture } from '../src/core/sketch/gestures/recognize.ts';
import { synthStroke, synthStrokes } from '../test/support/synth.ts';
import { createRandom } from '../src/core/math/random.ts';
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

/** Strokes of exactly n samples: the first n of a stroke drawn with enough loops, legs or length. */
function longStrokes(n: number): Stroke[] {
  const out: Stroke[] = [];
  (['circle', 'twirl', 'scribble', 'smooth'] as const).forEach((kind, k) => {
    for (let seed = 0; seed < 4; seed++) {
      for (let units = 2; units < 2000; units = Math.ceil(units * 1.25)) {
        const o = kind === 'smooth' ? { size: 60 * units } : { loops: units, size: 120 };
        const s = synthStroke(kind, createRandom(7000 + 100 * k + seed), o);
        if (s.samples.length >= n) {
          out.push({ ...s, samples: s.samples.slice(0, n) });
          break;
        }
      }
    }
  });
  return out;
}

/** 30 combing strokes of 80..120 samples. */
function combStrokes(): Stroke[] {
  return synthStrokes('comb', 600, 9100)
    .filter((s) => s.samples.length >= 80 && s.samples.length <= 120)
    .slice(0, 30);
}

export async function run(): Promise<Record<string, number>> {
  const set = strokes();
  const comb = combStrokes();
  // as new work reads strokes
  const read = (s: Stroke) => recognize(s, 'hooks-off');
  const long = longStrokes(1000);
  const per = async (fn: (s: Stroke) => unknown, strokes = set): Promise<number> => {
    const times: number[] = [];
    for (const s of strokes) times.push(await medianMs(() => fn(s), 15, 3));
    times.sort((a, b) => a - b);
    return times[times.length >> 1] * 1000;
  };
  return {
    recognize_us: await per(read),
    recognize_long_us: await per(read, long),
    recognize_comb_us: await per(read, comb),
    self_intersections_us: await per((s) => selfIntersections(pointsOf(s))),
    circles_us: await per((s) => circles(pointsOf(s))),
  };
}
