/**
 * The normals page's sentences at their boundaries: each predicate of CLAIMS driven through parse/derive
 * (singular of rank 2, 1 and 0, det < 0, N ∝ M, rotations, eigen-normals, angles just under 90°) and
 * checked against three.js (Matrix3.getNormalMatrix), gl-matrix (mat3.normalFromMat4) and the test's own lines.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import * as glMatrix from './gl64';
import { mat3 as ours } from '../../src/math';
import {
  CLAIMS,
  DEFAULT_STATE,
  derive,
  digitsBelow,
  parse,
  type Derived,
  type State,
} from '../../src/pages/normals/state';
import { messages } from '../../src/pages/normals/messages';
import './helpers'; // fast-check's fixed seed

const state = (query: string): State => parse(new URLSearchParams(query)).state;
const DEG = 180 / Math.PI;

/** M of a state as three.js builds it: the linear part times R_y(θ), row by row as Matrix3.set reads. */
function threeModel(s: State): THREE.Matrix3 {
  const L =
    s.m ??
    ours.fromRows([
      [s.scale[0], s.shear[0], s.shear[1]],
      [0, s.scale[1], s.shear[2]],
      [0, 0, s.scale[2]],
    ]);
  const linear = new THREE.Matrix3().set(
    ...(L as unknown as [number, number, number, number, number, number, number, number, number]),
  );
  const turn = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationY((s.turnDeg * Math.PI) / 180));
  return linear.multiply(turn);
}
/** three.js's normal matrix of M (zeros when M is singular). */
const threeNormal = (M: THREE.Matrix3) => new THREE.Matrix3().getNormalMatrix(new THREE.Matrix4().setFromMatrix3(M));
const vectors = (d: Derived) => d.mesh.normals.map((n) => new THREE.Vector3(...n));
const angleBetween = (a: THREE.Vector3, b: THREE.Vector3) => Math.atan2(a.clone().cross(b).length(), a.dot(b)) * DEG;
/** The largest angle between M n and N n over the mesh, by three.js. */
function threeMaxError(s: State, d: Derived): number {
  const M = threeModel(s),
    N = threeNormal(M);
  return Math.max(...vectors(d).map((n) => angleBetween(n.clone().applyMatrix3(M), n.clone().applyMatrix3(N))));
}
/** What a reader sees: the value at these decimals, in degrees and in radians (formatAngle adds 2 decimals in rad). */
const shown = (deg: number, digits: number) => [
  Number(deg.toFixed(digits)),
  Number(((deg * Math.PI) / 180).toFixed(digits + 2)) * DEG,
];

describe('normals CLAIMS: the table', () => {
  it('names only messages of the page, each predicate with a tolerance in words and numbers', () => {
    for (const c of CLAIMS) {
      for (const key of c.messages) expect(messages.en, key).toHaveProperty([key]);
      expect(c.tolerance).toMatch(/\d/);
    }
  });
});

