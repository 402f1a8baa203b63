import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { mat3, vec3, type Vec3 } from '../../src/math';
import {
  DEFAULT_STATE,
  NEARLY,
  derive,
  digitsLost,
  applyNamed,
  hasDirection,
  parse,
  serialize,
  withAngle,
  withAxis,
  withOppositeAxis,
  withOtherTurn,
  withPreset,
  withTwist,
  withU,
  withV,
  wrapTurnDeg,
  type State,
} from '../../src/pages/axis-angle/state';
import { maxDiff } from './helpers';

const DEG = Math.PI / 180;
const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vector = fc.tuple(finite(-3, 3), finite(-3, 3), finite(-3, 3)) as fc.Arbitrary<Vec3>;
const direction = vector.filter((v) => vec3.length(v) > 1e-3);
/** three.js as the oracle: Vector3.applyAxisAngle (a quaternion inside, not Rodrigues' formula). */
const threeRotate = (v: Vec3, axis: Vec3, angleRad: number): Vec3 =>
  new THREE.Vector3(...v).applyAxisAngle(new THREE.Vector3(...axis).normalize(), angleRad).toArray() as unknown as Vec3;

describe('axis-angle page: URL state', () => {
  it('defaults, round trip, and every bad parameter ignored with its reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const s: State = {
      axis: [1, 1, 0],
      angleDeg: -123.5,
      v: [0.5, -2, 3],
      u1: [0, 2, 0],
      u2: [-1, 0, 0.25],
      twistDeg: 45,
      view: 'between',
    };
    expect(parse(serialize(s))).toEqual({ state: s, ignored: [] });
    const bad = parse(
      new URLSearchParams('axis=0,0,0&angle=1,2&v=NaN,1,2&u1=0,0,0&u2=<b>x</b>&twist=1e999&view=sideways'),
    );
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['axis', 'angle', 'v', 'u1', 'u2', 'twist', 'view']);
    expect(bad.ignored.filter((i) => i.reason.key === 'axis-angle.reasonZero').map((i) => i.name)).toEqual([
      'axis',
      'u1',
    ]);
  });
  it('θ beyond a turn is the same angle within [−360°, 360°]; ψ within [−180°, 180°]', () => {
    expect(parse(new URLSearchParams('angle=400&twist=190')).state).toMatchObject({ angleDeg: 40, twistDeg: -170 });
    expect(Object.is(parse(new URLSearchParams('angle=-720')).state.angleDeg, 0)).toBe(true);
    expect([wrapTurnDeg(360), wrapTurnDeg(-360), wrapTurnDeg(-400)]).toEqual([360, -360, -40]);
    expect(withAngle(DEFAULT_STATE, 725).angleDeg).toBe(5);
    expect(withTwist(DEFAULT_STATE, -200).twistDeg).toBe(160);
  });
  it('a set-state naming only angle keeps everything else exactly', () => {
    const current: State = { ...DEFAULT_STATE, u1: vec3.normalize([1, 2, 3]), axis: [Math.PI, 1, 0], view: 'terms' };
    const next = { ...parse(serialize(current)).state, angleDeg: 12 };
    expect(next.u1).toEqual(current.u1); // the URL keeps every digit (issue 21, item 16)
    expect(applyNamed(current, next, new Set(['angle']))).toEqual({ ...current, angleDeg: 12 });
    expect(applyNamed(current, { ...next, view: 'between' }, new Set(['view', 'twist']))).toEqual({
      ...current,
      view: 'between',
      twistDeg: next.twistDeg,
    });
  });
});

