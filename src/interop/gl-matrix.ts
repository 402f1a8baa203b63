/**
 * The boundary with gl-matrix, the only code that knows its layout: arrays of 16 numbers in
 * column-major order (`out[4 * col + row]`), like WebGL uniforms.
 */
import { mat4 as glMat4 } from 'gl-matrix';
import { mat4, type Mat4 } from '../math';

export function mat4ToGl(m: Mat4): glMat4 {
  const out = glMat4.create();
  const columnMajor = mat4.toColumnMajor(m);
  for (let i = 0; i < 16; i++) out[i] = columnMajor[i]!;
  return out;
}

export function mat4FromGl(a: Readonly<glMat4>): Mat4 {
  return mat4.fromColumnMajor(a);
}
