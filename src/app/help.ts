// The help overlay ('?'): every control, the stroke grammar (from the one table) and the cursors.
import { GRAMMAR } from '../core/sketch/grammar.ts';
import { CURSOR_SVG } from './cursor.ts';
import type { CursorKind } from '../core/engine.ts';

const CONTROLS: [string, string][] = [
  ['Pen tip', 'draw; pressure picks the level at the start of the stroke (light 1, medium 2, heavy 3)'],
  ['Pen eraser end', 'eraser strokes (cut, density)'],
  ['Pen barrel button + drag', 'turn the head (virtual trackball)'],
  ['Shift + barrel drag', 'pan'],
  ['Mouse left drag', 'draw at the chosen level'],
  ['Mouse right drag', 'turn the head'],
  ['Mouse middle drag', 'pan'],
  ['Wheel', 'zoom'],
  ['1 / 2 / 3', 'choose the level for mouse, touch and pens without pressure (stays until changed)'],
  ['E, or hold Alt', 'eraser on/off for mouse and touch'],
  ['Ctrl+Z', 'undo'],
  ['Ctrl+Shift+Z, Ctrl+Y', 'redo'],
  ['Esc', 'drop the stroke being drawn'],
  ['?', 'this help'],
];

const CURSOR_NAMES: [CursorKind, string][] = [
  ['default', 'default'],
  ['implant', 'implanting'],
  ['cut', 'cutting / density'],
  ['style', 'styling'],
  ['colour', 'colour selection'],
];

const esc = (s: string): string => s.replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]!);

export function createHelp(parent: HTMLElement): {
  toggle(show?: boolean): void;
  readonly shown: boolean;
  readonly el: HTMLElement;
} {
  const el = document.createElement('div');
  el.id = 'help';
  el.hidden = true;
  const rows = (list: [string, string][]) =>
    list.map(([k, v]) => `<tr><td>${esc(k)}</td><td>${esc(v)}</td></tr>`).join('');
  el.innerHTML = `<div class="card">
    <h2>hairsketch: controls</h2>
    <table>${rows(CONTROLS)}</table>
    <h3>What a stroke does</h3>
    <table>${GRAMMAR.map((r) => `<tr><td>${esc(r.tool)}</td><td>${esc(r.says)}</td></tr>`).join('')}</table>
    <h3>Cursors</h3>
    <div class="cursors">${CURSOR_NAMES.map(([k, n]) => `<span>${CURSOR_SVG[k]}${esc(n)}</span>`).join('')}</div>
    <h3>Buttons</h3>
    <p>Load and Save read and write a session log until project files arrive; Log downloads the session log
    (replay it with <code>npx hairsketch replay session.json -o out.json</code>). Press ? or click to close.</p>
  </div>`;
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
