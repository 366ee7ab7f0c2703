// The help overlay ('?'): every control, the stroke grammar (from the tool list) and the cursors.
import type { CursorKind } from '../core/engine.ts';
import { KEY_BINDINGS } from '../core/engine/keys.ts';
import type { GrammarRow } from '../core/sketch/grammar.ts';
import { GRAMMAR } from '../core/tools/index.ts';
import { CURSOR_SVG } from './cursor.ts';

const POINTER_CONTROLS: [string, string][] = [
  ['Pen tip', 'draw; pressure picks the level at the start of the stroke (light 1, medium 2, heavy 3)'],
  ['Pen eraser end', 'eraser strokes (cut, density)'],
  ['Pen barrel button + drag', 'turn the head (virtual trackball)'],
  ['Shift + barrel drag', 'pan'],
  ['Mouse left drag', 'draw at the chosen level'],
  ['Mouse right drag', 'turn the head'],
  ['Mouse middle drag', 'pan'],
  ['Wheel', 'zoom'],
];

/** The engine's keys, one row per meaning ("1 / 2 / 3"), then the page's own. */
function keyRows(): [string, string][] {
  const rows: [string, string][] = [];
  for (const b of KEY_BINDINGS) {
    const same = rows.find((r) => r[1] === b.says);
    if (same) same[0] += ` / ${b.label}`;
    else rows.push([b.label, b.says]);
  }
  return [...rows, ['?', 'this help']];
}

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
    <h2>hairsketch: controls</h2>
    <table>${rows([...POINTER_CONTROLS, ...keyRows()])}</table>
    <h3>What a stroke does</h3>
    <table>${rows(grammar.map((r) => [r.tool, r.says]))}</table>
    <h3>Cursors</h3>
    <div class="cursors">${CURSOR_NAMES.map(([k, n]) => `<span>${CURSOR_SVG[k]}${esc(n)}</span>`).join('')}</div>
    <h3>Buttons</h3>
    <p>Load opens a project, a mesh or a session log; Save writes the project (.hairsketch.json); Log downloads
    the session log (replay it with <code>npx hairsketch replay session.json -o out.json</code>). Press ? or click to close.</p>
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
