// The 2D overlay: the ink of the stroke being drawn.
import type { Feedback } from '../core/engine.ts';

export function createInk(canvas: HTMLCanvasElement): {
  draw(fb: Feedback): void;
  resize(w: number, h: number, ratio: number): void;
} {
  const g = canvas.getContext('2d')!;
  let ratio = 1;
  let drawn = 0;
  return {
    resize(w, h, r) {
      ratio = r;
      canvas.width = Math.round(w * r);
      canvas.height = Math.round(h * r);
      drawn = -1;
    },
    draw(fb) {
      if (fb.ink.length === 0 && drawn === 0) return;
      g.setTransform(1, 0, 0, 1, 0, 0);
      g.clearRect(0, 0, canvas.width, canvas.height);
      drawn = fb.ink.length;
      if (fb.ink.length < 2) return;
      g.setTransform(ratio, 0, 0, ratio, 0, 0);
      g.lineWidth = 2;
      g.lineJoin = g.lineCap = 'round';
      g.strokeStyle = fb.eraserInk ? 'rgba(255,140,120,0.85)' : 'rgba(160,200,255,0.85)';
      g.beginPath();
      let started = false;
      for (const p of fb.ink) {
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
