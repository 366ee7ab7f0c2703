// The commands: undo, redo, a new hairstyle, the level, the pen end, a colour, fill and its fade, mirror and
// its axis, the comb's falloff, dropping a stroke, the front view and the help, each beside its
// keys, its label and what it does (as a tool carries its triggers beside its effect). The help
// overlay lists keys from this table alone; the toolbar takes its labels from it.
//
// A key reaches the engine one of two ways, and the session log records it so: an engine key is
// recorded as the key press itself and performed on replay; a page key becomes the command event
// the table makes for it from what the engine holds (the next mirror axis, the next falloff), so
// the log replays it without knowing how the page chose.
import type { Colour } from '../hair/hairstyle.ts';
import { type MirrorPlane, nextAxis, planeAlong } from '../hair/mirror.ts';
import type { CommandInput } from '../formats/session-log.ts';
import type { Level } from '../sketch/pressure.ts';
import type { TriMesh } from '../surface/mesh.ts';

/** What commands act on: the engine, as the command table sees it. */
export interface CommandTarget {
  undo(): void;
  redo(): void;
  newStyle(): void;
  setLevel(level: Level): void;
  setEraser(on?: boolean): void;
  setColour(colour: Colour): void;
  setFill(on?: boolean): void;
  /** The fill fades out over this many cm beyond the outermost clusters (fill version 2). */
  setFillFade(fade: number): void;
  setMirror(on?: boolean, plane?: MirrorPlane): void;
  setComb(falloff: number): void;
  cancelStroke(): void;
  home(): void;
  /** Where mirror goes when switched on. */
  readonly mirrorChoice: MirrorPlane;
  /** The comb's falloff now, or null for the paper's comb. */
  readonly combFalloff: number | null;
  /** The committed fill's fade (cm), or null where its fill does not fade (off, or the first fill). */
  readonly fillFade: number | null;
  /** The mesh hair grows on, and whether it is a built-in head (its mid-plane is x = 0 exactly). */
  readonly mesh: TriMesh;
  readonly onBuiltInHead: boolean;
}

export interface KeyPress {
  readonly key: string;
  readonly ctrl: boolean;
  readonly shift: boolean;
  readonly alt: boolean;
}

export interface KeyBinding {
  /** KeyboardEvent.key, lower case for letters. */
  readonly key: string;
  readonly ctrl: boolean;
  /** When set, Shift must be held (true) or not (false); otherwise either. */
  readonly shift?: boolean;
  /** As the help overlay shows it. */
  readonly label: string;
  /** What a key press means, when the command takes an argument (the level of keys 1, 2 and 3). */
  readonly args?: Partial<CommandInput>;
}

export interface Command {
  readonly name: string;
  /** The command's words in the help. */
  readonly says: string;
  /** Its button's label and tooltip, where the toolbar has one. */
  readonly button?: { readonly label: string; readonly title: string };
  readonly keys: readonly KeyBinding[];
  /**
   * 'engine': its keys are recorded as key presses and performed by the engine. 'page': its keys
   * become the command event `event` makes (recorded as that event). 'help': the page's own.
   */
  readonly via: 'engine' | 'page' | 'help';
  /** The command's effect, for a command event (or an engine key, with the binding's args). */
  readonly perform?: (e: CommandTarget, ev: Partial<CommandInput>) => void;
  /** For a page key: the command event to record (without its time). */
  readonly event?: (e: CommandTarget) => Omit<CommandInput, 't'>;
}

/** The 3D comb's falloffs, in the order key C steps through them. */
export const COMB_FALLOFFS: readonly { readonly falloff: number; readonly name: string }[] = [
  { falloff: 0, name: 'even' },
  { falloff: 0.5, name: 'tips more' },
  { falloff: 1, name: 'tips only' },
];

/** The falloff after `current` in COMB_FALLOFFS (the paper's comb, undefined, steps to the first). */
export function nextCombFalloff(current: number | undefined): number {
  if (current === undefined) return COMB_FALLOFFS[0]!.falloff;
  let at = 0;
  for (let i = 1; i < COMB_FALLOFFS.length; i++)
    if (Math.abs(COMB_FALLOFFS[i]!.falloff - current) < Math.abs(COMB_FALLOFFS[at]!.falloff - current)) at = i;
  return COMB_FALLOFFS[(at + 1) % COMB_FALLOFFS.length]!.falloff;
}

