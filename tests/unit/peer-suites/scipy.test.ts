import { describe } from 'vitest';
import { axisAngle, euler, mat3, quat, vec3, type Quat, type Vec3 } from '../../../src/math';
import { runCases } from './harness';
import { closeExcess, fromQuat, radians, sequence } from './scipy.adapter';
import * as data from './scipy.data';

const canonicalOf = (q: Quat): Quat => (quat as unknown as { canonical: (q: Quat) => Quat }).canonical(q);
const flat = (rows: readonly (readonly number[])[]) => rows.flat();
const rotvecToQuat = (v: readonly number[]): Quat => {
  const { axis, angle } = axisAngle.fromRotationVector(v as unknown as Vec3);
  return quat.fromAxisAngle(axis, angle);
};
const wUp = (q: Quat): Quat => (q[3] < 0 ? quat.negate(q) : q);

describe('scipy: from_quat / as_quat', () => {
  runCases(data.fromQuatAsQuat, ({ q, close }, e) => closeExcess(fromQuat(q), e, close.rtol, close.atol));
  runCases(data.canonical, ({ q, close }, e) => closeExcess(canonicalOf(fromQuat(q)), e, close.rtol, close.atol));
  runCases(data.composition, ({ factors, close }, e) => {
    const q = factors
      .map(([f, inverse]) => (inverse ? quat.conjugate(fromQuat(f)) : fromQuat(f)))
      .reduce((a, b) => quat.multiply(a, b));
    return closeExcess(q, e, close.rtol, close.atol);
  });
});

describe('scipy: as_matrix / from_matrix', () => {
  runCases(data.asMatrix, ({ q, close }, e) =>
    closeExcess(mat3.toRows(mat3.fromQuat(fromQuat(q))).flat(), flat(e), close.rtol, close.atol),
  );
  runCases(data.fromMatrix, ({ rows, close }, e) =>
    closeExcess(quat.fromMat3(mat3.polar(mat3.fromRows(rows)).R), e, close.rtol, close.atol),
  );
});

describe('scipy: from_euler / as_euler, every sequence, gimbal lock', () => {
  runCases(data.fromEulerMatrix, ({ seq, anglesDeg, close }, e) => {
    const { angles, convention } = sequence(seq, anglesDeg);
    return closeExcess(mat3.toRows(mat3.fromEuler(angles, convention)).flat(), flat(e), close.rtol, close.atol);
  });
  runCases(data.fromEulerQuat, ({ seq, anglesDeg, close }, e) => {
    const { angles, convention } = sequence(seq, anglesDeg);
    return closeExcess(quat.fromEuler(angles, convention), e, close.rtol, close.atol);
  });
  runCases(data.rotationOrder, ({ anglesDeg, close }) => {
    const a = sequence('xyz', anglesDeg),
      b = sequence('ZYX', [...anglesDeg].reverse());
    return closeExcess(
      quat.fromEuler(a.angles, a.convention),
      quat.fromEuler(b.angles, b.convention),
      close.rtol,
      close.atol,
    );
  });
  runCases(data.eulerRoundTrip, ({ seq, anglesRad }) => {
    const convention = euler.parseConvention(seq);
    // The worst (|estimate − angle| − atol) / |angle|, to compare with scipy's rtol.
    return Math.max(
      ...anglesRad.map((a) => {
        const estimate = euler.fromQuat(quat.fromEuler(a as unknown as Vec3, convention), convention);
        return Math.max(...a.map((x, i) => (Math.abs(estimate[i]! - x) - data.EULER_ATOL) / Math.abs(x)));
      }),
    );
  });
  runCases(data.eulerDegenerate, ({ seq, anglesDeg }) => {
    const { angles, convention } = sequence(seq, anglesDeg);
    const m = mat3.fromEuler(angles, convention);
    const estimate = euler.fromMat3(m, convention);
    const d = Math.max(
      ...mat3
        .toRows(mat3.fromEuler(estimate, convention))
        .flat()
        .map((x, i) => Math.abs(x - mat3.toRows(m).flat()[i]!)),
    );
    return euler.isGimbalLock(estimate, convention) ? d : Infinity; // scipy warns "Gimbal lock detected"
  });
});

