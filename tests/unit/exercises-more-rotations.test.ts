/**
 * The rotation exercises beyond the contract (src/exercises/more-rotations.ts): each answer against
 * an independent source (the lecture's closed forms written out here, three.js, gl-matrix), the
 * singular cases named (gimbal lock in all 24 conventions, non-unit quaternions, q1 · q2 < 0), and
 * the texts' last step showing the engine's answer.
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { quat as glQuat } from './gl64';
import { check, generate, type Instance } from '../../src/exercises';
import { message } from '../../src/exercises/messages';
import { euler, quat, vec3, type EulerConvention, type Quat, type Vec3 } from '../../src/math';
import { MORE_ROTATIONS } from '../../src/exercises/more-rotations';
import { MORE_ROTATIONS_TEXTS } from '../../src/pages/exercises/texts/more-rotations';
import { tdeg, tmFlat, tt } from '../../src/pages/exercises/texts/format';

const SEEDS = Array.from({ length: 200 }, (_, i) => i + 1);
const DEG = Math.PI / 180;
const all = (id: string) => SEEDS.map((seed) => generate(id, seed));
const maxDiff = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));
const definition = (id: string) => MORE_ROTATIONS.find((d) => d.id === id)!;

// ---- the lecture's closed forms, written out here (active rotations, row-major) ----
type M = number[][];
const mul = (a: M, b: M): M => a.map((row) => b[0]!.map((_, j) => row.reduce((s, x, k) => s + x * b[k]![j]!, 0)));
const flat = (m: M) => m.flat();
const ELEMENTARY: Record<string, (a: number) => M> = {
  x: (a) => [
    [1, 0, 0],
    [0, Math.cos(a), -Math.sin(a)],
    [0, Math.sin(a), Math.cos(a)],
  ],
  y: (a) => [
    [Math.cos(a), 0, Math.sin(a)],
    [0, 1, 0],
    [-Math.sin(a), 0, Math.cos(a)],
  ],
  z: (a) => [
    [Math.cos(a), -Math.sin(a), 0],
    [Math.sin(a), Math.cos(a), 0],
    [0, 0, 1],
  ],
};
/** Upper case: R = R1(a0) R2(a1) R3(a2); lower case: R = R3(a2) R2(a1) R1(a0). */
function eulerMatrix(conv: string, anglesDeg: readonly number[]): number[] {
  const fs = [...conv.toLowerCase()].map((l, i) => ELEMENTARY[l]!(anglesDeg[i]! * DEG));
  const ordered = conv === conv.toUpperCase() ? fs : fs.reverse();
  return flat(ordered.reduce(mul));
}
/** The slide's full matrix R(n, θ). */
function rodriguesMatrix([x, y, z]: readonly number[], theta: number): number[] {
  const c = Math.cos(theta),
    s = Math.sin(theta),
    k = 1 - c;
  return [
    c + x! * x! * k,
    x! * y! * k - z! * s,
    x! * z! * k + y! * s,
    x! * y! * k + z! * s,
    c + y! * y! * k,
    y! * z! * k - x! * s,
    x! * z! * k - y! * s,
    y! * z! * k + x! * s,
    c + z! * z! * k,
  ];
}
/** The lecture's matrix of a unit quaternion (x, y, z, w). */
function quatMatrix([x, y, z, w]: readonly number[]): number[] {
  return [
    1 - 2 * (y! * y! + z! * z!),
    2 * (x! * y! - w! * z!),
    2 * (x! * z! + w! * y!),
    2 * (x! * y! + w! * z!),
    1 - 2 * (x! * x! + z! * z!),
    2 * (y! * z! - w! * x!),
    2 * (x! * z! - w! * y!),
    2 * (y! * z! + w! * x!),
    1 - 2 * (x! * x! + y! * y!),
  ];
}
const threeRows = (m: THREE.Matrix4) => {
  const e = m.elements;
  return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
};
const skew = ([x, y, z]: readonly number[]): M => [
  [0, -z!, y!],
  [z!, 0, -x!],
  [-y!, x!, 0],
];
const sum = (terms: readonly (readonly [number, M])[]) =>
  flat([0, 1, 2].map((i) => [0, 1, 2].map((j) => terms.reduce((s, [w, m]) => s + w * m[i]![j]!, 0))));
const I: M = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** Every listed mistake named at least once over the seeds (the generic test checks they are named right). */
function namedOver(instances: readonly Instance[], mistake: string): number {
  const d = definition(instances[0]!.id);
  return instances.filter((i) =>
    d.mistakes(i.params).some(([m, wrong]) => m === mistake && check(i, wrong).mistake === mistake),
  ).length;
}

