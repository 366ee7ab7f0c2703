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
