// The engine: session events in, a hairstyle out, one way. A pointer stroke goes through the stroke
// controller (samples, level, targets, gesture, the grammar's row), one tool's sandboxed step
// (mirrored with mirror on, engine/tool-runner.ts) and the history; view drags through the camera
// controller; keys and buttons through the command table onto the session's state; an opened
// mesh through the surface part. The page and `hairsketch replay` feed the same events, so a
// recorded session log rebuilds the same hairstyle exactly. What the session was made with is
// its profile (profile/profile.ts), resolved once here from the settings it was started with.
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import { type EmbeddedMesh, embeddedMeshJson } from '../formats/project.ts';
import type { CommandInput, PointerInput, SessionEvent, SessionLog } from '../formats/session-log.ts';
import { type Profile, profileOf, type SessionSettings } from '../profile/profile.ts';
import type { FillPoolMaker, HairScene } from '../scene/hair-scene.ts';
import { type BuiltSurface, framingCamera } from '../surface/built-surface.ts';
import type { Camera } from '../view/camera.ts';
import { hiddenWheel, type WheelState } from '../sketch/colour-wheel.ts';
import { grammarOf, type GrammarRow } from '../sketch/grammar.ts';
import { type Gesture, recognize } from '../sketch/gestures/recognize.ts';
import type { Stroke } from '../sketch/sample.ts';
import { dragAfterTapEnds, SequenceTracker } from '../sketch/sequences.ts';
import type { Targets } from '../sketch/targets.ts';
import { toolsOf } from '../tools/index.ts';
import type { CursorKind, Tool } from '../tools/tool.ts';
import { CameraController } from './camera-controller.ts';
import { commandNamed, engineKey } from './commands.ts';
import { computeFeedback, cursorOf, type Feedback, sameFeedback, wheelAfter } from './feedback.ts';
import { SessionRecorder } from './recorder.ts';
import { SessionState } from './session-state.ts';
import { StrokeController } from './stroke-controller.ts';
import { SurfacePart } from './surface-part.ts';
import { type SessionContext, type StrokeOutcome, ToolRunner } from './tool-runner.ts';

export type { CursorKind, Feedback, StrokeOutcome, Targets };

export interface EngineOptions extends Omit<BuiltSurface, 'mesh'> {
  readonly mesh?: BuiltSurface['mesh']; // as the surface holds it (absent: the surface's own)
  readonly camera: Camera;
  readonly settings: SessionSettings; // how the session starts and what it is made with (its log writes them verbatim)
  readonly style?: Hairstyle;
  readonly history?: { readonly past: readonly Hairstyle[]; readonly future: readonly Hairstyle[] }; // an autosaved session's undo steps
  readonly embedded?: EmbeddedMesh; // the mesh the style grows on when it is not a built-in head
  readonly customTools?: readonly Tool[]; // in place of the profile's (a test registering its own)
  readonly recognize?: (stroke: Stroke) => Gesture; // in place of the profile's (tests)
  readonly fillPool?: FillPoolMaker; // how to start a worker for full fill builds (the page)
}

const finite = (v: number): boolean => typeof v === 'number' && Number.isFinite(v);

export class Engine {
  readonly profile: Profile;
  readonly tools: readonly Tool[];
  readonly grammar: readonly GrammarRow[];
  /** The hairstyle and its history, the chosen level, pen end, colour, mirror and comb. */
  readonly state: SessionState;
  private readonly recorder: SessionRecorder;
  private readonly view: CameraController;
  private readonly strokes: StrokeController;
  private readonly run: ToolRunner;
  private readonly ground: SurfacePart;
  private readonly listeners = new Set<() => void>();
  private hover: { x: number; y: number; pointerType: PointerInput['pointerType'] } | null = null;
  private wheel: WheelState = hiddenWheel;
  private fb: Feedback;
  /** Increments on every change the page may need to draw. */
  version = 0;

  constructor(opts: EngineOptions) {
    this.profile = profileOf(opts.settings);
    this.tools = opts.customTools ?? toolsOf(this.profile.toolCount);
    this.grammar = grammarOf(this.tools);
    const built = { surface: opts.surface, field: opts.field, mesh: opts.mesh ?? opts.surface.mesh };
    this.ground = new SurfacePart(built, opts.embedded, opts.fillPool, this.profile.exactMeshMath);
    this.view = new CameraController(opts.camera, this.profile);
    const rules = this.profile.recognizer;
    this.strokes = new StrokeController({
      grammar: this.grammar,
      recognize: opts.recognize ?? ((stroke) => recognize(stroke, rules)),
      sequences: new SequenceTracker(this.profile.tapThenDrag ? dragAfterTapEnds(this.grammar) : new Set()),
      picking: this.profile,
      fillOf: (style) => this.ground.hair.fill(style),
    });
    this.run = new ToolRunner(this.tools, this.grammar, this.profile);
    const host = { cancel: () => this.cancel(), home: () => this.view.goHome(), mesh: () => this.mesh };
    const say = (message: string | null): string | null => (this.run.message = message);
    this.state = new SessionState(opts, this.profile, { ...host, say });
    this.recorder = new SessionRecorder(opts);
    this.fb = this.feedbackNow();
  }