describe('euler-to-matrix', () => {
  const instances = all('euler-to-matrix');
  it('draws from all 24 conventions, whole degrees, the middle angle away from the lock', () => {
    expect(new Set(instances.map((i) => i.params.conv))).toEqual(new Set(euler.CONVENTIONS));
    for (const i of instances) {
      const a = i.params.anglesDeg as Vec3;
      expect(a.every(Number.isInteger)).toBe(true);
      expect(
        euler.distanceToGimbalLock(a.map((x) => x * DEG) as unknown as Vec3, i.params.conv as EulerConvention),
      ).toBeGreaterThan(10 * DEG);
    }
  });
  it('is the product of the active elementary matrices in the convention’s order (and three.js for intrinsic Tait-Bryan)', () => {
    for (const i of instances) {
      const conv = i.params.conv as string,
        a = i.params.anglesDeg as number[];
      expect(maxDiff(i.answer as number[], eulerMatrix(conv, a))).toBeLessThan(1e-12);
      if (conv === conv.toUpperCase() && new Set(conv).size === 3) {
        const perAxis = [0, 1, 2].map((axis) => a[conv.indexOf('XYZ'[axis]!)]! * DEG); // three.js takes the angles by axis, not in the order's sequence
        const three = new THREE.Matrix4().makeRotationFromEuler(
          new THREE.Euler(perAxis[0], perAxis[1], perAxis[2], conv as THREE.EulerOrder),
        );
        expect(maxDiff(i.answer as number[], threeRows(three))).toBeLessThan(1e-12);
      }
    }
  });
  it('names the factors reversed (intrinsic read as extrinsic), the transpose and degrees taken as radians', () => {
    const i = instances.find((x) => x.params.conv === 'XYZ')!;
    const a = i.params.anglesDeg as number[];
    expect(check(i, eulerMatrix('xyz', a)).mistake).toBe('reversed-order');
    const R = i.answer as number[];
    expect(
      check(
        i,
        [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => R[k]!),
      ).mistake,
    ).toBe('passive');
    expect(
      check(
        i,
        eulerMatrix(
          'XYZ',
          a.map((x) => x / DEG),
        ),
      ).mistake,
    ).toBe('degrees-radians');
    for (const m of ['reversed-order', 'passive', 'degrees-radians'])
      expect(namedOver(instances, m)).toBeGreaterThan(150);
  });
});

describe('matrix-to-euler-at-lock', () => {
  const instances = all('matrix-to-euler-at-lock');
  const split = (i: Instance, deltaDeg: number, sign: number) => {
    const [phi, beta] = i.answer as number[],
      s = euler.lockedCombination([0, beta! * DEG, 0], i.params.conv as EulerConvention)!;
    return [phi! - sign * s * deltaDeg, beta!, deltaDeg];
  };
  it('every R is at the lock: Tait-Bryan β = ±90°, proper Euler β = 0° or 180°, all 24 conventions, each lock value', () => {
    const seen = new Set<string>();
    for (const i of instances) {
      const conv = i.params.conv as EulerConvention,
        [, beta] = i.answer as number[];
      expect(euler.conventionInfo(conv).properEuler ? [0, 180] : [-90, 90]).toContainEqual(Math.round(beta!));
      expect(euler.isGimbalLock((i.answer as number[]).map((x) => x * DEG) as unknown as Vec3, conv, 1e-9)).toBe(true);
      expect(maxDiff(eulerMatrix(conv, i.answer as number[]), i.params.R as number[])).toBeLessThan(1e-12);
      seen.add(`${conv} ${Math.round(beta!)}`);
    }
    expect(new Set(instances.map((i) => i.params.conv))).toEqual(new Set(euler.CONVENTIONS));
    expect(seen.size).toBeGreaterThan(40); // of the 48 (convention, lock) pairs
  });
  it('every split of α ± γ gives R and passes; the split with the wrong sign does not', () => {
    for (const i of instances) {
      for (const delta of [-150, -45, 10, 33, 90, 170]) {
        expect(maxDiff(eulerMatrix(i.params.conv as string, split(i, delta, 1)), i.params.R as number[])).toBeLessThan(
          1e-12,
        );
        expect(check(i, split(i, delta, 1)).correct).toBe(true);
        expect(check(i, split(i, delta, -1)).correct).toBe(false);
      }
      const [phi, beta] = i.answer as number[];
      expect(check(i, [phi! + 360, beta!, -720]).correct).toBe(true);
    }
  });
  it('the lecture’s example: R_x(α) R_y(π/2) R_z(γ) depends on α + γ only, and its answer is that sum', () => {
    const phi = 50 * DEG;
    const R = [0, 0, 1, Math.sin(phi), Math.cos(phi), 0, -Math.cos(phi), Math.sin(phi), 0]; // the slide's last matrix
    const answer = definition('matrix-to-euler-at-lock').answer({ conv: 'XYZ', R }) as number[];
    expect(maxDiff(answer, [50, 90, 0])).toBeLessThan(1e-9);
    const instance: Instance = { id: 'matrix-to-euler-at-lock', seed: 0, params: { conv: 'XYZ', R }, answer };
    for (const [a, g] of [
      [20, 30],
      [-100, 150],
      [0, 50],
    ])
      expect(check(instance, [a, 90, g]).correct).toBe(true);
    expect(check(instance, [20, 90, -30]).correct).toBe(false);
  });
  it('names the inverse rotation, the reversed convention and radians', () => {
    for (const m of ['passive', 'reversed-order', 'degrees-radians'])
      expect(namedOver(instances, m)).toBeGreaterThan(80);
  });
});

