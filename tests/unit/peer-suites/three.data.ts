/**
 * Cases read from three.js's own unit tests, test/unit/src/math/{Quaternion,Euler,Matrix4}.tests.js (each at
 * the commit stored for it below), and from rotation bug reports in its tracker. Angles in radians.
 * Tolerances are three.js's own: Number.EPSILON for slerp, `eps` = 1e-4 of Constants.tests.js, 0.001 for
 * its round trips, 1e-4 for `matrixEquals4`.
 */
import { convention, type Case, type Source } from './harness';
import { ORDERS, type ThreeOrder } from './three.adapter';

const QUATERNION = '0053135f7833b06636154afdea01f45cfef02d77';
const EULER = '0a0cd97338d377a1f28c0e62cfe0defa0aaebcc4';
const MATRIX4 = '00b3322d7d6fb70feabb92205bb42c520d526fb9';
const q = (test: string): Source => ({
  repo: 'mrdoob/three.js',
  file: 'test/unit/src/math/Quaternion.tests.js',
  commit: QUATERNION,
  test,
});
const e = (test: string): Source => ({
  repo: 'mrdoob/three.js',
  file: 'test/unit/src/math/Euler.tests.js',
  commit: EULER,
  test,
});
const m = (test: string): Source => ({
  repo: 'mrdoob/three.js',
  file: 'test/unit/src/math/Matrix4.tests.js',
  commit: MATRIX4,
  test,
});
/** A bug report: its thread stands for file and commit. */
const issue = (n: number, title: string): Source => ({
  repo: 'mrdoob/three.js',
  file: `https://github.com/mrdoob/three.js/issues/${n}`,
  commit: 'issue thread',
  test: title,
});
type Q = readonly number[];
type V = readonly number[];
const EPS = 1e-4;
const D = Math.SQRT1_2;

/** slerpTestSkeleton (used by "slerp" and "slerpFlat"): a, b two close unit quaternions. */
export const SLERP_A: Q = [0.6753410084407496, 0.4087830051091744, 0.32856700410659473, 0.5185120064806223];
export const SLERP_B: Q = [0.6602792107657797, 0.43647413932562285, 0.35119011210236006, 0.5001871596632682];
export type SlerpCheck =
  | { kind: 'equals'; a: Q; b: Q; t: number; expected: Q }
  | { kind: 'symmetric' | 'closer to a' | 'closer to b' | 'normal'; t: number };
export const slerp: Case<SlerpCheck, null>[] = [
  {
    name: 'exactly A at t = 0',
    source: q('slerp'),
    input: { kind: 'equals', a: SLERP_A, b: SLERP_B, t: 0, expected: SLERP_A },
    expected: null,
    tolerance: 0,
  },
  {
    name: 'exactly B at t = 1',
    source: q('slerp'),
    input: { kind: 'equals', a: SLERP_A, b: SLERP_B, t: 1, expected: SLERP_B },
    expected: null,
    tolerance: 0,
  },
  {
    name: 'symmetry at 0.5: |dotA − dotB| ≤ ε',
    source: q('slerp'),
    input: { kind: 'symmetric', t: 0.5 },
    expected: null,
    tolerance: Number.EPSILON,
  },
  {
    name: 'approximately normal at 0.5',
    source: q('slerp'),
    input: { kind: 'normal', t: 0.5 },
    expected: null,
    tolerance: Number.EPSILON,
  },
  {
    name: 'interpolating at 0.25: dotA > dotB',
    source: q('slerp'),
    input: { kind: 'closer to a', t: 0.25 },
    expected: null,
    tolerance: 0,
  },
  {
    name: 'approximately normal at 0.25',
    source: q('slerp'),
    input: { kind: 'normal', t: 0.25 },
    expected: null,
    tolerance: Number.EPSILON,
  },
  {
    name: 'interpolating at 0.75: dotA < dotB',
    source: q('slerp'),
    input: { kind: 'closer to b', t: 0.75 },
    expected: null,
    tolerance: 0,
  },
  {
    name: 'approximately normal at 0.75',
    source: q('slerp'),
    input: { kind: 'normal', t: 0.75 },
    expected: null,
    tolerance: Number.EPSILON,
  },
  {
    name: 'X/Z diagonal from axes',
    source: q('slerp'),
    input: { kind: 'equals', a: [1, 0, 0, 0], b: [0, 0, 1, 0], t: 0.5, expected: [D, 0, D, 0] },
    expected: null,
    tolerance: Number.EPSILON,
  },
  {
    name: 'W-unit from diagonals',
    source: q('slerp'),
    input: { kind: 'equals', a: [0, D, 0, D], b: [0, -D, 0, D], t: 0.5, expected: [0, 0, 0, 1] },
    expected: null,
    tolerance: Number.EPSILON,
  },
];

