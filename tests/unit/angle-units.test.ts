/** Item 18: radians and degrees, where a value looks like the other unit; huge radians reduced exactly. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import { looksLikeDegrees, looksLikeRadians, nearFractionOfPi, piText, reduceRadians } from '../../src/ui/angle-units';

describe('reduceRadians: x mod 2π exactly, against values computed independently (mpmath, 400 digits)', () => {
  it.each([
    // mpmath's 20 digits, as text: a literal that long is not a double
    [1e300, '4.0993128230273538652'],
    [1e22, '5.2630079146204995036'],
    [2 ** 1000, '6.1233033169032636981'],
    [Number.MAX_VALUE, '3.1366306784390059653'],
    [123456789, '1.4300726427748224562'],
    [-1e300, '2.1838724841522326117'],
    [5e15, '4.2653052781709765126'],
    [1e6, '5.9256211400938514329'],
  ])('%d rad', (x, expected) => {
    expect(reduceRadians(x)).toBeCloseTo(Number(expected), 14);
  });
  it('1e300 is 4.0993 rad, not the 3.0718 of converting it to degrees first, then reducing modulo 360°', () => {
    expect(reduceRadians(1e300)).toBeCloseTo(4.0993, 4);
    expect((((1e300 * 180) / Math.PI) % 360) * (Math.PI / 180)).toBeCloseTo(3.0718, 4); // what was shown
  });
  it('agrees with plain arithmetic where that is exact enough, and lands in [0, 2π)', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e4, max: 1e4, noNaN: true }), (x) => {
        const r = reduceRadians(x);
        expect(r).toBeGreaterThanOrEqual(0);
        expect(r).toBeLessThan(2 * Math.PI);
        const plain = ((x % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
        expect(Math.min(Math.abs(r - plain), 2 * Math.PI - Math.abs(r - plain))).toBeLessThan(1e-11);
      }),
    );
  });
});

describe('a value that looks like the other unit', () => {
  it('degrees that look like radians: not 0, at most 2π, not whole', () => {
    for (const deg of [3.14159, 1.5708, -0.5, 6.28]) expect(looksLikeRadians(deg), String(deg)).toBe(true);
    for (const deg of [0, 45, -90, 7.5, 180, 3]) expect(looksLikeRadians(deg), String(deg)).toBe(false);
  });
  it('radians that look like degrees: a whole number beyond 2π', () => {
    for (const rad of [90, -180, 45, 7]) expect(looksLikeDegrees(rad), String(rad)).toBe(true);
    for (const rad of [3, 1.5, 6, 90.5, 0]) expect(looksLikeDegrees(rad), String(rad)).toBe(false);
  });
  it('a degree field asks about a typed fraction of π: 3.1416 is π, 0.7854 π/4, -1.5708 -π/2, 3.1 nothing', () => {
    expect(nearFractionOfPi(3.1416)).toEqual({ k: 1, n: 1 });
    expect(nearFractionOfPi(3.14159)).toEqual({ k: 1, n: 1 });
    expect(nearFractionOfPi(0.7854)).toEqual({ k: 1, n: 4 });
    expect(nearFractionOfPi(-1.5708)).toEqual({ k: -1, n: 2 });
    expect(nearFractionOfPi(4.7124)).toEqual({ k: 3, n: 2 });
    expect(nearFractionOfPi(3.1)).toBeNull();
    expect(nearFractionOfPi(90)).toBeNull();
    expect([piText(1, 1), piText(-1, 2), piText(3, 4), piText(2, 4), piText(2, 1)]).toEqual([
      'π',
      '-π/2',
      '3π/4',
      'π/2',
      '2π',
    ]);
  });
});
