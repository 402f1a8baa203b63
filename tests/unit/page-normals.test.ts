import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { mat3, mat4, vec3, type Mat3, type Vec3 } from '../../src/math';
import { mat4ToThree } from '../../src/interop/three';
import { HOME_DIRECTION, homeScreenBasis } from '../../src/render/viewport';
import { MESH_IDS } from '../../src/render/meshes';
import {
  DEFAULT_STATE,
  PRESETS,
  SAMPLE_COUNT,
  glslFixed,
  SCREEN_RIGHT,
  TOWARDS_VIEWER,
  angleDeg,
  buildK,
  derive,
  applyNamed,
  glslMat3,
  modelOf,
  parse,
  presetOf,
  serialize,
  threeSnippet,
  uniformSnippet,
  withBuild,
  withMatrix,
  withPreset,
  type State,
} from '../../src/pages/normals/state';
import { maxDiff } from './helpers';

const finite = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true, noDefaultInfinity: true });
const vec = (lo: number, hi: number) => fc.tuple(finite(lo, hi), finite(lo, hi), finite(lo, hi));
const unit = vec(-1, 1)
  .filter((v) => vec3.length(v) > 0.1)
  .map((v) => vec3.normalize(v));
/** Random invertible linear parts, not too badly conditioned: rows of a random matrix plus 1.5 I. */
const invertible = fc
  .tuple(vec(-1, 1), vec(-1, 1), vec(-1, 1))
  .map((rows) => mat3.fromRows(rows.map((r, i) => r.map((x, j) => x + (i === j ? 1.5 : 0)))));
const withM = (m: Mat3, extra: Partial<State> = {}): State => ({
  ...DEFAULT_STATE,
  ...withMatrix(DEFAULT_STATE, mat3.toRows(m)),
  ...extra,
});
const rowsOf = (m: Mat3) => mat3.toRows(m);