describe('axis-angle page: inputs', () => {
  it('zero and non-finite vectors are refused (null: the field says why, the state stays)', () => {
    for (const bad of [
      [0, 0, 0],
      [NaN, 1, 0],
      [Infinity, 0, 0],
      [1.7e308, 1.7e308, 0],
    ] as Vec3[]) {
      // the last: finite, but its length is not
      expect(hasDirection(bad)).toBe(false);
      expect(withAxis(DEFAULT_STATE, bad)).toBeNull();
      expect(withV(DEFAULT_STATE, bad)).toBeNull();
      expect(withU(DEFAULT_STATE, 'u1', bad)).toBeNull();
      expect(withU(DEFAULT_STATE, 'u2', bad)).toBeNull();
    }
    expect(hasDirection([1e-300, 0, 0])).toBe(true);
    expect(hasDirection([1e308, 1e308, 1e308])).toBe(true); // its length is finite
  });
  it('a non-unit axis is normalized, and said to be; a unit one is not mentioned', () => {
    const d = derive(withAxis(DEFAULT_STATE, [1, 1, 0])!);
    expect(d.n.normalized).toBe(true);
    expect(d.n.length).toBeCloseTo(Math.SQRT2, 15);
    expect(maxDiff(d.n.unit, [Math.SQRT1_2, Math.SQRT1_2, 0])).toBeLessThanOrEqual(2 ** -53);
    expect(derive(DEFAULT_STATE).n.normalized).toBe(false);
    expect(derive({ ...DEFAULT_STATE, u2: [0, 0, 3] }).between.u2).toMatchObject({
      unit: [0, 0, 1],
      length: 3,
      normalized: true,
    });
  });
  it('the Rodrigues inputs show v’s parts, the u1/u2 inputs the rotation between them; the terms view stays', () => {
    const between = withU(DEFAULT_STATE, 'u2', [0, 1, 0])!;
    expect(between.view).toBe('between');
    expect(withAngle(between, 10).view).toBe('parts');
    expect(withAngle({ ...DEFAULT_STATE, view: 'terms' }, 10).view).toBe('terms');
    expect(withTwist(DEFAULT_STATE, 10).view).toBe('between');
  });
});

