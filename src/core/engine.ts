// The engine: input events in (pointer samples, keys, wheel, resizes, page buttons), the camera
// moved or a stroke built, its level fixed at the start, the grammar asked which tool it is,
// the tool applied, history kept. The page and `hairsketch replay` run this same code on the same
// events, so a recorded session log rebuilds the same hairstyle exactly. No DOM here.
import type { Colour, Hairstyle } from './hair/hairstyle.ts';
import { emptyHairstyle } from './hair/hairstyle.ts';
import { DEFAULT_COLOUR } from './hair/cluster.ts';
import { CLUSTER_RADIUS_CM, COLOUR_WHEEL_RADIUS_PX } from './hair/constants.ts';
import type { Vec3 } from './math/vec3.ts';
import { isFiniteVec } from './math/vec3.ts';
import type { Camera } from './view/camera.ts';
import { pan, trackball, withViewport, zoom } from './view/camera.ts';
import type { Surface } from './surface/surface.ts';
import type { DistanceField } from './surface/distance-field.ts';
import type { Sample, Stroke } from './sketch/sample.ts';
import { levelIsFixed, levelOf, type Level } from './sketch/pressure.ts';
import { geometryNear, nearestClusterEnd, pickCluster, pickSurface } from './sketch/picking.ts';
import { GRAMMAR, chooseRow, type PenEnd, type Under } from './sketch/grammar.ts';
import { recognize as recognizeGesture, type Gesture } from './sketch/gestures/recognize.ts';
import { isDoubleTap } from './sketch/gestures/analysis.ts';
import { tools as defaultTools, type ToolRegistry } from './tools/index.ts';
import { LENGTHEN_RADIUS_PX } from './tools/lengthen.ts';
import type { Tool, ToolContext, ToolName } from './tools/tool.ts';
import { ToolMessage } from './tools/tool.ts';
import { History } from './history.ts';
import { DEFAULT_FILL } from './hair/hairstyle.ts';
import { type MirrorPlane, mirrorEffect } from './hair/mirror.ts';
import type { CommandInput, KeyInput, PointerInput, SessionEvent, SessionLog } from './io/session.ts';
import { SESSION_FORMAT, SESSION_VERSION } from './io/session.ts';

/** A tool that also chooses the colour for new clusters (the colour wheel, paper 4.7). */
export interface ColourChooser {
  chooseColour(stroke: Stroke, ctx: ToolContext): Colour | null;
}
const choosesColour = (t: Tool): t is Tool & ColourChooser =>
  typeof (t as Partial<ColourChooser>).chooseColour === 'function';

/** Strokes longer than this keep their first MAX_STROKE_SAMPLES samples (and say so). */
export const MAX_STROKE_SAMPLES = 20_000;
/** Live tools follow every sample up to this many, then every LIVE_STRIDE-th (the result at pen up is exact). */
const LIVE_EVERY_SAMPLE = 2_000;
const LIVE_STRIDE = 32;
/** Hair opacity while working on the scalp at level 3 (paper, 4.1). */
export const LEVEL3_HAIR_OPACITY = 0.15;
/** Wheel zoom: factor e^(deltaY * this). */
const WHEEL_ZOOM = 0.0015;

export type CursorKind = 'default' | 'implant' | 'cut' | 'style' | 'colour';

/** What the page draws on top of the model: all derived from the engine's state. */
export interface Feedback {
  readonly cursor: CursorKind;
  /** The level shown: the stroke's level while drawing, otherwise the chosen (sticky) level. */
  readonly level: Level;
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
  /** The last thing the engine wants to tell the person (a refused stroke, a missing tool). */
  readonly message: string | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** The committed hairstyle's fill is on. */
  readonly fill: boolean;
  /** Strokes are mirrored (the plane), or null. */
  readonly mirror: MirrorPlane | null;
}

export interface EngineOptions {
  readonly surface: Surface;
  readonly field: DistanceField;
  readonly camera: Camera;
  readonly style?: Hairstyle;
  readonly level?: Level;
  readonly eraser?: boolean;
  readonly activeColour?: Colour;
  readonly tools?: ToolRegistry;
  readonly recognize?: (stroke: Stroke) => Gesture;
  /** New curves take their depth from the head (issue 10); absent: the paper's depth only. */
  readonly followHead?: boolean;
  /** New hairstyles (the start one when no style is given, and 'new') have fill on. */
  readonly fill?: boolean;
  /** Mirror every stroke across this plane from the start. */
  readonly mirror?: MirrorPlane;
  /** Where the mirror plane goes when it is switched on (default: x = 0, the default head's). */
  readonly mirrorPlane?: MirrorPlane;
  /** Undo and redo steps to start with (an autosaved session); its present is the style. */
  readonly history?: { readonly past: readonly Hairstyle[]; readonly future: readonly Hairstyle[] };
}

