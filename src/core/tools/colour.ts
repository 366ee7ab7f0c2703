// Colour selection (paper, 4.7). A colour stroke (the grammar routes one when no hair or head
// lies within 30 px of where it starts) changes no cluster: it chooses the colour for clusters
// implanted next. The choice is a pure function of the stroke, so replaying the session log
// gives the same colour: at level 2 or 3 the wheel stays at the stroke's first sample, and the
// colour under its last sample is chosen; at level 1 the wheel follows the pen, so nothing is.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { colourAt } from '../sketch/colour-wheel.ts';
import type { Tool } from './tool.ts';

/** The colour a colour stroke chooses, or null (level 1, released in the hole or off the wheel). */
export function pickColour(stroke: Stroke): Colour | null {
  if (stroke.level < 2) return null;
  const pts = pointsOf(stroke);
  if (pts.length === 0) return null;
  const [x0, y0] = pts[0]!;
  const [x1, y1] = pts[pts.length - 1]!;
  return colourAt(x1 - x0, y1 - y0);
}

export const colourTool: Tool & { chooseColour(stroke: Stroke): Colour | null } = {
  name: 'colour',
  // The hairstyle does not change; the engine takes chooseColour(stroke) as its active colour.
  apply: (style: Hairstyle): Hairstyle => style,
  chooseColour: pickColour,
};
