import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { euler, mat3, quat, type Vec3 } from '../../src/math';
import { toRad } from '../../src/ui/euler-params';
import {
  DEFAULT_STATE,
  METHODS,
  PRESETS,
  SAMPLES,
  TIP,
  derive,
  applyNamed,
  parse,
  quatArc,
  serialize,
  withConvention,
  withFromAngle,
  withEndTurned,
  withPreset,
  withTo,
  type State,
} from '../../src/pages/interpolation/state';
import { maxDiff, quatDiff } from './helpers';

const DEG = Math.PI / 180;
const state = (s: Partial<State>): State => ({ ...DEFAULT_STATE, ...s });
const anglesDeg = fc.tuple(
  fc.double({ min: -180, max: 180, noNaN: true }),
  fc.double({ min: -89, max: 89, noNaN: true }),
  fc.double({ min: -180, max: 180, noNaN: true }),
);

describe('interpolation page: URL state', () => {
  it('defaults, round trip, garbage ignored with a reason', () => {
    expect(parse(new URLSearchParams(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
    const s = state({ convention: 'zyz', fromDeg: [10, 120, -30], toDeg: [1, 2, 3], t: 0.25, shortest: false });
    expect(parse(serialize(s)).state).toEqual(s);
    expect(serialize(s).toString()).toBe('conv=zyz&from=10%2C120%2C-30&to=1%2C2%2C3&t=0.25&shortest=0');
    const bad = parse(new URLSearchParams('conv=ZZX&from=1,2&to=<x>&t=1.5&shortest=yes'));
    expect(bad.state).toEqual(DEFAULT_STATE);
    expect(bad.ignored.map((i) => i.name)).toEqual(['conv', 'from', 'to', 't', 'shortest']);
  });
  it('angles beyond the sliders are kept exactly as written, and written back so (issue 21, item 1)', () => {
    const s = parse(new URLSearchParams('conv=ZYX&from=390,0,0&to=0,100,0')).state;
    expect(s.fromDeg).toEqual([390, 0, 0]);
    expect(s.toDeg).toEqual([0, 100, 0]);
    expect(serialize(s).get('from')).toBe('390,0,0');
    expect(serialize(s).get('to')).toBe('0,100,0');
    const issue = parse(new URLSearchParams('conv=ZYX&from=10,80,-30&to=-170,95,60')).state;
    expect(issue.toDeg).toEqual([-170, 95, 60]);
    expect(derive(issue).ends.canonicalDeg.to).not.toBeNull(); // shown beside, never instead
    expect(derive(issue).ends.canonicalDeg.from).toBeNull();
  });
});

describe('interpolation page: transitions', () => {
  it('a convention keeps both orientations; the typed ends are kept as typed', () => {
    const s = withConvention(DEFAULT_STATE, 'zxz');
    for (const [a, b] of [
      [s.fromDeg, DEFAULT_STATE.fromDeg],
      [s.toDeg, DEFAULT_STATE.toDeg],
    ] as const) {
      expect(quatDiff(quat.fromEuler(toRad(a), 'zxz'), quat.fromEuler(toRad(b), 'XYZ'))).toBeLessThan(1e-12);
    }
    expect(withTo(DEFAULT_STATE, [10, 20, 30])).toEqual({ ...DEFAULT_STATE, toDeg: [10, 20, 30] });
    expect(withTo(DEFAULT_STATE, [370, 20, 30]).toDeg).toEqual([370, 20, 30]);
    expect(withFromAngle(DEFAULT_STATE, 0, 400).fromDeg).toEqual([400, 0, 0]);
    expect(withFromAngle(DEFAULT_STATE, 1, 100).fromDeg).toEqual([0, 100, 0]);
  });
  it('applyNamed: t alone keeps everything else; conv alone keeps both orientations and re-derives the angles', () => {
    const current = state({ fromDeg: [10, 20, 30], toDeg: [-40, 50, 60], shortest: false });
    const next = { ...current, t: 0.9 };
    expect(applyNamed(current, next, new Set(['t']))).toEqual(next);
    const conv = applyNamed(current, { ...current, convention: 'ZYX' }, new Set(['conv']));
    expect(conv).toEqual(withConvention(current, 'ZYX'));
    expect(
      applyNamed(current, { ...current, convention: 'ZYX', toDeg: [1, 2, 3] }, new Set(['conv', 'to'])).toDeg,
    ).toEqual([1, 2, 3]);
  });
  it('presets are named states', () => {
    expect(withPreset(state({ t: 0.1 }), 'opposite')).toEqual({
      ...PRESETS.opposite,
      fromDeg: [...PRESETS.opposite.fromDeg],
      toDeg: [...PRESETS.opposite.toDeg],
    });
  });
});

describe('interpolation page: derive', () => {
  it('scrubbing t recomputes only what depends on t: the curves and the ends are reused', () => {
    const a = derive(state({ t: 0.2 })),
      b = derive(state({ t: 0.7 }));
    expect(b.curves).toBe(a.curves);
    expect(b.ends).toBe(a.ends);
    expect(b.at.points.slerp).not.toEqual(a.at.points.slerp);
    expect(derive(state({ t: 0.2, toDeg: [10, 20, 30] })).curves).not.toBe(a.curves);
    expect(derive(state({ t: 0.2 }))).toEqual(a);
  });

  it('each method is the math module’s, and all four start at R1 and end at R2', () => {
    fc.assert(
      fc.property(
        anglesDeg,
        anglesDeg,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (from, to, t, shortest) => {
          const s = state({ fromDeg: from, toDeg: to, t, shortest });
          const d = derive(s);
          const q1 = quat.fromEuler(toRad(from), 'XYZ'),
            q2 = quat.fromEuler(toRad(to), 'XYZ');
          const R1 = mat3.fromQuat(q1),
            R2 = mat3.fromQuat(q2);
          expect(maxDiff(d.at.M, mat3.lerp(R1, R2, t))).toBeLessThan(1e-14);
          expect(maxDiff(d.at.q.slerp, quat.slerp(q1, q2, t, shortest))).toBeLessThan(1e-14);
          expect(quatDiff(d.at.q.euler!, quat.fromEuler(euler.lerp(toRad(from), toRad(to), t), 'XYZ'))).toBeLessThan(
            1e-14,
          );
          if (d.at.q.lerp) expect(maxDiff(d.at.q.lerp, quat.nlerp(q1, q2, t, shortest))).toBeLessThan(1e-14);
          for (const [k, R] of [
            [0, R1],
            [SAMPLES, R2],
          ] as const) {
            expect(maxDiff(d.curves.paths.matrix[k], mat3.transformVector(R, TIP))).toBeLessThan(1e-12);
            for (const m of METHODS)
              expect(maxDiff(d.curves.paths[m][k], mat3.transformVector(R, TIP))).toBeLessThan(1e-9);
          }
        },
      ),
      { numRuns: 100 },
    );
  });

  it('SLERP’s angular speed is constant, θ per unit of t (θ the angle between the ends); its angle from the start is tθ', () => {
    fc.assert(
      fc.property(anglesDeg, anglesDeg, (from, to) => {
        const d = derive(state({ fromDeg: from, toDeg: to }));
        const theta = d.ends.thetaDeg;
        for (const v of d.curves.speedDeg.slerp) expect(Math.abs(v! - theta)).toBeLessThan(1e-4 * Math.max(1, theta));
        d.curves.angleDeg.slerp.forEach((a, i) => expect(Math.abs(a! - (i / SAMPLES) * theta)).toBeLessThan(1e-9));
        expect(d.curves.totalTurnDeg.slerp).toBeCloseTo(theta, 8);
      }),
      { numRuns: 50 },
    );
  });

  it('LERP’s speed follows the closed form 2 sin Ω / ((1 − t)² + 2t(1 − t) cos Ω + t²): faster in the middle by 1/cos²(Ω/2)', () => {
    fc.assert(
      fc.property(anglesDeg, anglesDeg, fc.boolean(), (from, to, shortest) => {
        const d = derive(state({ fromDeg: from, toDeg: to, shortest }));
        const omega = d.ends.omegaRad;
        fc.pre(omega > 0.05 && omega < Math.PI - 0.05);
        const closed = (t: number) =>
          (2 * Math.sin(omega)) / ((1 - t) ** 2 + 2 * t * (1 - t) * Math.cos(omega) + t ** 2) / DEG;
        d.curves.speedDeg.lerp.forEach((v, i) =>
          expect(Math.abs(v! - closed(i / SAMPLES)) / closed(i / SAMPLES)).toBeLessThan(1e-4),
        );
        // angle from the start: 2φ(t), φ = atan2(t sin Ω, (1 − t) + t cos Ω), folded into [0°, 180°] as a rotation's angle
        d.curves.angleDeg.lerp.forEach((a, i) => {
          const t = i / SAMPLES;
          const turn = (2 * Math.atan2(t * Math.sin(omega), 1 - t + t * Math.cos(omega))) / DEG;
          expect(Math.abs(a! - (turn > 180 ? 360 - turn : turn))).toBeLessThan(1e-8);
        });
        const middle = d.curves.speedDeg.lerp[SAMPLES / 2]!,
          start = d.curves.speedDeg.lerp[0]!;
        expect(Math.abs((middle / start) * Math.cos(omega / 2) ** 2 - 1)).toBeLessThan(1e-4);
      }),
      { numRuns: 50 },
    );
  });

  it('the matrix lerp at t = ½ has det cos²(θ/2): 0 for a 180° pair (flat), and its angle is then undefined', () => {
    fc.assert(
      fc.property(anglesDeg, anglesDeg, (from, to) => {
        const d = derive(state({ fromDeg: from, toDeg: to }));
        expect(d.curves.det[SAMPLES / 2]).toBeCloseTo(Math.cos((d.ends.thetaDeg * DEG) / 2) ** 2, 12);
      }),
      { numRuns: 100 },
    );
    const half = derive(state({ fromDeg: [0, 0, 0], toDeg: [180, 0, 0], t: 0.5 }));
    expect(half.at.det).toBeLessThanOrEqual(1e-15);
    expect(half.at.angleDeg.matrix).toBeNull();
    expect(half.at.speedDeg.matrix).toBeNull();
    expect(half.at.orthogonalityError).toBeCloseTo(1, 12); // MᵀM = diag(1, 0, 0)
    expect(half.curves.det[0]).toBeCloseTo(1, 14);
    // the traced point leaves the sphere: |M(½) p| < 1
    expect(Math.hypot(...half.at.points.matrix)).toBeLessThan(0.9);
  });

  it('R1 exp(t log(R1ᵀ R2)) through axis-angle is SLERP (shortest path), to rounding', () => {
    fc.assert(
      fc.property(anglesDeg, anglesDeg, fc.double({ min: 0, max: 1, noNaN: true }), (from, to, t) => {
        expect(derive(state({ fromDeg: from, toDeg: to, t })).at.manifoldDifference).toBeLessThan(1e-14);
      }),
      { numRuns: 200 },
    );
  });

  it('SLERP’s weights are the lecture’s sin((1 − t)Ω)/sin Ω and sin(tΩ)/sin Ω: w1 q1 + w2 q2 is SLERP', () => {
    fc.assert(
      fc.property(
        anglesDeg,
        anglesDeg,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (from, to, t, shortest) => {
          const d = derive(state({ fromDeg: from, toDeg: to, t, shortest }));
          const [w1, w2] = d.at.weights;
          const q = d.ends.q1.map((x, i) => w1 * x + w2 * d.ends.q2Used[i]!);
          // the weights grow as 1 / sin Ω: their rounding too (SLERP itself turns from q1 without them when Ω > 90°)
          expect(maxDiff(q, d.at.q.slerp)).toBeLessThan(1e-9 * Math.max(1, 1 / Math.sin(d.ends.omegaRad)));
          expect(Math.cos(d.ends.omegaRad)).toBeCloseTo(quat.dot(d.ends.q1, d.ends.q2Used), 12);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('shortest path: when q1 · q2 < 0, SLERP and LERP turn θ with the flip and 360° − θ without; Euler and matrix lerp do not change', () => {
    const s = state({ convention: 'ZXZ', fromDeg: [0, 20, 0], toDeg: [150, 20, 150] }); // q2 written with cos 150° < 0
    const short = derive(s),
      long = derive({ ...s, shortest: false });
    expect(short.ends.dot).toBeLessThan(0);
    expect(short.ends.flipped).toBe(true);
    expect(long.ends.flipped).toBe(false);
    expect(short.ends.thetaDeg).toBeLessThan(180);
    expect(short.curves.totalTurnDeg.slerp).toBeCloseTo(short.ends.thetaDeg, 6);
    expect(long.curves.totalTurnDeg.slerp).toBeCloseTo(360 - short.ends.thetaDeg, 6);
    expect(long.curves.totalTurnDeg.lerp).toBeCloseTo(360 - short.ends.thetaDeg, 4);
    expect(long.curves.paths.slerp).toEqual(short.curves.otherSlerpPath);
    expect(long.curves.paths.euler).toEqual(short.curves.paths.euler);
    expect(long.curves.paths.matrix).toEqual(short.curves.paths.matrix);
    // and when q1 · q2 ≥ 0 the toggle changes nothing
    const positive = state({ fromDeg: [0, 0, 0], toDeg: [40, 30, 20] });
    expect(derive(positive).ends.dot).toBeGreaterThan(0);
    expect(derive({ ...positive, shortest: false }).curves.paths.slerp).toEqual(derive(positive).curves.paths.slerp);
    // −q2 is R2, but −R2 is a reflection
    expect(short.ends.minusR2Det).toBeCloseTo(-1, 12);
  });

  it('presets: opposite quaternions spike LERP’s speed; near gimbal lock the Euler path wanders; identical ends stay put', () => {
    const opposite = derive(PRESETS.opposite);
    expect(opposite.ends.dot).toBeLessThan(-0.98);
    const speed = opposite.curves.speedDeg.lerp;
    expect(speed[SAMPLES / 2]! / speed[0]!).toBeGreaterThan(100);
    expect(opposite.curves.speedDeg.slerp[SAMPLES / 2]).toBeCloseTo(360 - opposite.ends.thetaDeg, 3);

    const gimbal = derive(PRESETS.gimbal);
    expect(gimbal.ends.thetaDeg).toBeLessThan(40);
    expect(gimbal.curves.totalTurnDeg.euler).toBeGreaterThan(3 * gimbal.ends.thetaDeg);

    const identical = derive(PRESETS.identical);
    expect(identical.ends.thetaDeg).toBe(0);
    expect(identical.at.weights).toEqual([0.5, 0.5]);
    for (const m of METHODS) expect(Math.max(...identical.curves.speedDeg[m].map((v) => v!))).toBeLessThan(1e-6);
    expect(identical.at.det).toBeCloseTo(1, 14);
  });

  it('LERP through exactly opposite quaternions, the long way, is undefined at t = ½ rather than thrown', () => {
    const d = derive(state({ convention: 'ZXZ', fromDeg: [0, 0, 0], toDeg: [180, 0, 180], t: 0.5, shortest: false }));
    expect(d.ends.dot).toBeCloseTo(-1, 12);
    expect(d.at.q.lerp).toBeNull();
    expect(d.at.speedDeg.lerp).toBeNull();
    expect(Number.isFinite(d.at.points.lerp[0])).toBe(true);
  });

  it('the Euler lerp depends on the convention; the other three do not', () => {
    const a = derive(DEFAULT_STATE),
      b = derive(withConvention(DEFAULT_STATE, 'zxz'));
    expect(maxDiff(a.curves.paths.euler, b.curves.paths.euler)).toBeGreaterThan(0.05);
    for (const m of ['matrix', 'lerp', 'slerp'] as const)
      expect(maxDiff(a.curves.paths[m], b.curves.paths[m])).toBeLessThan(1e-12);
    expect(quatArc([0, 0, 0, 1], [0, 0, 0, -1])).toBeCloseTo(Math.PI, 15);
  });
});

describe('interpolation page: an end turned with the pointer (the ArcBall at t = 0 or 1)', () => {
  it('the end takes the new orientation as its canonical angles; the other end stays', () => {
    const q = quat.fromAxisAngle([1, 2, 3], 1.1);
    for (const end of ['from', 'to'] as const) {
      const next = withEndTurned(DEFAULT_STATE, end, q);
      const angles = end === 'from' ? next.fromDeg : next.toDeg;
      expect(
        quat.angleBetween(
          quat.fromEuler(angles.map((x) => (x * Math.PI) / 180) as unknown as Vec3, next.convention),
          q,
        ),
      ).toBeLessThan(1e-12);
      expect(end === 'from' ? next.toDeg : next.fromDeg).toBe(
        end === 'from' ? DEFAULT_STATE.toDeg : DEFAULT_STATE.fromDeg,
      );
    }
  });
});
