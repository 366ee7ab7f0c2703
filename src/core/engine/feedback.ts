// What the page draws on top of the model, all derived from the engine's state: the cursor of
// the tool a stroke would choose here, the level, the lengthening highlight, the footprint of a
// new cluster, the ink, the colour wheel and the last message.
import { CLUSTER_RADIUS_CM } from '../hair/constants.ts';
import type { Vec3 } from '../math/vec3.ts';
import type { PointerInput } from '../formats/session-log.ts';
import { hiddenWheel, nextWheel, type WheelState } from '../sketch/colour-wheel.ts';
import type { Level } from '../sketch/pressure.ts';
import type { Sample } from '../sketch/sample.ts';
import type { Targets } from '../sketch/targets.ts';
import type { CursorKind, Tool } from '../tools/tool.ts';
import { chooseRow, type GrammarRow } from '../sketch/grammar.ts';
import type { MirrorPlane } from '../hair/mirror.ts';

export type { CursorKind };

/** Hair opacity while working on the scalp at level 3 (paper, 4.1). */
export const LEVEL3_HAIR_OPACITY = 0.15;

export interface Feedback {
  readonly cursor: CursorKind;
  /** The level shown: the stroke's level while drawing, otherwise the chosen (sticky) level. */
  readonly level: Level;
  /** A pen hovers and no stroke is drawn: its pressure will pick the level, not the chosen one. */
  readonly levelByPressure: boolean;
  readonly eraser: boolean;
  readonly hairOpacity: number;
  /** The cluster that a lengthening stroke would grow (tinted green). */
  readonly highlightIds: readonly number[];
  /** Outline of a new cluster's footprint on the scalp (level 3). */
  readonly footprint: { readonly centre: Vec3; readonly normal: Vec3; readonly radius: number } | null;
  /** Where the pointer is (CSS px), or null when it is not over the view. */
  readonly pointer: { readonly x: number; readonly y: number } | null;
  /** The stroke being drawn, for the ink overlay. */
  readonly ink: readonly { readonly x: number; readonly y: number }[];
  readonly eraserInk: boolean;
  readonly dragging: 'rotate' | 'pan' | null;
  /** The colour wheel (paper, 4.7): shown where no geometry is near the pointer. */
  readonly wheel: WheelState;
  /** The last thing the engine wants to tell the person (a refused stroke, a missing tool). */
  readonly message: string | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** The committed hairstyle's fill is on. */
  readonly fill: boolean;
  /** How far its fill fades out beyond the outermost clusters (cm), or null where it does not fade. */
  readonly fillFade: number | null;
  /** Strokes are mirrored (the plane), or null. */
  readonly mirror: MirrorPlane | null;
  /** The 3D comb's falloff, or null for the paper's comb in the view plane. */
  readonly comb: number | null;
}

export interface FeedbackState {
  /** The stroke being drawn, if any. */
  readonly stroke: {
    readonly samples: readonly Sample[];
    readonly level: Level;
    readonly eraser: boolean;
    readonly targets: Targets;
  } | null;
  readonly dragging: 'rotate' | 'pan' | null;
  readonly hover: { readonly x: number; readonly y: number; readonly pointerType: Sample['pointerType'] } | null;
  readonly level: Level;
  readonly eraser: boolean;
  /** Targets of a stroke that would start at (x, y) now. */
  targetsAt(x: number, y: number, level: Level): Targets;
  /** The cursor of the tool a drawn stroke with these targets would choose. */
  cursorFor(targets: Targets, eraser: boolean): CursorKind;
  readonly wheel: WheelState;
  readonly message: string | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  readonly fill: boolean;
  readonly fillFade: number | null;
  readonly mirror: MirrorPlane | null;
  readonly comb: number | null;
}

/** The cursor of the tool a drawn (smooth) stroke starting on these targets would choose. */
export function cursorOf(
  grammar: readonly GrammarRow[],
  tools: readonly Tool[],
  targets: Targets,
  eraser: boolean,
): CursorKind {
  const end = eraser ? 'eraser' : 'tip';
  const row = chooseRow(
    { gesture: 'smooth', level: targets.level, under: targets.underFor(end), afterTap: false, end },
    grammar,
  );
  const tool = row ? tools.find((t) => t.name === row.tool) : undefined;
  if (!tool) return 'default';
  return typeof tool.cursor === 'function' ? tool.cursor(targets) : tool.cursor;
}