describe('normals page: URL state', () => {
  it('defaults, round trips, garbage ignored with a reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const built: State = {
      scale: [1.5, -0.25, 3],
      shear: [0.5, 0, -1],
      m: null,
      turnDeg: -35,
      mesh: 'teapot',
      flip: false,
      arrows: false,
    };
    expect(parse(serialize(built)).state).toEqual(built);
    const typed = withMatrix({ ...DEFAULT_STATE, turnDeg: 20.1 }, [
      [1, 2, 0],
      [0, 1, 0],
      [0.25, 0, 3],
    ]);
    expect(serialize(typed).toString()).toBe(
      'm=1%2C2%2C0%2C0%2C1%2C0%2C0.25%2C0%2C3&turn=20.1&mesh=sphere&flip=1&arrows=1',
    );
    expect(parse(serialize(typed)).state).toEqual(typed);
    const bad = parse(new URLSearchParams('scale=1,2&shear=0,NaN,0&m=1,2,3&turn=1e5&mesh=cone&flip=2&arrows=yes'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['m', 'scale', 'shear', 'turn', 'mesh', 'flip', 'arrows']);
    expect(parse(new URLSearchParams('scale=11,1,1')).ignored).toEqual([
      { name: 'scale', reason: { key: 'reason.numbers', vars: { count: 3, min: '−10', max: '10' } } },
    ]);
    expect(parse(new URLSearchParams('turn=540')).state.turnDeg).toBe(180);
  });

  it('m wins over scale and shear; a scale or shear typed drops m; a set-state naming scale does too', () => {
    const both = parse(new URLSearchParams('scale=3,3,3&m=2,0,0,0,1,0,0,0,1')).state;
    expect(rowsOf(modelOf(both))).toEqual([
      [2, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    expect(serialize(both).has('scale')).toBe(false);
    const typed = withMatrix(DEFAULT_STATE, [
      [2, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
    const rebuilt = withBuild(typed, 'scale', [1, 2, 3]);
    expect(rebuilt.m).toBeNull();
    expect(rowsOf(modelOf(rebuilt))).toEqual([
      [1, 0, 0],
      [0, 2, 0],
      [0, 0, 3],
    ]);
    const next = { ...typed, scale: [1, 2, 3] as Vec3 };
    expect(applyNamed(typed, next, new Set(['scale'])).m).toBeNull();
    expect(applyNamed(typed, next, new Set(['m', 'scale'])).m).toBe(typed.m);
  });

  it('K: scales on the diagonal, shears above it, xy in row x and column y (x′ = sx·x + xy·y + xz·z)', () => {
    expect(rowsOf(buildK([2, 3, 4], [0.5, 0.25, 0.125]))).toEqual([
      [2, 0.5, 0.25],
      [0, 3, 0.125],
      [0, 0, 4],
    ]);
    const [x, y, z] = mat3.transformVector(buildK([1, 1, 1], [1, 0, 0]), [0, 1, 0]);
    expect([x, y, z]).toEqual([1, 1, 0]); // the shear xy moves x by y
    // θ turns the mesh first: M = K · Ry(θ)
    const turned = modelOf({ ...DEFAULT_STATE, turnDeg: 90 });
    expect(maxDiff(mat3.transformVector(turned, [0, 0, 1]), [2, 0, 0])).toBeLessThan(1e-15);
  });

  it('every preset is recognized, and keeps θ and the mesh', () => {
    for (const p of PRESETS) {
      const s = withPreset({ ...DEFAULT_STATE, turnDeg: 12, mesh: 'torus' }, p);
      expect(presetOf(s)).toBe(p);
      expect([s.turnDeg, s.mesh]).toEqual([12, 'torus']);
    }
    expect(presetOf(withBuild(DEFAULT_STATE, 'shear', [0.1, 0, 0]))).toBeNull();
    const rotation = derive(withPreset(DEFAULT_STATE, 'rotation'));
    expect(maxDiff(rotation.MtM, mat3.identity())).toBeLessThanOrEqual(2.3e-16); // exact short entries: Rz(53.13°) Rx(53.13°)
  });
});

describe('normals page: derive', () => {
  it('N = (M⁻¹)ᵀ keeps n · t = 0 for random M and tangents; M itself does not', () => {
    fc.assert(
      fc.property(invertible, unit, unit, (M, n, a) => {
        const t = vec3.cross(n, a);
        fc.pre(vec3.length(t) > 0.1);
        const d = derive(withM(M));
        const Mt = mat3.transformVector(d.M, t);
        const Nn = mat3.transformVector(d.N!, n);
        expect(Math.abs(vec3.dot(Nn, Mt)) / (vec3.length(Nn) * vec3.length(Mt))).toBeLessThan(1e-12);
        expect(maxDiff(d.NtM, mat3.identity())).toBeLessThan(1e-12);
      }),
      { numRuns: 300 },
    );
    // the default stretch: M n is off by up to the closed form over the sphere, 2·atan(4) − 90° = 61.9275…°
    const d = derive(DEFAULT_STATE);
    const closed = 2 * Math.atan(4) * (180 / Math.PI) - 90;
    expect(d.maxError!.deg).toBeLessThanOrEqual(closed + 1e-9);
    expect(d.maxError!.deg).toBeGreaterThan(closed - 0.05);
    expect(d.kind).toBe('regular');
  });

  it('a rotation: N = M, the two renders agree; a uniform scale: N = M / s², the same directions', () => {
    fc.assert(
      fc.property(vec(-180, 180), (e) => {
        const R = mat3.fromEuler(e.map((x) => (x * Math.PI) / 180) as unknown as Vec3, 'XYZ');
        const d = derive({ ...DEFAULT_STATE, m: R, scale: [1, 1, 1] });
        expect(d.nMinusM!).toBeLessThan(1e-15);
        expect(d.similarity).toBeCloseTo(1, 14);
        expect(d.maxError!.deg).toBeLessThan(1e-5);
      }),
      { numRuns: 50 },
    );
    const u = derive(withPreset(DEFAULT_STATE, 'uniform'));
    expect(u.similarity).toBeCloseTo(2.25, 14);
    expect(maxDiff(u.N!, mat3.fromRows(rowsOf(u.M).map((r) => r.map((x) => x / 2.25))))).toBeLessThan(1e-15);
    expect(u.maxError!.deg).toBeLessThan(1e-5);
  });

  it('det < 0: N still points outwards (N n · M p > 0 on the sphere), the cofactor inwards; N = M for an orthogonal mirror', () => {
    const d = derive(withPreset(DEFAULT_STATE, 'mirror'));
    expect(d.kind).toBe('mirror');
    expect(d.det).toBeCloseTo(-1.125, 14);
    d.mesh.normals.forEach((n, i) => {
      const Mp = mat3.transformVector(d.M, d.mesh.positions[i]!);
      expect(vec3.dot(mat3.transformVector(d.N!, n), Mp)).toBeGreaterThan(0);
      expect(vec3.dot(mat3.transformVector(d.C, n), Mp)).toBeLessThan(0);
    });
    const flip = derive(
      withM(
        mat3.fromRows([
          [-1, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ]),
      ),
    );
    expect(flip.nMinusM).toBe(0);
  });

  it('singular M: no (M⁻¹)ᵀ; the cofactor sends every normal to ± the plane’s normal, M n lies in the plane (90°)', () => {
    const d = derive(withPreset(DEFAULT_STATE, 'flat'));
    expect(d.kind).toBe('singular');
    expect(d.N).toBeNull();
    expect(rowsOf(d.C)).toEqual([
      [0, 0, 0],
      [0, 0, 0],
      [0, 0, 1],
    ]);
    expect(d.plane!.map(Math.abs)).toEqual([0, 0, 1]);
    expect(d.maxError!.deg).toBe(90);
    expect(
      rowsOf(d.NtM)
        .flat()
        .every((x) => x === 0),
    ).toBe(true); // Cᵀ M = det(M) I = 0
    for (const s of d.samples) {
      expect(Math.abs(s.Nn[0]) + Math.abs(s.Nn[1])).toBe(0);
      expect(s.right.angleDeg).toBe(90);
    }
    // a flattening along no axis: still ± one direction, perpendicular to every M t
    const P = mat3.fromRows([
      [1, 0.5, 0.2],
      [0, 1, 0.4],
      [1, 1.5, 0.6],
    ]); // row 3 = row 1 + row 2
    const q = derive(withM(P, { mesh: 'torus' }));
    expect(q.kind).toBe('singular');
    for (const n of q.mesh.normals.slice(0, 200)) {
      const c = mat3.transformVector(q.C, n);
      if (vec3.length(c) > 1e-9) expect(vec3.length(vec3.cross(c, q.plane!)) / vec3.length(c)).toBeLessThan(1e-12);
    }
    expect(
      derive(
        withM(
          mat3.fromRows([
            [1, 0, 0],
            [0, 0, 0],
            [0, 0, 0],
          ]),
        ),
      ).plane,
    ).toBeNull();
  });

  it.each(MESH_IDS)('%s: 5 spread arrows on the visible side, 90° by N, at most 90° by M', (mesh) => {
    const d = derive({ ...withPreset(DEFAULT_STATE, 'shear'), mesh });
    expect(d.samples.length).toBe(SAMPLE_COUNT);
    expect(
      new Set(
        d.samples.map((s) =>
          vec3
            .normalize(s.Mp)
            .map((x) => x.toFixed(9))
            .join(),
        ),
      ).size,
    ).toBe(d.samples.length);
    for (const s of d.samples) {
      expect(vec3.dot(vec3.normalize(s.Nn), TOWARDS_VIEWER)).toBeGreaterThan(0);
      expect(Math.abs(vec3.dot(s.n, s.t))).toBeLessThan(1e-15);
      expect(Math.abs(s.right.angleDeg - 90)).toBeLessThan(1e-9);
      expect(s.wrong.angleDeg).toBeLessThanOrEqual(90);
    }
  });

  it('the 4×4 of the lecture: (Model⁻¹)ᵀ has the last row (−(A⁻¹t)ᵀ, 1), so w ≠ 0 for vec4(n, 0)', () => {
    const d = derive(DEFAULT_STATE);
    const A = mat4.linearPart(d.model4),
      t = mat4.translationPart(d.model4);
    const last = vec3.scale(mat3.transformVector(mat3.invert(A), t), -1);
    expect(maxDiff(mat4.toRows(d.model4NormalT!)[3], [...last, 1])).toBeLessThan(1e-14);
    expect(d.w).toBeCloseTo(vec3.dot(last, d.samples[0]!.n), 14);
    expect(Math.abs(d.w!)).toBeGreaterThan(0.01);
    expect(
      maxDiff(mat4.linearPart(d.model4NormalT!), mat3.fromRows(rowsOf(d.N!).map((r) => r.map((x) => x / d.layout.k)))),
    ).toBeLessThan(1e-14);
  });

  it('the lanes lie along the home view’s right, the visible side faces its camera', () => {
    expect(maxDiff(SCREEN_RIGHT, homeScreenBasis().right.toArray())).toBeLessThan(1e-15);
    expect(maxDiff(TOWARDS_VIEWER, HOME_DIRECTION.toArray())).toBeLessThan(1e-15);
    expect(angleDeg([1, 0, 0], [1, 1e-9, 0])).toBeGreaterThan(0); // atan2: no lost digits near 0°
  });
});

describe('normals page: what the shader and the libraries get', () => {
  const M = mat3.fromRows([
    [2, 0.5, 0.1],
    [0, 0.5, -0.3],
    [0.2, 0, 1],
  ]);

  it('glslMat3 is column by column, as three.js Matrix3.elements and GLSL mat3(…) store it', () => {
    const three = new THREE.Matrix3().set(
      ...(M as unknown as [number, number, number, number, number, number, number, number, number]),
    );
    expect(glslMat3(M)).toEqual(three.elements);
    // GLSL: mat3(c0, c1, c2), m[j] is column j: M times e_j
    const packed = glslMat3(M);
    for (let j = 0; j < 3; j++)
      expect(packed.slice(3 * j, 3 * j + 3)).toEqual(
        mat3.transformVector(M, [0, 1, 2].map((i) => (i === j ? 1 : 0)) as unknown as Vec3),
      );
    const uniform = uniformSnippet(derive(withM(M)), 'en');
    const numbers = [
      ...uniform
        .split('\n')
        .slice(1)
        .join(' ')
        .matchAll(/-?\d+(\.\d+)?/g),
    ]
      .map((m) => Number(m[0]))
      .slice(1); // after "mat3"
    expect(maxDiff(numbers, glslMat3(derive(withM(M)).N!))).toBeLessThan(5e-7);
  });

  it('three.js getNormalMatrix gives our N (the snippet’s numbers); for a singular M it gives zeros, as the snippet says', () => {
    const d = derive(withM(M));
    const three = new THREE.Matrix3().getNormalMatrix(mat4ToThree(mat4.fromMat3(d.M)));
    expect(maxDiff(glslMat3(d.N!), three.elements)).toBeLessThan(1e-15);
    const shown = [
      ...threeSnippet(d, 'en')
        .split('normalMatrix.set(')[1]!
        .matchAll(/-?\d+(\.\d+)?/g),
    ].map((m) => Number(m[0]));
    expect(maxDiff(shown, d.N!)).toBeLessThan(5e-7);
    const flat = new THREE.Matrix3().getNormalMatrix(mat4ToThree(mat4.fromMat3(buildK([1, 1, 0], [0, 0, 0]))));
    expect(flat.elements.every((x) => x === 0)).toBe(true);
    expect(threeSnippet(derive(withPreset(DEFAULT_STATE, 'flat')), 'en')).toContain('zero matrix');
    // on a French page the snippets' comments are French
    const fr = [
      glslFixed('fr'),
      uniformSnippet(d, 'fr'),
      threeSnippet(d, 'fr'),
      threeSnippet(derive(withPreset(DEFAULT_STATE, 'flat')), 'fr'),
    ].join('\n');
    expect(fr).toContain('// calculée une fois par objet, sur le CPU');
    expect(fr).not.toMatch(/\/\/.*\b(the|this|for|computed|gives|every|as)\b/);
  });
});

describe('normals page: derive never throws, and says only what the numbers show', () => {
  /** Entries of graded size 10^e, e in −300…300, with whole rows zeroed or made dependent (rank 1, rank 2). */
  const graded = fc
    .tuple(
      fc.array(fc.tuple(finite(-1, 1), fc.integer({ min: -300, max: 300 })), { minLength: 9, maxLength: 9 }),
      fc.constantFrom('full', 'zero-row', 'rank1', 'rank2', 'zero'),
    )
    .map(([entries, shape]) => {
      const rows = [0, 1, 2].map((r) => entries.slice(3 * r, 3 * r + 3).map(([x, e]) => x * 10 ** e));
      if (shape === 'zero-row') rows[1] = [0, 0, 0];
      if (shape === 'rank1') {
        rows[1] = rows[0]!.map((x) => 2 * x);
        rows[2] = rows[0]!.map((x) => -x);
      }
      if (shape === 'rank2') rows[2] = rows[0]!.map((x, i) => x + rows[1]![i]!);
      if (shape === 'zero')
        rows.forEach((_, i) => {
          rows[i] = [0, 0, 0];
        });
      return mat3.fromRows(rows);
    });
  const finiteOrNaN = (xs: readonly number[]) => xs.every((x) => Number.isFinite(x) || Number.isNaN(x));

  it('over M with entries 1e−300…1e300, zero rows, rank 1 and 2: no throw; what is drawn is finite, the rest finite or NaN/null', () => {
    fc.assert(
      fc.property(graded, fc.constantFrom(...MESH_IDS), (M, mesh) => {
        const d = derive({ ...DEFAULT_STATE, m: M, scale: [1, 1, 1], mesh });
        const { k, offset, halfWidth, halfHeight, box } = d.layout;
        expect(
          [
            k,
            ...offset,
            halfWidth,
            halfHeight,
            ...box.min,
            ...box.max,
            ...d.drawn,
            ...d.model4,
            ...d.laneNormals.wrong,
            ...d.laneNormals.right,
          ].every(Number.isFinite),
        ).toBe(true);
        for (const s of d.samples) {
          expect([...s.Mp, ...s.Mn, ...s.Nn, ...s.Mt].every(Number.isFinite)).toBe(true);
          expect(finiteOrNaN([s.wrong.dot, s.wrong.angleDeg, s.right.dot, s.right.angleDeg])).toBe(true);
        }
        if (d.maxError) expect(d.maxError.deg).toBeGreaterThanOrEqual(0);
        if (d.model4NormalT) expect(d.model4NormalT.every(Number.isFinite)).toBe(true);
      }),
      { numRuns: 150 },
    );
  });

  it('tiny but invertible (scale 1e−15, m = diag(1e−20, 1, 1), 1e−300 I): (M⁻¹)ᵀ used, 90° by N, drawn to fit', () => {
    for (const s of [
      parse(new URLSearchParams('scale=1e-15,1,1')).state,
      parse(new URLSearchParams('m=1e-20,0,0,0,1,0,0,0,1')).state,
      parse(new URLSearchParams('m=1e-300,0,0,0,1e-300,0,0,0,1e-300&mesh=torus')).state,
    ]) {
      const d = derive(s);
      expect(d.kind).toBe('regular');
      expect(d.samples.length).toBeGreaterThan(3);
      for (const x of d.samples) expect(Math.abs(x.right.angleDeg - 90)).toBeLessThan(1e-9);
      expect(d.model4NormalT).not.toBeNull();
      expect(Math.max(...d.drawn.map(Math.abs))).toBeGreaterThan(0.5);
    }
    // 1e−300 I: a uniform scale, M n has the right direction everywhere
    const tiny = derive(parse(new URLSearchParams('m=1e-300,0,0,0,1e-300,0,0,0,1e-300')).state);
    expect(tiny.maxError!.deg).toBeLessThan(1e-5);
  });

  it('(M n)·(N n) = nᵀ Mᵀ (M⁻¹)ᵀ n = n · n > 0 for every invertible M (det < 0 too): under 90°; with the cofactor, det(M) n · n = 0: exactly 90°', () => {
    fc.assert(
      fc.property(invertible, fc.boolean(), (M, mirror) => {
        const m = mirror
          ? mat3.multiply(
              M,
              mat3.fromRows([
                [-1, 0, 0],
                [0, 1, 0],
                [0, 0, 1],
              ]),
            )
          : M;
        const d = derive(withM(m));
        expect(d.claims.wrongVsRight).toBe('under90');
        d.mesh.normals.slice(0, 50).forEach((n) => {
          expect(vec3.dot(mat3.transformVector(d.M, n), mat3.transformVector(d.N!, n))).toBeCloseTo(vec3.dot(n, n), 9);
        });
        expect(d.maxError!.deg).toBeLessThan(90);
      }),
      { numRuns: 100 },
    );
    const flat = derive(parse(new URLSearchParams('m=1,2,3,4,5,6,7,8,9&mesh=teapot')).state);
    expect(flat.kind).toBe('singular');
    expect(flat.claims.wrongVsRight).toBe('exactly90');
    expect(flat.maxError!.deg).toBeCloseTo(90, 6);
  });

  it('a diagonal M on the cube: M n stays normal (n an eigenvector of MᵀM): not called ≠ 0, no error claimed', () => {
    const d = derive(parse(new URLSearchParams('m=1,0,0,0,1,0,0,0,0.001&mesh=cube')).state);
    expect(d.similarity).toBeNull();
    expect(Math.abs(d.samples[0]!.wrong.dot)).toBeLessThan(5e-5);
    expect(d.claims.wrongNormalAtFirst).toBe(true);
    expect(d.claims.noVisibleError).toBe(true);
    const stretch = derive(DEFAULT_STATE);
    expect([stretch.claims.wrongNormalAtFirst, stretch.claims.noVisibleError]).toEqual([false, false]);
  });
});
