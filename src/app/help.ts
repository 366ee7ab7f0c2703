// The help overlay ('?'): a short how-to first, then every control, the buttons, the stroke
// grammar (from the tool list) and the cursors, in two columns that fit an 800 px tall window.
import type { CursorKind } from '../core/engine/engine.ts';
import { COMMANDS } from '../core/engine/commands.ts';
import type { GrammarRow } from '../core/sketch/grammar.ts';
import { GRAMMAR } from '../core/tools/index.ts';
import { CURSOR_SVG } from './cursor.ts';

/** The pen and mouse rows; the eraser end's tools are those the grammar gives it. */
const pointerControls = (grammar: readonly GrammarRow[]): [string, string][] => [
  ['Pen tip', 'draw; the pressure at its start picks the level 1, 2, 3'],
  [
    'Pen eraser end',
    `eraser strokes (${[...new Set(grammar.filter((r) => r.end === 'eraser').map((r) => r.tool))].join(', ')})`,
  ],
  ['Pen barrel button + drag', 'turn the head (virtual trackball)'],
  ['Shift + barrel drag', 'pan'],
  ['Mouse left drag', 'draw at the chosen level'],
  ['Mouse right drag', 'turn the head'],
  ['Mouse middle drag', 'pan'],
  ['Wheel', 'zoom'],
];

/**
 * Every command with its keys ("1 / 2 / 3") and its button, one row each, from the command table
 * alone: what a key does and what its button does are the same command.
 */
function commandRows(): [string, string][] {
  return COMMANDS.filter((c) => c.keys.length > 0 || c.button).map((c) => {
    const keys = c.keys.map((k) => k.label).join(' / ');
    const button = c.button && c.button.label.length > 1 ? c.button.label : null;
    if (!keys) return [button ?? c.name, c.says];
    return [keys, button ? `${c.says} (${button})` : c.says];
  });
}

/** The first things to know, in the order one meets them. */
const HOW_TO: string[] = [
  'Grow hair: press hard (level 3) on the scalp and draw the way the hair should fall.',
  'Shape it: a light stroke (level 1) over a lock combs or curls it, a scribble frizzes it, a loop twists it; a stroke from its end lengthens it.',
  'Cut with the eraser end (or E): draw across the hair. Eraser circles thicken it (clockwise) or thin it.',
  'Turn the head with the right button (or the pen barrel), zoom with the wheel, Home for the front view.',
  'With M on (fill is on): a bob (from the front a fringe; from the side and the back locks from the crown past the jaw, then an eraser line at level 2 across at the jaw); a ponytail (locks to one point at the back, lengthened, pinned with a double tap); a mohawk (M off: locks up the middle).',
];

/** The buttons that are not commands (those are in the keys' rows): files and pictures. */
const BUTTONS: [string, string][] = [
  ['Load', 'a project, a mesh or a session log (or drop one)'],
  ['Save', 'write the project (.hairsketch.json)'],
  ['Log', 'download the session log (npx hairsketch replay it)'],
  ['USD, USD guides, Alembic', 'export strands, or control curves'],
  ['OBJ, OBJ (m)', 'strands as polylines, in cm or m'],
  ['PNG, Sheet', 'a clean picture, or four views in one'],
];

const CURSOR_NAMES: [CursorKind, string][] = [
  ['default', 'default'],
  ['implant', 'implanting'],
  ['cut', 'cutting / density'],
  ['style', 'styling'],
  ['colour', 'colour selection'],
];

const esc = (s: string): string => s.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]!);

const rows = (list: [string, string][]): string =>
  list.map(([k, v]) => `<tr><td>${esc(k)}</td><td>${esc(v)}</td></tr>`).join('');

/** The overlay's content for a stroke grammar (the page passes its engine's). */
export function helpHtml(grammar: readonly GrammarRow[] = GRAMMAR): string {
  return `<div class="card">
    <h2>hairsketch</h2>
    <ol class="howto">${HOW_TO.map((t) => `<li>${esc(t)}</li>`).join('')}</ol>
    <div class="columns">
      <div>
        <h3>Controls</h3>
        <table>${rows([...pointerControls(grammar), ...commandRows()])}</table>
        <h3>Buttons</h3>
        <table>${rows(BUTTONS)}</table>
      </div>
      <div>
        <h3>What a stroke does</h3>
        <table>${rows(grammar.map((r) => [r.tool, r.says]))}</table>
        <h3>Cursors</h3>
        <div class="cursors">${CURSOR_NAMES.map(([k, n]) => `<span>${CURSOR_SVG[k]}${esc(n)}</span>`).join('')}</div>
        <p class="close">Press ? or Esc, or click, to close.</p>
      </div>
    </div>
  </div>`;
}

export function createHelp(
  parent: HTMLElement,
  grammar: readonly GrammarRow[] = GRAMMAR,
): {
  toggle(show?: boolean): void;
  readonly shown: boolean;
  readonly el: HTMLElement;
} {
  const el = document.createElement('div');
  el.id = 'help';
  el.hidden = true;
  el.innerHTML = helpHtml(grammar);
  el.addEventListener('click', () => api.toggle(false));
  parent.appendChild(el);
  const api = {
    el,
    get shown() {
      return !el.hidden;
    },
    toggle(show?: boolean) {
      el.hidden = !(show ?? el.hidden);
    },
  };
  return api;
}
