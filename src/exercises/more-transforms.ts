/**
 * The exercises of the lecture's interpolation and transforms sections beyond the contract's table:
 * the shortest path's angle, the polar decomposition, TR against RT, the camera's position read
 * from its View matrix, the ArcBall's rotation for a drag, a normal after a model matrix.
 * The computations a worked solution shows step by step are exported, so that the texts show the
 * engine's own numbers.
 */
import { arcball, camera, DEG, mat3, mat4, quat, vec3, type Mat3, type Quat, type Vec2, type Vec3 } from '../math';
import {
  affine,
  AXES,
  chunk,
  exactRotation,
  isOrthogonalUpToScale,
  nonZeroVec,
  rationalQuat,
  rows,
  smallVec,
  transpose4,
  type Definition,
  type Params,
} from './catalog';
import type { Random } from './random';

export const matrixOf = (values: unknown): Mat3 => mat3.fromRows(chunk(values as number[], 3));

// ---- shortest-path-angle ----

/** q1 · q2 and the angles it gives, in degrees: θ = 2 arccos |q1 · q2| the short way, 360° − θ the long way. */
export function shortestPath(p: Params): { dot: number; angleDeg: number; longDeg: number } {
  const q1 = p.q1 as Quat,
    q2 = p.q2 as Quat;
  const dot = quat.dot(q1, q2),
    angleDeg = quat.angleBetween(q1, q2) / DEG;
  return { dot, angleDeg, longDeg: 360 - angleDeg };
}

// ---- polar-decomposition ----

/** A symmetric positive definite D with small integer entries, eigenvalues at least ½, not diagonal. */
function smallSpd(r: Random): Mat3 {
  for (;;) {
    const [a, b, c] = [r.int(1, 4), r.int(1, 4), r.int(1, 4)];
    const [u, v, w] = [r.int(-1, 1), r.int(-1, 1), r.int(-1, 1)];
    if (u === 0 && v === 0 && w === 0) continue;
    const D = mat3.fromRows([
      [a, u, v],
      [u, b, w],
      [v, w, c],
    ]);
    const minor2 = a * b - u * u;
    // Sylvester: positive leading minors; then the smallest eigenvalue (its smallest singular value) ≥ ½
    if (minor2 > 0 && mat3.determinant(D) > 0 && Math.min(...mat3.svd(D).sigma) >= 0.5) return D;
  }
}

// ---- tr-vs-rt ----

export type Order = 'rotate-first' | 'translate-first';

/** "First rotate, then translate" is T R = [R, t]; "first translate, then rotate" is R T = [R, R t]. */
export function orderProducts(p: Params): { TR: number[]; RT: number[]; Rt: Vec3 } {
  const R = matrixOf(p.R),
    t = p.t as Vec3;
  const Rt = mat3.transformVector(R, t);
  return { TR: affine(R, t), RT: affine(R, Rt), Rt };
}

// ---- camera-position ----

/** The View matrix's blocks: View = [Rᵀ, t; 0 1], R = the block's transpose, and e = −R t. */
export function cameraFromView(p: Params): { view: number[]; R: Mat3; t: Vec3; Rt: Vec3; eye: Vec3 } {
  const V = camera.lookAt(p.eye as Vec3, p.target as Vec3, p.up as Vec3);
  const R = mat3.transpose(mat4.linearPart(V));
  const t = mat4.translationPart(V);
  const Rt = mat3.transformVector(R, t);
  return { view: rows(V), R, t, Rt, eye: vec3.scale(Rt, -1) };
}

// ---- arcball-rotation ----

/** The lecture's ArcBall, one step at a time: the projections, normalized, then the rotation between them. */
export function arcballSteps(
  p1: Vec2,
  p2: Vec2,
): { d: [number, number]; P: [Vec3, Vec3]; u: [Vec3, Vec3]; cos: number; axis: Vec3; angleDeg: number; q: Quat } {
  const P: [Vec3, Vec3] = [arcball.project(p1), arcball.project(p2)];
  const u: [Vec3, Vec3] = [vec3.normalize(P[0]), vec3.normalize(P[1])];
  const q = arcball.rotation(p1, p2);
  const cross = vec3.cross(u[0], u[1]);
  const cos = vec3.dot(u[0], u[1]);
  return {
    d: [Math.hypot(...p1), Math.hypot(...p2)],
    P,
    u,
    cos,
    axis: vec3.normalize(cross),
    angleDeg: Math.atan2(vec3.length(cross), cos) / DEG,
    q,
  };
}

