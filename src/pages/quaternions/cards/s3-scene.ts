/**
 * The S³ view's scene (`view=s3`): the stereographic projection from −1 (src/render/s3-view.ts) with q₁ and −q₁,
 * the identity at the origin, the family q(θ) about n₁ as its line and its point, and the object turned by q(θ).
 */
import type * as THREE from 'three';
import { s3View } from '../../../render/s3-view';
import { label, rotatedBody } from '../../../render/objects';
import { quatToThree } from '../../../interop/three';
import { vec3, type Vec3 } from '../../../math';
import type { Translate } from '../../../i18n';
import { S3_RADIUS, type Derived } from '../state';
import { SCREEN_RIGHT, SCREEN_UP } from './stage';

const Q1_COLOR = 0x0072b2; // blue (Okabe-Ito)
const FAMILY_COLOR = 0xd55e00; // vermillion
const IDENTITY_COLOR = 0x222222;
const BODY_SCALE = 0.32;

export interface S3Layer {
  readonly group: THREE.Group;
  update(d: Derived): void;
}

export function s3Layer(t: Translate): S3Layer {
  const view = s3View();
  const identity = view.point(IDENTITY_COLOR, true);
  identity.set([0, 0, 0], '1');
  const line = view.path(FAMILY_COLOR);
  const q1 = view.point(Q1_COLOR);
  const minusQ1 = view.point(Q1_COLOR, true);
  const family = view.point(FAMILY_COLOR);
  const sphereName = label(t('quaternions.s3SphereName'), 's3-sphere');
  sphereName.position.set(0, 1.12, 0);
  // the object turned by q(θ): up and to the left of the sphere, clear of the points near the origin and of n₁'s
  // line (computed here, not at import: stage.ts, which gives the screen's directions, imports this module)
  const bodyAt = vec3.add(vec3.scale(SCREEN_RIGHT, -2.1), vec3.scale(SCREEN_UP, 0.9));
  const body = rotatedBody(false);
  body.scale.setScalar(BODY_SCALE);
  body.position.set(...bodyAt);
  const bodyName = label('R(q(θ))', 'product');
  bodyName.position.set(bodyAt[0], bodyAt[1] + 0.6, bodyAt[2]);
  view.group.add(sphereName, body, bodyName);
  return {
    group: view.group,
    update(d) {
      q1.set(d.s3.p && shown(d.s3.p), 'q₁');
      minusQ1.set(d.s3.pMinus && shown(d.s3.pMinus), '−q₁');
      line.set(d.family.line);
      family.set(d.family.p && shown(d.family.p), 'q(θ)');
      body.quaternion.copy(quatToThree(d.family.q));
    },
  };
}

/** A point within the picture, or null (its number is in the card). */
const shown = (p: Vec3): Vec3 | null => (vec3.length(p) <= S3_RADIUS ? p : null);
