// The engine: input events in, a hairstyle out. A stroke flows one way: pointer samples -> stroke
// (level fixed at its start) -> targets (what lies under it) -> gesture -> the grammar's tool ->
// one pure step on the hairstyle -> history. The page and `hairsketch replay` feed the same events
// into this same code, so a recorded session log rebuilds the same hairstyle exactly. No DOM here.
import type { Colour, Hairstyle } from './hair/hairstyle.ts';
import { emptyHairstyle } from './hair/hairstyle.ts';
import { DEFAULT_COLOUR } from './hair/cluster.ts';
import { validStyle } from './hair/cluster-schema.ts';
import type { Camera } from './view/camera.ts';
import { pan, TRACKBALL_VERSION, type TrackballVersion, trackball, withViewport, zoom } from './view/camera.ts';
import type { Surface } from './surface/surface.ts';
import type { DistanceField } from './surface/distance-field.ts';
import type { Sample, Stroke } from './sketch/sample.ts';
import { levelIsFixed, levelOf, type Level } from './sketch/pressure.ts';
import { chooseRow, grammarOf, type GrammarRow, type PenEnd } from './sketch/grammar.ts';
import {
  type Gesture,
  RECOGNIZER_VERSION,
  type RecognizerVersion,
  recognize as recognizeGesture,
} from './sketch/gestures/recognize.ts';
import { TapTracker } from './sketch/double-tap.ts';
import { PICKING_VERSION, type PickingVersion, Targets } from './sketch/targets.ts';
import { FillCache } from './strands/fill-cache.ts';
import type { FillGroup } from './strands/fill.ts';
import { hiddenWheel, type WheelState } from './sketch/colour-wheel.ts';
import { TOOLS } from './tools/index.ts';
import type { CombSettings, CursorKind, Tool, ToolContext, ToolResult } from './tools/tool.ts';
import { History } from './history.ts';
import type { CommandInput, KeyInput, PointerInput, SessionEvent, SessionLog, SurfaceInput } from './io/session.ts';
import { SessionLogError } from './io/session.ts';
import { type EmbeddedMesh, embeddedMeshJson, readMesh } from './io/project.ts';
import { framingCamera, meshScene, type Scene } from './io/project-surface.ts';
import { DEFAULT_FILL } from './hair/hairstyle.ts';
import { MIRROR_VERSION, type MirrorPlane, type MirrorVersion, mirrorEffect } from './hair/mirror.ts';
import { computeFeedback, type Feedback, sameFeedback, wheelAfter } from './engine/feedback.ts';
import { keyAction, type EngineAction } from './engine/keys.ts';
import { liveRow, previewDue } from './engine/live.ts';
import { SessionRecorder } from './engine/recorder.ts';
import { exactExp } from './math/exact.ts';

/**
 * How a loaded mesh's distance field is computed: 1 with Math.acos and Math.cbrt (whose last bit
 * differs between Chromium and Node), 2 with math/exact.ts, so a page log on a loaded mesh replays
 * in Node byte for byte. Default heads keep their field either way (it is cached, and the same).
 */
export type MeshMathVersion = 1 | 2;
export const MESH_MATH_VERSION: MeshMathVersion = 2;

export type { CursorKind, Feedback };
export { LEVEL3_HAIR_OPACITY } from './engine/feedback.ts';

/** Strokes longer than this keep their first MAX_STROKE_SAMPLES samples (and say so). */
export const MAX_STROKE_SAMPLES = 20_000;
/** Wheel zoom: factor e^(deltaY * this). */
const WHEEL_ZOOM = 0.0015;
/** The zoom of one wheel event; from trackball version 3 the same bits in the page and in Node. */
const wheelFactor = (deltaY: number, version: TrackballVersion): number => {
  const x = Math.max(-500, Math.min(500, deltaY)) * WHEEL_ZOOM;
  return version >= 3 ? exactExp(x) : Math.exp(x);
};

