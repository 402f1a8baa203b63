/**
 * The page's look-at (eye, target, up) as three libraries write it: three.js, gl-matrix and glm (C++). The code is
 * text for the reader to copy; the matrices it returns are computed here by src/math (neither gl-matrix nor glm is
 * bundled), and tests/unit/camera-libraries.test.ts runs that very text against three.js and gl-matrix, and glm's
 * formula, to prove them equal. What each result is for the page (its View, its Cam, Cam's rotation) is a predicate
 * with its tolerance, not a constant.
 */
import { camera, mat4, type Mat4, type Vec3 } from '../../math';
import { urlNumber } from '../../ui/url';
import { claims } from '../../ui/claims';

export interface LookAtInputs {
  readonly eye: Vec3;
  readonly target: Vec3;
  readonly up: Vec3;
}

export type Library = 'three' | 'glMatrix' | 'glm';
export const LIBRARIES: readonly Library[] = ['three', 'glMatrix', 'glm'];

/** What a returned matrix is for the page, decided by `relationOf`. */
export type Relation = 'view' | 'cam' | 'camRotation' | 'identity' | 'none';

export interface LibraryResult {
  /** The expression that holds it after the code has run (`camera.matrixWorld`, `out`, `m`). */
  readonly expr: string;
  /** Its 16 numbers as the library stores them: column-major, Float32 for gl-matrix and glm. */
  readonly stored: readonly number[];
  /** The same matrix, read back into rows. */
  readonly matrix: Mat4;
  readonly relation: Relation;
  /** Its largest difference from the page's matrix it is said to be (from View when it is none of them). */
  readonly error: number;
}

export interface LibrarySnippet {
  readonly library: Library;
  /** The code shown, its first line the library's import. */
  readonly code: string;
  readonly results: readonly LibraryResult[];
}

/** The import each snippet starts with: a test evaluates the rest, the library given as a parameter. */
export const IMPORTS: Readonly<Record<Library, string>> = {
  three: "import * as THREE from 'three';",
  glMatrix: "import { mat4 } from 'gl-matrix';",
  glm: '#include <glm/gtc/matrix_transform.hpp>',
};

/** gl-matrix's `glMatrix.EPSILON`: mat4.lookAt returns I when eye and center are this close in x, y and z. */
export const GL_MATRIX_EPSILON = 1e-6;
/** A double matrix (three.js) is the page's within this × max(1, largest entry): two ways to build it, rounded. */
export const DOUBLE_TOLERANCE = 1e-12;
/** A Float32 matrix (gl-matrix, glm) is within this × max(1, largest entry): 2⁻²³, twice a float's rounding. */
export const FLOAT32_TOLERANCE = 2 ** -23;

/** A number in code: the shortest text that reads back as the same double (what was typed stays as typed). */
const num = (x: number): string => urlNumber(x);
const list = (v: Vec3): string => v.map(num).join(', ');

/** Cam's rotation only: its columns right, up, back, and no translation (three.js Matrix4.lookAt). */
export function camRotation(Cam: Mat4): Mat4 {
  const rows = mat4.toRows(Cam);
  return mat4.fromRows(rows.map((row, r) => row.map((x, c) => (c === 3 ? (r === 3 ? 1 : 0) : x))));
}

/** Largest |a − b| entry by entry. */
const difference = (a: Mat4, b: Mat4): number => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));

/**
 * What `m` is for the page: View, Cam or Cam's rotation, the first within `tolerance` × max(1, its largest entry),
 * `expected` tried first (a camera at the origin looking down −z has Cam = View = its rotation: each is said as what
 * its library means it to be); else none. Its error is the difference from the one it is, or from View when none.
 * (The identity is said only of gl-matrix's early exit, by its own test: glMatrixGivesIdentity.)
 */
export function relationOf(
  m: Mat4,
  page: { readonly Cam: Mat4; readonly View: Mat4 },
  tolerance: number,
  expected: Relation = 'view',
): { relation: Relation; error: number } {
  const all: readonly [Relation, Mat4][] = [
    ['view', page.View],
    ['cam', page.Cam],
    ['camRotation', camRotation(page.Cam)],
  ];
  const candidates = [...all.filter(([r]) => r === expected), ...all.filter(([r]) => r !== expected)];
  const scale = Math.max(1, ...m.map(Math.abs));
  for (const [relation, other] of candidates) {
    const error = difference(m, other);
    if (error <= tolerance * scale) return { relation, error };
  }
  return { relation: 'none', error: difference(m, page.View) };
}

function result(
  expr: string,
  matrix: Mat4,
  float32: boolean,
  page: { readonly Cam: Mat4; readonly View: Mat4 },
  expected: Relation = 'view',
): LibraryResult {
  const stored = Array.from(mat4.toColumnMajor(matrix), (x) => (float32 ? Math.fround(x) : x));
  const read = mat4.fromColumnMajor(stored);
  return {
    expr,
    stored,
    matrix: read,
    ...relationOf(read, page, float32 ? FLOAT32_TOLERANCE : DOUBLE_TOLERANCE, expected),
  };
}

