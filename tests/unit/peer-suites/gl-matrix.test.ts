import { describe } from 'vitest';
import { axisAngle, camera, mat3, mat4, quat, vec3, type Quat, type Vec3 } from '../../../src/math';
import { maxDiff } from '../helpers';
import { runCases } from './harness';
import { fromEulerDeg, mat3FromGl, mat3ToGl, mat4FromGl, mat4ToGl } from './gl-matrix.adapter';
import * as data from './gl-matrix.data';

const Q = (q: readonly number[]) => q as unknown as Quat;
const V3 = (v: readonly number[]) => v as unknown as Vec3;
const unitA = quat.normalize([1, 2, 3, 4]);
const unitB = quat.normalize([5, 6, 7, 8]);

describe('gl-matrix quat', () => {
  runCases(data.slerp, ({ a, b, t }, e) => maxDiff(quat.slerp(Q(a), Q(b), t), e));
  runCases(data.rotateAxis, ({ axis, v }, e) =>
    maxDiff(quat.rotate(quat.fromAxisAngle(V3(axis), Math.PI / 2), V3(v)), e),
  );
  runCases(data.fromMat3, ({ m, v, turned }, e) => {
    const q = quat.fromMat3(mat3FromGl(m));
    return e ? maxDiff(q, e) : maxDiff(quat.rotate(q, V3(v!)), turned);
  });
  runCases(data.fromNormalMatrix, ({ center, up }) => {
    const normal = mat3.normalMatrix(camera.lookAt([0, 0, 0], V3(center), V3(up)));
    const q = quat.normalize(quat.fromMat3(normal));
    return maxDiff(quat.rotate(q, [3, 2, -1]), mat3.transformVector(normal, [3, 2, -1]));
  });
  runCases(data.fromEuler, ({ deg, order }, e) => {
    const { angles, convention } = fromEulerDeg(...deg, order);
    return maxDiff(quat.fromEuler(angles, convention), e);
  });
  runCases(data.fromEulerTurn, ({ deg, order, v }, e) => {
    const { angles, convention } = fromEulerDeg(...deg, order);
    return maxDiff(quat.rotate(quat.fromEuler(angles, convention), V3(v)), e);
  });
  runCases(data.rotationTo, ({ a, b }, e) => {
    const q = quat.rotationBetween(V3(a), V3(b));
    return e ? maxDiff(q, e) : maxDiff(quat.rotate(q, V3(a)), b);
  });
  runCases(data.setAxes, () => Infinity);
  runCases(data.axisAngleCases, ({ axis, angle }, e) => {
    const back = axisAngle.fromQuat(quat.fromAxisAngle(V3(axis), angle));
    return Math.max(maxDiff(back.axis, vec3.normalize(V3(e.axis))), Math.abs(back.angle - e.angle));
  });
  runCases(data.axisAngleIrregular, ({ axis, angle }) => {
    const q = quat.fromAxisAngle(V3(axis), angle);
    const back = axisAngle.fromQuat(q);
    const rebuilt = quat.fromAxisAngle(back.axis, back.angle);
    const inRange = back.angle >= 0 && back.angle <= Math.PI;
    return inRange ? Math.min(maxDiff(rebuilt, q), maxDiff(rebuilt, quat.negate(q))) : Infinity;
  });
  runCases(data.getAngle, (input, e) => {
    if (input === 'itself') return Math.abs(quat.angleBetween(unitA, unitA) - e!);
    if (input === 'rotated by π/4 about x')
      return Math.abs(quat.angleBetween(unitA, quat.multiply(unitA, quat.fromAxisAngle([1, 0, 0], Math.PI / 4))) - e!);
    return Math.abs(
      quat.angleBetween(unitA, unitB) - axisAngle.fromQuat(quat.multiply(quat.conjugate(unitA), unitB)).angle,
    );
  });
  runCases(data.algebra, (input, e) => {
    const a = Q([1, 2, 3, 4]),
      b = Q([5, 6, 7, 8]);
    switch (input) {
      case 'multiply':
        return maxDiff(quat.multiply(a, b), e);
      case 'length':
        return maxDiff(quat.norm(a), e);
      case 'normalize [5, 0, 0, 0]':
        return maxDiff(quat.normalize([5, 0, 0, 0]), e);
      case 'conjugate':
        return maxDiff(quat.conjugate(a), e);
      default:
        return maxDiff(quat.nlerp(a, b, 0.5), e);
    }
  });
  runCases(data.peerOnlyQuat, () => Infinity);
});

describe('gl-matrix mat3', () => {
  const a = mat3FromGl(data.MAT3_A),
    b = mat3FromGl(data.MAT3_B);
  runCases(data.mat3Cases, (input, e) => {
    switch (input) {
      case 'transpose':
        return maxDiff(mat3ToGl(mat3.transpose(a)), e);
      case 'invert':
        return maxDiff(mat3ToGl(mat3.invert(a)), e);
      case 'determinant':
        return maxDiff(mat3.determinant(a), e);
      default:
        return maxDiff(mat3ToGl(mat3.multiply(a, b)), e);
    }
  });
  runCases(data.normalFromMat4, ({ translate, rotateX, scale }, e) => {
    const s = scale ?? [1, 1, 1];
    const linear = mat3.multiply(
      mat3.rotationX(rotateX ?? 0),
      mat3.fromRows([
        [s[0]!, 0, 0],
        [0, s[1]!, 0],
        [0, 0, s[2]!],
      ]),
    );
    return maxDiff(mat3ToGl(mat3.normalMatrix(mat4.compose(V3(translate ?? [0, 0, 0]), linear))), e);
  });
  runCases(data.mat3FromQuat, ({ q, v }, e) => {
    const m = mat3.fromQuat(Q(q));
    return Math.max(
      maxDiff(mat3.transformVector(m, V3(v)), e),
      maxDiff(mat3.transformVector(m, V3(v)), quat.rotate(Q(q), V3(v))),
    );
  });
});

describe('gl-matrix mat4', () => {
  const a = mat4FromGl(data.MAT4_A),
    b = mat4FromGl(data.MAT4_B);
  runCases(data.mat4Cases, (input, e) =>
    maxDiff(mat4ToGl(input === 'invert' ? mat4.invert(a) : mat4.multiply(a, b)), e),
  );
  runCases(data.lookAt, ({ eye, center, up, point }, e) =>
    maxDiff(mat4.transformPoint(camera.lookAt(V3(eye), V3(center), V3(up)), V3(point)), e),
  );
  runCases(data.lookAtElements, ({ eye, center, up }, e) =>
    maxDiff(mat4ToGl(camera.lookAt(V3(eye), V3(center), V3(up))), e),
  );
  runCases(data.getRotation, (input, e) => {
    if ('m' in input) return maxDiff(quat.fromMat3(mat4.linearPart(mat4FromGl(input.m))), e);
    const m = mat4.compose(V3(input.translation), mat3.fromQuat(quat.fromAxisAngle(V3(input.axis), input.angle)));
    const back = axisAngle.fromQuat(quat.fromMat3(mat4.linearPart(m)));
    const expected = e as { axis: readonly number[]; angle: number };
    return Math.max(maxDiff(back.axis, expected.axis), Math.abs(back.angle - expected.angle));
  });
});