describe('axis-angle page: Rodrigues', () => {
  it('v′ = R v against three.js applyAxisAngle, by the formula, its three terms, the derivation and the matrix', () => {
    fc.assert(
      fc.property(
        direction,
        finite(-360, 360),
        vector.filter((v) => vec3.length(v) > 0),
        (axis, angleDeg, v) => {
          const d = derive({ ...DEFAULT_STATE, axis, angleDeg, v });
          const expected = threeRotate(v, axis, angleDeg * DEG);
          const tolerance = 1e-14 * Math.max(1, vec3.length(v)) * 8;
          expect(maxDiff(d.vPrime, expected)).toBeLessThan(tolerance);
          expect(maxDiff(d.termsSum, expected)).toBeLessThan(tolerance);
          expect(maxDiff(d.Rv, expected)).toBeLessThan(tolerance);
          expect(maxDiff(vec3.add(d.vPar, d.vPrimePerp), expected)).toBeLessThan(tolerance);
          expect(d.rvDiff).toBeLessThan(tolerance);
          // v = v∥ + v⊥, v∥ along n, v⊥ and n×v perpendicular to n, of the same length
          expect(maxDiff(vec3.add(d.vPar, d.vPerp), v)).toBeLessThan(tolerance);
          expect(Math.abs(vec3.dot(d.vPerp, d.n.unit))).toBeLessThan(tolerance);
          expect(Math.abs(vec3.length(d.nxv) - vec3.length(d.vPerp))).toBeLessThan(tolerance);
        },
      ),
      { numRuns: 500 },
    );
  });
  it('K v = n × v, K² = n nᵀ − I, and R = cos θ I + sin θ K + (1 − cos θ) n nᵀ = I + sin θ K + (1 − cos θ) K²', () => {
    fc.assert(
      fc.property(direction, finite(-360, 360), vector, (axis, angleDeg, v) => {
        const d = derive({ ...DEFAULT_STATE, axis, angleDeg });
        expect(maxDiff(mat3.transformVector(d.K, v), vec3.cross(d.n.unit, v))).toBeLessThan(1e-14);
        expect(d.k2Error).toBeLessThan(1e-15);
        expect(d.formsDiff).toBeLessThan(1e-15);
        const I = mat3.toRows(mat3.identity());
        const nnT = mat3.toRows(d.nnT),
          K = mat3.toRows(d.K);
        const byHand = I.map((row, r) =>
          row.map(
            (x, c) =>
              Math.cos(angleDeg * DEG) * x +
              Math.sin(angleDeg * DEG) * K[r]![c]! +
              (1 - Math.cos(angleDeg * DEG)) * nnT[r]![c]!,
          ),
        );
        expect(maxDiff(mat3.toRows(d.R), byHand)).toBeLessThan(1e-15);
      }),
      { numRuns: 300 },
    );
  });
  it('the summary slide’s mix cos θ I + sin θ K + (1 − cos θ) K² is R − (1 − cos θ) I: not a rotation, except at θ = 0', () => {
    const d = derive(DEFAULT_STATE);
    const c = d.cos;
    const mix = mat3.fromRows(mat3.toRows(d.R).map((row, r) => row.map((x, k) => x - (r === k ? 1 - c : 0))));
    expect(d.slideMixDet).toBeCloseTo(mat3.determinant(mix), 14);
    expect(Math.abs(d.slideMixDet - 1)).toBeGreaterThan(0.1);
    expect(derive(withAngle(DEFAULT_STATE, 0)).slideMixDet).toBe(1);
  });
  it('(n, θ), (−n, −θ) and (n, θ ± 360°) are the same rotation: the same R, the same v′', () => {
    fc.assert(
      fc.property(direction, finite(-360, 360), (axis, angleDeg) => {
        const s: State = { ...DEFAULT_STATE, axis, angleDeg };
        const d = derive(s);
        expect(d.oppositeDiff).toBeLessThan(1e-14);
        expect(d.otherTurnDiff).toBeLessThan(1e-13);
        for (const other of [withOppositeAxis(s), withOtherTurn(s)]) {
          expect(Math.abs(other.angleDeg)).toBeLessThanOrEqual(360);
          expect(maxDiff(derive(other).vPrime, d.vPrime)).toBeLessThan(1e-13);
        }
        expect(d.canonical.angleDeg).toBeGreaterThanOrEqual(0);
        expect(d.canonical.angleDeg).toBeLessThanOrEqual(180 + 1e-9);
        expect(maxDiff(mat3.fromAxisAngle(d.canonical.axis, d.canonical.angleDeg * DEG), d.R)).toBeLessThan(1e-13);
      }),
      { numRuns: 300 },
    );
  });
  it("'θ = 0' and whole turns: the identity (v′ = v, the axis means nothing); 'θ = 180°': the half turn, v′ = 2 v∥ − v", () => {
    for (const deg of [0, 360, -360]) {
      const d = derive(withAngle(DEFAULT_STATE, deg));
      expect(d.special).toBe('identity');
      expect(maxDiff(d.vPrime, DEFAULT_STATE.v)).toBeLessThan(1e-15);
      expect(maxDiff(mat3.toRows(d.R), mat3.toRows(mat3.identity()))).toBeLessThan(1e-15);
      // any other axis gives the same (identity) rotation
      expect(maxDiff(derive({ ...withAngle(DEFAULT_STATE, deg), axis: [0, 0, 1] }).vPrime, d.vPrime)).toBeLessThan(
        1e-15,
      );
    }
    for (const deg of [180, -180]) {
      const d = derive(withAngle(DEFAULT_STATE, deg));
      expect(d.special).toBe('halfTurn');
      expect(maxDiff(d.vPrime, vec3.sub(vec3.scale(d.vPar, 2), d.v))).toBeLessThan(1e-15);
      expect(maxDiff(mat3.toRows(d.R), mat3.toRows(mat3.transpose(d.R)))).toBeLessThan(1e-15);
    }
    expect(derive(withAngle(DEFAULT_STATE, 179.9)).special).toBeNull();
    expect(derive(withAngle(DEFAULT_STATE, 1e-6)).special).toBeNull();
  });
  it('the swept circle passes through v and v′, about the axis; the arc runs from v to v′', () => {
    const d = derive(DEFAULT_STATE);
    expect(d.scale).toBe(1);
    for (const p of d.circle) {
      expect(vec3.dot(vec3.sub(p, d.vPar), d.n.unit)).toBeCloseTo(0, 14);
      expect(vec3.length(vec3.sub(p, d.vPar))).toBeCloseTo(vec3.length(d.vPerp), 14);
    }
    expect(maxDiff(d.arc[0], d.v)).toBeLessThan(1e-15);
    expect(maxDiff(d.arc.at(-1), d.vPrime)).toBeLessThan(1e-14);
    // a tiny v is drawn larger, its numbers kept
    const small = derive({ ...DEFAULT_STATE, v: [1e-3, 0, 0] });
    expect(small.scale).toBeCloseTo(1800, 9);
    expect(small.v).toEqual([1e-3, 0, 0]);
  });
});

