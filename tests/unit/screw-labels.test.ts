/**
 * Affine's screw lane (issue 25): the labels keep off the bodies marked by keepLabelsOff — their boxes on screen
 * (checked against the cube's corners projected here by hand) are obstacles of placeLabels, so a label anchored on
 * a body moves clear of it, and an unmarked object is no obstacle.
 */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { keepLabelsOff, keptOffBoxes } from '../../src/render/viewport';
import { placeLabels, moved, type Box } from '../../src/render/label-placement';

const W = 400,
  H = 300;
const camera = new THREE.PerspectiveCamera(40, W / H, 0.1, 100);
camera.position.set(0, 0, 10);
camera.lookAt(0, 0, 0);
camera.updateMatrixWorld();

const cube = (x: number) => {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2));
  mesh.position.set(x, 0, 0);
  return mesh;
};
const overlaps = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

describe('keepLabelsOff: a marked body is an obstacle of the labels', () => {
  const scene = new THREE.Scene();
  const body = cube(-2);
  keepLabelsOff(body);
  scene.add(body, cube(2));
  scene.updateMatrixWorld();
  const boxes = keptOffBoxes(scene, camera, W, H);
  it('gives the marked body’s box on screen only, as its corners project', () => {
    expect(boxes).toHaveLength(1);
    // by hand: x = −3 and y = ±1 reach farthest out on the near face (distance 9), x = −1 on the far one (11);
    // the focal length in pixels is H / 2 / tan(20°)
    const f = H / 2 / Math.tan((20 * Math.PI) / 180);
    const left = W / 2 + (f * -3) / 9,
      right = W / 2 + (f * -1) / 11;
    expect(boxes[0]!.x).toBeCloseTo(left, 9);
    expect(boxes[0]!.x + boxes[0]!.width).toBeCloseTo(right, 9);
    expect(boxes[0]!.height).toBeCloseTo((2 * f) / 9, 9);
  });
  it('moves a label anchored on the body off it, and leaves one on the unmarked cube', () => {
    const b = boxes[0]!;
    const onBody: Box = { x: b.x + b.width / 2 - 30, y: b.y + b.height / 2 - 8, width: 60, height: 16 };
    const onOther: Box = { ...onBody, x: W - onBody.x - onBody.width };
    const [o1, o2] = placeLabels([onBody, onOther], boxes, { x: 0, y: 0, width: W, height: H });
    expect(overlaps(moved(onBody, o1!), b)).toBe(false);
    expect(o2).toEqual([0, 0]);
  });
  it('a hidden body is no obstacle', () => {
    body.visible = false;
    expect(keptOffBoxes(scene, camera, W, H)).toEqual([]);
    body.visible = true;
  });
});
