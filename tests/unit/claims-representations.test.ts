/**
 * The representations page's claims (CLAIMS in src/pages/representations/state.ts) at their boundary
 * states: matrices each side of MATRIX_TOLERANCE, reflections, rank 2, rank 1 and zero matrices, θ = 0,
 * 180° and near 180°, non-unit quaternions each side of UNIT_TOLERANCE, β at and near the lock. Each
 * sentence the derived value chooses is checked against this test's own computation (three.js, or a few
 * lines here), never the page's helpers.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import {
  CHECK_TOLERANCE,
  CLAIMS,
  DEFAULT_STATE,
  HALF_TURN_TOLERANCE_DEG,
  LOCK_TOLERANCE_RAD,
  MATRIX_TOLERANCE,
  UNIT_TOLERANCE,
  derive,
  parse,
  typedMatrix,
  withAxisAngle,
  withMatrix,
  withQuat,
} from '../../src/pages/representations/state';
import { messages } from '../../src/pages/representations/messages';
import { euler, mat3, type EulerConvention, type Vec3 } from '../../src/math';
import { apart, expectClaimsListed, rotation } from './claims-euler-shared';

const DEG = Math.PI / 180;
type Rows = number[][];
const three = (m: Rows) =>
  new THREE.Matrix3().set(...(m.flat() as [number, number, number, number, number, number, number, number, number]));
const det = (m: Rows) => three(m).determinant();
/** max |MᵀM − I|, by this test's own loops. */
function orthogonality(m: Rows): number {
  let e = 0;
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      const dot = m[0]![i]! * m[0]![j]! + m[1]![i]! * m[1]![j]! + m[2]![i]! * m[2]![j]!;
      e = Math.max(e, Math.abs(dot - (i === j ? 1 : 0)));
    }
  return e;
}
/** The rank of a matrix of small integers, exactly: det, then the rows' cross products. */
function rank(m: Rows): number {
  if (m.flat().every((x) => x === 0)) return 0;
  if (det(m) !== 0) return 3;
  const v = m.map((r) => new THREE.Vector3(...r));
  return (
    [
      [0, 1],
      [0, 2],
      [1, 2],
    ] as const
  ).some(([i, j]) => v[i]!.clone().cross(v[j]!).lengthSq() > 0)
    ? 2
    : 1;
}
const rotationRows = (axis: Vec3, deg: number): Rows => {
  const e = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(...axis).normalize(), deg * DEG).elements; // column-major
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => e[4 * c + r]!));
};
const times = (a: Rows, b: Rows): Rows =>
  a.map((row) => [0, 1, 2].map((c) => row[0]! * b[0]![c]! + row[1]! * b[1]![c]! + row[2]! * b[2]![c]!));
const typed = (m: Rows) => derive(withMatrix(DEFAULT_STATE, mat3.fromRows(m)));

describe('representations page: CLAIMS', () => {
  it('lists every sentence it names in both languages, each with a tolerance', () =>
    expectClaimsListed(CLAIMS, messages));
});

