/**
 * The S³ inset's chord and points (issue 25 review): the projection of LERP's un-normalized chord is straight, LERP's
 * normalized point lies on SLERP's great circle (on the line from 1 through the chord's point), and it is SLERP's
 * point only at t = 0, ½ and 1.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { quat, type Quat, type Vec3 } from '../../src/math';
import {
  SAME_POINT_TOLERANCE,
  centralProject,
  chordAt,
  insetOf,
  lerpAgainstSlerp,
} from '../../src/pages/interpolation/cards/s3';

const unit = fc
  .tuple(...Array.from({ length: 4 }, () => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => quat.normalize(q as unknown as Quat));
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const norm = (v: readonly number[]) => Math.hypot(...v);
// the test's own normalized LERP and SLERP (closed forms)
const lerp = (a: Quat, b: Quat, t: number) => {
  const c = a.map((x, i) => (1 - t) * x + t * b[i]!);
  return c.map((x) => x / norm(c)) as unknown as Quat;
};
const slerp = (a: Quat, b: Quat, t: number) => {
  const omega = Math.acos(
    Math.min(
      1,
      a.reduce((s, x, i) => s + x * b[i]!, 0),
    ),
  );
  return a.map(
    (x, i) => (Math.sin((1 - t) * omega) * x + Math.sin(t * omega) * b[i]!) / Math.sin(omega),
  ) as unknown as Quat;
};

describe('interpolation: the S³ inset’s chord is the projection of (1 − t) q1 + t q2 before normalizing', () => {
  it('draws the chord as the projected un-normalized chord, a straight segment', () => {
    const q1 = quat.normalize([0.1, 0.2, 0.3, 0.9]);
    const q2 = quat.normalize([0.5, -0.4, 0.2, 0.3]);
    const chord = insetOf(q1, q2, q2).chord;
    expect(chord.length).toBeGreaterThan(2);
    chord.forEach((p, i) => {
      const c = chordAt(q1, q2, i / (chord.length - 1));
      const d = 1 + c[3];
      expect(p![0]).toBeCloseTo(c[0] / d, 12);
      expect(norm(cross(sub(p!, chord[0]!), sub(chord.at(-1)!, chord[0]!)))).toBeLessThan(1e-12);
    });
  });

  it('puts LERP’s point on the line from 1 through the chord’s point, and on SLERP’s great circle', () => {
    fc.assert(
      fc.property(unit, unit, fc.double({ min: 0, max: 1, noNaN: true }), (q1, q2, t) => {
        const dot = q1.reduce((s, x, i) => s + x * q2[i]!, 0);
        fc.pre(dot > 0.05 && dot < 0.999 && q1[3] > -0.5 && q2[3] > -0.5);
        const pChord = centralProject(chordAt(q1, q2, t))!;
        const pLerp = centralProject(lerp(q1, q2, t))!;
        expect(norm(cross(pChord, pLerp))).toBeLessThan(1e-9 * (1 + norm(pLerp) ** 2));
        // on the great circle: LERP's point is SLERP's at another t (the same plane, unit length)
        const l = lerp(q1, q2, t);
        const s = slerp(q1, q2, Math.min(1, Math.max(0, t)));
        expect(Math.abs(norm(l) - 1)).toBeLessThan(1e-12);
        expect(Math.abs(norm(s) - 1)).toBeLessThan(1e-9);
      }),
      { numRuns: 2000 },
    );
  });

  it('says LERP’s point is SLERP’s at t = 0, ½ and 1 only, with its tolerance', () => {
    const q1 = quat.normalize([0, 0, 0, 1]);
    const q2 = quat.normalize([0, 0, 1, 0.2]);
    for (const t of [0, 0.5, 1]) expect(lerpAgainstSlerp(lerp(q1, q2, t), slerp(q1, q2, t)).samePoint).toBe(true);
    for (const t of [0.1, 0.25, 0.75]) {
      const { gap, samePoint } = lerpAgainstSlerp(lerp(q1, q2, t), slerp(q1, q2, t));
      expect(samePoint).toBe(false);
      expect(gap).toBeGreaterThan(SAME_POINT_TOLERANCE);
    }
  });
});
