/**
 * The 3D view's three scenes, one per view: v taken apart about n, the formula's three terms tip to tail,
 * and u1 → u2 with the twisted object. Each is a group of the scene with its own update.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { label, marker, rotatedBody, tracedPoint, vectorArrow, type VectorArrow } from '../../../render/objects';
import { guideCircles, trace } from '../../../render/gimbal';
import { quatToThree } from '../../../interop/three';
import { setText } from '../../../ui/dom';
import type { Formats } from '../../../ui/format';
import type { Translate } from '../../../i18n';
import { DEG, vec3, type Vec3 } from '../../../math';
import { SPHERE_RADIUS, type Derived, type State } from '../state';
import { COLORS, GUIDE_COLOR, NAMES, U1_COLOR, U2_COLOR, css } from './drawing';

const AXIS_HALF_LENGTH = 2.1;
const BODY_SCALE = 0.45;
/** The circle of possible axes when u1 = −u2: inside the sphere, outside the object. */
const AXES_CIRCLE_RADIUS = 1.25;
const X_AXIS = new THREE.Vector3(1, 0, 0);
const ORIGIN: Vec3 = [0, 0, 0];

export interface SceneLayer {
  readonly group: THREE.Group;
  update(state: State, derived: Derived): void;
}

/** A vector's name and components, as its arrow's label. */
const tagger = (format: Formats) => (name: string, values: readonly number[]) =>
  `${name} ${format.tuple(values, 'entryFull')}`;

/** A label in a vector's colour, like vectorArrow's own. */
function coloredLabel(text: string, color: number): CSS2DObject {
  const tag = label(text, 'vector');
  tag.element.style.color = css(color);
  return tag;
}

