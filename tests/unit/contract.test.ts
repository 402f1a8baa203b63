/** Every name of math-api.md, exported from src/math/index.ts (tests outside the project call them so). */
import { expect, it } from 'vitest';
import * as math from '../../src/math';
import * as three from '../../src/interop/three';
import * as gl from '../../src/interop/gl-matrix';

const CONTRACT: Record<string, string[]> = {
  vec3: ['add', 'sub', 'scale', 'dot', 'cross', 'length', 'normalize', 'lerp'],
  quat: [
    'identity',
    'multiply',
    'conjugate',
    'norm',
    'dot',
    'normalize',
    'rotate',
    'fromAxisAngle',
    'fromMat3',
    'fromEuler',
    'rotationBetween',
    'nlerp',
    'slerp',
  ],
  mat3: [
    'fromRows',
    'toRows',
    'identity',
    'multiply',
    'transpose',
    'determinant',
    'invert',
    'transformVector',
    'fromQuat',
    'fromAxisAngle',
    'fromEuler',
    'isRotation',
    'lerp',
    'polar',
    'normalMatrix',
    'cofactor',
  ],
  mat4: [
    'fromRows',
    'toRows',
    'identity',
    'multiply',
    'invert',
    'transformPoint',
    'transformDirection',
    'fromTranslation',
    'fromMat3',
    'compose',
    'toColumnMajor',
    'fromColumnMajor',
    'interpolateAffine',
  ],
  euler: ['fromMat3', 'fromQuat', 'isGimbalLock', 'lerp', 'parseConvention'],
  axisAngle: ['fromQuat', 'fromMat3', 'rotate', 'between'],
  camera: ['lookAt', 'frame', 'spherical'],
  arcball: ['project', 'rotation', 'shoemake'],
};

it.each(Object.entries(CONTRACT))('%s has every function of the contract', (namespace, names) => {
  const ns = (math as unknown as Record<string, Record<string, unknown>>)[namespace];
  for (const name of names) expect(typeof ns?.[name], `${namespace}.${name}`).toBe('function');
});

it('interop has the contract names', () => {
  for (const name of ['mat4ToThree', 'mat4FromThree', 'quatToThree', 'quatFromThree', 'eulerToThree'])
    expect(typeof (three as Record<string, unknown>)[name]).toBe('function');
  for (const name of ['mat4ToGl', 'mat4FromGl']) expect(typeof (gl as Record<string, unknown>)[name]).toBe('function');
});

it('documented defaults: shortestPath = true, isRotation tolerance 1e-9, angle 0 gives axis x', () => {
  const a: math.Quat = [0, 0, 0, 1],
    b: math.Quat = [0, 0, -Math.SQRT1_2, -Math.SQRT1_2];
  expect(math.quat.slerp(a, b, 0.5)).toEqual(math.quat.slerp(a, b, 0.5, true));
  expect(
    math.mat3.isRotation(
      math.mat3.fromRows([
        [1 + 1e-8, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ),
  ).toBe(false);
  expect(math.axisAngle.fromQuat([0, 0, 0, 1])).toEqual({ axis: [1, 0, 0], angle: 0 });
});
