import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createRandom } from '../../../../src/core/math/random.ts';
import type { Sample, Stroke } from '../../../../src/core/sketch/sample.ts';
import {
  type Gesture,
  classify,
  features,
  recognize,
  recognizeWithScores,
} from '../../../../src/core/sketch/gestures/recognize.ts';
import { synthStroke } from '../../../support/synth.ts';
import { runs } from '../../../support/fc-runs.ts';

const KINDS: readonly Gesture[] = ['tap', 'straight', 'smooth', 'circle', 'twirl', 'scribble'];
const SHAPES: readonly Gesture[] = ['straight', 'smooth', 'circle', 'twirl', 'scribble'];

const sample = (x: number, y: number, t = 0): Sample => ({ x, y, t, pressure: 0.4, pointerType: 'pen', eraser: false });
const strokeOf = (samples: Sample[]): Stroke => ({ samples, eraser: false, level: 1 });

/** Move every sample: rotate by a about the origin, scale by s, then translate. */
function transform(st: Stroke, a: number, s: number, dx: number, dy: number): Stroke {
  const c = Math.cos(a);
  const n = Math.sin(a);
  return {
    ...st,
    samples: st.samples.map((p) => ({ ...p, x: s * (p.x * c - p.y * n) + dx, y: s * (p.x * n + p.y * c) + dy })),
  };
}

describe('recognize on clean shapes', () => {
  it('names each kind of clean stroke, at sizes across the range', () => {
    for (const kind of KINDS) {
      const r = createRandom(100 + KINDS.indexOf(kind));
      for (let k = 0; k < 40; k++) expect(recognize(synthStroke(kind, r, { noise: 0 }), 'hooks-off'), kind).toBe(kind);
    }
  });

  it('tells circle and twirl apart, both directions', () => {
    const r = createRandom(7);
    for (const direction of [1, -1] as const) {
      for (let loops = 1; loops <= 4; loops++) {
        expect(recognize(synthStroke('circle', r, { noise: 0, direction, loops, size: 120 }), 'hooks-off')).toBe(
          'circle',
        );
      }
      for (let loops = 2; loops <= 5; loops++) {
        expect(recognize(synthStroke('twirl', r, { noise: 0, direction, loops, size: 60 }), 'hooks-off')).toBe('twirl');
      }
    }
  });

  it('does not change under translation, rotation and scale (property)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...SHAPES),
        fc.integer({ min: 1, max: 1_000_000 }),
        fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }),
        fc.double({ min: 0.5, max: 2, noNaN: true }),
        fc.double({ min: -2000, max: 2000, noNaN: true }),
        fc.double({ min: -2000, max: 2000, noNaN: true }),
        (kind, seed, a, s, dx, dy) => {
          // Sizes in the middle of the range, so that scaling keeps them inside it.
          const size = kind === 'twirl' ? 50 : kind === 'scribble' ? 60 : 200;
          const st = synthStroke(kind, createRandom(seed), { noise: 0, size, origin: [0, 0] });
          expect(recognize(st, 'hooks-off')).toBe(kind);
          expect(recognize(transform(st, a, s, dx, dy), 'hooks-off')).toBe(kind);
        },
      ),
      { numRuns: runs(150) },
    );
  });
});

/** Samples along pts with uneven timing (slow start) and seeded jitter of about `jit` px. */
function drawn(pts: readonly [number, number][], jit: number, seed: number): Stroke {
  const r = createRandom(seed);
  let t = 0;
  return strokeOf(
    pts.map(([x, y], k) => {
      t += k < 5 ? 20 : 6 + 6 * r.next();
      return sample(x + jit * (2 * r.next() - 1), y + jit * (2 * r.next() - 1), t);
    }),
  );
}

const range = (n: number): number[] => Array.from({ length: n }, (_, k) => k);

describe('recognize on hand-built strokes with hooks, drift and jitter', () => {
  it('a line with a hook at the end is straight', () => {
    const line = range(60).map((k) => [100 + k * 4, 300 + k * 0.5] as [number, number]);
    // A 12 px hook turning back by about 120 degrees.
    const hook = range(6).map((k) => {
      const a = (k + 1) * 0.35;
      return [336 + 2 * Math.cos(a) * 6, 329.5 + 2 * Math.sin(a) * 4] as [number, number];
    });
    for (let seed = 1; seed <= 5; seed++)
      expect(recognize(drawn([...line, ...hook], 1, seed), 'hooks-off')).toBe('straight');
  });

  it('arcs, an S and a U are smooth', () => {
    const u = range(60).map(
      (k) => [200 + 80 * Math.cos(Math.PI * (k / 59)), 200 + 120 * Math.sin(Math.PI * (k / 59))] as [number, number],
    );
    const sCurve = range(80).map((k) => [100 + k * 4, 200 + 40 * Math.sin((2 * Math.PI * k) / 79)] as [number, number]);
    const arc = range(50).map(
      (k) => [300 + 150 * Math.cos(1.4 * (k / 49)), 300 + 150 * Math.sin(1.4 * (k / 49))] as [number, number],
    );
    for (const shape of [u, sCurve, arc])
      for (let seed = 1; seed <= 3; seed++) expect(recognize(drawn(shape, 1, seed), 'hooks-off')).toBe('smooth');
  });

  it('two drifting loops round one centre are a circle; loops that travel are a twirl', () => {
    const circle = range(181).map((k) => {
      const a = (4 * Math.PI * k) / 180;
      return [400 + 6 * (k / 90) + 70 * Math.cos(a), 300 + 70 * Math.sin(a)] as [number, number];
    });
    const twirl = range(241).map((k) => {
      const a = (8 * Math.PI * k) / 240;
      return [200 + k * 1.2 + 35 * Math.cos(a), 300 + 35 * Math.sin(a)] as [number, number];
    });
    for (let seed = 1; seed <= 5; seed++) {
      expect(recognize(drawn(circle, 1.5, seed), 'hooks-off')).toBe('circle');
      expect(recognize(drawn(twirl, 1.5, seed), 'hooks-off')).toBe('twirl');
    }
  });

  it('a quick zigzag is a scribble', () => {
    const zig: [number, number][] = [];
    for (let leg = 0; leg < 9; leg++) {
      for (let k = 0; k < 6; k++) zig.push([300 + leg * 8 + (k * 8) / 6, 300 + (leg % 2 ? 30 - k * 10 : -30 + k * 10)]);
    }
    for (let seed = 1; seed <= 5; seed++) expect(recognize(drawn(zig, 1, seed), 'hooks-off')).toBe('scribble');
  });
});