describe('normals CLAIMS: t′ = M t is printed true (issue 21, item 2)', () => {
  it('default page: t′ is diag(2, 0.5, 1)·t, not over M’s largest entry', () => {
    const d = derive(DEFAULT_STATE);
    const s = d.samples[0]!;
    const t = new THREE.Vector3(...s.t).applyMatrix3(threeModel(DEFAULT_STATE));
    expect(s.tPrime[0]).toBeCloseTo(t.x, 14);
    expect(s.tPrime[1]).toBeCloseTo(t.y, 14);
    expect(s.tPrime[2]).toBeCloseTo(t.z, 14);
    expect([2 * s.t[0], 0.5 * s.t[1], s.t[2]].map((x, i) => Math.abs(x - s.tPrime[i]!))).toEqual([0, 0, 0]);
  });
  it('for any M (entries 10⁻⁶…4): t′ is gl-matrix’s M t', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 9, maxLength: 9 }),
        fc.integer({ min: -6, max: 0 }),
        (entries, e) => {
          const rows = [0, 1, 2].map((r) =>
            entries.slice(3 * r, 3 * r + 3).map((x, c) => 10 ** e * (x + (r === c ? 1.5 : 0)) * (r === 0 ? 1.6 : 1)),
          );
          const parsed = parse(new URLSearchParams(`m=${rows.flat().join(',')}`));
          expect(parsed.ignored).toEqual([]);
          const s = parsed.state;
          const d = derive(s);
          fc.pre(d.samples.length > 0);
          const M = glMatrix.mat3.fromValues(
            ...([0, 1, 2].flatMap((c) => rows.map((r) => r[c]!)) as [
              number,
              number,
              number,
              number,
              number,
              number,
              number,
              number,
              number,
            ]),
          );
          const x = d.samples[0]!;
          const expected = glMatrix.vec3.transformMat3(glMatrix.vec3.create(), glMatrix.vec3.fromValues(...x.t), M);
          for (let i = 0; i < 3; i++)
            expect(Math.abs(x.tPrime[i]! - expected[i]!)).toBeLessThanOrEqual(1e-12 * 10 ** e);
        },
      ),
      { numRuns: 100 },
    );
  });
});

describe('normals CLAIMS: under 90° stays under 90° at the digits shown (item 12)', () => {
  it('m = 1,2,0,0.5,1.0001,0,0,0,1: the largest error, 89.998°, is not shown as 90.00°', () => {
    const s = state('m=1,2,0,0.5,1.0001,0,0,0,1');
    const d = derive(s);
    expect(d.claims.wrongVsRight).toBe('under90');
    const independent = threeMaxError(s, d);
    expect(Math.abs(d.maxError!.deg - independent)).toBeLessThan(1e-9);
    expect(independent).toBeLessThan(90);
    expect(Number(independent.toFixed(2))).toBe(90); // what the page showed before
    const digits = d.claims.maxErrorDigits!;
    expect(digits).toBe(3);
    for (const x of shown(d.maxError!.deg, digits)) expect(x).toBeLessThan(90);
  });

  it('angles just each side of a displayed digit: digitsBelow keeps the bound true in ° and rad, with as few decimals as it can', () => {
    expect(digitsBelow(89.994, 90, 2)).toBe(2);
    expect(digitsBelow(89.996, 90, 2)).toBe(3);
    expect(digitsBelow(89.9996, 90, 2)).toBe(4);
    expect(digitsBelow(90 - 1e-9, 90, 2)).toBeNull(); // shown “< 90.00°”
    expect(digitsBelow(90, 90, 2)).toBeNull();
    fc.assert(
      fc.property(fc.double({ min: 80, max: 90, noNaN: true, maxExcluded: true }), (deg) => {
        const d = digitsBelow(deg, 90, 2);
        if (d === null) expect(90 - deg).toBeLessThan(1e-5);
        else {
          for (const x of shown(deg, d)) expect(x).toBeLessThan(90);
          if (d > 2) expect(shown(deg, d - 1).some((x) => x >= 90)).toBe(true);
        }
      }),
      { numRuns: 1000 },
    );
  });

  it('nearly flat, invertible M (one row 10⁻²…10⁻⁸ long): the largest error and the table’s ∠ by M read below 90°; three.js agrees', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 8 }),
        fc.double({ min: 0.2, max: 3, noNaN: true }),
        fc.constantFrom('sphere', 'torus', 'teapot'),
        (e, shear, mesh) => {
          const s = state(`m=1,${shear},0,0,${10 ** -e},0,0,0,1&mesh=${mesh}`);
          const d = derive(s);
          expect(d.kind).toBe('regular');
          expect(Math.abs(d.maxError!.deg - threeMaxError(s, d))).toBeLessThan(1e-6);
          const digits = d.claims.maxErrorDigits;
          if (digits !== null) for (const x of shown(d.maxError!.deg, digits)) expect(x).toBeLessThan(90);
          for (const x of d.samples) {
            const cos = Math.cos((x.wrong.angleDeg * Math.PI) / 180);
            expect(x.wrongPerpendicular).toBe(Math.abs(cos) < 5e-5);
            if (!x.wrongPerpendicular && x.wrongDigits !== null)
              for (const y of shown(x.wrong.angleDeg, x.wrongDigits)) expect(y).toBeLessThan(90);
          }
        },
      ),
      { numRuns: 30 },
    );
  });
});

