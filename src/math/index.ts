/**
 * The math module: pure functions on readonly values, no DOM, no three.js, no gl-matrix.
 * Conventions (radians, column vectors, active rotations, [x, y, z, w], row-major, the 24 Euler
 * conventions) are written once in ./conventions.md and tested there identity by identity.
 */
export * as vec3 from './vec3';
export * as quat from './quat';
export * as mat3 from './mat3';
export * as mat4 from './mat4';
export * as euler from './euler';
export * as axisAngle from './axisAngle';
export * as camera from './camera';
export * as arcball from './arcball';
export type * from './types';
