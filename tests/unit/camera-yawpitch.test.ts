/**
 * The yaw/pitch camera (issue 26): camera.yawPitchFront against LearnOpenGL's closed forms and as View's −z row with
 * gl-matrix as the oracle; the page's mode=yawpitch URL contract, the 89° limit at its boundaries, and the camera kept
 * when the mode changes.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import './helpers';
import { mat4 as gl } from './gl64';
import * as THREE from 'three';
import { camera, mat4, vec3, type Vec3 } from '../../src/math';
import {
  CLAIMS,
  DEFAULT_STATE,
  applyNamed,
  currentCamera,
  derive,
  droppedRollDeg,
  lookAtOf,
  orbited,
  parse,
  sceneOutOfSight,
  serialize,
  withMode,
  withYawPitch,
  type Mode,
  type State,
} from '../../src/pages/camera/state';
import { messages } from '../../src/pages/camera/messages';
import { maxDiff } from './helpers';

const DEG = Math.PI / 180;
const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
const yawPitchState = (yawDeg: number, pitchDeg: number, eye: Vec3 = DEFAULT_STATE.eye): State => ({
  ...DEFAULT_STATE,
  mode: 'yawpitch',
  eye,
  yawDeg,
  pitchDeg,
});
/** The view direction −back of a camera. */
const viewDirection = (s: State): Vec3 => vec3.scale(currentCamera(s).camera.back, -1);

