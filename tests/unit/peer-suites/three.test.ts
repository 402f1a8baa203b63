import { describe } from 'vitest';
import { euler, mat3, mat4, quat, vec3, type Quat, type Vec3 } from '../../../src/math';
import { maxDiff } from '../helpers';
import { holds, runCases } from './harness';
import { elements, fromEuler, fromSet, toPerAxis, type ThreeOrder } from './three.adapter';
import * as data from './three.data';

const Q = (q: readonly number[]) => q as unknown as Quat;
const V3 = (v: readonly number[]) => v as unknown as Vec3;
/** three's `qSub(a, b).length()`: the 4D distance, signs as they are. */
const qDistance = (a: Quat, b: Quat) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
const quatOf = (angles: readonly number[], order: ThreeOrder) => {
  const e = fromEuler(angles[0]!, angles[1]!, angles[2]!, order);
  return quat.fromEuler(e.angles, e.convention);
};
const matOf = (angles: readonly number[], order: ThreeOrder) => {
  const e = fromEuler(angles[0]!, angles[1]!, angles[2]!, order);
  return mat3.fromEuler(e.angles, e.convention);
};
const equalsOf = (a: Quat, b: Quat): boolean =>
  (quat as unknown as { equals: (a: Quat, b: Quat) => boolean }).equals(a, b);

describe('three.js Quaternion', () => {
  runCases(data.slerp, (c) => {
    if (c.kind === 'equals') return maxDiff(quat.slerp(Q(c.a), Q(c.b), c.t), c.expected);
    const r = quat.slerp(Q(data.SLERP_A), Q(data.SLERP_B), c.t);
    const dotA = quat.dot(r, Q(data.SLERP_A)),
      dotB = quat.dot(r, Q(data.SLERP_B));
    if (c.kind === 'symmetric') return Math.abs(dotA - dotB);
    if (c.kind === 'normal') return Math.abs(1 - quat.norm(r));
    return holds(c.kind === 'closer to a' ? dotA > dotB : dotA < dotB);
  });
  runCases(data.fromAxisAngle, ({ axis, angle }, e) => maxDiff(quat.fromAxisAngle(V3(axis), angle), e));
  runCases(data.halfTurns, (_, e) => {
    const b1 = quat.fromAxisAngle([1, 0, 0], Math.PI),
      b2 = quat.fromAxisAngle([1, 0, 0], -Math.PI);
    return maxDiff(b1, e) > 0 && maxDiff(b2, e) > 0 ? maxDiff(quat.multiply(b1, b2), e) : Infinity;
  });
  runCases(data.fromRotationMatrix, ({ q }, e) => maxDiff(quat.fromMat3(mat3.fromQuat(quat.normalize(Q(q)))), e));
  runCases(data.unitVectors, ({ from, to }, e) => {
    const r = quat.rotationBetween(V3(from), V3(to));
    return e ? maxDiff(r, e) : maxDiff(quat.rotate(r, vec3.normalize(V3(from))), vec3.normalize(V3(to)));
  });
  runCases(data.angleTo, ({ yAngle }, e) =>
    Math.abs(quat.angleBetween(quat.identity(), quatOf([0, yAngle, 0], 'XYZ')) - e),
  );
  runCases(data.algebra, ({ op, a, b }, e) =>
    maxDiff(op === 'conjugate' ? quat.conjugate(Q(a)) : quat.multiply(Q(b), Q(a)), e),
  );
  runCases(data.equals, ({ a, b }, e) => holds(equalsOf(Q(a), Q(b)) === e));
  runCases(data.eulerQuatVsMatrix, ({ x, y, z, order }) =>
    qDistance(quatOf([x, y, z], order), quat.fromMat3(matOf([x, y, z], order))),
  );
  runCases(data.eulerQuatRoundTrip, ({ angles, order }, e) => {
    const { convention } = fromEuler(0, 0, 0, order);
    return vec3.length(vec3.sub(toPerAxis(euler.fromQuat(quatOf(angles, order), convention), order), V3(e)));
  });
  runCases(data.multiplyVector3, ({ angles, order }) =>
    vec3.length(
      vec3.sub(quat.rotate(quatOf(angles, order), [1, 0, 0]), mat3.transformVector(matOf(angles, order), [1, 0, 0])),
    ),
  );
  runCases(data.multiplyQuaternions, () => {
    const q = quat.multiply(
      quat.multiply(quatOf([1, 0, 0], 'XYZ'), quatOf([0, 1, 0], 'XYZ')),
      quatOf([0, 0, 1], 'XYZ'),
    );
    const m = mat3.multiply(mat3.multiply(matOf([1, 0, 0], 'XYZ'), matOf([0, 1, 0], 'XYZ')), matOf([0, 0, 1], 'XYZ'));
    return qDistance(q, quat.fromMat3(m));
  });
});

describe('three.js Euler', () => {
  const sumAbs = (a: Quat, b: Quat) => a.reduce((s, x, i) => s + Math.abs(x - b[i]!), 0);
  runCases(data.eulerSuite, ({ angles, order, check }) => {
    const { convention } = fromEuler(0, 0, 0, order);
    const q = quatOf(angles, order);
    if (check === 'quaternion round trip')
      return sumAbs(q, quatOf(toPerAxis(euler.fromQuat(q, convention), order), order));
    if (check === 'matrix round trip') {
      const m = matOf(angles, order);
      return maxDiff(mat3.toRows(m), mat3.toRows(matOf(toPerAxis(euler.fromMat3(m, convention), order), order)));
    }
    const target: ThreeOrder = check === 'reorder YZX' ? 'YZX' : 'ZXY';
    const reordered = toPerAxis(euler.fromQuat(q, fromEuler(0, 0, 0, target).convention), target);
    return sumAbs(q, quatOf(reordered, target));
  });
});

describe('three.js Matrix4', () => {
  runCases(data.makeRotation, ({ axis, angle }, e) =>
    maxDiff(elements(mat4.fromMat3(mat3.fromAxisAngle(V3(axis), angle))), elements(fromSet(...e))),
  );
  runCases(data.layout, (n, e) => maxDiff(elements(fromSet(...n)), e));
  runCases(data.composeDecompose, ({ s, r }) => {
    const R = 'euler' in r ? matOf(r.euler, 'XYZ') : mat3.fromQuat(Q(r.quaternion));
    const linear = mat3.multiply(
      R,
      mat3.fromRows([
        [s[0]!, 0, 0],
        [0, s[1]!, 0],
        [0, 0, s[2]!],
      ]),
    );
    return Math.max(
      ...data.TRANSLATIONS.map((t) => {
        const m = mat4.compose(V3(t), linear);
        const { R: R2, D } = mat3.polar(mat4.linearPart(m));
        return maxDiff(elements(m), elements(mat4.compose(mat4.translationPart(m), mat3.multiply(R2, D))));
      }),
    );
  });
});
