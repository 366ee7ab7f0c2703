// After an implant: was its root outside the scalp region (below the hairline, on the face or the
// ears)? That is allowed (fur, beards), but the status line says so.
import type { StrokeOutcome } from '../core/engine/engine.ts';
import type { Hairstyle } from '../core/hair/hairstyle.ts';
import { scalpWeightOnFace } from '../core/surface/scalp.ts';
import type { Surface } from '../core/surface/surface.ts';

export const OUTSIDE_SCALP = 'outside the scalp';

/** The note for the last stroke, worked out once per stroke. */
export function scalpNote(): (stroke: StrokeOutcome | null, style: Hairstyle, surface: Surface) => string | null {
  let seen: StrokeOutcome | null = null;
  let note: string | null = null;
  return (stroke, style, surface) => {
    if (stroke === seen) return note;
    seen = stroke;
    note = null;
    if (stroke?.tool === 'implant' && stroke.changed) {
      // the implanted cluster has the newest id
      const c = style.clusters.find((k) => k.id === style.nextId - 1);
      if (c) {
        const hit = surface.closestPoint(c.points[0]!);
        if (scalpWeightOnFace(surface.mesh, hit.faceIndex, hit.point) < 0.5) note = OUTSIDE_SCALP;
      }
    }
    return note;
  };
}
