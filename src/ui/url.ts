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
      this.ignored.push({ name, reason: count === 1 ? { key: 'reason.number', vars: range } : { key: 'reason.numbers', vars: { count, ...range } } });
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

/** How many significant digits a URL keeps: typed values come back as typed, tiny and huge ones keep their scale. */
const URL_DIGITS = 10;

/** x as a URL keeps it: 10 significant digits, never −0. A page whose state must reload exactly rounds with this. */
export function urlPrecision(x: number): number {
  return Number(x.toPrecision(URL_DIGITS)) + 0;
}

/**
 * A number in a URL: dot decimal, the shortest text of its 10-digit rounding (`20.1`, `-0.1736481777`,
 * `1e-7`, `1e300`): no fixed decimals that would turn 1e-7 into 0, no `+` (a query reads it as a space).
 */
export function urlNumber(x: number): string {
  return String(urlPrecision(x)).replace('e+', 'e');
}

/** Numbers in a URL: comma-separated. */
export function urlNumbers(values: readonly number[]): string {
  return values.map(urlNumber).join(',');
}