/** The fill's fades (cm), in the order Shift+F steps through them: 0 keeps fill full to its reach. */
export const FILL_FADES: readonly number[] = [3, 6, 0, 1.5];

/** The fade after `current` in FILL_FADES (none yet, or one not in the list: the first). */
export function nextFillFade(current: number | null): number {
  const at = current === null ? -1 : FILL_FADES.indexOf(current);
  return FILL_FADES[(at + 1) % FILL_FADES.length]!;
}

/** A fade as the page shows it. */
export const fillFadeName = (fade: number): string => (fade === 0 ? 'no fade' : `fade ${fade} cm`);

/** A falloff's name as the page shows it. */
export function combFalloffName(falloff: number): string {
  return COMB_FALLOFFS.find((c) => c.falloff === falloff)?.name ?? `falloff ${falloff}`;
}

const LEVEL_SAYS = 'choose the level for mouse, touch and pens without pressure';

export const COMMANDS: readonly Command[] = [
  {
    name: 'level',
    says: LEVEL_SAYS,
    button: { label: '1', title: 'Level for mouse and touch' },
    via: 'engine',
    keys: ([1, 2, 3] as const).map((level) => ({ key: `${level}`, ctrl: false, label: `${level}`, args: { level } })),
    perform: (e, ev) => {
      if (ev.level) e.setLevel(ev.level);
    },
  },
  {
    name: 'eraser',
    says: 'the eraser end for mouse and touch on/off (or hold Alt)',
    button: { label: 'Eraser', title: 'Eraser end for mouse and touch (E, or hold Alt)' },
    via: 'engine',
    keys: [{ key: 'e', ctrl: false, label: 'E' }],
    perform: (e, ev) => e.setEraser(ev.on),
  },
  {
    name: 'fill',
    says: 'fill between the clusters on/off',
    button: { label: 'Fill', title: 'Fill between the clusters on/off (F)' },
    via: 'engine',
    keys: [{ key: 'f', ctrl: false, label: 'F' }],
    perform: (e, ev) => e.setFill(ev.on),
  },
  {
    name: 'fill fade',
    says: 'how far fill fades out beyond the outermost clusters: 3 cm, 6 cm, none, 1.5 cm',
    button: { label: 'Fade', title: 'How far fill fades out beyond the outermost clusters (Shift+F)' },
    via: 'page',
    keys: [{ key: 'f', ctrl: false, shift: true, label: 'Shift+F' }],
    event: (e) => ({ type: 'command', name: 'fill fade', fade: nextFillFade(e.fillFade) }),
    // an undo step: the fade is saved with the hairstyle
    perform: (e, ev) => {
      if (ev.fade !== undefined) e.setFillFade(ev.fade);
    },
  },
  {
    name: 'mirror',
    says: "mirror strokes across the head's middle on/off",
    button: { label: 'Mirror', title: "Mirror every stroke across the head's mid-plane on/off (M)" },
    via: 'engine',
    keys: [{ key: 'm', ctrl: false, label: 'M' }],
    perform: (e, ev) => e.setMirror(ev.on, ev.axis && ev.at !== undefined ? { axis: ev.axis, at: ev.at } : undefined),
  },
  {
    name: 'mirror axis',
    says: 'mirror across the next axis (x, y, z)',
    button: { label: 'x', title: 'Mirror across the next axis (Shift+M)' },
    via: 'page',
    keys: [{ key: 'm', ctrl: false, shift: true, label: 'Shift+M' }],
    // through the middle of the head (x = 0 on a built-in head), switching mirror on
    event: (e) => {
      const plane = planeAlong(nextAxis(e.mirrorChoice.axis), e.mesh, e.onBuiltInHead);
      return { type: 'command', name: 'mirror', on: true, axis: plane.axis, at: plane.at };
    },
  },
  {
    name: 'comb',
    says: "the comb's falloff: even, tips more, tips only",
    button: { label: 'Comb', title: "The comb's falloff: even, tips more, tips only (C)" },
    via: 'page',
    keys: [{ key: 'c', ctrl: false, shift: false, label: 'C' }],
    event: (e) => ({ type: 'command', name: 'comb', falloff: nextCombFalloff(e.combFalloff ?? undefined) }),
    // the 3D comb with this falloff for the strokes that follow (not an undo step: a setting)
    perform: (e, ev) => {
      if (ev.falloff !== undefined) e.setComb(ev.falloff);
    },
  },
  {
    name: 'undo',
    says: 'undo',
    button: { label: 'Undo', title: 'Undo (Ctrl+Z)' },
    via: 'engine',
    keys: [{ key: 'z', ctrl: true, shift: false, label: 'Ctrl+Z' }],
    perform: (e) => e.undo(),
  },
  {
    name: 'redo',
    says: 'redo',
    button: { label: 'Redo', title: 'Redo (Ctrl+Shift+Z or Ctrl+Y)' },
    via: 'engine',
    keys: [
      { key: 'z', ctrl: true, shift: true, label: 'Ctrl+Shift+Z' },
      { key: 'y', ctrl: true, label: 'Ctrl+Y' },
    ],
    perform: (e) => e.redo(),
  },
  {
    name: 'cancel',
    says: 'drop the stroke being drawn',
    via: 'engine',
    keys: [{ key: 'Escape', ctrl: false, label: 'Esc' }],
    perform: (e) => e.cancelStroke(),
  },
  {
    name: 'home',
    says: 'back to the front view (as the session began)',
    button: { label: 'Front', title: 'Back to the front view (Home)' },
    via: 'engine',
    keys: [{ key: 'Home', ctrl: false, label: 'Home' }],
    perform: (e) => e.home(),
  },
  {
    name: 'new',
    says: 'start a new hairstyle, back at the front view',
    button: { label: 'New', title: 'Start a new hairstyle (and go back to the front view)' },
    via: 'engine',
    keys: [],
    perform: (e) => e.newStyle(),
  },
  {
    name: 'colour',
    says: 'the colour new clusters take (the colour wheel)',
    via: 'engine',
    keys: [],
    perform: (e, ev) => {
      if (ev.colour) e.setColour(ev.colour);
    },
  },
  { name: 'help', says: 'this help', via: 'help', keys: [{ key: '?', ctrl: false, label: '?' }] },
];

