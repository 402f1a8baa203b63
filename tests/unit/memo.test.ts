import { describe, expect, it } from 'vitest';
import { memoLast, sameValue } from '../../src/ui/memo';

describe('sameValue', () => {
  it('compares numbers, strings, arrays and plain objects by value', () => {
    expect(sameValue([1, [2, 3]], [1, [2, 3]])).toBe(true);
    expect(sameValue({ a: [1], b: 'x' }, { b: 'x', a: [1] })).toBe(true);
    expect(sameValue(NaN, NaN)).toBe(true);
    expect(sameValue([1, 2], [1, 2, 3])).toBe(false);
    expect(sameValue([1, 2], { 0: 1, 1: 2 })).toBe(false);
    expect(sameValue({ a: 1 }, { a: 1, b: undefined })).toBe(false);
    expect(sameValue(0, -0)).toBe(false); // −0 can be shown as “−0”: not the same value
    expect(sameValue(null, {})).toBe(false);
  });
});

describe('memoLast', () => {
  it('recomputes only when an argument changes by value, and hands back the same result object meanwhile', () => {
    let calls = 0;
    const f = memoLast((v: readonly number[], name: string) => ({
      sum: v.reduce((a, b) => a + b, 0),
      name,
      call: ++calls,
    }));
    const first = f([1, 2, 3], 'a');
    expect(f([1, 2, 3], 'a')).toBe(first); // a new array with the same values
    expect(calls).toBe(1);
    expect(f([1, 2, 4], 'a').sum).toBe(7);
    expect(f([1, 2, 4], 'b').call).toBe(3);
    expect(f([1, 2, 3], 'a')).not.toBe(first); // only the last call is kept
  });
});
