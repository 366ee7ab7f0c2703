// The session log's one clock: milliseconds since the page started, for pointer and key events
// (from their time stamps) and for buttons (now), rounded to the microsecond.
const t0 = performance.now();

export const sessionTime = (stamp: number = performance.now()): number => Math.round((stamp - t0) * 1000) / 1000;
