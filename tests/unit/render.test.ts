import { afterEach, describe, expect, it, vi } from 'vitest';
import * as THREE from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { createGimbal, dashes, trace } from '../../src/render/gimbal';
import { axisArrow, disposeObject } from '../../src/render/objects';
import { homeDistance } from '../../src/render/viewport';

const length = (flat: readonly number[], step: number) => {
  let sum = 0;
  for (let i = 0; i + 5 < flat.length; i += step)
    sum += Math.hypot(flat[i + 3]! - flat[i]!, flat[i + 4]! - flat[i + 1]!, flat[i + 5]! - flat[i + 2]!);
  return sum;
};

describe('dashes of a traced path', () => {
  it('cuts a straight line into 0.08 dashes with 0.05 gaps, the last one clipped', () => {
    const flat = dashes([
      [0, 0, 0],
      [0.95, 0, 0],
    ]);
    const starts = flat.filter((_, i) => i % 6 === 0);
    expect(starts.length).toBe(8);
    starts.forEach((x, k) => expect(x).toBeCloseTo(k * 0.13, 12));
    expect(length(flat, 6)).toBeCloseTo(7 * 0.08 + 0.04, 12); // the 8th dash starts at 0.91 and is clipped at 0.95
  });

  it('keeps its rhythm across the vertices of a polyline (dashes 8/13 of the length)', () => {
    const arc = Array.from({ length: 200 }, (_, i) => [Math.cos(i / 40), Math.sin(i / 40), 0.2]);
    const total = length(arc.flat(), 3);
    const dashed = length(dashes(arc), 6);
    expect(Math.abs(dashed / total - 0.08 / 0.13)).toBeLessThan(0.02);
  });

  it('draws nothing for fewer than two points or a zero-length path', () => {
    expect(dashes([])).toEqual([]);
    expect(dashes([[1, 2, 3]])).toEqual([]);
    expect(
      dashes([
        [1, 2, 3],
        [1, 2, 3],
      ]),
    ).toEqual([]);
  });
});

describe('the home view', () => {
  it('keeps a sphere of the given radius inside the narrower field of view', () => {
    const half = (20 * Math.PI) / 180; // the vertical field of view is 40°
    expect(homeDistance(2, 4 / 3)).toBeCloseTo(2 / Math.sin(half), 12); // landscape: the vertical one
    const portrait = Math.atan(Math.tan(half) * 0.5);
    expect(homeDistance(2, 0.5)).toBeCloseTo(2 / Math.sin(portrait), 12); // portrait: the horizontal one
    expect(homeDistance(2, 0.5)).toBeGreaterThan(homeDistance(2, 4 / 3));
  });
});

/** Just enough of a DOM element for CSS2DObject: tests run in Node. */
class FakeElement {
  readonly style: Record<string, string> = {};
  readonly ownerDocument = { defaultView: { Element: FakeElement } };
  className = '';
  textContent = '';
  parentNode: FakeElement[] | null = null;
  setAttribute(): void {}
  remove(): void {
    this.parentNode?.splice(this.parentNode.indexOf(this), 1);
    this.parentNode = null;
  }
}

describe('disposeObject: what leaves the scene takes its labels with it', () => {
  afterEach(() => void vi.unstubAllGlobals());

  it('removes the object from its parent, every label of its subtree from the page, and frees its own geometries and materials (not those shared with other objects)', () => {
    vi.stubGlobal('document', { createElement: () => new FakeElement() });
    const page: FakeElement[] = []; // the label layer, where CSS2DRenderer puts the elements it draws
    const scene = new THREE.Scene();
    const gimbal = createGimbal([
      { axis: 0, name: 'α' },
      { axis: 1, name: 'β' },
      { axis: 2, name: 'γ' },
    ]);
    const lost = axisArrow(2, 0x222222, 'n');
    gimbal.inner.add(lost.group);
    scene.add(gimbal.root);
    const labels: FakeElement[] = [];
    const freed = new Set<unknown>();
    const resources = new Set<THREE.BufferGeometry | THREE.Material>();
    gimbal.root.traverse((o) => {
      if (o instanceof CSS2DObject) labels.push(o.element as unknown as FakeElement);
      if (o instanceof THREE.Mesh || o instanceof THREE.Line)
        [o.geometry, o.material].flat().forEach((r) => resources.add(r));
    });
    for (const el of labels) page.push(Object.assign(el, { parentNode: page }));
    for (const r of resources) r.addEventListener('dispose', () => freed.add(r));
    expect(labels.map((el) => el.textContent)).toEqual(['α', 'β', 'γ', 'n']);

    disposeObject(gimbal.root);
    expect(gimbal.root.parent).toBeNull();
    expect(scene.children).not.toContain(gimbal.root);
    expect(page).toEqual([]);
    const own = [...resources].filter((r) => r.userData.shared !== true);
    expect(own.length).toBeGreaterThan(0);
    expect(own.length).toBeLessThan(resources.size); // the arrow's geometries and material are shared
    expect([...freed]).toEqual(expect.arrayContaining(own));
    expect(freed.size).toBe(own.length);
  });
});

describe('a traced path moved (issue 24, drags)', () => {
  it('writes as many points as before into the same buffer, and makes a new one for another count', () => {
    const path = trace(0x000000);
    path.set([
      [0, 0, 0],
      [1, 0, 0],
    ]);
    const first = path.line.geometry.getAttribute('position') as THREE.BufferAttribute;
    const version = first.version;
    path.set([
      [0, 0, 0],
      [0, 2, 0],
    ]);
    expect(path.line.geometry.getAttribute('position')).toBe(first);
    expect(Array.from(first.array)).toEqual([0, 0, 0, 0, 2, 0]);
    expect(first.version).toBeGreaterThan(version); // uploaded again
    path.set([
      [0, 0, 0],
      [0, 2, 0],
      [3, 2, 0],
    ]);
    const longer = path.line.geometry.getAttribute('position');
    expect(longer).not.toBe(first);
    expect(Array.from(longer.array)).toEqual([0, 0, 0, 0, 2, 0, 3, 2, 0]);
  });
});
