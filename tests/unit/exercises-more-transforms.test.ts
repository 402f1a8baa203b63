/**
 * The interpolation and transforms exercises beyond the contract's table: each answer against an
 * independent source (the lecture's closed form written out here, three.js, gl-matrix), their named
 * mistakes and singular cases, and their texts (the solution ends on the engine's answer).
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { mat4 as glMat4 } from './gl64';
import { check, generate, type Instance } from '../../src/exercises';
import { mat4FromGl } from '../../src/interop/gl-matrix';
import { mat4FromThree } from '../../src/interop/three';
import { mat3, quat, vec3, type Mat3, type Quat, type Vec3 } from '../../src/math';
import { MORE_TRANSFORMS_TEXTS as TEXTS } from '../../src/pages/exercises/texts/more-transforms';
import { tdeg, tmFlat, tt } from '../../src/pages/exercises/texts/format';
import { maxDiff } from './helpers';

const SEEDS = Array.from({ length: 200 }, (_, i) => i + 1);
const all = (id: string) => SEEDS.map((seed) => generate(id, seed));
const DEG = Math.PI / 180;
const m3 = (values: unknown): Mat3 => mat3.fromRows([0, 1, 2].map((r) => (values as number[]).slice(3 * r, 3 * r + 3)));
const threeMat4 = (values: readonly number[]) =>
  new THREE.Matrix4().set(
    ...(values as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ]),
  );
const verdict = (instance: Instance, answer: unknown) => check(instance, answer);

describe('shortest-path-angle', () => {
  const instances = all('shortest-path-angle');
  it('is 2 arccos |q1 · q2| in degrees, as three.js Quaternion.angleTo', () => {
    for (const { params, answer } of instances) {
      const [a, b] = [params.q1 as number[], params.q2 as number[]];
      const dot = a.reduce((s, x, i) => s + x * b[i]!, 0);
      expect(answer as number).toBeCloseTo((2 * Math.acos(Math.abs(dot))) / DEG, 9);
      expect(answer as number).toBeCloseTo(new THREE.Quaternion(...a).angleTo(new THREE.Quaternion(...b)) / DEG, 6);
    }
  });
  it('draws q1 · q2 < 0 about half the time, with one-decimal unit quaternions', () => {
    const negative = instances.filter(({ params }) => quat.dot(params.q1 as Quat, params.q2 as Quat) < 0).length;
    expect(negative).toBeGreaterThan(70);
    expect(negative).toBeLessThan(130);
    for (const { params } of instances) {
      for (const q of [params.q1, params.q2] as number[][]) {
        expect(quat.norm(q as unknown as Quat)).toBeCloseTo(1, 12);
        for (const x of q) expect(Math.abs(x * 10 - Math.round(x * 10))).toBeLessThan(1e-12);
      }
    }
  });
  it('names the long path (when q1 · q2 < 0) and radians', () => {
    const instance = instances.find(({ params }) => quat.dot(params.q1 as Quat, params.q2 as Quat) < 0)!;
    const [a, b] = [instance.params.q1 as number[], instance.params.q2 as number[]];
    const dot = a.reduce((s, x, i) => s + x * b[i]!, 0);
    expect(verdict(instance, (2 * Math.acos(dot)) / DEG)).toMatchObject({ correct: false, mistake: 'long-path' });
    expect(verdict(instance, 2 * Math.acos(-dot))).toMatchObject({ correct: false, mistake: 'degrees-radians' });
    expect(verdict(instance, Math.round((instance.answer as number) * 1e4) / 1e4).correct).toBe(true);
  });
});

describe('polar-decomposition', () => {
  const instances = all('polar-decomposition');
  /** The lecture's iteration, written out: R₀ = M, Rᵢ₊₁ = ½ (Rᵢ + (Rᵢ⁻¹)ᵀ). */
  const iterate = (M: THREE.Matrix3) => {
    let R = M.clone();
    for (let i = 0; i < 50; i++) {
      const invT = R.clone().invert().transpose();
      R = new THREE.Matrix3().fromArray(R.elements.map((x, k) => 0.5 * (x + invT.elements[k]!)));
    }
    return new THREE.Matrix3().copy(R).transpose().elements; // column-major → rows
  };
  it('is the limit of the lecture’s iteration, a rotation, with D = Rᵀ M symmetric positive definite of small integers', () => {
    for (const { params, answer } of instances) {
      const M = params.M as number[];
      expect(
        maxDiff(
          answer,
          iterate(
            new THREE.Matrix3().set(...(M as [number, number, number, number, number, number, number, number, number])),
          ),
        ),
      ).toBeLessThan(1e-9);
      const R = m3(answer);
      expect(mat3.isRotation(R, 1e-12)).toBe(true);
      const D = mat3.multiply(mat3.transpose(R), m3(M));
      expect(maxDiff([...D], [...D].map(Math.round))).toBeLessThan(1e-9);
      expect(maxDiff([...D], [...mat3.transpose(D)])).toBeLessThan(1e-9);
      expect(Math.min(...mat3.svd(D).sigma)).toBeGreaterThanOrEqual(0.5 - 1e-9);
      expect(mat3.determinant(D)).toBeGreaterThan(0);
      // M is typed exactly: entries of at most two decimals
      for (const x of M) expect(Math.abs(x * 100 - Math.round(x * 100))).toBeLessThan(1e-9);
    }
  });
  it('names Rᵀ; M itself and D are wrong, unnamed', () => {
    for (const instance of instances.slice(0, 40)) {
      const R = m3(instance.answer),
        M = m3(instance.params.M);
      expect(verdict(instance, [...mat3.transpose(R)])).toMatchObject({ correct: false, mistake: 'transposed' });
      for (const wrong of [M, mat3.multiply(mat3.transpose(R), M)]) {
        const v = verdict(instance, [...wrong]);
        expect(v).toMatchObject({ correct: false, message: expect.any(String) });
        expect(v).not.toHaveProperty('mistake');
        expect(v.score).toBeLessThan(1);
      }
    }
  });
});

