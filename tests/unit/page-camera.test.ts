import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { camera, mat4, vec3, type Vec3 } from '../../src/math';
import {
  DEFAULT_STATE,
  MODEL_FRONT,
  anglesOf,
  derive,
  applyNamed,
  lookAtCamera,
  parse,
  serialize,
  sphericalCamera,
  withLookAt,
  withMode,
  withP,
  withPreset,
  withSpherical,
  type State,
} from '../../src/pages/camera/state';
import { maxDiff } from './helpers';

const DEG = Math.PI / 180;
const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const vector = fc.tuple(finite(-5, 5), finite(-5, 5), finite(-5, 5)) as fc.Arbitrary<Vec3>;
/** A look-at camera that exists: eye ≠ target, up not along the view direction. */
const lookAtInputs = fc.tuple(vector, vector, vector).filter(([eye, target, up]) => {
  const d = vec3.sub(eye, target);
  return (
    vec3.length(d) > 1e-2 &&
    vec3.length(up) > 1e-2 &&
    vec3.length(vec3.cross(up, d)) > 1e-2 * vec3.length(up) * vec3.length(d)
  );
});
const lookAtState = (eye: Vec3, target: Vec3, up: Vec3): State => ({
  ...DEFAULT_STATE,
  mode: 'lookat',
  eye,
  target,
  up,
});

describe('camera page: URL state', () => {
  it('defaults, round trip in each mode, and every bad parameter ignored with its reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const lookat: State = {
      ...DEFAULT_STATE,
      mode: 'lookat',
      eye: [1, 2, 3],
      target: [0.5, 0, -1],
      up: [0, 0, 1],
      p: [1, -1, 2],
    };
    const roll: State = {
      ...DEFAULT_STATE,
      mode: 'roll',
      thetaDeg: -120,
      phiDeg: 30,
      radius: 4.5,
      rollDeg: 25,
      target: [0, 1, 0],
    };
    for (const s of [DEFAULT_STATE, lookat, roll]) expect(parse(serialize(s))).toEqual({ state: s, ignored: [] });
    // only the mode's own inputs are written: nothing stale from another mode
    expect([...serialize(lookat).keys()]).toEqual(['mode', 'eye', 'target', 'up', 'p']);
    expect([...serialize(DEFAULT_STATE).keys()]).toEqual(['mode', 'theta', 'phi', 'radius', 'target', 'p']);
    const bad = parse(
      new URLSearchParams('mode=orbit&eye=1,2&target=NaN,0,0&up=<b>&p=1e999,0,0&theta=1,2&phi=200&roll=x&radius=0'),
    );
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual([
      'mode',
      'eye',
      'target',
      'up',
      'p',
      'theta',
      'phi',
      'roll',
      'radius',
    ]);
  });
  it('the mode follows the parameters named when it is not: eye or up → look-at, roll → roll', () => {
    expect(parse(new URLSearchParams('eye=1,2,3')).state.mode).toBe('lookat');
    expect(parse(new URLSearchParams('up=0,0,1')).state.mode).toBe('lookat');
    expect(parse(new URLSearchParams('roll=20')).state).toMatchObject({ mode: 'roll', rollDeg: 20 });
    expect(parse(new URLSearchParams('theta=10')).state).toMatchObject({ mode: 'spherical', thetaDeg: 10 });
    expect(parse(new URLSearchParams('theta=190&roll=-400')).state).toMatchObject({ thetaDeg: -170, rollDeg: -40 });
  });
  it('a refused look-at camera in the URL: the parameters named given back their defaults, with camera.lookAt’s message', () => {
    const same = parse(new URLSearchParams('eye=1,1,1&target=1,1,1'));
    expect(same.ignored.map((i) => i.name)).toEqual(['eye']);
    expect(same.ignored[0]!.reason).toEqual({
      key: 'camera.reasonCamera',
      vars: { why: 'The camera cannot look at its own position: eye and target must differ.' },
    });
    expect(same.state).toMatchObject({ eye: DEFAULT_STATE.eye, target: [1, 1, 1] });
    const parallel = parse(new URLSearchParams('eye=5,0,0&up=3,0,0'));
    expect(parallel.ignored.map((i) => i.name)).toEqual(['up']);
    expect(parallel.state).toMatchObject({ mode: 'lookat', eye: [5, 0, 0], up: DEFAULT_STATE.up });
    expect(derive(parallel.state).camera.eye).toEqual([5, 0, 0]);
    // eye straight above the target with up = 2y: giving up back its default y would not do, the eye's default does: up is kept
    const above = parse(new URLSearchParams('eye=0,5,0&up=0,2,0'));
    expect(above.ignored.map((i) => i.name)).toEqual(['eye']);
    expect(above.state).toMatchObject({ eye: DEFAULT_STATE.eye, up: [0, 2, 0] });
    const zero = parse(new URLSearchParams('up=0,0,0'));
    expect(zero.ignored.map((i) => i.name)).toEqual(['up']);
  });
  it('a set-state naming only theta keeps everything else exactly; from look-at it starts from the camera as it is', () => {
    const current: State = { ...DEFAULT_STATE, phiDeg: 71.123456789012, radius: Math.PI, p: [Math.E, 0, 1] };
    const next = { ...parse(serialize(current)).state, thetaDeg: 12 };
    expect(next.phiDeg).toBe(current.phiDeg); // the URL keeps every digit (issue 21, item 16)
    expect(applyNamed(current, next, new Set(['theta']))).toEqual({ ...current, thetaDeg: 12 });
    const look = lookAtState([0, 0, 4], [0, 0, 0], [0, 1, 0]);
    const moved = applyNamed(look, { ...parse(serialize(look)).state, thetaDeg: 90 }, new Set(['theta']));
    expect(moved).toMatchObject({ mode: 'spherical', thetaDeg: 90, radius: 4 });
    expect(moved.phiDeg).toBeCloseTo(90, 12);
    expect(maxDiff(derive(moved).camera.eye, [4, 0, 0])).toBeLessThan(1e-12);
    // eye named: look-at, the rest as it was
    const typed = applyNamed(current, { ...current, eye: [1, 2, 3] }, new Set(['eye']));
    expect(typed).toMatchObject({ mode: 'lookat', eye: [1, 2, 3], up: [0, 1, 0] });
    expect(typed.target).toEqual(current.target);
    // a refused eye keeps the camera
    expect(applyNamed(current, { ...current, eye: current.target }, new Set(['eye']))).toEqual(current);
  });
});

