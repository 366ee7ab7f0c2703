/** Pressure level (paper, Section 4): 1 light, 2 medium, 3 heavy. */
export type Level = 1 | 2 | 3;

/** One pointer sample as the app records it (and as a session log stores it). */
export interface Sample {
  /** CSS pixels in the viewport, origin top-left. May lie outside the canvas. */
  readonly x: number;
  readonly y: number;
  /** 0..1; a mouse reports 0.5 while a button is down. NaN or missing is treated as "unknown". */
  readonly pressure: number;
  readonly pointerType: 'pen' | 'mouse' | 'touch';
  /** The pen's eraser end (PointerEvent.buttons & 32), or the eraser modifier for a mouse. */
  readonly eraser: boolean;
  /** Milliseconds since the session started. */
  readonly t: number;
}

/** A stroke: the samples from pointer down to pointer up (tip or eraser, never the barrel). */
export interface Stroke {
  readonly samples: readonly Sample[];
  readonly eraser: boolean;
  /** Pressure level 1..3, fixed at the start of the stroke (paper, Section 4). */
  readonly level: Level;
}