describe('axis-angle page: derive once per change', () => {
  it('moving ψ leaves the Rodrigues part and the arc u1 → u2 as they were (the same arrays: nothing uploaded again); moving θ leaves u1 → u2', () => {
    const d = derive(DEFAULT_STATE);
    const twisted = derive(withTwist(DEFAULT_STATE, 30));
    expect(twisted.circle).toBe(d.circle);
    expect(twisted.between.arc).toBe(d.between.arc);
    expect(twisted.between.q).not.toEqual(d.between.q);
    const turned = derive(withAngle(DEFAULT_STATE, 30));
    expect(turned.between.arc).toBe(d.between.arc);
    expect(turned.arc).not.toBe(d.arc);
  });
  it('the terms diagram is centred on its corners and reaches the view’s radius', () => {
    const d = derive(DEFAULT_STATE);
    const { centre, scale } = d.termsDrawing;
    const corners = [[0, 0, 0], d.terms[0], vec3.add(d.terms[0], d.terms[1]), d.termsSum] as Vec3[];
    expect(maxDiff(vec3.scale(corners.reduce(vec3.add), 1 / 4), centre)).toBeLessThan(1e-15);
    expect(Math.max(...corners.map((p) => vec3.length(vec3.sub(p, centre)) * scale))).toBeCloseTo(1.9, 12);
  });
});

