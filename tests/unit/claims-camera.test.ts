/**
 * The camera page's claims (state.ts CLAIMS) at their boundary states — the poles φ = 0 and 180° (and
 * just off them), up along the view direction, eye = target, roll 0 and ±180°, points behind and beside
 * the camera — each against the test's own computation: gl-matrix's lookAt in float64, three.js's
 * spherical coordinates, and a few lines of its own.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers'; // the fixed fast-check seed (FC_SEED to explore others)
import * as THREE from 'three';
import { mat4 as gl, type mat4 as GlMat4 } from './gl64';
import {
  CLAIMS,
  DEFAULT_STATE,
  MODEL_UP,
  derive,
  droppedRollDeg,
  parse,
  serialize,
  withMode,
  withPreset,
  withSpherical,
  lookAtCamera,
  type State,
} from '../../src/pages/camera/state';
import { messages } from '../../src/pages/camera/messages';
import type { Vec3 } from '../../src/math';

const DEG = Math.PI / 180;
const wrap = (deg: number) => ((((deg + 180) % 360) + 360) % 360) - 180;
const angleGap = (a: number, b: number) => Math.abs(wrap(a - b));
/** three.js's spherical coordinates, the page's convention: (r sin φ sin θ, r cos φ, r sin φ cos θ) about the target. */
const ownEye = (thetaDeg: number, phiDeg: number, radius: number, target: Vec3): THREE.Vector3 =>
  new THREE.Vector3().setFromSphericalCoords(radius, phiDeg * DEG, thetaDeg * DEG).add(new THREE.Vector3(...target));
/** gl-matrix's view matrix (column-major) and its rows: right, up, back. */
const glView = (eye: Vec3 | THREE.Vector3, target: Vec3, up: Vec3) => {
  const e = eye instanceof THREE.Vector3 ? [eye.x, eye.y, eye.z] : eye;
  const m = gl.lookAt(
    gl.create(),
    e as unknown as Float64Array,
    target as unknown as Float64Array,
    up as unknown as Float64Array,
  ) as GlMat4;
  const row = (r: number) => new THREE.Vector3(m[r]!, m[4 + r]!, m[8 + r]!);
  return { m, right: row(0), up: row(1), back: row(2) };
};
/** The house's up on the picture, degrees from the picture's up, towards its right: the test's own. */
const ownTilt = (right: THREE.Vector3, up: THREE.Vector3) => {
  const m = new THREE.Vector3(...MODEL_UP);
  return Math.atan2(m.dot(right), m.dot(up)) / DEG;
};
/** The spherical camera at a pole seen as its limit: gl-matrix's lookAt with up y from an eye just off the pole at this θ. */
const limitAtPole = (thetaDeg: number, phiDeg: number) => {
  const off = phiDeg < 90 ? 1e-6 : 180 - 1e-6;
  return glView(ownEye(thetaDeg, off, 4, [0, 0, 0]), [0, 0, 0], [0, 1, 0]);
};
const spherical = (thetaDeg: number, phiDeg: number, extra: Partial<State> = {}): State => ({
  ...DEFAULT_STATE,
  mode: 'spherical',
  thetaDeg,
  phiDeg,
  ...extra,
});

describe('camera claims: the table', () => {
  it('lists every conditional sentence with its tolerance, in keys both languages have', () => {
    for (const claim of CLAIMS) {
      expect(claim.tolerance.length).toBeGreaterThan(10);
      for (const key of claim.messages) expect([messages.en[key], messages.fr[key]], key).not.toContain(undefined);
    }
  });
});

