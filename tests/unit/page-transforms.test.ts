import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import * as glMatrix from './gl64';
import { euler, mat3, mat4, type EulerConvention, type Mat4, type Vec3 } from '../../src/math';
import { meshData } from '../../src/render/meshes';
import { formatMatrix } from '../../src/ui/readout';
import {
  DEFAULT_STATE,
  MODES,
  chainOf,
  chainSnippet,
  derive,
  applyNamed,
  LECTURE_EXERCISES,
  meshCentres,
  object3dSnippet,
  parse,
  productsSnippet,
  rotationFactors,
  serialize,
  stepsProduct,
  withConvention,
  withScale,
  type Snippet,
  type State,
} from '../../src/pages/transforms/state';
import { messages } from '../../src/pages/transforms/messages';
import { translator } from '../../src/i18n';
import { ORDER } from '../../src/exercises/order';

const en = translator('en', messages);
const fr = translator('fr', messages);
import { maxDiff } from './helpers';

const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vector = fc.tuple(finite(-5, 5), finite(-5, 5), finite(-5, 5)) as fc.Arbitrary<Vec3>;
const anglesDeg = fc.tuple(finite(-180, 180), finite(-90, 90), finite(-180, 180)) as fc.Arbitrary<Vec3>;
const scale = fc.oneof(finite(0.05, 5), finite(-5, -0.05));
const convention = fc.constantFrom(...euler.CONVENTIONS);
const stateArb: fc.Arbitrary<State> = fc
  .record({
    mode: fc.constantFrom(...MODES),
    convention,
    anglesDeg,
    trans: vector,
    s: scale,
    p0: vector,
    t: finite(0, 1),
    layout: fc.constant('lecture' as const),
  })
  .map((s) => ({
    ...s,
    anglesDeg: parse(new URLSearchParams(`conv=${s.convention}&euler=${s.anglesDeg.join(',')}`)).state.anglesDeg,
  }));
const I4 = mat4.identity();

/** Runs a generated snippet against the real three.js and compares each matrix it builds. */
function runThree(snippet: Snippet): number {
  const run = new Function('THREE', `${snippet.code}\nreturn [${snippet.checks.map((c) => c.expr).join(', ')}];`) as (
    three: typeof THREE,
  ) => THREE.Matrix4[];
  const built = run(THREE);
  return Math.max(
    ...snippet.checks.map((c, i) => maxDiff(Array.from(built[i]!.elements), Array.from(mat4.toColumnMajor(c.matrix)))),
  );
}