describe('axis-angle page: rotation between two vectors', () => {
  const at = (u1: Vec3, u2: Vec3, twistDeg = 0) => derive({ ...DEFAULT_STATE, u1, u2, twistDeg }).between;

  it('the slide’s n and θ = arccos(u1·u2), and the app’s, agree in the general case', () => {
    const b = at([1, 0, 0], [0.36, 0.48, 0.8]);
    expect(b.case).toBe('general');
    expect(maxDiff(b.slideAxis, vec3.normalize([0, -0.8, 0.48]))).toBeLessThan(1e-15);
    expect(maxDiff(b.axis, b.slideAxis)).toBeLessThan(1e-15);
    expect(b.acosRad).toBeCloseTo(Math.acos(0.36), 15);
    expect(b.angleRad).toBeCloseTo(Math.acos(0.36), 15);
    expect(b.acosLost).toBe(0); // an ordinary angle: arccos is correctly rounded, nothing is lost
  });
  it('the twist: for any ψ the image of u1 stays on u2, while the object’s frame turns about u2', () => {
    fc.assert(
      fc.property(direction, direction, finite(-180, 180), (u1, u2, twistDeg) => {
        const b = at(u1, u2, twistDeg);
        expect(b.imageError).toBeLessThan(1e-14);
        expect(maxDiff(b.image, vec3.normalize(u2))).toBeLessThan(1e-14);
        expect(mat3.isRotation(b.R, 1e-13)).toBe(true);
        // the frame at ψ is the frame at 0 turned by ψ about u2
        const untwisted = at(u1, u2, 0);
        expect(b.frameAxis.index).toBe(untwisted.frameAxis.index);
        expect(
          maxDiff(
            b.frameAxis.image,
            mat3.transformVector(mat3.fromAxisAngle(u2, twistDeg * DEG), untwisted.frameAxis.image),
          ),
        ).toBeLessThan(1e-13);
      }),
      { numRuns: 300 },
    );
    // u1 = x: the frame's y′ is shown; the smallest rotation to y takes it to −x, the twist of 90° about y on to z
    const untwisted = at([1, 0, 0], [0, 1, 0]),
      turned = at([1, 0, 0], [0, 1, 0], 90);
    expect(turned.frameAxis.index).toBe(1);
    expect(maxDiff(untwisted.frameAxis.image, [-1, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(turned.frameAxis.image, [0, 0, 1])).toBeLessThan(1e-15);
  });
  it("'u1 = u2': θ = 0, the slide's n is 0/0, the identity", () => {
    const b = derive(withPreset({ ...DEFAULT_STATE, u1: [0, 3, 4] }, 'equal')).between;
    expect(b.case).toBe('equal');
    expect(b.angleRad).toBe(0);
    expect(b.crossLength).toBe(0);
    expect(b.slideAxis).toBeNull();
    expect(maxDiff(mat3.toRows(b.R), mat3.toRows(mat3.identity()))).toBe(0);
    expect(b.axesCircle).toBeNull();
  });
  it("'u1 = −u2': θ = 180° about an axis perpendicular to u1, picked on the drawn circle of possible axes", () => {
    fc.assert(
      fc.property(direction, (u) => {
        const s = withPreset({ ...DEFAULT_STATE, u1: u }, 'opposite');
        const b = derive(s).between;
        expect(b.case).toBe('opposite');
        expect(b.angleRad).toBe(Math.PI);
        expect(b.slideAxis).toBeNull();
        const a = vec3.normalize(u);
        expect(Math.abs(vec3.dot(b.axis, a))).toBeLessThan(1e-15);
        expect(b.axesCircle).not.toBeNull();
        for (const p of b.axesCircle!) {
          expect(Math.abs(vec3.dot(p, a))).toBeLessThan(1e-15);
          expect(vec3.length(p)).toBeCloseTo(1, 15);
        }
        // the picked axis is on that circle, and the rotation takes u1 to u2
        expect(
          Math.min(
            ...b.axesCircle!.map((p) => Math.min(vec3.length(vec3.sub(p, b.axis)), vec3.length(vec3.add(p, b.axis)))),
          ),
        ).toBeLessThan(1e-15);
        expect(b.imageError).toBeLessThan(1e-15);
      }),
      { numRuns: 200 },
    );
  });
  it("'nearly opposite': θ a hair below 180°, the axis from the tiny cross product, the circle of axes shown", () => {
    const b = derive(withPreset(DEFAULT_STATE, 'nearlyOpposite')).between;
    expect(b.case).toBe('nearlyOpposite');
    expect(Math.PI - b.angleRad).toBeCloseTo(NEARLY, 12);
    expect(b.axesCircle).not.toBeNull();
    expect(maxDiff(b.axis, b.slideAxis)).toBeLessThan(1e-9);
    expect(b.imageError).toBeLessThan(1e-15);
  });
  it("'nearly parallel' (θ = 10⁻⁶): arccos keeps about 4 digits, the app every one (against atan(10⁻⁶) in closed form)", () => {
    const b = derive(withPreset({ ...DEFAULT_STATE, u1: [1, 0, 0] }, 'nearlyParallel')).between;
    expect(b.case).toBe('nearlyParallel');
    const exact = Math.atan(NEARLY); // u1 = (1, 0, 0), u2 = (1, 0, 10⁻⁶), both exact
    expect(Math.abs(b.angleRad - exact) / exact).toBeLessThan(4e-16);
    expect(16 - b.acosLost).toBeLessThanOrEqual(5);
    expect(16 - b.acosLost).toBeGreaterThanOrEqual(3);
    expect(b.acosRelative).toBeGreaterThan(1e-6);
    expect(Math.abs(b.atan2Rad - exact) / exact).toBeLessThan(4e-16); // the reference: atan2 of the vectors as given
  });
  it('digitsLost: none within rounding, log10(relative difference / ε) beyond', () => {
    expect(digitsLost(1, 1)).toBe(0);
    expect(digitsLost(1 + Number.EPSILON, 1)).toBe(0);
    expect(digitsLost(1.0001, 1)).toBe(12); // 10⁻⁴ / 2.2 × 10⁻¹⁶ ≈ 10¹²: 4 digits left
    expect(digitsLost(0, 1)).toBe(16);
    expect(digitsLost(NaN, 1)).toBe(16);
  });
  it("'u1 = (2, 0, 0), u2 = (0, 3, 3)': arccos(0) is correctly rounded: no digit lost (a newcomer's review found “1 lost” here)", () => {
    const b = derive({ ...DEFAULT_STATE, u1: [2, 0, 0], u2: [0, 3, 3] }).between;
    expect(b.acosLost).toBe(0);
  });
});
