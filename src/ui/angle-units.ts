/**
 * Degrees or radians, when a value looks like the other unit; and a huge angle in radians reduced
 * modulo 2π exactly (pure).
 */

const TWO_PI = 2 * Math.PI;

/**
 * A number typed or linked as degrees that looks like radians: not 0, at most 2π in size, and not a
 * whole number of degrees (`3.14159`, `1.5708`, `0.5`; never `45`, `-90` or `7.5`).
 */
export const looksLikeRadians = (deg: number): boolean =>
  deg !== 0 && Math.abs(deg) <= TWO_PI && !Number.isInteger(deg);

/**
 * A number typed as radians that looks like degrees: a whole number larger than 2π (`90`, `-180`, `45`; never `3` or
 * `1.5`).
 */
export const looksLikeDegrees = (rad: number): boolean => Number.isInteger(rad) && Math.abs(rad) > TWO_PI;

/** The fractions of π a degree field is asked about: π/12 … 2π. */
const DENOMINATORS = [1, 2, 3, 4, 6, 8, 12] as const;
/**
 * How near (radians) a typed number must be to k π / n to be read as it: `3.1416` and `3.14159` are π, `3.1` is not.
 */
const FRACTION_TOLERANCE_RAD = 5e-4;

/**
 * k π / n, smallest n first, that a number typed in degrees is within FRACTION_TOLERANCE_RAD of; null when none, or
 * when it does not look like radians.
 */
export function nearFractionOfPi(deg: number): { readonly k: number; readonly n: number } | null {
  if (!looksLikeRadians(deg)) return null;
  for (const n of DENOMINATORS) {
    const k = Math.round((deg * n) / Math.PI);
    if (k !== 0 && Math.abs(deg - (k * Math.PI) / n) <= FRACTION_TOLERANCE_RAD) return { k, n };
  }
  return null;
}

/** `π`, `-π/2`, `3π/4`: k π / n in lowest terms, as the angle fields read it. */
export function piText(k: number, n: number): string {
  const gcd = (a: number, b: number): number => (b === 0 ? Math.abs(a) : gcd(b, a % b));
  const g = gcd(k, n);
  const [kk, nn] = [k / g, n / g];
  const top = kk === 1 ? 'π' : kk === -1 ? '-π' : `${kk}π`;
  return nn === 1 ? top : `${top}/${nn}`;
}

/** Beyond this (radians), converting to degrees first loses the angle: x · 180/π is off by about x · 10⁻¹⁶ rad. */
export const EXACT_REDUCTION_ABOVE_RAD = 2 ** 16;

const PI_BITS = 1300; // 2π to this many bits covers any double: 2¹⁰²⁴ · 2⁵³ needs 1077, plus guard bits
let twoPiScaled: bigint | undefined;

/** ⌊2π · 2^PI_BITS⌋, by Machin's formula π = 16 atan(1/5) − 4 atan(1/239) in BigInt fixed point (computed once). */
function twoPi(): bigint {
  if (twoPiScaled !== undefined) return twoPiScaled;
  const guard = 32n;
  const one = 1n << (BigInt(PI_BITS) + guard);
  const atanInverse = (x: bigint) => {
    let term = one / x,
      sum = term,
      k = 1n;
    const x2 = x * x;
    while (term !== 0n) {
      term /= x2;
      k += 2n;
      sum += (k % 4n === 1n ? 1n : -1n) * (term / k);
    }
    return sum;
  };
  return (twoPiScaled = (2n * (16n * atanInverse(5n) - 4n * atanInverse(239n))) >> guard);
}

/**
 * x modulo 2π in [0, 2π), exactly as the double x is (to the last bit of the result): `1e300` is
 * 4.0993128230273539 rad, where converting to degrees first and reducing modulo 360° gives 3.0718
 * (180/π's rounding, times 10³⁰⁰).
 * The double is M · 2^E exactly; M · 2^E · 2^B ÷ ⌊2π · 2^B⌋ with B bits to spare.
 */
export function reduceRadians(x: number): number {
  if (!Number.isFinite(x)) return NaN;
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, Math.abs(x));
  const bits = view.getBigUint64(0);
  const biased = Number(bits >> 52n);
  const mantissa = (bits & ((1n << 52n) - 1n)) | (biased === 0 ? 0n : 1n << 52n);
  const exponent = (biased === 0 ? 1 : biased) - 1075; // |x| = mantissa · 2^exponent
  const scale = Math.max(0, exponent) + 53 + 64; // bits below the point kept through the division
  // small: plain arithmetic is exact enough
  if (scale > PI_BITS || exponent + scale < 0) return ((x % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
  const period = twoPi() >> BigInt(PI_BITS - scale); // ⌊2π · 2^scale⌋
  const scaled = mantissa << BigInt(exponent + scale); // |x| · 2^scale
  const rest = scaled % period; // |x| mod 2π, · 2^scale (off by at most |x|/2π units of 2^-scale)
  const r = Number(rest >> BigInt(scale - 60)) / 2 ** 60;
  const reduced = x < 0 && r !== 0 ? TWO_PI - r : r;
  return reduced >= TWO_PI ? 0 : reduced;
}