describe('transforms page: URL state', () => {
  it('defaults, a round trip in every mode, only the mode’s own inputs written', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    for (const mode of MODES) {
      const s: State = {
        ...DEFAULT_STATE,
        mode,
        convention: 'ZXZ',
        anglesDeg: [10, 20, 30],
        trans: [1, -2, 0.5],
        s: -1.5,
        p0: [0.25, 1, -1],
        t: 0.4,
        layout: 'glsl',
      };
      const back = parse(serialize(s)).state;
      expect(back).toEqual({
        ...s,
        p0: mode === 'pivot' ? s.p0 : DEFAULT_STATE.p0,
        trans: mode === 'pivot' ? DEFAULT_STATE.trans : s.trans,
        s: mode === 'inverse' ? s.s : DEFAULT_STATE.s,
      });
    }
    expect([...serialize(DEFAULT_STATE).keys()]).toEqual(['mode', 'conv', 'euler', 'trans', 't']);
    expect([...serialize({ ...DEFAULT_STATE, mode: 'pivot' }).keys()]).toEqual(['mode', 'conv', 'euler', 'p0', 't']);
    expect([...serialize({ ...DEFAULT_STATE, mode: 'inverse' }).keys()]).toEqual([
      'mode',
      'conv',
      'euler',
      'trans',
      's',
      't',
    ]);
  });
  it('the mode follows p0 or s when it is not named; bad parameters are ignored with their reason, s = 0 with its own', () => {
    expect(parse(new URLSearchParams('p0=1,2,3')).state).toMatchObject({ mode: 'pivot', p0: [1, 2, 3] });
    expect(parse(new URLSearchParams('s=2')).state).toMatchObject({ mode: 'inverse', s: 2 });
    const bad = parse(new URLSearchParams('mode=spin&conv=XYX1&euler=1,2&trans=NaN,0,0&p0=1e9,0,0&s=0&t=2&layout=<b>'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['mode', 'conv', 'euler', 'trans', 'p0', 's', 't', 'layout']);
    expect(bad.ignored.find((i) => i.name === 's')!.reason.key).toBe('transforms.reasonScaleZero');
    expect(parse(new URLSearchParams('s=0.001')).ignored[0]!.reason.key).toBe('transforms.reasonScaleRange');
  });
  it('s = 0 or out of range is refused by the transition; a negative s is taken', () => {
    expect(withScale(DEFAULT_STATE, 0)).toEqual({ problem: 'zero' });
    expect(withScale(DEFAULT_STATE, 1e-3)).toEqual({ problem: 'range' });
    expect(withScale(DEFAULT_STATE, -2)).toEqual({ ...DEFAULT_STATE, s: -2 });
  });
  it('an input the mode does not use is ignored with a notice, not dropped silently', () => {
    const pivot = parse(new URLSearchParams('mode=pivot&trans=1,2,3&p0=1,0,0'));
    expect(pivot.state).toMatchObject({ mode: 'pivot', trans: DEFAULT_STATE.trans, p0: [1, 0, 0] });
    expect(pivot.ignored).toEqual([
      { name: 'trans', reason: { key: 'transforms.reasonOtherMode', vars: { modes: 'order, barycenter, inverse' } } },
    ]);
    expect(parse(new URLSearchParams('mode=order&p0=1,0,0&s=2')).ignored.map((i) => [i.name, i.reason.key])).toEqual([
      ['p0', 'transforms.reasonOtherMode'],
      ['s', 'transforms.reasonOtherMode'],
    ]);
    expect(parse(new URLSearchParams('mode=inverse&trans=1,2,3&s=2')).ignored).toEqual([]);
  });
  it('set-state: conv alone keeps the orientation; p0 alone opens the pivot; what is not named is kept exactly', () => {
    const current: State = { ...DEFAULT_STATE, anglesDeg: [10, 20, 30], p0: [Math.PI, 0, 1] };
    const next = { ...parse(serialize(current)).state, convention: 'ZYX' as EulerConvention };
    const followed = applyNamed(current, next, new Set(['conv']));
    expect(
      maxDiff(
        mat3.fromEuler(followed.anglesDeg.map((x) => (x * Math.PI) / 180) as unknown as Vec3, 'ZYX'),
        derive(current).R,
      ),
    ).toBeLessThan(1e-12);
    expect(followed).toEqual(withConvention(current, 'ZYX'));
    expect(applyNamed(current, { ...next, p0: [1, 1, 1] }, new Set(['p0']))).toEqual({
      ...current,
      mode: 'pivot',
      p0: [1, 1, 1],
    });
    expect(applyNamed(current, { ...next, mode: 'order', s: 3 }, new Set(['s', 'mode']))).toEqual({
      ...current,
      mode: 'order',
      s: 3,
    });
  });
});