describe('tr-vs-rt', () => {
  const instances = all('tr-vs-rt');
  it('is T R (rotate first) or R T (translate first), as three.js multiplies them, and moves a point that way', () => {
    for (const { params, answer } of instances) {
      const R4 = new THREE.Matrix4().setFromMatrix3(
        new THREE.Matrix3().set(
          ...(params.R as [number, number, number, number, number, number, number, number, number]),
        ),
      );
      const T = new THREE.Matrix4().makeTranslation(...(params.t as [number, number, number]));
      const first = params.order === 'rotate-first';
      expect(
        maxDiff(answer, [
          ...mat4FromThree(
            first ? new THREE.Matrix4().multiplyMatrices(T, R4) : new THREE.Matrix4().multiplyMatrices(R4, T),
          ),
        ]),
      ).toBeLessThan(1e-12);
      const p = new THREE.Vector3(1, -2, 0.5);
      const moved = first
        ? p
            .clone()
            .applyMatrix4(R4)
            .add(new THREE.Vector3(...(params.t as number[])))
        : p
            .clone()
            .add(new THREE.Vector3(...(params.t as number[])))
            .applyMatrix4(R4);
      expect(
        maxDiff(
          moved.toArray(),
          p
            .clone()
            .applyMatrix4(threeMat4(answer as number[]))
            .toArray(),
        ),
      ).toBeLessThan(1e-12);
    }
    expect(new Set(instances.map((i) => i.params.order))).toEqual(new Set(['rotate-first', 'translate-first']));
  });
  it('names the other order and the transposes', () => {
    for (const instance of instances.slice(0, 40)) {
      const { params } = instance;
      const R = m3(params.R),
        t = params.t as Vec3,
        Rt = mat3.transformVector(R, t);
      const other = [0, 1, 2]
        .flatMap((r) => [...mat3.toRows(R)[r]!, params.order === 'rotate-first' ? Rt[r]! : t[r]!])
        .concat([0, 0, 0, 1]);
      expect(verdict(instance, other)).toMatchObject({ correct: false, mistake: 'reversed-order' });
      const right = instance.answer as number[];
      expect(
        verdict(
          instance,
          right.map((_, k) => right[(k % 4) * 4 + Math.floor(k / 4)]!),
        ),
      ).toMatchObject({ correct: false, mistake: 'transposed' });
    }
  });
});

