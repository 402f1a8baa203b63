/**
 * Cases read from scipy's own tests, scipy/spatial/transform/tests/test_rotation.py at the commit below.
 * Quaternions scalar-last, matrices row-major, angles in degrees where scipy's test uses degrees.
 * `tolerance` is on `closeExcess` (≤ 0: within scipy's rtol/atol, given with each case) unless said.
 */
import { convention, type Case, type Source } from './harness';
import { seeded } from '../helpers';

const at = (test: string): Source => ({
  repo: 'scipy/scipy',
  file: 'scipy/spatial/transform/tests/test_rotation.py',
  commit: '3dbf660a919b1479cdf30d533176053b428d08d3',
  test,
});
type Q = readonly number[];
type Rows = readonly (readonly number[])[];
const S2 = Math.SQRT1_2;
const close = { rtol: 4 * Math.sqrt(2 ** -52), atol: 0 };
export interface Close {
  rtol: number;
  atol: number;
}

/** `Rotation.from_quat(q).as_quat()` (canonical=False keeps the sign). */
export const fromQuatAsQuat: Case<{ q: Q; close: Close }, Q>[] = [
  {
    name: '[3, 4, 0, 0] normalized',
    source: at('test_generic_quat_matrix'),
    input: { q: [3, 4, 0, 0], close },
    expected: [0.6, 0.8, 0, 0],
    tolerance: 0,
  },
  {
    name: '[5, 12, 0, 0] normalized',
    source: at('test_generic_quat_matrix'),
    input: { q: [5, 12, 0, 0], close },
    expected: [5 / 13, 12 / 13, 0, 0],
    tolerance: 0,
  },
  {
    name: '[0, 0, 0, −1] kept as given',
    source: at('test_quat_double_cover'),
    input: { q: [0, 0, 0, -1], close: { rtol: 0, atol: 0 } },
    expected: [0, 0, 0, -1],
    tolerance: 0,
  },
];

/** `as_quat(canonical=True)`: w > 0, or w = 0 and the first non-zero component > 0. */
const canonicalCase = (name: string, test: string, q: Q, expected: Q): Case<{ q: Q; close: Close }, Q> => ({
  name,
  source: at(test),
  input: { q, close },
  expected,
  tolerance: 0,
});
const n = (q: Q) => {
  const l = Math.hypot(...q);
  return q.map((c) => c / l);
};
export const canonical: Case<{ q: Q; close: Close }, Q>[] = [
  canonicalCase('w < 0', 'test_quat_canonical', [0, 0, 0, -1], [0, 0, 0, 1]),
  canonicalCase('w = 0, x < 0', 'test_quat_canonical', [-1, 0, 0, 0], [1, 0, 0, 0]),
  canonicalCase('w = 0, x = 0, y < 0', 'test_quat_canonical', [0, -1, 0, 0], [0, 1, 0, 0]),
  canonicalCase('w = 0, x = y = 0, z < 0', 'test_quat_canonical', [0, 0, -1, 0], [0, 0, 1, 0]),
  canonicalCase('w > 0, y < 0 kept', 'test_quat_canonical', n([0, -0.1, 0, 0.9]), n([0, -0.1, 0, 0.9])),
  canonicalCase('w > 0, z < 0 kept', 'test_quat_canonical', n([0, 0, -0.1, 0.9]), n([0, 0, -0.1, 0.9])),
  canonicalCase('[−1, 0, 0, 0]', 'test_quat_double_to_canonical_single_cover', [-1, 0, 0, 0], [1, 0, 0, 0]),
  canonicalCase('[0, −1, 0, 0]', 'test_quat_double_to_canonical_single_cover', [0, -1, 0, 0], [0, 1, 0, 0]),
  canonicalCase('[0, 0, −1, 0]', 'test_quat_double_to_canonical_single_cover', [0, 0, -1, 0], [0, 0, 1, 0]),
  canonicalCase('[0, 0, 0, −1]', 'test_quat_double_to_canonical_single_cover', [0, 0, 0, -1], [0, 0, 0, 1]),
  canonicalCase(
    '[−1, −1, −1, −1]',
    'test_quat_double_to_canonical_single_cover',
    [-1, -1, -1, -1],
    [0.5, 0.5, 0.5, 0.5],
  ),
];

