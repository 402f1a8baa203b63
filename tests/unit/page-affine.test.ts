import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { mat3, mat4, quat, type Mat4, type Vec3 } from '../../src/math';
import {
  DEFAULT_STATE,
  derive,
  fromBuild,
  detPath,
  isAffine,
  parse,
  polarOf,
  quatDistance,
  serialize,
  shortcutQuat,
  toBuild,
  withBuildAngle,
  withKeyRows,
  type State,
} from '../../src/pages/affine/state';
import { maxDiff } from './helpers';

const DEG = Math.PI / 180;
const rowsOf = (m: readonly number[]) => [0, 1, 2, 3].map((r) => m.slice(4 * r, 4 * r + 4));
const affine = (p: Vec3, L: readonly number[][]): Mat4 => mat4.compose(p, mat3.fromRows(L));
const finite = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true, noDefaultInfinity: true });
const vec = (lo: number, hi: number) => fc.tuple(finite(lo, hi), finite(lo, hi), finite(lo, hi));
/** Random keys: any translation, rotation, and a well-conditioned positive scale/shear. */
const keyArb = fc
  .record({
    translation: vec(-3, 3),
    eulerDeg: fc.tuple(finite(-180, 180), finite(-90, 90), finite(-180, 180)),
    scale: vec(0.3, 3),
    shear: vec(-1, 1),
  })
  .map(fromBuild);

describe('affine page: URL state', () => {
  it('defaults, round trip, garbage ignored with a reason, a projective last row refused', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const s: State = {
      m1: affine(
        [1, 2, 3],
        [
          [2, 0, 0],
          [0, 1, 0.5],
          [0, 0, 1],
        ],
      ),
      m2: DEFAULT_STATE.m2,
      t: 0.25,
      polar: 'm1',
    };
    expect(parse(serialize(s)).state).toEqual(s);
    const bad = parse(new URLSearchParams('m1=1,2&m2=1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,NaN&t=1.5&polar=m3'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['m1', 'm2', 't', 'polar']);
    const projective = parse(new URLSearchParams('m2=1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1'));
    expect(projective.state.m2).toEqual(DEFAULT_STATE.m2);
    expect(projective.ignored).toEqual([
      { name: 'm2', reason: { key: 'affine.reasonProjective', vars: { row: '0,0,1,1' } } },
    ]);
  });

  it('a typed key: refused when its last row is not (0, 0, 0, 1), the state kept', () => {
    expect(
      withKeyRows(DEFAULT_STATE, 'm1', [
        [1, 0, 0, 0],
        [0, 1, 0, 0],
        [0, 0, 1, 0],
        [0, 0, 0.5, 1],
      ]),
    ).toEqual({ error: 'projective' });
    const next = withKeyRows(DEFAULT_STATE, 'm1', [
      [2, 0, 0, 1],
      [0, 1, 0, 2],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ]);
    expect('error' in next ? null : mat4.toRows(next.m1)).toEqual([
      [2, 0, 0, 1],
      [0, 1, 0, 2],
      [0, 0, 1, 3],
      [0, 0, 0, 1],
    ]);
    expect(isAffine(DEFAULT_STATE.m2)).toBe(true);
  });

  it('the builder T · R(α, β, γ) · K and its decomposition (QR) are inverse; det < 0 goes into kzz', () => {
    fc.assert(
      fc.property(keyArb, (m) => {
        expect(maxDiff(fromBuild(toBuild(m)), m)).toBeLessThanOrEqual(1e-9);
      }),
    );
    const mirrored = toBuild(
      affine(
        [0, 0, 0],
        [
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, -2],
        ],
      ),
    );
    expect(mirrored.scale).toEqual([1, 1, -2]);
    const b = toBuild(DEFAULT_STATE.m2);
    expect(b.eulerDeg[2]).toBeCloseTo(170, 7); // from 10-digit URL entries
    expect(b.scale.map((x) => +x.toFixed(9))).toEqual([1.5, 0.8, 0.8]);
    expect(withBuildAngle(b, 0, 370).eulerDeg[0]).toBe(370); // kept as typed (issue 21, item 1)
    expect(maxDiff(fromBuild(withBuildAngle(b, 0, 370)), fromBuild(withBuildAngle(b, 0, 10)))).toBeLessThanOrEqual(
      1e-12,
    );
  });
});