export function computeFeedback(s: FeedbackState): Feedback {
  const stroke = s.stroke;
  const level = stroke ? stroke.level : s.level;
  const eraser = stroke ? stroke.eraser : s.eraser;
  const h = s.hover;
  let cursor: CursorKind = 'default';
  let footprint: Feedback['footprint'] = null;
  let highlightIds: number[] = [];
  // pen hover has no pressure yet: only a chosen level (mouse, or a pen without pressure) shows level 3 early
  const level3 = stroke ? level === 3 && !stroke.eraser : s.level === 3 && !s.eraser && h?.pointerType !== 'pen';
  if (!s.dragging && (h || stroke)) {
    const targets = stroke ? stroke.targets : s.targetsAt(h!.x, h!.y, level);
    cursor = s.cursorFor(targets, eraser);
    // the new cluster's footprint: under the cursor before the stroke, at its root while drawing
    if (level3) {
      const hit = targets.surface;
      if (hit) footprint = { centre: hit.point, normal: hit.normal, radius: CLUSTER_RADIUS_CM };
    }
    // the lengthening target turns green as soon as the pen presses at level 1
    if (stroke && !eraser && level === 1 && stroke.targets.end) highlightIds = [stroke.targets.end.id];
  }
  return {
    cursor,
    level,
    levelByPressure: !stroke && h?.pointerType === 'pen',
    eraser,
    // see-through only while the pointer is over the head at level 3 (paper 4.1), not for being at level 3
    hairOpacity: level3 && footprint ? LEVEL3_HAIR_OPACITY : 1,
    highlightIds,
    footprint,
    pointer: h ? { x: h.x, y: h.y } : null,
    ink: stroke ? stroke.samples : [],
    eraserInk: stroke?.eraser ?? false,
    dragging: s.dragging,
    wheel: s.wheel,
    message: s.message,
    canUndo: s.canUndo,
    canRedo: s.canRedo,
    fill: s.fill,
    fillFade: s.fillFade,
    mirror: s.mirror,
    comb: s.comb,
  };
}

/**
 * The colour wheel after a pointer event, given the feedback that event produced. It goes with
 * the stroke that used it, and shows faintly again where a hovering pen rests in empty space (it
 * has no pressure yet, so it counts as level 1, as in the paper). A mouse shows it only while a
 * button is down: a wheel following a mouse that merely passes over the background is in the way.
 */
export function wheelAfter(prev: WheelState, ev: PointerInput, fb: Feedback): WheelState {
  if (ev.phase === 'up' || ev.phase === 'cancel') return hiddenWheel;
  const pressed = ev.buttons !== 0 && fb.ink.length > 0;
  if (!pressed && ev.pointerType !== 'pen') return hiddenWheel;
  return nextWheel(prev, { x: ev.x, y: ev.y, level: pressed ? fb.level : null, nearGeometry: fb.cursor !== 'colour' });
}

export function sameFeedback(a: Feedback, b: Feedback): boolean {
  return (
    a.cursor === b.cursor &&
    a.level === b.level &&
    a.levelByPressure === b.levelByPressure &&
    a.eraser === b.eraser &&
    a.hairOpacity === b.hairOpacity &&
    a.highlightIds.join() === b.highlightIds.join() &&
    a.footprint?.centre.join() === b.footprint?.centre.join() &&
    a.pointer?.x === b.pointer?.x &&
    a.pointer?.y === b.pointer?.y &&
    a.ink.length === b.ink.length &&
    a.dragging === b.dragging &&
    a.wheel === b.wheel &&
    a.message === b.message &&
    a.canUndo === b.canUndo &&
    a.canRedo === b.canRedo &&
    a.fill === b.fill &&
    a.mirror === b.mirror &&
    a.comb === b.comb
  );
}
