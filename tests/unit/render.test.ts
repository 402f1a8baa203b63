import { describe, expect, it } from 'vitest';
import { dashes } from '../../src/render/gimbal';
import { homeDistance } from '../../src/render/viewport';

const length = (flat: readonly number[], step: number) => {
  let sum = 0;
  for (let i = 0; i + 5 < flat.length; i += step) sum += Math.hypot(flat[i + 3]! - flat[i]!, flat[i + 4]! - flat[i + 1]!, flat[i + 5]! - flat[i + 2]!);
  return sum;
};

describe('dashes of a traced path', () => {
  it('cuts a straight line into 0.08 dashes with 0.05 gaps, the last one clipped', () => {
    const flat = dashes([[0, 0, 0], [0.95, 0, 0]]);
    const starts = flat.filter((_, i) => i % 6 === 0);
    expect(starts.length).toBe(8);
    starts.forEach((x, k) => expect(x).toBeCloseTo(k * 0.13, 12));
    expect(length(flat, 6)).toBeCloseTo(7 * 0.08 + 0.04, 12); // the 8th dash starts at 0.91 and is clipped at 0.95
  });

  it('keeps its rhythm across the vertices of a polyline (dashes 8/13 of the length)', () => {
    const arc = Array.from({ length: 200 }, (_, i) => [Math.cos(i / 40), Math.sin(i / 40), 0.2]);
    const total = length(arc.flat(), 3);
    const dashed = length(dashes(arc), 6);
    expect(Math.abs(dashed / total - 0.08 / 0.13)).toBeLessThan(0.02);
  });

  it('draws nothing for fewer than two points or a zero-length path', () => {
    expect(dashes([])).toEqual([]);
    expect(dashes([[1, 2, 3]])).toEqual([]);
    expect(dashes([[1, 2, 3], [1, 2, 3]])).toEqual([]);
  });
});

describe('the home view', () => {
  it('keeps a sphere of the given radius inside the narrower field of view', () => {
    const half = (20 * Math.PI) / 180; // the vertical field of view is 40°
    expect(homeDistance(2, 4 / 3)).toBeCloseTo(2 / Math.sin(half), 12); // landscape: the vertical one
    const portrait = Math.atan(Math.tan(half) * 0.5);
    expect(homeDistance(2, 0.5)).toBeCloseTo(2 / Math.sin(portrait), 12); // portrait: the horizontal one
    expect(homeDistance(2, 0.5)).toBeGreaterThan(homeDistance(2, 4 / 3));
  });
});
