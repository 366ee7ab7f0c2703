// A 128-bit digest of a byte run (MurmurHash3's x86 128-bit mixing, 32-bit arithmetic so it is
// fast in JavaScript). Alembic stores one in front of every array sample and hashes of every
// property and object; readers only compare them for equality (to share identical samples), so
// any well-mixed 128-bit function serves.
const C1 = 0x239b961b,
  C2 = 0xab0e9789,
  C3 = 0x38b34ae5,
  C4 = 0xa1e38b93;

const rotl = (x: number, r: number): number => (x << r) | (x >>> (32 - r));

function fmix(h: number): number {
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  return h ^ (h >>> 16);
}

/** 16 bytes: the digest of `bytes` (any alignment) under `seed`. */
export function digest128(bytes: Uint8Array, seed = 0): Uint8Array {
  return new Digest128(seed).update(bytes).finish();
}

/**
 * The same digest over bytes that come in parts (a property written cluster by cluster):
 * update with each part in order, then finish; equal to digest128 of the parts joined.
 */
export class Digest128 {
  private readonly h = new Int32Array(4);
  /** Bytes of a block not yet full (parts need not end on a 16-byte boundary). */
  private readonly pending = new Uint8Array(16);
  private pendingLength = 0;
  private total = 0;

  constructor(seed = 0) {
    this.h.fill(seed | 0);
  }

  update(bytes: Uint8Array): this {
    let from = 0;
    this.total += bytes.length;
    if (this.pendingLength > 0) {
      from = Math.min(bytes.length, 16 - this.pendingLength);
      this.pending.set(bytes.subarray(0, from), this.pendingLength);
      this.pendingLength += from;
      if (this.pendingLength < 16) return this;
      this.blocks(new Uint32Array(this.pending.buffer), 1);
      this.pendingLength = 0;
    }
    const rest = bytes.subarray(from);
    const blocks = rest.length >>> 4;
    if (blocks > 0) {
      // Aligned input (typed arrays the exporter made) is read as 32-bit words; otherwise copy once.
      const words =
        rest.byteOffset % 4 === 0
          ? new Uint32Array(rest.buffer, rest.byteOffset, blocks * 4)
          : new Uint32Array(rest.slice(0, blocks * 16).buffer);
      this.blocks(words, blocks);
    }
    const tail = rest.subarray(blocks * 16);
    this.pending.set(tail, 0);
    this.pendingLength = tail.length;
    return this;
  }

  private blocks(words: Uint32Array, blocks: number): void {
    let h1 = this.h[0]!,
      h2 = this.h[1]!,
      h3 = this.h[2]!,
      h4 = this.h[3]!;
    for (let i = 0; i < blocks * 4; i += 4) {
      let k1 = words[i]!,
        k2 = words[i + 1]!,
        k3 = words[i + 2]!,
        k4 = words[i + 3]!;
      k1 = Math.imul(rotl(Math.imul(k1, C1), 15), C2);
      h1 ^= k1;
      h1 = (Math.imul(rotl(h1, 19) + h2, 5) + 0x561ccd1b) | 0;
      k2 = Math.imul(rotl(Math.imul(k2, C2), 16), C3);
      h2 ^= k2;
      h2 = (Math.imul(rotl(h2, 17) + h3, 5) + 0x0bcaa747) | 0;
      k3 = Math.imul(rotl(Math.imul(k3, C3), 17), C4);
      h3 ^= k3;
      h3 = (Math.imul(rotl(h3, 15) + h4, 5) + 0x96cd1c35) | 0;
      k4 = Math.imul(rotl(Math.imul(k4, C4), 18), C1);
      h4 ^= k4;
      h4 = (Math.imul(rotl(h4, 13) + h1, 5) + 0x32ac3b17) | 0;
    }
    this.h[0] = h1;
    this.h[1] = h2;
    this.h[2] = h3;
    this.h[3] = h4;
  }

  /** The 16 digest bytes of everything given to update. */
  finish(): Uint8Array {
    let h1 = this.h[0]!,
      h2 = this.h[1]!,
      h3 = this.h[2]!,
      h4 = this.h[3]!;
    const len = this.total;
    const tail = [0, 0, 0, 0];
    for (let i = 0; i < this.pendingLength; i++) tail[i >> 2]! |= this.pending[i]! << ((i & 3) * 8);
    if (this.pendingLength > 0) {
      h4 ^= Math.imul(rotl(Math.imul(tail[3]!, C4), 18), C1);
      h3 ^= Math.imul(rotl(Math.imul(tail[2]!, C3), 17), C4);
      h2 ^= Math.imul(rotl(Math.imul(tail[1]!, C2), 16), C3);
      h1 ^= Math.imul(rotl(Math.imul(tail[0]!, C1), 15), C2);
    }
    h1 ^= len;
    h2 ^= len;
    h3 ^= len;
    h4 ^= len;
    h1 = (h1 + h2 + h3 + h4) | 0;
    h2 = (h2 + h1) | 0;
    h3 = (h3 + h1) | 0;
    h4 = (h4 + h1) | 0;
    h1 = fmix(h1);
    h2 = fmix(h2);
    h3 = fmix(h3);
    h4 = fmix(h4);
    h1 = (h1 + h2 + h3 + h4) | 0;
    h2 = (h2 + h1) | 0;
    h3 = (h3 + h1) | 0;
    h4 = (h4 + h1) | 0;
    const out = new Uint8Array(16);
    const v = new DataView(out.buffer);
    v.setUint32(0, h1 >>> 0, true);
    v.setUint32(4, h2 >>> 0, true);
    v.setUint32(8, h3 >>> 0, true);
    v.setUint32(12, h4 >>> 0, true);
    return out;
  }
}
