// A synthetic hairstyle of many full clusters, for benchmarks, CLI tests and round trips:
// roots spread over the top of a sphere standing in for a head (or on a given surface),
// each curve 2 cm segments out along the normal and then falling down.
import type { Cluster } from '../../src/core/hair/cluster.ts';
import { makeCluster } from '../../src/core/hair/cluster.ts';
import { SEGMENT_CM } from '../../src/core/hair/constants.ts';
import type { Hairstyle } from '../../src/core/hair/hairstyle.ts';
import { createRandom } from '../../src/core/math/random.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import { addScaled, normalize } from '../../src/core/math/vec3.ts';
import { createDefaultHead } from '../../src/core/surface/first-head.ts';
import { Surface } from '../../src/core/surface/surface.ts';
import { defaultCamera } from '../../src/core/view/camera.ts';
import type { Project } from '../../src/core/formats/project.ts';

export interface DemoOptions {
  readonly clusters: number;
  readonly points: number;
  readonly density?: number;
  readonly seed?: number;
  /** Where a root lands for an outward direction (default: a 9 cm sphere around (0, 6, 0)). */
  readonly root?: (dir: Vec3) => { point: Vec3; normal: Vec3 } | null;
}

const sphereRoot = (d: Vec3) => ({ point: addScaled([0, 6, 0], d, 9) as Vec3, normal: d });

let firstHead: Surface | undefined;
/**
 * Roots on the first default head itself (the closest point to the sphere's), for work that is
 * opened on its surface: the sphere's roots lie up to 2.3 cm off the head, and opening moves them.
 */
export const onFirstHead = (d: Vec3): { point: Vec3; normal: Vec3 } => {
  firstHead ??= new Surface(createDefaultHead());
  const hit = firstHead.closestPoint(sphereRoot(d).point);
  return { point: hit.point, normal: hit.normal };
};

export function demoClusters(o: DemoOptions): Cluster[] {
  const rnd = createRandom(o.seed ?? 7);
  const out: Cluster[] = [];
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let i = 0, k = 0; out.length < o.clusters && k < o.clusters * 4; k++) {
    // Fibonacci points over the upper 60% of the sphere.
    const y = 1 - (k + 0.5) / (o.clusters * 1.25);
    const r = Math.sqrt(Math.max(0, 1 - y * y));
    const dir = normalize([Math.cos(k * golden) * r, y, Math.sin(k * golden) * r]);
    const hit = (o.root ?? sphereRoot)(dir);
    if (!hit) continue;
    const pts: Vec3[] = [hit.point];
    let p = hit.point;
    for (let j = 1; j < o.points; j++) {
      const fall = Math.min(1, j / 4);
      const d = normalize([hit.normal[0] * (1 - fall), hit.normal[1] * (1 - fall) - fall, hit.normal[2] * (1 - fall)]);
      p = addScaled(p, d[0] === 0 && d[1] === 0 && d[2] === 0 ? [0, -1, 0] : d, SEGMENT_CM);
      pts.push(p);
    }
    i++;
    out.push(
      makeCluster({
        id: i,
        points: pts,
        twist: pts.map((_, j) => (j === 0 ? 0 : rnd.next() * 30)),
        density: o.density ?? 1,
        frizz: rnd.next() * 0.3,
        colour: [0.2 + rnd.next() * 0.5, 0.1 + rnd.next() * 0.3, 0.05 + rnd.next() * 0.1],
        pins: o.points > 4 ? [2] : [],
        rootNormal: hit.normal,
        seed: rnd.nextUint32(),
      }),
    );
  }
  return out;
}

export function demoProject(o: DemoOptions): Project {
  const clusters = demoClusters(o);
  const style: Hairstyle = { surface: { kind: 'default-head' }, clusters, nextId: clusters.length + 1 };
  return { style, camera: defaultCamera(), activeColour: [0.3, 0.2, 0.1] };
}
