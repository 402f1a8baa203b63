/** Labelled building blocks: world axes, a body with its own frame, arrows. Labels are text, not colour alone. */
import * as THREE from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { projectorShown, strokeScale } from './display';

export const AXIS_COLORS = [0xc34a00, 0x007a5a, 0x0a5fa0] as const; // x vermillion, y bluish green, z blue
const AXIS_NAMES = ['x', 'y', 'z'] as const;
const BASIS = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

export function label(text: string, className: string): CSS2DObject {
  const el = document.createElement('span');
  el.className = `axis-label ${className}`;
  el.textContent = text;
  return new CSS2DObject(el);
}

/**
 * Where an arrow's tip is (its world position): the viewport keeps labels off it, on screen and in a figure
 * (src/render/label-placement.ts). Each arrow carries one.
 */
export class ArrowTip extends THREE.Object3D {}

// Issue 24, first frame: one geometry per shape and one material per look, whatever the count of objects drawing it.
const shared = new Map<string, THREE.BufferGeometry | THREE.Material>();

/**
 * The geometry or material named `key`, made once per page and drawn by every object of that shape or look (the
 * interpolation page's four bodies build and upload one set of buffers, not four). Never changed once made; left in
 * place by disposeObject, as other objects still draw it.
 */
export function sharedResource<T extends THREE.BufferGeometry | THREE.Material>(key: string, make: () => T): T {
  let made = shared.get(key) as T | undefined;
  if (!made) {
    made = make();
    made.userData.shared = true;
    shared.set(key, made);
  }
  return made;
}

/** The lit material of the arrows of one colour. */
const arrowMaterial = (color: number) =>
  sharedResource(`arrow ${color}`, () => new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));

export function arrow(direction: THREE.Vector3, length: number, color: number, thin = 0.02): THREE.Group {
  const group = new THREE.Group();
  const radius = thin * strokeScale();
  const material = arrowMaterial(color);
  const headLength = Math.min(0.22, length * 0.3);
  const shaftGeometry = sharedResource(
    `shaft ${radius} ${length - headLength}`,
    () => new THREE.CylinderGeometry(radius, radius, length - headLength, 16),
  );
  const shaft = new THREE.Mesh(shaftGeometry, material);
  shaft.position.y = (length - headLength) / 2;
  const headGeometry = sharedResource(
    `head ${radius} ${headLength}`,
    () => new THREE.ConeGeometry(radius * 3.2, headLength, 20),
  );
  const head = new THREE.Mesh(headGeometry, material);
  head.position.y = length - headLength / 2;
  const tip = new ArrowTip();
  tip.position.y = length;
  group.add(shaft, head, tip);
  group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction.clone().normalize());
  return group;
}

/** The fixed world axes, thin and labelled x, y, z. */
export function worldAxes(length = 2.2): THREE.Group {
  const group = new THREE.Group();
  BASIS.forEach((d, i) => {
    const points = [d.clone().multiplyScalar(-length * 0.35), d.clone().multiplyScalar(length)];
    // A paler opaque colour rather than transparency: one shader program fewer to compile before the first frame.
    // on a projector, nearer the full colour: a washed-out projector pales it further
    const color = new THREE.Color(AXIS_COLORS[i]).lerp(new THREE.Color(0xffffff), projectorShown() ? 0.1 : 0.45);
    const line = new THREE.Line(
      new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color }),
    );
    const tag = label(AXIS_NAMES[i]!, AXIS_NAMES[i]!);
    tag.position.copy(d).multiplyScalar(length + 0.15);
    group.add(line, tag);
  });
  return group;
}

/**
 * The rotated body: a flat box, lighter on its +x "nose" end, carrying its own frame x′, y′, z′
 * (the columns of R), so the picture shows where each basis vector went. Without `frameNames`, the
 * arrows are not named (a page showing several bodies, where the names would hide the rest).
 */
