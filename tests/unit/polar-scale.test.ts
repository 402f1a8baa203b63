/** mat3.polar at every scale: uniform scalings from 1e-300 to 1e300, and matrices with one huge row. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3, mat4, type Mat3 } from '../../src/math';
import { maxDiff, rotation, seeded } from './helpers';

const scaled = (m: Mat3, s: number) => mat3.unsafeFromArray(m.map((x) => x * s));
const withFirstRow = (row: readonly number[], rest: readonly (readonly number[])[]) => mat3.fromRows([row, ...rest]);
const REST = [
  [0.7333, 0.4915, -0.4698],
  [0.1441, 0.563, 0.8138],
];
/** A stretch and a rotation: det > 0, well conditioned, far from any rotation. */
const stretched = fc
  .tuple(
    rotation,
    fc.tuple(
      fc.double({ min: 0.3, max: 3, noNaN: true }),
      fc.double({ min: 0.3, max: 3, noNaN: true }),
      fc.double({ min: 0.3, max: 3, noNaN: true }),
    ),
  )
  .map(([r, [a, b, c]]) =>
    mat3.multiply(
      r,
      mat3.fromRows([
        [a, 0.2, 0],
        [0.2, b, 0.1],
        [0, 0.1, c],
      ]),
    ),
  );

