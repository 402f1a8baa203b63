/** The small shared pieces of src/math: DEG, the cross-product matrix, the outer product, a weighted sum. */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { DEG, mat3, vec3, type Vec3 } from '../../src/math';
import { angle, maxDiff, property, unitVec3, vec3In } from './helpers';

describe('DEG', () => {
  it('is radians per degree: 180° is π, 90° a quarter turn', () => {
    expect(180 * DEG).toBe(Math.PI);
    expect(90 * DEG).toBe(THREE.MathUtils.degToRad(90));
    expect(Math.PI / DEG).toBe(180);
  });
});

describe('mat3.skew', () => {
  it('K v = n × v, against three.js Vector3.cross', () => {
    property(vec3In(10), vec3In(10), (n, v) => {
      const expected = new THREE.Vector3(...n).cross(new THREE.Vector3(...v));
      expect(maxDiff(mat3.transformVector(mat3.skew(n), v), expected.toArray())).toBeLessThanOrEqual(1e-12);
    });
  });
  it('is skew-symmetric: Kᵀ = −K', () => {
    property(vec3In(10), (n) => {
      expect(
        maxDiff(
          mat3.transpose(mat3.skew(n)),
          mat3.skew(n).map((x) => -x),
        ),
      ).toBe(0);
    });
  });
  it('for a unit n, K² = n nᵀ − I (the lecture summary’s K² is n nᵀ − I, not n nᵀ)', () => {
    property(unitVec3, (n) => {
      const K = mat3.skew(n);
      const expected = mat3.weightedSum([
        [1, mat3.outer(n)],
        [-1, mat3.identity()],
      ]);
      expect(maxDiff(mat3.multiply(K, K), expected)).toBeLessThanOrEqual(4e-15);
    });
  });
});

describe('mat3.outer', () => {
  it('(a bᵀ) v = a (b · v), against three.js', () => {
    property(vec3In(10), vec3In(10), vec3In(10), (a, b, v) => {
      const expected = new THREE.Vector3(...a).multiplyScalar(new THREE.Vector3(...b).dot(new THREE.Vector3(...v)));
      const got = mat3.transformVector(mat3.outer(a, b), v);
      expect(maxDiff(got, expected.toArray())).toBeLessThanOrEqual(
        1e-10 * (1 + vec3.length(expected.toArray() as Vec3)),
      );
    });
  });
  it('with one vector, n nᵀ is symmetric and projects on n: n nᵀ n = n for a unit n', () => {
    property(unitVec3, (n) => {
      const P = mat3.outer(n);
      expect(maxDiff(P, mat3.transpose(P))).toBe(0);
      expect(maxDiff(mat3.transformVector(P, n), n)).toBeLessThanOrEqual(4e-15);
    });
  });
});

describe('mat3.weightedSum', () => {
  it('Rodrigues’ formula as three weighted terms is three.js makeRotationAxis', () => {
    property(unitVec3, angle, (n, theta) => {
      const K = mat3.skew(n);
      const R = mat3.weightedSum([
        [1, mat3.identity()],
        [Math.sin(theta), K],
        [1 - Math.cos(theta), mat3.multiply(K, K)],
      ]);
      const oracle = new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(...n), theta);
      // three.js stores columns: the transpose's elements are the rows, one after the other
      const rowMajor = new THREE.Matrix3().setFromMatrix4(oracle).transpose().elements;
      expect(maxDiff(R, rowMajor)).toBeLessThanOrEqual(1e-14);
    });
  });
  it('of no term is the zero matrix', () => {
    expect([...mat3.weightedSum([])]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0]);
  });
});