export function rotatedBody(frameNames = true): THREE.Group {
  const group = new THREE.Group();
  const body = new THREE.Mesh(
    sharedResource('body box', () => new THREE.BoxGeometry(1.5, 0.5, 1.0)),
    sharedResource('body', () => new THREE.MeshStandardMaterial({ color: 0xdfe3ea, roughness: 0.55, metalness: 0.05 })),
  );
  const nose = new THREE.Mesh(
    sharedResource('body nose', () => new THREE.BoxGeometry(0.12, 0.5, 1.0)),
    sharedResource('nose', () => new THREE.MeshStandardMaterial({ color: 0xe69f00, roughness: 0.5 })),
  );
  nose.position.x = 0.75 + 0.06;
  const edges = new THREE.LineSegments(
    sharedResource('body edges', () => new THREE.EdgesGeometry(body.geometry)),
    sharedResource('body edge', () => new THREE.LineBasicMaterial({ color: 0x5a6270 })),
  );
  group.add(body, nose, edges);
  BASIS.forEach((d, i) => {
    group.add(arrow(d, 1.45, AXIS_COLORS[i]!, 0.028));
    if (!frameNames) return;
    const tag = label(`${AXIS_NAMES[i]}′`, `${AXIS_NAMES[i]} local`);
    tag.position.copy(d).multiplyScalar(1.62);
    group.add(tag);
  });
  return group;
}

/**
 * A line through the origin along a direction that changes (`aim`), with an arrowhead at the
 * positive end and a label beyond it.
 */
export function axisArrow(
  halfLength: number,
  color: number,
  name: string,
): { group: THREE.Group; aim(direction: readonly [number, number, number]): void } {
  const group = new THREE.Group();
  const shaft = arrow(new THREE.Vector3(0, 1, 0), 2 * halfLength, color, 0.018);
  shaft.position.y = -halfLength;
  const tag = label(name, 'lost');
  tag.position.y = halfLength + 0.16;
  group.add(shaft, tag);
  const up = new THREE.Vector3(0, 1, 0),
    to = new THREE.Vector3();
  return { group, aim: (d) => void group.quaternion.setFromUnitVectors(up, to.set(d[0], d[1], d[2]).normalize()) };
}

/**
 * Takes an object out of the scene for good: off its parent, every label in it off the page, its
 * geometries and materials freed. (three.js removes a CSS2DObject's element only when that object
 * itself is removed, not when an ancestor is: labels of a removed group would stay on screen.)
 */
export function disposeObject(object: THREE.Object3D): void {
  object.removeFromParent();
  object.traverse((o) => {
    if (o instanceof CSS2DObject) o.element.remove();
    if (o instanceof THREE.Mesh || o instanceof THREE.Line) {
      const geometry = o.geometry as THREE.BufferGeometry;
      if (geometry.userData.shared !== true) geometry.dispose();
      for (const m of [o.material as THREE.Material | THREE.Material[]].flat())
        if (m.userData.shared !== true) m.dispose();
    }
  });
}

/** Where the viewport's sun shines from (viewport.ts), for shading baked into a mesh. */
const SUN_DIRECTION = new THREE.Vector3(4, 6, 5).normalize();

/**
 * A see-through reference sphere (paths are drawn on it and behind it): its shading is baked into
 * vertex colours from the viewport's lights, a sky-to-ground tint and the sun, so that it reads as a
 * ball without per-pixel lighting. Several of them fill much of a view, and per-pixel lighting of
 * blended pixels is what a software renderer (a lecture-hall PC without a GPU) pays most for (the
 * interpolation page's Play in `npm run bench`). Not to be rotated: the light is baked in world space.
 */
export function glassSphere(radius = 1, color = 0xc8ccd4, opacity = 0.16): THREE.Mesh {
  return new THREE.Mesh(
    sharedResource(`glass ${radius} ${color}`, () => glassGeometry(radius, color)),
    sharedResource(
      `glass ${opacity}`,
      () => new THREE.MeshBasicMaterial({ vertexColors: true, transparent: true, opacity, depthWrite: false }),
    ),
  );
}