describe('recognize on bad input', () => {
  it('empty, one-point, NaN and still strokes are taps', () => {
    expect(recognize(strokeOf([]), 'hooks-off')).toBe('tap');
    expect(recognize(strokeOf([sample(10, 10)]), 'hooks-off')).toBe('tap');
    expect(recognize(strokeOf([sample(NaN, 10), sample(Infinity, 0), sample(5, -Infinity)]), 'hooks-off')).toBe('tap');
    expect(recognize(strokeOf(Array.from({ length: 50 }, (_, k) => sample(300, 300, k * 8))), 'hooks-off')).toBe('tap');
    expect(recognize({ samples: undefined as unknown as Sample[], eraser: false, level: 1 }, 'hooks-off')).toBe('tap');
  });

  it('NaN samples inside a real stroke are skipped', () => {
    const line = Array.from({ length: 40 }, (_, k) => sample(k * 5, 100, k * 8));
    line.splice(10, 0, sample(NaN, NaN, 80));
    line.splice(20, 0, sample(Infinity, 3, 160));
    expect(recognize(strokeOf(line), 'hooks-off')).toBe('straight');
  });

  it('a huge stroke of scattered off-canvas samples still gives a gesture (paths are capped in points)', () => {
    const r = createRandom(9);
    const wild = strokeOf(
      Array.from({ length: 2000 }, (_, k) => sample((r.next() - 0.5) * 2e6, (r.next() - 0.5) * 2e6, k)),
    );
    expect(KINDS).toContain(recognize(wild, 'hooks-off'));
  });

  it('two far-apart samples are a straight stroke', () => {
    expect(recognize(strokeOf([sample(0, 0), sample(200, 50, 30)]), 'hooks-off')).toBe('straight');
  });

  it('arbitrary samples never throw and give a gesture (property)', () => {
    const num = fc.oneof(fc.double({ min: -5000, max: 5000 }), fc.constantFrom(NaN, Infinity, -Infinity, 0));
    fc.assert(
      fc.property(fc.array(fc.tuple(num, num, num), { maxLength: 120 }), (raw) => {
        const st = strokeOf(raw.map(([x, y, t]) => sample(x, y, t)));
        const g = recognize(st, 'hooks-off');
        expect(KINDS).toContain(g);
        const r = recognizeWithScores(st, 'hooks-off');
        expect(r.gesture).toBe(g);
        if (r.features)
          for (const [k, v] of Object.entries(r.features)) if (k !== 'retrace') expect(Number.isNaN(v), k).toBe(false);
      }),
      { numRuns: runs(300) },
    );
  });
});

describe('recognizeWithScores', () => {
  it('reports the features it decided on', () => {
    const r = createRandom(3);
    const circle = recognizeWithScores(
      synthStroke('circle', r, { noise: 0, loops: 2, size: 200, direction: 1 }),
      'hooks-off',
    );
    expect(circle.gesture).toBe('circle');
    expect(circle.features!.turns).toBeGreaterThan(1.5);
    expect(circle.features!.retrace).toBeLessThan(0.1);
    const line = recognizeWithScores(synthStroke('straight', r, { noise: 0, size: 300 }), 'hooks-off');
    expect(line.features!.straightness).toBeGreaterThan(0.99);
    expect(line.features!.crossings).toBe(0);
    expect(recognizeWithScores(strokeOf([]), 'hooks-off').features).toBeNull();
  });
});

describe('recognize skips what the decision does not use', () => {
  it('self-crossings are counted only when asked for, and the gesture is the same either way', () => {
    const r = createRandom(31);
    for (const kind of SHAPES) {
      for (let k = 0; k < 20; k++) {
        const s = synthStroke(kind, r, { loops: 1 + (k % 6) });
        const full = features(s)!;
        const lean = features(s, false)!;
        expect(Number.isFinite(full.crossings)).toBe(true);
        expect(lean.crossings).toBeNaN();
        expect({ ...lean, crossings: full.crossings }).toEqual(full);
        expect(recognize(s, 'hooks-off')).toBe(classify(full, 'hooks-off'));
      }
    }
  });
});
