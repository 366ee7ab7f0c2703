// acos and cbrt from + - * / and sqrt only (each correctly rounded by IEEE 754), so the results
// are the same bits in every JavaScript engine: Chromium and Node round Math.acos and Math.cbrt
// differently in the last bit for a few percent of inputs, which moved a loaded mesh's distance
// field, and so the hair on it, by 1e-14 cm between the page and a replay in Node.
// Accurate to a few units in the last place.

const PI = 3.141592653589793;
const PI_2 = 1.5707963267948966;
const PI_6 = 0.5235987755982989;
const SQRT3 = 1.7320508075688772;
const TAN_PI_12 = 0.2679491924311227;

/** atan on [0, tan(pi/12)]: its Taylor series, to t^27 (the next term is below 1e-17). */
function atanSmall(t: number): number {
  const z = t * t;
  let s = 0;
  for (let k = 27; k >= 3; k -= 2) s = z * ((k & 2 ? -1 : 1) / k + s);
  return t + t * s;
}

/** atan(x) for x >= 0. */
function atanPositive(x: number): number {
  if (x > 1) return PI_2 - atanPositive(1 / x);
  // tan(a - pi/6) = (x sqrt 3 - 1) / (x + sqrt 3) brings x below tan(pi/12)
  if (x > TAN_PI_12) return PI_6 + atanSmall((x * SQRT3 - 1) / (x + SQRT3));
  return atanSmall(x);
}

/** atan2 with Math.atan2's quadrants for finite arguments (NaN for NaN). */
export function exactAtan2(y: number, x: number): number {
  if (Number.isNaN(x) || Number.isNaN(y)) return NaN;
  if (x === 0 && y === 0) return Object.is(x, -0) ? (Object.is(y, -0) ? -PI : PI) : y;
  const ay = Math.abs(y),
    ax = Math.abs(x);
  let a: number;
  if (ax === Infinity || ay === Infinity) a = ax === ay ? PI / 4 : ax === Infinity ? 0 : PI_2;
  else a = ay <= ax ? atanPositive(ay / ax) : PI_2 - atanPositive(ax / ay);
  if (x < 0 || Object.is(x, -0)) a = PI - a;
  return y < 0 || Object.is(y, -0) ? -a : a;
}

/** acos(x) for x in [-1, 1]; NaN outside it. */
export function exactAcos(x: number): number {
  if (!(x >= -1 && x <= 1)) return NaN;
  return exactAtan2(Math.sqrt((1 - x) * (1 + x)), x);
}

/** The real cube root (sign kept, 0, infinities and NaN as Math.cbrt). */
export function exactCbrt(x: number): number {
  if (x === 0 || !Number.isFinite(x)) return x;
  let a = Math.abs(x);
  // bring a into [1, 8) by exact powers of 8, then Newton from 1.5 (quadratic: 7 steps suffice)
  let scale = 1;
  while (a >= 8) {
    a /= 8;
    scale *= 2;
  }
  while (a < 1) {
    a *= 8;
    scale /= 2;
  }
  let y = 1.5;
  for (let i = 0; i < 7; i++) y -= (y * y * y - a) / (3 * y * y);
  const r = y * scale;
  return x < 0 ? -r : r;
}

const LN2_HI = 0.6931471803691238; // ln 2 split so that n * LN2_HI is exact
const LN2_LO = 1.9082149292705877e-10;

/** 2^n for an integer n in [-1074, 1023], by exact products of powers of two. */
function pow2(n: number): number {
  let r = 1,
    b = n < 0 ? 0.5 : 2;
  for (let k = Math.abs(n); k > 0; k >>= 1) {
    if (k & 1) r *= b;
    b *= b;
  }
  return r;
}

/**
 * e^x from + - * / only, so every engine gives the same bits where Math.exp may differ in the
 * last one (the wheel's zoom factor): x = n ln 2 + r with |r| <= ln 2 / 2, e^r by its Taylor
 * series to r^20 (Horner; the next term is below 1e-22), times 2^n.
 */
export function exactExp(x: number): number {
  if (Number.isNaN(x)) return x;
  if (x > 709.78) return Infinity;
  if (x < -745.2) return 0;
  const n = Math.round(x / Math.LN2);
  const r = x - n * LN2_HI - n * LN2_LO;
  let s = 1;
  for (let k = 20; k >= 1; k--) s = 1 + (r / k) * s;
  // two steps where 2^n alone would leave the double range
  return n > 1000 ? s * pow2(n - 1000) * pow2(1000) : n < -1000 ? s * pow2(n + 1000) * pow2(-1000) : s * pow2(n);
}