  /** The hairstyle to show: the committed one, or the live preview while a live tool draws. */
  get style(): Hairstyle {
    return this.run.preview ?? this.state.committed;
  }
  get committed(): Hairstyle {
    return this.state.committed;
  }
  get camera(): Camera {
    return this.view.camera;
  }
  get activeColour(): Colour {
    return this.state.colour;
  }
  get feedback(): Feedback {
    return this.fb;
  }
  get lastStroke(): StrokeOutcome | null {
    return this.run.last;
  }
  get surface(): BuiltSurface['surface'] {
    return this.ground.built.surface;
  }
  get field(): BuiltSurface['field'] {
    return this.ground.built.field;
  }
  get mesh(): BuiltSurface['mesh'] {
    return this.ground.built.mesh;
  }
  /** The mesh hair grows on now, when it is not a built-in head. */
  get embedded(): EmbeddedMesh | undefined {
    return this.ground.embedded;
  }
  /** Strands and fill of the hairstyles on this surface, for picking, drawing and export. */
  get hair(): HairScene {
    return this.ground.hair;
  }
  /** Every undo and redo step with the present (autosave keeps them). */
  historySnapshot(): { past: readonly Hairstyle[]; present: Hairstyle; future: readonly Hairstyle[] } {
    return this.state.history.snapshot();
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

  /** The page opened a mesh whose surface it already built: recorded as a 'surface' event. */
  loadMesh(mesh: EmbeddedMesh, built: BuiltSurface, t: number): void {
    this.ground.expect(built);
    this.handle({ type: 'surface', mesh: embeddedMeshJson(mesh), t });
  }

  handle(ev: SessionEvent): void {
    this.recorder.record(ev);
    const before = { style: this.style, cam: this.camera, fb: this.fb };
    if (ev.type === 'pointer') this.onPointer(ev);
    else if (ev.type === 'key') {
      const k = engineKey(ev);
      if (k) this.perform(k.command.name, k.binding.args ?? {});
    } else if (ev.type === 'command') this.perform(ev.name, ev);
    else if (ev.type === 'wheel') {
      if (finite(ev.deltaY)) this.view.wheel(ev.deltaY);
    } else if (ev.type === 'resize') this.view.resize(ev.width, ev.height);
    else if (ev.type === 'surface') {
      this.cancel();
      // a new hairstyle on the new mesh: undo never brings back hair grown on another surface
      this.state.history.restore({ past: [], present: this.state.bald(this.ground.open(ev)), future: [] });
      this.view.frame(framingCamera(this.mesh, this.view.camera));
    }
    this.fb = this.feedbackNow();
    if (ev.type === 'pointer' && finite(ev.x) && finite(ev.y)) {
      this.wheel = wheelAfter(this.wheel, ev, this.fb);
      this.fb = { ...this.fb, wheel: this.wheel };
    }
    if (before.style !== this.style || before.cam !== this.camera || !sameFeedback(before.fb, this.fb)) {
      this.version++;
      for (const fn of this.listeners) fn();
    }
  }

  private perform(name: string, args: Partial<CommandInput>): void {
    commandNamed(name)?.perform?.(this.state, args);
  }

  /** Drops the stroke being drawn (and a view drag in progress). */
  private cancel(): void {
    this.strokes.cancel();
    this.view.endDrag();
    this.run.preview = null;
  }

  private onPointer(ev: PointerInput): void {
    const pos = finite(ev.x) && finite(ev.y);
    if (ev.phase !== 'up' && ev.phase !== 'cancel')
      this.hover = pos ? { x: ev.x, y: ev.y, pointerType: ev.pointerType } : null;
    if (ev.phase === 'down') this.onDown(ev);
    else if (ev.phase === 'cancel') {
      // a cancelled pointer (or one that left the view) neither draws nor hovers any more
      this.hover = null;
      this.cancel();
    } else if (this.view.dragging) {
      this.view.dragTo(pos ? ev.x : null, pos ? ev.y : null);
      if (ev.phase === 'up') this.view.endDrag();
    } else if (this.strokes.drag) {
      if (pos) this.strokes.add(this.camera, ev, this.state.level);
      const plane = this.state.mirror;
      if (ev.phase !== 'up') this.run.live(this.strokes.drag, this.strokes.stroke()!, this.session(), plane);
      else {
        const push = (s: Hairstyle): boolean => this.state.history.push(s);
        const colour = this.run.finish(this.strokes.finish()!, this.session(), plane, push);
        if (colour) this.state.colour = colour;
      }
    }
  }

  private onDown(ev: PointerInput): void {
    // a second button pressed during a stroke (or a drag) does not start anything new
    if (this.strokes.drag || this.view.dragging || !(finite(ev.x) && finite(ev.y))) return;
    const barrel = ev.barrel || (ev.buttons & 2) !== 0;
    if ((ev.buttons & 4) !== 0 || barrel) this.view.startDrag(barrel && !ev.shift ? 'rotate' : 'pan', ev.x, ev.y);
    else {
      const eraser = ev.eraser || (ev.buttons & 32) !== 0 || this.state.eraser || ev.alt === true;
      this.strokes.start(this.committed, this.camera, this.surface, ev, eraser, this.state.level);
      this.run.message = null;
    }
  }

  /** What a tool reads of the session now (the colour new clusters take, the comb's falloff). */
  private session(): SessionContext {
    const comb = this.state.comb;
    return { surface: this.surface, field: this.field, activeColour: this.state.colour, ...(comb ? { comb } : {}) };
  }

  private feedbackNow(): Feedback {
    const s = this.state;
    return computeFeedback({
      stroke: this.strokes.drag,
      dragging: this.view.dragging,
      hover: this.hover,
      level: s.level,
      eraser: s.eraser,
      targetsAt: (x, y, level) => this.strokes.targetsAt(this.committed, this.camera, this.surface, x, y, level),
      cursorFor: (targets, eraser) => cursorOf(this.grammar, this.tools, targets, eraser),
      wheel: this.wheel,
      message: this.run.message,
      canUndo: s.history.canUndo,
      canRedo: s.history.canRedo,
      fill: this.committed.fill?.on === true,
      fillFade: s.fillFade,
      mirror: s.mirror,
      comb: s.combFalloff,
    });
  }
}
