import type { Hairstyle, Colour } from '../hair/hairstyle.ts';
import type { Stroke } from '../sketch/sample.ts';
import type { Camera } from '../view/camera.ts';
import type { Surface } from '../surface/surface.ts';
import type { DistanceField } from '../surface/distance-field.ts';

/** What a tool may read besides the hairstyle and the stroke. Never mutated by a tool. */
export interface ToolContext {
  readonly camera: Camera;
  readonly surface: Surface;
  readonly field: DistanceField;
  /** The colour new clusters take (paper, 4.7). */
  readonly activeColour: Colour;
  /** New curves take their depth from the head where no neighbours guide them (absent: the paper's view plane). */
  readonly followHead?: boolean;
}

export type ToolName = 'implant' | 'lengthen' | 'cut' | 'density' | 'twist' | 'frizz' | 'comb' | 'hairpin' | 'colour';

/**
 * One operation of the paper, as a pure step: (style, stroke, ctx) -> style. Returning the
 * same object means "no change" (no undo step is recorded). Tools that act while the stroke
 * is still being drawn (density, paper Figure 12) set `live`: the engine then calls apply with
 * the stroke so far against the style from before the stroke, on every sample.
 */
export interface Tool {
  readonly name: ToolName;
  readonly live?: boolean;
  apply(style: Hairstyle, stroke: Stroke, ctx: ToolContext): Hairstyle;
}

/**
 * Thrown by a tool for a stroke it cannot use (too short, starts off the head...): the engine
 * shows the message and changes nothing.
 */
export class ToolMessage extends Error {
  override name = 'ToolMessage';
}
