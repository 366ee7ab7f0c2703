import { Engine } from '../src/core/engine.ts';
import { defaultSurface } from '../src/core/surface/default.ts';
import { defaultCamera, project } from '../src/core/view/camera.ts';
import { IMPLANTS, GATHERING, TAILS, GATHER, pinTaps } from '../e2e/tools-ponytail-plan.ts';
const scene = defaultSurface();
const camera = defaultCamera(640, 480);
const px = (p: any) => { const q = project(camera, p); return [Math.round(q.x), Math.round(q.y)]; };
let t = 0;
function feed(e: Engine, pts: readonly (readonly [number, number])[], pressure: number) {
  pts.forEach(([x, y], i) => e.handle({ type: 'pointer', phase: i === 0 ? 'down' : i === pts.length - 1 ? 'up' : 'move', x, y, pressure, pointerType: 'pen', eraser: false, barrel: false, buttons: i === pts.length - 1 ? 0 : 1, t: (t += 16) }));
  t += 600;
}
const show = (e: Engine) => { for (const c of e.committed.clusters) console.log('  ', c.id, 'pins', c.pins.join(), c.points.map((p) => px(p).join(',')).join(' ')); };
const e = new Engine({ ...scene, camera, level: 1 });
for (const s of IMPLANTS) feed(e, s.points, s.force); show(e); for (let k = 0; k < 3; k++) for (const s of GATHERING) feed(e, s.points, s.force); show(e);

const taps = pinTaps(e.committed.clusters, (p) => { const q = project(camera, p as any); return [q.x, q.y]; });
console.log(taps);
for (const tp of taps) for (let k = 0; k < 2; k++) { const [x, y] = tp.at; e.handle({ type: 'pointer', phase: 'down', x, y, pressure: 0.2, pointerType: 'pen', eraser: false, barrel: false, buttons: 1, t: (t += 40) }); e.handle({ type: 'pointer', phase: 'up', x, y, pressure: 0, pointerType: 'pen', eraser: false, barrel: false, buttons: 0, t: (t += 40) }); t += (k ? 600 : 0); }
show(e);
const before = e.committed;
feed(e, TAILS.points, TAILS.force); console.log(JSON.stringify(e.lastStroke)); show(e);
for (const c of e.committed.clusters) { const b = before.clusters.find((x) => x.id === c.id)!; const p = c.pins[c.pins.length-1] ?? 0; console.log(c.id, 'held', JSON.stringify(c.points.slice(0, p+1)) === JSON.stringify(b.points.slice(0, p+1))); }