interface StrokeDrag {
  readonly kind: 'stroke';
  readonly samples: Sample[];
  readonly eraser: boolean;
  readonly pre: Hairstyle;
  readonly under: ReadonlySet<Under>;
  readonly endTarget: number | null;
  level: Level;
  levelFixed: boolean;
  truncated: boolean;
}
interface CameraDrag {
  readonly kind: 'rotate' | 'pan';
  x: number;
  y: number;
}

export interface StrokeOutcome {
  readonly gesture: Gesture;
  readonly level: Level;
  readonly tool: ToolName | null;
  readonly changed: boolean;
  readonly message: string | null;
}

const finite = (v: number): boolean => typeof v === 'number' && Number.isFinite(v);

export class Engine {
  readonly surface: Surface;
  readonly field: DistanceField;
  readonly tools: ToolRegistry;
  readonly history: History<Hairstyle>;
  private readonly recognize: (stroke: Stroke) => Gesture;
  private readonly liveNames: ReadonlySet<ToolName>;
  private readonly startCamera: Camera;
  private readonly startSettings: SessionLog['settings'];
  private readonly startStyle: Hairstyle | undefined;
  private readonly startHistory: EngineOptions['history'];
  private readonly followHead: boolean;
  private readonly newFill: boolean;
  private mirrorPlane: MirrorPlane | null;
  private mirrorAt: MirrorPlane;
  private readonly recorded: SessionEvent[] = [];
  private readonly listeners = new Set<() => void>();

  private cam: Camera;
  private stickyLevel: Level;
  private eraserMode: boolean;
  private colour: Colour;
  private drag: StrokeDrag | CameraDrag | null = null;
  private preview: Hairstyle | null = null;
  private prevTap: { stroke: Stroke; end: number } | null = null;
  private hover: { x: number; y: number; pointerType: Sample['pointerType'] } | null = null;
  private fb: Feedback;
  private lastMessage: string | null = null;
  /** Increments on every change the page may need to draw. */
  version = 0;
  /** The outcome of the last finished stroke (tests and the status line read it). */
  lastStroke: StrokeOutcome | null = null;

  constructor(opts: EngineOptions) {
    this.surface = opts.surface;
    this.field = opts.field;
    this.tools = opts.tools ?? defaultTools;
    this.recognize = opts.recognize ?? recognizeGesture;
    this.cam = opts.camera;
    this.startCamera = opts.camera;
    this.stickyLevel = opts.level ?? 3;
    this.eraserMode = opts.eraser ?? false;
    this.colour = opts.activeColour ?? DEFAULT_COLOUR;
    this.startSettings = {
      level: this.stickyLevel,
      eraser: this.eraserMode,
      activeColour: [...this.colour] as [number, number, number],
      ...(opts.followHead ? { followHead: true } : {}),
      ...(opts.fill ? { fill: true } : {}),
      ...(opts.mirror ? { mirror: { axis: opts.mirror.axis, at: opts.mirror.at } } : {}),
      ...(opts.mirrorPlane ? { mirrorPlane: { axis: opts.mirrorPlane.axis, at: opts.mirrorPlane.at } } : {}),
    };
    this.followHead = opts.followHead === true;
    this.newFill = opts.fill === true;
    this.mirrorPlane = opts.mirror ?? null;
    this.mirrorAt = opts.mirror ?? opts.mirrorPlane ?? { axis: 'x', at: 0 };
    this.startStyle = opts.style;
    this.history = new History(opts.style ?? this.emptyStyle(emptyHairstyle()));
    this.startHistory = opts.history;
    if (opts.history)
      this.history.restore({ past: opts.history.past, present: this.history.present, future: opts.history.future });
    this.liveNames = new Set(
      Object.values(this.tools)
        .filter((t) => t?.live)
        .map((t) => t!.name),
    );
    this.fb = this.computeFeedback();
  }

  private emptyStyle(s: Hairstyle): Hairstyle {
    return this.newFill ? { ...s, fill: DEFAULT_FILL } : s;
  }