/** Products of `r` (90° about x) and inverses, left to right, signs kept (scipy's composition is Hamilton's). */
type Factor = readonly [q: Q, inverse: boolean];
const r: Factor = [[1, 0, 0, 1], false];
const rInv: Factor = [[1, 0, 0, 1], true];
const dc = (
  name: string,
  factors: readonly Factor[],
  expected: Q,
  atol = 0,
): Case<{ factors: readonly Factor[]; close: Close }, Q> => ({
  name,
  source: at('test_quat_double_cover'),
  input: { factors, close: { rtol: close.rtol, atol } },
  expected,
  tolerance: 0,
});
export const composition = [
  dc('r = [1, 0, 0, 1]/√2', [r], [S2, 0, 0, S2]),
  dc('r.inv()', [rInv], [-S2, 0, 0, S2]),
  dc('r·r·r = [1, 0, 0, −1]/√2', [r, r, r], [S2, 0, 0, -S2]),
  dc('(r·r·r).inv() = r.inv()³', [rInv, rInv, rInv], [-S2, 0, 0, -S2]),
  dc('r·r.inv() = identity', [r, rInv], [0, 0, 0, 1], 2e-16),
  dc('r³·(r³).inv() = identity', [r, r, r, rInv, rInv, rInv], [0, 0, 0, 1], 2e-16),
  dc('r·r³ = [0, 0, 0, −1]', [r, r, r, r], [0, 0, 0, -1], 2e-16),
  dc('r.inv()·(r³).inv() = [0, 0, 0, −1]', [rInv, rInv, rInv, rInv], [0, 0, 0, -1], 2e-16),
];

/**
 * `Rotation.from_quat(q).as_matrix()`. scipy asks atol 1e-16 on the zero entries of the 90° matrices; our
 * `mat3.fromQuat` writes the diagonal as `1 − 2(y² + z²)`, which gives 2.2e-16 (one ulp of 1) there where
 * scipy's `w² + x² − y² − z²` gives 0: checked at atol 2.3e-16 and reported to the lead.
 */
