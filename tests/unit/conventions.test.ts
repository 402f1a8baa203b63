/** Every identity written in src/math/conventions.md, evaluated on random inputs. */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import * as math from '../../src/math';
import { angle, maxDiff, rotation, unitQuat, unitVec3, vec3In } from './helpers';

const doc = readFileSync(new URL('../../src/math/conventions.md', import.meta.url), 'utf8');
const identities = [...doc.matchAll(/^- identity: `(.+)` ≈ `(.+)`$/gm)].map((m) => ({
  lhs: m[1]!,
  rhs: m[2]!,
  line: m[0],
}));

const scope = {
  ...math,
  Rx: math.mat3.rotationX,
  Ry: math.mat3.rotationY,
  Rz: math.mat3.rotationZ,
};
const names = ['a', 'b', 'c', 'v', 'n', 'q', 'q1', 'q2', 'A', 'B', 'M', 'r', 'k'] as const;
const evaluate = (expression: string) =>
  // The expressions are this repository's own documentation, evaluated as written.
  new Function(...Object.keys(scope), ...names, `return (${expression});`) as (...args: unknown[]) => unknown;

const inputs = fc.record({
  a: angle,
  b: angle,
  c: angle,
  v: vec3In(3).filter((v) => Math.hypot(v[0], v[2]) > 1e-3),
  n: unitVec3,
  q: unitQuat,
  q1: unitQuat,
  q2: unitQuat,
  A: rotation,
  B: rotation,
  M: fc
    .tuple(rotation, vec3In(5), fc.double({ min: 0.2, max: 3, noNaN: true }))
    .map(([R, t, s]) =>
      math.mat4.compose(t, math.mat3.fromRows(math.mat3.toRows(R).map((row) => row.map((x) => x * s)))),
    ),
  r: fc.integer({ min: 0, max: 3 }),
  k: fc.integer({ min: 0, max: 3 }),
});

describe('src/math/conventions.md', () => {
  it('states the conventions as identities', () => {
    expect(identities.length).toBeGreaterThanOrEqual(20);
  });
  it.each(identities)('$line', ({ lhs, rhs }) => {
    const left = evaluate(lhs),
      right = evaluate(rhs);
    fc.assert(
      fc.property(inputs, (x) => {
        const args = [...Object.values(scope), ...names.map((name) => x[name])];
        expect(maxDiff(left(...args), right(...args))).toBeLessThanOrEqual(1e-12);
      }),
      { numRuns: 300 },
    );
  });
});
