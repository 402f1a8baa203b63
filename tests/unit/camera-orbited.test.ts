/** The camera page's orbit (a drag on the small view), a pure function of the state: as the θ and φ sliders move it. */
import { describe, expect, it } from 'vitest';
import { DEFAULT_STATE, orbited, withLookAt, withSpherical, type State } from '../../src/pages/camera/state';

describe('orbited', () => {
  it('moves θ and φ of the spherical camera by the drag, the rest kept', () => {
    const next = orbited(DEFAULT_STATE, 10, -5);
    expect(next).toEqual({ ...DEFAULT_STATE, thetaDeg: DEFAULT_STATE.thetaDeg + 10, phiDeg: DEFAULT_STATE.phiDeg - 5 });
  });

  it('keeps φ within [0°, 180°] and wraps θ, as the sliders do', () => {
    expect(orbited(DEFAULT_STATE, 0, -500).phiDeg).toBe(0);
    expect(orbited(DEFAULT_STATE, 0, 500).phiDeg).toBe(180);
    expect(orbited({ ...DEFAULT_STATE, thetaDeg: 170 }, 20, 0).thetaDeg).toBeCloseTo(-170, 9);
  });

  it('from look-at: the camera as it is, written as θ and φ, then moved (a roll kept)', () => {
    const answer = withLookAt(DEFAULT_STATE, { eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0] });
    if (!answer.ok) throw new Error(answer.message);
    const lookAt: State = answer.state;
    const base = withSpherical(lookAt, {});
    const next = orbited(lookAt, 15, 10);
    expect(next.mode).toBe(base.mode);
    expect(next.thetaDeg).toBeCloseTo(base.thetaDeg + 15, 9);
    expect(next.phiDeg).toBeCloseTo(base.phiDeg + 10, 9);
    expect(next.radius).toBeCloseTo(5, 12);
  });
});
