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
  const len = bytes.length;
  const blocks = len >>> 4;
  let h1 = seed | 0,
    h2 = h1,
    h3 = h1,
    h4 = h1;
  // Aligned input (typed arrays the exporter made) is read as 32-bit words; otherwise copy once.
  const aligned = bytes.byteOffset % 4 === 0;
  const words = aligned
    ? new Uint32Array(bytes.buffer, bytes.byteOffset, blocks * 4)
    : new Uint32Array(bytes.slice(0, blocks * 16).buffer);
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
  const t = blocks * 16;
  const tail = [0, 0, 0, 0];
  for (let i = t; i < len; i++) tail[(i - t) >> 2]! |= bytes[i]! << (((i - t) & 3) * 8);
  if (len > t) {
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
