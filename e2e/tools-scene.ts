// A small starting hairstyle on the default head for the styling-tool browser tests, built in
// Node and loaded into the page as a session log's starting style: clusters hanging from both
// sides of the head (two on the right, one behind the other as seen from the front) and a fringe.
import type { Cluster } from '../src/core/hair/cluster.ts';
import { makeCluster } from '../src/core/hair/cluster.ts';
import type { Hairstyle } from '../src/core/hair/hairstyle.ts';
import type { Vec3 } from '../src/core/math/vec3.ts';
import { addScaled, normalize } from '../src/core/math/vec3.ts';
import { defaultSurface } from '../src/core/surface/default-heads.ts';
import { defaultCamera, type Camera } from '../src/core/view/camera.ts';
import { SESSION_FORMAT, SESSION_VERSION, type SessionLog } from '../src/core/formats/session-log.ts';

export const VIEW = { width: 640, height: 480 };
export const camera: Camera = defaultCamera(VIEW.width, VIEW.height);

/** A cluster from the head point hit by the ray, out 2 cm along the normal, then hanging down (exact 2 cm steps, kept 0.6 cm off the head). */
function hanging(id: number, origin: Vec3, dir: Vec3, segments: number, extra: Partial<Cluster> = {}): Cluster {
  const { surface, field } = defaultSurface('first');
  const hit = surface.raycast(origin, dir);
  if (!hit) throw new Error(`scene: no head along the ray from ${origin}`);
  const pts: Vec3[] = [hit.point, addScaled(hit.point, hit.normal, 2)];
  const g = [0, 0, 0];
  while (pts.length <= segments) {
    const prev = pts[pts.length - 1]!;
    field.gradient(prev[0], prev[1], prev[2], g);
    const out = normalize([g[0]!, 0, g[2]!]);
    let next = addScaled(prev, [0, -1, 0], 2);
    for (let t = 0.25; t <= 4 && field.distance(next[0], next[1], next[2]) < 0.6; t += 0.25) {
      next = addScaled(prev, normalize(addScaled([0, -1, 0], out, t)), 2);
    }
    pts.push(next);
  }
  return makeCluster({ id, points: pts, rootNormal: hit.normal, density: 0.5, ...extra });
}

export function startingStyle(): Hairstyle {
  const clusters = [
    hanging(1, [60, 10, 3], [-1, 0, 0], 12), // right side, front
    hanging(2, [60, 10, -3], [-1, 0, 0], 12), // right side, behind cluster 1 as seen from the front
    hanging(3, [-60, 10, 0], [1, 0, 0], 12), // left side
    hanging(4, [0, 60, 6], [0, -1, 0], 6), // fringe over the forehead
  ];
  return { surface: { kind: 'default-head' }, clusters, nextId: 5 };
}

export function startingLog(style: Hairstyle = startingStyle()): SessionLog {
  return {
    format: SESSION_FORMAT,
    version: SESSION_VERSION,
    viewport: VIEW,
    camera,
    settings: { level: 1, eraser: false, activeColour: [0.16, 0.1, 0.06] },
    style,
    events: [],
  };
}