describe('mat3.polar at any scale', () => {
  it('s·M has the rotation of M and s times its D, for s from 1e-300 to 1e300 (exactly for powers of two)', () => {
    fc.assert(
      fc.property(stretched, fc.integer({ min: -300, max: 300 }), (m, k) => {
        const { R, D } = mat3.polar(m);
        const s = 10 ** k;
        const big = mat3.polar(scaled(m, s));
        expect(maxDiff(big.R, R)).toBeLessThanOrEqual(1e-13);
        expect(maxDiff(scaled(big.D, 1 / s), D)).toBeLessThanOrEqual(1e-12);
        const exact = mat3.polar(scaled(m, 2 ** Math.round(k * 3.3)));
        expect(exact.R).toEqual(R);
      }),
      { numRuns: 300 },
    );
  });

  it('a huge first row (s, 0, 0) over a block: the same rotation at every s as at s = 1', () => {
    const at1 = mat3.polar(
      withFirstRow(
        [1, 0, 0],
        [
          [0, 0.4915, -0.4698],
          [0, 0.563, 0.8138],
        ],
      ),
    ).R;
    expect(maxDiff(mat3.transformVector(at1, [1, 0, 0]), [1, 0, 0])).toBeLessThanOrEqual(1e-15);
    for (const s of [1e-300, 1e-20, 1e6, 1e15, 1e20, 1e100, 1e200, 1e300]) {
      const { R, D } = mat3.polar(
        withFirstRow(
          [s, 0, 0],
          [
            [0, 0.4915, -0.4698],
            [0, 0.563, 0.8138],
          ],
        ),
      );
      expect(maxDiff(R, at1), `s = ${s}`).toBeLessThanOrEqual(1e-15);
      expect(D[0]! / s).toBeCloseTo(1, 14);
    }
  });

  it('a typed row (s, 0, 0): from s = 1e6 on, the 38.35° turn about x that the rows below give', () => {
    // As s grows, R tends to [[1, 0, 0], [0, polar of the 2×2 block]]: a turn of atan2(c − b, a + d) about x.
    const limitDeg = (Math.atan2(0.563 + 0.4698, 0.4915 + 0.8138) * 180) / Math.PI;
    expect(limitDeg).toBeCloseTo(38.35, 2);
    for (const s of [1e6, 1e15, 1e20, 1e50, 1e150, 1e300]) {
      const { R } = mat3.polar(withFirstRow([s, 0, 0], REST));
      const angleDeg = (Math.atan2(R[7]!, R[8]!) * 180) / Math.PI;
      expect(Math.abs(angleDeg - limitDeg), `s = ${s}`).toBeLessThanOrEqual(1e-3 * (1e6 / s) ** 0.5 + 1e-12);
      expect(mat3.isRotation(R, 1e-14)).toBe(true);
    }
  });

  it('a huge row in a general direction: the digits of an 80-digit reference (Newton in Python decimal)', () => {
    const reference: Record<string, number[][]> = {
      1e8: [
        [0.6000000010255792, -0.48000000214927746, 0.6399999974265613],
        [0.7963812557490452, 0.4343774509015275, -0.4208243405981467],
        [-0.0760058830675552, 0.7621786064204273, 0.6428894754575909],
      ],
      1e12: [
        [0.6000000000001026, -0.4800000000002149, 0.6399999999997427],
        [0.7963812563286592, 0.43437745043783627, -0.42082433997989177],
        [-0.07600588508966494, 0.7621786080381151, 0.6428894733006739],
      ],
      1e20: [
        [0.6, -0.48, 0.64],
        [0.7963812563287171, 0.4343774504377899, -0.42082433997982993],
        [-0.07600588508986718, 0.762178608038277, 0.6428894733004582],
      ],
    };
    for (const [s, rows] of Object.entries(reference)) {
      const m = withFirstRow(
        [0.6, -0.48, 0.64].map((x) => x * Number(s)),
        REST,
      );
      expect(maxDiff(mat3.toRows(mat3.polar(m).R), rows), `s = ${s}`).toBeLessThanOrEqual(1e-14);
    }
    // and the limit beyond: the rows below projected off the first, at scale 1
    const r1 = [0.6, -0.48, 0.64];
    const off = (r: readonly number[]) => {
      const k = r[0]! * r1[0]! + r[1]! * r1[1]! + r[2]! * r1[2]!;
      return r.map((x, i) => x - k * r1[i]!);
    };
    const limit = mat3.polar(withFirstRow(r1, REST.map(off))).R;
    for (const s of [1e20, 1e100, 1e300]) {
      expect(
        maxDiff(
          mat3.polar(
            withFirstRow(
              r1.map((x) => x * s),
              REST,
            ),
          ).R,
          limit,
        ),
        `s = ${s}`,
      ).toBeLessThanOrEqual(1e-14);
    }
  });

  it('the zero matrix and huge singular matrices still give a rotation with M = R D', () => {
    for (const m of [
      mat3.fromRows([
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ]),
      mat3.fromRows([
        [1e300, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ]),
      mat3.fromRows([
        [1e-300, 2e-300, 3e-300],
        [2e-300, 4e-300, 6e-300],
        [0, 0, 1e-300],
      ]),
    ]) {
      const { R, D } = mat3.polar(m);
      expect(mat3.isRotation(R, 1e-14)).toBe(true);
      const size = Math.max(...m.map(Math.abs));
      expect(maxDiff(mat3.multiply(R, D), m)).toBeLessThanOrEqual(1e-14 * size);
    }
  });
});

describe('mat3.invert and normalMatrix at graded scales (rows of very different lengths)', () => {
  /** Entry by entry, to within 2 ulps of each expected value (1/1e-300 itself rounds). */
  const close = (actual: readonly number[], expected: readonly number[]) =>
    expected.forEach((x, k) => expect(Math.abs(actual[k]! - x)).toBeLessThanOrEqual(4.5e-16 * Math.abs(x)));
  it('diag(1e-300, 1, 1) inverts to diag(1e300, 1, 1): det 1e-300 is not singular, the rows are orthogonal', () => {
    close(
      mat3.invert(
        mat3.fromRows([
          [1e-300, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ]),
      ),
      [1e300, 0, 0, 0, 1, 0, 0, 0, 1],
    );
    close(
      mat3.invert(
        mat3.fromRows([
          [1e-200, 0, 0],
          [0, 1e-200, 0],
          [0, 0, 1e-200],
        ]),
      ),
      [1e200, 0, 0, 0, 1e200, 0, 0, 0, 1e200],
    );
    close(
      mat3.invert(
        mat3.fromRows([
          [1e200, 0, 0],
          [0, 1e200, 0],
          [0, 0, 1e-200],
        ]),
      ),
      [1e-200, 0, 0, 0, 1e-200, 0, 0, 0, 1e200],
    );
  });
  it('the normal matrix of a model that squashes one axis by 1e-300 stretches that normal by 1e300', () => {
    const m4 = mat4.fromRows([
      [1e-300, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]);
    close(mat3.normalMatrix(m4), [1e300, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
  it('mat4.invert of an affine M is decided by its 3×3 part: diag(1e-15, 1, 1) moved by (1, 0, 0) inverts, and so does 1e-300 beside a translation', () => {
    close(
      mat4.invert(
        mat4.compose(
          [1, 0, 0],
          mat3.fromRows([
            [1e-15, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
          ]),
        ),
      ),
      [1e15, 0, 0, -1e15, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    );
    close(
      mat4.invert(
        mat4.compose(
          [1e-10, 2, 3],
          mat3.fromRows([
            [1e-300, 0, 0],
            [0, 1, 0],
            [0, 0, 2],
          ]),
        ),
      ),
      [1e300, 0, 0, -1e290, 0, 1, 0, -2, 0, 0, 0.5, -1.5, 0, 0, 0, 1],
    );
    expect(() =>
      mat4.invert(
        mat4.compose(
          [1, 0, 0],
          mat3.fromRows([
            [1, 2, 3],
            [2, 4, 6],
            [0, 0, 1],
          ]),
        ),
      ),
    ).toThrow(/4×4 matrix is singular/);
    expect(() =>
      mat4.invert(
        mat4.fromRows([
          [1, 0, 0, Number.NaN],
          [0, 1, 0, 0],
          [0, 0, 1, 0],
          [0, 0, 0, 1],
        ]),
      ),
    ).toThrow(RangeError);
  });
  it('M M⁻¹ = I for random matrices with rows scaled from 1e-150 to 1e150 (entry i, j relative to s_i / s_j, the scale it has)', () => {
    const random = seeded(5);
    for (let i = 0; i < 500; i++) {
      const scales = [0, 1, 2].map(() => 10 ** (300 * random() - 150));
      const unit = [0, 1, 2].map(() => [random() - 0.5, random() - 0.5, random() - 0.5]);
      const m = mat3.fromRows(unit.map((row, r) => row.map((x) => x * scales[r]!)));
      const condition =
        1 / Math.abs(mat3.determinant(mat3.fromRows(unit.map((row) => row.map((x) => x / Math.hypot(...row))))));
      const product = mat3.multiply(m, mat3.invert(m));
      [1, 0, 0, 0, 1, 0, 0, 0, 1].forEach((x, k) => {
        const [r, c] = [Math.floor(k / 3), k % 3];
        expect(Math.abs(product[k]! - x) * (scales[c]! / scales[r]!)).toBeLessThan(1e-13 * condition);
      });
    }
  });
  it('a nearly flat matrix is still singular, whatever its scale', () => {
    for (const s of [1e-300, 1, 1e300])
      expect(() =>
        mat3.invert(
          mat3.fromRows([
            [s, 0, 0],
            [0, s, 0],
            [s, s, s * 1e-16],
          ]),
        ),
      ).toThrow(RangeError);
  });
});

describe('mat3.polar with subnormal entries', () => {
  it('a column of subnormals beside a normal one (their products underflow, Jacobi cannot rotate them) is completed: R stays a rotation', () => {
    const m = mat3.fromRows([
      [0.5, -1.4e-246, 5e-324],
      [2.8e-249, 0.001, 0],
      [5e-324, 0, 0],
    ]);
    const { R, D } = mat3.polar(m);
    expect(mat3.isRotation(R)).toBe(true); // it had a third row (1e-323, 0, 0): not even orthogonal
    expect(maxDiff(mat3.multiply(R, D), m)).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(R, mat3.identity())).toBeLessThanOrEqual(1e-15);
  });
});
