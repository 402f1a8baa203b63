/**
 * Every exercise in the lecture's order: the page's list, a full sheet's order, and the gallery's
 * count (this file imports nothing, so the gallery does not load the engine or its parser).
 */
export const ORDER: readonly string[] = [
  // rotations: Euler angles, gimbal lock
  'euler-to-matrix',
  'matrix-to-euler',
  'gimbal-lock',
  'matrix-to-euler-at-lock',
  'euler-to-quat',
  // axis-angle, Rodrigues
  'rotation-between',
  'rodrigues',
  'axis-angle-to-matrix',
  'quat-to-axis-angle',
  // quaternions
  'quat-product',
  'quat-rotate-vector',
  'quat-to-matrix',
  // interpolation, polar decomposition
  'slerp',
  'nlerp',
  'shortest-path-angle',
  'polar-decomposition',
  // transforms: the lecture's three exercises (numbers, then as expressions), TR vs RT
  'rotate-about-point',
  'rotate-about-point-expr',
  'rotate-about-barycenter',
  'rotate-about-barycenter-expr',
  'inverse-srt',
  'inverse-srt-expr',
  'tr-vs-rt',
  // the view matrix, the ArcBall, normals
  'view-matrix',
  'camera-position',
  'arcball-project',
  'arcball-rotation',
  'normal-matrix',
  'transform-normal',
];
