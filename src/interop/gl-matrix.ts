/**
 * The boundary with gl-matrix, the only code that knows its layout: arrays of 16 numbers in
 * column-major order (`out[4 * col + row]`), like WebGL uniforms. `gl-matrix` is a peer: this module
 * imports it, never bundles it.
 * @module
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { mat4, type Mat4 } from '../math';

/**
 * A gl-matrix `mat4` (its own array type, Float32Array unless set otherwise) of m: `out[4 * col + row] = m[row][col]`.
 */
export function mat4ToGl(m: Mat4): glMat4 {
  const out = glMat4.create();
  const columnMajor = mat4.toColumnMajor(m);
  for (let i = 0; i < 16; i++) out[i] = columnMajor[i]!;
  return out;
}

/**
 * A gl-matrix `mat4` (column-major) as a Mat4, read back into rows.
 * @throws RangeError unless it has 16 finite numbers.
 */
export function mat4FromGl(a: Readonly<glMat4>): Mat4 {
  return mat4.fromColumnMajor(a);
}
