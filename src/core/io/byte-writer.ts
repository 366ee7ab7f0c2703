// A growable ASCII byte buffer for writing large text exports quickly: numbers go straight in
// as digits, with no intermediate strings (USD and OBJ files of 100,000 strands are ~50 MB).
export class ByteWriter {
  private buf: Uint8Array;
  private n = 0;

  constructor(capacity = 1 << 16) {
    this.buf = new Uint8Array(Math.max(16, capacity));
  }

  get length(): number {
    return this.n;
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
    this.ensure(1);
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
    const a = Math.abs(x);
    if (!(a < 1e9)) return this.text(String(x));
    const r = Math.round(a * 10000);
    this.ensure(24);
    if (r === 0) {
      this.buf[this.n++] = 48;
      return this;
    }
    if (x < 0) this.buf[this.n++] = 45;
    const ip = Math.floor(r / 10000);
    let frac = r - ip * 10000;
    this.digits(ip);
    if (frac !== 0) {
      const b = this.buf;
      b[this.n++] = 46;
      let places = 4;
      while (frac % 10 === 0) {
        frac /= 10;
        places--;
      }
      let p = this.n + places;
      this.n = p;
      for (let k = 0; k < places; k++) {
        const q = Math.floor(frac / 10);
        b[--p] = 48 + (frac - q * 10);
        frac = q;
      }
    }
    return this;
  }

  /** The bytes written so far (a view: the writer is done with once this is taken). */
  bytes(): Uint8Array {
    return this.buf.subarray(0, this.n);
  }

  toString(): string {
    return new TextDecoder().decode(this.buf.subarray(0, this.n));
  }
}