describe('camera.yawPitchFront: LearnOpenGL’s front', () => {
  it('closed forms: yaw −90° looks along −z, yaw 0 along +x, yaw 90° along +z, pitch 90° along +y', () => {
    expect(maxDiff(camera.yawPitchFront(-90 * DEG, 0), [0, 0, -1])).toBeLessThan(1e-15);
    expect(maxDiff(camera.yawPitchFront(0, 0), [1, 0, 0])).toBeLessThan(1e-15);
    expect(maxDiff(camera.yawPitchFront(90 * DEG, 0), [0, 0, 1])).toBeLessThan(1e-15);
    expect(maxDiff(camera.yawPitchFront(0, 90 * DEG), [0, 1, 0])).toBeLessThan(1e-15);
    const h = Math.SQRT1_2;
    expect(maxDiff(camera.yawPitchFront(-90 * DEG, 45 * DEG), [0, h, -h])).toBeLessThan(1e-15);
  });

  it('unit length; View = lookAt(eye, eye + front, y) has −front as its third row (−z looks along front), as gl-matrix', () => {
    fc.assert(
      fc.property(
        finite(-360, 360),
        finite(-89, 89),
        fc.tuple(finite(-5, 5), finite(-5, 5), finite(-5, 5)),
        (yawDeg, pitchDeg, eye) => {
          const front = camera.yawPitchFront(yawDeg * DEG, pitchDeg * DEG);
          expect(Math.abs(vec3.length(front) - 1)).toBeLessThan(1e-15);
          const V = camera.lookAt(eye as Vec3, vec3.add(eye as Vec3, front), [0, 1, 0]);
          expect(maxDiff([-V[8]!, -V[9]!, -V[10]!], front)).toBeLessThan(1e-14);
          // gl-matrix's View, column-major: element (row r, column c) at 4c + r
          const g = gl.lookAt(gl.create(), eye, vec3.add(eye as Vec3, front), [0, 1, 0]);
          const rowMajor = [0, 1, 2, 3].flatMap((r) => [0, 1, 2, 3].map((c) => g[4 * c + r]!));
          expect(maxDiff(V, rowMajor)).toBeLessThan(1e-12 * Math.max(1, vec3.length(eye as Vec3)));
          // the picture's right stays horizontal: no roll
          expect(Math.abs(V[1]!)).toBeLessThan(1e-14);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('the spherical camera looking at its target from the same eye: yaw = −90° − θ, pitch = φ − 90°', () => {
    fc.assert(
      fc.property(finite(-180, 180), finite(1, 179), (thetaDeg, phiDeg) => {
        const eye = camera.spherical(thetaDeg * DEG, phiDeg * DEG, 3, [0, 0, 0]);
        const towardsTarget = vec3.normalize(vec3.scale(eye, -1));
        const front = camera.yawPitchFront((-90 - thetaDeg) * DEG, (phiDeg - 90) * DEG);
        expect(maxDiff(front, towardsTarget)).toBeLessThan(1e-14);
      }),
      { numRuns: 2000 },
    );
  });

  it('at pitch ±90° lookAt refuses up = y (the poles): why the limit', () => {
    for (const pitch of [90, -90])
      expect(() => camera.lookAt([0, 0, 0], camera.yawPitchFront(-90 * DEG, pitch * DEG), [0, 1, 0])).toThrow(
        /parallel to the view direction/,
      );
    expect(() => camera.lookAt([0, 0, 0], camera.yawPitchFront(-90 * DEG, 89 * DEG), [0, 1, 0])).not.toThrow();
  });
});

describe('camera page: mode=yawpitch URL contract', () => {
  it('parses yaw, pitch and eye; yaw or pitch alone names the mode; a round trip keeps every digit and a held pitch as typed', () => {
    const { state, ignored } = parse(new URLSearchParams('mode=yawpitch&eye=1,2,3&yaw=-90&pitch=12.345'));
    expect(ignored).toEqual([]);
    expect(state).toMatchObject({ mode: 'yawpitch', eye: [1, 2, 3], yawDeg: -90, pitchDeg: 12.345 });
    expect(serialize(state).toString()).toBe(
      'mode=yawpitch&eye=1%2C2%2C3&yaw=-90&pitch=12.345&radius=4&p=0.9%2C0.9%2C0.55',
    );
    expect(parse(new URLSearchParams('pitch=10')).state.mode).toBe('yawpitch');
    fc.assert(
      fc.property(finite(-180, 180), finite(-200, 200), (yawDeg, pitchDeg) => {
        const s = yawPitchState(yawDeg + 0, pitchDeg + 0); // −0 is written 0
        expect(parse(serialize(s)).state).toEqual(s);
      }),
    );
    const held = parse(new URLSearchParams('mode=yawpitch&pitch=95'));
    expect(held.ignored).toEqual([]);
    expect(held.state.pitchDeg).toBe(95);
    expect(serialize(held.state).get('pitch')).toBe('95');
    // the yaw/pitch camera needs only its eye: eye = the default target is a camera
    expect(parse(new URLSearchParams('mode=yawpitch&eye=0,0,0')).ignored).toEqual([]);
    expect(parse(new URLSearchParams('mode=yawpitch&pitch=abc')).ignored.map((i) => i.name)).toEqual(['pitch']);
  });

  it('yaw −90°, pitch 0 looks along −z; the default yaw/pitch camera sees the house (it looks within 1° of the origin)', () => {
    expect(maxDiff(viewDirection(yawPitchState(-90, 0)), [0, 0, -1])).toBeLessThan(1e-15);
    const toHouse = vec3.normalize(vec3.scale(DEFAULT_STATE.eye, -1));
    const d = viewDirection(yawPitchState(DEFAULT_STATE.yawDeg, DEFAULT_STATE.pitchDeg));
    expect(Math.acos(vec3.dot(d, toHouse)) / DEG).toBeLessThan(1);
  });

  it('lookAtOf and currentCamera: eye, target = eye + radius front, up = y (LearnOpenGL’s View, the Radius true)', () => {
    const s = { ...yawPitchState(30, 20, [1, 2, 3]), radius: 2.5 };
    const front = camera.yawPitchFront(30 * DEG, 20 * DEG);
    const look = lookAtOf(s);
    expect(look.eye).toEqual([1, 2, 3]);
    expect(maxDiff(look.target, vec3.add([1, 2, 3], vec3.scale(front, 2.5)))).toBeLessThan(1e-15);
    // LearnOpenGL's lookAt(eye, eye + front, y): the same View
    expect(
      maxDiff(currentCamera(s).camera.View, camera.lookAt([1, 2, 3], vec3.add([1, 2, 3], front), [0, 1, 0])),
    ).toBeLessThan(1e-15);
    expect(derive(s).angles.radius).toBeCloseTo(2.5, 14);
    expect(look.up).toEqual([0, 1, 0]);
    const c = currentCamera(s).camera;
    expect(maxDiff(c.View, camera.lookAt(look.eye, look.target, look.up))).toBeLessThan(1e-15);
    expect(maxDiff(c.target, look.target)).toBeLessThan(1e-15);
  });
});

describe('camera page: the 89° pitch limit (Derived.pitchHeld, Derived.pitchAtLimit)', () => {
  const cases: readonly (readonly [number, boolean, boolean, number])[] = [
    // pitch typed, held, at the limit, the pitch the camera uses
    [88.99, false, false, 88.99],
    [89, false, true, 89],
    [89.01, true, true, 89],
    [90, true, true, 89],
    [95, true, true, 89],
    [-89, false, true, -89],
    [-120, true, true, -89],
  ];
  for (const [typed, held, atLimit, used] of cases)
    it(`pitch ${typed}: held ${held}, at the limit ${atLimit}, the camera at ${used}°`, () => {
      const d = derive(yawPitchState(-90, typed));
      expect(d.pitchHeld).toBe(held);
      expect(d.pitchAtLimit).toBe(atLimit);
      expect(d.pitchShownDeg).toBe(typed); // what was typed stays shown
      expect(d.yawPitch.pitchDeg).toBe(used);
      // the test's own: the view direction's elevation
      expect(Math.asin(-d.camera.back[1]) / DEG).toBeCloseTo(used, 10);
      expect(d.upCrossBack).toBeCloseTo(Math.cos(used * DEG), 14);
    });

  it('other modes never say it (their pitch is the view direction’s, not an input)', () => {
    const d = derive({ ...DEFAULT_STATE, mode: 'spherical', phiDeg: 0.5 });
    expect(d.yawPitch.pitchDeg).toBeCloseTo(-89.5, 10);
    expect([d.pitchHeld, d.pitchAtLimit]).toEqual([false, false]);
  });

  it('a drag holds the pitch at the limit itself', () => {
    expect(orbited(yawPitchState(-90, 85), 0, 10).pitchDeg).toBe(89);
    expect(orbited(yawPitchState(-90, 0), 10, 0).yawDeg).toBe(-100);
  });

  it('every message of CLAIMS exists in EN and FR', () => {
    for (const key of ['camera.pitchHeld', 'camera.pitchLimitWhy', 'camera.rollDroppedYawPitch'] as const) {
      expect(CLAIMS.some((c) => c.messages.includes(key))).toBe(true);
      expect([messages.en[key], messages.fr[key]]).not.toContain(undefined);
    }
  });
});

describe('camera page: switching to and from yaw/pitch keeps the camera', () => {
  const sameCamera = (a: State, b: State) =>
    expect(maxDiff(currentCamera(a).camera.View, currentCamera(b).camera.View)).toBeLessThan(1e-9);
  const modes: readonly Mode[] = ['lookat', 'spherical', 'roll'];

  it('from the spherical camera (θ, φ): yaw = −90° − θ, pitch = φ − 90°, the same eye and View', () => {
    fc.assert(
      fc.property(finite(-180, 180), finite(2, 178), (thetaDeg, phiDeg) => {
        const s: State = { ...DEFAULT_STATE, mode: 'spherical', thetaDeg, phiDeg };
        const y = withMode(s, 'yawpitch');
        expect(y.mode).toBe('yawpitch');
        sameCamera(s, y);
        const gap = Math.abs(((((y.yawDeg - (-90 - thetaDeg)) % 360) + 540) % 360) - 180);
        expect(gap).toBeLessThan(1e-9);
        expect(y.pitchDeg).toBeCloseTo(phiDeg - 90, 9);
        const d = derive(s);
        expect(d.sameSpherical.phiDeg).toBeCloseTo(phiDeg, 9);
      }),
      { numRuns: 500 },
    );
  });

  it('and back to every mode with the same View; the spherical camera keeps its radius about a target ahead', () => {
    const y = withMode({ ...DEFAULT_STATE, mode: 'spherical' }, 'yawpitch');
    for (const mode of modes) sameCamera(y, withMode(y, mode));
    expect(withMode(y, 'spherical').radius).toBeCloseTo(DEFAULT_STATE.radius, 12);
    expect(withMode(y, 'lookat').up).toEqual([0, 1, 0]);
    const look: State = { ...DEFAULT_STATE, mode: 'lookat', eye: [0, 0, 5], target: [1, 0, 0], up: [0, 1, 0] };
    sameCamera(look, withMode(look, 'yawpitch'));
    expect(withMode(look, 'yawpitch').radius).toBeCloseTo(Math.hypot(1, 5), 12);
  });

  it('a rolled camera loses its roll, and says so', () => {
    const rolled: State = { ...DEFAULT_STATE, mode: 'roll', rollDeg: 35 };
    expect(droppedRollDeg(rolled, 'yawpitch')).toBe(35);
    expect(droppedRollDeg({ ...DEFAULT_STATE, mode: 'spherical' }, 'yawpitch')).toBeNull();
    expect(droppedRollDeg(yawPitchState(0, 0), 'spherical')).toBeNull();
  });

  it('set-state: yaw, pitch and (in mode yawpitch) eye as the controls change them', () => {
    const s = yawPitchState(-90, 0);
    const next = parse(new URLSearchParams('mode=yawpitch&yaw=10&pitch=95&eye=1,1,1')).state;
    expect(applyNamed(s, next, new Set(['pitch']))).toEqual({ ...s, pitchDeg: 95 });
    expect(applyNamed(s, next, new Set(['eye']))).toEqual({ ...s, eye: [1, 1, 1] });
    const fromSpherical = applyNamed(DEFAULT_STATE, next, new Set(['yaw']));
    expect(fromSpherical).toMatchObject({ mode: 'yawpitch', yawDeg: 10 });
    expect(withYawPitch(s, { yawDeg: 370 }).yawDeg).toBe(10);
  });
});

describe('camera page: the yaw/pitch camera’s radius (its target eye + radius front), one rule for every way out', () => {
  const s: State = { ...yawPitchState(-120, -20, [1, 2, 3]), radius: 3 };
  const ahead = vec3.add([1, 2, 3], vec3.scale(camera.yawPitchFront(-120 * DEG, -20 * DEG), 3));

  it('the mode selector, θ and the Radius slider all leave with the target 3 ahead, the Radius shown 3', () => {
    for (const out of [
      withMode(s, 'lookat'),
      withMode(s, 'spherical'),
      withMode(s, 'roll'),
      applyNamed(s, { ...s, thetaDeg: 0 }, new Set(['theta'])),
    ]) {
      expect(maxDiff(currentCamera(out).camera.target, ahead)).toBeLessThan(1e-12);
    }
    expect(withMode(s, 'lookat').target).toEqual(currentCamera(s).camera.target);
    expect(derive(withMode(s, 'lookat')).angles.radius).toBeCloseTo(3, 12);
    // the radius moved keeps the target ahead, moves the eye
    const r = applyNamed(s, { ...s, radius: 5 }, new Set(['radius']));
    expect(maxDiff(r.target, ahead)).toBeLessThan(1e-12);
    expect(vec3.length(vec3.sub(currentCamera(r).camera.eye, ahead))).toBeCloseTo(5, 12);
  });

  it('coming in from look-at, the radius is the distance to the target: look-at → yaw/pitch → look-at keeps it', () => {
    const look: State = { ...DEFAULT_STATE, mode: 'lookat', eye: [0, 0, 5], target: [1, 0, 0], up: [0, 1, 0] };
    const back = withMode(withMode(look, 'yawpitch'), 'lookat');
    expect(maxDiff(back.target, look.target)).toBeLessThan(1e-14);
    expect(maxDiff(back.eye, look.eye)).toBe(0);
  });

  it('the URL keeps it', () => {
    expect(parse(serialize(s)).state).toEqual(s);
  });
});

describe('camera page: yaw/pitch at the poles (φ = 0, 180: the view direction along ∓y)', () => {
  const spherical = (phiDeg: number): State => ({ ...DEFAULT_STATE, thetaDeg: 20, phiDeg, radius: 4 });

  it.each([0, 180, 0.5, 179.5])(
    'φ = %s: the card’s yaw is −90° − θ = −110°, its θ 20°, the same as near the pole',
    (phi) => {
      const d = derive(spherical(phi));
      expect(d.yawPitch.yawDeg).toBeCloseTo(-110, 9);
      expect(d.yawPitch.pitchDeg).toBeCloseTo(phi - 90, 9);
      expect(d.sameSpherical.thetaDeg).toBeCloseTo(20, 9);
      expect(d.sameSpherical.phiDeg).toBeCloseTo(phi, 9);
      // the yaw along ±y is the limit of the yaw near it, said only there; beyond ±89°, the yaw/pitch camera holds it
      expect(d.alongY).toBe(phi === 0 || phi === 180);
      expect(d.beyondPitchLimit).toBe(true);
      expect(d.handedOver).toBeNull();
    },
  );

  it.each([0, 180, 0.5, 179.5])('φ = %s: spherical → yaw/pitch → spherical gives the camera back, no noise', (phi) => {
    const s = spherical(phi);
    const y = withMode(s, 'yawpitch');
    expect(y.yawDeg).toBeCloseTo(-110, 9);
    expect(y.pitchDeg).toBeCloseTo(phi - 90, 9);
    const d = derive(y);
    expect(d.pitchHeld).toBe(true);
    expect(d.handedOver!.thetaDeg).toBeCloseTo(20, 9);
    expect(d.handedOver!.phiDeg).toBeCloseTo(phi, 9);
    expect(y.eye.every((x) => x === 0 || Math.abs(x) > 1e-9)).toBe(true); // snapped: no 2 × 10⁻¹⁶
    const back = withMode(y, 'spherical');
    expect(back.thetaDeg).toBeCloseTo(20, 9);
    expect(back.phiDeg).toBeCloseTo(phi, 9);
    expect(back.radius).toBeCloseTo(4, 12);
    expect(maxDiff(back.target, [0, 0, 0])).toBeLessThan(1e-12);
    if (phi === 0 || phi === 180) expect(back.target).toEqual([0, 0, 0]);
    expect(derive(back).atPole).toBe(phi === 0 || phi === 180);
  });

  it('the messages say it in EN and FR', () => {
    for (const key of ['camera.yawPitchAlongY', 'camera.yawPitchBeyond', 'camera.yawPitchHandedOver'] as const) {
      expect(messages.en[key]).toBeTruthy();
      expect(messages.fr[key]).toBeTruthy();
    }
  });
});

describe('camera page: a pitch the field takes survives a reload (PITCH_TYPED_RANGE_DEG, one range)', () => {
  it.each([1e300, -1e300, 95, 1e5])('pitch %s: typed, in a URL, in a set-state, kept and held', (pitch) => {
    const typed = withYawPitch(yawPitchState(0, 0), { pitchDeg: pitch });
    expect(typed.pitchDeg).toBe(pitch);
    const reloaded = parse(serialize(typed));
    expect(reloaded.ignored).toEqual([]);
    expect(reloaded.state).toEqual(typed);
    const set = applyNamed(
      DEFAULT_STATE,
      parse(new URLSearchParams({ mode: 'yawpitch', pitch: String(pitch) })).state,
      new Set(['mode', 'pitch']),
    );
    expect(set.pitchDeg).toBe(pitch);
    expect(derive(set).pitchHeld).toBe(true);
  });

  it('what no field takes (not a number) is refused in the URL, said', () => {
    expect(parse(new URLSearchParams('mode=yawpitch&pitch=abc')).ignored.map((i) => i.name)).toEqual(['pitch']);
  });
});

describe('camera page: the small view blank when the camera looks away (sceneOutOfSight)', () => {
  const view = { fovDeg: 40, aspect: 4 / 3, near: 0.05, far: 100 };
  const blank = (s: State) => sceneOutOfSight(currentCamera(s).camera, s.p, view);

  it('the default cameras see the house; yaw 30°, pitch 89° looks above everything: said', () => {
    expect(blank(DEFAULT_STATE)).toBe(false);
    expect(blank(yawPitchState(-127, -24))).toBe(false);
    expect(blank(yawPitchState(30, 89))).toBe(true);
    expect(blank(yawPitchState(30, 89, [0, 0, 0]))).toBe(false); // at the origin, the axes pass through the eye's picture
  });

  it('p in sight is enough to be seen; three.js’s Frustum agrees on the points it tests', () => {
    const s = yawPitchState(30, 89);
    const c = currentCamera(s).camera;
    const ahead = vec3.add(c.eye, vec3.scale(c.back, -2));
    expect(blank({ ...s, p: ahead })).toBe(false);
    const projection = new THREE.PerspectiveCamera(40, 4 / 3, 0.05, 100).projectionMatrix;
    const frustum = new THREE.Frustum().setFromProjectionMatrix(
      projection.clone().multiply(new THREE.Matrix4().fromArray(Array.from(mat4.toColumnMajor(c.View)))),
    );
    expect(frustum.containsPoint(new THREE.Vector3(...ahead))).toBe(true);
    expect(frustum.containsPoint(new THREE.Vector3(0, 0, 0))).toBe(false);
    expect(frustum.containsPoint(new THREE.Vector3(...s.p))).toBe(false);
  });
});
