/**
 * The S³ picture (issue 25): unit quaternions seen in ℝ³ by the stereographic projection from −1 (src/math/s3.ts).
 * The unit sphere |p| = 1, which holds the half turns (w = 0), drawn lightly; named points (a dot and a label); and
 * paths (polylines) that break where the projection has no point (at −1) or leaves the picture. The quaternions
 * page's `view=s3` and the interpolation page's S³ card draw with it, so that both look alike.
 */
import * as THREE from 'three';
import { glassSphere, label, marker, pathTube, type PathTube } from './objects';
import { guideCircles } from './gimbal';

type Point = readonly [number, number, number];

/** The sphere's guide circles: pale, as the drawing's background. */
const GUIDE_COLOR = 0xa9afb8;

export interface S3Point {
  readonly group: THREE.Group;
  /** At p with its label; hidden when p is null (at −1: no image). */
  set(p: Point | null, text: string): void;
}

export type S3Path = PathTube;

export interface S3View {
  readonly group: THREE.Group;
  /** A named point, its dot in `color` (hollow-looking, smaller, when `opposite`: −q beside q). */
  point(color: number, opposite?: boolean): S3Point;
  /** A path in `color`, as a tube of `radius` (a guide: thinner). */
  path(color: number, radius?: number): S3Path;
}

/** The unit sphere lightly, with its equator and two meridians (the half turns). */
const unitSphere = (): THREE.Group =>
  new THREE.Group().add(glassSphere(1, 0xc8ccd4, 0.12), guideCircles(1, GUIDE_COLOR));

export function s3View(): S3View {
  const group = new THREE.Group();
  group.add(unitSphere());
  return {
    group,
    point(color, opposite = false) {
      const dot = marker(color, opposite ? 0.045 : 0.06);
      const tag = label('', 'vector s3-point');
      tag.element.style.color = `#${color.toString(16).padStart(6, '0')}`;
      const at = new THREE.Group().add(dot, tag);
      group.add(at);
      return {
        group: at,
        set(p, text) {
          at.visible = p !== null;
          if (p) at.position.set(p[0], p[1], p[2]);
          tag.element.textContent = text;
        },
      };
    },
    path(color, radius = 0.014) {
      const tube = pathTube(color, radius);
      group.add(tube.group);
      return tube;
    },
  };
}
