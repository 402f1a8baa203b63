/**
 * The math module: pure functions on readonly values, no DOM, no three.js, no gl-matrix.
 * Conventions (radians, column vectors, active rotations, [x, y, z, w], row-major, the 24 Euler
 * conventions) are written once in the conventions (this reference's front page) and tested there identity by identity.
 *
 * As a library (`npm run build:lib` gives `dist-lib/math.js` and its `.d.ts`):
 * ```js
 * import { quat } from './dist-lib/math.js';
 * const q = quat.multiply(quat.fromAxisAngle([0, 0, 1], Math.PI / 2), quat.fromAxisAngle([1, 0, 0], Math.PI / 2));
 * console.log(q); // ≈ [0.5, 0.5, 0.5, 0.5]: first 90° about x, then 90° about z
 * ```
 * That ES module needs a server or a bundler: a page opened from `file://` (a double-click, a notebook's exported
 * HTML) cannot import it. There, `dist-lib/math.iife.js` is the same module as a classic script, a global `rotations`:
 * ```html
 * <script src="dist-lib/math.iife.js"></script>
 * <script>
 *   const R = rotations.mat3.fromQuat(rotations.quat.fromAxisAngle([0, 0, 1], Math.PI / 2));
 * </script>
 * ```
 * Every error is a `RangeError` whose message says what was wrong and what is expected.
 * @module
 */
export { DEG } from './angles';
export * as vec3 from './vec3';
export * as quat from './quat';
export * as mat3 from './mat3';
export * as mat4 from './mat4';
export * as euler from './euler';
export * as axisAngle from './axisAngle';
export * as camera from './camera';
export * as arcball from './arcball';
export type * from './types';
// issue 25 (the S³ view): the stereographic projection of unit quaternions from −1
export * as s3 from './s3';