function glassGeometry(radius: number, color: number): THREE.BufferGeometry {
  const geometry = new THREE.SphereGeometry(radius, 32, 16);
  const normal = new THREE.Vector3(),
    base = new THREE.Color(color),
    sky = new THREE.Color(0xffffff),
    ground = new THREE.Color(0xb8bcc4);
  const normals = geometry.getAttribute('normal');
  const colors = new Float32Array(normals.count * 3);
  const shade = new THREE.Color();
  for (let i = 0; i < normals.count; i++) {
    normal.fromBufferAttribute(normals, i);
    const hemisphere = shade
      .copy(ground)
      .lerp(sky, 0.5 + 0.5 * normal.y)
      .multiplyScalar(0.7);
    const tone = hemisphere.addScalar(0.45 * Math.max(0, normal.dot(SUN_DIRECTION))).multiply(base);
    colors.set([Math.min(1, tone.r), Math.min(1, tone.g), Math.min(1, tone.b)], 3 * i);
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  return geometry;
}

/** A dot that marks a point of a traced path. */
export function marker(color: number, radius = 0.06): THREE.Mesh {
  // its material is its own: a page may change its colour
  return new THREE.Mesh(
    sharedResource(`marker ${radius}`, () => new THREE.SphereGeometry(radius, 20, 12)),
    new THREE.MeshStandardMaterial({ color, roughness: 0.4 }),
  );
}

/**
 * A marker drawn with both faces, for a scene whose bodies are double-sided (a reflection turns them inside out): a
 * closed sphere looks the same either way, and the scene then compiles one lit shader program, not two, before its
 * first frame.
 */
export function doubleSidedMarker(color: number, radius?: number): THREE.Mesh {
  const dot = marker(color, radius);
  (dot.material as THREE.Material).side = THREE.DoubleSide;
  return dot;
}

/** A thin rod along +x from `from` to `to` ending in a dot: the point of a body whose path is traced. */
export function tracedPoint(from: number, to: number, color: number): THREE.Group {
  const group = new THREE.Group();
  const rod = new THREE.Line(
    new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(from, 0, 0), new THREE.Vector3(to, 0, 0)]),
    new THREE.LineBasicMaterial({ color }),
  );
  const dot = marker(color, 0.05);
  dot.position.x = to;
  group.add(rod, dot);
  return group;
}

/** A 3-vector, as the scene draws it (world coordinates). */
type Point = readonly [number, number, number];

export interface VectorArrow {
  readonly group: THREE.Group;
  /** The arrow from `from` to `to`, its label (name and components) beside the tip; hidden when it has no length. */
  set(from: Point, to: Point, text: string): void;
}

/**
 * An arrow of any length between two points, updated in place (no new geometry per frame), with a
 * label in the arrow's own colour: what it is and its numbers, so colour is never the only clue.
 */
