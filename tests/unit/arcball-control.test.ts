/** The shared ArcBall drag (src/render/arcball-control.ts): the step it composes, against closed forms and properties. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { arcballStep } from '../../src/render/arcball-control';
import { arcball, quat, vec3, type Quat, type Vec2 } from '../../src/math';
import { quatDiff, unitQuat } from './helpers';

const I: Quat = [0, 0, 0, 1];
const point = fc.tuple(
  fc.double({ min: -1.5, max: 1.5, noNaN: true }),
  fc.double({ min: -1.5, max: 1.5, noNaN: true }),
) as fc.Arbitrary<Vec2>;

describe('arcballStep: one move of the drag', () => {
  it('seen from +z (camera at rest), a move to the right turns the object about +y, by the angle between the projections', () => {
    const q = arcballStep(I, [0, 0], [0.5, 0], I);
    const [x, y, z, w] = q;
    expect(Math.abs(x) + Math.abs(z)).toBeLessThan(1e-15);
    expect(y).toBeGreaterThan(0);
    const expected = Math.acos(
      vec3.dot(vec3.normalize(arcball.project([0, 0])), vec3.normalize(arcball.project([0.5, 0]))),
    );
    expect(2 * Math.atan2(y, w)).toBeCloseTo(expected, 14);
  });
  it('a camera turned about y: the same screen move turns the object about the camera’s up, in the world', () => {
    const camera = quat.fromAxisAngle([1, 0, 0], -Math.PI / 2); // looking down at the object from +y
    const q = arcballStep(I, [0, 0], [0.3, 0], camera);
    const axis = vec3.normalize([q[0], q[1], q[2]]);
    expect(vec3.dot(axis, quat.rotate(camera, [0, 1, 0]))).toBeCloseTo(1, 14); // the camera's up, in the world
  });
  it('no preferred axis: the same drag from two orientations turns them by the same world rotation', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, unitQuat, point, point, (q1, q2, camera, p1, p2) => {
        const turn = (q: Quat) => quat.multiply(arcballStep(q, p1, p2, camera), quat.conjugate(q));
        expect(quatDiff(turn(q1), turn(q2))).toBeLessThan(1e-12);
      }),
      { numRuns: 2000 },
    );
  });
  it('stays a unit quaternion over many moves (composed each move, renormalized)', () => {
    let q = I;
    for (let i = 0; i < 10000; i++)
      q = arcballStep(
        q,
        [Math.cos(i / 50) * 0.8, Math.sin(i / 50) * 0.8],
        [Math.cos((i + 1) / 50) * 0.8, Math.sin((i + 1) / 50) * 0.8],
        I,
      );
    expect(Math.abs(quat.norm(q) - 1)).toBeLessThan(1e-14);
  });
  it('the twist drift: a closed circle of the cursor does not bring the orientation back', () => {
    let q = I;
    const n = 360;
    for (let i = 0; i < n; i++) {
      const a = (2 * Math.PI * i) / n,
        b = (2 * Math.PI * (i + 1)) / n;
      q = arcballStep(q, [0.5 * Math.cos(a), 0.5 * Math.sin(a)], [0.5 * Math.cos(b), 0.5 * Math.sin(b)], I);
    }
    expect(quat.angleBetween(q, I)).toBeGreaterThan(0.1);
  });
});
