// Test scenery for the sketch tests: a sphere "head" with an exact analytic distance field,
// so the interpreter can be tested without the default head.
import type { TriMesh } from '../../src/core/surface/mesh.ts';
import { Surface } from '../../src/core/surface/surface.ts';
import type { DistanceField } from '../../src/core/surface/distance-field.ts';
import type { Vec3 } from '../../src/core/math/vec3.ts';
import type { Sample } from '../../src/core/sketch/sample.ts';

export function sphereMesh(radius = 9, centre: Vec3 = [0, 6, 0], rings = 48, segments = 64): TriMesh {
  const pos: number[] = [];
  for (let i = 0; i <= rings; i++) {
    const th = (Math.PI * i) / rings;
    for (let j = 0; j < segments; j++) {
      const ph = (2 * Math.PI * j) / segments;
      pos.push(
        centre[0] + radius * Math.sin(th) * Math.cos(ph),
        centre[1] + radius * Math.cos(th),
        centre[2] + radius * Math.sin(th) * Math.sin(ph),
      );
    }
  }
  const idx: number[] = [];
  for (let i = 0; i < rings; i++) {
    for (let j = 0; j < segments; j++) {
      const a = i * segments + j,
        b = i * segments + ((j + 1) % segments);
      const c = a + segments,
        d = b + segments;
      // outward winding
      idx.push(a, b, c, b, d, c);
    }
  }
  return { positions: Float32Array.from(pos), indices: Uint32Array.from(idx) };
}

export function sphereField(radius = 9, centre: Vec3 = [0, 6, 0]): DistanceField {
  return {
    distance(x, y, z) {
      return Math.hypot(x - centre[0], y - centre[1], z - centre[2]) - radius;
    },
    gradient(x, y, z, out) {
      const dx = x - centre[0],
        dy = y - centre[1],
        dz = z - centre[2];
      const l = Math.hypot(dx, dy, dz) || 1;
      out[0] = dx / l;
      out[1] = dy / l;
      out[2] = dz / l;
      return l - radius;
    },
  };
}

let cached: { surface: Surface; field: DistanceField } | null = null;
export function sphereScene(): { surface: Surface; field: DistanceField } {
  cached ??= { surface: new Surface(sphereMesh()), field: sphereField() };
  return cached;
}

export const penSample = (x: number, y: number, pressure: number, t: number, eraser = false): Sample => ({
  x,
  y,
  pressure,
  pointerType: 'pen',
  eraser,
  t,
});

/** Samples along a polyline of pixel points, one every `step` px, at one pressure. */
export function penPath(points: readonly (readonly [number, number])[], pressure: number, step = 2, t0 = 0): Sample[] {
  const out: Sample[] = [];
  let t = t0;
  out.push(penSample(points[0]![0], points[0]![1], pressure, t));
  for (let i = 1; i < points.length; i++) {
    const [x0, y0] = points[i - 1]!,
      [x1, y1] = points[i]!;
    const n = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / step));
    for (let k = 1; k <= n; k++) {
      t += 8;
      out.push(penSample(x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n, pressure, t));
    }
  }
  return out;
}
