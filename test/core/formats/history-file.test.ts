import { describe, expect, it } from 'vitest';
import { withChanges } from '../../../src/core/hair/cluster.ts';
import type { Hairstyle } from '../../../src/core/hair/hairstyle.ts';
import { demoProject } from '../../support/demo-project.ts';
import { decodeHistory, encodeHistory, HISTORY_FILE_LIMITS } from '../../../src/core/formats/history-file.ts';

const surface = { kind: 'default-head' } as const;
function steps(n: number): Hairstyle[] {
  const base = demoProject({ clusters: 6, points: 5 }).style;
  const out: Hairstyle[] = [{ ...base, clusters: [] }];
  let s = base;
  out.push(s);
  for (let i = 0; i < n; i++) {
    const k = i % s.clusters.length;
    s = { ...s, clusters: s.clusters.map((c, j) => (j === k ? withChanges(c, { density: (i % 10) / 10 }) : c)) };
    out.push(s);
  }
  return out;
}

describe('history for autosave', () => {
  it('round-trips past, present and future, with clusters shared between steps as before', () => {
    const all = steps(12);
    const h = { past: all.slice(0, 8), present: all[8]!, future: all.slice(9).reverse() };
    const text = encodeHistory(h);
    const r = decodeHistory(text, surface);
    if (!r.ok) throw new Error(r.error);
    expect(r.history).toEqual(h);
    // a cluster unchanged between two steps is one object after loading, as it was before
    for (let i = 1; i < h.past.length; i++)
      h.past[i]!.clusters.forEach((c, j) => {
        const same = h.past[i - 1]!.clusters[j] === c;
        expect(r.history.past[i - 1]!.clusters[j] === r.history.past[i]!.clusters[j]).toBe(same);
      });
    expect(encodeHistory(r.history)).toBe(text);
  });

  it('keeps only the nearest steps on each side', () => {
    const all = steps(HISTORY_FILE_LIMITS.steps + 30);
    const h = { past: all.slice(0, -1), present: all[all.length - 1]!, future: [] };
    const r = decodeHistory(encodeHistory(h), surface);
    if (!r.ok) throw new Error(r.error);
    expect(r.history.past.length).toBe(HISTORY_FILE_LIMITS.steps);
    expect(r.history.past[HISTORY_FILE_LIMITS.steps - 1]).toEqual(h.past[h.past.length - 1]);
  });

  it('refuses a damaged history with a message', () => {
    const text = encodeHistory({ past: [], present: steps(1)[1]!, future: [] });
    const r = decodeHistory(
      text.replace('"present":{"nextId":7,"clusters":[0', '"present":{"nextId":7,"clusters":[99'),
      surface,
    );
    expect(r).toEqual({ ok: false, error: 'history step 0: cluster 99 is not in the table' });
    const t = decodeHistory(text.replace('"density":1', '"density":"x"'), surface);
    expect(t.ok).toBe(false);
    if (!t.ok) expect(t.error).toContain('history: clusters[0].density: expected number, got a string');
  });
});