describe('affine page: the builder reads any scale', () => {
  it('a stretch of 10⁶ or 10²⁰ along x is read as K = diag(s, 1, 1), no turn (found by the review: it read α = 90°)', () => {
    for (const s of [1e6, 1e20]) {
      const b = toBuild(
        mat4.fromMat3(
          mat3.fromRows([
            [s, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
          ]),
        ),
      );
      expect(b.eulerDeg.map((x) => x + 0)).toEqual([0, 0, 0]);
      expect(b.scale).toEqual([s, 1, 1]);
      expect(b.shear).toEqual([0, 0, 0]);
    }
  });
});

describe('affine page: derive', () => {
  it('the seven steps equal mat4.interpolateAffine for random keys and t', () => {
    fc.assert(
      fc.property(keyArb, keyArb, finite(0, 1), (m1, m2, t) => {
        const d = derive({ ...DEFAULT_STATE, m1, m2, t });
        expect(maxDiff(d.at.M.steps, mat4.interpolateAffine(m1, m2, t))).toBeLessThanOrEqual(1e-12);
        // step 7 is R(t) D(t) with p(t): M = T(p) R D
        expect(maxDiff(mat4.linearPart(d.at.M.steps), mat3.multiply(d.at.steps.R, d.at.steps.D))).toBeLessThanOrEqual(
          1e-12,
        );
      }),
      { numRuns: 200 },
    );
  });

  it('the naive lerp of a 180° pair: det at t = ½ is 0 or below; the seven steps keep det > 0 and rigid keeps 1', () => {
    for (const axis of [
      [0, 0, 1],
      [1, 1, 0],
      [0.3, -1, 0.2],
    ] as Vec3[]) {
      const R = mat3.fromAxisAngle(axis, Math.PI);
      const d = derive({ ...DEFAULT_STATE, m1: mat4.identity(), m2: mat4.fromMat3(R), t: 0.5 });
      expect(d.at.det.naive).toBeLessThanOrEqual(1e-12);
      expect(d.at.det.steps).toBeCloseTo(1, 12);
      expect(d.at.det.rigid).toBeCloseTo(1, 12);
      expect(mat3.isRotation(mat4.linearPart(d.at.M.steps))).toBe(true);
    }
  });

  it('the default keys: the naive lerp flattens the body half-way; the curves hold det for each method', () => {
    const d = derive(DEFAULT_STATE);
    expect(Math.abs(d.at.det.naive)).toBeLessThan(0.01); // flat, just turned inside out
    expect(d.naive.shape).toBe('crosses');
    const [det1, det2] = [1, mat3.determinant(mat4.linearPart(DEFAULT_STATE.m2))];
    expect(d.curves.det.steps[0]).toBeCloseTo(det1, 12);
    expect(d.curves.det.naive.at(-1)).toBeCloseTo(det2, 12);
    expect(d.curves.det.steps.every((x) => x > 0.9)).toBe(true); // det D(t) between 1 and 0.96
    expect(d.curves.det.rigid.every((x) => Math.abs(x - 1) < 1e-12)).toBe(true);
    expect(Math.min(...d.curves.det.naive)).toBeCloseTo(d.naive.min, 15);
    // the 7 steps' det never goes below the smaller key's (det^⅓ is concave on positive definite D), but rises above both here
    expect(d.steps.min).toBeGreaterThanOrEqual(Math.min(det1, det2) - 1e-12);
    expect(d.steps.max).toBeGreaterThan(Math.max(det1, det2));
    expect(d.stepsRise).toBe(true);
  });

  it('a naive lerp that crosses 0: det changes sign, the body turns inside out', () => {
    const m2 = mat4.fromMat3(
      mat3.fromRows([
        [-1.2, 0, 0],
        [0, -1, 0],
        [0, 0, 1],
      ]),
    ); // 180° about z with a stretch
    const d = derive({ ...DEFAULT_STATE, m1: mat4.identity(), m2 });
    expect(d.naive.shape).toBe('crosses');
  });

  it('a naive lerp that only touches 0: 180° about z gives det (1 − 2t)², flat at t = ½ and never below; a flat key is reached only at its end', () => {
    const halfTurn = derive({
      ...DEFAULT_STATE,
      m1: mat4.identity(),
      m2: mat4.fromMat3(
        mat3.fromRows([
          [-1, 0, 0],
          [0, -1, 0],
          [0, 0, 1],
        ]),
      ),
    });
    expect(halfTurn.naive).toMatchObject({ shape: 'touches', tAtMin: 0.5 });
    const flatKey = detPath([0, 0.5, 1], [1, 0.5, 0]);
    expect(flatKey).toMatchObject({ shape: 'touches', tAtZero: 1 });
    expect(detPath([0, 0.5, 1], [1, 0.3, 0.9])).toMatchObject({ shape: 'positive', min: 0.3 });
  });

  it('scrubbing t recomputes only what depends on t: the keys, curves, paths and polar parts are reused', () => {
    const at = (t: number, m2: Mat4 = DEFAULT_STATE.m2) =>
      derive({ ...DEFAULT_STATE, m2: [...m2] as unknown as Mat4, t });
    const first = at(0.2),
      scrubbed = at(0.7);
    expect(scrubbed.curves).toBe(first.curves);
    expect(scrubbed.nosePaths).toBe(first.nosePaths);
    expect(scrubbed.k2).toBe(first.k2);
    expect(scrubbed.polar).toBe(first.polar);
    expect(scrubbed.at.M.naive).not.toEqual(first.at.M.naive);
    expect(at(0.7, mat4.identity()).curves).not.toBe(first.curves);
    expect(at(0.2)).toEqual(first);
  });

  it('step 4: the slide’s r = √(1 + trace) agrees with quat.fromMat3, loses digits near 180° and fails at 180°', () => {
    fc.assert(
      fc.property(
        vec(-1, 1).filter((a) => Math.hypot(...a) > 0.1),
        finite(0, 170 * DEG),
        (axis, angle) => {
          const R = mat3.fromAxisAngle(axis, angle);
          expect(quatDistance(shortcutQuat(R).q!, quat.fromMat3(R))).toBeLessThanOrEqual(1e-13);
        },
      ),
    );
    const near = mat3.fromAxisAngle([1, 2, 3], Math.PI - 1e-7);
    const s = shortcutQuat(near);
    expect(s.r).toBeLessThan(1e-6);
    expect(quatDistance(s.q!, quat.fromMat3(near))).toBeGreaterThan(1e-12); // digits lost
    expect(shortcutQuat(mat3.fromAxisAngle([0, 0, 1], Math.PI)).q).toBeNull();
    expect(derive(DEFAULT_STATE).k2.shortcut.error).toBeLessThan(1e-12);
  });

  it('SLERP takes the shortest path: q2 flipped when q1 · q2 < 0', () => {
    const m2 = mat4.fromMat3(mat3.fromAxisAngle([0, 0, 1], 200 * DEG)); // fromMat3 gives w ≥ 0 for 160° the other way
    const d = derive({ ...DEFAULT_STATE, m1: mat4.fromMat3(mat3.fromAxisAngle([0, 0, 1], -60 * DEG)), m2, t: 0.5 });
    expect(d.dot < 0).toBe(d.flipped);
    expect(quat.angleBetween(d.k1.q, d.at.steps.q)).toBeCloseTo(quat.angleBetween(d.at.steps.q, d.k2.q), 12);
  });
});

describe('affine page: polar decomposition, two ways', () => {
  it('the SVD gives R = W Vᵀ and D = V Σ Vᵀ; the iteration converges to the same R, quadratically at the end', () => {
    fc.assert(
      fc.property(keyArb, (m) => {
        const p = polarOf(mat4.linearPart(m));
        expect(p.kind).toBe(p.det > 0 ? 'positive' : 'negative');
        if (p.kind !== 'positive') return;
        expect(p.svdAgrees).toBeLessThanOrEqual(1e-12);
        const Sigma = mat3.fromRows([
          [p.sigma[0], 0, 0],
          [0, p.sigma[1], 0],
          [0, 0, p.sigma[2]],
        ]);
        expect(maxDiff(mat3.multiply(mat3.multiply(p.W, Sigma), mat3.transpose(p.V)), p.M)).toBeLessThanOrEqual(
          1e-12 * p.sigma[0],
        );
        expect(maxDiff(mat3.multiply(mat3.multiply(p.V, Sigma), mat3.transpose(p.V)), p.D)).toBeLessThanOrEqual(
          1e-12 * p.sigma[0],
        );
        const last = p.iteration!.at(-1)!;
        expect(maxDiff(last.Ri, p.R)).toBeLessThanOrEqual(1e-12);
        expect(last.orthogonality).toBeLessThanOrEqual(1e-12);
      }),
    );
    const p = polarOf(
      mat3.fromRows([
        [3, 1, 0],
        [0, 0.5, 0],
        [0.2, 0, 2],
      ]),
    );
    const errors = p.iteration!.map((row) => row.toLimit);
    // quadratic: once below 0.1, each error is at most about the square of the one before
    const k = errors.findIndex((e) => e < 0.1);
    expect(errors[k + 1]!).toBeLessThan(2 * errors[k]! ** 2 + 1e-15);
    expect(errors[k + 2]!).toBeLessThan(2 * errors[k + 1]! ** 2 + 1e-15);
  });

  it('det M < 0: the plain iteration converges to a reflection W Vᵀ; the app’s R is a rotation and D takes the reflection', () => {
    const M = mat3.fromRows([
      [1, 0.2, 0],
      [0, 2, 0],
      [0, 0, -0.5],
    ]);
    const p = polarOf(M);
    expect(p.kind).toBe('negative');
    expect(p.detO).toBeCloseTo(-1, 12);
    expect(maxDiff(p.iteration!.at(-1)!.Ri, p.O)).toBeLessThanOrEqual(1e-12);
    expect(mat3.isRotation(p.R)).toBe(true);
    expect(maxDiff(mat3.multiply(p.R, p.D), M)).toBeLessThanOrEqual(1e-12);
    expect(p.dEigen[2]).toBeLessThan(0);
    expect(p.svdAgrees).toBeLessThanOrEqual(1e-12);
  });

  it('singular M: the SVD still gives a rotation R, the iteration cannot start', () => {
    const p = polarOf(
      mat3.fromRows([
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 0],
      ]),
    );
    expect(p.kind).toBe('singular');
    expect(p.iteration).toBeNull();
    expect(mat3.isRotation(p.O)).toBe(true);
    expect(mat3.isRotation(p.R)).toBe(true);
    expect(() => mat3.polarIteration(p.M)).toThrow(RangeError);
  });

  it('the rows of a typed 4×4 come back as the builder reads them', () => {
    expect(rowsOf(DEFAULT_STATE.m2)[3]).toEqual([0, 0, 0, 1]);
  });
});
