// The cursor shows what the next stroke will do (paper, Figure 7): default, implanting,
// cutting/density, styling, colour selection. Small SVGs as CSS cursors.
import type { CursorKind } from '../core/engine/engine.ts';

const svg = (body: string): string =>
  `<svg xmlns="http://www.w3.org/2000/svg" width="32" height="32" viewBox="0 0 32 32" fill="none" stroke-linecap="round">${body}</svg>`;
const outline = (d: string, w = 2): string =>
  `<path d="${d}" stroke="#000" stroke-width="${w + 2}"/><path d="${d}" stroke="#fff" stroke-width="${w}"/>`;

/** The cursor drawings, hot spot in the middle (16, 16). */
export const CURSOR_SVG: Record<CursorKind, string> = {
  // a plain cross-hair
  default: svg(
    outline('M16 6v7M16 19v7M6 16h7M19 16h7', 1.5) + '<circle cx="16" cy="16" r="1.5" fill="#fff" stroke="#000"/>',
  ),
  // a seed with hair springing from it: implanting
  implant: svg(
    '<circle cx="16" cy="16" r="9" stroke="#000" stroke-width="3"/><circle cx="16" cy="16" r="9" stroke="#7dd87d" stroke-width="1.5" stroke-dasharray="3 2"/>' +
      outline('M16 16c-1-5 2-8 6-10M16 16c0-5-3-8-7-9', 1.5) +
      '<circle cx="16" cy="16" r="2" fill="#7dd87d" stroke="#000"/>',
  ),
  // scissors: cutting and density (eraser end)
  cut: svg(
    outline('M10 8l12 13M22 8L10 21', 1.8) +
      '<circle cx="9" cy="24" r="3.2" stroke="#000" stroke-width="3.5"/><circle cx="9" cy="24" r="3.2" stroke="#ff8a7a" stroke-width="1.8"/>' +
      '<circle cx="23" cy="24" r="3.2" stroke="#000" stroke-width="3.5"/><circle cx="23" cy="24" r="3.2" stroke="#ff8a7a" stroke-width="1.8"/>',
  ),
  // a comb: styling
  style: svg(
    '<rect x="7" y="10" width="18" height="5" rx="1.5" fill="#9fc3ff" stroke="#000"/>' +
      outline('M9 15v8M12 15v8M15 15v8M18 15v8M21 15v8M24 15v6', 1.3),
  ),
  // a little colour wheel: colour selection
  colour: svg(
    '<circle cx="16" cy="16" r="10" stroke="#000" stroke-width="7"/>' +
      '<path d="M16 6a10 10 0 0 1 10 10" stroke="#e33" stroke-width="5"/><path d="M26 16a10 10 0 0 1-10 10" stroke="#3c3" stroke-width="5"/>' +
      '<path d="M16 26a10 10 0 0 1-10-10" stroke="#36e" stroke-width="5"/><path d="M6 16a10 10 0 0 1 10-10" stroke="#ec3" stroke-width="5"/>',
  ),
};

export const cursorCss = (kind: CursorKind): string =>
  `url("data:image/svg+xml,${encodeURIComponent(CURSOR_SVG[kind])}") 16 16, crosshair`;

/** Sets the element's cursor when the kind changes. */
export function cursorUpdater(el: HTMLElement): (kind: CursorKind) => void {
  let shown: CursorKind | null = null;
  return (kind) => {
    if (kind === shown) return;
    shown = kind;
    el.style.cursor = cursorCss(kind);
    el.dataset.cursor = kind;
  };
}
