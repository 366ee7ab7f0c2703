import { Engine } from '../src/core/engine.ts';
import { defaultSurface } from '../src/core/surface/default.ts';
import { project } from '../src/core/view/camera.ts';
import { startingStyle, camera } from '../e2e/tools-scene.ts';
import { line, circle, twirl, zigzag } from '../test/tools-fixtures.ts';
const scene = defaultSurface();
const style = startingStyle();
const px = (p: any) => { const q = project(camera, p); return [q.x, q.y] as [number, number]; };
for (const c of style.clusters) console.log(c.id, c.points.map((p) => px(p).map((v) => v.toFixed(0)).join(',')).join(' '));
let t = 0;
function feed(e: Engine, pts: [number, number][], pressure: number, eraser = false) {
  pts.forEach(([x, y], i) => e.handle({ type: 'pointer', phase: i === 0 ? 'down' : i === pts.length - 1 ? 'up' : 'move', x, y, pressure, pointerType: 'pen', eraser, barrel: false, buttons: i === pts.length - 1 ? 0 : eraser ? 32 : 1, t: (t += 8) }));
  t += 500;
}
const fresh = () => new Engine({ ...scene, camera, style, level: 1 });
const c = (id: number) => style.clusters.find((k) => k.id === id)!;
const P = (id: number, i: number) => px(c(id).points[i]!);
const tries: [string, [number, number][], number, boolean][] = [];
{ const [x, y] = P(1, 8); tries.push(['cut1', line([x - 70, y], [x + 60, y + 4], 30), 0.2, true]); tries.push(['cut2', line([x - 70, y], [x + 60, y + 4], 30), 0.5, true]); }
{ const [x, y] = P(3, 0); tries.push(['cut3', line([x - 30, y - 30], [x + 30, y + 30], 30), 0.85, true]); }
{ const [x, y] = P(3, 6); tries.push(['dens1', circle(x, y, 25, 2, 1), 0.2, true]); }
{ const [x, y] = P(1, 6); tries.push(['dens2', circle(x, y, 45, 2, 1), 0.5, true]); }
{ const [x, y] = P(4, 0); tries.push(['dens3', circle(x, y, 25, 1, -1), 0.85, true]); }
{ const [x, y] = P(3, 6); tries.push(['twist1', twirl(x, y, 9, 4, 1), 0.2, false]); }
{ const [x, y] = P(1, 6); tries.push(['twist2', twirl(x, y, 9, 4, 1), 0.5, false]); }
{ const [x, y] = P(3, 6); tries.push(['frizz1', zigzag(x, y, 30), 0.2, false]); }
{ const [x, y] = P(1, 6); tries.push(['frizz2', zigzag(x, y, 30), 0.5, false]); }
{ const [x, y] = P(3, 6); tries.push(['comb1', line([x, y], [x - 150, y + 60], 40), 0.2, false]); }
{ const [x, y] = P(1, 6); tries.push(['comb2', line([x, y], [x + 150, y + 60], 40), 0.5, false]); }
tries.push(['colour', line([30, 60], [70, 60], 10), 0.5, false]);
for (const [name, pts, pr, er] of tries) {
  const e = fresh();
  feed(e, pts, pr, er);
  console.log(name, JSON.stringify(e.lastStroke), e.committed.clusters.map((k) => `${k.id}:${k.points.length}/${k.density}/${k.twist.reduce((a, b) => a + b, 0)}/${k.frizz.toFixed(2)}`).join(' '), e.activeColour.map((v) => v.toFixed(2)));
}
