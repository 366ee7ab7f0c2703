// A growable ASCII byte buffer for writing large text exports quickly: numbers go straight in
// as digits, with no intermediate strings (USD and OBJ files of 100,000 strands are ~50 MB).
// Given a sink it streams: the exporter calls spill() between curves and the buffer stays
// about a megabyte whatever the file's size.
import type { ByteSink } from './sink.ts';

/** What a streaming writer gathers before handing it to its sink. */
export const SPILL_BYTES = 1 << 20;
// 0000..9999 as ASCII, four bytes each, and how many digits a 4-digit fraction keeps once its
// trailing zeros are dropped.
const DIGITS = new Uint8Array(40000);
const FRAC_LEN = new Uint8Array(10000);
for (let i = 0; i < 10000; i++) {
  const s = String(i).padStart(4, '0');
  for (let k = 0; k < 4; k++) DIGITS[i * 4 + k] = s.charCodeAt(k);
  FRAC_LEN[i] = s.replace(/0+$/, '').length;
}

/**
 * Writes x rounded to 4 decimals into b at n (room for 12 bytes assumed), returns the new end;
 * -1 when |x| is too large for this path (>= 200000) or not a number.
 */
function fastNum(b: Uint8Array, n: number, x: number): number {
  const a = x < 0 ? -x : x;
  if (!(a < 200000)) return -1;
  const r = (a * 10000 + 0.5) | 0; // fits an int32 below 214748
  if (r === 0) {
    b[n] = 48;
    return n + 1;
  }
  if (x < 0) b[n++] = 45;
  const ip = (r / 10000) | 0;
  const frac = r - ip * 10000;
  const o = ip << 2;
  if (ip >= 10000) {
    const hi = (ip / 10000) | 0,
      lo = (ip - hi * 10000) << 2;
    if (hi >= 10) b[n++] = DIGITS[(hi << 2) + 2]!;
    b[n++] = DIGITS[(hi << 2) + 3]!;
    b[n++] = DIGITS[lo]!;
    b[n++] = DIGITS[lo + 1]!;
    b[n++] = DIGITS[lo + 2]!;
    b[n++] = DIGITS[lo + 3]!;
  } else {
    if (ip >= 1000) b[n++] = DIGITS[o]!;
    if (ip >= 100) b[n++] = DIGITS[o + 1]!;
    if (ip >= 10) b[n++] = DIGITS[o + 2]!;
    b[n++] = DIGITS[o + 3]!;
  }
  if (frac !== 0) {
    b[n++] = 46;
    const len = FRAC_LEN[frac]!,
      f = frac << 2;
    b[n++] = DIGITS[f]!;
    if (len > 1) b[n++] = DIGITS[f + 1]!;
    if (len > 2) b[n++] = DIGITS[f + 2]!;
    if (len > 3) b[n++] = DIGITS[f + 3]!;
  }
  return n;
}

export class ByteWriter {
  private buf: Uint8Array;
  private n = 0;
  private handed = 0;
  private readonly sink: ByteSink | undefined;
  private readonly spillAt: number;

  /**
   * Without a sink the whole file stays in the buffer (bytes()); with one it streams (spill,
   * flush), handing on about `spillBytes` at a time (tests make it small to cut files often).
   */
  constructor(capacity = 1 << 16, sink?: ByteSink, spillBytes = SPILL_BYTES) {
    this.sink = sink;
    this.spillAt = Math.max(1, spillBytes);
    this.buf = new Uint8Array(Math.max(16, sink ? this.spillAt + (this.spillAt >> 2) : capacity));
  }

  /** Bytes in the buffer (not yet handed to the sink). */
  get length(): number {
    return this.n;
  }

  /** Bytes written so far, handed on or not: where the next byte lands in the file. */
  get position(): number {
    return this.handed + this.n;
  }

  /** With a sink, hands the buffer on once it holds spillBytes or more. Call it between writes. */
  spill(): this {
    if (this.n >= this.spillAt && this.sink) this.flush();
    return this;
  }

  /** With a sink, hands everything in the buffer on. */
  flush(): this {
    if (!this.sink || this.n === 0) return this;
    this.sink.write(this.buf.subarray(0, this.n));
    this.handed += this.n;
    this.n = 0;
    return this;
  }

  private ensure(k: number): void {
    if (this.n + k <= this.buf.length) return;
    let cap = this.buf.length * 2;
    while (cap < this.n + k) cap *= 2;
    const next = new Uint8Array(cap);
    next.set(this.buf.subarray(0, this.n));
    this.buf = next;
  }

