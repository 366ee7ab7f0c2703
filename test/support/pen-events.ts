// Pen pointer events for feeding an engine directly, on a clock that ticks 7 ms per event.
import type { PointerInput } from '../../src/core/formats/session-log.ts';

export function penClock(): {
  ptr: (phase: PointerInput['phase'], x: number, y: number, pressure: number) => PointerInput;
  tick: () => number;
} {
  let t = 0;
  const tick = () => (t += 7);
  return {
    ptr: (phase, x, y, pressure) => ({
      type: 'pointer',
      phase,
      x,
      y,
      pressure,
      pointerType: 'pen',
      eraser: false,
      barrel: false,
      buttons: phase === 'up' ? 0 : 1,
      t: tick(),
    }),
    tick,
  };
}

/**
 * The strokes of issue 29's repros at 1280 x 800, front view of the default head: from the crown
 * sweeping right (a lock down the right side), and from beside its root sweeping left.
 */
export const SWEEP_RIGHT: readonly (readonly [number, number])[] = [
  [590, 200],
  [680, 230],
  [740, 320],
  [760, 420],
];
export const SWEEP_LEFT: readonly (readonly [number, number])[] = [
  [585, 205],
  [500, 235],
  [440, 320],
  [420, 420],
];

let strokeClock = 0;

/**
 * A pen stroke fed to an engine through these screen points (an event every 6 px), tip or eraser
 * end, at one pressure; on a clock of its own, 8 ms an event.
 */
export function penStrokeThrough(
  e: { handle(ev: PointerInput): void },
  pts: readonly (readonly [number, number])[],
  pressure: number,
  eraser = false,
): void {
  const path: [number, number][] = [];
  for (let i = 1; i < pts.length; i++) {
    const [x0, y0] = pts[i - 1]!,
      [x1, y1] = pts[i]!;
    const n = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 6));
    for (let k = i === 1 ? 0 : 1; k <= n; k++) path.push([x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n]);
  }
  path.forEach(([x, y], i) => {
    const up = i === path.length - 1;
    e.handle({
      type: 'pointer',
      phase: i === 0 ? 'down' : up ? 'up' : 'move',
      x,
      y,
      pressure,
      pointerType: 'pen',
      eraser,
      barrel: false,
      buttons: up ? 0 : eraser ? 32 : 1,
      t: (strokeClock += 8),
    });
  });
}