describe('representations page: a typed matrix, each side of MATRIX_TOLERANCE', () => {
  const R = rotationRows([1, 2, 2], 40);
  const cases: [string, Rows][] = [
    ['a rotation', R],
    [
      'near-orthogonal, half the tolerance off (kept as R)',
      times(R, [
        [1 + MATRIX_TOLERANCE / 4, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ],
    [
      'near-orthogonal, twice the tolerance off (kept as typed)',
      times(R, [
        [1 + MATRIX_TOLERANCE, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ],
    [
      'sheared, twice the tolerance off in MᵀM only',
      times(R, [
        [1, 2 * MATRIX_TOLERANCE, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ],
    [
      'a reflection',
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, -1],
      ],
    ],
    [
      'a turned reflection',
      times(R, [
        [-1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ],
    [
      'rank 2 (1 2 3; 4 5 6; 7 8 9)',
      [
        [1, 2, 3],
        [4, 5, 6],
        [7, 8, 9],
      ],
    ],
    [
      'rank 2, diag(1, 1, 0)',
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 0],
      ],
    ],
    [
      'rank 1',
      [
        [1, 2, 3],
        [2, 4, 6],
        [-1, -2, -3],
      ],
    ],
    [
      'the zero matrix',
      [
        [0, 0, 0],
        [0, 0, 0],
        [0, 0, 0],
      ],
    ],
    [
      'det 10⁻⁶: near-singular but invertible',
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1e-6],
      ],
    ],
    [
      'a stretch',
      [
        [2, 0, 0],
        [0, 1, 0],
        [0, 0, 0.5],
      ],
    ],
  ];
  it.each(cases)('%s: typed or not, its reasons and its kind as this test computes them', (_, m) => {
    const d = typed(m);
    const orth = orthogonality(m),
      detM = det(m);
    const failsOrth = orth > MATRIX_TOLERANCE,
      failsDet = !(Math.abs(detM - 1) <= MATRIX_TOLERANCE);
    expect(d.typedMatrix !== null, 'kept as typed').toBe(failsOrth || failsDet);
    if (!d.typedMatrix) {
      expect(d.fails).toBeNull();
      return;
    }
    expect(d.fails).toEqual({ orthogonality: failsOrth, determinant: failsDet });
    const integer = m.flat().every(Number.isInteger);
    const expected = !integer
      ? detM < 0
        ? 'reflection'
        : 'stretch'
      : ({ 0: 'zero', 1: 'rank1', 2: 'flat', 3: detM < 0 ? 'reflection' : 'stretch' } as const)[
          rank(m) as 0 | 1 | 2 | 3
        ];
    expect(d.typedMatrix.kind).toBe(expected);
    // the stretches the sentence prints: one negative for a reflection, one 0 when flat, two when rank 1
    const [s1, s2, s3] = d.typedMatrix.stretches;
    if (expected === 'reflection') expect([s1 > 0, s2 > 0, s3 < 0]).toEqual([true, true, true]);
    if (expected === 'flat') expect([s2 > 0, s3]).toEqual([true, 0]);
    if (expected === 'rank1') expect([s2, s3]).toEqual([0, 0]);
    if (expected === 'stretch') expect(Math.abs(s1 * s2 * s3 - detM)).toBeLessThan(1e-9 * Math.max(1, Math.abs(detM)));
    // the checks test M: pass exactly when this test's own numbers are within CHECK_TOLERANCE
    expect(d.checks.of).toBe('M');
    expect(d.checks.orthogonality.pass).toBe(orth <= CHECK_TOLERANCE);
    expect(d.checks.determinant.pass).toBe(Math.abs(detM - 1) <= CHECK_TOLERANCE);
  });
  it('random near-rotations: kept as typed exactly when this test’s MᵀM or det is off by more than 10⁻³', () => {
    fc.assert(
      fc.property(
        fc.tuple(...Array.from({ length: 9 }, () => fc.double({ min: -3e-3, max: 3e-3, noNaN: true }))),
        fc.integer({ min: -170, max: 170 }),
        (e, angle) => {
          const m = times(rotationRows([2, -1, 3], angle), [
            [1 + e[0]!, e[1]!, e[2]!],
            [e[3]!, 1 + e[4]!, e[5]!],
            [e[6]!, e[7]!, 1 + e[8]!],
          ]);
          const orth = orthogonality(m),
            detM = det(m);
          fc.pre(Math.abs(orth - MATRIX_TOLERANCE) > 1e-9 && Math.abs(Math.abs(detM - 1) - MATRIX_TOLERANCE) > 1e-9); // not on the line itself
          const d = typed(m);
          expect(d.typedMatrix !== null).toBe(orth > MATRIX_TOLERANCE || Math.abs(detM - 1) > MATRIX_TOLERANCE);
          if (d.fails)
            expect(d.fails).toEqual({
              orthogonality: orth > MATRIX_TOLERANCE,
              determinant: Math.abs(detM - 1) > MATRIX_TOLERANCE,
            });
        },
      ),
      { numRuns: 500 },
    );
  });
});

describe('representations page: θ at 0, 180° and near 180°, and past 180°', () => {
  const axes: Vec3[] = [
    [0, 0, 1],
    [0, 0, -1],
    [1, 2, 2],
    [-1, 2, 2],
    [0, -3, 4],
    [-2, 0, 0],
  ];
  const angles: [string, number][] = [
    ['θ = 0', 0],
    ['θ = 90°', 90],
    ['θ = 180° − 10⁻⁶', 180 - 1e-6],
    ['θ = 180° − 10⁻¹⁰', 180 - 1e-10],
    ['angle = π (θ = 180°)', 180],
    ['θ = 180° + 10⁻¹⁰', 180 + 1e-10],
    ['θ = 180° + 10⁻⁶', 180 + 1e-6],
    ['θ = 270°', 270],
    ['θ = 360° − 10⁻⁶', 360 - 1e-6],
    ['θ = 360°', 360],
  ];
  for (const [name, theta] of angles) {
    it(`${name}: half turn, n or −n, and “the other way”, for axes with and without negative first components`, () => {
      for (const axis of axes) {
        const d = derive(withAxisAngle(DEFAULT_STATE, axis, theta));
        const n = new THREE.Vector3(...axis).normalize();
        const half = Math.abs(theta - 180) <= HALF_TURN_TOLERANCE_DEG;
        expect(d.halfTurn).toBe(half);
        const canonical = new THREE.Vector3(...d.axisAngle.axis);
        if (half) {
          // the canonical axis: its first non-zero component positive; n or −n as said
          const first = d.axisAngle.axis.find((x) => Math.abs(x) > 1e-12)!;
          expect(first).toBeGreaterThan(0);
          expect(d.halfTurnAxis).toBe(canonical.dot(n) < 0 ? '−n' : 'n');
          expect(Math.abs(Math.abs(canonical.dot(n)) - 1)).toBeLessThan(1e-12);
        }
        expect(d.otherWay).toBe(!half && theta > 180 && theta < 360 - HALF_TURN_TOLERANCE_DEG);
        if (d.otherWay) {
          // “θ about n is 360° − θ about −n”: the canonical axis is −n and its angle 360° − θ
          expect(canonical.dot(n)).toBeLessThan(-1 + 1e-12);
          expect(Math.abs(d.axisAngle.angle / DEG - (360 - theta))).toBeLessThan(1e-9);
        }
      }
    });
  }
  it('angle = π from the Euler angles (XYZ 180, 0, 0; 0, 0, 180; zxz 90, 180, 0): a half turn; 179.9999° is not', () => {
    const at = (conv: EulerConvention, a: Vec3) =>
      derive(parse(new URLSearchParams({ conv, euler: a.join(',') })).state);
    expect(at('XYZ', [180, 0, 0]).halfTurn).toBe(true);
    expect(at('XYZ', [0, 0, 180]).halfTurn).toBe(true);
    expect(at('zxz', [90, 180, 0]).halfTurn).toBe(true);
    expect(at('XYZ', [179.9999, 0, 0]).halfTurn).toBe(false);
  });
});

describe('representations page: non-unit quaternions, each side of UNIT_TOLERANCE', () => {
  const cases: [string, number[], boolean][] = [
    ['unit', [0, 0, 0.6, 0.8], false],
    ['norm 1 + 10⁻¹⁰ (unit to the tolerance)', [0, 0, 0, 1 + UNIT_TOLERANCE / 10], false],
    ['norm 1 + 10⁻⁸', [0, 0, 0, 1 + UNIT_TOLERANCE * 10], true],
    ['norm 2', [0, 0, 0, 2], true],
    ['norm 10⁻²⁰⁰', [1e-200, 0, 0, 0], true],
    ['norm 5 (3, 0, 0, 4)', [3, 0, 0, 4], true],
  ];
  it.each(cases)(
    '%s: “not a unit quaternion” exactly when this test’s norm is off 1, with q/‖q‖ shown',
    (_, values, nonUnit) => {
      const next = withQuat(DEFAULT_STATE, values)!;
      const d = derive(next);
      const norm = Math.hypot(...values) || Math.abs(values[0]!) * Math.hypot(...values.map((x) => x / values[0]!));
      expect(d.nonUnit !== null).toBe(nonUnit);
      expect(Math.abs(norm - 1) > UNIT_TOLERANCE).toBe(nonUnit);
      if (d.nonUnit) {
        expect(Math.abs(d.nonUnit.norm - norm)).toBeLessThanOrEqual(1e-12 * norm);
        const expected = values.map((x) => x / norm);
        expect(Math.max(...d.nonUnit.normalized.map((x, i) => Math.abs(x - expected[i]!)))).toBeLessThan(1e-12);
      }
      expect(d.checks.norm.pass).toBe(true); // the rotation used is q/‖q‖
    },
  );
  it('the zero quaternion is refused', () => {
    expect(withQuat(DEFAULT_STATE, [0, 0, 0, 0])).toBeNull();
  });
});

describe('representations page: gimbal lock, at and near the lock', () => {
  const offsetsDeg: [string, number][] = [
    ['β exactly at the lock', 0],
    ['10⁻⁹ ° off', 1e-9],
    ['half the lock tolerance off', LOCK_TOLERANCE_RAD / DEG / 2],
    ['twice the lock tolerance off', (2 * LOCK_TOLERANCE_RAD) / DEG],
    ['10⁻³ ° off', 1e-3],
  ];
  for (const [name, offset] of offsetsDeg) {
    it(`${name}: “only α ± γ is determined” exactly when locked, with the sign this test finds, all 24 conventions`, () => {
      for (const c of euler.CONVENTIONS) {
        const proper = c[0]!.toLowerCase() === c[2]!.toLowerCase();
        for (const lock of proper ? [0, 180] : [90, -90]) {
          const beta = lock === 0 ? offset : lock === 180 ? 180 - offset : lock - Math.sign(lock) * offset;
          const s = parse(new URLSearchParams({ conv: c, euler: `25,${beta},-70` })).state;
          const d = derive(s);
          const locked = offset * DEG <= LOCK_TOLERANCE_RAD;
          expect(d.lockedCombination !== null, `${c} ${beta}`).toBe(locked);
          if (d.lockedCombination) {
            const [a, b, g] = s.anglesDeg;
            const sumKept = apart(rotation(c, [a + 30, b, g - 30]), rotation(c, [a, b, g])) < 1e-9;
            expect(d.lockedCombination).toBe(sumKept ? 'α + γ' : 'α − γ');
          }
        }
      }
    });
  }
});

describe('representations: a mirror has no unique nearest rotation (review)', () => {
  // ‖M − R‖² = ‖M‖² + 3 − 2 tr(MᵀR): every R maximizing tr(MᵀR) is nearest; for diag(1, 1, −1), Rx(φ) gives tr = 1 for every φ
  const frobenius = (a: readonly number[], b: readonly number[]) => Math.hypot(...a.map((x, i) => x - b[i]!));
  const rx = (phi: number) => [1, 0, 0, 0, Math.cos(phi), -Math.sin(phi), 0, Math.sin(phi), Math.cos(phi)];
  it.each([
    [[1, 0, 0, 0, 1, 0, 0, 0, -1], true],
    [[2, 0, 0, 0, 1, 0, 0, 0, -1], true],
    [[1, 0, 0, 0, 1, 0, 0, 0, -0.5], false],
    [[2, 0, 0, 0, 2, 0, 0, 0, -2], true],
  ] as const)('%j: tie %s', (m, tie) => {
    const typed = typedMatrix(mat3.fromRows([m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)] as never));
    expect(typed.kind).toBe('reflection');
    expect(typed.tie).toBe(tie);
    const distances = [0, 0.7, Math.PI / 2, Math.PI].map((phi) => frobenius(m, rx(phi)));
    // the test's own check: a tie is exactly when these rotations about x are all equally near
    expect(Math.max(...distances) - Math.min(...distances) < 1e-12).toBe(tie);
  });
});
