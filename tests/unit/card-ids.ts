/**
 * Every page's cards by their ids (`data-card`, a group's parts too), in the document's order: what a link's
 * `focus=` may name. The unit tests check the slide map's focuses against it without a browser; the e2e suite
 * (tests/e2e/focus.spec.ts) checks it against every page as laid out, so it cannot go stale.
 */
export const CARD_IDS: Readonly<Record<string, readonly string[]>> = {
  representations: [
    'stage',
    'euler-angles',
    'matrix-input',
    'axis-angle',
    'quaternion',
    'passive',
    'readouts',
    'checks',
    'matrix-readout',
    'three-order',
    'quaternion-formula',
  ],
  euler: ['stage', 'gimbal-view', 'lock-readout', 'angles', 'factors', 'try-lost', 'lecture', 'paths'],
  'axis-angle': ['stage', 'rotation', 'formula', 'matrix', 'equivalences', 'between'],
  quaternions: [
    'stage',
    'inputs',
    'algebra',
    'product',
    'rotation',
    'composition',
    'negation',
    'unit',
    'matrix',
    'picture',
    's3',
  ],
  interpolation: ['stage', 'methods-view', 'at-t', 'ends', 'keys', 'plots', 'shortest', 'slerp', 'numbers', 's3'],
  affine: ['stage', 'view', 'methods-readout', 'key-m1', 'key-m2', 'screw', 'steps', 'det-over-t', 'polar', 'order'],
  transforms: ['stage', 'view', 'steps', 'controls', 'formulas', 'storage', 'exercises'],
  camera: ['stage', 'camera', 'stuck', 'yawpitch', 'matrices', 'identities', 'point', 'libraries'],
  arcball: ['stage', 'object', 'cursors', 'algorithm', 'drift', 'invariance', 'beyond'],
  normals: [
    'stage',
    'view',
    'lanes',
    'model-matrix',
    'arrows',
    'derivation',
    'special-cases',
    'mirror-singular',
    'code',
  ],
  exercises: ['exercises'],
  lecturer: ['contents', 'slides', 'builder', 'api'],
};