/**
 * Points with one-decimal coordinates up to 1.2 from the centre, none within 0.05 of d = 1/√2 (where both branches
 * meet).
 */
const SCREEN_POINTS: readonly Vec2[] = Array.from({ length: 19 * 19 }, (_, k): Vec2 => [
  ((k % 19) - 9) / 10 + 0,
  (Math.floor(k / 19) - 9) / 10 + 0,
]).filter((p) => Math.hypot(...p) <= 1.2 && Math.abs(Math.hypot(...p) - Math.SQRT1_2) >= 0.05);
/** The band where the sphere still exists but the lecture already takes the hyperbola: the sphere-only mistake. */
const inBand = (p: Vec2) => Math.hypot(...p) > Math.SQRT1_2 && Math.hypot(...p) < 1;
const BAND_POINTS = SCREEN_POINTS.filter(inBand);
const OTHER_POINTS = SCREEN_POINTS.filter((p) => !inBand(p));

/** The projection on the sphere alone while it exists (d < 1), the hyperbola past it. */
function sphereOnly(p: Vec2): Vec3 {
  const d = Math.hypot(...p);
  return d < 1 ? [p[0], p[1], Math.sqrt(1 - d * d)] : arcball.project(p);
}

// ---- transform-normal ----

/** n′ = N n / ‖N n‖ with N = (M⁻¹)ᵀ, and the unnormalized N n. */
export function transformedNormal(p: Params): { N: Mat3; Nn: Vec3; n: Vec3 } {
  const N = mat3.normalMatrix(mat4.fromMat3(matrixOf(p.M)));
  const Nn = mat3.transformVector(N, p.n as Vec3);
  return { N, Nn, n: vec3.normalize(Nn) };
}

const angleBetweenDirections = (a: Vec3, b: Vec3) =>
  Math.acos(Math.max(-1, Math.min(1, vec3.dot(vec3.normalize(a), vec3.normalize(b)))));