describe('camera-position', () => {
  const instances = all('camera-position');
  it('is −R t read from the View matrix: the eye gl-matrix’s lookAt was given, and the translation of its inverse', () => {
    for (const { params, answer } of instances) {
      const view = glMat4.lookAt(
        glMat4.create(),
        [...(params.eye as number[])],
        [...(params.target as number[])],
        [...(params.up as number[])],
      );
      const cam = mat4FromGl(glMat4.invert(glMat4.create(), view)!);
      expect(maxDiff(answer, [cam[3], cam[7], cam[11]])).toBeLessThan(1e-12);
      expect(maxDiff(answer, params.eye)).toBeLessThan(1e-12);
    }
  });
  it('passes when computed from the View matrix as the statement prints it (4 decimals)', () => {
    for (const instance of instances) {
      const view = glMat4.lookAt(
        glMat4.create(),
        [...(instance.params.eye as number[])],
        [...(instance.params.target as number[])],
        [...(instance.params.up as number[])],
      );
      const v = Array.from(view, (x) => Math.round(x * 1e4) / 1e4); // column-major: v[4c + r]
      const e = [0, 1, 2].map((i) => -[0, 1, 2].reduce((s, j) => s + v[4 * i + j]! * v[12 + j]!, 0)); // −R t, R = the block's transpose
      expect(verdict(instance, e).correct).toBe(true);
    }
  });
  it('names t, −t, −Rᵀ t and R t as the translation’s sign', () => {
    const named = new Set<string>();
    for (const instance of instances.slice(0, 40)) {
      const view = glMat4.lookAt(
        glMat4.create(),
        [...(instance.params.eye as number[])],
        [...(instance.params.target as number[])],
        [...(instance.params.up as number[])],
      );
      const t = [view[12]!, view[13]!, view[14]!],
        eye = instance.answer as number[];
      for (const wrong of [t, t.map((x) => -x), eye.map((x) => -x)]) {
        const v = verdict(instance, wrong);
        if (!v.correct) named.add(v.mistake ?? 'unnamed');
      }
    }
    expect([...named]).toEqual(['translation-sign']);
  });
});

describe('arcball-rotation', () => {
  const instances = all('arcball-rotation');
  /** The lecture's ArcBall, written out: ProjectionArcBall, normalized, then n = u1 × u2/‖u1 × u2‖, θ = arccos(u1 · u2). */
  const lecture = (p1: number[], p2: number[]) => {
    const project = ([x, y]: number[]) => {
      const d = Math.hypot(x!, y!);
      return new THREE.Vector3(x, y, d < 1 / Math.sqrt(2) ? Math.sqrt(1 - d * d) : 1 / (2 * d)).normalize();
    };
    const [u1, u2] = [project(p1), project(p2)];
    const n = new THREE.Vector3().crossVectors(u1, u2).normalize();
    const theta = Math.acos(u1.dot(u2));
    return {
      q: [...n.multiplyScalar(Math.sin(theta / 2)).toArray(), Math.cos(theta / 2)],
      three: new THREE.Quaternion().setFromUnitVectors(u1, u2).toArray(),
    };
  };
  it('is the rotation between the normalized projections (the lecture’s closed form; three.js setFromUnitVectors)', () => {
    for (const { params, answer } of instances) {
      const { q, three } = lecture(params.p1 as number[], params.p2 as number[]);
      expect(maxDiff(answer, q)).toBeLessThan(1e-9);
      expect(maxDiff(answer, three)).toBeLessThan(1e-9);
    }
  });
  it('names the passive drag, the axis not unit, and — only with a point between 1/√2 and 1 — the sphere alone', () => {
    const inBand = (p: number[]) => Math.hypot(p[0]!, p[1]!) > Math.SQRT1_2 && Math.hypot(p[0]!, p[1]!) < 1;
    const banded = instances.filter(({ params }) => inBand(params.p1 as number[]) || inBand(params.p2 as number[]));
    expect(banded.length).toBeGreaterThan(60);
    expect(banded.length).toBeLessThan(140);
    for (const instance of banded.slice(0, 30)) {
      const sphere = ([x, y]: number[]) => {
        const d = Math.hypot(x!, y!);
        return new THREE.Vector3(x, y, d < 1 ? Math.sqrt(1 - d * d) : 1 / (2 * d)).normalize();
      };
      const wrong = new THREE.Quaternion()
        .setFromUnitVectors(sphere(instance.params.p1 as number[]), sphere(instance.params.p2 as number[]))
        .toArray();
      expect(verdict(instance, wrong)).toMatchObject({ correct: false, mistake: 'sphere-only' });
    }
    for (const instance of instances.slice(0, 40)) {
      const q = instance.answer as Quat;
      expect(verdict(instance, [...quat.conjugate(q)])).toMatchObject({ correct: false, mistake: 'passive' });
      expect(
        verdict(
          instance,
          q.map((x) => 2 * x),
        ),
      ).toMatchObject({ correct: false, mistake: 'not-normalized' });
    }
    const { u1, u2, instance } = (() => {
      for (const i of instances) {
        const P = [i.params.p1, i.params.p2].map((p) => {
          const [x, y] = p as number[];
          const d = Math.hypot(x!, y!);
          return vec3.normalize([x!, y!, d < Math.SQRT1_2 ? Math.sqrt(1 - d * d) : 1 / (2 * d)]);
        });
        if (Math.abs(vec3.length(vec3.cross(P[0]!, P[1]!)) - 1) > 0.05) return { u1: P[0]!, u2: P[1]!, instance: i };
      }
      throw new Error('no drag whose u1 × u2 is far from unit');
    })();
    const theta = Math.acos(vec3.dot(u1, u2));
    expect(
      verdict(instance, [...vec3.scale(vec3.cross(u1, u2), Math.sin(theta / 2)), Math.cos(theta / 2)]),
    ).toMatchObject({ correct: false, mistake: 'not-normalized' });
  });
});