describe('transforms page: derive', () => {
  it('TR = [R t; 0 1] and RT = [R Rt; 0 1], and they differ', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const d = derive(s);
        const R = mat3.fromEuler(s.anglesDeg.map((x) => (x * Math.PI) / 180) as unknown as Vec3, s.convention);
        expect(maxDiff(d.order.TR, mat4.multiply(mat4.fromTranslation(s.trans), mat4.fromMat3(R)))).toBeLessThan(1e-12);
        expect(maxDiff(d.order.RT, mat4.multiply(mat4.fromMat3(R), mat4.fromTranslation(s.trans)))).toBeLessThan(1e-12);
        expect(maxDiff(mat4.translationPart(d.order.RT), mat3.transformVector(R, s.trans))).toBeLessThan(1e-12);
        expect(d.order.productError).toBeLessThan(1e-12);
      }),
    );
    const d = derive(DEFAULT_STATE);
    expect(d.order.Rt[0]).toBeCloseTo(1, 15);
    expect(d.order.Rt[1]).toBeCloseTo(Math.sqrt(3), 15);
  });
  it('TR = RT exactly when Rt = t: t = 0, R = I, or t on R’s axis; derive says which', () => {
    const order = (query: string) => derive(parse(new URLSearchParams(query)).state).order;
    expect(order('mode=order&euler=0,0,90&trans=0,0,2').commute).toBe('axis');
    expect(order('mode=order&euler=0,0,90&trans=0,0,0').commute).toBe('zero');
    expect(order('mode=order&euler=0,0,0&trans=1,2,3').commute).toBe('identity');
    expect(order('mode=order&conv=ZYX&euler=30,45,60&trans=1,2,3').commute).toBeNull();
    expect(derive(DEFAULT_STATE).order.commute).toBeNull();
    // on a slanted axis too, up to rounding: t = 2.5 n
    const d = derive(parse(new URLSearchParams('conv=ZYX&euler=30,45,60')).state);
    expect(
      derive({
        ...DEFAULT_STATE,
        convention: 'ZYX',
        anglesDeg: [30, 45, 60],
        trans: d.order.axis.map((x) => 2.5 * x) as unknown as Vec3,
      }).order.commute,
    ).toBe('axis');
  });
  it('t swings about R’s axis: on a circle of radius ‖t − (t·n)n‖ by R’s angle, the chord ‖Rt − t‖', () => {
    const d = derive(parse(new URLSearchParams('mode=order&conv=ZYX&euler=30,45,60&trans=1,2,3')).state);
    expect(d.angleDeg).toBeCloseTo(69.4, 1);
    expect(d.order.radius).toBeCloseTo(2.954, 3);
    fc.assert(
      fc.property(stateArb, (s) => {
        const { order, angleDeg } = derive(s);
        const off = (p: readonly number[]) => Math.hypot(...p.map((x, i) => x - order.centre[i]!));
        expect(Math.abs(off(s.trans) - order.radius)).toBeLessThan(1e-9);
        expect(Math.abs(off(order.Rt) - order.radius)).toBeLessThan(1e-9);
        expect(Math.abs(order.chord - 2 * order.radius * Math.sin((angleDeg * Math.PI) / 360))).toBeLessThan(1e-9);
        expect(maxDiff(mat3.transformVector(derive(s).R, order.axis), order.axis)).toBeLessThan(1e-9);
      }),
    );
  });
  it('the exercises note links a sheet of exercises that exist', () => {
    expect(LECTURE_EXERCISES.filter((id) => !ORDER.includes(id))).toEqual([]);
  });
  it('the pivot’s matrix keeps p0 fixed and is T(p0) R T(−p0) = [R, p0 − R p0; 0 1]', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const { pivot } = derive(s);
        expect(maxDiff(mat4.transformPoint(pivot.M, s.p0), s.p0)).toBeLessThan(1e-12);
        expect(pivot.fixedError).toBeLessThan(1e-12);
        expect(pivot.productError).toBeLessThan(1e-12);
        expect(
          maxDiff(mat4.translationPart(pivot.M), [s.p0[0] - pivot.Rp[0], s.p0[1] - pivot.Rp[1], s.p0[2] - pivot.Rp[2]]),
        ).toBe(0);
      }),
    );
  });
  it('the barycenter is the mean of meshData’s vertices (the teapot: not its box centre), placed at t, and stays fixed', () => {
    const { positions } = meshData('teapot');
    const c = meshCentres();
    expect(c.count).toBe(positions.length);
    for (let k = 0; k < 3; k++) {
      const mean = positions.reduce((sum, p) => sum + p[k]!, 0) / positions.length;
      expect(c.barycenter[k]).toBeCloseTo(mean, 14);
    }
    expect(c.barycenter[0]).toBeCloseTo(0.012, 2);
    expect(c.barycenter[1]).toBeCloseTo(0.046, 2);
    expect(c.barycenter[2]).toBe(0);
    expect(c.boxCentre[0]).toBeCloseTo(0.061, 2);
    const d = derive({ ...DEFAULT_STATE, mode: 'barycenter' });
    expect(d.barycenter.distance).toBeGreaterThan(0.05);
    expect(maxDiff(d.barycenter.barycenter, [c.barycenter[0] + 2, c.barycenter[1], 0])).toBeLessThan(1e-15);
    expect(d.barycenter.fixedError).toBeLessThan(1e-15);
  });
  it('the inverse of [sR t; 0 1] is [(1/s) Rᵀ, −(1/s) Rᵀ t; 0 1]: against mat4.invert, and M M⁻¹ = I, for random s (negative too), R, t', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const { inverse } = derive(s);
        expect(inverse.inverseError).toBeLessThan(1e-12 * Math.max(1, 1 / Math.abs(s.s)) * 10);
        expect(inverse.productError).toBeLessThan(1e-12);
        expect(inverse.det).toBeCloseTo(s.s ** 3, 10);
        expect(inverse.reflection).toBe(s.s < 0);
      }),
    );
  });
  it('each mode’s steps multiply out to its M: at t = 1 the lanes are at M (the inverse back at I); at t = 0 at the start', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const d = derive({ ...s, t: 1 });
        const expected: readonly Mat4[] =
          s.mode === 'order'
            ? [d.order.TR, d.order.RT]
            : s.mode === 'pivot'
              ? [d.pivot.M]
              : s.mode === 'barycenter'
                ? [d.barycenter.M]
                : [I4];
        d.at.forEach((m, i) => expect(maxDiff(m, expected[i]!)).toBeLessThan(1e-9));
        for (const lane of d.lanes) expect(maxDiff(stepsProduct(lane.steps, 0), I4)).toBe(0);
        if (s.mode === 'inverse') expect(maxDiff(stepsProduct(d.lanes[0]!.steps, 0.5), d.inverse.M)).toBeLessThan(1e-9);
        if (s.mode === 'order') {
          // half-way, each lane has done its right factor only: R for TR, T for RT
          const half = derive({ ...s, t: 0.5 });
          expect(maxDiff(half.at[0]!, mat4.fromMat3(d.R))).toBeLessThan(1e-9);
          expect(maxDiff(half.at[1]!, mat4.fromTranslation(s.trans))).toBeLessThan(1e-12);
        }
      }),
      { numRuns: 60 },
    );
    // at a step's end, the caption names that step, not the next one
    expect(derive({ ...DEFAULT_STATE, mode: 'inverse', t: 0.5 }).phase).toEqual({ index: 2, fraction: 1, count: 6 });
    expect(derive({ ...DEFAULT_STATE, t: 0 }).phase).toEqual({ index: 0, fraction: 0, count: 2 });
  });
  it('R’s factors, left to right as they multiply, for intrinsic, extrinsic and proper Euler conventions', () => {
    expect(rotationFactors('XYZ', [10, 20, 30])).toEqual([
      { axis: 'X', deg: 10 },
      { axis: 'Y', deg: 20 },
      { axis: 'Z', deg: 30 },
    ]);
    expect(rotationFactors('xyz', [10, 20, 30])).toEqual([
      { axis: 'Z', deg: 30 },
      { axis: 'Y', deg: 20 },
      { axis: 'X', deg: 10 },
    ]);
    expect(rotationFactors('ZXZ', [10, 0, 30])).toEqual([
      { axis: 'Z', deg: 10 },
      { axis: 'Z', deg: 30 },
    ]);
  });
});