export interface EngineOptions {
  readonly surface: Surface;
  readonly field: DistanceField;
  readonly camera: Camera;
  readonly style?: Hairstyle;
  readonly level?: Level;
  readonly eraser?: boolean;
  readonly activeColour?: Colour;
  /** The tools strokes can choose (the built-in list when absent). */
  readonly tools?: readonly Tool[];
  readonly recognize?: (stroke: Stroke) => Gesture;
  /** New curves take their depth from the head (issue 10); absent: the paper's depth only. */
  readonly followHead?: boolean;
  /** The comb moves hair in 3D with this falloff (issue 11); absent: the paper's comb. */
  readonly comb?: CombSettings;
  /** Cuts cut each strand where the stroke crosses it (issue 11); absent: the control curve only. */
  readonly strandCuts?: boolean;
  /** New hairstyles (the start one when no style is given, and 'new') have fill on. */
  readonly fill?: boolean;
  /** Mirror every stroke across this plane from the start. */
  readonly mirror?: MirrorPlane;
  /** Where the mirror plane goes when it is switched on (default: x = 0, the default head's). */
  readonly mirrorPlane?: MirrorPlane;
  /** Which gesture decision to read strokes with (default the newest); a replayed log names its own. */
  readonly recognizer?: RecognizerVersion;
  /** How strokes find what lies under them (default the newest); a replayed log names its own. */
  readonly picking?: PickingVersion;
  /** How view turns are computed (default the newest); a replayed log names its own. */
  readonly trackball?: TrackballVersion;
  /** What mirror carries to the other side (default the newest); a replayed log names its own. */
  readonly mirroring?: MirrorVersion;
  /** How a loaded mesh's distance field is computed (default the newest); a replayed log names its own. */
  readonly meshMath?: MeshMathVersion;
  /** Undo and redo steps to start with (an autosaved session); its present is the style. */
  readonly history?: { readonly past: readonly Hairstyle[]; readonly future: readonly Hairstyle[] };
  /** The mesh the style grows on when it is not the default head (recorded in the session log). */
  readonly embedded?: EmbeddedMesh;
}

interface StrokeDrag {
  readonly kind: 'stroke';
  readonly samples: Sample[];
  readonly eraser: boolean;
  /** What the stroke acts on, fixed when it starts: the hairstyle before it, its view, its start. */
  targets: Targets;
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
  readonly tool: string | null;
  /** The hairstyle changed (one undo step). */
  readonly changed: boolean;
  /** How many clusters the stroke added, changed or removed. */
  readonly clusters: number;
  readonly message: string | null;
}

const finite = (v: number): boolean => typeof v === 'number' && Number.isFinite(v);

export class Engine {
  /** The surface and its field; a 'surface' event (a mesh opened) replaces them. */
  surface: Surface;
  field: DistanceField;
  /** The mesh hair grows on now, when it is not the default head. */
  embedded: EmbeddedMesh | undefined;
  private builtScene: Scene | null = null;
  readonly tools: readonly Tool[];
  /** The stroke grammar of these tools. */
  readonly grammar: readonly GrammarRow[];
  private readonly byName: ReadonlyMap<string, Tool>;
  private readonly recognize: (stroke: Stroke) => Gesture;
  private readonly history: History<Hairstyle>;
  private readonly recorder: SessionRecorder;
  private readonly taps: TapTracker;
  private readonly listeners = new Set<() => void>();
  private readonly followHead: boolean;
  private comb: CombSettings | undefined;
  private readonly strandCuts: boolean;
  private readonly newFill: boolean;
  private mirrorPlane: MirrorPlane | null;
  private mirrorAt: MirrorPlane;
  private readonly picking: PickingVersion;
  /** Fill strands for picking (made on first use: only strokes far from clusters and head ask). */
  private fillCache: FillCache | null = null;
  private readonly fillOf = (style: Hairstyle): ReadonlyMap<number, FillGroup> =>
    (this.fillCache ??= new FillCache(this.surface.mesh, this.field)).update(style);
  private readonly turns: TrackballVersion;
  private readonly mirroring: MirrorVersion;
  /** How meshes loaded in this session get their distance field (the page builds it the same way). */
  readonly meshMath: MeshMathVersion;