describe('axis-angle-to-matrix', () => {
  const instances = all('axis-angle-to-matrix');
  it('is the slide’s full matrix R(n, θ), and three.js makeRotationAxis', () => {
    for (const i of instances) {
      const n = i.params.axis as number[],
        theta = (i.params.angleDeg as number) * DEG;
      expect(Math.abs(Math.hypot(...n) - 1)).toBeLessThan(1e-12);
      expect(maxDiff(i.answer as number[], rodriguesMatrix(n, theta))).toBeLessThan(1e-12);
      expect(
        maxDiff(
          i.answer as number[],
          threeRows(new THREE.Matrix4().makeRotationAxis(new THREE.Vector3(n[0], n[1], n[2]), theta)),
        ),
      ).toBeLessThan(1e-12);
    }
  });
  it('the slide’s summary with K² for n nᵀ is named slide-k-squared; I + sin θ K + (1 − cos θ) K² passes', () => {
    for (const i of instances) {
      const n = i.params.axis as number[],
        theta = (i.params.angleDeg as number) * DEG,
        K = skew(n),
        K2 = mul(K, K);
      const slide = sum([
        [Math.cos(theta), I],
        [Math.sin(theta), K],
        [1 - Math.cos(theta), K2],
      ]);
      expect(check(i, slide)).toMatchObject({ correct: false, mistake: 'slide-k-squared' });
      expect(check(i, slide, 'fr').message).toMatch(/K² = n nᵀ − I, et non n nᵀ/);
      expect(
        check(
          i,
          sum([
            [1, I],
            [Math.sin(theta), K],
            [1 - Math.cos(theta), K2],
          ]),
        ).correct,
      ).toBe(true);
    }
    expect(message('slide-k-squared', 'en')).toMatch(/^K² = n nᵀ − I, not n nᵀ: .*slide/);
  });
  it('names the transpose (the passive form) and degrees taken as radians', () => {
    for (const m of ['transposed', 'degrees-radians']) expect(namedOver(instances, m)).toBeGreaterThan(150);
  });
});

describe('quat-rotate-vector', () => {
  const instances = all('quat-rotate-vector');
  const unit = (i: Instance) => Math.abs(quat.norm(i.params.q as unknown as Quat) - 1) < 1e-12;
  it('is three.js applyQuaternion and the lecture’s (w² − s·s) v + 2 (s·v) s + 2w s × v, with q/‖q‖', () => {
    for (const i of instances) {
      const q = i.params.q as number[],
        v = i.params.v as Vec3,
        nq = Math.hypot(...q);
      const [x, y, z, w] = q.map((c) => c / nq) as [number, number, number, number];
      const three = new THREE.Vector3(...v).applyQuaternion(new THREE.Quaternion(x, y, z, w));
      expect(maxDiff(i.answer as number[], [three.x, three.y, three.z])).toBeLessThan(1e-12);
      const s: Vec3 = [x, y, z];
      const lecture = vec3.add(
        vec3.add(vec3.scale(v, w * w - vec3.dot(s, s)), vec3.scale(s, 2 * vec3.dot(s, v))),
        vec3.scale(vec3.cross(s, v), 2 * w),
      );
      expect(maxDiff(i.answer as number[], lecture)).toBeLessThan(1e-12);
    }
  });
  it('a non-unit q now and then (small integers): q v q* with q itself is named not-normalized; q* v q is passive', () => {
    const raw = instances.filter((i) => !unit(i));
    expect(raw.length).toBeGreaterThan(30);
    expect(instances.length - raw.length).toBeGreaterThan(100);
    for (const i of raw) {
      const q = i.params.q as number[];
      expect(q.every(Number.isInteger)).toBe(true);
      const qvq = quat.multiply(
        quat.multiply(q as unknown as Quat, [...(i.params.v as Vec3), 0]),
        quat.conjugate(q as unknown as Quat),
      );
      expect(Math.abs(qvq[3])).toBeLessThan(1e-12);
      expect(check(i, qvq.slice(0, 3))).toMatchObject({ correct: false, mistake: 'not-normalized' });
    }
    expect(namedOver(instances, 'passive')).toBeGreaterThan(150);
  });
});

