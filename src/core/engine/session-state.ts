// What a session holds besides the view and the stroke being drawn: the hairstyle with its undo
// history, the level and pen end chosen for mouse and touch, the colour new clusters take, the
// mirror plane, the comb's falloff. The command table acts on it (engine/commands.ts).
import type { Colour, Hairstyle } from '../hair/hairstyle.ts';
import { DEFAULT_FILL, emptyHairstyle } from '../hair/hairstyle.ts';
import type { MirrorPlane } from '../hair/mirror.ts';
import { fillFadeOf, fillShapingOf, fillWithFade, type Profile, type SessionSettings } from '../profile/profile.ts';
import type { Level } from '../sketch/pressure.ts';
import type { TriMesh } from '../surface/mesh.ts';
import type { CommandTarget } from './commands.ts';
import { History } from './history.ts';

/** What commands reach beyond the session's state: the stroke being drawn, the view, the surface. */
export interface SessionHost {
  /** Drops the stroke or view drag in progress. */
  cancel(): void;
  home(): void;
  /** Shows a message in the status line (null: none). */
  say(message: string | null): void;
  mesh(): TriMesh;
}

export class SessionState implements CommandTarget {
  readonly history: History<Hairstyle>;
  level: Level;
  eraser: boolean;
  colour: Colour;
  /** The plane strokes are mirrored across while mirror is on, or null. */
  mirror: MirrorPlane | null;
  /** Where mirror goes when it is switched on. */
  mirrorChoice: MirrorPlane;
  comb: { readonly falloff: number } | null;

  constructor(
    start: {
      readonly settings: SessionSettings;
      readonly style?: Hairstyle;
      readonly history?: { readonly past: readonly Hairstyle[]; readonly future: readonly Hairstyle[] };
    },
    private readonly profile: Profile,
    private readonly host: SessionHost,
  ) {
    const { settings: s, style, history } = start;
    this.level = s.level;
    this.eraser = s.eraser;
    this.colour = s.activeColour;
    this.comb = profile.comb;
    this.mirror = s.mirror ?? null;
    this.mirrorChoice = s.mirror ?? s.mirrorPlane ?? { axis: 'x', at: 0 };
    this.history = new History(style ?? this.bald(emptyHairstyle()));
    if (history) this.history.restore({ ...history, present: this.history.present });
  }

  /** A bald hairstyle as new ones start in this session (with fill on where its settings say). */
  bald(s: Hairstyle): Hairstyle {
    return this.profile.newFill ? { ...s, fill: this.profile.newFill } : s;
  }

  get committed(): Hairstyle {
    return this.history.present;
  }
  get combFalloff(): number | null {
    return this.comb?.falloff ?? null;
  }
  get mesh(): TriMesh {
    return this.host.mesh();
  }
  get onBuiltInHead(): boolean {
    return this.committed.surface.kind !== 'mesh';
  }

  undo(): void {
    this.host.cancel();
    this.host.say(this.history.undo() ? null : 'nothing to undo');
  }
  redo(): void {
    this.host.cancel();
    this.host.say(this.history.redo() ? null : 'nothing to redo');
  }
  newStyle(): void {
    this.host.cancel();
    this.history.push(this.bald(emptyHairstyle(this.committed.surface)));
  }
  setLevel(level: Level): void {
    this.level = level;
  }
  setEraser(on?: boolean): void {
    this.eraser = on ?? !this.eraser;
  }
  setColour(colour: Colour): void {
    this.colour = colour;
  }
  /** Fill on or off for the committed hairstyle: an undo step of its own. */
  setFill(on?: boolean): void {
    this.host.cancel();
    const s = this.committed;
    const want = on ?? !(s.fill?.on === true);
    if ((s.fill?.on === true) === want) return;
    // the rest of the setting (fill version 2's reach and fade) stays as it was
    this.history.push({ ...s, fill: { ...s.fill, on: want, density: s.fill?.density ?? DEFAULT_FILL.density } });
  }
  /** The fill's fade: an undo step of its own (a first-shaping fill becomes version 2's, which fades). */
  setFillFade(fade: number): void {
    this.host.cancel();
    const s = this.committed;
    if (fillShapingOf(s.fill) === 'head-space' && fillFadeOf(s.fill) === fade) return;
    this.history.push({ ...s, fill: fillWithFade(s.fill, fade) });
  }
  get fillFade(): number | null {
    return fillFadeOf(this.committed.fill);
  }
  setMirror(on?: boolean, plane?: MirrorPlane): void {
    if (plane) this.mirrorChoice = plane;
    this.mirror = (on ?? !this.mirror) ? this.mirrorChoice : null;
  }
  setComb(falloff: number): void {
    this.comb = { falloff };
  }
  cancelStroke(): void {
    this.host.cancel();
  }
  home(): void {
    this.host.home();
  }
}