  private cam: Camera;
  private readonly homeCamera: Camera;
  private stickyLevel: Level;
  private eraserMode: boolean;
  private colour: Colour;
  private drag: StrokeDrag | CameraDrag | null = null;
  private preview: Hairstyle | null = null;
  private hover: { x: number; y: number; pointerType: Sample['pointerType'] } | null = null;
  private wheel: WheelState = hiddenWheel;
  private fb: Feedback;
  private lastMessage: string | null = null;
  /** Increments on every change the page may need to draw. */
  version = 0;
  /** The outcome of the last finished stroke (tests and the status line read it). */
  lastStroke: StrokeOutcome | null = null;

  constructor(opts: EngineOptions) {
    this.surface = opts.surface;
    this.field = opts.field;
    this.embedded = opts.embedded;
    this.tools = opts.tools ?? TOOLS;
    this.grammar = grammarOf(this.tools);
    this.byName = new Map(this.tools.map((t) => [t.name, t]));
    const recognizer = opts.recognizer ?? RECOGNIZER_VERSION;
    this.recognize = opts.recognize ?? ((s) => recognizeGesture(s, recognizer));
    this.picking = opts.picking ?? PICKING_VERSION;
    this.turns = opts.trackball ?? TRACKBALL_VERSION;
    this.mirroring = opts.mirroring ?? MIRROR_VERSION;
    this.meshMath = opts.meshMath ?? MESH_MATH_VERSION;
    this.taps = new TapTracker(this.picking >= 2);
    this.cam = opts.camera;
    this.homeCamera = opts.camera;
    this.stickyLevel = opts.level ?? 3;
    this.eraserMode = opts.eraser ?? false;
    this.colour = opts.activeColour ?? DEFAULT_COLOUR;
    this.followHead = opts.followHead === true;
    this.comb = opts.comb ? { falloff: opts.comb.falloff } : undefined;
    this.strandCuts = opts.strandCuts === true;
    this.newFill = opts.fill === true;
    this.mirrorPlane = opts.mirror ?? null;
    this.mirrorAt = opts.mirror ?? opts.mirrorPlane ?? { axis: 'x', at: 0 };
    this.history = new History(opts.style ?? this.emptyStyle(emptyHairstyle()));
    if (opts.history)
      this.history.restore({ past: opts.history.past, present: this.history.present, future: opts.history.future });
    this.recorder = new SessionRecorder({
      camera: opts.camera,
      settings: {
        level: this.stickyLevel,
        eraser: this.eraserMode,
        activeColour: [...this.colour] as [number, number, number],
        ...(opts.followHead ? { followHead: true } : {}),
        ...(opts.comb ? { comb: { falloff: opts.comb.falloff } } : {}),
        ...(opts.strandCuts ? { strandCuts: true } : {}),
        ...(opts.fill ? { fill: true } : {}),
        ...(opts.mirror ? { mirror: { axis: opts.mirror.axis, at: opts.mirror.at } } : {}),
        ...(opts.mirrorPlane ? { mirrorPlane: { axis: opts.mirrorPlane.axis, at: opts.mirrorPlane.at } } : {}),
        recognizer,
        picking: this.picking,
        ...(this.turns !== 1 ? { trackball: this.turns } : {}),
        ...(this.mirroring !== 1 ? { mirroring: this.mirroring } : {}),
        ...(this.meshMath === 2 ? { meshMath: 2 as const } : {}),
      },
      style: opts.style,
      history: opts.history,
      ...(opts.embedded && opts.style?.surface.kind === 'mesh'
        ? { mesh: embeddedMeshJson(opts.embedded, opts.style.surface.name) }
        : {}),
    });
    this.fb = this.feedbackNow();
  }

  private emptyStyle(s: Hairstyle): Hairstyle {
    return this.newFill ? { ...s, fill: DEFAULT_FILL } : s;
  }

  /** The stroke's result with its effect mirrored too, when mirror is on. */
  private mirrored(pre: Hairstyle, out: Hairstyle): Hairstyle {
    return this.mirrorPlane && out !== pre ? mirrorEffect(pre, out, this.mirrorPlane, this.mirroring) : out;
  }

