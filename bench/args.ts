/** `npm run bench`'s flags and the statistics its tables print (pure: tests/unit/bench-args.test.ts). */
export interface BenchOptions {
  /** Exit non-zero when a figure is over its budget. */
  readonly check: boolean;
  /** Only these parts (page ids, `math`); null: all. */
  readonly only: readonly string[] | null;
  /** First-frame rounds per page, fixed; null: chosen per page by the spread. */
  readonly rounds: number | null;
}

export const USAGE = 'usage: npm run bench -- [--check] [--only=<page,…|math>] [--rounds=N]';

export function parseArgs(argv: readonly string[]): BenchOptions {
  let check = false;
  let only: string[] | null = null;
  let rounds: number | null = null;
  for (const arg of argv) {
    const [flag, value] = arg.split(/=(.*)/s) as [string, string | undefined];
    if (flag === '--check' && value === undefined) check = true;
    else if (flag === '--only' && value) only = value.split(',').filter((id) => id !== '');
    else if (flag === '--rounds' && value && /^[1-9]\d*$/.test(value)) rounds = Number(value);
    else throw new Error(`${arg}: not a flag of the bench\n${USAGE}`);
  }
  return { check, only, rounds };
}

/** The q-quantile (nearest rank, the lower of two): a p95 of 60 samples is the 57th smallest. */
export function quantile(xs: readonly number[], q: number): number {
  if (xs.length === 0) return NaN;
  const sorted = [...xs].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
}

export interface Spread {
  readonly median: number;
  readonly min: number;
  readonly max: number;
  readonly n: number;
}

export function spread(xs: readonly number[]): Spread {
  return { median: quantile(xs, 0.5), min: Math.min(...xs), max: Math.max(...xs), n: xs.length };
}

/** The median absolute deviation over the median: 0.05 means half the rounds lie within 5 % of the median. */
export function relativeSpread(xs: readonly number[]): number {
  const median = quantile(xs, 0.5);
  return (
    quantile(
      xs.map((x) => Math.abs(x - median)),
      0.5,
    ) / Math.abs(median)
  );
}

/** Rounds per page chosen by the spread: at least `min`, then more while the samples spread wider than `tolerance`, up to `max`. */
export function needsMoreRounds(xs: readonly number[], rule = { min: 3, max: 7, tolerance: 0.05 }): boolean {
  if (xs.length < rule.min) return true;
  if (xs.length >= rule.max) return false;
  return !(relativeSpread(xs) <= rule.tolerance);
}