const ulpDiagonal = convention(
  "mat3.fromQuat diagonal 1 − 2(y² + z²) = 2.2e-16, not 0, for a 90° quaternion: atol 2.3e-16, not scipy's 1e-16",
);
export const asMatrix: Case<{ q: Q; close: Close }, Rows>[] = [
  {
    name: '[0, 0, 1, 1]: 90° about z',
    source: at('test_as_matrix_from_generic_input'),
    input: { q: [0, 0, 1, 1], close: { rtol: close.rtol, atol: 2.3e-16 } },
    expected: [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    tolerance: 0,
    status: ulpDiagonal,
  },
  {
    name: '[0, 1, 0, 1]: 90° about y',
    source: at('test_as_matrix_from_generic_input'),
    input: { q: [0, 1, 0, 1], close: { rtol: close.rtol, atol: 2.3e-16 } },
    expected: [
      [0, 0, 1],
      [0, 1, 0],
      [-1, 0, 0],
    ],
    tolerance: 0,
    status: ulpDiagonal,
  },
  {
    name: '[1, 2, 3, 4]',
    source: at('test_as_matrix_from_generic_input'),
    input: { q: [1, 2, 3, 4], close },
    expected: [
      [0.4 / 3, -2 / 3, 2.2 / 3],
      [2.8 / 3, 1 / 3, 0.4 / 3],
      [-1 / 3, 2 / 3, 2 / 3],
    ],
    tolerance: 0,
  },
];

/**
 * `Rotation.from_matrix(m).as_quat()` for a matrix printed to 7 digits (so 1e-8 off a rotation). scipy
 * projects onto the rotations; our `quat.fromMat3` does not (its JSDoc: take `mat3.polar(m).R` first), so
 * the case goes through `mat3.polar` (without it: 1.2e-8 off, past scipy's atol 1e-8).
 */
export const fromMatrix: Case<{ rows: Rows; close: Close }, Q>[] = [
  {
    name: 'the printed matrix of [1, 1, 6, 1]/√39',
    source: at('test_from_matrix_calculation'),
    input: {
      rows: [
        [-0.8974359, -0.2564103, 0.3589744],
        [0.3589744, -0.8974359, 0.2564103],
        [0.2564103, 0.3589744, 0.8974359],
      ],
      close: { rtol: close.rtol, atol: 1e-8 },
    },
    expected: [1, 1, 6, 1].map((c) => c / Math.sqrt(39)),
    tolerance: 0,
    status: convention(
      'quat.fromMat3 does not orthonormalize its input (documented): the case takes mat3.polar(m).R first',
    ),
  },
];

/** `Rotation.from_euler(seq, angles, degrees=True).as_matrix()`. */
type EulerIn = { seq: string; anglesDeg: readonly number[]; close: Close };
const eul = (
  test: string,
  seq: string,
  anglesDeg: readonly number[],
  expected: Rows,
  atol: number,
  rtol = close.rtol,
): Case<EulerIn, Rows> => ({
  name: `'${seq}' ${JSON.stringify(anglesDeg)}°`,
  source: at(test),
  input: { seq, anglesDeg, close: { rtol, atol } },
  expected,
  tolerance: 0,
});
const A3 = [
  [30, 60, 45],
  [30, 60, 30],
  [45, 30, 60],
] as const;
const Rz90 = [
  [0, -1, 0],
  [1, 0, 0],
  [0, 0, 1],
];
export const fromEulerMatrix: Case<EulerIn, Rows>[] = [
  eul('test_single_intrinsic_extrinsic_rotation', 'z', [90], Rz90, 1e-16),
  eul('test_single_intrinsic_extrinsic_rotation', 'Z', [90], Rz90, 1e-16),
  eul(
    'test_from_euler_elementary_extrinsic_rotation',
    'zx',
    [90, 90],
    [
      [0, -1, 0],
      [0, 0, -1],
      [1, 0, 0],
    ],
    1e-12,
  ),
  ...[
    [
      [0.3061862, -0.25, 0.9185587],
      [0.8838835, 0.4330127, -0.1767767],
      [-0.3535534, 0.8660254, 0.3535534],
    ],
    [
      [0.5334936, -0.25, 0.8080127],
      [0.8080127, 0.4330127, -0.3995191],
      [-0.25, 0.8660254, 0.4330127],
    ],
    [
      [0.0473672, -0.6123725, 0.7891491],
      [0.6597396, 0.6123725, 0.4355958],
      [-0.75, 0.5, 0.4330127],
    ],
  ].map((m, i) => eul('test_from_euler_intrinsic_rotation_312', 'ZXY', A3[i]!, m, 1e-7)),
  ...[
    [
      [0.43559574, -0.78914913, 0.4330127],
      [0.65973961, -0.04736717, -0.75],
      [0.61237244, 0.61237244, 0.5],
    ],
    [
      [0.625, -0.64951905, 0.4330127],
      [0.64951905, 0.125, -0.75],
      [0.4330127, 0.75, 0.5],
    ],
    [
      [-0.1767767, -0.91855865, 0.35355339],
      [0.88388348, -0.30618622, -0.35355339],
      [0.4330127, 0.25, 0.8660254],
    ],
  ].map((m, i) => eul('test_from_euler_intrinsic_rotation_313', 'ZXZ', A3[i]!, m, 0)),
  ...[
    [
      [0.91855865, 0.1767767, 0.35355339],
      [0.25, 0.4330127, -0.8660254],
      [-0.30618622, 0.88388348, 0.35355339],
    ],
    [
      [0.96650635, -0.0580127, 0.25],
      [0.25, 0.4330127, -0.8660254],
      [-0.0580127, 0.89951905, 0.4330127],
    ],
    [
      [0.65973961, -0.04736717, 0.75],
      [0.61237244, 0.61237244, -0.5],
      [-0.43559574, 0.78914913, 0.4330127],
    ],
  ].map((m, i) => eul('test_from_euler_extrinsic_rotation_312', 'zxy', A3[i]!, m, 0)),
  ...[
    [
      [0.43559574, -0.65973961, 0.61237244],
      [0.78914913, -0.04736717, -0.61237244],
      [0.4330127, 0.75, 0.5],
    ],
    [
      [0.625, -0.64951905, 0.4330127],
      [0.64951905, 0.125, -0.75],
      [0.4330127, 0.75, 0.5],
    ],
    [
      [-0.1767767, -0.88388348, 0.4330127],
      [0.91855865, -0.30618622, -0.25],
      [0.35355339, 0.35355339, 0.8660254],
    ],
  ].map((m, i) => eul('test_from_euler_extrinsic_rotation_313', 'zxz', A3[i]!, m, 0)),
];

/** `from_euler(...).as_quat()`; and intrinsic = extrinsic reversed (`expected` is then the twin's input). */
export const fromEulerQuat: Case<EulerIn, Q>[] = [
  {
    name: "'z' 90° = [0, 0, 1, 1]/√2",
    source: at('test_from_euler_single_rotation'),
    input: { seq: 'z', anglesDeg: [90], close },
    expected: [0, 0, S2, S2],
    tolerance: 0,
  },
];
/** scipy draws 6 integer triples in [0, 180) with RandomState(0); ours are fixed triples in that range. */
export const rotationOrder: Case<{ anglesDeg: readonly number[]; close: Close }, null>[] = [
  [172, 47, 117],
  [0, 179, 64],
  [9, 21, 36],
  [83, 90, 12],
  [150, 1, 178],
  [67, 103, 115],
].map((anglesDeg) => ({
  name: `'xyz' ${JSON.stringify(anglesDeg)}° = 'ZYX' reversed`,
  source: at('test_from_euler_rotation_order'),
  input: { anglesDeg, close },
  expected: null,
  tolerance: 0,
}));

/**
 * as_euler(from_euler(angles)) = angles, atol 0, rtol 1e-12 (asymmetric) or 1.1e-13 (symmetric), for all
 * 24 sequences. scipy draws 1000 angle triples with RandomState(0); we draw 200 from a seeded generator,
 * in scipy's ranges: [−π, π), the middle one in [−π/2, π/2) (Tait-Bryan) or [0, π) (proper Euler).
 * Ours include angles down to 1.7e-4 rad, where one ulp of the quaternion (2.2e-16 rad) is already 1.3e-12
 * relative: we add atol 2⁻⁵¹ (4.4e-16 rad) to scipy's atol 0.
 */
export const EULER_ATOL = 2 ** -51;
const tait = ['xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx'];
const proper = ['xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
const both = (seqs: string[]) => [...seqs, ...seqs.map((s) => s.toUpperCase())];
function draws(seed: number, middle: readonly [number, number]): number[][] {
  const next = seeded(seed);
  const u = (lo: number, hi: number) => lo + (hi - lo) * next();
  return Array.from({ length: 200 }, () => [u(-Math.PI, Math.PI), u(middle[0], middle[1]), u(-Math.PI, Math.PI)]);
}
export const eulerRoundTrip: Case<{ seq: string; anglesRad: number[][] }, null>[] = [
  ...both(tait).map((seq, i) => ({
    name: `'${seq}' 200 random triples`,
    source: at('test_as_euler_asymmetric_axes'),
    input: { seq, anglesRad: draws(100 + i, [-Math.PI / 2, Math.PI / 2]) },
    expected: null,
    tolerance: 1e-12,
  })),
  ...both(proper).map((seq, i) => ({
    name: `'${seq}' 200 random triples`,
    source: at('test_as_euler_symmetric_axes'),
    input: { seq, anglesRad: draws(200 + i, [0, Math.PI]) },
    expected: null,
    tolerance: 1.1e-13,
  })),
];

/**
 * At gimbal lock: from_euler(as_euler(R)) = R to atol 1e-12 (the angles are not unique), and scipy warns
 * "Gimbal lock detected": ours must report `euler.isGimbalLock` for the angles it returns.
 */
export const eulerDegenerate: Case<{ seq: string; anglesDeg: readonly number[] }, null>[] = [
  ...both(tait).flatMap((seq) =>
    [
      [45, 90, 35],
      [35, -90, 20],
      [35, 90, 25],
      [25, -90, 15],
    ].map((anglesDeg) => ({
      name: `'${seq}' ${JSON.stringify(anglesDeg)}°`,
      source: at('test_as_euler_degenerate_asymmetric_axes'),
      input: { seq, anglesDeg },
      expected: null,
      tolerance: 1e-12,
    })),
  ),
  ...both(proper).flatMap((seq) =>
    [
      [15, 0, 60],
      [35, 0, 75],
      [60, 180, 35],
      [15, -180, 25],
    ].map((anglesDeg) => ({
      name: `'${seq}' ${JSON.stringify(anglesDeg)}°`,
      source: at('test_as_euler_degenerate_symmetric_axes'),
      input: { seq, anglesDeg },
      expected: null,
      tolerance: 1e-12,
    })),
  ),
];

/** `Rotation.from_rotvec(v).as_quat()` (radians). */
type V = readonly number[];
const k = 5e-4 / Math.sqrt(3);
export const fromRotvec: Case<{ v: V; close: Close }, Q>[] = [
  {
    name: '[1, 2, 2]',
    source: at('test_from_generic_rotvec'),
    input: { v: [1, 2, 2], close: { rtol: close.rtol, atol: 1e-7 } },
    expected: [0.3324983, 0.6649967, 0.6649967, 0.0707372],
    tolerance: 0,
  },
  {
    name: '[1, −1, 0.5]',
    source: at('test_from_generic_rotvec'),
    input: { v: [1, -1, 0.5], close: { rtol: close.rtol, atol: 1e-7 } },
    expected: [0.4544258, -0.4544258, 0.2272129, 0.7316889],
    tolerance: 0,
  },
  {
    name: '[0, 0, 0]',
    source: at('test_from_generic_rotvec'),
    input: { v: [0, 0, 0], close: { rtol: close.rtol, atol: 1e-7 } },
    expected: [0, 0, 0, 1],
    tolerance: 0,
  },
  {
    name: 'small angle 5e-4: w ≈ 1, xyz ≈ v/2',
    source: at('test_from_rotvec_small_angle'),
    input: { v: [k, -k, k], close },
    expected: [k / 2, -k / 2, k / 2, 1],
    tolerance: 0,
  },
  {
    name: '[0.2, 0.3, 0.4]',
    source: at('test_from_rotvec_small_angle'),
    input: { v: [0.2, 0.3, 0.4], close },
    expected: [0.09879603932153465, 0.14819405898230198, 0.1975920786430693, 0.9639685],
    tolerance: 0,
  },
  {
    name: '[0, 0, 0] exactly identity',
    source: at('test_from_rotvec_small_angle'),
    input: { v: [0, 0, 0], close: { rtol: 0, atol: 0 } },
    expected: [0, 0, 0, 1],
    tolerance: 0,
  },
];

/** `Rotation.from_quat(q).as_rotvec()`. */
export const asRotvec: Case<{ q: Q; close: Close }, V>[] = [
  {
    name: '[1, 2, −3, 2]',
    source: at('test_as_rotvec_single_nd_input'),
    input: { q: [1, 2, -3, 2], close },
    expected: [0.5772381, 1.1544763, -1.7317144],
    tolerance: 0,
  },
];
/** as_rotvec of a normalized q: `w = cos(‖v‖/2)` (rtol default) and `v × (x, y, z) = 0` (atol 1e-15). */
export const rotvecGeneric: Case<{ q: Q }, null>[] = [
  [1, 2, -1, 0.5],
  [1, -1, 1, 0.0003],
  [0, 0, 0, 1],
].map((q) => ({
  name: JSON.stringify(q),
  source: at('test_as_generic_rotvec'),
  input: { q },
  expected: null,
  tolerance: 1e-15,
}));
/** x → y, y → z, z → x: 120° about (1, 1, 1)/√3: the three components equal, norm 120°. */
export const rotvecDegrees: Case<{ rows: Rows }, number>[] = [
  {
    name: 'cyclic permutation: 120°, equal components',
    source: at('test_as_rotvec_degrees'),
    input: {
      rows: [
        [0, 0, 1],
        [1, 0, 0],
        [0, 1, 0],
      ],
    },
    expected: 120,
    tolerance: 0,
  },
];
/** as_rotvec(from_rotvec(v)) = v, in radians and (the same numbers) in degrees. */
export const rotvecPipeline: Case<{ v: V; degrees: boolean; close: Close }, V>[] = [
  [0, 0, 0],
  [1, -1, 2],
  [-3e-4, 3.5e-4, 7.5e-5],
].flatMap((v) =>
  [false, true].map((degrees) => ({
    name: `${JSON.stringify(v)}${degrees ? '°' : ' rad'}`,
    source: at('test_rotvec_calc_pipeline'),
    input: { v, degrees, close },
    expected: v,
    tolerance: 0,
  })),
);

/** `Rotation.from_matrix(m).apply(v)` and `apply(v, inverse=True)`. */
export const apply: Case<{ rows: Rows; v: V; inverse: boolean; close: Close }, V>[] = [
  {
    name: '90° about z: [1, 2, 3] → [−2, 1, 3]',
    source: at('test_apply_single_rotation_single_point'),
    input: { rows: Rz90, v: [1, 2, 3], inverse: false, close },
    expected: [-2, 1, 3],
    tolerance: 0,
  },
  {
    name: 'inverse: [1, 2, 3] → [2, −1, 3]',
    source: at('test_apply_single_rotation_single_point'),
    input: { rows: Rz90, v: [1, 2, 3], inverse: true, close },
    expected: [2, -1, 3],
    tolerance: 0,
  },
];

/**
 * `Rotation.align_vectors(a, b)` for one pair: the smallest R with `R b = a`, i.e. `quat.rotationBetween(b, a)`.
 * `expected` is R (row-major), or null when scipy only checks `R b = a` and `magnitude = π`.
 */
const atol12 = { rtol: close.rtol, atol: 1e-12 };
export const alignVectors: Case<{ a: V; b: V; close: Close }, Rows | null>[] = [
  {
    name: 'b = y onto a = x',
    source: at('test_align_vectors_parallel'),
    input: { a: [1, 0, 0], b: [0, 1, 0], close: atol12 },
    expected: [
      [0, 1, 0],
      [-1, 0, 0],
      [0, 0, 1],
    ],
    tolerance: 0,
  },
  {
    name: 'b = a = x: identity',
    source: at('test_align_vectors_parallel'),
    input: { a: [1, 0, 0], b: [1, 0, 0], close: atol12 },
    expected: [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
    tolerance: 0,
  },
  ...[
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ].map((a) => ({
    name: `b = −a, a = ${JSON.stringify(a)}: angle π, R b = a`,
    source: at('test_align_vectors_antiparallel'),
    input: { a, b: a.map((c) => -c), close: atol12 },
    expected: null,
    tolerance: 0,
  })),
  {
    name: 'b = −x, a = x turned by 1e-4 rad (near π): R b = a',
    source: at('test_align_vectors_antiparallel'),
    input: { a: [Math.cos(1e-4), Math.sin(1e-4) * 0.6, Math.sin(1e-4) * 0.8], b: [-1, 0, 0], close: atol12 },
    expected: null,
    tolerance: 0,
    status: convention(
      'scipy compares two weightings of a two-vector problem for 100 random near-π rotations; one pair here, checked as R b = a',
    ),
  },
];

/**
 * `Slerp([0, 1, 2], keys)(t)`: keys are the first three rows of `RandomState(0).uniform(size=(5, 4))` (checked against numpy),
 * normalized; between keys, our `quat.slerp` of the two keys at the local t. scipy flips w < 0 before
 * comparing (as_quat then `where(w < 0, −q, q)`), and so do we.
 */
export const slerpKeys: readonly Q[] = [
  [0.5488135, 0.71518937, 0.60276338, 0.54488318],
  [0.4236548, 0.64589411, 0.43758721, 0.891773],
  [0.96366276, 0.38344152, 0.79172504, 0.52889492],
];
export type SlerpCheck =
  | 'key 0 at t = 0'
  | 'key 1 at t = 1'
  | 'key 2 at t = 2'
  | 'constant speed on [0, 0.5]'
  | 'constant speed on [1, 2]'
  | 'double angle: cos θ(0.5, 1) = 2 cos² θ(0, 0.25) − 1';
export const slerp: Case<{ check: SlerpCheck; close: Close }, null>[] = (
  [
    'key 0 at t = 0',
    'key 1 at t = 1',
    'key 2 at t = 2',
    'constant speed on [0, 0.5]',
    'constant speed on [1, 2]',
    'double angle: cos θ(0.5, 1) = 2 cos² θ(0, 0.25) − 1',
  ] as const
).map((check) => ({ name: check, source: at('test_slerp'), input: { check, close }, expected: null, tolerance: 0 }));