describe('transforms page: the code snippets, run against three.js and gl-matrix themselves', () => {
  it('multiply/premultiply, Object3D and the chain of local calls build the mode’s matrices (every mode, every convention)', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const d = derive(s);
        expect(runThree(productsSnippet(s, d, en))).toBeLessThan(1e-6);
        expect(runThree(object3dSnippet(s, d, fr))).toBeLessThan(1e-6);
        expect(runThree(chainSnippet(chainOf(s, d)))).toBeLessThan(1e-6);
      }),
      { numRuns: 120 },
    );
  });
  it('the snippets’ comments are in the page’s language', () => {
    for (const mode of MODES) {
      const s: State = { ...DEFAULT_STATE, mode, convention: 'ZXY' };
      const code = [productsSnippet(s, derive(s), fr).code, object3dSnippet(s, derive(s), fr).code].join('\n');
      const comments = code
        .split('\n')
        .map((line) => line.split('//')[1] ?? '')
        .join(' ');
      expect(comments).not.toMatch(/\b(the|numerically|written|built|no three)\b/);
    }
  });
  it('the default state’s snippets read as a student writes them', () => {
    const d = derive(DEFAULT_STATE);
    expect(chainSnippet(chainOf(DEFAULT_STATE, d)).code).toBe(
      [
        'const deg = Math.PI / 180;',
        'const a = new THREE.Object3D();',
        'a.translateX(2);',
        'a.rotateZ(60 * deg);',
        'a.updateMatrix(); // a.matrix = M₁',
        'const b = new THREE.Object3D();',
        'b.rotateZ(60 * deg);',
        'b.translateX(2);',
        'b.updateMatrix(); // b.matrix = M₂',
      ].join('\n'),
    );
    expect(object3dSnippet(DEFAULT_STATE, d, en).code).toContain("obj.rotation.set(0, 0, 60 * deg, 'XYZ');");
  });
  it('the layouts of the storage card: Matrix4.set(…), .elements, gl-matrix’s mat4.fromValues(…) give M (6 decimals)', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const M = derive(s).M;
        const rows = mat4.toRows(M);
        const set = new Function('THREE', `return ${formatMatrix(rows, 'threeSet', 'en')}`) as (
          three: typeof THREE,
        ) => THREE.Matrix4;
        expect(maxDiff(Array.from(set(THREE).elements), Array.from(mat4.toColumnMajor(M)))).toBeLessThanOrEqual(
          5e-7 + 1e-12,
        );
        const elements = new Function(
          'THREE',
          `const matrix = new THREE.Matrix4();\n${formatMatrix(rows, 'threeElements', 'en')}\nreturn matrix;`,
        ) as (three: typeof THREE) => THREE.Matrix4;
        expect(maxDiff(Array.from(elements(THREE).elements), Array.from(mat4.toColumnMajor(M)))).toBeLessThanOrEqual(
          5e-7 + 1e-12,
        );
        const gl = new Function('glMatrix', `const { mat4 } = glMatrix;\nreturn ${formatMatrix(rows, 'gl', 'en')}`) as (
          g: typeof glMatrix,
        ) => number[];
        const out = gl(glMatrix);
        expect(maxDiff(Array.from(out), Array.from(mat4.toColumnMajor(M)))).toBeLessThanOrEqual(5e-7 + 1e-12);
        // gl-matrix's own product agrees with ours on the column-major numbers: mat4.multiply(out, a, b) is a·b
        const ab = glMatrix.mat4.multiply(
          glMatrix.mat4.create(),
          Array.from(mat4.toColumnMajor(M)) as unknown as glMatrix.mat4,
          Array.from(mat4.toColumnMajor(d0.order.RT)) as unknown as glMatrix.mat4,
        );
        expect(maxDiff(Array.from(ab), Array.from(mat4.toColumnMajor(mat4.multiply(M, d0.order.RT))))).toBeLessThan(
          1e-9,
        );
      }),
      { numRuns: 60 },
    );
  });
});

const d0 = derive(DEFAULT_STATE);