/** gl-matrix's out: View, or the identity of its early exit (said as such, whatever the page's camera). */
function glMatrixResult(inputs: LookAtInputs, View: Mat4, page: { readonly Cam: Mat4; readonly View: Mat4 }) {
  if (!glMatrixGivesIdentity(inputs)) return result('out', View, true, page);
  const identity = result('out', mat4.identity(), true, page);
  return { ...identity, relation: 'identity' as const, error: difference(page.View, identity.matrix) };
}

/** gl-matrix's own early exit: eye and center within its EPSILON in every coordinate. */
export const glMatrixGivesIdentity = ({ eye, target }: LookAtInputs): boolean =>
  eye.every((x, i) => Math.abs(x - target[i]!) < GL_MATRIX_EPSILON);

const threeCode = ({ eye, target, up }: LookAtInputs): string =>
  [
    IMPORTS.three,
    'const camera = new THREE.PerspectiveCamera();',
    `camera.position.set(${list(eye)});`,
    `camera.up.set(${list(up)});`,
    `camera.lookAt(${list(target)});`,
    'camera.updateMatrixWorld();',
    'const rotation = new THREE.Matrix4().lookAt(',
    `  new THREE.Vector3(${list(eye)}),`,
    `  new THREE.Vector3(${list(target)}),`,
    `  new THREE.Vector3(${list(up)}),`,
    ');',
  ].join('\n');

const glMatrixCode = ({ eye, target, up }: LookAtInputs): string =>
  [
    IMPORTS.glMatrix,
    `const eye = [${list(eye)}];`,
    `const center = [${list(target)}];`,
    `const up = [${list(up)}];`,
    'const out = mat4.create();',
    'mat4.lookAt(out, eye, center, up);',
  ].join('\n');

const glmCode = ({ eye, target, up }: LookAtInputs): string =>
  [
    IMPORTS.glm,
    'glm::mat4 m = glm::lookAt(',
    `  glm::vec3(${list(eye)}),`,
    `  glm::vec3(${list(target)}),`,
    `  glm::vec3(${list(up)}));`,
  ].join('\n');

/**
 * The three snippets for inputs that camera.lookAt accepts, each with the matrices it returns (computed by src/math
 * for these very inputs) and what they are for the page (`page`: the Cam and View it shows).
 * @throws RangeError when camera.lookAt refuses the inputs (the card shows the page's refusal instead).
 */
export function librarySnippets(
  inputs: LookAtInputs,
  page: { readonly Cam: Mat4; readonly View: Mat4 },
): readonly LibrarySnippet[] {
  const View = camera.lookAt(inputs.eye, inputs.target, inputs.up);
  const Cam = camera.frame(inputs.eye, inputs.target, inputs.up);
  return [
    {
      library: 'three',
      code: threeCode(inputs),
      results: [
        result('camera.matrixWorld', Cam, false, page, 'cam'),
        result('camera.matrixWorldInverse', View, false, page),
        result('rotation', camRotation(Cam), false, page, 'camRotation'),
      ],
    },
    { library: 'glMatrix', code: glMatrixCode(inputs), results: [glMatrixResult(inputs, View, page)] },
    { library: 'glm', code: glmCode(inputs), results: [result('m', View, true, page)] },
  ];
}

/** The 16 stored numbers as the library's array: four to a line, one column each (`decimals` digits). */
export function storedText(stored: readonly number[], decimals: number): string {
  const cells = stored.map((x) => (Math.abs(x) < 0.5 * 10 ** -decimals ? 0 : x).toFixed(decimals));
  const width = Math.max(...cells.map((c) => c.length));
  const lines = [0, 1, 2, 3].map((c) =>
    cells
      .slice(4 * c, 4 * c + 4)
      .map((s) => s.padStart(width))
      .join(', '),
  );
  return `[${lines.join(',\n ')}]`;
}

