// What the status line says after a stroke: the gesture read and the tool that acted, so that a
// misread stroke is noticed (and undone) at once. Pure, so it is tested in Node.
import type { Gesture } from './gestures/recognize.ts';
import type { Level } from './pressure.ts';

export interface Outcome {
  readonly gesture: Gesture;
  /** The tool the grammar chose; null when no tool takes this stroke. */
  readonly tool: string | null;
  readonly level: Level;
  /** Clusters the stroke added, changed or removed; undefined when not known. */
  readonly clusters?: number;
  /** False when the tool ran and changed nothing. */
  readonly changed?: boolean;
  /** What the engine said about the stroke (a refusal, a missing tool), if anything. */
  readonly message?: string | null;
  /** The stroke chose the colour for new clusters (it changes no cluster). */
  readonly colour?: boolean;
  /** Pins the stroke placed (above 0) or took away (below 0). */
  readonly pins?: number;
}

/**
 * "scribble -> frizz, level 2, 3 clusters"; "circle -> no tool, level 1"; "tap -> hairpin, level 1,
 * 1 cluster, 1 unpinned"; a message after a colon.
 */
export function outcomeText(o: Outcome): string {
  const parts = [`${o.gesture} -> ${o.tool ?? 'no tool'}`, `level ${o.level}`];
  if (o.tool !== null) {
    if (o.colour) parts.push('colour chosen');
    else if (o.changed === false || o.clusters === 0) parts.push('nothing changed');
    else if (o.clusters !== undefined) parts.push(`${o.clusters} ${o.clusters === 1 ? 'cluster' : 'clusters'}`);
    if (o.pins) parts.push(o.pins > 0 ? `${o.pins} pinned` : `${-o.pins} unpinned`);
  }
  const text = parts.join(', ');
  return o.message ? `${text}: ${o.message}` : text;
}