describe('camera claims: at the pole θ is the roll (item 5)', () => {
  const phis: readonly (readonly [string, number])[] = [
    ['at the pole φ = 0', 0],
    ['at the pole φ = 180° (sin φ = 1.2 × 10⁻¹⁶)', 180],
    ['just off the pole, φ = 10⁻¹¹°', 1e-11],
    ['just off it, φ = 10⁻⁹°', 1e-9],
    ['φ = 10⁻⁷°', 1e-7],
    ['φ = 180° − 10⁻¹¹', 180 - 1e-11],
    ['φ = 180° − 10⁻⁷', 180 - 1e-7],
    ['φ = 4.99°', 4.99],
    ['φ = 5.01°', 5.01],
    ['φ = 175.5°', 175.5],
    ['the horizon', 90],
  ];
  for (const [name, phi] of phis) {
    it(`${name}: "at the pole" exactly when θ no longer moves the eye (three.js), "near" within 5°`, () => {
      const d = derive(spherical(-30, phi));
      const moved = ownEye(0, phi, 4, [0, 0, 0]).distanceTo(ownEye(90, phi, 4, [0, 0, 0]));
      expect(d.atPole).toBe(moved <= Math.SQRT2 * 4 * 1e-12);
      expect(d.nearPole).toBe(!d.atPole && Math.min(phi, 180 - phi) < 5);
      expect(d.tiltWhy).toBe(d.atPole ? 'pole' : d.upright ? null : 'stuck');
      // camera.lookAt's own refusal of up = y agrees with the pole here (target at the origin)
      expect(d.refusal !== null).toBe(d.atPole);
    });
  }
  it('the "φ = 0" preset: not "cannot cancel it from here" but θ as the roll, and the θ it names sets the house upright from the same eye', () => {
    const pole = withPreset(DEFAULT_STATE, 'pole');
    const d = derive(pole);
    expect(d.atPole).toBe(true);
    expect(d.upright).toBe(false);
    expect(d.tiltWhy).toBe('pole');
    const upright = derive({ ...pole, thetaDeg: d.uprightThetaDeg! });
    expect(upright.camera.eye).toEqual(d.camera.eye);
    expect(upright.upright).toBe(true);
    const limit = limitAtPole(d.uprightThetaDeg!, 0);
    expect(Math.abs(ownTilt(limit.right, limit.up))).toBeLessThan(1e-3);
  });
  it('theta=120&phi=0: the same eye, upright, and the sentence says θ is the roll there (not "cannot cancel")', () => {
    const d = derive(parse(new URLSearchParams('theta=120&phi=0')).state);
    expect(d.upright).toBe(true);
    expect(d.tiltWhy).toBe('pole');
    expect(d.uprightThetaDeg).toBeCloseTo(120, 10);
    expect(d.camera.eye).toEqual(derive(withPreset(DEFAULT_STATE, 'pole')).camera.eye);
  });
  for (const phi of [0, 180]) {
    it(`at the pole φ = ${phi}°: θ turns the picture as a roll (back fixed, right turned by Δθ), the tilt follows the limit camera of gl-matrix`, () => {
      fc.assert(
        fc.property(
          fc.double({ min: -180, max: 180, noNaN: true }),
          fc.double({ min: -180, max: 180, noNaN: true }),
          (theta, dTheta) => {
            const a = derive(spherical(theta, phi)),
              b = derive(spherical(theta + dTheta, phi));
            expect(new THREE.Vector3(...a.camera.back).distanceTo(new THREE.Vector3(...b.camera.back))).toBeLessThan(
              1e-15,
            );
            expect(new THREE.Vector3(...a.camera.right).dot(new THREE.Vector3(...b.camera.right))).toBeCloseTo(
              Math.cos(dTheta * DEG),
              12,
            );
            const limit = limitAtPole(theta, phi);
            expect(angleGap(a.modelTiltDeg!, ownTilt(limit.right, limit.up))).toBeLessThan(1e-3);
            expect(a.tiltWhy).toBe('pole');
            const upright = limitAtPole(a.uprightThetaDeg!, phi);
            expect(Math.abs(ownTilt(upright.right, upright.up))).toBeLessThan(1e-3);
          },
        ),
        { numRuns: 100 },
      );
    });
  }
  it('off the pole, in the spherical mode, a tipped house "cannot be cancelled from here"; upright means within 10⁻⁶° by gl-matrix', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.double({ min: 0.5, max: 179.5, noNaN: true }),
        (theta, phi) => {
          const d = derive(spherical(theta, phi));
          const v = glView(ownEye(theta, phi, 4, [0, 0, 0]), [0, 0, 0], [0, 1, 0]);
          const tilt = ownTilt(v.right, v.up);
          expect(angleGap(d.modelTiltDeg!, tilt)).toBeLessThan(1e-9);
          expect(d.upright).toBe(Math.abs(d.modelTiltDeg!) <= 1e-6);
          expect(d.tiltWhy).toBe(d.upright ? null : 'stuck');
        },
      ),
      { numRuns: 200 },
    );
  });
  it('seen edge-on (the side preset) the house is upright without roll: no "stuck" sentence', () => {
    const d = derive(withPreset(DEFAULT_STATE, 'side'));
    expect([d.upright, d.tiltWhy]).toEqual([true, null]);
  });
});

