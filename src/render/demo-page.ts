// /demo.html: the default head with generated clusters, rendered by HairView. Drag to turn it.
// ?view=front|side|back|three  ?hair=dark|blond|brown|red  ?clusters=60  ?scalp=1  ?opacity=0.25
// ?dist=62 (camera distance, cm; 30 is a close-up)  ?transparency=oit|msaa
import { createHairView } from './hair-view.ts';
import { defaultSurface } from '../core/surface/default-heads.ts';
import { sampleHairstyle } from '../core/hair/sample-style.ts';
import { withChanges, type Colour } from '../core/hair/cluster.ts';
import { mapClusters } from '../core/hair/hairstyle.ts';
import { StrandCache } from '../core/strands/cache.ts';
import { defaultCamera, trackball, withViewport, type Camera } from '../core/view/camera.ts';

const q = new URLSearchParams(location.search);
const canvas = document.getElementById('view') as HTMLCanvasElement;
const view = createHairView(canvas);
if (q.get('transparency') === 'msaa') view.setTransparency('msaa');
const angles: Record<string, number> = { front: 0, side: 90, back: 180, three: 35 };
const a = ((angles[q.get('view') ?? 'three'] ?? 35) * Math.PI) / 180;
const dist = Math.max(10, Math.min(200, Number(q.get('dist') ?? 62) || 62));
let cam: Camera = {
  ...defaultCamera(innerWidth, innerHeight),
  eye: [dist * Math.sin(a), 12, dist * Math.cos(a)],
};

const colours: Record<string, Colour> = {
  dark: [0.012, 0.008, 0.006],
  blond: [0.62, 0.45, 0.24],
  brown: [0.16, 0.1, 0.06],
  red: [0.42, 0.09, 0.035],
};
const colour = colours[q.get('hair') ?? 'brown'] ?? colours.brown!;
const { surface, field, mesh } = defaultSurface('first');
const count = Math.max(0, Math.min(400, Number(q.get('clusters') ?? 60)));
const style = mapClusters(sampleHairstyle(surface, field, count, { density: 0.8 }), (c) => withChanges(c, { colour }));
const cache = new StrandCache(field);
view.setSurface(mesh);
view.setHair(style, { clusters: cache.update(style), fill: new Map() });
view.setOverlay({ showScalp: q.get('scalp') === '1', hairOpacity: Number(q.get('opacity') ?? 1) });

function fit(): void {
  cam = withViewport(cam, innerWidth, innerHeight);
  view.resize(innerWidth, innerHeight, devicePixelRatio);
  view.setCamera(cam);
}
addEventListener('resize', () => {
  fit();
  view.render();
});
let last: [number, number] | null = null;
canvas.addEventListener('pointerdown', (e) => {
  last = [e.clientX, e.clientY];
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener('pointerup', () => {
  last = null;
});
canvas.addEventListener('pointermove', (e) => {
  if (!last) return;
  cam = trackball(cam, last[0], last[1], e.clientX, e.clientY, true);
  last = [e.clientX, e.clientY];
  view.setCamera(cam);
  requestAnimationFrame(() => view.render());
});
fit();
view.render();
(window as unknown as { demo: unknown }).demo = { view, ready: true };