export const MORE_TRANSFORMS: readonly Definition[] = [
  {
    id: 'shortest-path-angle',
    kind: 'number',
    angle: true,
    make: (r) => {
      const negative = r.next() < 0.5; // q1 · q2 < 0 about half the time: the case the lecture warns about
      for (;;) {
        const q1 = rationalQuat(r),
          q2 = rationalQuat(r),
          dot = quat.dot(q1, q2);
        // both paths differ (dot away from 0) and the rotations are not the same one
        if (Math.abs(dot) >= 0.1 && Math.abs(dot) <= 0.95)
          return { q1: [...q1], q2: [...(dot < 0 === negative ? q2 : quat.negate(q2))].map((x) => x + 0) };
      }
    },
    answer: (p) => shortestPath(p).angleDeg,
    mistakes: (p) => {
      const { angleDeg, longDeg } = shortestPath(p);
      return [
        ['long-path', longDeg],
        ['half-angle', angleDeg / 2],
        ['degrees-radians', angleDeg * DEG],
      ];
    },
  },
  {
    id: 'polar-decomposition',
    kind: 'mat3',
    make: (r) => {
      const R = exactRotation(r),
        D = smallSpd(r);
      // exact to 4 decimals: drop 1e-16 noise
      return { M: rows(mat3.multiply(R, D)).map((x) => Math.round(x * 1e6) / 1e6 + 0) };
    },
    answer: (p) => rows(mat3.polar(matrixOf(p.M)).R),
    mistakes: (p) => [['transposed', rows(mat3.transpose(mat3.polar(matrixOf(p.M)).R))]],
  },
  {
    id: 'tr-vs-rt',
    kind: 'mat4',
    make: (r) => {
      const order: Order = r.pick(['rotate-first', 'translate-first']);
      for (;;) {
        const R = exactRotation(r),
          t = nonZeroVec(r);
        // T R ≠ R T: t off the rotation's axis
        if (vec3.length(vec3.sub(mat3.transformVector(R, t), t)) >= 1) return { order, R: rows(R), t };
      }
    },
    answer: (p) => orderProducts(p)[p.order === 'rotate-first' ? 'TR' : 'RT'],
    mistakes: (p) => {
      const { TR, RT } = orderProducts(p),
        R = matrixOf(p.R),
        t = p.t as Vec3;
      const first = p.order === 'rotate-first';
      const Rt = mat3.transpose(R);
      return [
        ['reversed-order', first ? RT : TR],
        ['transposed', first ? affine(Rt, t) : affine(Rt, mat3.transformVector(Rt, t))], // the rotation block transposed
        ['transposed', transpose4(first ? TR : RT)], // the whole matrix: the translation in the bottom row
      ];
    },
  },
  {
    id: 'camera-position',
    kind: 'vec3',
    make: (r) => {
      for (;;) {
        const eye = nonZeroVec(r),
          target = smallVec(r, -1, 1),
          up: Vec3 = r.pick([
            [0, 1, 0],
            [0, 0, 1],
          ]);
        const d = vec3.sub(target, eye);
        if (vec3.length(d) > 1 && vec3.length(vec3.cross(vec3.normalize(d), up)) > 0.3) return { eye, target, up };
      }
    },
    answer: (p) => [...cameraFromView(p).eye],
    explain: {
      'translation-sign': {
        en: 'Not the camera’s position: View = [Rᵀ, −Rᵀe; 0 1], so its last column t = −Rᵀ e and e = −R t (R the transpose of View’s rotation block): not t, −t or −Rᵀ t.',
        fr: 'Ce n’est pas la position de la caméra : View = [Rᵀ, −Rᵀe ; 0 1], donc sa dernière colonne vaut t = −Rᵀ e et e = −R t (R la transposée du bloc de rotation de View) : ni t, ni −t, ni −Rᵀ t.',
      },
    },
    mistakes: (p) => {
      const { R, t, Rt } = cameraFromView(p);
      return [
        ['translation-sign', [...t]],
        ['translation-sign', [...vec3.scale(t, -1)]],
        ['translation-sign', [...vec3.scale(mat3.transformVector(mat3.transpose(R), t), -1)]], // −Rᵀ t: the block itself
        ['translation-sign', [...Rt]], // R t without its minus sign
      ];
    },
  },
  {
    id: 'arcball-rotation',
    kind: 'quat',
    make: (r) => {
      for (;;) {
        // half the drags end in the band where the sphere-only projection differs from the lecture's
        const p1 = r.pick(OTHER_POINTS),
          p2 = r.pick(r.next() < 0.5 ? BAND_POINTS : OTHER_POINTS);
        // a drag that turns the ball by at least 10° (the same point twice turns it by nothing)
        if (2 * Math.acos(Math.min(1, arcball.rotation(p1, p2)[3])) >= 10 * DEG) return { p1: [...p1], p2: [...p2] };
      }
    },
    answer: (p) => [...arcball.rotation(p.p1 as Vec2, p.p2 as Vec2)],
    mistakes: (p) => {
      const p1 = p.p1 as Vec2,
        p2 = p.p2 as Vec2;
      const { u, angleDeg } = arcballSteps(p1, p2);
      const half = (angleDeg * DEG) / 2;
      const axisNotUnit = vec3.scale(vec3.cross(u[0], u[1]), Math.sin(half)); // n = u1 × u2, not divided by its norm
      return [
        ['passive', [...arcball.rotation(p2, p1)]],
        ...(inBand(p1) || inBand(p2)
          ? [['sphere-only', [...quat.rotationBetween(sphereOnly(p1), sphereOnly(p2))]] as const]
          : []),
        ['not-normalized', [...axisNotUnit, Math.cos(half)]],
      ];
    },
  },
  {
    id: 'transform-normal',
    kind: 'vec3',
    make: (r) => {
      for (;;) {
        const M = mat3.fromRows([
          [r.int(1, 3), r.int(-1, 1), 0],
          [0, r.int(1, 3), r.int(-1, 1)],
          [r.int(-1, 1), 0, r.int(1, 3)],
        ]);
        if (Math.abs(mat3.determinant(M)) < 1 || isOrthogonalUpToScale(M)) continue;
        const n = r.pick(AXES);
        const p = { M: rows(M), n: [...n] };
        // the normal visibly turns, and M n visibly misses it: the lesson is lost when they agree
        const right = transformedNormal(p).n;
        if (
          angleBetweenDirections(n, right) > 5 * DEG &&
          angleBetweenDirections(mat3.transformVector(M, n), right) > 5 * DEG
        )
          return p;
      }
    },
    answer: (p) => [...transformedNormal(p).n],
    mistakes: (p) => {
      const M = matrixOf(p.M),
        n = p.n as Vec3;
      return [
        ['not-inverse-transpose', [...vec3.normalize(mat3.transformVector(M, n))]],
        ['not-inverse-transpose', [...vec3.normalize(mat3.transformVector(mat3.invert(M), n))]],
        ['not-inverse-transpose', [...vec3.normalize(mat3.transformVector(mat3.transpose(M), n))]],
        ['not-normalized', [...transformedNormal(p).Nn]],
      ];
    },
  },
];