/** `setFromAxisAngle(axis, angle)` → quaternion, compared exactly as three's `equals` does. */
export const fromAxisAngle: Case<{ axis: V; angle: number }, Q>[] = [
  ...[
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((axis) => ({
    name: `angle 0 about ${JSON.stringify(axis)} is the identity`,
    source: q('setFromAxisAngle'),
    input: { axis, angle: 0 },
    expected: [0, 0, 0, 1],
    tolerance: 0,
  })),
];
/** (π about x)·(−π about x) is exactly the identity; each alone is not. */
export const halfTurns: Case<null, Q>[] = [
  {
    name: 'π about x times −π about x = identity',
    source: q('setFromAxisAngle'),
    input: null,
    expected: [0, 0, 0, 1],
    tolerance: 0,
  },
];

/** `setFromRotationMatrix(makeRotationFromQuaternion(normalize(q)))`, expected with w > 0 (three's branches). */
export const fromRotationMatrix: Case<{ q: Q }, Q>[] = [
  {
    name: 'm11 > m22 && m11 > m33',
    source: q('setFromRotationMatrix'),
    input: { q: [-9, -2, 3, -4] },
    expected: [0.8581163303210332, 0.19069251784911848, -0.2860387767736777, 0.38138503569823695],
    tolerance: EPS,
  },
  {
    name: 'm22 > m33',
    source: q('setFromRotationMatrix'),
    input: { q: [-1, -2, 1, -1] },
    expected: [0.37796447300922714, 0.7559289460184544, -0.37796447300922714, 0.37796447300922714],
    tolerance: EPS,
  },
];

/** `setFromUnitVectors(u1, u2)`, and the tracker's nearly opposite vectors (the rotated u1 must be u2). */
export const unitVectors: Case<{ from: V; to: V }, Q | null>[] = [
  {
    name: 'x → y = (0, 0, √2/2, √2/2)',
    source: q('setFromUnitVectors'),
    input: { from: [1, 0, 0], to: [0, 1, 0] },
    expected: [0, 0, Math.SQRT1_2, Math.SQRT1_2],
    tolerance: EPS,
  },
  {
    name: 'z → −z (negation of one another)',
    source: issue(
      4580,
      'Quaternion.setFromUnitVectors: fixed edge case when vFrom and vTo are the negation of one another',
    ),
    input: { from: [0, 0, -1], to: [0, 0, 1] },
    expected: null,
    tolerance: 1e-15,
  },
  {
    name: '(0, 1.1e-16, −0.9999999999999998) → z: three gave (0.447, 0, 0, 0.894)',
    source: issue(24932, 'Insufficient float accuracy in Quaternion.setFromUnitVectors'),
    input: { from: [0, 1.1102230246251563e-16, -0.9999999999999998], to: [0, 0, 1] },
    expected: null,
    tolerance: 1e-15,
  },
  {
    name: 'z → (0, 2.2e-16, −0.9999999999999996): three turned z to (0, 0.8, 0.6)',
    source: issue(21477, 'Quaternion.setFromUnitVectors lacks precision for close to opposite vectors'),
    input: { from: [0, 0, 1], to: [0, 2.2204460492503128e-16, -0.9999999999999996] },
    expected: null,
    tolerance: 1e-15,
  },
];

/** `angleTo`: to itself 0, to Euler(0, π, 0) π; to Euler(0, 2π, 0) three asserts `angle − 2π ≤ eps` (vacuous). */
export const angleTo: Case<{ yAngle: number }, number>[] = [
  { name: 'identity to itself: 0', source: q('angleTo'), input: { yAngle: 0 }, expected: 0, tolerance: EPS },
  {
    name: 'identity to Euler(0, π, 0): π',
    source: q('angleTo'),
    input: { yAngle: Math.PI },
    expected: Math.PI,
    tolerance: EPS,
  },
  {
    name: 'identity to Euler(0, 2π, 0): 0',
    source: q('angleTo'),
    input: { yAngle: 2 * Math.PI },
    expected: 0,
    tolerance: EPS,
    status: convention(
      'three asserts angleTo − 2π ≤ eps (always true); a turn of 2π is the identity, quat.angleBetween gives 0',
    ),
  },
];

/** Products and conjugate, with Constants.tests.js's (x, y, z, w) = (2, 3, 4, 5). */
export const algebra: Case<{ op: 'conjugate' | 'premultiply'; a: Q; b: Q }, Q>[] = [
  {
    name: 'conjugate of (2, 3, 4, 5)',
    source: q('inverse/conjugate'),
    input: { op: 'conjugate', a: [2, 3, 4, 5], b: [0, 0, 0, 1] },
    expected: [-2, -3, -4, 5],
    tolerance: 0,
  },
  {
    name: 'a.premultiply(b) = b·a = (42, −32, −2, 58)',
    source: q('premultiply'),
    input: { op: 'premultiply', a: [2, 3, 4, 5], b: [4, -3, -8, 5] },
    expected: [42, -32, -2, 58],
    tolerance: EPS,
  },
];

/** `equals` is component-wise in three.js; our `quat.equals` is "the same rotation" (q ≡ −q). */
export const equals: Case<{ a: Q; b: Q }, boolean>[] = [
  {
    name: '(2, 3, 4, 5) and its negation',
    source: q('equals'),
    input: { a: [2, 3, 4, 5], b: [-2, -3, -4, -5] },
    expected: true,
    tolerance: 0,
    status: convention('three: !a.equals(−a) (components); quat.equals: q ≡ −q, the same rotation'),
  },
  {
    name: 'a copy of b equals b',
    source: q('equals'),
    input: { a: [-2, -3, -4, -5], b: [-2, -3, -4, -5] },
    expected: true,
    tolerance: 0,
  },
  {
    name: '(2, 3, 4, 5) and (2, −3, 4, 5) differ',
    source: q('equals'),
    input: { a: [2, 3, 4, 5], b: [2, -3, 4, 5] },
    expected: false,
    tolerance: 0,
  },
];

/** Per order: `setFromEuler` vs `setFromRotationMatrix(makeRotationFromEuler)`, for Euler(0.1, −0.3, 0.25). */
export const eulerQuatVsMatrix: Case<{ x: number; y: number; z: number; order: ThreeOrder }, null>[] = ORDERS.map(
  (order) => ({
    name: `Euler(0.1, −0.3, 0.25, '${order}')`,
    source: q('setFromEuler/setFromRotationMatrix'),
    input: { x: 0.1, y: -0.3, z: 0.25, order },
    expected: null,
    tolerance: 0.001,
  }),
);

const UNIT_ANGLES: readonly V[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];
/** Per order and per unit angle vector: Euler → quaternion → Euler gives the angles back (0.001). */
export const eulerQuatRoundTrip: Case<{ angles: V; order: ThreeOrder }, V>[] = ORDERS.flatMap((order) =>
  UNIT_ANGLES.map((angles) => ({
    name: `'${order}' ${JSON.stringify(angles)}`,
    source: q('setFromEuler/setFromQuaternion'),
    input: { angles, order },
    expected: angles,
    tolerance: 0.001,
  })),
);
/** Per order and unit angle vector: (1, 0, 0) turned by the quaternion and by the matrix agree (0.001). */
export const multiplyVector3: Case<{ angles: V; order: ThreeOrder }, null>[] = ORDERS.flatMap((order) =>
  UNIT_ANGLES.map((angles) => ({
    name: `'${order}' ${JSON.stringify(angles)}`,
    source: q('multiplyVector3'),
    input: { angles, order },
    expected: null,
    tolerance: 0.001,
  })),
);
/** q1·q2·q3 of Euler (1,0,0), (0,1,0), (0,0,1) 'XYZ' vs the quaternion of m1·m2·m3 (three: no sign check, 0.001). */
export const multiplyQuaternions: Case<null, null>[] = [
  {
    name: 'q1 q2 q3 = quaternion of m1 m2 m3',
    source: q('multiplyQuaternions/multiply'),
    input: null,
    expected: null,
    tolerance: 0.001,
  },
];

/** Euler.tests.js: eulerZero, eulerAxyz = (1, 0, 0, 'XYZ'), eulerAzyx = (0, 1, 0, 'ZYX'). */
const EULERS: readonly { name: string; angles: V; order: ThreeOrder }[] = [
  { name: 'eulerZero', angles: [0, 0, 0], order: 'XYZ' },
  { name: 'eulerAxyz', angles: [1, 0, 0], order: 'XYZ' },
  { name: 'eulerAzyx', angles: [0, 1, 0], order: 'ZYX' },
];
export type EulerCheck = 'quaternion round trip' | 'matrix round trip' | 'reorder YZX' | 'reorder ZXY';
/** Tolerance: three's quatEquals (sum of |Δ| < 1e-4) and matrixEquals4 (each |Δ| ≤ 1e-4). */
export const eulerSuite: Case<{ angles: V; order: ThreeOrder; check: EulerCheck }, null>[] = EULERS.flatMap(
  ({ name, angles, order }) => [
    {
      name: `${name}: Quaternion.setFromEuler / Euler.setFromQuaternion`,
      source: e('Quaternion.setFromEuler/Euler.setFromQuaternion'),
      input: { angles, order, check: 'quaternion round trip' as const },
      expected: null,
      tolerance: 1e-4,
    },
    {
      name: `${name}: Matrix4.makeRotationFromEuler / Euler.setFromRotationMatrix`,
      source: e('Matrix4.makeRotationFromEuler/Euler.setFromRotationMatrix'),
      input: { angles, order, check: 'matrix round trip' as const },
      expected: null,
      tolerance: 1e-4,
    },
    {
      name: `${name}: reorder('YZX') keeps the rotation`,
      source: e('reorder'),
      input: { angles, order, check: 'reorder YZX' as const },
      expected: null,
      tolerance: 1e-4,
    },
    {
      name: `${name}: reorder('ZXY') keeps the rotation`,
      source: e('reorder'),
      input: { angles, order, check: 'reorder ZXY' as const },
      expected: null,
      tolerance: 1e-4,
    },
  ],
);

/** Matrix4: `makeRotationX/Y/Z(π/6)` and `makeRotationAxis`, expected given with `set()` (row by row). */
const b = Math.sqrt(3) / 2;
export const makeRotation: Case<{ axis: V; angle: number }, readonly number[]>[] = [
  {
    name: 'makeRotationX(π/6)',
    source: m('makeRotationX'),
    input: { axis: [1, 0, 0], angle: Math.PI / 6 },
    expected: [1, 0, 0, 0, 0, b, -0.5, 0, 0, 0.5, b, 0, 0, 0, 0, 1],
    tolerance: 1e-4,
  },
  {
    name: 'makeRotationY(π/6)',
    source: m('makeRotationY'),
    input: { axis: [0, 1, 0], angle: Math.PI / 6 },
    expected: [b, 0, 0.5, 0, 0, 1, 0, 0, -0.5, 0, b, 0, 0, 0, 0, 1],
    tolerance: 1e-4,
  },
  {
    name: 'makeRotationZ(π/6)',
    source: m('makeRotationZ'),
    input: { axis: [0, 0, 1], angle: Math.PI / 6 },
    expected: [b, -0.5, 0, 0, 0.5, b, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    tolerance: 1e-4,
  },
  {
    name: 'makeRotationAxis((1.5, 0, 1)/‖·‖, 45°)',
    source: m('makeRotationAxis'),
    input: { axis: [1.5, 0, 1], angle: Math.PI / 4 },
    expected: [
      0.9098790095958609, -0.39223227027636803, 0.13518148560620882, 0, 0.39223227027636803, 0.7071067811865476,
      -0.588348405414552, 0, 0.13518148560620882, 0.588348405414552, 0.7972277715906868, 0, 0, 0, 0, 1,
    ],
    tolerance: 1e-4,
  },
];
/** `set(1..16)` and `.elements` / `toArray()`: column-major. */
export const layout: Case<readonly number[], readonly number[]>[] = [
  {
    name: 'set(1, 2, …, 16).toArray() = [1, 5, 9, 13, 2, …]',
    source: m('toArray'),
    input: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16],
    expected: [1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16],
    tolerance: 0,
  },
];

/**
 * compose(t, r, s) → decompose → compose gives the same matrix: for each scale and rotation of the test,
 * over its 9 translations. Ours: `mat4.compose(t, R·S)`, decomposed by `mat3.polar` (R·D: a negative
 * scale goes into D, where three's decompose puts one sign into its scale): the matrices must agree.
 */
export const SCALES: readonly V[] = [
  [1, 1, 1],
  [2, 2, 2],
  [1, -1, 1],
  [-1, 1, 1],
  [1, 1, -1],
  [2, -2, 1],
  [-1, 2, -2],
  [-1, -1, -1],
  [-2, -2, -2],
];
export const TRANSLATIONS: readonly V[] = [
  [0, 0, 0],
  [3, 0, 0],
  [0, 4, 0],
  [0, 0, 5],
  [-6, 0, 0],
  [0, -7, 0],
  [0, 0, -8],
  [-2, 5, -9],
  [-2, -5, -9],
];
export type Rotation = { euler: V } | { quaternion: Q };
const ROTATIONS: readonly { name: string; r: Rotation }[] = [
  { name: 'identity', r: { quaternion: [0, 0, 0, 1] } },
  { name: 'Euler(1, 1, 0)', r: { euler: [1, 1, 0] } },
  { name: 'Euler(1, −1, 1)', r: { euler: [1, -1, 1] } },
  { name: '(0, 0.924, 0, 0.383)', r: { quaternion: [0, 0.9238795292366128, 0, 0.38268342717215614] } },
];
export const composeDecompose: Case<{ s: V; r: Rotation }, null>[] = SCALES.flatMap((s) =>
  ROTATIONS.map(({ name, r }) => ({
    name: `scale ${JSON.stringify(s)}, rotation ${name}`,
    source: m('compose/decompose'),
    input: { s, r },
    expected: null,
    tolerance: 1e-4,
  })),
);
