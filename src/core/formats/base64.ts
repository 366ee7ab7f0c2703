// Base64 of typed arrays, little-endian, the same in Node and the browser (no Buffer, no atob:
// both are slow or missing for tens of megabytes in one of the two).
const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const ENC = new Uint8Array(64);
const DEC = new Int16Array(256).fill(-1);
for (let i = 0; i < 64; i++) {
  ENC[i] = ALPHABET.charCodeAt(i);
  DEC[ALPHABET.charCodeAt(i)] = i;
}
const LITTLE = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/** The bytes of a Float32Array/Uint32Array in little-endian order. */
function leBytes(a: Float32Array | Uint32Array): Uint8Array {
  if (LITTLE) return new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  const out = new Uint8Array(a.byteLength);
  const dv = new DataView(out.buffer);
  for (let i = 0; i < a.length; i++) {
    if (a instanceof Float32Array) dv.setFloat32(i * 4, a[i]!, true);
    else dv.setUint32(i * 4, a[i]!, true);
  }
  return out;
}

export function encodeBase64(bytes: Uint8Array): string {
  const n = bytes.length;
  const out = new Uint8Array(Math.ceil(n / 3) * 4);
  let o = 0,
    i = 0;
  for (; i + 2 < n; i += 3) {
    const v = (bytes[i]! << 16) | (bytes[i + 1]! << 8) | bytes[i + 2]!;
    out[o++] = ENC[v >> 18]!;
    out[o++] = ENC[(v >> 12) & 63]!;
    out[o++] = ENC[(v >> 6) & 63]!;
    out[o++] = ENC[v & 63]!;
  }
  if (i < n) {
    const b1 = i + 1 < n ? bytes[i + 1]! : 0;
    const v = (bytes[i]! << 16) | (b1 << 8);
    out[o++] = ENC[v >> 18]!;
    out[o++] = ENC[(v >> 12) & 63]!;
    out[o++] = i + 1 < n ? ENC[(v >> 6) & 63]! : 61;
    out[o++] = 61; // '='
  }
  return new TextDecoder().decode(out);
}

/** Decodes base64 (no whitespace); null when the text is not base64. */
export function decodeBase64(text: string): Uint8Array | null {
  if (text.length % 4 !== 0) return null;
  let pad = 0;
  if (text.endsWith('==')) pad = 2;
  else if (text.endsWith('=')) pad = 1;
  const out = new Uint8Array((text.length / 4) * 3 - pad);
  let o = 0;
  const end = text.length - (pad ? 4 : 0);
  for (let i = 0; i < end; i += 4) {
    const a = DEC[text.charCodeAt(i) & 255]!,
      b = DEC[text.charCodeAt(i + 1) & 255]!;
    const c = DEC[text.charCodeAt(i + 2) & 255]!,
      d = DEC[text.charCodeAt(i + 3) & 255]!;
    if (
      (a | b | c | d) < 0 ||
      text.charCodeAt(i) > 127 ||
      text.charCodeAt(i + 1) > 127 ||
      text.charCodeAt(i + 2) > 127 ||
      text.charCodeAt(i + 3) > 127
    )
      return null;
    const v = (a << 18) | (b << 12) | (c << 6) | d;
    out[o++] = v >> 16;
    out[o++] = (v >> 8) & 255;
    out[o++] = v & 255;
  }
  if (pad) {
    const i = end;
    const a = DEC[text.charCodeAt(i) & 255]!,
      b = DEC[text.charCodeAt(i + 1) & 255]!;
    const c = pad === 1 ? DEC[text.charCodeAt(i + 2) & 255]! : 0;
    if ((a | b | c) < 0) return null;
    const v = (a << 18) | (b << 12) | (c << 6);
    out[o++] = v >> 16;
    if (pad === 1) out[o++] = (v >> 8) & 255;
  }
  return out;
}

export const encodeFloat32 = (a: Float32Array): string => encodeBase64(leBytes(a));
export const encodeUint32 = (a: Uint32Array): string => encodeBase64(leBytes(a));

function fromLe<T extends Float32Array | Uint32Array>(
  bytes: Uint8Array,
  make: (b: ArrayBuffer) => T,
  float: boolean,
): T {
  const copy = bytes.slice(); // own, aligned buffer
  if (LITTLE) return make(copy.buffer);
  const dv = new DataView(copy.buffer);
  const out = make(new ArrayBuffer(copy.length));
  for (let i = 0; i < out.length; i++) out[i] = float ? dv.getFloat32(i * 4, true) : dv.getUint32(i * 4, true);
  return out;
}

/** Decodes base64 into a Float32Array; null when not base64 or not a whole number of floats. */
export function decodeFloat32(text: string): Float32Array | null {
  const b = decodeBase64(text);
  return b && b.length % 4 === 0 ? fromLe(b, (x) => new Float32Array(x), true) : null;
}

export function decodeUint32(text: string): Uint32Array | null {
  const b = decodeBase64(text);
  return b && b.length % 4 === 0 ? fromLe(b, (x) => new Uint32Array(x), false) : null;
}
