// A tool says everything about itself in its own file: its name, the strokes that choose it
// (its triggers in the stroke grammar, sequences included), whether it acts while the stroke is
// drawn, its cursor, and what it does to what the targets stage found. tools/index.ts lists the
// tools (its order is the grammar's); the grammar, the help overlay and the README's table come
// from it.
//
// Coordinate spaces in tools and gestures are named by a suffix, once for all: `Px` CSS pixels
// on the screen (the stroke's samples, the view), `Cm` centimetres in the world (+Y up), `Deg`
// degrees, `Ms` milliseconds. A screen point is [x, y] in Px; a Vec3 is in Cm.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import type { Stroke } from '../sketch/sample.ts';
import type { Trigger, Triggered } from '../sketch/grammar.ts';
import type { Targets } from '../sketch/targets.ts';
import type { Camera } from '../view/camera.ts';
import type { Surface } from '../surface/surface.ts';
import type { DistanceField } from '../surface/distance-field.ts';
import type { Gesture } from '../sketch/gestures/recognize.ts';

/** The cursor shapes of the paper's Figure 7. */
export type CursorKind = 'default' | 'implant' | 'cut' | 'style' | 'colour';

/** What a tool may read besides the hairstyle, the stroke and its targets. Never mutated by a tool. */
export interface ToolContext {
  readonly camera: Camera;
  /** The stroke's gesture as the grammar read it (with the session's recognizer). */
  readonly gesture: Gesture;
  readonly surface: Surface;
  readonly field: DistanceField;
  /** The colour new clusters take (paper, 4.7). */
  readonly activeColour: Colour;
  /** New curves take their depth from the head where no neighbours guide them (absent: the paper's view plane). */
  readonly followHead?: boolean;
  /** The comb moves hair in 3D with this falloff (absent: the paper's comb in the view plane). */
  readonly comb?: CombSettings;
  /** A cut cuts each strand where the stroke crosses it (absent: only the control curve). */
  readonly strandCuts?: boolean;
  /** An implant inside a lock's footprint adds a lock beside it (absent: it replaces that lock, as before). */
  readonly implantAdds?: boolean;
}

/** The 3D comb's setting: 0 moves every free point fully, 1 the tips fully and the root end not at all. */
export interface CombSettings {
  readonly falloff: number;
}

/**
 * What a tool did. `style` is the same object as the input when nothing changed (no undo step is
 * recorded); `message` tells the person why a stroke did nothing or what to do instead; `colour`
 * becomes the colour for new clusters.
 */
export interface ToolResult {
  readonly style: Hairstyle;
  readonly message?: string;
  readonly colour?: Colour;
}

export interface Tool<N extends string = string> extends Triggered<N> {
  readonly name: N;
  readonly when: readonly Trigger[];
  /**
   * A live tool (density, paper Figure 12) acts while the stroke is drawn: the engine applies it
   * to the stroke so far against the style from before the stroke, on every sample.
   */
  readonly live?: boolean;
  /** The cursor while a stroke for this tool would start here. */
  readonly cursor: CursorKind | ((targets: Targets) => CursorKind);
  /** One pure step: the hairstyle before the stroke -> the hairstyle after it. */
  apply(style: Hairstyle, stroke: Stroke, targets: Targets, ctx: ToolContext): ToolResult;
}

/** Keeps a tool's name as a literal type, so the tool-name union can be derived from the list. */
export const defineTool = <const N extends string>(tool: Tool<N>): Tool<N> => tool;

/** The result of a stroke that changes nothing, with an optional reason. */
export const unchanged = (style: Hairstyle, message?: string): ToolResult => (message ? { style, message } : { style });