export const commandNamed = (name: string): Command | undefined => COMMANDS.find((c) => c.name === name);

const keyName = (key: string): string => (key.length === 1 ? key.toLowerCase() : key);

function bindingMatches(b: KeyBinding, ev: KeyPress): boolean {
  if (b.key !== keyName(ev.key) || b.ctrl !== ev.ctrl) return false;
  if (!b.ctrl && ev.alt) return false; // Alt with a plain key does nothing: Alt is the eraser modifier
  return b.shift === undefined || b.shift === ev.shift;
}

/** The command and binding a key press means, page and help keys first (Shift+M before M). */
export function commandForKey(ev: KeyPress): { command: Command; binding: KeyBinding } | null {
  for (const via of ['help', 'page', 'engine'] as const)
    for (const command of COMMANDS) {
      if (command.via !== via) continue;
      const binding = command.keys.find((b) => bindingMatches(b, ev));
      if (binding) return { command, binding };
    }
  return null;
}

/** The engine's effect of a recorded key press (engine keys only; others do nothing on replay). */
export function engineKey(ev: KeyPress): { command: Command; binding: KeyBinding } | null {
  for (const command of COMMANDS) {
    if (command.via !== 'engine') continue;
    const binding = command.keys.find((b) => bindingMatches(b, ev));
    if (binding) return { command, binding };
  }
  return null;
}

/** Whether the engine has a binding for this key (with or without Ctrl): the page records such presses. */
export const isEngineKey = (key: string, ctrl: boolean): boolean =>
  COMMANDS.some((c) => c.via === 'engine' && c.keys.some((b) => b.key === keyName(key) && b.ctrl === ctrl));
