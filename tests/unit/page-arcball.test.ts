import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { arcball, quat, vec3, type Quat, type Vec2 } from '../../src/math';
import {
  DEFAULT_STATE,
  arcDecimals,
  GESTURES,
  GESTURE_STEPS,
  derive,
  applyNamed,
  gesturePath,
  parse,
  serialize,
  sphericalTurn,
  surfaceHeight,
  trackballTurns,
  withAngle,
  withCursorMove,
  withMode,
  withCursor,
  withCursorDragged,
  withGesture,
  withQuat,
  withSize,
  withT,
  withTurn,
  type State,
} from '../../src/pages/arcball/state';
import { arcballStep } from '../../src/render/arcball-control';
import { angleAboutDeg } from '../../src/ui/quat-params';
import { maxDiff, property, unitQuat } from './helpers';

const params = (s: string) => new URLSearchParams(s);
const DEG = Math.PI / 180;
const I: Quat = [0, 0, 0, 1];
const cursor = fc.tuple(
  fc.double({ min: -1.5, max: 1.5, noNaN: true }),
  fc.double({ min: -1.5, max: 1.5, noNaN: true }),
) as unknown as fc.Arbitrary<Vec2>;

describe('arcball page: URL state', () => {
  it('defaults with no parameters, nothing ignored: p1 on the sphere, p2 on the hyperbola', () => {
    expect(parse(params(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const d = derive(DEFAULT_STATE);
    expect([d.between.q1.branch, d.between.q2.branch]).toEqual(['sphere', 'hyperbola']);
  });
  it('reads the contract parameters p1, p2, q, mode', () => {
    const { state, ignored } = parse(params('p1=0.1,-0.2&p2=1,0.5&q=0,0,0.6,0.8&mode=spherical'));
    expect(ignored).toEqual([]);
    expect([state.p1, state.p2, state.q, state.mode]).toEqual([[0.1, -0.2], [1, 0.5], [0, 0, 0.6, 0.8], 'spherical']);
    expect(state.axis).toEqual([0, 0, 1]);
    expect(angleAboutDeg(state.q, state.axis)).toBeCloseTo(73.7397952917, 9);
  });
  it('reports bad parameters and keeps the defaults', () => {
    const { state, ignored } = parse(params('p1=1&p2=9,0&q=0,0,0,0&mode=orbit&gesture=star&size=2&t=-1'));
    expect(ignored.map((i) => i.name)).toEqual(['p1', 'p2', 'q', 'mode', 'gesture', 'size', 't']);
    expect(state).toEqual(DEFAULT_STATE);
  });
  it('round-trips exactly through serialize → parse after typing, sliding and dragging', () => {
    fc.assert(
      fc.property(unitQuat, cursor, cursor, fc.double({ min: -360, max: 360, noNaN: true }), (q, p1, p2, deg) => {
        const typed = withQuat(withCursor(withCursor(DEFAULT_STATE, 'p1', p1)!, 'p2', p2)!, q)!;
        for (const s of [
          typed,
          withAngle(typed, deg),
          withTurn(typed, arcballStep(typed.q, p1, p2, I)),
          withT(withSize(withGesture(typed, 'square'), 0.7), 0.25),
        ]) {
          const back = parse(serialize(s));
          expect(back.ignored).toEqual([]);
          expect([
            back.state.p1,
            back.state.p2,
            back.state.q,
            back.state.mode,
            back.state.gesture,
            back.state.size,
            back.state.t,
          ]).toEqual([s.p1, s.p2, s.q, s.mode, s.gesture, s.size, s.t]);
        }
      }),
      { numRuns: 200 },
    );
  });
  it('refuses a cursor outside ±3 and the zero quaternion (null: the field says so, the state stays)', () => {
    expect(withCursor(DEFAULT_STATE, 'p1', [3.5, 0])).toBeNull();
    expect(withCursor(DEFAULT_STATE, 'p2', [Number.NaN, 0])).toBeNull();
    expect(withQuat(DEFAULT_STATE, [0, 0, 0, 0])).toBeNull();
  });
  it('the θ slider turns q about its own axis, kept through θ = 0; the URL writes exactly (0, 0, sin θ/2, cos θ/2)', () => {
    const aboutZ = parse(params('q=0,0,0.3826834324,0.9238795325')).state;
    const zero = withAngle(aboutZ, 0);
    expect(zero.q).toEqual([0, 0, 0, 1]);
    const back = withAngle(zero, -35);
    expect(back.axis).toEqual([0, 0, 1]);
    expect(serialize(back).get('q')).toBe(`0,0,${Math.sin((-35 * DEG) / 2)},${Math.cos((-35 * DEG) / 2)}`);
    expect(derive(parse(serialize(back)).state).angleDeg).toBeCloseTo(-35, 8);
  });
  it('a set-state naming only q keeps the rest; naming p1 keeps q', () => {
    const current: State = { ...DEFAULT_STATE, p1: [0.123456789012, 0], gesture: 'square', t: 0.5 };
    const next = parse(params('q=0,1,0,0')).state;
    const followed = applyNamed(current, next, new Set(['q']));
    expect(followed).toEqual({ ...current, q: [0, 1, 0, 0], axis: [0, 1, 0] });
    expect(applyNamed(current, { ...current, p1: [0.5, 0.5] }, new Set(['p1']))).toEqual({
      ...current,
      p1: [0.5, 0.5],
    });
  });
});

describe('arcball page: the projection and the slide’s algorithm', () => {
  it('the surface is the sphere √(1 − d²) inside 1/√2, the hyperbola 1/(2d) beyond, continuous at d = 1/√2 (same height 1/√2)', () => {
    const r = Math.SQRT1_2;
    expect(surfaceHeight(0)).toBe(1);
    expect(surfaceHeight(0.5)).toBeCloseTo(Math.sqrt(0.75), 15);
    expect(surfaceHeight(2)).toBe(0.25);
    expect(Math.abs(surfaceHeight(r - 1e-12) - surfaceHeight(r + 1e-12))).toBeLessThan(1e-11);
    expect(surfaceHeight(r)).toBeCloseTo(r, 15);
  });
  it('R is the rotation between the normalized projections: R q̂1 = q̂2, axis ⟂ both, angle = atan2(‖q̂1×q̂2‖, q̂1·q̂2)', () => {
    property(cursor, cursor, (p1, p2) => {
      const b = derive({ ...DEFAULT_STATE, p1, p2 }).between;
      expect(b.imageError).toBeLessThan(1e-12);
      expect(quat.equals(b.R, arcball.rotation(p1, p2), 1e-15)).toBe(true);
      if (b.axis)
        expect(Math.abs(vec3.dot(b.axis, b.q1.unit)) + Math.abs(vec3.dot(b.axis, b.q2.unit))).toBeLessThan(1e-12);
      expect(Math.abs(quat.angleBetween(b.R, I) - b.angleRad)).toBeLessThan(1e-9);
    });
  });
});

describe('arcball page: the drift of a closed gesture', () => {
  it('every gesture is closed: the cursor ends where it started', () => {
    for (const g of GESTURES) {
      const path = gesturePath(g, 0.5);
      expect(path).toHaveLength(GESTURE_STEPS + 1);
      expect(path.at(-1)).toEqual(path[0]);
    }
  });
  it('the trackball does not come back (non-zero residual, larger for larger loops); the spherical camera comes back exactly', () => {
    for (const gesture of GESTURES) {
      const d = derive({ ...DEFAULT_STATE, gesture, size: 0.5, t: 1 }).gesture;
      expect(d.trackball.angleRad, gesture).toBeGreaterThan(1 * DEG);
      expect(d.spherical.angleRad, gesture).toBeLessThan(1e-12);
      const angles = d.bySize.map((s) => s.angleRad);
      expect(
        [...angles].sort((a, b) => a - b),
        gesture,
      ).toEqual(angles);
      expect(angles[0]).toBeLessThan(angles.at(-1)! / 4);
    }
  });
  it('the residual is a twist about the point under the first cursor position: that point comes back, the object has turned about it', () => {
    for (const gesture of GESTURES) {
      const d = derive({ ...DEFAULT_STATE, gesture, size: 0.6, t: 1 }).gesture;
      const start = vec3.normalize(arcball.project(d.path[0]!));
      expect(Math.abs(vec3.dot(d.trackball.axis!, start)), gesture).toBeCloseTo(1, 9);
    }
  });
  it('going back along the same path undoes the trackball exactly: the drift comes from the loop, not the return', () => {
    const out = gesturePath('square', 0.5).slice(0, 100);
    const turns = trackballTurns([...out, ...[...out].reverse()]);
    expect(quat.angleBetween(turns.at(-1)!, I)).toBeLessThan(1e-12);
  });
  it('t plays the gesture: the object shown is the turn so far times q, by the page’s mode', () => {
    const s: State = { ...DEFAULT_STATE, gesture: 'square', t: 0.5 };
    const d = derive(s);
    expect(d.gesture.cursor).toEqual(gesturePath('square', s.size)[GESTURE_STEPS / 2]);
    expect(quat.equals(d.gesture.shown, quat.multiply(d.gesture.trackballTurn, d.unitQ), 1e-14)).toBe(true);
    const sph = derive({ ...s, mode: 'spherical' });
    expect(quat.equals(sph.gesture.shown, quat.multiply(sph.gesture.sphericalTurn, sph.unitQ), 1e-14)).toBe(true);
    expect(quat.equals(derive({ ...s, t: 0 }).gesture.shown, d.unitQ, 1e-15)).toBe(true);
  });
  it('the spherical camera cannot roll: no cursor position turns the object about the view axis alone', () => {
    // a pure roll about z would keep z fixed: the spherical turn moves the view axis unless it is the identity
    property(cursor, cursor, (a, b) => {
      const { turn } = sphericalTurn(a, b);
      const z = quat.rotate(turn, [0, 0, 1]);
      const angle = quat.angleBetween(turn, I);
      if (angle > 1e-6) expect(vec3.length(vec3.sub(z, [0, 0, 1]))).toBeGreaterThan(1e-7);
    });
  });
  it('dragging right turns the front towards +x in both modes; dragging up, towards +y', () => {
    const front = (q: Quat) => quat.rotate(q, [0, 0, 1]);
    expect(front(arcballStep(I, [0, 0], [0.1, 0], I))[0]).toBeGreaterThan(0.09);
    expect(front(sphericalTurn([0, 0], [0.1, 0]).turn)[0]).toBeGreaterThan(0.09);
    expect(front(arcballStep(I, [0, 0], [0, 0.1], I))[1]).toBeGreaterThan(0.09);
    expect(front(sphericalTurn([0, 0], [0, 0.1]).turn)[1]).toBeGreaterThan(0.09);
  });
});

describe('arcball page: the keyboard’s cursor, as a drag', () => {
  it('ArcBall: each move composes its step; spherical: the offset since the press decides, so coming back comes back', () => {
    const start = withTurn(DEFAULT_STATE, I);
    const press = { from: [0, 0] as Vec2, q0: I };
    const moves: Vec2[] = [
      [0, 0],
      [0.3, 0],
      [0.3, 0.3],
      [0, 0.3],
      [0, 0],
    ];
    for (const mode of ['arcball', 'spherical'] as const) {
      let s = withMode(start, mode);
      for (let i = 1; i < moves.length; i++) s = withCursorMove(s, press, moves[i - 1]!, moves[i]!);
      const left = quat.angleBetween(quat.normalize(s.q), I);
      if (mode === 'arcball') expect(left).toBeGreaterThan(1 * DEG);
      else expect(left).toBeLessThan(1e-9);
    }
    const one = withCursorMove(start, press, [0, 0], [0.2, 0]);
    expect(quat.equals(one.q, arcballStep(I, [0, 0], [0.2, 0], I), 1e-9)).toBe(true);
    expect(one.t).toBe(0);
  });
});

describe('arcball page: no preferred axis', () => {
  it('the same move turns two different starting orientations by the same rotation (orientation invariance)', () => {
    property(unitQuat, cursor, cursor, (q, p1, p2) => {
      const d = derive({ ...DEFAULT_STATE, q, p1, p2 });
      expect(d.invariance.difference).toBeLessThan(1e-7);
      expect(quat.equals(d.invariance.turns[0], d.between.R, 1e-12)).toBe(true);
      expect(maxDiff(quat.rotate(d.invariance.turns[1], d.between.q1.unit), d.between.q2.unit)).toBeLessThan(1e-12);
    });
  });
});

describe('arcball page: a typed tiny q is a rotation', () => {
  it('q = (1e-300, 0, 0, 0) is kept (180° about x), not refused as the zero quaternion; rounding noise of sin/cos is still 0', () => {
    const next = withQuat(DEFAULT_STATE, [1e-300, 0, 0, 0]);
    expect(next?.q).toEqual([1e-300, 0, 0, 0]);
    expect(withAngle(DEFAULT_STATE, 180).q.filter((x) => x === 0).length).toBe(3);
  });
});

describe('arcball page: Shoemake’s mode (mode=shoemake)', () => {
  it('reads and writes mode=shoemake, round trip exact after a drag in it; the default mode stays arcball', () => {
    expect(DEFAULT_STATE.mode).toBe('arcball');
    expect(serialize(DEFAULT_STATE).get('mode')).toBe('arcball');
    const { state, ignored } = parse(params('mode=shoemake&q=0,0,0.6,0.8'));
    expect([ignored, state.mode]).toEqual([[], 'shoemake']);
    property(unitQuat, cursor, cursor, (q, from, to) => {
      const s = withCursorMove(withQuat(state, q)!, { from, q0: q }, from, to);
      const back = parse(serialize(s));
      expect(back.ignored).toEqual([]);
      expect([back.state.mode, back.state.q]).toEqual(['shoemake', s.q]);
    });
  });
  it('a drag turns from the press: q = shoemake(press, cursor) q_press, whatever the way; out and back returns q exactly', () => {
    const start = withMode(withTurn(DEFAULT_STATE, DEFAULT_STATE.q), 'shoemake');
    const press = { from: [0.1, -0.2] as Vec2, q0: quat.normalize(start.q) };
    const moves: Vec2[] = [press.from, [0.4, -0.1], [0.9, 0.5], [0.2, 0.6], press.from];
    let s = start;
    for (let i = 1; i < moves.length; i++) {
      s = withCursorMove(s, press, moves[i - 1]!, moves[i]!);
      const expected = quat.multiply(arcball.shoemake(press.from, moves[i]!), press.q0);
      expect(maxDiff(s.q, expected)).toBeLessThan(1e-15);
    }
    expect(s.q).toEqual(start.q);
  });
  it('the drift table’s Shoemake row: every gesture at every size comes back (no axis), where the ArcBall drifts; composed move by move it telescopes to the same', () => {
    for (const gesture of GESTURES)
      for (const size of [0.2, 0.6, 0.9]) {
        const g = derive({ ...DEFAULT_STATE, gesture, size, t: 1 }).gesture;
        expect([g.shoemake.axis, g.shoemakeBack], gesture).toEqual([null, true]);
        expect(g.shoemake.angleRad).toBe(0);
        const path = gesturePath(gesture, size);
        let composed = I;
        for (let i = 1; i < path.length; i++)
          composed = quat.multiply(arcball.shoemake(path[i - 1]!, path[i]!), composed);
        expect(quat.angleBetween(composed, I)).toBeLessThan(1e-12);
        expect(g.trackball.angleRad).toBeGreaterThan(0.1 * DEG);
      }
    // the figure: the circle of size 0.6 leaves the incremental ArcBall 72.0° turned
    expect(derive({ ...DEFAULT_STATE, size: 0.6, t: 1 }).gesture.trackball.angleRad / DEG).toBeCloseTo(72, 0);
  });
  it('t plays the gesture in Shoemake’s mode: the object shown is shoemake(start, cursor) q; at t = 1 it is q again', () => {
    const s: State = { ...DEFAULT_STATE, mode: 'shoemake', gesture: 'lrl', t: 0.3 };
    const d = derive(s);
    const expected = quat.multiply(arcball.shoemake(d.gesture.path[0]!, d.gesture.cursor), d.unitQ);
    expect(maxDiff(d.gesture.shown, expected)).toBeLessThan(1e-15);
    expect(maxDiff(derive({ ...s, t: 1 }).gesture.shown, d.unitQ)).toBeLessThan(1e-15);
  });
  it('between: Shoemake’s turn of p₁ → p₂ is twice the arc, about the same axis', () => {
    property(cursor, cursor, (p1, p2) => {
      const b = derive({ ...DEFAULT_STATE, p1, p2 }).between;
      expect(Math.abs(b.turnRad - 2 * b.angleRad)).toBeLessThan(1e-12);
      expect(b.turnIsDouble).toBe(true);
      expect(maxDiff(b.shoemake, quat.multiply(b.R, b.R))).toBeLessThan(1e-12);
    });
  });
});

describe('arcball page: Shoemake’s turn reads twice its arc', () => {
  it('the arc gets a decimal more where 2 × its rounding would not read the turn: 66.505° beside 133.01°', () => {
    expect(arcDecimals(66.505, 133.01, 2)).toBe(3);
    expect(arcDecimals(66.5, 133.0, 1)).toBe(1);
  });
  it('for any drag, 2 × the arc as shown, rounded as the turn, reads the turn (in the rare fallback, within one unit)', () => {
    property(cursor, cursor, (p1, p2) => {
      const b = derive({ ...DEFAULT_STATE, p1, p2 }).between;
      for (const decimals of [1, 2]) {
        const [arc, turn] = [b.angleRad / DEG, b.turnRad / DEG];
        const d = arcDecimals(arc, turn, decimals);
        const read = Number((2 * Number(arc.toFixed(d))).toFixed(decimals));
        if (d < decimals + 3) expect(read).toBe(Number(turn.toFixed(decimals)));
        else expect(Math.abs(read - turn)).toBeLessThanOrEqual(10 ** -decimals);
      }
    });
  });
});

describe('arcball page: numbers computed from a pointer or a key are written without their rounding noise', () => {
  it('a handle dragged to the centre writes p1=0,0, not 3.99e-15,-3.1e-15; 0.30000000000000004 is 0.3; typed is kept as typed', () => {
    expect(serialize(withCursorDragged(DEFAULT_STATE, 'p1', [3.99e-15, -3.1e-15])!).get('p1')).toBe('0,0');
    expect(serialize(withCursorDragged(DEFAULT_STATE, 'p2', [0.30000000000000004, -0.7])!).get('p2')).toBe('0.3,-0.7');
    expect(serialize(withCursor(DEFAULT_STATE, 'p1', [1e-15, -3.1e-15])!).get('p1')).toBe('1e-15,-3.1e-15');
    expect(withCursorDragged(DEFAULT_STATE, 'p1', [3.5, 0])).toBeNull();
  });
  it('a turn (a drag, the keyboard) and the θ slider write q without noise: sin 30° = 0.49999999999999994 is 0.5', () => {
    expect(serialize(withTurn(DEFAULT_STATE, [0.49999999999999994, 0.5000000000000001, -0.5, 0.5])).get('q')).toBe(
      '0.5,0.5,-0.5,0.5',
    );
    expect(serialize(withAngle(DEFAULT_STATE, 60)).get('q')).toBe(`0,0,0.5,${Math.cos(30 * DEG)}`);
  });
  it('every dragged cursor and turned q is what was computed to 10⁻¹⁴, and reads back exactly', () => {
    fc.assert(
      fc.property(cursor, unitQuat, (p, q) => {
        const dragged = withCursorDragged(DEFAULT_STATE, 'p1', p)!;
        const turned = withTurn(dragged, q);
        expect(maxDiff(dragged.p1, p)).toBeLessThanOrEqual(3e-14);
        expect(maxDiff(turned.q, q)).toBeLessThanOrEqual(1e-14);
        const back = parse(serialize(turned)).state;
        expect([back.p1, back.q]).toEqual([turned.p1, turned.q]);
      }),
      { numRuns: 1000 },
    );
  });
});
