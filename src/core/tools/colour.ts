// Colour selection (paper, 4.7). A colour stroke (the grammar routes one when no hair or head
// lies within 30 px of where it starts) changes no cluster: it chooses the colour for clusters
// implanted next. The choice is a pure function of the stroke, so replaying the session log
// gives the same colour: at level 2 or 3 the wheel stays at the stroke's first sample, and the
// colour under its last sample is chosen; at level 1 the wheel follows the pen, so nothing is.
import type { Colour } from '../hair/hairstyle.ts';
import type { Stroke } from '../sketch/sample.ts';
import { pointsOf } from '../sketch/gestures/geometry.ts';
import { colourAt } from '../sketch/colour-wheel.ts';
import { defineTool } from './tool.ts';

/** The colour a colour stroke chooses, or null (level 1, released in the hole or off the wheel). */
export function pickColour(stroke: Stroke): Colour | null {
  if (stroke.level < 2) return null;
  const pts = pointsOf(stroke);
  if (pts.length === 0) return null;
  const [x0, y0] = pts[0]!;
  const [x1, y1] = pts[pts.length - 1]!;
  return colourAt(x1 - x0, y1 - y0);
}

export const colourTool = defineTool({
  name: 'colour',
  // nothing near the start: no other tool has anything to act on
  when: [
    {
      gestures: 'any',
      end: 'any',
      levels: [1, 2, 3],
      under: 'nothing',
      startsOn: 'empty',
      says: 'a stroke with no hair or head within 30 px of its start (the tip; the eraser too in work from before picking 4): colour wheel (level 1 follows the cursor, 2-3 holds it still)',
    },
  ],
  cursor: 'colour',
  // the hairstyle does not change: the chosen colour is for clusters implanted next
  apply(style, stroke) {
    const colour = pickColour(stroke);
    return colour ? { style, colour } : { style };
  },
});
