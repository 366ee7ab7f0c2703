// The 2D overlay: the ink of the stroke being drawn.
import type { Feedback } from '../core/engine/engine.ts';

export function createInk(canvas: HTMLCanvasElement): {
  draw(fb: Feedback): void;
  resize(w: number, h: number, ratio: number): void;
} {
  const g = canvas.getContext('2d')!;
  let ratio = 1;
  // the stroke drawn so far: its samples array (the engine appends to it) and how many are drawn
  let drawnInk: Feedback['ink'] | null = null;
  let drawn = 0;
  return {
    resize(w, h, r) {
      ratio = r;
      canvas.width = Math.round(w * r);
      canvas.height = Math.round(h * r);
      drawnInk = null;
      drawn = -1;
    },
    draw(fb) {
      const ink = fb.ink;
      if (ink.length === drawn && (ink === drawnInk || ink.length === 0)) return;
      // the same stroke grown by a few samples: only the new segments (each sample is drawn as it
      // arrives, so a long stroke must not redraw from its start every time)
      const from = ink === drawnInk && ink.length > drawn && drawn > 0 ? drawn - 1 : 0;
      if (from === 0) {
        g.setTransform(1, 0, 0, 1, 0, 0);
        g.clearRect(0, 0, canvas.width, canvas.height);
      }
      drawnInk = ink;
      drawn = ink.length;
      if (ink.length < 2) return;
      g.setTransform(ratio, 0, 0, ratio, 0, 0);
      g.lineWidth = 2;
      g.lineJoin = g.lineCap = 'round';
      g.strokeStyle = fb.eraserInk ? 'rgba(255,140,120,0.85)' : 'rgba(160,200,255,0.85)';
      g.beginPath();
      let started = false;
      for (let i = from; i < ink.length; i++) {
        const p = ink[i]!;
        if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) continue;
        if (started) g.lineTo(p.x, p.y);
        else {
          g.moveTo(p.x, p.y);
          started = true;
        }
      }
      g.stroke();
    },
  };
}