describe('camera page: the camera', () => {
  it('Cam · View = I and View · Cam = I for random cameras, and View is three.js’s view matrix', () => {
    fc.assert(
      fc.property(lookAtInputs, ([eye, target, up]) => {
        const d = derive(lookAtState(eye, target, up));
        expect(d.camViewError).toBeLessThan(1e-13 * Math.max(1, vec3.length(eye)));
        expect(d.viewCamError).toBeLessThan(1e-13 * Math.max(1, vec3.length(eye)));
        // three.js as the oracle: a camera at eye looking at target with up; its matrixWorldInverse
        const c = new THREE.PerspectiveCamera();
        c.position.set(...eye);
        c.up.set(...up);
        c.lookAt(...target);
        c.updateMatrixWorld();
        const threeView = mat4.fromColumnMajor(c.matrixWorldInverse.elements);
        expect(maxDiff(d.camera.View, threeView)).toBeLessThan(1e-5 * Math.max(1, vec3.length(eye))); // three.js: float32 quaternion
      }),
      { numRuns: 200 },
    );
  });
  it('the lecture’s four identities: Cam × eᵢ = right, up, back, eye and View × (right, up, back, eye) = eᵢ', () => {
    fc.assert(
      fc.property(lookAtInputs, ([eye, target, up]) => {
        const d = derive(lookAtState(eye, target, up));
        const c = d.camera;
        expect(maxDiff(d.camColumns[0]!, [...c.right, 0])).toBe(0);
        expect(maxDiff(d.camColumns[3]!, [...c.eye, 1])).toBe(0);
        expect(maxDiff(d.viewOfFrame[3]!, [0, 0, 0, 1])).toBeLessThan(1e-13 * Math.max(1, vec3.length(eye)));
        expect(d.identitiesError).toBeLessThan(1e-13 * Math.max(1, vec3.length(eye)));
        // the frame: orthonormal, right-handed, back away from the target
        expect(vec3.dot(vec3.cross(c.right, c.up), c.back)).toBeCloseTo(1, 12);
        expect(vec3.dot(c.back, vec3.sub(eye, target))).toBeGreaterThan(0);
      }),
      { numRuns: 200 },
    );
  });
  it('p in view coordinates: its components along right, up, back from the eye, and Cam takes it back to p', () => {
    fc.assert(
      fc.property(lookAtInputs, vector, ([eye, target, up], p) => {
        const d = derive({ ...lookAtState(eye, target, up), p });
        const rel = vec3.sub(p, eye);
        const expected: Vec3 = [
          vec3.dot(rel, d.camera.right),
          vec3.dot(rel, d.camera.up),
          vec3.dot(rel, d.camera.back),
        ];
        const scale = Math.max(1, vec3.length(eye), vec3.length(p));
        expect(maxDiff(d.pView, expected)).toBeLessThan(1e-13 * scale);
        expect(maxDiff(d.pBack, p)).toBeLessThan(1e-13 * scale);
      }),
      { numRuns: 200 },
    );
    // the target is straight ahead, on −z at the distance
    const d = derive({ ...DEFAULT_STATE, p: [0, 0, 0] });
    expect(maxDiff(d.pView, [0, 0, -DEFAULT_STATE.radius])).toBeLessThan(1e-14);
    expect(d.pSide).toBe('front');
  });
  it('the spherical camera’s eye: target + r (sin φ sin θ, cos φ, sin φ cos θ), looking at the target with up towards y', () => {
    const s = sphericalCamera(90, 90, 2, [1, 0, 0], 0);
    expect(maxDiff(s.camera.eye, [3, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(s.camera.up, [0, 1, 0])).toBeLessThan(1e-15);
    fc.assert(
      fc.property(finite(-180, 180), finite(1, 179), finite(1.5, 8), vector, (theta, phi, radius, target) => {
        const c = sphericalCamera(theta, phi, radius, target, 0);
        expect(maxDiff(c.camera.eye, camera.spherical(theta * DEG, phi * DEG, radius, target))).toBe(0);
        // the same camera as camera.lookAt(eye, target, y): the hint only matters at the poles
        const naive = lookAtCamera(c.camera.eye, target, [0, 1, 0]);
        expect(naive.ok && maxDiff(naive.camera.View, c.camera.View)).toBeLessThan(
          1e-9 * Math.max(1, vec3.length(target)),
        );
        expect(c.refusal).toBeNull();
        // and θ, φ, radius, roll read back from the camera
        const back = anglesOf(c.camera, 0);
        expect(back.thetaDeg).toBeCloseTo(theta, 8);
        expect(back.phiDeg).toBeCloseTo(phi, 8);
        expect(back.radius).toBeCloseTo(radius, 10);
        expect(back.rollDeg).toBeCloseTo(0, 8);
      }),
      { numRuns: 200 },
    );
  });
  it('at the poles up = y is along the view direction: camera.lookAt refuses it, the picture is the limit φ → 0⁺ and θ spins it', () => {
    const pole = derive({ ...DEFAULT_STATE, phiDeg: 0, thetaDeg: 0 });
    expect(pole.atPole).toBe(true);
    expect(pole.refusal).toBe('The up vector (0, 1, 0) is parallel to the view direction: choose an up that is not.');
    const near = derive({ ...DEFAULT_STATE, phiDeg: 1e-7, thetaDeg: 0 });
    expect(near.refusal).toBeNull();
    expect(maxDiff(pole.camera.View, near.camera.View)).toBeLessThan(1e-6);
    // at the pole θ no longer moves the eye: it turns the camera about its view direction, as roll does
    const turned = derive({ ...DEFAULT_STATE, phiDeg: 0, thetaDeg: 30 });
    expect(maxDiff(turned.camera.eye, pole.camera.eye)).toBeLessThan(1e-15);
    expect(vec3.dot(turned.camera.right, pole.camera.right)).toBeCloseTo(Math.cos(30 * DEG), 14);
    expect(derive({ ...DEFAULT_STATE, phiDeg: 180 }).refusal).not.toBeNull();
  });
  it('roll turns right and up about back, and keeps the eye; it is read back from any look-at camera', () => {
    const straight = sphericalCamera(40, 65, 5, [0, 0, 0], 0).camera;
    const rolled = sphericalCamera(40, 65, 5, [0, 0, 0], 30).camera;
    expect(rolled.eye).toEqual(straight.eye);
    expect(maxDiff(rolled.back, straight.back)).toBeLessThan(1e-15);
    expect(vec3.dot(rolled.right, straight.right)).toBeCloseTo(Math.cos(30 * DEG), 14);
    expect(vec3.dot(rolled.right, straight.up)).toBeCloseTo(Math.sin(30 * DEG), 14);
    expect(anglesOf(rolled, 0).rollDeg).toBeCloseTo(30, 10);
  });
});

describe('camera page: the spherical camera is stuck, the roll frees it', () => {
  it('from the tipped model’s front the spherical camera sees it tipped, for every θ, φ near the front; the roll puts it upright', () => {
    const front = derive(withPreset(DEFAULT_STATE, 'front'));
    expect(front.modelTiltDeg).toBeCloseTo(-35, 10);
    expect(maxDiff(vec3.normalize(front.camera.back), MODEL_FRONT)).toBeLessThan(1e-12);
    for (const dTheta of [-20, -5, 5, 20])
      for (const dPhi of [-20, 0, 20]) {
        const s = withPreset(DEFAULT_STATE, 'front');
        expect(
          Math.abs(derive({ ...s, thetaDeg: s.thetaDeg + dTheta, phiDeg: s.phiDeg + dPhi }).modelTiltDeg!),
        ).toBeGreaterThan(10);
      }
    const upright = withPreset(DEFAULT_STATE, 'upright');
    expect(upright.mode).toBe('roll');
    expect(upright.rollDeg).toBeCloseTo(35, 10);
    expect(derive(upright).modelTiltDeg).toBeCloseTo(0, 10);
    // seen edge-on, along the model's right, the spherical camera does see its up upright: the only way without roll
    expect(derive(withPreset(DEFAULT_STATE, 'side')).modelTiltDeg).toBeCloseTo(0, 10);
    expect(withMode(upright, 'spherical')).toMatchObject({ mode: 'spherical', rollDeg: 0 });
  });
});

describe('camera page: inputs', () => {
  it('eye = target, zero up, up ∥ view direction, non-finite: refused with the math module’s message, the state kept', () => {
    const s = DEFAULT_STATE;
    const eye = derive(s).camera.eye;
    const answers = [
      withLookAt(s, { eye: s.target }),
      withLookAt(s, { up: [0, 0, 0] }),
      withLookAt(s, { up: vec3.sub(eye, s.target) }),
      withLookAt(s, { eye: [NaN, 0, 0] }),
    ];
    expect(answers.map((a) => (a.ok ? 'ok' : a.problem))).toEqual([
      'sameEyeTarget',
      'zeroUp',
      'upParallel',
      'nonFinite',
    ]);
    expect(answers.map((a) => !a.ok && a.message)).toEqual([
      'The camera cannot look at its own position: eye and target must differ.',
      'The up vector (0, 0, 0) is zero: it gives no direction up.',
      expect.stringMatching(/^The up vector .* is parallel to the view direction/),
      expect.stringMatching(/must be finite\.$/),
    ]);
    expect(withP(s, [Infinity, 0, 0])).toBeNull();
  });
  it('typing an eye switches to look-at from the camera as it is: the spherical camera’s up y, the roll’s rolled up', () => {
    const a = withLookAt(DEFAULT_STATE, { target: [0, 0.5, 0] });
    expect(a.ok && a.state).toMatchObject({ mode: 'lookat', up: [0, 1, 0], target: [0, 0.5, 0] });
    expect(a.ok && maxDiff(a.state.eye, derive(DEFAULT_STATE).camera.eye)).toBe(0);
    const rolled = withSpherical(DEFAULT_STATE, { rollDeg: 20 });
    const b = withLookAt(rolled, { eye: derive(rolled).camera.eye });
    expect(b.ok && maxDiff(derive(b.state).camera.View, derive(rolled).camera.View)).toBeLessThan(1e-14);
  });
  it('mode changes keep the picture where the mode can hold it', () => {
    const look = withMode(DEFAULT_STATE, 'lookat');
    expect(maxDiff(derive(look).camera.View, derive(DEFAULT_STATE).camera.View)).toBeLessThan(1e-14);
    const tilted = lookAtState([0, 0, 4], [0, 0, 0], [1, 1, 0]);
    const asRoll = withMode(tilted, 'roll');
    expect(asRoll.rollDeg).toBeCloseTo(-45, 10);
    expect(maxDiff(derive(asRoll).camera.View, derive(tilted).camera.View)).toBeLessThan(1e-12);
    // a look-at camera with a roll, moved by θ: the roll is kept (mode roll), not silently dropped
    expect(withSpherical(tilted, { thetaDeg: 10 }).mode).toBe('roll');
    const spherical = withMode(tilted, 'spherical');
    expect(derive(spherical).angles.rollDeg).toBe(0);
    // from a pole to look-at: the camera's own up, which camera.lookAt takes
    const fromPole = withMode(withPreset(DEFAULT_STATE, 'pole'), 'lookat');
    expect(lookAtCamera(fromPole.eye, fromPole.target, fromPole.up).ok).toBe(true);
  });
});
