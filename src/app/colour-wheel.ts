// The colour wheel as a DOM overlay (paper, 4.7, Figure 17): a canvas drawn from the same
// colourAt() the colour tool picks with, so the colour under the pen is the one chosen.
// The engine keeps its state (its feedback's `wheel`); the page shows it with `update`.
import { colourAt, WHEEL_GHOST_OPACITY, WHEEL_RADIUS_PX, type WheelState } from '../core/sketch/colour-wheel.ts';
import type { Colour } from '../core/hair/cluster.ts';

export interface ColourWheelOverlay {
  readonly element: HTMLCanvasElement;
  /** Show, move or hide the wheel for this state. */
  update(state: WheelState): void;
  /** Mark the active colour on the wheel's rim swatch. */
  setActive(colour: Colour): void;
  dispose(): void;
}

// sRGB encoding for display of the linear colour values hair uses.
const toSrgb8 = (v: number): number => Math.round(255 * (v <= 0.0031308 ? 12.92 * v : 1.055 * v ** (1 / 2.4) - 0.055));

function paint(canvas: HTMLCanvasElement, active: Colour | null): void {
  const size = canvas.width;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  const img = ctx.createImageData(size, size);
  const c0 = size / 2;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const col = colourAt(x + 0.5 - c0, y + 0.5 - c0);
      if (!col) continue;
      const k = (y * size + x) * 4;
      img.data[k] = toSrgb8(col[0]);
      img.data[k + 1] = toSrgb8(col[1]);
      img.data[k + 2] = toSrgb8(col[2]);
      img.data[k + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  // Rim and hole outlines; the hole shows the active colour.
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = 'rgba(255,255,255,0.9)';
  ctx.beginPath();
  ctx.arc(c0, c0, WHEEL_RADIUS_PX, 0, 2 * Math.PI);
  ctx.stroke();
  if (active) {
    ctx.fillStyle = `rgb(${toSrgb8(active[0])},${toSrgb8(active[1])},${toSrgb8(active[2])})`;
    ctx.beginPath();
    ctx.arc(c0, c0, 8, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

export function mountColourWheel(parent: HTMLElement): ColourWheelOverlay {
  const canvas = document.createElement('canvas');
  const size = 2 * WHEEL_RADIUS_PX + 4;
  canvas.width = size;
  canvas.height = size;
  canvas.className = 'colour-wheel';
  canvas.dataset.testid = 'colour-wheel';
  Object.assign(canvas.style, {
    position: 'absolute',
    left: '0px',
    top: '0px',
    width: `${size}px`,
    height: `${size}px`,
    pointerEvents: 'none',
    display: 'none',
    zIndex: '5',
  });
  parent.appendChild(canvas);
  let active: Colour | null = null;
  paint(canvas, active);
  return {
    element: canvas,
    update(state) {
      if (!state.visible) {
        canvas.style.display = 'none';
        return;
      }
      // Positions are relative to the parent, which holds the drawing canvas at its origin.
      canvas.style.display = 'block';
      canvas.style.left = `${state.x - size / 2}px`;
      canvas.style.top = `${state.y - size / 2}px`;
      canvas.style.opacity = state.fixed ? '1' : String(WHEEL_GHOST_OPACITY);
      canvas.dataset.fixed = String(state.fixed);
    },
    setActive(colour) {
      if (colour === active) return;
      active = colour;
      paint(canvas, active);
    },
    dispose() {
      canvas.remove();
    },
  };
}
