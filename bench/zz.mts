import { Engine } from '../src/core/engine.ts';
import { defaultSurface } from '../src/core/surface/default.ts';
import { project } from '../src/core/view/camera.ts';
import { startingStyle, camera } from '../e2e/tools-scene.ts';
import { line } from '../test/tools-fixtures.ts';
const scene = defaultSurface();
const style = startingStyle();
const px = (p: any) => { const q = project(camera, p); return [q.x, q.y] as [number, number]; };
let t = 0;
function feed(e: Engine, pts: [number, number][], pressure: number) {
  pts.forEach(([x, y], i) => e.handle({ type: 'pointer', phase: i === 0 ? 'down' : i === pts.length - 1 ? 'up' : 'move', x, y, pressure, pointerType: 'pen', eraser: false, barrel: false, buttons: i === pts.length - 1 ? 0 : 1, t: (t += 8) }));
}
const c = (id: number) => style.clusters.find((k) => k.id === id)!;
for (const [id, dir, pr] of [[3, -1, 0.2], [1, 1, 0.5]] as const) {
  const e = new Engine({ ...scene, camera, style, level: 1 });
  const [x, y] = px(c(id).points[6]);
  feed(e, line([x, y], [x + dir * 150, y + 60], 40), pr);
  for (const k of e.committed.clusters) console.log(id, JSON.stringify(e.lastStroke), k.id, 'before', c(k.id).points.map((p) => px(p)[0].toFixed(0)).join(' '), '\n   after ', k.points.map((p) => px(p)[0].toFixed(0)).join(' '));
}
