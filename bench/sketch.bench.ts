// Sketch benchmark. implant_ms: from the pen leaving the tablet (the stroke's last event) to
// the new cluster's strands regenerated, with 30 clusters already on the head: recognition,
// grammar, implant with depth estimation from the neighbours, history, StrandCache update.
import type { Engine } from '../src/core/engine/engine.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera, project } from '../src/core/view/camera.ts';
import { StrandCache } from '../src/core/strands/cache.ts';
import type { PointerInput } from '../src/core/formats/session-log.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { testEngine } from '../test/support/engine.ts';

let t = 0;
const ptr = (phase: PointerInput['phase'], x: number, y: number): PointerInput => ({
  type: 'pointer',
  phase,
  x,
  y,
  pressure: 0.9,
  pointerType: 'pen',
  eraser: false,
  barrel: false,
  buttons: phase === 'up' ? 0 : 1,
  t: (t += 4),
});

function strokeEvents(e: Engine, side: number, forward: number): PointerInput[] {
  const hit = e.surface.raycast([side, 60, forward], [0, -1, 0]);
  if (!hit) throw new Error(`no scalp at ${side}, ${forward}`);
  const p = project(e.camera, hit.point as Vec3);
  const evs = [ptr('down', p.x, p.y)];
  for (let k = 1; k <= 60; k++) evs.push(ptr('move', p.x + side * k * 0.5, p.y + k * 3));
  evs.push(ptr('up', p.x + side * 30, p.y + 180));
  return evs;
}

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

export async function run(): Promise<Record<string, number>> {
  const scene = defaultSurface('first');
  // looking down at the crown from the front, so the whole top of the head is in sight
  const e = testEngine({ ...scene, camera: { ...defaultCamera(960, 720), eye: [0, 50, 42], target: [0, 8, 0] } });
  const cache = new StrandCache(scene.field);
  // 30 clusters over the top of the head, 2 cm apart
  for (let i = 0; i < 30; i++) {
    const side = -5 + (i % 6) * 2;
    const forward = -5 + Math.floor(i / 6) * 2.5;
    for (const ev of strokeEvents(e, side, forward)) e.handle(ev);
  }
  if (e.committed.clusters.length < 30) throw new Error(`only ${e.committed.clusters.length} clusters were implanted`);
  cache.update(e.committed);
  // the measured implant: between existing clusters
  const evs = strokeEvents(e, 0, 1.2);
  const times: number[] = [];
  for (let run = 0; run < 23; run++) {
    for (const ev of evs.slice(0, -1)) e.handle(ev);
    const t0 = performance.now();
    e.handle(evs[evs.length - 1]!);
    cache.update(e.committed);
    const t1 = performance.now();
    if (e.lastStroke?.tool !== 'implant' || !e.lastStroke.changed)
      throw new Error(`the stroke did not implant: ${e.lastStroke?.message}`);
    if (run >= 3) times.push(t1 - t0); // 3 warm-up runs
    e.handle({ type: 'command', name: 'undo', t: (t += 1) });
    cache.update(e.committed);
  }
  return { implant_ms: median(times) };
}
