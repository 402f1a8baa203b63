/**
 * Three nested gimbal rings for an Euler convention. The hierarchy follows the product as written,
 * left to right: the outer ring is the leftmost factor (for intrinsic conventions the first angle,
 * for extrinsic ones the last, as `'xyz'` is `Rz(γ) Ry(β) Rx(α)`), and the body sits in the inner ring.
 */
import * as THREE from 'three';
import { AXIS_COLORS, label, sharedResource } from './objects';

const BASIS = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
const LOCK_COLOR = 0xcc79a7; // reddish purple: the coincident rings

export interface GimbalFactor {
  readonly axis: number; // 0 = x
  readonly name: string; // α, β or γ
}

export interface Gimbal {
  readonly root: THREE.Group;
  /** Where to attach what the inner ring carries. */
  readonly inner: THREE.Group;
  set(anglesRad: readonly number[], locked: boolean): void;
}

function ring(
  radius: number,
  pivot: number,
  next: number,
  color: number,
  name: string,
): { group: THREE.Group; materials: THREE.MeshStandardMaterial[] } {
  const group = new THREE.Group();
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.45, metalness: 0.15 });
  const torus = new THREE.Mesh(
    sharedResource(`ring ${radius}`, () => new THREE.TorusGeometry(radius, 0.035, 12, 96)),
    material,
  );
  // the ring's plane holds its pivot axis and the next ring's pivot axis
  const normal = new THREE.Vector3().crossVectors(BASIS[pivot]!, BASIS[next]!).normalize();
  torus.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
  const pinMaterial = new THREE.MeshStandardMaterial({ color, roughness: 0.4 });
  const pins = [1, -1].map((side) => {
    const pin = new THREE.Mesh(
      sharedResource('gimbal pin', () => new THREE.CylinderGeometry(0.05, 0.05, 0.22, 16)),
      pinMaterial,
    );
    pin.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), BASIS[pivot]!);
    pin.position.copy(BASIS[pivot]!).multiplyScalar(side * (radius + 0.08));
    return pin;
  });
  const tag = label(name, ['x', 'y', 'z'][pivot]!);
  tag.position.copy(BASIS[pivot]!).multiplyScalar(radius + 0.32);
  group.add(torus, ...pins, tag);
  return { group, materials: [material, pinMaterial] };
}

export function createGimbal(factors: readonly GimbalFactor[]): Gimbal {
  const root = new THREE.Group();
  const radii = [2.0, 1.72, 1.44];
  const pivots: THREE.Group[] = [];
  const rings: { materials: THREE.MeshStandardMaterial[]; color: number }[] = [];
  let parent: THREE.Object3D = root;
  factors.forEach((f, k) => {
    const pivot = new THREE.Group();
    const next = k < 2 ? factors[k + 1]!.axis : factors[1]!.axis;
    const r = ring(radii[k]!, f.axis, next, AXIS_COLORS[f.axis as 0 | 1 | 2], f.name);
    pivot.add(r.group);
    parent.add(pivot);
    pivots.push(pivot);
    rings.push({ materials: r.materials, color: AXIS_COLORS[f.axis as 0 | 1 | 2] });
    parent = pivot;
  });
  return {
    root,
    inner: pivots[2]!,
    set(anglesRad, locked) {
      factors.forEach((f, k) => pivots[k]!.quaternion.setFromAxisAngle(BASIS[f.axis]!, anglesRad[k]!));
      // at the lock, the outer and inner rings turn about the same line: show them in one warning colour
      [0, 2].forEach((k) =>
        rings[k]!.materials.forEach((m) => {
          m.color.setHex(locked ? LOCK_COLOR : rings[k]!.color);
          m.emissive.setHex(locked ? 0x3a1030 : 0x000000);
        }),
      );
    },
  };
}

const DASH = 0.08;
const GAP = 0.05;

/** The polyline cut into dashes (pairs of points for LineSegments), measured along its length. */
export function dashes(points: readonly (readonly number[])[]): number[] {
  const out: number[] = [];
  let phase = 0; // distance travelled within the current dash + gap period
  for (let i = 1; i < points.length; i++) {
    const a = points[i - 1]!;
    const b = points[i]!;
    const length = Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!, b[2]! - a[2]!);
    const at = (s: number) => [0, 1, 2].map((k) => a[k]! + ((b[k]! - a[k]!) * s) / length);
    let s = 0;
    while (s < length) {
      const inDash = phase < DASH;
      const step = Math.min(length - s, (inDash ? DASH : DASH + GAP) - phase);
      if (inDash) out.push(...at(s), ...at(s + step));
      s += step;
      phase = (phase + step) % (DASH + GAP);
    }
  }
  return out;
}

/**
 * A polyline that can be moved (its points replaced) without being rebuilt. Dashed lines are cut
 * into segments here rather than by LineDashedMaterial, so every line shares one shader program.
 * The same points (the same array, as a memoized derive hands back while they hold) are not uploaded again.
 */
export function trace(
  color: number,
  dashed = false,
): { line: THREE.Line; set(points: readonly (readonly number[])[]): void } {
  const geometry = new THREE.BufferGeometry();
  const material = new THREE.LineBasicMaterial({ color });
  const line = dashed ? new THREE.LineSegments(geometry, material) : new THREE.Line(geometry, material);
  line.frustumCulled = false; // its points change with every input: a bounding sphere would go stale
  let shown: readonly (readonly number[])[] | null = null;
  return {
    line,
    set(points) {
      if (points === shown) return;
      shown = points;
      const flat = dashed ? dashes(points) : (points.flat() as number[]);
      // as many points as before (a drag, a slider): written into the same buffer, not a new one per input
      const position = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
      if (position?.array.length === flat.length) {
        position.array.set(flat);
        position.needsUpdate = true;
      } else geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    },
  };
}

/** A faint sphere of `radius`: its equator and two meridians, as 1 px guides. */
export function guideCircles(radius: number, color: number): THREE.Group {
  const group = new THREE.Group();
  for (const [a, b] of [
    [0, 1],
    [0, 2],
    [1, 2],
  ] as const) {
    const circle = trace(color);
    circle.set(
      Array.from({ length: 97 }, (_, i) => {
        const p = [0, 0, 0];
        p[a] = radius * Math.cos((2 * Math.PI * i) / 96);
        p[b] = radius * Math.sin((2 * Math.PI * i) / 96);
        return p;
      }),
    );
    group.add(circle.line);
  }
  return group;
}