export function vectorArrow(color: number, thin = 0.022): VectorArrow {
  const group = new THREE.Group();
  const radius = thin * strokeScale();
  const material = arrowMaterial(color);
  const shaftGeometry = sharedResource(
    `vector shaft ${radius}`,
    () => new THREE.CylinderGeometry(radius, radius, 1, 14).translate(0, 0.5, 0), // base at 0, length 1
  );
  const shaft = new THREE.Mesh(shaftGeometry, material);
  const headGeometry = sharedResource(
    `vector head ${radius}`,
    () => new THREE.ConeGeometry(radius * 3.2, 1, 20).translate(0, -0.5, 0), // tip at 0
  );
  const head = new THREE.Mesh(headGeometry, material);
  head.add(new ArrowTip()); // the cone's origin is its tip
  const tag = label('', 'vector');
  tag.element.style.color = `#${new THREE.Color(color).getHexString()}`;
  group.add(shaft, head, tag);
  const up = new THREE.Vector3(0, 1, 0),
    d = new THREE.Vector3();
  return {
    group,
    set(from, to, text) {
      d.set(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
      const length = d.length();
      group.visible = length > 1e-9;
      if (!group.visible) return;
      const headLength = Math.min(0.2, length * 0.35);
      group.position.set(from[0], from[1], from[2]);
      group.quaternion.setFromUnitVectors(up, d.divideScalar(length));
      shaft.scale.y = length - headLength;
      head.scale.set(Math.min(1, headLength / 0.2), headLength, Math.min(1, headLength / 0.2));
      head.position.y = length;
      tag.position.y = length + 0.14;
      if (tag.element.textContent !== text) tag.element.textContent = text;
    },
  };
}

type PathPoint = readonly [number, number, number];

/** The runs of a path between its nulls, each of two points or more (a lone point draws nothing). */
export function unbrokenRuns(points: readonly (PathPoint | null)[]): PathPoint[][] {
  const runs: PathPoint[][] = [[]];
  for (const p of points) {
    if (p) runs[runs.length - 1]!.push(p);
    else if (runs[runs.length - 1]!.length > 0) runs.push([]);
  }
  return runs.filter((run) => run.length >= 2);
}

const samePoints = (a: readonly (PathPoint | null)[], b: readonly (PathPoint | null)[]): boolean =>
  a === b ||
  (a.length === b.length &&
    a.every((p, i) => {
      const q = b[i];
      return p === q || (p !== null && q != null && p[0] === q[0] && p[1] === q[1] && p[2] === q[2]);
    }));

/**
 * A polyline as a three.js curve parametrized by its samples, not by arc length: a tube of (samples − 1) segments has
 * its rings on the samples, and no arc-length table or spline is computed (a Catmull-Rom tube cost more than the
 * rest of a slider's input on the interpolation page).
 */
class SampledCurve extends THREE.Curve<THREE.Vector3> {
  constructor(private readonly samples: readonly THREE.Vector3[]) {
    super();
  }
  override getPoint(u: number, target = new THREE.Vector3()): THREE.Vector3 {
    const x = u * (this.samples.length - 1);
    const i = Math.min(Math.floor(x), this.samples.length - 2);
    return target.lerpVectors(this.samples[i]!, this.samples[i + 1]!, x - i);
  }
  override getPointAt(u: number, target?: THREE.Vector3): THREE.Vector3 {
    return this.getPoint(u, target);
  }
  /** At a sample, the direction from the one before to the one after (one-sided at the ends). */
  override getTangentAt(u: number, target = new THREE.Vector3()): THREE.Vector3 {
    const last = this.samples.length - 1;
    const i = Math.round(u * last);
    return target.subVectors(this.samples[Math.min(i + 1, last)]!, this.samples[Math.max(i - 1, 0)]!).normalize();
  }
  override getTangent(u: number, target?: THREE.Vector3): THREE.Vector3 {
    return this.getTangentAt(u, target);
  }
}

export interface PathTube {
  readonly group: THREE.Group;
  /** The path through the points, broken at each null; a run of no length draws nothing. */
  set(points: readonly (PathPoint | null)[]): void;
}

/**
 * A thin tube along a path: a WebGL line is 1 px wide whatever its width, lost at 1024 px among the ghosts and the
 * guides. Its geometry is made anew only when the points change (a scrub moves a point at t, seldom a path). The curve
 * goes through every `stride`-th sample (and the last), straight between them.
 */
export function pathTube(color: THREE.ColorRepresentation, radius: number, stride = 1): PathTube {
  const material = new THREE.MeshBasicMaterial({ color });
  const group = new THREE.Group();
  let drawn: readonly (PathPoint | null)[] = [];
  return {
    group,
    set(points) {
      if (samePoints(points, drawn)) return;
      drawn = points;
      for (const old of group.children) (old as THREE.Mesh).geometry.dispose();
      group.clear();
      for (const run of unbrokenRuns(points)) {
        const kept = run
          .filter((_, i) => i % stride === 0 || i === run.length - 1)
          .map((p) => new THREE.Vector3(...p))
          .filter((v, i, all) => i === 0 || v.distanceTo(all[i - 1]!) > 1e-9); // a repeated point has no tangent
        if (kept.length < 2) continue;
        group.add(new THREE.Mesh(new THREE.TubeGeometry(new SampledCurve(kept), kept.length - 1, radius, 6), material));
      }
    },
  };
}