  /** Fill on or off for the committed hairstyle: an undo step of its own. */
  private toggleFill(on?: boolean): void {
    this.cancelDrag();
    const s = this.committed;
    const want = on ?? !(s.fill?.on === true);
    if ((s.fill?.on === true) === want) return;
    // the rest of the setting (fill version 2's) stays as it was
    this.history.push({ ...s, fill: { ...s.fill, on: want, density: s.fill?.density ?? DEFAULT_FILL.density } });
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
  /** The plane strokes are mirrored across while mirror is on (and where M puts it when off). */
  get mirrorChoice(): MirrorPlane {
    return this.mirrorAt;
  }
  get feedback(): Feedback {
    return this.fb;
  }
  get events(): readonly SessionEvent[] {
    return this.recorder.events;
  }
  get canUndo(): boolean {
    return this.history.canUndo;
  }
  get canRedo(): boolean {
    return this.history.canRedo;
  }
  /** Every undo and redo step with the present (autosave keeps them). */
  historySnapshot(): { past: readonly Hairstyle[]; present: Hairstyle; future: readonly Hairstyle[] } {
    return this.history.snapshot();
  }

  /** Called after every event that changed something visible. Returns an unsubscribe function. */
  subscribe(fn: () => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** The log of everything fed to this engine so far (replays to the same state). */
  sessionLog(): SessionLog {
    return this.recorder.log();
  }

  // ---- input ---------------------------------------------------------------------------------

  /** Undo one step (recorded like the page's button). */
  undo(t: number): void {
    this.handle({ type: 'command', name: 'undo', t });
  }
  /** Redo one step (recorded like the page's button). */
  redo(t: number): void {
    this.handle({ type: 'command', name: 'redo', t });
  }

  handle(ev: SessionEvent): void {
    this.recorder.record(ev);
    const before = { style: this.style, cam: this.cam, fb: this.fb };
    switch (ev.type) {
      case 'pointer':
        this.onPointer(ev);
        break;
      case 'key':
        this.onKey(ev);
        break;
      case 'wheel':
        if (finite(ev.deltaY)) this.cam = zoom(this.cam, wheelFactor(ev.deltaY, this.turns));
        break;
      case 'resize':
        this.cam = withViewport(this.cam, Math.round(ev.width), Math.round(ev.height));
        break;
      case 'command':
        this.onCommand(ev);
        break;
      case 'surface':
        this.onSurface(ev);
        break;
    }
    this.fb = this.feedbackNow();
    if (ev.type === 'pointer' && finite(ev.x) && finite(ev.y)) {
      this.wheel = wheelAfter(this.wheel, ev, this.fb);
      this.fb = { ...this.fb, wheel: this.wheel };
    }
    if (before.style !== this.style || before.cam !== this.cam || !sameFeedback(before.fb, this.fb)) {
      this.version++;
      for (const fn of this.listeners) fn();
    }
  }

  /** The page opened a mesh whose scene it already built: recorded as a 'surface' event. */
  loadMesh(mesh: EmbeddedMesh, scene: Scene, t: number): void {
    this.builtScene = scene;
    this.handle({ type: 'surface', mesh: embeddedMeshJson(mesh), t });
  }

  private onSurface(ev: SurfaceInput): void {
    const m = readMesh(ev.mesh);
    if (typeof m === 'string') throw new SessionLogError(`session log's mesh "${ev.mesh.name}": ${m}`);
    const scene = this.builtScene ?? meshScene(m.mesh, this.meshMath === 2);
    this.builtScene = null;
    this.cancelDrag();
    this.surface = scene.surface;
    this.field = scene.field;
    this.embedded = m;
    // a new hairstyle on the new mesh: undo never brings back hair grown on another surface
    this.history.restore({
      past: [],
      present: this.emptyStyle(emptyHairstyle({ kind: 'mesh', name: m.name, hash: ev.mesh.hash })),
      future: [],
    });
    this.cam = framingCamera(scene.mesh, this.cam);
  }

  private act(a: EngineAction): void {
    switch (a.kind) {
      case 'undo':
        this.cancelDrag();
        this.lastMessage = this.history.undo() ? null : 'nothing to undo';
        break;
      case 'redo':
        this.cancelDrag();
        this.lastMessage = this.history.redo() ? null : 'nothing to redo';
        break;
      case 'level':
        this.stickyLevel = a.level;
        break;
      case 'eraser':
        this.eraserMode = !this.eraserMode;
        break;
      case 'cancel':
        this.cancelDrag();
        break;
      case 'home':
        // back to the view the session started with (the front view on a new page)
        if (this.drag?.kind !== 'stroke') this.drag = null;
        this.cam = withViewport(this.homeCamera, this.cam.width, this.cam.height);
        break;
      case 'fill':
        this.toggleFill();
        break;
      case 'mirror':
        this.mirrorPlane = this.mirrorPlane ? null : this.mirrorAt;
        break;
    }
  }

  private onCommand(ev: CommandInput): void {
    switch (ev.name) {
      case 'undo':
      case 'redo':
        this.act({ kind: ev.name });
        break;
      case 'new':
        this.cancelDrag();
        this.history.push(this.emptyStyle(emptyHairstyle(this.committed.surface)));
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
      case 'comb':
        // the 3D comb with this falloff for the strokes that follow (not an undo step: a setting)
        if (ev.falloff !== undefined) this.comb = { falloff: ev.falloff };
        break;
    }
  }

  private onKey(ev: KeyInput): void {
    const a = keyAction(ev);
    if (a) this.act(a);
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
          d.kind === 'rotate'
            ? trackball(this.cam, d.x, d.y, ev.x, ev.y, this.turns)
            : pan(this.cam, ev.x - d.x, ev.y - d.y);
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
    const level = levelOf([first], this.stickyLevel);
    this.drag = {
      kind: 'stroke',
      samples: [first],
      eraser,
      targets: new Targets(this.committed, this.cam, this.surface, ev.x, ev.y, level, this.picking, this.fillOf),
      level,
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
      const level = levelOf(d.samples, this.stickyLevel);
      // the targets follow the level until it is fixed (the start facts do not depend on it)
      if (level !== d.level) d.targets = retarget(d.targets, level);
      d.level = level;
      d.levelFixed = levelIsFixed(d.samples);
    }
  }

  private strokeOf(d: StrokeDrag): Stroke {
    return { samples: d.samples, eraser: d.eraser, level: d.level };
  }

  /** A tool works in the view the stroke was started in. */
  private ctx(targets: Targets): ToolContext {
    return {
      camera: targets.camera,
      surface: this.surface,
      field: this.field,
      activeColour: this.colour,
      ...(this.followHead ? { followHead: true } : {}),
      ...(this.comb ? { comb: this.comb } : {}),
      ...(this.strandCuts ? { strandCuts: true } : {}),
    };
  }

  private livePreview(d: StrokeDrag): void {
    if (!this.tools.some((t) => t.live) || !previewDue(d.samples.length)) return;
    const end: PenEnd = d.eraser ? 'eraser' : 'tip';
    const row = liveRow(this.grammar, (n) => this.byName.get(n)?.live === true, end, d.level, d.targets.under);
    if (!row) {
      this.preview = null;
      return;
    }
    const out = this.run(this.byName.get(row.tool)!, this.strokeOf(d), d.targets);
    this.preview = out.style === d.targets.style ? null : this.mirrored(d.targets.style, out.style);
  }

  /** One tool's step, checked: a tool that fails or makes an invalid hairstyle changes nothing. */
  private run(tool: Tool, stroke: Stroke, targets: Targets): ToolResult {
    const style = targets.style;
    try {
      const out = tool.apply(style, stroke, targets, this.ctx(targets));
      if (out.style !== style && !validStyle(out.style))
        return { style, message: `${tool.name}: produced an invalid hairstyle; nothing changed` };
      return out;
    } catch (e) {
      return { style, message: `${tool.name} failed: ${(e as Error).message}` };
    }
  }

  private finishStroke(d: StrokeDrag): void {
    this.drag = null;
    this.preview = null;
    const stroke = this.strokeOf(d);
    const end: PenEnd = d.eraser ? 'eraser' : 'tip';
    const gesture = this.recognize(stroke);
    const doubleTap = this.taps.next(gesture, stroke);
    const row = chooseRow({ gesture, end, level: d.level, under: d.targets.under, doubleTap }, this.grammar);
    let message: string | null = null;
    let changed = false;
    let clusters = 0;
    if (!row) {
      if (gesture !== 'tap') message = `a ${end} ${gesture} stroke at level ${d.level} does nothing here`;
    } else {
      const out = this.run(this.byName.get(row.tool)!, stroke, d.targets);
      if (out.colour) this.colour = out.colour;
      message = out.message ?? null;
      const style = this.mirrored(d.targets.style, out.style);
      changed = this.history.push(style);
      if (changed) clusters = clustersChanged(d.targets.style, style);
    }
    if (d.truncated)
      message = `the stroke was longer than ${MAX_STROKE_SAMPLES} samples; the rest was ignored${message ? `; ${message}` : ''}`;
    this.lastMessage = message;
    this.lastStroke = { gesture, level: d.level, tool: row?.tool ?? null, changed, clusters, message };
  }

  // ---- feedback ------------------------------------------------------------------------------

  private feedbackNow(): Feedback {
    const d = this.drag;
    return computeFeedback({
      stroke: d && d.kind === 'stroke' ? d : null,
      dragging: d && d.kind !== 'stroke' ? d.kind : null,
      hover: this.hover,
      level: this.stickyLevel,
      eraser: this.eraserMode,
      targetsAt: (x, y, level) =>
        new Targets(this.committed, this.cam, this.surface, x, y, level, this.picking, this.fillOf),
      cursorFor: (targets, eraser) => this.cursorFor(targets, eraser),
      wheel: this.wheel,
      message: this.lastMessage,
      canUndo: this.history.canUndo,
      canRedo: this.history.canRedo,
      fill: this.committed.fill?.on === true,
      mirror: this.mirrorPlane,
      comb: this.comb?.falloff ?? null,
    });
  }

  /** The cursor of the tool a drawn (smooth) stroke starting on these targets would choose. */
  private cursorFor(targets: Targets, eraser: boolean): CursorKind {
    const facts = {
      gesture: 'smooth' as const,
      end: eraser ? ('eraser' as const) : ('tip' as const),
      level: targets.level,
      under: targets.under,
      doubleTap: false,
    };
    const row = chooseRow(facts, this.grammar);
    const tool = row ? this.byName.get(row.tool) : undefined;
    if (!tool) return 'default';
    return typeof tool.cursor === 'function' ? tool.cursor(targets) : tool.cursor;
  }
}

/** The same targets at another level (the start facts already found are kept). */
function retarget(t: Targets, level: Level): Targets {
  return new Targets(t.style, t.camera, t.model, t.x, t.y, level, t.picking, t.fill);
}

/** How many clusters differ between two hairstyles (added, changed or removed). */
function clustersChanged(a: Hairstyle, b: Hairstyle): number {
  const before = new Map(a.clusters.map((c) => [c.id, c]));
  let n = 0;
  for (const c of b.clusters) {
    if (before.get(c.id) !== c) n++;
    before.delete(c.id);
  }
  return n + before.size;
}

/** Replays a session log through a fresh engine. */
export function replay(
  log: SessionLog,
  scene: { surface: Surface; field: DistanceField; embedded?: EmbeddedMesh },
  tools?: readonly Tool[],
): Engine {
  const engine = new Engine({
    surface: scene.surface,
    field: scene.field,
    camera: withViewport(log.camera, log.viewport.width, log.viewport.height),
    style: log.style,
    embedded: scene.embedded,
    history: log.history,
    level: log.settings.level,
    eraser: log.settings.eraser,
    activeColour: log.settings.activeColour,
    followHead: log.settings.followHead,
    comb: log.settings.comb,
    strandCuts: log.settings.strandCuts,
    fill: log.settings.fill,
    mirror: log.settings.mirror,
    mirrorPlane: log.settings.mirrorPlane,
    recognizer: log.settings.recognizer ?? 1,
    picking: log.settings.picking ?? 1,
    trackball: log.settings.trackball ?? 1,
    mirroring: log.settings.mirroring ?? 1,
    meshMath: log.settings.meshMath ?? 1,
    tools,
  });
  for (const ev of log.events) engine.handle(ev);
  return engine;
}