  /** Writes a string of ASCII characters. */
  text(s: string): this {
    this.ensure(s.length);
    const b = this.buf;
    let n = this.n;
    for (let i = 0; i < s.length; i++) b[n++] = s.charCodeAt(i);
    this.n = n;
    return this;
  }

  byte(c: number): this {
    if (this.n >= this.buf.length) this.ensure(1);
    this.buf[this.n++] = c;
    return this;
  }

  /** A non-negative or negative integer (|i| < 2^53). */
  int(i: number): this {
    this.ensure(24);
    if (i < 0) {
      this.buf[this.n++] = 45;
      i = -i;
    }
    this.digits(i);
    return this;
  }

  private digits(v: number): void {
    // v is a non-negative integer
    const b = this.buf;
    if (v < 10) {
      b[this.n++] = 48 + v;
      return;
    }
    let len = 0;
    for (let t = v; t >= 1; t = Math.floor(t / 10)) len++;
    let p = this.n + len;
    this.n = p;
    while (v >= 1) {
      const q = Math.floor(v / 10);
      b[--p] = 48 + (v - q * 10);
      v = q;
    }
  }

  /**
   * A number rounded to 4 decimals (1 micrometre in cm), trailing zeros dropped. Numbers too big
   * for the fast path, or not finite, are written by String().
   */
  num(x: number): this {
    if (this.n + 24 > this.buf.length) this.ensure(24);
    const n = fastNum(this.buf, this.n, x);
    if (n < 0) return this.slowNum(x);
    this.n = n;
    return this;
  }

  /**
   * Points start..end (indices of xyz triples in a) as "(x, y, z), (x, y, z), ...": the hot loop
   * of the USD export, kept in locals.
   */
  vec3s(a: ArrayLike<number>, start: number, end: number): this {
    this.ensure((end - start) * 48);
    const b = this.buf;
    let n = this.n;
    for (let i = start; i < end; i++) {
      if (i > start) {
        b[n++] = 44;
        b[n++] = 32;
      }
      b[n++] = 40;
      for (let k = 0; k < 3; k++) {
        if (k) {
          b[n++] = 44;
          b[n++] = 32;
        }
        const x = a[i * 3 + k]!;
        const m = fastNum(b, n, x);
        if (m >= 0) n = m;
        else {
          this.n = n;
          this.slowNum(x);
          n = this.n;
        }
      }
      b[n++] = 41;
    }
    this.n = n;
    return this;
  }

  private slowNum(x: number): this {
    const a = Math.abs(x);
    if (!(a < 1e9)) return this.text(String(x));
    const r = Math.round(a * 10000);
    if (r === 0) return this.byte(48);
    if (x < 0) this.byte(45);
    const ip = Math.floor(r / 10000);
    this.int(ip);
    const frac = r - ip * 10000;
    if (frac !== 0) {
      this.byte(46);
      for (let k = 0; k < FRAC_LEN[frac]!; k++) this.byte(DIGITS[frac * 4 + k]!);
    }
    return this;
  }

  /** "(x, y, z)" with num(). */
  vec3(x: number, y: number, z: number): this {
    if (this.n + 80 > this.buf.length) this.ensure(80);
    const b = this.buf;
    b[this.n++] = 40;
    this.num(x);
    b[this.n++] = 44;
    b[this.n++] = 32;
    this.num(y);
    b[this.n++] = 44;
    b[this.n++] = 32;
    this.num(z);
    b[this.n++] = 41;
    return this;
  }

  /** Raw bytes (e.g. a row written once and repeated); a large run goes straight to the sink. */
  raw(bytes: Uint8Array): this {
    if (this.sink && bytes.length >= this.spillAt >> 2) {
      this.flush();
      this.sink.write(bytes);
      this.handed += bytes.length;
      return this;
    }
    this.ensure(bytes.length);
    const b = this.buf;
    let n = this.n;
    if (bytes.length < 128) for (let i = 0; i < bytes.length; i++) b[n++] = bytes[i]!;
    else {
      b.set(bytes, n);
      n += bytes.length;
    }
    this.n = n;
    return this;
  }

  /** The bytes in the buffer: the whole file without a sink (a view: the writer is done with once this is taken). */
  bytes(): Uint8Array {
    return this.buf.subarray(0, this.n);
  }

  toString(): string {
    return new TextDecoder().decode(this.buf.subarray(0, this.n));
  }
}