describe('quat-to-matrix', () => {
  const instances = all('quat-to-matrix');
  it('is the lecture’s matrix and three.js makeRotationFromQuaternion; its transpose is named', () => {
    for (const i of instances) {
      const q = i.params.q as number[];
      expect(maxDiff(i.answer as number[], quatMatrix(q))).toBeLessThan(1e-12);
      expect(
        maxDiff(
          i.answer as number[],
          threeRows(new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(q[0], q[1], q[2], q[3]))),
        ),
      ).toBeLessThan(1e-12);
      expect(check(i, quatMatrix([-q[0]!, -q[1]!, -q[2]!, q[3]!])).mistake).toBe('transposed');
    }
  });
});

describe('nlerp', () => {
  const instances = all('nlerp');
  /** gl-matrix's lerp (no sign rule), after the lecture's `if dot(q1, q2) < 0: q2 = −q2`, normalized. */
  const gl = (q1: number[], q2: number[], t: number, shortest = true) => {
    const b = shortest && glQuat.dot(q1 as never, q2 as never) < 0 ? q2.map((x) => -x) : q2;
    const out = glQuat.create();
    glQuat.normalize(out, glQuat.lerp(glQuat.create(), q1 as never, b as never, t));
    return [...out];
  };
  it('is the normalized LERP after the lecture’s sign rule (gl-matrix as oracle), with q1 · q2 of both signs', () => {
    for (const i of instances) {
      const { q1, q2, t } = i.params as { q1: number[]; q2: number[]; t: number };
      expect(maxDiff(i.answer as number[], gl(q1, q2, t))).toBeLessThan(1e-12);
    }
    expect(instances.filter((i) => quat.dot(i.params.q1 as Quat, i.params.q2 as Quat) < 0).length).toBeGreaterThan(50);
    expect(instances.filter((i) => quat.dot(i.params.q1 as Quat, i.params.q2 as Quat) > 0).length).toBeGreaterThan(50);
  });
  it('names the long way (the sign rule forgotten when q1 · q2 < 0), the raw LERP, and t ↔ 1 − t', () => {
    for (const i of instances.filter((x) => quat.dot(x.params.q1 as Quat, x.params.q2 as Quat) < 0)) {
      const { q1, q2, t } = i.params as { q1: number[]; q2: number[]; t: number };
      expect(check(i, gl(q1, q2, t, false)).mistake).toBe('long-path');
      const raw = q1.map((x, k) => (1 - t) * x - t * q2[k]!);
      expect(check(i, raw).mistake).toBe('not-normalized');
      expect(check(i, gl(q1, q2, 1 - t)).mistake).toBe('swapped-t');
    }
  });
});

describe('the texts', () => {
  /** The answer as the solution's last step writes it (4 decimals). */
  const shown = (id: string, answer: number[], lang: 'en' | 'fr') => {
    const kind = definition(id).kind;
    if (kind === 'mat3') return tmFlat(answer, lang);
    if (kind === 'euler') return `(${answer.map((x) => tdeg(x, lang)).join(lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;
    return tt(answer, lang);
  };
  it.each(MORE_ROTATIONS.map((d) => d.id))(
    '%s: the solution’s last step shows the engine’s answer to 4 decimals',
    (id) => {
      const text = MORE_ROTATIONS_TEXTS[id]!;
      for (const seed of SEEDS.slice(0, 60)) {
        const instance = generate(id, seed);
        for (const lang of ['en', 'fr'] as const) {
          const steps = text.solution(instance.params, lang);
          expect(steps.at(-1)).toContain(shown(id, instance.answer as number[], lang));
        }
      }
    },
  );
  it('the gimbal-lock statement says the solution is not unique and asks for one; its solution finds β and φ in all 48 cases', () => {
    const text = MORE_ROTATIONS_TEXTS['matrix-to-euler-at-lock']!;
    for (const conv of euler.CONVENTIONS) {
      for (const beta of euler.conventionInfo(conv).properEuler ? [0, 180] : [-90, 90]) {
        const params = { conv, R: eulerMatrix(conv, [37, beta, -112]) };
        expect(text.statement(params, 'en')).toMatch(/not unique.*any one/);
        expect(text.statement(params, 'fr')).toMatch(/n’est pas unique.*Donnez-en un/);
        const steps = text.solution(params, 'en');
        expect(steps[0]).toContain(`\\beta = ${tdeg(beta, 'en')}`);
        expect(steps[1]).not.toContain('undefined');
        expect(steps[1]).not.toContain('NaN');
      }
    }
  });
});
