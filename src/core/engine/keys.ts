// The keys the engine understands, each beside what it does. The page asks `isEngineKey` which
// keys to pass on (and records them in the session log); the help overlay lists them from here.
import type { Level } from '../sketch/pressure.ts';

export type EngineAction =
  | { readonly kind: 'undo' }
  | { readonly kind: 'redo' }
  | { readonly kind: 'level'; readonly level: Level }
  | { readonly kind: 'eraser' }
  | { readonly kind: 'cancel' }
  | { readonly kind: 'home' }
  | { readonly kind: 'fill' }
  | { readonly kind: 'mirror' };

export interface KeyBinding {
  /** KeyboardEvent.key, lower case for letters. */
  readonly key: string;
  readonly ctrl: boolean;
  /** When set, Shift must be held (true) or not (false); otherwise either. */
  readonly shift?: boolean;
  /** As the help overlay shows it. */
  readonly label: string;
  readonly says: string;
  readonly action: EngineAction;
}

export const KEY_BINDINGS: readonly KeyBinding[] = [
  {
    key: '1',
    ctrl: false,
    label: '1',
    says: 'choose the level for mouse, touch and pens without pressure',
    action: { kind: 'level', level: 1 },
  },
  {
    key: '2',
    ctrl: false,
    label: '2',
    says: 'choose the level for mouse, touch and pens without pressure',
    action: { kind: 'level', level: 2 },
  },
  {
    key: '3',
    ctrl: false,
    label: '3',
    says: 'choose the level for mouse, touch and pens without pressure',
    action: { kind: 'level', level: 3 },
  },
  {
    key: 'e',
    ctrl: false,
    label: 'E',
    says: 'eraser on/off for mouse and touch (or hold Alt while drawing)',
    action: { kind: 'eraser' },
  },
  { key: 'f', ctrl: false, label: 'F', says: 'fill between the clusters on/off', action: { kind: 'fill' } },
  {
    key: 'm',
    ctrl: false,
    label: 'M',
    says: "mirror every stroke across the head's mid-plane on/off",
    action: { kind: 'mirror' },
  },
  { key: 'z', ctrl: true, shift: false, label: 'Ctrl+Z', says: 'undo', action: { kind: 'undo' } },
  { key: 'z', ctrl: true, shift: true, label: 'Ctrl+Shift+Z', says: 'redo', action: { kind: 'redo' } },
  { key: 'y', ctrl: true, label: 'Ctrl+Y', says: 'redo', action: { kind: 'redo' } },
  { key: 'Escape', ctrl: false, label: 'Esc', says: 'drop the stroke being drawn', action: { kind: 'cancel' } },
  {
    key: 'Home',
    ctrl: false,
    label: 'Home',
    says: 'back to the front view (the view the session started with)',
    action: { kind: 'home' },
  },
];

const keyName = (key: string): string => (key.length === 1 ? key.toLowerCase() : key);

/** The action of a key press, or null. Alt with a plain key does nothing (Alt is the eraser modifier). */
export function keyAction(ev: {
  readonly key: string;
  readonly ctrl: boolean;
  readonly shift: boolean;
  readonly alt: boolean;
}): EngineAction | null {
  const k = keyName(ev.key);
  for (const b of KEY_BINDINGS) {
    if (b.key !== k || b.ctrl !== ev.ctrl) continue;
    if (!b.ctrl && ev.alt) continue;
    if (b.shift !== undefined && b.shift !== ev.shift) continue;
    return b.action;
  }
  return null;
}

/** Whether the engine has a binding for this key (with or without Ctrl). */
export const isEngineKey = (key: string, ctrl: boolean): boolean =>
  KEY_BINDINGS.some((b) => b.key === keyName(key) && b.ctrl === ctrl);