describe('normals CLAIMS: the special case named is the one three.js sees', () => {
  /** Mᵀ M and whether each normal is its eigenvector, by three.js and the test’s own cross product. */
  function eigenByThree(s: State, d: Derived): boolean {
    const M = threeModel(s);
    const MtM = M.clone().transpose().multiply(M);
    return vectors(d).every((n) => {
      const v = n.clone().applyMatrix3(MtM);
      return v.clone().cross(n).length() <= 1e-9 * v.length();
    });
  }

  it('a cube scaled along its own axes, also turned first by a multiple of 90°: its normals are eigenvectors (item 15)', () => {
    for (const query of [
      'mesh=cube&m=1,0,0,0,1,0,0,0,0.5',
      'mesh=cube&m=1,0,0,0,1,0,0,0,0.5&turn=90',
      'mesh=cube&scale=2,0.5,1&turn=-180',
    ]) {
      const s = state(query),
        d = derive(s);
      expect(eigenByThree(s, d), query).toBe(true);
      expect(d.claims.caseHere, query).toBe('eigenCube');
      expect(threeMaxError(s, d)).toBeLessThan(1e-9);
    }
  });

  it('the cube turned first by 30° or by 10⁻⁴°, then scaled: not eigenvectors, no cube clause (item 15)', () => {
    for (const query of ['mesh=cube&m=1,0,0,0,1,0,0,0,0.5&turn=30', 'mesh=cube&scale=1,1,0.5&turn=0.0001']) {
      const s = state(query),
        d = derive(s);
      expect(eigenByThree(s, d), query).toBe(false);
      expect(d.claims.caseHere, query).not.toBe('eigenCube');
      expect(d.claims.caseHere, query).toBe(threeMaxError(s, d) < 0.005 ? 'nearlyEigen' : 'general');
    }
  });

  it('a sphere under an almost uniform scale: no visible error, but not “a cube”, not eigenvectors', () => {
    const s = state('scale=1,1,1.00001'),
      d = derive(s);
    expect(threeMaxError(s, d)).toBeLessThan(0.005);
    expect(eigenByThree(s, d)).toBe(false);
    expect(d.claims.caseHere).toBe('nearlyEigen');
  });

  it('pure rotations (N = M), orthogonal mirrors, N ∝ M: as three.js’s normal matrix says', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -180, max: 180, noNaN: true }),
          fc.double({ min: -90, max: 90, noNaN: true }),
          fc.double({ min: -180, max: 180, noNaN: true }),
        ),
        fc.constantFrom(1, -1),
        fc.constantFrom(1, 0.25, 3),
        (e, sign, k) => {
          const R = new THREE.Matrix4().makeRotationFromEuler(
            new THREE.Euler(...(e.map((x) => (x * Math.PI) / 180) as [number, number, number])),
          );
          const M = new THREE.Matrix3().setFromMatrix4(R).multiplyScalar(k);
          if (sign < 0) M.multiply(new THREE.Matrix3().set(-1, 0, 0, 0, 1, 0, 0, 0, 1));
          const rows = M.clone().transpose().elements; // column-major of Mᵀ: M row by row
          const s = state(`m=${Array.from(rows).join(',')}`),
            d = derive(s);
          const N = threeNormal(threeModel(s));
          const ratio = Array.from(N.elements).map((x, i) => Math.abs(x * k * k - threeModel(s).elements[i]!));
          expect(Math.max(...ratio)).toBeLessThan(1e-9); // N = M / k²
          expect(d.claims.caseHere).toBe(k === 1 ? (sign > 0 ? 'rotation' : 'orthogonalMirror') : 'uniform');
          expect(d.uniformScale).toBeCloseTo(k, 8);
          expect(d.claims.wrongNote).toBe('similar');
        },
      ),
      { numRuns: 100 },
    );
  });

  it('singular of rank 2, 1 and 0: three.js’s normal matrix is zero, gl-matrix refuses, the cofactor says plane or nothing, exactly 90°', () => {
    const cases: [string, 'plane' | 'lineOrPoint'][] = [
      ['m=1,0,0,0,1,0,0,0,0', 'plane'],
      ['m=1,0.5,0.25,0,1,0.5,1,1.5,0.75&mesh=torus', 'plane'],
      ['m=1,2,3,2,4,6,-1,-2,-3', 'lineOrPoint'],
      ['m=0,0,0,0,0,0,0,0,0', 'lineOrPoint'],
    ];
    for (const [query, flattened] of cases) {
      const s = state(query),
        d = derive(s);
      const M = threeModel(s);
      expect(
        threeNormal(M).elements.every((x) => x === 0),
        query,
      ).toBe(true);
      expect(
        glMatrix.mat3.normalFromMat4(
          glMatrix.mat3.create(),
          new THREE.Matrix4().setFromMatrix3(M).elements as unknown as glMatrix.mat4,
        ),
        query,
      ).toBeNull();
      expect(d.claims.wrongVsRight, query).toBe('exactly90');
      expect(d.claims.caseHere).toBe('singular');
      expect(d.claims.flattened, query).toBe(flattened);
      // rank by the test's own lines: a 2×2 minor non-zero ⇔ rank ≥ 2
      const r = [0, 1, 2].map((i) => [0, 1, 2].map((j) => M.elements[3 * j + i]!));
      const minors = [0, 1, 2].flatMap((a) =>
        [0, 1, 2].map((b) => {
          const [i1, i2] = [0, 1, 2].filter((x) => x !== a),
            [j1, j2] = [0, 1, 2].filter((x) => x !== b);
          return r[i1!]![j1!]! * r[i2!]![j2!]! - r[i1!]![j2!]! * r[i2!]![j1!]!;
        }),
      );
      expect(
        minors.some((x) => Math.abs(x) > 1e-12),
        query,
      ).toBe(flattened === 'plane');
      if (d.maxError) expect(Math.abs(d.maxError.deg - 90)).toBeLessThan(1e-6);
      else expect(flattened).toBe('lineOrPoint');
    }
  });

  it('det < 0: a mirror, det by gl-matrix; det > 0 is no mirror', () => {
    for (const [query, kind] of [
      ['scale=-1.5,0.75,1', 'mirror'],
      ['scale=2,0.5,1', 'regular'],
      ['m=0,1,0,1,0,0,0,0,1', 'mirror'],
    ] as const) {
      const s = state(query),
        d = derive(s);
      const M = threeModel(s);
      expect(Math.sign(glMatrix.mat3.determinant(M.elements as unknown as glMatrix.mat3))).toBe(
        kind === 'mirror' ? -1 : 1,
      );
      expect(d.kind).toBe(kind);
    }
  });

  it('drawn scaled exactly when k ≠ 1: a large or tiny M, not the default', () => {
    expect(derive(DEFAULT_STATE).claims.drawnScaled).toBe(false);
    for (const query of ['m=10,0,0,0,10,0,0,0,10', 'm=1e-3,0,0,0,1e-3,0,0,0,1e-3']) {
      const d = derive(state(query));
      expect(d.claims.drawnScaled).toBe(true);
      expect(d.layout.k).not.toBe(1);
    }
  });
});