describe('transform-normal', () => {
  const instances = all('transform-normal');
  it('is three.js getNormalMatrix times n, normalized: orthogonal to every transformed tangent', () => {
    for (const { params, answer } of instances) {
      const M = params.M as number[],
        n = params.n as Vec3;
      const M4 = new THREE.Matrix4().setFromMatrix3(
        new THREE.Matrix3().set(...(M as [number, number, number, number, number, number, number, number, number])),
      );
      const expected = new THREE.Vector3(...n).applyMatrix3(new THREE.Matrix3().getNormalMatrix(M4)).normalize();
      expect(maxDiff(answer, expected.toArray())).toBeLessThan(1e-12);
      const t1 = vec3.normalize(vec3.cross(n, [0.3, 0.5, 0.7])),
        t2 = vec3.cross(n, t1);
      for (const t of [t1, t2])
        expect(Math.abs(vec3.dot(answer as Vec3, mat3.transformVector(m3(M), t)))).toBeLessThan(1e-12);
      expect(vec3.length(answer as Vec3)).toBeCloseTo(1, 12);
    }
  });
  it('names M n (normalized) as not the inverse transpose, and N n unnormalized', () => {
    for (const instance of instances.slice(0, 40)) {
      const M = m3(instance.params.M),
        n = instance.params.n as Vec3;
      expect(verdict(instance, [...vec3.normalize(mat3.transformVector(M, n))])).toMatchObject({
        correct: false,
        mistake: 'not-inverse-transpose',
      });
      const Nn = mat3.transformVector(mat3.transpose(mat3.invert(M)), n);
      if (Math.abs(vec3.length(Nn) - 1) > 0.01)
        expect(verdict(instance, [...Nn])).toMatchObject({ correct: false, mistake: 'not-normalized' });
    }
  });
});

describe('their texts', () => {
  const shown = (id: string, answer: unknown, lang: 'en' | 'fr') =>
    typeof answer === 'number'
      ? tdeg(answer, lang)
      : (answer as number[]).length >= 9
        ? tmFlat(answer as number[], lang)
        : tt(answer as number[], lang);
  it.each(Object.keys(TEXTS))(
    '%s: the solution’s last step shows the engine’s answer to 4 decimals; no hint shows it',
    (id) => {
      for (const { params, answer } of SEEDS.slice(0, 60).map((seed) => generate(id, seed))) {
        for (const lang of ['en', 'fr'] as const) {
          const steps = TEXTS[id]!.solution(params, lang);
          expect(steps.at(-1)).toContain(shown(id, answer, lang));
          for (const hint of TEXTS[id]!.hints(params, lang)) expect(hint).not.toContain(shown(id, answer, lang));
        }
      }
    },
  );
  it('statements carry the instance’s numbers, in each language’s way', () => {
    const { params } = generate('shortest-path-angle', 1);
    expect(TEXTS['shortest-path-angle']!.statement(params, 'en')).toContain(tt(params.q1 as number[], 'en'));
    expect(TEXTS['shortest-path-angle']!.statement(params, 'fr')).toContain(tt(params.q1 as number[], 'fr'));
    const camera = generate('camera-position', 1);
    expect(TEXTS['camera-position']!.statement(camera.params, 'fr')).toMatch(/\{,\}/); // a decimal comma
    expect(TEXTS['camera-position']!.statement(camera.params, 'en')).not.toContain(tt(camera.answer as number[], 'en')); // the eye is not given away
  });
});
