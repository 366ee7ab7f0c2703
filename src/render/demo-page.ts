// /demo.html: the head with a few clusters, rendered by HairView. Drag to turn the head.
// ?view=front|side|back  ?hair=dark|blond  ?scalp=1  ?opacity=0.25
import { createHairView } from './hair-view.ts';
import { HEAD_FIT, syntheticStrands } from './synthetic.ts';
import { createDefaultHead } from '../core/surface/default-head.ts';
import { makeCluster, type Colour } from '../core/hair/cluster.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import { defaultCamera, trackball, withViewport, type Camera } from '../core/view/camera.ts';

const q = new URLSearchParams(location.search);
const canvas = document.getElementById('view') as HTMLCanvasElement;
const view = createHairView(canvas);
const angles: Record<string, number> = { front: 0, side: 90, back: 180, three: 35 };
const a = ((angles[q.get('view') ?? 'three'] ?? 35) * Math.PI) / 180;
let cam: Camera = { ...defaultCamera(innerWidth, innerHeight), eye: [62 * Math.sin(a), 10, 62 * Math.cos(a)] };

view.setSurface(createDefaultHead());
const strands = syntheticStrands(Number(q.get('strands')) || 40 * 512, HEAD_FIT);
const colours: Record<string, Colour> = { dark: [0.035, 0.022, 0.014], blond: [0.55, 0.4, 0.2], brown: [0.16, 0.1, 0.06] };
const colour = colours[q.get('hair') ?? 'brown'] ?? colours.brown!;
const style: Hairstyle = {
  surface: { kind: 'default-head' },
  nextId: strands.length + 1,
  clusters: strands.map((s) => {
    const pts = Array.from({ length: s.pointsPerStrand }, (_, k) => [s.positions[k * 3]!, s.positions[k * 3 + 1]!, s.positions[k * 3 + 2]!] as const);
    return makeCluster({ id: s.clusterId, points: pts, colour });
  }),
};
view.setHair(style, new Map(strands.map((c) => [c.clusterId, c])));
view.setOverlay({ showScalp: q.get('scalp') === '1', hairOpacity: Number(q.get('opacity') ?? 1) });

function fit(): void {
  cam = withViewport(cam, innerWidth, innerHeight);
  view.resize(innerWidth, innerHeight, devicePixelRatio);
  view.setCamera(cam);
}
addEventListener('resize', () => { fit(); view.render(); });
let last: [number, number] | null = null;
canvas.addEventListener('pointerdown', (e) => { last = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener('pointerup', () => { last = null; });
canvas.addEventListener('pointermove', (e) => {
  if (!last) return;
  cam = trackball(cam, last[0], last[1], e.clientX, e.clientY);
  last = [e.clientX, e.clientY];
  view.setCamera(cam);
  requestAnimationFrame(() => view.render());
});
fit();
view.render();
(window as unknown as { demo: unknown }).demo = { view, ready: true };
