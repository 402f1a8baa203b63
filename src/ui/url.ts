/** Reading and writing URL parameters: validating, with the reason for each one ignored. */
import { parseNumbers } from './parse';
import type { Ignored } from './page';
import { codeNumber } from './readout';

export class ParamReader {
  readonly ignored: Ignored[] = [];
  constructor(private readonly params: URLSearchParams) {}

  /** `count` finite numbers, each within [min, max]; else the fallback and a notice. */
  numbers(name: string, count: number, fallback: readonly number[], min = -1e6, max = 1e6): number[] {
    const text = this.params.get(name);
    if (text === null) return [...fallback];
    const parsed = parseNumbers(text, count, 'en'); // URLs: dot decimals, commas between, whatever the page's language
    if (!parsed.ok || parsed.values.some((x) => x < min || x > max)) {
      const range = { min: codeNumber(min).replace('-', '−'), max: codeNumber(max).replace('-', '−') };
      this.ignored.push({
        name,
        reason:
          count === 1 ? { key: 'reason.number', vars: range } : { key: 'reason.numbers', vars: { count, ...range } },
      });
      return [...fallback];
    }
    return parsed.values;
  }

  /** One of `allowed`, else the fallback and a notice. */
  oneOf<T extends string>(name: string, allowed: readonly T[], fallback: T): T {
    const text = this.params.get(name);
    if (text === null) return fallback;
    if ((allowed as readonly string[]).includes(text)) return text as T;
    this.ignored.push({ name, reason: { key: 'reason.oneOf', vars: { allowed: allowed.slice(0, 24).join(', ') } } });
    return fallback;
  }

  flag(name: string, fallback: boolean): boolean {
    const text = this.params.get(name);
    if (text === null) return fallback;
    if (text === '1' || text === '0') return text === '1';
    this.ignored.push({ name, reason: { key: 'reason.oneOf', vars: { allowed: '0, 1' } } });
    return fallback;
  }
}

/**
 * A number in a URL: dot decimal, the shortest text that reads back as the very same double (`20.1`,
 * `-0.17364817766693033`, `1e-7`, `1e300`), so that a link is the state it was made from; no fixed
 * decimals that would turn 1e-7 into 0, no `+` (a query reads it as a space), never −0.
 */
export function urlNumber(x: number): string {
  return String(x + 0).replace('e+', 'e'); // + 0: −0 is 0
}

/** Numbers in a URL: comma-separated. */
export function urlNumbers(values: readonly number[]): string {
  return values.map(urlNumber).join(',');
}

/**
 * A value a page computed from others (an angle from a vector, the same rotation in another convention)
 * that is a short decimal but for its rounding (29.999999999999996 → 30, 35.00000000000001 → 35): that
 * decimal, so that a link does not carry the noise. Within 10⁻¹⁴ of the value, relative to the larger of |x| and
 * `scale`, the size of what it was computed from: 1 by default; 360 for degrees, where a 0° that three conversions
 * made 2.5 × 10⁻¹⁴° is noise of the turn, not of the zero. Far below every tolerance and digit shown. Never for what a
 * user typed: that is kept as typed.
 */
export function snapNoise(x: number, scale = 1): number {
  if (!Number.isFinite(x)) return x;
  const snapped = Number(x.toFixed(9)) + 0;
  return Math.abs(snapped - x) <= 1e-14 * Math.max(scale, Math.abs(x)) ? snapped : x;
}
