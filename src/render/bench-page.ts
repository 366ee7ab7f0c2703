// /bench.html?strands=100000[&frames=20][&shadowFrames=20][&w=800&h=600][&transparency=msaa]: renders a fixed synthetic scene of N
// strands and reports the median ms per frame with the GPU work finished (a 1-pixel readPixels
// after each frame waits for it) as window.benchResult, and in the page. Two figures: frames
// that reuse the shadow maps (camera and hair still) and frames that re-render them (editing).
// /bench.html with no strands parameter only exposes the renderer for the browser tests.
import * as THREE from 'three';
import { createHairView } from './hair-view.ts';
import { ellipsoidHead, syntheticStrands } from './synthetic.ts';
import { emptyHairstyle } from '../core/hair/hairstyle.ts';
import { defaultCamera } from '../core/view/camera.ts';

export interface BenchResult {
  strands: number;
  frames: number;
  /** Median ms per frame, shadow maps reused. */
  frameMs: number;
  /** Median ms per frame, shadow maps re-rendered every frame (NaN when shadowFrames=0). */
  shadowedFrameMs: number;
  drawCalls: number;
  width: number;
  height: number;
}

declare global {
  interface Window {
    benchResult?: BenchResult;
    benchError?: string;
    hairRender?: {
      createHairView: typeof createHairView;
      ellipsoidHead: typeof ellipsoidHead;
      syntheticStrands: typeof syntheticStrands;
      emptyHairstyle: typeof emptyHairstyle;
      defaultCamera: typeof defaultCamera;
      THREE: typeof THREE;
    };
  }
}

const median = (xs: number[]): number => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

const yieldToPage = (): Promise<void> => new Promise((r) => setTimeout(r, 0));

async function bench(
  n: number,
  frames: number,
  shadowFrames: number,
  w: number,
  h: number,
  transparency: 'oit' | 'msaa',
): Promise<BenchResult> {
  await yieldToPage(); // let the page finish loading first
  const canvas = document.createElement('canvas');
  document.body.appendChild(canvas);
  const view = createHairView(canvas);
  view.setTransparency(transparency);
  view.resize(w, h, 1);
  view.setSurface(ellipsoidHead());
  const clusters = syntheticStrands(n);
  view.setHair(emptyHairstyle(), { clusters: new Map(clusters.map((c) => [c.clusterId, c])), fill: new Map() });
  view.setCamera({ ...defaultCamera(w, h), eye: [22, 14, 52] });
  const gl = view.renderer.getContext();
  const px = new Uint8Array(4);
  const frame = (): number => {
    const t0 = performance.now();
    view.render();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return performance.now() - t0;
  };
  frame(); // compile and upload outside the timing
  const still: number[] = [];
  for (let i = 0; i < frames; i++) {
    await yieldToPage();
    still.push(frame());
  }
  const shadowed: number[] = [];
  for (let i = 0; i < shadowFrames; i++) {
    await yieldToPage();
    view.invalidateShadows();
    shadowed.push(frame());
  }
  const st = view.stats();
  view.dispose();
  return {
    strands: n,
    frames,
    frameMs: median(still),
    shadowedFrameMs: shadowed.length ? median(shadowed) : NaN,
    drawCalls: st.drawCalls,
    width: st.width,
    height: st.height,
  };
}

window.hairRender = { createHairView, ellipsoidHead, syntheticStrands, emptyHairstyle, defaultCamera, THREE };
const q = new URLSearchParams(location.search);
const out = document.getElementById('result')!;
if (q.has('strands')) {
  const n = Math.max(0, Math.min(1_000_000, Number(q.get('strands')) || 0));
  const frames = Math.max(1, Math.min(500, Number(q.get('frames')) || 20));
  const shadowFrames = Math.max(0, Math.min(500, Number(q.get('shadowFrames') ?? frames) || 0));
  const w = Math.max(1, Number(q.get('w')) || 800),
    h = Math.max(1, Number(q.get('h')) || 600);
  bench(n, frames, shadowFrames, w, h, q.get('transparency') === 'msaa' ? 'msaa' : 'oit').then(
    (r) => {
      window.benchResult = r;
      out.textContent = JSON.stringify(r);
    },
    (e: unknown) => {
      window.benchError = String(e);
      out.textContent = `error: ${String(e)}`;
    },
  );
} else out.textContent = 'ready';
