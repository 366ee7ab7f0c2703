// Seeded PRNG (sfc32 seeded through splitmix32). The core never calls Math.random, so the same
// cluster and seed give the same strands, bit for bit, in Node and in every browser.
export interface Random {
  /** Uniform in [0, 1). */
  next(): number;
  /** Uniform 32-bit unsigned integer. */
  nextUint32(): number;
  /** Fills out with the next out.length values of next(), in order (fast path for bulk use). */
  fill(out: Float64Array): void;
}

function splitmix32(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x9e3779b9) >>> 0;
    let z = s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return (z ^ (z >>> 16)) >>> 0;
  };
}

export function createRandom(seed: number): Random {
  const init = splitmix32(seed);
  // State in a typed array: closure variables holding uint32 values above 2^31 would be boxed
  // on every write, which made each draw ten times slower.
  const st = new Int32Array(4);
  st[0] = init();
  st[1] = init();
  st[2] = init();
  st[3] = init();
  const nextUint32 = (): number => {
    const a = st[0]!,
      b = st[1]!,
      c = st[2]!,
      d = st[3]!;
    const t = (a + b + d) | 0;
    st[3] = (d + 1) | 0;
    st[0] = b ^ (b >>> 9);
    st[1] = (c + (c << 3)) | 0;
    const cr = (c << 21) | (c >>> 11);
    st[2] = (cr + t) | 0;
    return t >>> 0;
  };
  for (let i = 0; i < 12; i++) nextUint32();
  const fill = (out: Float64Array): void => {
    let a = st[0]!,
      b = st[1]!,
      c = st[2]!,
      d = st[3]!;
    for (let i = 0; i < out.length; i++) {
      const t = (a + b + d) | 0;
      d = (d + 1) | 0;
      a = b ^ (b >>> 9);
      b = (c + (c << 3)) | 0;
      c = (((c << 21) | (c >>> 11)) + t) | 0;
      out[i] = (t >>> 0) / 4294967296;
    }
    st[0] = a;
    st[1] = b;
    st[2] = c;
    st[3] = d;
  };
  return { nextUint32, next: () => nextUint32() / 4294967296, fill };
}

/** Mix two integers into a new seed (e.g. a cluster seed and a strand index). */
export function mixSeed(a: number, b: number): number {
  let h = (Math.imul(a >>> 0, 0x9e3779b1) ^ (b >>> 0)) >>> 0;
  h = Math.imul(h ^ (h >>> 15), 0x2c1b3c6d) >>> 0;
  h = Math.imul(h ^ (h >>> 12), 0x297a2d39) >>> 0;
  return (h ^ (h >>> 15)) >>> 0;
}
