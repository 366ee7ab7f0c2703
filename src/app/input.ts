// Browser input -> engine events. Every event the engine sees passes through `send`, which the
// page also records into the session log, so what is recorded is exactly what was fed.
import { isEngineKey } from '../core/engine/commands.ts';
import type { PointerInput, SessionEvent } from '../core/formats/session-log.ts';
import { sessionTime as now } from './clock.ts';

export interface InputOptions {
  readonly canvas: HTMLCanvasElement;
  readonly send: (ev: SessionEvent) => void;
  /** Page-level keys (help, ...) are offered here first; return true to keep them from the engine. */
  readonly onPageKey?: (e: KeyboardEvent) => boolean;
}

const kindOf = (t: string): PointerInput['pointerType'] => (t === 'pen' ? 'pen' : t === 'touch' ? 'touch' : 'mouse');

/** Starts listening; returns a function that stops it. */
export function attachInput(opts: InputOptions): () => void {
  const { canvas, send } = opts;

  const toEvent = (e: PointerEvent, phase: PointerInput['phase']): PointerInput => {
    const r = canvas.getBoundingClientRect();
    const pointerType = kindOf(e.pointerType);
    const p = e.pressure;
    return {
      type: 'pointer',
      phase,
      x: e.clientX - r.left,
      y: e.clientY - r.top,
      // a pen that reports nothing usable: null (the engine falls back to the chosen level)
      pressure: typeof p === 'number' && Number.isFinite(p) ? p : null,
      pointerType,
      eraser: (e.buttons & 32) !== 0 || e.button === 5,
      barrel: pointerType === 'pen' && (e.buttons & 2) !== 0,
      buttons: e.buttons,
      shift: e.shiftKey,
      alt: e.altKey,
      t: now(e.timeStamp),
    };
  };

  const down = (e: PointerEvent): void => {
    e.preventDefault();
    rawSeen = false;
    canvas.focus({ preventScroll: true });
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      /* synthetic events may have no active pointer */
    }
    send(toEvent(e, 'down'));
  };
  // While a button is down, samples come from pointerrawupdate where the browser has it: it is
  // sent as each sample arrives, whereas pointermove waits for the next animation frame (seconds
  // on a software renderer with much hair). Hovering needs only the latest position per frame.
  const raw = 'onpointerrawupdate' in window;
  const feed = (e: PointerEvent): void => {
    const list = e.buttons !== 0 && typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [];
    if (list.length > 1) for (const c of list) send(toEvent(c, 'move'));
    else send(toEvent(e, 'move'));
  };
  // a press whose samples came as pointerrawupdate skips the pointermove copies of them; events
  // that never get one (synthetic ones, older browsers) still count
  let rawSeen = false;
  const move = (e: PointerEvent): void => {
    if (!(rawSeen && e.buttons !== 0)) feed(e);
  };
  const rawMove = (e: Event): void => {
    if ((e as PointerEvent).buttons === 0) return;
    rawSeen = true;
    feed(e as PointerEvent);
  };
  const up = (e: PointerEvent): void => {
    send(toEvent(e, 'up'));
    try {
      canvas.releasePointerCapture(e.pointerId);
    } catch {
      /* not captured */
    }
  };
  const cancel = (e: PointerEvent): void => send(toEvent(e, 'cancel'));
  // leaving the view while hovering: no more cursor feedback (a captured drag never leaves)
  const leave = (e: PointerEvent): void => {
    if (e.buttons === 0 && !canvas.hasPointerCapture(e.pointerId)) send(toEvent(e, 'cancel'));
  };
  const wheel = (e: WheelEvent): void => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    const scale = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    send({ type: 'wheel', x: e.clientX - r.left, y: e.clientY - r.top, deltaY: e.deltaY * scale, t: now(e.timeStamp) });
  };
  const key = (e: KeyboardEvent): void => {
    if (e.target instanceof HTMLInputElement) return;
    if (opts.onPageKey?.(e)) return;
    const ctrl = e.ctrlKey || e.metaKey;
    if (!isEngineKey(e.key, ctrl) || e.repeat) return;
    e.preventDefault();
    send({ type: 'key', key: e.key, ctrl, shift: e.shiftKey, alt: e.altKey, t: now(e.timeStamp) });
  };
  const menu = (e: Event): void => e.preventDefault();

  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  if (raw) canvas.addEventListener('pointerrawupdate', rawMove);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', cancel);
  canvas.addEventListener('pointerleave', leave);
  canvas.addEventListener('wheel', wheel, { passive: false });
  canvas.addEventListener('contextmenu', menu);
  window.addEventListener('keydown', key);
  return () => {
    canvas.removeEventListener('pointerdown', down);
    canvas.removeEventListener('pointermove', move);
    canvas.removeEventListener('pointerrawupdate', rawMove);
    canvas.removeEventListener('pointerup', up);
    canvas.removeEventListener('pointercancel', cancel);
    canvas.removeEventListener('pointerleave', leave);
    canvas.removeEventListener('wheel', wheel);
    canvas.removeEventListener('contextmenu', menu);
    window.removeEventListener('keydown', key);
  };
}