describe('camera claims: the roll', () => {
  for (const roll of [0, 180, -180, 35, -90]) {
    it(`roll ${roll}°: the tilt is the unrolled one plus the roll, as gl-matrix's lookAt with the turned up gives it`, () => {
      const s: State = { ...DEFAULT_STATE, mode: 'roll', thetaDeg: 30, phiDeg: 90, rollDeg: roll };
      const d = derive(s);
      expect(d.tiltWhy).toBe('roll');
      const straight = glView(ownEye(30, 90, 4, [0, 0, 0]), [0, 0, 0], [0, 1, 0]);
      const up = straight.up
        .clone()
        .multiplyScalar(Math.cos(roll * DEG))
        .addScaledVector(straight.right, -Math.sin(roll * DEG));
      const rolled = glView(ownEye(30, 90, 4, [0, 0, 0]), [0, 0, 0], [up.x, up.y, up.z]);
      expect(angleGap(d.modelTiltDeg!, ownTilt(rolled.right, rolled.up))).toBeLessThan(1e-9);
      expect(angleGap(d.modelTiltDeg!, ownTilt(straight.right, straight.up) + roll)).toBeLessThan(1e-9);
    });
  }
});

describe('camera claims: a roll dropped is said (the spherical camera has none)', () => {
  const cases: readonly (readonly [string, State, number | null])[] = [
    [
      'a look-at camera with up (1, 1, 0)',
      { ...DEFAULT_STATE, mode: 'lookat', eye: [0, 0, 4], target: [0, 0, 0], up: [1, 1, 0] },
      -45,
    ],
    ['the roll mode at 35°', { ...DEFAULT_STATE, mode: 'roll', rollDeg: 35 }, 35],
    ['the roll mode at 180°', { ...DEFAULT_STATE, mode: 'roll', rollDeg: 180 }, 180],
    ['the roll mode at 0', { ...DEFAULT_STATE, mode: 'roll', rollDeg: 0 }, null],
    [
      'a look-at camera with up y',
      { ...DEFAULT_STATE, mode: 'lookat', eye: [0, 0, 4], target: [0, 0, 0], up: [0, 1, 0] },
      null,
    ],
  ];
  for (const [name, s, roll] of cases) {
    it(`${name}: ${roll === null ? 'nothing dropped' : `the roll ${roll}° dropped, and the picture turns back by it (gl-matrix)`}`, () => {
      const dropped = droppedRollDeg(s, 'spherical');
      if (roll === null) return expect(dropped).toBeNull();
      expect(angleGap(dropped!, roll)).toBeLessThan(1e-9);
      const before = derive(s).camera,
        after = derive(withMode(s, 'spherical')).camera;
      const own = (c: typeof before) => glView(c.eye, c.target, c.up);
      const [b, a] = [own(before), own(after)];
      expect(angleGap(ownTilt(b.right, b.up) - ownTilt(a.right, a.up), roll)).toBeLessThan(1e-9);
    });
  }
  it('choosing look-at or the roll mode drops nothing', () => {
    const s: State = { ...DEFAULT_STATE, mode: 'roll', rollDeg: 35 };
    expect([droppedRollDeg(s, 'lookat'), droppedRollDeg(s, 'roll')]).toEqual([null, null]);
  });
});

