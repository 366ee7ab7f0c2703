// The colour wheel (paper, 4.7): where no hair or head lies within 30 px of the cursor, a
// semi-transparent wheel is drawn around it. It follows the cursor while the pen hovers or
// presses at level 1; at level 2 or 3 it turns opaque and stays where it was, and the colour
// under the pen when it lifts becomes the colour of the clusters implanted next.
// Hue goes round the wheel; going outwards the colour gets more saturated and darker, which
// covers the range of hair (pale grey-blond near the middle, deep auburn or brown at the rim).
// Releasing in the small hole in the middle, or off the wheel, chooses nothing.
import type { Colour } from '../hair/cluster.ts';
import { COLOUR_WHEEL_RADIUS_PX } from '../hair/constants.ts';
import type { Level } from './pressure.ts';

/** Outer radius of the drawn wheel, px. */
export const WHEEL_RADIUS_PX = 72;
/** Releasing within this radius of the centre cancels. */
export const WHEEL_HOLE_PX = 10;
/** The wheel appears only where no geometry lies within this distance of the cursor (paper: 30 px). */
export const WHEEL_CLEARANCE_PX = COLOUR_WHEEL_RADIUS_PX;
/** Opacity of the following (level 1) wheel. */
export const WHEEL_GHOST_OPACITY = 0.5;

/** HSV (h in degrees, s and v in 0..1) to linear-free RGB in 0..1. */
export function hsvToRgb(h: number, s: number, v: number): Colour {
  const hh = (((h % 360) + 360) % 360) / 60;
  const c = v * s,
    x = c * (1 - Math.abs((hh % 2) - 1)),
    m = v - c;
  const [r, g, b] =
    hh < 1 ? [c, x, 0] : hh < 2 ? [x, c, 0] : hh < 3 ? [0, c, x] : hh < 4 ? [0, x, c] : hh < 5 ? [x, 0, c] : [c, 0, x];
  return [r + m, g + m, b + m];
}

/**
 * The colour at offset (dx, dy) px from the wheel's centre (screen axes, y down), or null in the
 * hole or off the wheel. Hue 0 (red) points right and increases counter-clockwise as seen.
 */
export function colourAt(dx: number, dy: number, radius = WHEEL_RADIUS_PX, hole = WHEEL_HOLE_PX): Colour | null {
  const r = Math.hypot(dx, dy);
  if (!Number.isFinite(r) || r < hole || r > radius) return null;
  const t = (r - hole) / (radius - hole);
  const hue = (Math.atan2(-dy, dx) * 180) / Math.PI;
  // Rounded to 1/65535: browsers and Node may differ in the last bit of atan2, and a replayed
  // session log must choose exactly the colour the page chose.
  const [r0, g0, b0] = hsvToRgb(hue, t, 0.92 - 0.62 * t);
  const q = (v: number): number => Math.round(v * 65535) / 65535;
  return [q(r0), q(g0), q(b0)];
}

export interface WheelState {
  readonly visible: boolean;
  /** Centre of the wheel in px (meaningful when visible). */
  readonly x: number;
  readonly y: number;
  /** Opaque and fixed in place (pressed at level 2 or 3). */
  readonly fixed: boolean;
}

export const hiddenWheel: WheelState = { visible: false, x: 0, y: 0, fixed: false };

export interface WheelInput {
  readonly x: number;
  readonly y: number;
  /** The pressed stroke's level, or null while hovering / after the pen lifted. */
  readonly level: Level | null;
  /** Hair or head lies within WHEEL_CLEARANCE_PX of the cursor. */
  readonly nearGeometry: boolean;
}

/** The wheel after one pointer event. */
export function nextWheel(prev: WheelState, input: WheelInput): WheelState {
  if (!Number.isFinite(input.x) || !Number.isFinite(input.y)) return prev;
  // Pressed hard on a wheel that is showing: it detaches from the cursor and stays put.
  if (input.level !== null && input.level >= 2 && prev.visible)
    return { visible: true, x: prev.x, y: prev.y, fixed: true };
  if (prev.fixed && input.level !== null) return prev;
  if (input.nearGeometry) return hiddenWheel;
  return { visible: true, x: input.x, y: input.y, fixed: false };
}
