import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { euler, mat3, quat, vec3, type Vec3 } from '../../src/math';
import { middleRangeDeg } from '../../src/ui/euler-params';
import {
  DEFAULT_STATE,
  TIP,
  TRY_DEG,
  atLock,
  derive,
  evaluateLockForm,
  applyNamed,
  lockClosedForm,
  parse,
  serialize,
  withConvention,
  withLostAxisTurn,
  withTo,
  type LockEntry,
  type State,
} from '../../src/pages/euler/state';
import { angleDiff, maxDiff, quatDiff } from './helpers';

const DEG = Math.PI / 180;

describe('euler page: URL state', () => {
  it('defaults, round trip, garbage ignored with a reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const s = {
      ...DEFAULT_STATE,
      convention: 'zyz' as const,
      anglesDeg: [10, 120, -30] as const,
      toDeg: [1, 2, 3] as const,
      t: 0.25,
    };
    expect(parse(serialize(s)).state).toEqual(s);
    const bad = parse(new URLSearchParams('conv=ZZX&euler=1,2&to=<x>&t=1.5'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['conv', 'euler', 'to', 't']);
    expect(parse(new URLSearchParams('t=NaN')).ignored.map((i) => i.name)).toEqual(['t']);
  });
});

describe('euler page: derive', () => {
  it('scrubbing t recomputes only what depends on t: the paths and the orientation readouts are reused', () => {
    const at = (t: number, toDeg: Vec3 = DEFAULT_STATE.toDeg) =>
      derive({ ...DEFAULT_STATE, anglesDeg: [...DEFAULT_STATE.anglesDeg], toDeg: [...toDeg], t });
    const first = at(0.2),
      scrubbed = at(0.7);
    expect(scrubbed.paths.euler).toBe(first.paths.euler);
    expect(scrubbed.lostAxis).toBe(first.lostAxis);
    expect(scrubbed.paths.at.slerp).not.toEqual(first.paths.at.slerp);
    expect(at(0.7, [10, 20, 30]).paths.euler).not.toBe(first.paths.euler);
    // the memo changes no number: scrubbing back gives what a first derive at that t gives
    expect(at(0.2)).toEqual(first);
  });

  it('the rings compose to the rotation of the convention (outer ring = leftmost factor)', () => {
    fc.assert(
      fc.property(fc.constantFrom(...euler.CONVENTIONS), (c) => {
        const d = derive({ ...DEFAULT_STATE, convention: c, anglesDeg: [25, 40, -70] });
        const axes = [mat3.rotationX, mat3.rotationY, mat3.rotationZ];
        const product = d.ringFactors.reduce(
          (m, f, k) => mat3.multiply(m, axes[f.axis]!(d.ringAnglesRad[k]!)),
          mat3.identity(),
        );
        expect(maxDiff(product, d.R)).toBeLessThanOrEqual(1e-14);
        expect(d.ringFactors[0]!.index).toBe(euler.conventionInfo(c).intrinsic ? 0 : 2);
      }),
    );
  });
  it('at gimbal lock: rank 2 and no first-order rates; off lock rank 3 with finite rates', () => {
    for (const c of euler.CONVENTIONS) {
      const locked = derive(
        atLock({ ...DEFAULT_STATE, convention: c, anglesDeg: [20, euler.conventionInfo(c).properEuler ? 5 : 80, 30] }),
      );
      expect(locked.locked).not.toBeNull();
      expect(locked.rank).toBe(2);
      expect(locked.sigma[2]).toBeLessThan(1e-12);
      expect(locked.lostAxis.rates).toBeNull();
      const free = derive({
        ...DEFAULT_STATE,
        convention: c,
        anglesDeg: [20, euler.conventionInfo(c).properEuler ? 60 : 30, 30],
      });
      expect(free.rank).toBe(3);
      expect(free.lostAxis.rates).not.toBeNull();
    }
  });
  // the exact turn recomputed here: TRY_DEG about n, in the world frame (before R)
  const turnedQ = (s: State) => {
    const d = derive(s);
    return quat.multiply(quat.fromAxisAngle(d.lostAxis.axis, TRY_DEG * DEG), d.q);
  };
  const qOf = (anglesDeg: readonly number[], c: State['convention']) =>
    quat.fromEuler(anglesDeg.map((x) => x * DEG) as unknown as Vec3, c);
  const jacobianAt = (s: State) => euler.jacobian(s.anglesDeg.map((x) => x * DEG) as unknown as Vec3, s.convention);

  it('at 10, 90, 20 (XYZ, locked): no small change works, but (−80, 85, 110) turns exactly 5° about n: a 90° jump', () => {
    const s: State = { ...DEFAULT_STATE, anglesDeg: [10, 90, 20] };
    const d = derive(s);
    expect([d.locked, d.rank, d.lostAxis.rates]).toEqual([1, 2, null]);
    // ⟂ x (the outer and inner pivot) and ⟂ the β pivot Rx(α) y
    expect(maxDiff(d.lostAxis.axis, [0, -Math.sin(10 * DEG), Math.cos(10 * DEG)])).toBeLessThan(1e-12);
    const equivalents = [
      [-80, 85, 110],
      [100, 95, -70],
    ];
    expect(Math.min(...equivalents.map((e) => maxDiff(d.lostAxis.turnedDeg, e)))).toBeLessThan(1e-9);
    expect(quatDiff(qOf(d.lostAxis.turnedDeg, 'XYZ'), turnedQ(s))).toBeLessThan(1e-12);
    expect(d.lostAxis.jumpDeg).toBeCloseTo(90, 9);
    expect(withLostAxisTurn(s).anglesDeg).toEqual(d.lostAxis.turnedDeg);
  });

  it('at 89.9999°: rank 3, rates of size 1/σ_min ≈ 8 × 10⁵ per unit of turn, and the exact turn still a ≈ 90° jump', () => {
    const s: State = { ...DEFAULT_STATE, anglesDeg: [10, 89.9999, 20] };
    const d = derive(s);
    expect([d.locked, d.rank]).toEqual([null, 3]);
    expect(d.distanceToLockDeg).toBeCloseTo(1e-4, 12);
    expect(d.sigma[2] / (Math.SQRT2 * Math.sin((1e-4 * DEG) / 2))).toBeCloseTo(1, 6); // σ_min = √2 sin(d/2)
    const rates = d.lostAxis.rates!;
    expect(Math.hypot(...rates) * d.sigma[2]).toBeCloseTo(1, 9);
    // J · rates = n: to first order these rates turn about n, and about n only
    expect(maxDiff(mat3.transformVector(jacobianAt(s), rates), d.lostAxis.axis)).toBeLessThan(1e-6);
    expect(Math.abs(rates[0])).toBeGreaterThan(5e5);
    expect(quatDiff(qOf(d.lostAxis.turnedDeg, 'XYZ'), turnedQ(s))).toBeLessThan(1e-12);
    expect(d.lostAxis.jumpDeg).toBeGreaterThan(89.9);
    expect(d.lostAxis.jumpDeg).toBeLessThan(90.1);
    expect(Math.max(...d.lostAxis.turnedDeg.map(Math.abs))).toBeLessThanOrEqual(180); // nothing like −2.9 million degrees
  });

  it('at 30, 60, 20 (free): modest rates, and 5° × rates is close to the exact change', () => {
    const s: State = { ...DEFAULT_STATE, anglesDeg: [30, 60, 20] };
    const d = derive(s);
    expect(d.rank).toBe(3);
    const rates = d.lostAxis.rates!;
    expect(Math.hypot(...rates)).toBeCloseTo(1 / d.sigma[2], 9);
    expect(d.sigma[2]).toBeCloseTo(Math.sqrt(1 - Math.cos(30 * DEG)), 12); // 30° from the lock
    const change = d.lostAxis.turnedDeg.map((x, i) => x - s.anglesDeg[i]!);
    expect(
      maxDiff(
        change,
        rates.map((r) => TRY_DEG * r),
      ),
    ).toBeLessThan(0.5); // second-order terms only
    expect(quatDiff(qOf(d.lostAxis.turnedDeg, 'XYZ'), turnedQ(s))).toBeLessThan(1e-12);
    expect(d.lostAxis.jumpDeg).toBeLessThan(10);
  });

  it('everywhere: rank 2 exactly when locked, n ⟂ every pivot at the lock, the turned angles exact, nearest and in the sliders’ ranges', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...euler.CONVENTIONS),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.boolean(),
        fc.double({ min: -180, max: 180, noNaN: true }),
        fc.constantFrom(0, 1e-12, 1e-10, 4e-10, 3e-9, 1e-7, 1e-4, 0.3, 1, 7, 40),
        (c, a, upper, g, offsetDeg) => {
          const [from, to] = middleRangeDeg(c);
          const s: State = {
            ...DEFAULT_STATE,
            convention: c,
            anglesDeg: [a, upper ? to - offsetDeg : from + offsetDeg, g],
          };
          const d = derive(s);
          expect(d.rank === 2).toBe(d.locked !== null);
          const J = jacobianAt(s);
          if (d.locked !== null)
            for (let i = 0; i < 3; i++)
              expect(Math.abs(vec3.dot([J[i]!, J[3 + i]!, J[6 + i]!], d.lostAxis.axis))).toBeLessThan(1e-9);
          expect(quatDiff(qOf(d.lostAxis.turnedDeg, c), turnedQ(s))).toBeLessThan(1e-12);
          expect(d.lostAxis.turnedDeg[1]).toBeGreaterThanOrEqual(from);
          expect(d.lostAxis.turnedDeg[1]).toBeLessThanOrEqual(to);
          const jumps = d.lostAxis.turnedDeg.map((x, i) => angleDiff([x * DEG], [s.anglesDeg[i]! * DEG]) / DEG);
          expect(d.lostAxis.jumpDeg).toBeCloseTo(Math.max(...jumps), 9);
        },
      ),
      { numRuns: 600 },
    );
  });

  it('the lock readout and the rank agree at the edge of the lock (1e-9 rad)', () => {
    for (const offsetRad of [0, 2e-10, 5e-10, 1.2e-9, 1.5e-9, 1.8e-9, 3e-9, 1e-8]) {
      const d = derive({ ...DEFAULT_STATE, anglesDeg: [10, 90 - offsetRad / DEG, 20] });
      expect([offsetRad, d.rank]).toEqual([offsetRad, d.locked ? 2 : 3]);
    }
  });

  it('the closed form at the lock is true for all 24 conventions and both locks (against mat3.fromEuler)', () => {
    for (const c of euler.CONVENTIONS) {
      const { intrinsic, properEuler } = euler.conventionInfo(c);
      for (const lock of properEuler ? [0, 180] : [-90, 90]) {
        const { sign, entries } = lockClosedForm(c, lock);
        expect(sign).toBe(euler.lockedCombination([0.3, lock * DEG, -1.1], c));
        fc.assert(
          fc.property(
            fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
            fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
            (a, g) => {
              const combination = intrinsic ? a + sign * g : g + sign * a; // outer ± inner, outer = the leftmost factor
              const product = mat3.toRows(mat3.fromEuler([a, lock * DEG, g], c));
              expect(maxDiff(evaluateLockForm(entries, combination), product)).toBeLessThan(1e-14);
            },
          ),
          { numRuns: 50 },
        );
      }
    }
  });

  it("XYZ at β = 90° is the lecture's slide (α + γ); at −90° α − γ; the card and the lock readout agree", () => {
    const slide = lockClosedForm('XYZ', 90);
    expect(slide.sign).toBe(1);
    const term = (e: LockEntry) =>
      e.coefficient === 0 ? '0' : `${e.coefficient < 0 ? '-' : ''}${e.term === 'one' ? '1' : e.term}`;
    expect(slide.entries.map((row) => row.map(term))).toEqual([
      ['0', '0', '1'],
      ['sin', 'cos', '0'],
      ['-cos', 'sin', '0'],
    ]);
    const up = derive({ ...DEFAULT_STATE, anglesDeg: [10, 90, 50] }).lock;
    const r = 60 * DEG;
    expect(
      maxDiff(up.rows, [
        [0, 0, 1],
        [Math.sin(r), Math.cos(r), 0],
        [-Math.cos(r), Math.sin(r), 0],
      ]),
    ).toBeLessThanOrEqual(1e-15);
    expect(up.combinationDeg).toBe(60);
    const down = derive({ ...DEFAULT_STATE, anglesDeg: [-123.45, -90, -67.89] });
    expect([down.locked, down.lock.sign, down.lock.middleDeg]).toEqual([-1, -1, -90]);
    expect(down.lock.combinationDeg).toBeCloseTo(-123.45 + 67.89, 12);
    expect(down.lock.closedFormError).toBeLessThan(1e-15);
    // off the lock the card shows the nearest lock, with the reader's α and γ
    const zxz = derive({ ...DEFAULT_STATE, convention: 'ZXZ', anglesDeg: [10, 150, 20] }).lock;
    expect([zxz.middleDeg, zxz.sign, zxz.combinationDeg]).toEqual([180, -1, -10]);
    const extrinsic = derive({ ...DEFAULT_STATE, convention: 'xyz', anglesDeg: [10, 80, 20] }).lock;
    expect([extrinsic.middleDeg, extrinsic.sign, extrinsic.combinationDeg]).toEqual([90, -1, 10]); // Rz(γ) Ry(90°) Rx(α) = Rz(γ − α) Ry(90°)
  });

  it('paths: both start and end at the two orientations; slerp is the shortest', () => {
    const d = derive(DEFAULT_STATE);
    expect(maxDiff(d.paths.euler[0], d.paths.slerp[0])).toBeLessThanOrEqual(1e-12);
    expect(maxDiff(d.paths.euler.at(-1), d.paths.slerp.at(-1))).toBeLessThanOrEqual(1e-12);
    expect(d.paths.slerpTurnDeg).toBeLessThanOrEqual(d.paths.eulerTurnDeg + 1e-9);
    expect(d.paths.slerpTipLength).toBeLessThanOrEqual(d.paths.eulerTipLength + 1e-9);
  });
  it('the dots at t: both at the start for t = 0 and at the end for t = 1; slerp turns in proportion to t', () => {
    const start = derive({ ...DEFAULT_STATE, t: 0 });
    expect(maxDiff(start.paths.at.euler, start.paths.euler[0])).toBeLessThanOrEqual(1e-14);
    expect(maxDiff(start.paths.at.slerp, start.paths.euler[0])).toBeLessThanOrEqual(1e-14);
    expect(start.paths.at.apartDeg).toBeLessThan(1e-6);
    const end = derive({ ...DEFAULT_STATE, t: 1 });
    expect(maxDiff(end.paths.at.euler, end.paths.slerp.at(-1))).toBeLessThanOrEqual(1e-12);
    expect(end.paths.at.eulerTurnDeg).toBeCloseTo(end.paths.eulerTurnDeg, 9);
    expect(end.paths.at.slerpTurnDeg).toBeCloseTo(end.paths.slerpTurnDeg, 9);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const d = derive({ ...DEFAULT_STATE, t });
        expect(d.paths.at.slerpTurnDeg).toBeCloseTo(t * d.paths.slerpTurnDeg, 9);
        // the slerp dot is on the traced path: within a chord's sagitta of the nearest sample
        const nearest = Math.min(
          ...d.paths.slerp.map((p) =>
            Math.hypot(p[0] - d.paths.at.slerp[0], p[1] - d.paths.at.slerp[1], p[2] - d.paths.at.slerp[2]),
          ),
        );
        expect(nearest).toBeLessThan(d.paths.slerpTipLength / 96);
      }),
      { numRuns: 200 },
    );
    // the two ways part in the middle: here by more than 20°
    expect(derive({ ...DEFAULT_STATE, t: 0.5 }).paths.at.apartDeg).toBeGreaterThan(20);
  });
  it('the traced point is on no body axis: from 170° to −170° about x both paths move it (340° and 20° about x)', () => {
    const length = Math.hypot(...TIP);
    for (const x of TIP) expect(Math.abs(x) / length).toBeLessThan(0.9);
    expect(Math.min(...TIP.map(Math.abs)) / length).toBeGreaterThan(0.2);
    const d = derive({ ...DEFAULT_STATE, anglesDeg: [170, 0, 0], toDeg: [-170, 0, 0] });
    const radius = Math.hypot(TIP[1], TIP[2]); // its distance from the x axis, which both paths turn about
    expect(d.paths.eulerTurnDeg).toBeCloseTo(340, 9);
    expect(d.paths.slerpTurnDeg).toBeCloseTo(20, 9);
    expect(d.paths.eulerTipLength / (radius * 340 * DEG)).toBeCloseTo(1, 3); // the polyline's chords, a hair short
    expect(d.paths.slerpTipLength / (radius * 20 * DEG)).toBeCloseTo(1, 3);
  });
  it('the orientations at t (the frames drawn on the body): they carry the traced point to the dots, start and end together, part between', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (t) => {
        const { at } = derive({ ...DEFAULT_STATE, t }).paths;
        expect(maxDiff(quat.rotate(at.eulerQ, TIP), at.euler)).toBeLessThan(1e-12);
        expect(maxDiff(quat.rotate(at.slerpQ, TIP), at.slerp)).toBeLessThan(1e-12);
        expect(quat.angleBetween(at.eulerQ, at.slerpQ) / DEG).toBeCloseTo(at.apartDeg, 9);
      }),
      { numRuns: 100 },
    );
    const start = derive({ ...DEFAULT_STATE, t: 0 });
    expect(quatDiff(start.paths.at.eulerQ, start.q)).toBeLessThan(1e-12);
    expect(quatDiff(start.paths.at.slerpQ, start.q)).toBeLessThan(1e-12);
    const end = derive({ ...DEFAULT_STATE, t: 1 });
    expect(quatDiff(end.paths.at.eulerQ, end.paths.at.slerpQ)).toBeLessThan(1e-12);
  });
  it('the other orientation typed: kept as typed (issue 21, item 1), its canonical angles said beside (whole turns, or the same orientation)', () => {
    expect(withTo(DEFAULT_STATE, [10, 20, 30])).toEqual({
      state: { ...DEFAULT_STATE, toDeg: [10, 20, 30] },
      canonicalDeg: [10, 20, 30],
      changed: null,
    });
    expect(withTo(DEFAULT_STATE, [390, 60, -200])).toEqual({
      state: { ...DEFAULT_STATE, toDeg: [390, 60, -200] },
      canonicalDeg: [30, 60, 160],
      changed: 'angles',
    });
    const beyond = withTo(DEFAULT_STATE, [30, 100, 20]); // β beyond its slider's 90°: the same orientation's other angles, beside
    expect(beyond.changed).toBe('orientation');
    expect(beyond.state.toDeg).toEqual([30, 100, 20]);
    expect(maxDiff(beyond.canonicalDeg, [-150, 80, -160])).toBeLessThan(1e-9);
    const zxz = withTo({ ...DEFAULT_STATE, convention: 'ZXZ' }, [10, -20, 30]);
    expect(zxz.changed).toBe('orientation');
    expect(zxz.state.toDeg).toEqual([10, -20, 30]);
    expect(zxz.canonicalDeg[1]).toBeCloseTo(20, 9);
  });
  it('a set-state naming conv alone keeps both orientations, as the select does; named angles are read in the new convention', () => {
    const named = (...names: string[]) => new Set(names);
    expect(applyNamed(DEFAULT_STATE, { ...DEFAULT_STATE, convention: 'zxz' }, named('conv'))).toEqual(
      withConvention(DEFAULT_STATE, 'zxz'),
    );
    const told = applyNamed(
      DEFAULT_STATE,
      { ...DEFAULT_STATE, convention: 'zxz', anglesDeg: [1, 2, 3] },
      named('conv', 'euler'),
    );
    expect(told.anglesDeg).toEqual([1, 2, 3]);
    expect(told.toDeg).toEqual(withConvention(DEFAULT_STATE, 'zxz').toDeg);
    const angles: State = { ...DEFAULT_STATE, anglesDeg: [4, 5, 6] };
    expect(applyNamed(DEFAULT_STATE, angles, named('euler'))).toBe(angles);
  });
  it('changing the convention keeps both orientations', () => {
    const next = withConvention(DEFAULT_STATE, 'zxz');
    expect(quatDiff(derive(next).q, derive(DEFAULT_STATE).q)).toBeLessThanOrEqual(1e-12);
    const to = (s: typeof next) =>
      quat.fromEuler(s.toDeg.map((x) => (x * Math.PI) / 180) as unknown as [number, number, number], s.convention);
    expect(quatDiff(to(next), to(DEFAULT_STATE))).toBeLessThanOrEqual(1e-12);
  });
});