describe('camera claims: p in front, beside or behind', () => {
  const eye: Vec3 = [0, 0, 5];
  const look = (p: Vec3): State => ({ ...DEFAULT_STATE, mode: 'lookat', eye, target: [0, 0, 0], up: [0, 1, 0], p });
  const ownZ = (p: Vec3, s: State) => {
    const m = glView(s.eye, s.target, s.up).m;
    return m[2]! * p[0] + m[6]! * p[1] + m[10]! * p[2] + m[14]!;
  };
  const cases: readonly (readonly [string, Vec3, 'front' | 'plane' | 'behind'])[] = [
    ['the target, in front', [0, 0, 0], 'front'],
    ['the eye itself, in its plane', eye, 'plane'],
    ['beside the eye, in its plane', [1, 2, 5], 'plane'],
    ['just in front of the plane', [1, 0, 5 - 1e-9], 'front'],
    ['just behind it', [1, 0, 5 + 1e-9], 'behind'],
    ['behind the camera', [0, 0, 6], 'behind'],
  ];
  for (const [name, p, side] of cases) {
    it(`${name}: ${side}, by gl-matrix's z_view`, () => {
      const s = look(p);
      expect(derive(s).pSide).toBe(side);
      const z = ownZ(p, s);
      expect(side === 'plane' ? Math.abs(z) <= 1e-12 * 5 : side === 'front' ? z < 0 : z > 0).toBe(true);
    });
  }
  it('random points and cameras: the side is the sign of gl-matrix’s z_view past the tolerance', () => {
    const v = fc.tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
    ) as fc.Arbitrary<Vec3>;
    fc.assert(
      fc.property(
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.double({ min: 1, max: 179, noNaN: true }),
        v,
        (theta, phi, p) => {
          const s = spherical(theta, phi, { p });
          const d = derive(s);
          const view = glView(ownEye(theta, phi, s.radius, s.target), s.target, [0, 1, 0]);
          const z = view.m[2]! * p[0] + view.m[6]! * p[1] + view.m[10]! * p[2] + view.m[14]!;
          if (Math.abs(z) > 1e-9) expect(d.pSide).toBe(z < 0 ? 'front' : 'behind');
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('camera claims: what is refused, what is kept (item 17)', () => {
  it('mode=lookat&eye=1,1,1&target=1,1,1&up=0,0,1: only the eye is given back (eye = target is the fault), the valid up is kept', () => {
    const { state, ignored } = parse(new URLSearchParams('mode=lookat&eye=1,1,1&target=1,1,1&up=0,0,1'));
    expect(ignored.map((i) => i.name)).toEqual(['eye']);
    expect(ignored[0]!.reason.vars!.why).toMatch(/eye and target must differ/);
    expect(state).toMatchObject({ eye: DEFAULT_STATE.eye, target: [1, 1, 1], up: [0, 0, 1] });
    const own = glView(state.eye, state.target, state.up).m;
    expect([...own].every(Number.isFinite)).toBe(true);
  });
  it('up along the view direction and zero up: refused exactly when the test’s own cross product says so', () => {
    fc.assert(
      fc.property(
        fc.tuple(
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
          fc.double({ min: -3, max: 3, noNaN: true }),
        ),
        fc.oneof(
          fc.constant(0),
          fc.double({ min: 1e-3, max: 2, noNaN: true }),
          fc.double({ min: -2, max: -1e-3, noNaN: true }),
        ),
        ([x, y, z], k) => {
          const eye: Vec3 = [x, y, z + 4];
          const back = new THREE.Vector3(...eye).normalize();
          const parallel = back.clone().multiplyScalar(k);
          const answer = lookAtCamera(eye, [0, 0, 0], [parallel.x, parallel.y, parallel.z]);
          expect(answer.ok).toBe(false);
          if (!answer.ok) expect(answer.problem).toBe(k === 0 ? 'zeroUp' : 'upParallel');
        },
      ),
      { numRuns: 100 },
    );
    expect(lookAtCamera([0, 0, 5], [0, 0, 0], [0, 1e-3, 1]).ok).toBe(true);
  });
  it('look-at with eye (1000, 2, 3) → spherical keeps the camera: the radius is the eye’s distance, not clamped to 8, and the link keeps it', () => {
    const look: State = { ...DEFAULT_STATE, mode: 'lookat', eye: [1000, 2, 3], target: [0, 0, 0], up: [0, 1, 0] };
    const s = withMode(look, 'spherical');
    expect(s.radius).toBeCloseTo(Math.hypot(1000, 2, 3), 9);
    const before = glView(look.eye, look.target, look.up).m;
    const after = derive(s).camera.View;
    // gl-matrix column-major against the page's row-major View
    for (let r = 0; r < 4; r++)
      for (let c = 0; c < 4; c++) expect(Math.abs(after[4 * r + c]! - before[4 * c + r]!)).toBeLessThan(1e-9 * 1000);
    expect(parse(serialize(s)).state.radius).toBeCloseTo(s.radius, 6);
    expect(withSpherical(look, { thetaDeg: 10 }).radius).toBeCloseTo(Math.hypot(1000, 2, 3), 9);
    // and near: an eye 0.1 from the target stays 0.1 away
    expect(withMode({ ...look, eye: [0.1, 0, 0] }, 'spherical').radius).toBeCloseTo(0.1, 15);
  });
});

describe('camera claims: every angle in prose follows the reader’s unit (item 15)', () => {
  it('no message writes an angle in degrees itself: they come in as {horizon}, {tilt}, {phi}, {theta}, formatted in the page’s unit', () => {
    for (const lang of ['en', 'fr'] as const)
      for (const [key, text] of Object.entries(messages[lang])) expect(text, key).not.toMatch(/\d\s*°/);
  });
});
