// Pressure levels (paper, Section 4): the pressure range is split into three equal levels, and
// a stroke's level is the mean pressure of its samples near the start, fixed from then on.
import { LEVEL_START_RADIUS_PX } from '../hair/constants.ts';
import type { Level, Sample } from './sample.ts';

export type { Level };

/** The level of one pressure in [0, 1]: [0, 1/3) -> 1, [1/3, 2/3) -> 2, [2/3, 1] -> 3; NaN -> null. */
export function levelOfPressure(p: number): Level | null {
  if (typeof p !== 'number' || !Number.isFinite(p)) return null;
  const q = Math.min(1, Math.max(0, p));
  return q < 1 / 3 ? 1 : q < 2 / 3 ? 2 : 3;
}

/**
 * How many samples, from the first, make up the stroke's start: the run of samples that stay
 * within LEVEL_START_RADIUS_PX of the first one. Once a sample leaves that disc the start is
 * over, so later pressure changes (or a return to the start) never change the level.
 */
export function startRunLength(samples: readonly Sample[], radius = LEVEL_START_RADIUS_PX): number {
  if (samples.length === 0) return 0;
  const x0 = samples[0]!.x,
    y0 = samples[0]!.y;
  let n = 1;
  while (n < samples.length) {
    const s = samples[n]!;
    // a non-finite position cannot be "near" the start: it ends the start run
    if (!(Math.hypot(s.x - x0, s.y - y0) <= radius)) break;
    n++;
  }
  return n;
}

/** Whether the start run is over (some sample has left the start disc): the level is final. */
export const levelIsFixed = (samples: readonly Sample[]): boolean => startRunLength(samples) < samples.length;

/**
 * The pressure level of a stroke. Pen strokes use the mean pressure of the start run (finite
 * pressures only, clamped to [0, 1]). A zero pressure from a pen is no pressure the hand chose:
 * the release sample (pointerup always reports 0) and a pen touching down before its pressure
 * arrives. So zeros count only when the start run has nothing else; otherwise a quick tap, all
 * of whose samples lie in the start run, would be pulled down to level 1 by its own lift-off.
 * A mouse or touch reports no real pressure (0.5 while a button is down), and a pen may report
 * none (NaN or missing): those strokes take `fallback`, the level the person chose with the keys.
 */
export function levelOf(samples: readonly Sample[], fallback: Level = 1): Level {
  if (samples.length === 0 || samples[0]!.pointerType !== 'pen') return fallback;
  const n = startRunLength(samples);
  let sum = 0,
    count = 0,
    zeros = 0;
  for (let i = 0; i < n; i++) {
    const p = samples[i]!.pressure;
    if (typeof p === 'number' && Number.isFinite(p)) {
      const q = Math.min(1, Math.max(0, p));
      if (q === 0) zeros++;
      else {
        sum += q;
        count++;
      }
    }
  }
  if (count === 0) return zeros > 0 ? 1 : fallback;
  return levelOfPressure(sum / count) ?? fallback;
}