/** An arrow named beside its middle rather than beyond its tip. */
function namedAtMiddle(color: number): VectorArrow {
  const arrow = vectorArrow(color);
  const tag = coloredLabel('', color);
  const group = new THREE.Group().add(arrow.group, tag);
  return {
    group,
    set(from, to, text) {
      arrow.set(from, to, ''); // its own label stays empty (and hidden)
      tag.visible = arrow.group.visible;
      tag.position.set((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, (from[2] + to[2]) / 2);
      setText(tag.element, text);
    },
  };
}

/** A faint sphere to drag on: its equator and two meridians. */
const sphereGuide = () => guideCircles(SPHERE_RADIUS, GUIDE_COLOR);

/** v taken apart: the axis and n, v, v∥, v⊥, n×v, v′, the circle v's tip sweeps and its arc θ. */
export function partsLayer(format: Formats): SceneLayer {
  const tagged = tagger(format);
  const group = new THREE.Group();
  const axisLine = trace(COLORS.n);
  const nArrow = vectorArrow(COLORS.n, 0.018);
  const circle = trace(COLORS.v, true);
  const arc = trace(COLORS.prime);
  const thetaTag = coloredLabel('', COLORS.prime);
  const arrows = {
    v: vectorArrow(COLORS.v),
    par: vectorArrow(COLORS.par),
    perp: vectorArrow(COLORS.perp),
    cross: vectorArrow(COLORS.cross),
    prime: vectorArrow(COLORS.prime, 0.026),
  };
  // v = v∥ + v⊥ and v′ = v∥ + v′⊥: the circle's radii to v and v′, from its centre (the tip of v∥)
  const radii = trace(GUIDE_COLOR, true);
  group.add(
    axisLine.line,
    nArrow.group,
    circle.line,
    arc.line,
    thetaTag,
    ...Object.values(arrows).map((a) => a.group),
    radii.line,
  );
  return {
    group,
    update(state, d) {
      const n = d.n.unit;
      const s = (p: Vec3) => vec3.scale(p, d.scale);
      axisLine.set([vec3.scale(n, -AXIS_HALF_LENGTH), vec3.scale(n, AXIS_HALF_LENGTH)]);
      nArrow.set(ORIGIN, vec3.scale(n, AXIS_HALF_LENGTH), tagged('n', n)); // to the line's end: v∥ lies along n too
      circle.set(d.circle);
      arc.set(d.arc);
      // θ beside the middle of its arc, a little outside the circle
      const centre = s(d.vPar);
      const middle = d.arc[Math.floor(d.arc.length / 2)]!;
      thetaTag.position.set(...vec3.add(centre, vec3.scale(vec3.sub(middle, centre), 1.18)));
      setText(thetaTag.element, `θ = ${format.angle(state.angleDeg)}`);
      arrows.v.set(ORIGIN, s(d.v), tagged('v', d.v));
      arrows.par.set(ORIGIN, s(d.vPar), tagged(NAMES.par, d.vPar));
      arrows.perp.set(ORIGIN, s(d.vPerp), tagged(NAMES.perp, d.vPerp));
      arrows.cross.set(ORIGIN, s(d.nxv), tagged(NAMES.cross, d.nxv));
      arrows.prime.set(ORIGIN, s(d.vPrime), tagged(NAMES.prime, d.vPrime));
      radii.set([s(d.v), s(d.vPar), s(d.vPrime)]);
    },
  };
}

/**
 * The three terms tip to tail, named at their middles: the last one ends where v′ does, and its name would
 * fall on v′'s.
 */
export function termsLayer(format: Formats): SceneLayer {
  const tagged = tagger(format);
  const group = new THREE.Group();
  const termArrows = [namedAtMiddle(COLORS.v), namedAtMiddle(COLORS.cross), namedAtMiddle(COLORS.par)] as const;
  const termsPrime = vectorArrow(COLORS.prime, 0.026);
  group.add(...termArrows.map((a) => a.group), termsPrime.group);
  return {
    group,
    update(_state, d) {
      const { centre, scale } = d.termsDrawing;
      const at = (p: Vec3) => vec3.scale(vec3.sub(p, centre), scale);
      let sum: Vec3 = ORIGIN;
      d.terms.forEach((term, i) => {
        const next = vec3.add(sum, term);
        // two lines: long names
        termArrows[i]!.set(at(sum), at(next), `${NAMES.terms[i]}\n${format.tuple(term, 'entryFull')}`);
        sum = next;
      });
      termsPrime.set(at(ORIGIN), at(d.vPrime), tagged(NAMES.prime, d.vPrime));
    },
  };
}

/** u1 and u2 on the sphere with their handles, the smallest rotation's axis and arc, and the twisted object. */
export function betweenLayer(t: Translate, format: Formats): SceneLayer {
  const tagged = tagger(format);
  const group = new THREE.Group();
  const u1Arrow = vectorArrow(U1_COLOR, 0.026);
  const u2Arrow = vectorArrow(U2_COLOR, 0.026);
  const u1Handle = marker(U1_COLOR, 0.07);
  const u2Handle = marker(U2_COLOR, 0.07);
  const minAxisLine = trace(COLORS.n);
  const minAxis = vectorArrow(COLORS.n, 0.018);
  const betweenArc = trace(U1_COLOR);
  const betweenTheta = coloredLabel('', U1_COLOR);
  const axesCircle = trace(COLORS.n, true);
  const axesTag = coloredLabel(t('axis-angle.axesCircle'), COLORS.n);
  // the object turned by R = R(u2, ψ) R(n, θ), carrying a rod along u1 (in its own frame): it lands along u2,
  // its dot just beyond u2's tip, and stays there as ψ spins the object
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  const carried = new THREE.Group();
  const carriedRod = tracedPoint(0, SPHERE_RADIUS + 0.2, U1_COLOR);
  carried.add(carriedRod);
  group.add(
    sphereGuide(),
    u1Arrow.group,
    u2Arrow.group,
    u1Handle,
    u2Handle,
    minAxisLine.line,
    minAxis.group,
    betweenArc.line,
    betweenTheta,
    axesCircle.line,
    axesTag,
    body,
    carried,
  );
  return {
    group,
    update(_state, d) {
      const b = d.between;
      const tip1 = vec3.scale(b.u1.unit, SPHERE_RADIUS),
        tip2 = vec3.scale(b.u2.unit, SPHERE_RADIUS);
      u1Arrow.set(ORIGIN, tip1, tagged('u₁', b.u1.unit));
      u2Arrow.set(ORIGIN, tip2, tagged('u₂', b.u2.unit));
      u1Handle.position.set(...tip1);
      u2Handle.position.set(...tip2);
      minAxisLine.set([vec3.scale(b.axis, -AXIS_HALF_LENGTH), vec3.scale(b.axis, AXIS_HALF_LENGTH)]);
      minAxis.set(ORIGIN, vec3.scale(b.axis, AXIS_HALF_LENGTH), tagged('n', b.axis));
      betweenArc.set(b.arc);
      const middle = b.arc[Math.floor(b.arc.length / 2)]!;
      betweenTheta.position.set(...vec3.scale(middle, 1.12));
      setText(betweenTheta.element, `θ = ${format.angle(b.angleRad / DEG)}`);
      axesCircle.line.visible = axesTag.visible = b.axesCircle !== null;
      if (b.axesCircle) {
        // drawn inside the sphere (on it, it would lie on a guide circle), named a quarter turn from the axis picked
        axesCircle.set(b.axesCircle.map((p) => vec3.scale(p, AXES_CIRCLE_RADIUS)));
        axesTag.position.set(...vec3.scale(vec3.cross(b.u1.unit, b.axis), AXES_CIRCLE_RADIUS * 1.12));
      }
      const q = quatToThree(b.q);
      body.quaternion.copy(q);
      carried.quaternion.copy(q);
      carriedRod.quaternion.setFromUnitVectors(X_AXIS, new THREE.Vector3(...b.u1.unit));
    },
  };
}
