import { describe, expect, it } from 'vitest';
import { needsMoreRounds, parseArgs, quantile, relativeSpread } from '../../bench/args';

describe('the bench flags', () => {
  it('reads --check, --only and --rounds', () => {
    expect(parseArgs([])).toEqual({ check: false, only: null, rounds: null });
    expect(parseArgs(['--check', '--only=euler,camera', '--rounds=2'])).toEqual({
      check: true,
      only: ['euler', 'camera'],
      rounds: 2,
    });
  });

  it('stops at a flag it does not know or a bad value, before minutes of building', () => {
    for (const bad of [['--chek'], ['--rounds=0'], ['--rounds=two'], ['--only='], ['--check=yes'], ['euler']])
      expect(() => parseArgs(bad)).toThrow(/not a flag of the bench/);
  });
});

describe('the bench statistics', () => {
  it('takes the nearest-rank quantile', () => {
    const xs = Array.from({ length: 60 }, (_, i) => 60 - i); // 60 … 1
    expect(quantile(xs, 0.5)).toBe(31);
    expect(quantile(xs, 0.95)).toBe(58);
    expect(quantile([], 0.5)).toBeNaN();
  });

  it('takes rounds until the spread is small, between the minimum and the maximum', () => {
    expect(needsMoreRounds([100, 101])).toBe(true); // under the minimum of 3
    expect(needsMoreRounds([100, 101, 99])).toBe(false);
    expect(relativeSpread([100, 130, 70])).toBeCloseTo(0.3);
    expect(needsMoreRounds([100, 130, 70])).toBe(true);
    expect(needsMoreRounds([100, 130, 70, 100, 140, 60, 100])).toBe(false); // the maximum of 7
  });
});