  /** The stroke's result with its effect mirrored too, when mirror is on. */
  private mirrored(pre: Hairstyle, out: Hairstyle): Hairstyle {
    return this.mirrorPlane && out !== pre ? mirrorEffect(pre, out, this.mirrorPlane) : out;
  }

  // ---- reading -------------------------------------------------------------------------------

  /** The hairstyle to show: the committed one, or the live preview while a live tool draws. */
  get style(): Hairstyle {
    return this.preview ?? this.history.present;
  }
  get committed(): Hairstyle {
    return this.history.present;
  }
  get camera(): Camera {
    return this.cam;
  }
  get level(): Level {
    return this.stickyLevel;
  }
  get eraser(): boolean {
    return this.eraserMode;
  }
  get activeColour(): Colour {
    return this.colour;
  }
  get feedback(): Feedback {
    return this.fb;
  }
  get events(): readonly SessionEvent[] {
    return this.recorded;
  }

  /** Called after every event that changed something visible. Returns an unsubscribe function. */
  subscribe(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** The log of everything fed to this engine so far (replays to the same state). */
  sessionLog(): SessionLog {
    return {
      format: SESSION_FORMAT,
      version: SESSION_VERSION,
      viewport: { width: this.startCamera.width, height: this.startCamera.height },
      camera: this.startCamera,
      settings: this.startSettings,
      ...(this.startStyle ? { style: this.startStyle } : {}),
      ...(this.startHistory ? { history: { past: this.startHistory.past, future: this.startHistory.future } } : {}),
      events: this.recorded.slice(),
    };
  }

  // ---- input ---------------------------------------------------------------------------------

  handle(ev: SessionEvent): void {
    this.recorded.push(ev);
    const before = { style: this.style, cam: this.cam, fb: this.fb };
    switch (ev.type) {
      case 'pointer':
        this.onPointer(ev);
        break;
      case 'key':
        this.onKey(ev);
        break;
      case 'wheel':
        if (finite(ev.deltaY))
          this.cam = zoom(this.cam, Math.exp(Math.max(-500, Math.min(500, ev.deltaY)) * WHEEL_ZOOM));
        break;
      case 'resize':
        this.cam = withViewport(this.cam, Math.round(ev.width), Math.round(ev.height));
        break;
      case 'command':
        this.onCommand(ev);
        break;
    }
    this.fb = this.computeFeedback();
    if (before.style !== this.style || before.cam !== this.cam || !sameFeedback(before.fb, this.fb)) {
      this.version++;
      for (const fn of this.listeners) fn();
    }
  }

  private onCommand(ev: CommandInput): void {
    switch (ev.name) {
      case 'undo':
        this.undo();
        break;
      case 'redo':
        this.redo();
        break;
      case 'new':
        this.cancelDrag();
        this.commit(this.emptyStyle(emptyHairstyle(this.committed.surface)));
        break;
      case 'level':
        if (ev.level) this.stickyLevel = ev.level;
        break;
      case 'eraser':
        this.eraserMode = ev.on ?? !this.eraserMode;
        break;
      case 'colour':
        if (ev.colour) this.colour = ev.colour;
        break;
      case 'fill':
        this.toggleFill(ev.on);
        break;
      case 'mirror':
        if (ev.axis && ev.at !== undefined) this.mirrorAt = { axis: ev.axis, at: ev.at };
        this.mirrorPlane = (ev.on ?? !this.mirrorPlane) ? this.mirrorAt : null;
        break;
    }
  }

  /** Fill on or off for the committed hairstyle: an undo step of its own. */
  private toggleFill(on?: boolean): void {
    this.cancelDrag();
    const s = this.committed;
    const want = on ?? !(s.fill?.on === true);
    if ((s.fill?.on === true) === want) return;
    this.commit({ ...s, fill: { on: want, density: s.fill?.density ?? DEFAULT_FILL.density } });
  }

  private onKey(ev: KeyInput): void {
    const k = ev.key.length === 1 ? ev.key.toLowerCase() : ev.key;
    if (ev.ctrl && k === 'z') {
      if (ev.shift) this.redo();
      else this.undo();
      return;
    }
    if (ev.ctrl && k === 'y') {
      this.redo();
      return;
    }
    if (ev.ctrl || ev.alt) return;
    if (k === '1' || k === '2' || k === '3') this.stickyLevel = Number(k) as Level;
    else if (k === 'e') this.eraserMode = !this.eraserMode;
    else if (k === 'f') this.toggleFill();
    else if (k === 'm') this.mirrorPlane = this.mirrorPlane ? null : this.mirrorAt;
    else if (k === 'Escape') this.cancelDrag();
  }

  private undo(): void {
    this.cancelDrag();
    if (!this.history.undo()) this.lastMessage = 'nothing to undo';
    else this.lastMessage = null;
  }
  private redo(): void {
    this.cancelDrag();
    if (!this.history.redo()) this.lastMessage = 'nothing to redo';
    else this.lastMessage = null;
  }

  private cancelDrag(): void {
    this.drag = null;
    this.preview = null;
  }

  private sampleOf(ev: PointerInput, eraser: boolean): Sample {
    // with pointer capture a stroke may run off the canvas; far-off positions (a broken device,
    // a bad log) are held a viewport's size beyond its edges so no stroke gets absurdly long
    const w = this.cam.width,
      h = this.cam.height;
    return {
      x: Math.min(2 * w, Math.max(-w, ev.x)),
      y: Math.min(2 * h, Math.max(-h, ev.y)),
      pressure: ev.pressure === null ? Number.NaN : ev.pressure,
      pointerType: ev.pointerType,
      eraser,
      t: ev.t,
    };
  }

  private onPointer(ev: PointerInput): void {
    const pos = finite(ev.x) && finite(ev.y);
    if (ev.phase !== 'up' && ev.phase !== 'cancel')
      this.hover = pos ? { x: ev.x, y: ev.y, pointerType: ev.pointerType } : null;
    if (ev.phase === 'down') {
      this.onDown(ev);
      return;
    }
    const d = this.drag;
    if (ev.phase === 'cancel') {
      // a cancelled pointer (or one that left the view) neither draws nor hovers any more
      this.hover = null;
      this.cancelDrag();
      return;
    }
    if (!d) return;
    if (d.kind !== 'stroke') {
      if (pos) {
        this.cam =
          d.kind === 'rotate' ? trackball(this.cam, d.x, d.y, ev.x, ev.y) : pan(this.cam, ev.x - d.x, ev.y - d.y);
        d.x = ev.x;
        d.y = ev.y;
      }
      if (ev.phase === 'up') this.drag = null;
      return;
    }
    if (pos) this.addSample(d, this.sampleOf(ev, d.eraser));
    if (ev.phase === 'up') this.finishStroke(d);
    else this.livePreview(d);
  }

  private onDown(ev: PointerInput): void {
    // a second button pressed during a stroke (or a drag) does not start anything new
    if (this.drag) return;
    if (!(finite(ev.x) && finite(ev.y))) return;
    const barrel = ev.barrel || (ev.buttons & 2) !== 0;
    if ((ev.buttons & 4) !== 0 || (barrel && ev.shift)) {
      this.drag = { kind: 'pan', x: ev.x, y: ev.y };
      return;
    }
    if (barrel) {
      this.drag = { kind: 'rotate', x: ev.x, y: ev.y };
      return;
    }
    const eraser = ev.eraser || (ev.buttons & 32) !== 0 || this.eraserMode || ev.alt === true;
    const first = this.sampleOf(ev, eraser);
    const style = this.committed;
    const under = this.underAt(style, ev.x, ev.y);
    const end = nearestClusterEnd(style, this.cam, ev.x, ev.y, LENGTHEN_RADIUS_PX);
    this.drag = {
      kind: 'stroke',
      samples: [first],
      eraser,
      pre: style,
      under,
      endTarget: end ? end.clusterId : null,
      level: levelOf([first], this.stickyLevel),
      levelFixed: false,
      truncated: false,
    };
    this.lastMessage = null;
  }

  private addSample(d: StrokeDrag, s: Sample): void {
    if (d.samples.length >= MAX_STROKE_SAMPLES) {
      d.truncated = true;
      return;
    }
    d.samples.push(s);
    if (!d.levelFixed) {
      d.level = levelOf(d.samples, this.stickyLevel);
      d.levelFixed = levelIsFixed(d.samples);
    }
  }

  /** What lies under (x, y) for the grammar. */
  private underAt(style: Hairstyle, x: number, y: number): Set<Under> {
    const under = new Set<Under>();
    if (!geometryNear(style, this.cam, this.surface, x, y, COLOUR_WHEEL_RADIUS_PX)) {
      under.add('nothing');
      return under;
    }
    if (nearestClusterEnd(style, this.cam, x, y, LENGTHEN_RADIUS_PX)) under.add('cluster-end');
    if (pickCluster(style, this.cam, x, y, this.surface)) under.add('cluster');
    if (pickSurface(this.cam, this.surface, x, y)) under.add('surface');
    return under;
  }

  private strokeOf(d: StrokeDrag): Stroke {
    return { samples: d.samples, eraser: d.eraser, level: d.level };
  }

  private ctx(): ToolContext {
    const ctx = { camera: this.cam, surface: this.surface, field: this.field, activeColour: this.colour };
    return this.followHead ? { ...ctx, followHead: true } : ctx;
  }

  /**
   * Live tools (density) act while the stroke is drawn, always against the pre-stroke style. The
   * stroke is not recognized on every sample (that would cost the recognizer's time per sample):
   * the live tool whose grammar row allows this pen end, level and start is applied to the stroke
   * so far, and it decides itself whether there is anything to do (density counts full circles).
   * At pen up the finished stroke goes through the grammar like any other.
   */
  private livePreview(d: StrokeDrag): void {
    if (this.liveNames.size === 0) return;
    const n = d.samples.length;
    if (n > LIVE_EVERY_SAMPLE && n % LIVE_STRIDE !== 0) return;
    const end: PenEnd = d.eraser ? 'eraser' : 'tip';
    const rows = GRAMMAR.filter(
      (r) =>
        this.liveNames.has(r.tool) &&
        r.gestures !== 'any' &&
        (r.end === 'any' || r.end === end) &&
        r.levels.includes(d.level) &&
        (r.under === undefined || d.under.has(r.under)),
    );
    // the colour row takes every stroke starting in empty space: then nothing is live
    if (
      rows.length !== 1 ||
      chooseRow({ gesture: rows[0]!.gestures[0] as Gesture, end, level: d.level, under: d.under, doubleTap: false }) !==
        rows[0]
    ) {
      this.preview = null;
      return;
    }
    const tool = this.tools[rows[0]!.tool]!;
    const out = this.runTool(tool, d.pre, this.strokeOf(d));
    this.preview = out.style === d.pre ? null : this.mirrored(d.pre, out.style);
  }

  private runTool(tool: Tool, style: Hairstyle, stroke: Stroke): { style: Hairstyle; message: string | null } {
    try {
      const out = tool.apply(style, stroke, this.ctx());
      if (out !== style && !validStyle(out))
        return { style, message: `${tool.name}: produced an invalid hairstyle; nothing changed` };
      return { style: out, message: null };
    } catch (e) {
      if (e instanceof ToolMessage) return { style, message: e.message };
      return { style, message: `${tool.name} failed: ${(e as Error).message}` };
    }
  }

  private finishStroke(d: StrokeDrag): void {
    this.drag = null;
    this.preview = null;
    const stroke = this.strokeOf(d);
    const end: PenEnd = d.eraser ? 'eraser' : 'tip';
    const gesture = this.recognize(stroke);
    const last = d.samples[d.samples.length - 1]!;
    const doubleTap =
      gesture === 'tap' && this.prevTap !== null && isDoubleTap(this.prevTap.stroke, this.prevTap.end, stroke);
    this.prevTap = gesture === 'tap' && !doubleTap ? { stroke, end: last.t } : null;
    const row = chooseRow({ gesture, end, level: d.level, under: d.under, doubleTap });
    let message: string | null = null;
    let changed = false;
    const name = row?.tool ?? null;
    if (!row) {
      if (gesture !== 'tap')
        message = `a ${d.eraser ? 'eraser' : 'tip'} ${gesture} stroke at level ${d.level} does nothing here`;
    } else {
      const tool = this.tools[row.tool];
      if (!tool) message = `${row.tool}: this tool is not available yet`;
      else {
        if (choosesColour(tool)) {
          try {
            const c = tool.chooseColour(stroke, this.ctx());
            if (c) this.colour = c;
          } catch (e) {
            message = e instanceof ToolMessage ? e.message : `${tool.name} failed: ${(e as Error).message}`;
          }
        }
        const out = this.runTool(tool, d.pre, stroke);
        message = out.message ?? message;
        changed = this.commit(this.mirrored(d.pre, out.style));
      }
    }
    if (d.truncated)
      message = `the stroke was longer than ${MAX_STROKE_SAMPLES} samples; the rest was ignored${message ? `; ${message}` : ''}`;
    this.lastMessage = message;
    this.lastStroke = { gesture, level: d.level, tool: name, changed, message };
  }

  private commit(style: Hairstyle): boolean {
    return this.history.push(style);
  }

  // ---- feedback ------------------------------------------------------------------------------

  private computeFeedback(): Feedback {
    const d = this.drag;
    const stroke = d && d.kind === 'stroke' ? d : null;
    const level = stroke ? stroke.level : this.stickyLevel;
    const eraser = stroke ? stroke.eraser : this.eraserMode;
    const h = this.hover;
    let cursor: CursorKind = 'default';
    let footprint: Feedback['footprint'] = null;
    let highlightIds: number[] = [];
    // pen hover has no pressure yet: only a chosen level (mouse, or a pen without pressure) shows level 3 early
    const level3 = stroke
      ? level === 3 && !stroke.eraser
      : this.stickyLevel === 3 && !this.eraserMode && h?.pointerType !== 'pen';
    if (d && d.kind !== 'stroke') cursor = 'default';
    else if (h || stroke) {
      const x = stroke ? stroke.samples[0]!.x : h!.x;
      const y = stroke ? stroke.samples[0]!.y : h!.y;
      const under = stroke ? stroke.under : this.underAt(this.committed, x, y);
      if (under.has('nothing')) cursor = 'colour';
      else if (eraser) cursor = 'cut';
      else if (level === 3 && under.has('surface')) cursor = 'implant';
      else if (level !== 3 && under.has('cluster')) cursor = 'style';
      // the new cluster's footprint: under the cursor before the stroke, at its root while drawing
      if (level3) {
        const hit = pickSurface(this.cam, this.surface, x, y);
        if (hit) footprint = { centre: hit.point, normal: hit.normal, radius: CLUSTER_RADIUS_CM };
      }
      // the lengthening target turns green as soon as the pen presses at level 1
      if (stroke && !eraser && level === 1 && stroke.endTarget !== null) highlightIds = [stroke.endTarget];
    }
    return {
      cursor,
      level,
      eraser,
      // see-through only while the pointer is over the head at level 3 (paper 4.1), never just for being at level 3
      hairOpacity: level3 && footprint ? LEVEL3_HAIR_OPACITY : 1,
      highlightIds,
      footprint,
      pointer: h ? { x: h.x, y: h.y } : null,
      ink: stroke ? stroke.samples : [],
      eraserInk: stroke?.eraser ?? false,
      dragging: d && d.kind !== 'stroke' ? d.kind : null,
      message: this.lastMessage,
      canUndo: this.history.canUndo,
      canRedo: this.history.canRedo,
      fill: this.committed.fill?.on === true,
      mirror: this.mirrorPlane,
    };
  }
}

function sameFeedback(a: Feedback, b: Feedback): boolean {
  return (
    a.cursor === b.cursor &&
    a.level === b.level &&
    a.eraser === b.eraser &&
    a.hairOpacity === b.hairOpacity &&
    a.highlightIds.join() === b.highlightIds.join() &&
    a.footprint?.centre.join() === b.footprint?.centre.join() &&
    a.pointer?.x === b.pointer?.x &&
    a.pointer?.y === b.pointer?.y &&
    a.ink.length === b.ink.length &&
    a.dragging === b.dragging &&
    a.message === b.message &&
    a.canUndo === b.canUndo &&
    a.canRedo === b.canRedo &&
    a.fill === b.fill &&
    a.mirror === b.mirror
  );
}

/** Cheap sanity check of a tool's output: finite control points, ids unique. */
export function validStyle(s: Hairstyle): boolean {
  const ids = new Set<number>();
  for (const c of s.clusters) {
    if (ids.has(c.id) || c.points.length < 2) return false;
    ids.add(c.id);
    for (const p of c.points) if (!isFiniteVec(p)) return false;
    if (!(c.density >= 0 && c.density <= 1) || !(c.frizz >= 0 && c.frizz <= 1)) return false;
  }
  return true;
}

/** Replays a session log through a fresh engine. */
export function replay(
  log: SessionLog,
  scene: { surface: Surface; field: DistanceField },
  tools?: ToolRegistry,
): Engine {
  const engine = new Engine({
    surface: scene.surface,
    field: scene.field,
    camera: withViewport(log.camera, log.viewport.width, log.viewport.height),
    style: log.style,
    history: log.history,
    level: log.settings.level,
    eraser: log.settings.eraser,
    activeColour: log.settings.activeColour,
    followHead: log.settings.followHead,
    fill: log.settings.fill,
    mirror: log.settings.mirror,
    mirrorPlane: log.settings.mirrorPlane,
    tools,
  });
  for (const ev of log.events) engine.handle(ev);
  return engine;
}
