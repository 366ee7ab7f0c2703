// Undo history as text, for autosave: every snapshot is a hairstyle, and snapshots share most
// of their clusters, so each distinct cluster object is written once and steps list indices.
// Reading it back shares them again, so unchanged clusters stay the same objects (the strand
// cache and the GPU upload rely on that identity).
import { z } from '../math/schema.ts';
import type { Cluster } from '../hair/cluster.ts';
import type { Hairstyle, SurfaceRef } from '../hair/hairstyle.ts';
import { clusterFromData, clusterSchema, overBudget, oversizedClusters } from '../hair/cluster-schema.ts';
import { parseJsonText } from './json-text.ts';
import { clusterJson, issuesText, PROJECT_LIMITS } from './project.ts';

export const HISTORY_FORMAT = 'hairsketch-history';
/** Undo and redo steps kept by autosave (each side), and distinct clusters over all of them. */
export const HISTORY_FILE_LIMITS = { steps: 100, clusters: 50_000 } as const;

export interface HistorySnapshot<T = Hairstyle> {
  readonly past: readonly T[];
  readonly present: T;
  readonly future: readonly T[];
}

export function encodeHistory(h: HistorySnapshot, steps: number = HISTORY_FILE_LIMITS.steps): string {
  // Drop the oldest undo steps and the farthest redo steps beyond the limit, or beyond the cluster budget.
  const past = h.past.slice(-steps);
  // Both lists keep the step nearest the present last (History pops from the end).
  const future = h.future.slice(-steps);
  const table = new Map<Cluster, number>();
  const lines: string[] = [];
  const ref = (s: Hairstyle): string =>
    JSON.stringify({
      nextId: s.nextId,
      clusters: s.clusters.map((c) => {
        let i = table.get(c);
        if (i === undefined) {
          i = table.size;
          table.set(c, i);
          lines.push(clusterJson(c));
        }
        return i;
      }),
    });
  const present = ref(h.present);
  const encode = (list: readonly Hairstyle[]): string[] => {
    const out: string[] = [];
    // nearest steps first, so the budget keeps the ones an undo reaches first
    for (let i = list.length - 1; i >= 0; i--) {
      if (table.size > HISTORY_FILE_LIMITS.clusters) break;
      out.unshift(ref(list[i]!));
    }
    return out;
  };
  const pastRefs = encode(past);
  const futureRefs = encode(future);
  return `{"format":"${HISTORY_FORMAT}","version":1,\n"clusters":[\n${lines.join(',\n')}\n],\n"past":[${pastRefs.join(',')}],\n"present":${present},\n"future":[${futureRefs.join(',')}]}\n`;
}

const stepSchema = z
  .object({
    nextId: z.number().int().min(1),
    clusters: z.array(z.number().int().min(0)).max(PROJECT_LIMITS.maxClusters),
  })
  .strict();
const historySchema = z
  .object({
    format: z.literal(HISTORY_FORMAT),
    version: z.literal(1),
    clusters: z.array(clusterSchema).max(HISTORY_FILE_LIMITS.clusters + PROJECT_LIMITS.maxClusters),
    past: z.array(stepSchema).max(HISTORY_FILE_LIMITS.steps),
    present: stepSchema,
    future: z.array(stepSchema).max(HISTORY_FILE_LIMITS.steps),
  })
  .strict();

export function decodeHistory(
  text: string,
  surface: SurfaceRef,
): { ok: true; history: HistorySnapshot } | { ok: false; error: string } {
  const json = parseJsonText(text);
  if (!json.ok) return { ok: false, error: `history: ${json.error}` };
  const raw = json.value;
  const big = oversizedClusters(
    (raw as { clusters?: unknown } | null)?.clusters,
    'history: clusters',
    HISTORY_FILE_LIMITS.clusters + PROJECT_LIMITS.maxClusters,
  );
  if (big) return { ok: false, error: big };
  const r = historySchema.safeParse(raw);
  if (!r.success)
    return {
      ok: false,
      error: `history: ${issuesText(raw, r.error.issues)}`,
    };
  const clusters = r.data.clusters.map(clusterFromData);
  const build = (s: z.infer<typeof stepSchema>, where: string): Hairstyle | string => {
    const out: Cluster[] = [];
    const seen = new Set<number>();
    for (const i of s.clusters) {
      const c = clusters[i];
      if (!c) return `${where}: cluster ${i} is not in the table`;
      if (seen.has(c.id) || c.id >= s.nextId) return `${where}: cluster id ${c.id} is repeated or not below nextId`;
      seen.add(c.id);
      out.push(c);
    }
    const over = overBudget(out);
    return over ? `${where}: ${over}` : { surface, clusters: out, nextId: s.nextId };
  };
  const all: Hairstyle[] = [];
  const steps = [...r.data.past, r.data.present, ...r.data.future];
  for (let i = 0; i < steps.length; i++) {
    const s = build(steps[i]!, `history step ${i}`);
    if (typeof s === 'string') return { ok: false, error: s };
    all.push(s);
  }
  const np = r.data.past.length;
  return { ok: true, history: { past: all.slice(0, np), present: all[np]!, future: all.slice(np + 1) } };
}