describe('scipy: from_rotvec / as_rotvec', () => {
  runCases(data.fromRotvec, ({ v, close }, e) => closeExcess(rotvecToQuat(v), e, close.rtol, close.atol));
  runCases(data.asRotvec, ({ q, close }, e) =>
    closeExcess(axisAngle.toRotationVector(fromQuat(q)), e, close.rtol, close.atol),
  );
  runCases(data.rotvecGeneric, ({ q }) => {
    const u = fromQuat(q);
    const v = axisAngle.toRotationVector(u);
    const cosOk = closeExcess([u[3]], [Math.cos(vec3.length(v) / 2)]) <= 0;
    return cosOk ? vec3.length(vec3.cross(v, [u[0], u[1], u[2]])) : Infinity;
  });
  runCases(data.rotvecDegrees, ({ rows }, e) => {
    const v = axisAngle.toRotationVector(quat.fromMat3(mat3.fromRows(rows))).map((c) => (c * 180) / Math.PI);
    return Math.max(closeExcess([Math.hypot(...v)], [e]), closeExcess([v[0]!, v[1]!], [v[1]!, v[2]!]));
  });
  runCases(data.rotvecPipeline, ({ v, degrees, close }, e) => {
    const inRad = degrees ? v.map(radians) : v;
    const back = axisAngle.toRotationVector(rotvecToQuat(inRad)).map((c) => (degrees ? (c * 180) / Math.PI : c));
    return closeExcess(back, e, close.rtol, close.atol);
  });
});

describe('scipy: apply, align_vectors (one pair)', () => {
  runCases(data.apply, ({ rows, v, inverse, close }, e) => {
    const q = quat.fromMat3(mat3.fromRows(rows));
    return closeExcess(quat.rotate(inverse ? quat.conjugate(q) : q, v as unknown as Vec3), e, close.rtol, close.atol);
  });
  runCases(data.alignVectors, ({ a, b, close }, e) => {
    const q = quat.rotationBetween(b as unknown as Vec3, a as unknown as Vec3);
    const mapsBOntoA = closeExcess(quat.rotate(q, b as unknown as Vec3), a, close.rtol, close.atol);
    if (e)
      return Math.max(mapsBOntoA, closeExcess(mat3.toRows(mat3.fromQuat(q)).flat(), flat(e), close.rtol, close.atol));
    const exactlyOpposite = a.every((c, i) => c === -b[i]!);
    return exactlyOpposite
      ? Math.max(mapsBOntoA, closeExcess([axisAngle.fromQuat(q).angle], [Math.PI], 0, close.atol))
      : mapsBOntoA;
  });
});

describe('scipy: Slerp', () => {
  const keys = data.slerpKeys.map(fromQuat);
  const at = (t: number): Quat => {
    const i = Math.min(Math.floor(t), keys.length - 2);
    return wUp(quat.slerp(keys[i]!, keys[i + 1]!, t - i));
  };
  runCases(data.slerp, ({ check, close }) => {
    const c = (t1: number, t2: number) => quat.dot(at(t1), at(t2));
    const near = (x: number, y: number) => closeExcess([x], [y], close.rtol, close.atol);
    switch (check) {
      case 'key 0 at t = 0':
        return closeExcess(at(0), wUp(keys[0]!), close.rtol, close.atol);
      case 'key 1 at t = 1':
        return closeExcess(at(1), wUp(keys[1]!), close.rtol, close.atol);
      case 'key 2 at t = 2':
        return closeExcess(at(2), wUp(keys[2]!), close.rtol, close.atol);
      case 'constant speed on [0, 0.5]':
        return near(c(0, 0.25), c(0.25, 0.5));
      case 'constant speed on [1, 2]':
        return near(c(1, 1.5), c(1.5, 2));
      default:
        return near(c(0.5, 1), 2 * c(0, 0.25) ** 2 - 1);
    }
  });
});
