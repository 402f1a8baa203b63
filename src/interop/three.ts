/**
 * The boundary with three.js, the only code that knows its layouts: `Matrix4.set(n11, n12, …)`
 * takes the entries row by row, while `Matrix4.elements` stores them column by column; `Euler`
 * takes its angles per axis (x, y, z) whatever its order, and its orders are intrinsic Tait-Bryan only.
 * `three` is a peer: this module imports it, never bundles it.
 * @module
 */
import * as THREE from 'three';
import { euler, mat4, type EulerConvention, type Mat3, type Mat4, type Quat, type Vec3 } from '../math';

/**
 * The same matrix as a three.js Matrix4: `set()` row by row, so `.elements` is `mat4.toColumnMajor(m)`.
 * @throws RangeError unless `m` is 16 finite numbers.
 */
export function mat4ToThree(m: Mat4): THREE.Matrix4 {
  // (the library's interop imports only the math module's public names: its checks are not one of them)
  if (
    !(Array.isArray(m) || ArrayBuffer.isView(m)) ||
    m.length !== 16 ||
    !Array.from(m as ArrayLike<unknown>).every((x) => typeof x === 'number' && Number.isFinite(x))
  ) {
    throw new RangeError(
      `A 4×4 matrix is 16 finite numbers, row by row: got ${Array.isArray(m) ? `${m.length} values` : typeof m}.`,
    );
  }
  const r = m;
  return new THREE.Matrix4().set(
    r[0]!,
    r[1]!,
    r[2]!,
    r[3]!,
    r[4]!,
    r[5]!,
    r[6]!,
    r[7]!,
    r[8]!,
    r[9]!,
    r[10]!,
    r[11]!,
    r[12]!,
    r[13]!,
    r[14]!,
    r[15]!,
  );
}

/**
 * A three.js Matrix4 as a Mat4: its column-major `.elements` read back into rows.
 * @throws RangeError when an entry is not finite.
 */
export function mat4FromThree(m: THREE.Matrix4): Mat4 {
  return mat4.fromColumnMajor(m.elements);
}

/** A rotation (or any 3×3 linear map) as a three.js Matrix4 with no translation, e.g. for `Object3D.matrix`. */
export function mat3ToThreeMatrix4(m: Mat3): THREE.Matrix4 {
  return mat4ToThree(mat4.fromMat3(m));
}

/** The same quaternion as a three.js Quaternion: `[x, y, z, w]` in both, no reordering. */
export function quatToThree(q: Quat): THREE.Quaternion {
  return new THREE.Quaternion(q[0], q[1], q[2], q[3]);
}

/** A three.js Quaternion as `[x, y, z, w]`. */
export function quatFromThree(q: THREE.Quaternion): Quat {
  return [q.x, q.y, q.z, q.w];
}

/** `[x, y, z]` as a three.js Vector3. */
export function vec3ToThree(v: Vec3): THREE.Vector3 {
  return new THREE.Vector3(v[0], v[1], v[2]);
}

/**
 * The three.js order equal to a convention, or why there is none: three.js orders are intrinsic
 * Tait-Bryan (`'XYZ'` is our `'XYZ'`); an extrinsic convention is its reversed intrinsic twin
 * (`'xyz'` = `'ZYX'` with the angles reversed); proper Euler conventions have no three.js order.
 */
export function threeOrderOf(convention: EulerConvention): { order: THREE.EulerOrder; reversed: boolean } | null {
  const info = euler.conventionInfo(convention);
  if (info.properEuler) return null;
  const upper = convention.toUpperCase();
  const order = (info.intrinsic ? upper : [...upper].reverse().join('')) as THREE.EulerOrder;
  return { order, reversed: !info.intrinsic };
}

/**
 * A three.js Euler equal to our angles in an intrinsic or extrinsic Tait-Bryan convention.
 * @throws RangeError for a proper Euler convention, which three.js cannot express.
 */
export function eulerToThree(angles: Vec3, convention: EulerConvention): THREE.Euler {
  const twin = threeOrderOf(convention);
  if (!twin) {
    throw new RangeError(
      `three.js has no Euler order for the proper Euler convention '${convention}' (first axis = last axis): ` +
        'use a quaternion, or a Tait-Bryan convention (XYZ, XZY, YXZ, YZX, ZXY, ZYX).',
    );
  }
  const inOrder = twin.reversed ? [angles[2], angles[1], angles[0]] : [...angles];
  const perAxis: [number, number, number] = [0, 0, 0];
  [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
  return new THREE.Euler(perAxis[0], perAxis[1], perAxis[2], twin.order);
}