/** The card's conditional sentences and their predicates: its own table, beside the page's CLAIMS (state.ts). */
export const LIBRARY_CLAIMS = claims([
  {
    predicate: 'relationOf (libraries.ts)',
    messages: [
      'camera.libsIsView',
      'camera.libsIsCam',
      'camera.libsIsRotation',
      'camera.libsIsIdentity',
      'camera.libsIsNone',
    ],
    tolerance:
      'entry by entry within DOUBLE_TOLERANCE = 10⁻¹² (three.js, doubles) or FLOAT32_TOLERANCE = 2⁻²³ (gl-matrix, glm: Float32) × max(1, largest entry), the library’s meaning tried first (matrixWorld Cam, Matrix4.lookAt Cam’s rotation, else View), then the others',
  },
  {
    predicate: 'glMatrixGivesIdentity',
    messages: ['camera.libsIsIdentity'],
    tolerance:
      '|eye − center| < GL_MATRIX_EPSILON = 10⁻⁶ in x, y and z: gl-matrix’s own test, it returns I (its error: the page’s View from I)',
  },
  {
    predicate: 'Derived.refusal (the snippets)',
    messages: ['camera.poleRefusal'],
    tolerance:
      'camera.lookAt(eye, target, y) refused at the pole: no snippet; the page’s refusal and what each library does instead (librariesAtSingular)',
  },
  {
    predicate: 'threeNudges (libraries.ts)',
    messages: ['camera.libsThreeNudges', 'camera.libsRounding'],
    tolerance: 'three.js’s own tests, exact: |eye − target|² = 0 or |up × back|² = 0; else its right is the noise’s',
  },
  {
    predicate: 'glMatrixGivesIdentity, glMatrixGivesZeroRows (libraries.ts)',
    messages: ['camera.libsGlMatrixIdentity', 'camera.libsGlMatrixZeroRows', 'camera.libsRounding'],
    tolerance: 'gl-matrix’s own tests: |eye − center| < EPSILON = 10⁻⁶ in x, y, z; then |up × z| = 0 exactly',
  },
  {
    predicate: 'glmGivesNaN (libraries.ts)',
    messages: ['camera.libsGlmNaN', 'camera.libsRounding'],
    tolerance: 'glm’s formula in floats: |center − eye|² or |f × up|² = 0 in float32: normalize(0) = NaN',
  },
]);

// ---- where the page's camera.lookAt refuses (eye = target, up = 0, up ∥ the view): what each library does ----

/** What a library does with inputs the page refuses, each decided by the library's own test (never an error). */
export type SingularOutcome = 'nudges' | 'identity' | 'zeroRows' | 'nan' | 'rounding';

const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const lengthSq = (v: Vec3): number => v[0] * v[0] + v[1] * v[1] + v[2] * v[2];

/**
 * three.js Matrix4.lookAt's own two tests, in doubles as it computes: z = eye − target of length 0 (it takes z = +z),
 * or up × normalize(z) of length 0 (it nudges z by 0.0001). Either way it returns a matrix.
 */
export function threeNudges(inputs: LookAtInputs): boolean {
  const back = backOf(inputs);
  return back === null || lengthSq(cross(inputs.up, back)) === 0;
}

/** normalize(eye − target) as three.js computes it (divided by its length), null when eye = target exactly. */
function backOf({ eye, target }: LookAtInputs): Vec3 | null {
  const z: Vec3 = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
  if (lengthSq(z) === 0) return null;
  const length = Math.sqrt(lengthSq(z));
  return [z[0] / length, z[1] / length, z[2] / length];
}

/** gl-matrix's own test for its right row, after its early exit: up × normalize(eye − center) of length 0 (then 0). */
export function glMatrixGivesZeroRows({ eye, target, up }: LookAtInputs): boolean {
  if (glMatrixGivesIdentity({ eye, target, up })) return false;
  const z: Vec3 = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
  const inverse = 1 / Math.sqrt(lengthSq(z));
  const [z0, z1, z2] = [z[0] * inverse, z[1] * inverse, z[2] * inverse];
  const x: Vec3 = [up[1] * z2 - up[2] * z1, up[2] * z0 - up[0] * z2, up[0] * z1 - up[1] * z0];
  return !Math.sqrt(lengthSq(x));
}

/**
 * glm's lookAtRH in floats: f = normalize(center − eye), s = normalize(cross(f, up)); normalize(v) =
 * v · inversesqrt(v · v) is 0 · ∞ = NaN when v = 0 in float.
 */
export function glmGivesNaN({ eye, target, up }: LookAtInputs): boolean {
  const f32 = (v: Vec3): Vec3 => [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];
  const [e, c, u] = [f32(eye), f32(target), f32(up)];
  const d = f32([c[0] - e[0], c[1] - e[1], c[2] - e[2]]);
  if (Math.fround(lengthSq(d)) === 0) return true;
  const inverse = Math.fround(1 / Math.sqrt(Math.fround(lengthSq(d))));
  const f = f32([d[0] * inverse, d[1] * inverse, d[2] * inverse]);
  return Math.fround(lengthSq(f32(cross(f, u)))) === 0;
}

/** Each library's outcome at inputs the page refuses: its own singular way, else a matrix from rounding noise. */
export function librariesAtSingular(inputs: LookAtInputs): Readonly<Record<Library, SingularOutcome>> {
  return {
    three: threeNudges(inputs) ? 'nudges' : 'rounding',
    glMatrix: glMatrixGivesIdentity(inputs) ? 'identity' : glMatrixGivesZeroRows(inputs) ? 'zeroRows' : 'rounding',
    glm: glmGivesNaN(inputs) ? 'nan' : 'rounding',
  };
}

/** |up × back|, back = normalize(eye − target): what the libraries normalize their right from (0 where singular). */
export function upCrossBack(inputs: LookAtInputs): number {
  const back = backOf(inputs);
  return back === null ? 0 : Math.sqrt(lengthSq(cross(inputs.up, back)));
}
