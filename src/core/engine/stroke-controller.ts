// A stroke from pointer down to up: its samples (held within reach of the view), its level
// (fixed by the samples near its start, paper Section 4), its targets (what lies under its
// start, in the hairstyle and view it began on), and at the end its gesture, whether it is the
// second half of a sequence, and the grammar's row for it.
import type { Hairstyle } from '../hair/hairstyle.ts';
import type { PointerInput } from '../formats/session-log.ts';
import type { Camera } from '../view/camera.ts';
import type { Surface } from '../surface/surface.ts';
import type { Sample, Stroke } from '../sketch/sample.ts';
import { levelIsFixed, levelOf, type Level } from '../sketch/pressure.ts';
import { chooseRow, type GrammarRow, type PenEnd } from '../sketch/grammar.ts';
import type { Gesture } from '../sketch/gestures/recognize.ts';
import type { SequenceTracker } from '../sketch/sequences.ts';
import { type FillOf, type PickingRules, Targets } from '../sketch/targets.ts';

/** Strokes longer than this keep their first MAX_STROKE_SAMPLES samples (and say so). */
export const MAX_STROKE_SAMPLES = 20_000;

export interface StrokeDrag {
  readonly samples: Sample[];
  readonly eraser: boolean;
  /** What the stroke acts on, fixed when it starts: the hairstyle before it, its view, its start. */
  targets: Targets;
  level: Level;
  levelFixed: boolean;
  truncated: boolean;
}

/** A finished stroke, read: what the grammar chose for it (null: nothing). */
export interface ReadStroke {
  readonly stroke: Stroke;
  readonly targets: Targets;
  readonly gesture: Gesture;
  readonly row: GrammarRow | null;
  readonly end: PenEnd;
  readonly truncated: boolean;
}

export interface StrokeReading {
  readonly grammar: readonly GrammarRow[];
  readonly recognize: (stroke: Stroke) => Gesture;
  readonly sequences: SequenceTracker;
  readonly picking: PickingRules;
  readonly fillOf: FillOf;
}

/** A sample from a pointer event. With pointer capture a stroke may run off the canvas; far-off
 * positions (a broken device, a bad log) are held a viewport's size beyond its edges. */
export function sampleOf(cam: Camera, ev: PointerInput, eraser: boolean): Sample {
  const w = cam.width,
    h = cam.height;
  return {
    x: Math.min(2 * w, Math.max(-w, ev.x)),
    y: Math.min(2 * h, Math.max(-h, ev.y)),
    pressure: ev.pressure === null ? Number.NaN : ev.pressure,
    pointerType: ev.pointerType,
    eraser,
    t: ev.t,
  };
}

export class StrokeController {
  drag: StrokeDrag | null = null;

  constructor(private readonly reading: StrokeReading) {}

  /** Targets of a stroke that would start at (x, y) on this hairstyle and view. */
  targetsAt(style: Hairstyle, cam: Camera, surface: Surface, x: number, y: number, level: Level): Targets {
    return new Targets(style, cam, surface, x, y, level, this.reading.picking, this.reading.fillOf);
  }

  start(style: Hairstyle, cam: Camera, surface: Surface, ev: PointerInput, eraser: boolean, sticky: Level): void {
    const first = sampleOf(cam, ev, eraser);
    const level = levelOf([first], sticky);
    this.drag = {
      samples: [first],
      eraser,
      targets: this.targetsAt(style, cam, surface, ev.x, ev.y, level),
      level,
      levelFixed: false,
      truncated: false,
    };
  }

  add(cam: Camera, ev: PointerInput, sticky: Level): void {
    const d = this.drag;
    if (!d) return;
    if (d.samples.length >= MAX_STROKE_SAMPLES) {
      d.truncated = true;
      return;
    }
    d.samples.push(sampleOf(cam, ev, d.eraser));
    if (d.levelFixed) return;
    const level = levelOf(d.samples, sticky);
    // the targets follow the level until it is fixed (the start facts do not depend on it)
    if (level !== d.level) {
      const t = d.targets;
      d.targets = new Targets(t.style, t.camera, t.model, t.x, t.y, level, t.picking, t.fill);
    }
    d.level = level;
    d.levelFixed = levelIsFixed(d.samples);
  }

  /** The stroke so far. */
  stroke(): Stroke | null {
    const d = this.drag;
    return d ? { samples: d.samples, eraser: d.eraser, level: d.level } : null;
  }

  /** Ends the stroke and reads it: its gesture, whether it follows a tap, the grammar's row. */
  finish(): ReadStroke | null {
    const d = this.drag;
    const stroke = this.stroke();
    this.drag = null;
    if (!d || !stroke) return null;
    const end: PenEnd = d.eraser ? 'eraser' : 'tip';
    const gesture = this.reading.recognize(stroke);
    const afterTap = this.reading.sequences.next(gesture, stroke);
    const row = chooseRow(
      { gesture, end, level: d.level, under: d.targets.underFor(end), afterTap },
      this.reading.grammar,
    );
    return { stroke, targets: d.targets, gesture, row, end, truncated: d.truncated };
  }

  cancel(): void {
    this.drag = null;
  }
}
