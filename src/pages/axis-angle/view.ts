/**
 * State → the 3D view (v taken apart about n, the formula's three terms tip to tail, or u1 → u2 with
 * the twisted object), its legend, and the readouts: the formula and the lecture's derivation with
 * the numbers, the matrix form, the equivalences, the rotation between two vectors and its digits.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { createViewport, type PointerAt } from '../../render/viewport';
import {
  label,
  marker,
  rotatedBody,
  tracedPoint,
  vectorArrow,
  worldAxes,
  type VectorArrow,
} from '../../render/objects';
import { trace } from '../../render/gimbal';
import { quatToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texMatrix, texNumber } from '../../ui/tex';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, type Lang, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, vec3, type Mat3, type Vec3 } from '../../math';
import { SPHERE_RADIUS, otherTurnDeg, type Derived, type State, type TwistEffect } from './state';

const DEG = Math.PI / 180;
/**
 * Dark enough for their labels to read on the view's near-white (contrast ≥ 4.5), and apart from the world axes' hues.
 */
const COLORS = {
  n: 0x222222,
  v: 0x5a6270,
  par: 0x5e3c99,
  perp: 0x9a5b00,
  cross: 0x00697a,
  prime: 0xb2186b,
} as const;
const U1_COLOR = COLORS.perp;
const U2_COLOR = COLORS.prime;
const GUIDE_COLOR = 0xa9afb8;
const AXIS_HALF_LENGTH = 2.1;
const BODY_SCALE = 0.45;
/** The circle of possible axes when u1 = −u2: inside the sphere, outside the object. */
const AXES_CIRCLE_RADIUS = 1.25;
/** How near (px) to a tip of u1 or u2 a press grabs it. */
const GRAB_PX = 28;
const X_AXIS = new THREE.Vector3(1, 0, 0);
/** The sentence each twist effect (CLAIMS, state.ts) picks. */
const TWIST_WHY: Readonly<Record<TwistEffect, MessageKey>> = {
  smallestAtZero: 'axisAngle.twistWhy',
  allHalfTurns: 'axisAngle.twistWhyOpposite',
  turnIsPsi: 'axisAngle.twistWhyEqual',
};
const css = (color: number) => `#${color.toString(16).padStart(6, '0')}`;

export interface View {
  readonly stage: HTMLElement;
  /** The card under the view: the legend; the page puts the view's select at its top. */
  readonly stageCard: HTMLElement;
  readonly formulaCard: HTMLElement;
  readonly matrixCard: HTMLElement;
  /** Readouts that the controls' cards show. */
  readonly mainReadout: HTMLElement;
  readonly equivalenceReadout: HTMLElement;
  readonly betweenReadout: HTMLElement;
  update(state: State, derived: Derived): void;
}

interface LegendRow {
  readonly el: HTMLElement;
  set(name: string, values: readonly number[], role: string): void;
}

/**
 * One line of the legend: a bar and the name in the vector's colour, its components, what it is (text, not colour
 * alone).
 */
function legendRow(color: number, lang: Lang): LegendRow {
  const name = h('span', { class: 'legend-name', style: `color:${css(color)}` });
  const value = h('span', { class: 'value' });
  const role = h('span', { class: 'explain' });
  const el = h(
    'li',
    {},
    h('span', { 'aria-hidden': 'true', style: `color:${css(color)}`, text: '━ ' }),
    name,
    ' ',
    value,
    role,
  );
  return {
    el,
    set(text, values, what) {
      setText(name, text);
      setText(value, formatTuple(values, lang, 4));
      setText(role, what ? ` — ${what}` : '');
    },
  };
}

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
function sphereGuide(): THREE.Group {
  const group = new THREE.Group();
  for (const [a, b] of [
    [0, 1],
    [0, 2],
    [1, 2],
  ] as const) {
    const line = trace(GUIDE_COLOR);
    line.set(
      Array.from({ length: 97 }, (_, i) => {
        const p = [0, 0, 0];
        p[a] = SPHERE_RADIUS * Math.cos((2 * Math.PI * i) / 96);
        p[b] = SPHERE_RADIUS * Math.sin((2 * Math.PI * i) / 96);
        return p;
      }),
    );
    group.add(line.line);
  }
  return group;
}

export function createView(ctx: PageContext<State>, drag: (which: 'u1' | 'u2', u: Vec3) => void): View {
  const { t, lang, angleUnit } = ctx;
  const tuple = (values: readonly number[]) => formatTuple(values, lang, 4);
  const angle = (deg: number, digits = 2) => formatAngle(deg, lang, angleUnit, digits);
  const tagged = (name: string, values: readonly number[]) => `${name} ${tuple(values)}`;

  const viewport = createViewport(t, 2.3);
  viewport.scene.add(worldAxes(2.3));

  // v taken apart: the axis and n, v, v∥, v⊥, n×v, v′, the circle v's tip sweeps and its arc θ
  const parts = new THREE.Group();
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
  parts.add(
    axisLine.line,
    nArrow.group,
    circle.line,
    arc.line,
    thetaTag,
    ...Object.values(arrows).map((a) => a.group),
    radii.line,
  );

  // tip to tail, the three terms are named at their middles: the last one ends where v′ does, and its name
  // would fall on v′'s
  const terms = new THREE.Group();
  const termArrows = [namedAtMiddle(COLORS.v), namedAtMiddle(COLORS.cross), namedAtMiddle(COLORS.par)] as const;
  const termsPrime = vectorArrow(COLORS.prime, 0.026);
  terms.add(...termArrows.map((a) => a.group), termsPrime.group);

  const betweenGroup = new THREE.Group();
  const u1Arrow = vectorArrow(U1_COLOR, 0.026);
  const u2Arrow = vectorArrow(U2_COLOR, 0.026);
  const u1Handle = marker(U1_COLOR, 0.07);
  const u2Handle = marker(U2_COLOR, 0.07);
  const minAxisLine = trace(COLORS.n);
  const minAxis = vectorArrow(COLORS.n, 0.018);
  const betweenArc = trace(U1_COLOR);
  const betweenTheta = coloredLabel('', U1_COLOR);
  const axesCircle = trace(COLORS.n, true);
  const axesTag = coloredLabel(t('axisAngle.axesCircle'), COLORS.n);
  // the object turned by R = R(u2, ψ) R(n, θ), carrying a rod along u1 (in its own frame): it lands along u2,
  // its dot just beyond u2's tip, and stays there as ψ spins the object
  const body = rotatedBody();
  body.scale.setScalar(BODY_SCALE);
  const carried = new THREE.Group();
  const carriedRod = tracedPoint(0, SPHERE_RADIUS + 0.2, U1_COLOR);
  carried.add(carriedRod);
  betweenGroup.add(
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
  viewport.scene.add(parts, terms, betweenGroup);

  // ---- the legend, under the view ----
  const legend = {
    n: legendRow(COLORS.n, lang),
    v: legendRow(COLORS.v, lang),
    par: legendRow(COLORS.par, lang),
    perp: legendRow(COLORS.perp, lang),
    cross: legendRow(COLORS.cross, lang),
    prime: legendRow(COLORS.prime, lang),
    term0: legendRow(COLORS.v, lang),
    term1: legendRow(COLORS.cross, lang),
    term2: legendRow(COLORS.par, lang),
    u1: legendRow(U1_COLOR, lang),
    u2: legendRow(U2_COLOR, lang),
    minAxis: legendRow(COLORS.n, lang),
  };
  const legendFor: Record<State['view'], (keyof typeof legend)[]> = {
    parts: ['n', 'v', 'par', 'perp', 'cross', 'prime'],
    terms: ['term0', 'term1', 'term2', 'prime'],
    between: ['u1', 'u2', 'minAxis'],
  };
  const scaleNote = h('p', { class: 'explain' });
  const dragHint = h('p', { class: 'explain', text: t('axisAngle.dragHint') });
  const stageCard = h(
    'div',
    { class: 'card' },
    h('ul', { class: 'legend', 'aria-label': t('axisAngle.legend') }, ...Object.values(legend).map((row) => row.el)),
    scaleNote,
    dragHint,
  );
  const stage = h('div', { class: 'stage' }, viewport.el, stageCard);

  // ---- readouts ----
  const axisNote = h('p', { class: 'explain' });
  const specialNote = h('p', { class: 'warning', role: 'status' });
  const mainReadout = h('div', {}, axisNote, specialNote);

  const derivation = formula();
  const rodriguesFormula = formula();
  const coefficientNote = h('p', { class: 'value' });
  const formulaCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'aa-formula-heading' },
    h('h2', { id: 'aa-formula-heading', text: t('axisAngle.formula') }),
    h('p', { class: 'explain', text: t('axisAngle.derivationIntro') }),
    derivation.el,
    h('p', { class: 'explain', text: t('axisAngle.formulaIntro') }),
    rodriguesFormula.el,
    coefficientNote,
  );

  const matrixFormula = formula();
  const k2Formula = formula();
  const rvNote = h('p', { class: 'value' });
  const slipNote = h('p', { class: 'explain' });
  const matrixCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'aa-matrix-heading' },
    h('h2', { id: 'aa-matrix-heading', text: t('axisAngle.matrix') }),
    matrixFormula.el,
    rvNote,
    h('p', { text: t('axisAngle.k2Intro') }),
    k2Formula.el,
    slipNote,
  );

  const sameNote = h('p', {});
  const canonicalNote = h('p', { class: 'value' });
  const equivalenceReadout = h(
    'div',
    {},
    sameNote,
    canonicalNote,
    h('p', { class: 'explain', text: t('axisAngle.specialCases') }),
  );

  const betweenFormula = formula();
  const caseNote = h('p', { class: 'warning', role: 'status' });
  const digitsNote = h('p', { class: 'value' });
  const twistNote = h('p', { class: 'value' });
  const twistWhy = h('p', { class: 'explain' });
  const betweenReadout = h(
    'div',
    {},
    betweenFormula.el,
    caseNote,
    digitsNote,
    h('p', { class: 'explain', text: t('axisAngle.digitsWhy') }),
    twistNote,
    twistWhy,
  );

  // ---- TeX ----
  const tex = (x: number, digits = 4) => texNumber(x, lang, digits);
  /** `+ 0.5000` or `- 1.0000` (never `+ -1.0000`), for a coefficient after the first term. */
  const plus = (x: number) => (tex(x).startsWith('-') ? `- ${tex(-x)}` : `+ ${tex(x)}`);
  /** Tiny non-zero values in × 10ⁿ form, not as 0.0000 (the cross product of nearly parallel vectors). */
  const texSmall = (x: number) => texNumber(x, lang, 4, 'scientific'); // ‖u1×u2‖ of nearly parallel vectors is not 0
  const col = (v: readonly number[], number = tex) =>
    `\\begin{pmatrix}${v.map((x) => number(x)).join('\\\\')}\\end{pmatrix}`;
  const texAngle = (deg: number) =>
    angleUnit === 'deg' ? `${tex(deg, 2)}^\\circ` : `${tex(deg * DEG, 4)}\\,\\mathrm{rad}`;
  const matrix = (m: Mat3) => texMatrix(mat3.toRows(m), lang, 4);

  // ---- dragging u1 and u2 on the sphere (the typed fields do the same from the keyboard) ----
  const { camera } = viewport;
  let current: { state: State; derived: Derived } | null = null;
  let dragging: 'u1' | 'u2' | null = null;
  const raycaster = new THREE.Raycaster();
  const sphere = new THREE.Sphere(new THREE.Vector3(), SPHERE_RADIUS);
  /** The handle under the pointer: the tip of u1 or u2 nearest to it on screen, within GRAB_PX. */
  const handleAt = (at: PointerAt): 'u1' | 'u2' | null => {
    if (!camera || !current || current.state.view !== 'between') return null;
    let best: 'u1' | 'u2' | null = null,
      bestPx = GRAB_PX;
    for (const which of ['u1', 'u2'] as const) {
      const tip = new THREE.Vector3(...current.derived.between[which].unit)
        .multiplyScalar(SPHERE_RADIUS)
        .project(camera);
      const px = Math.hypot(((tip.x - at.ndc[0]) * at.size[0]) / 2, ((tip.y - at.ndc[1]) * at.size[1]) / 2);
      if (px < bestPx) [best, bestPx] = [which, px];
    }
    return best;
  };
  /** The point of the sphere under the pointer; off the sphere, the nearest point of its outline. */
  const pointOnSphere = (at: PointerAt): Vec3 => {
    raycaster.setFromCamera(new THREE.Vector2(...at.ndc), camera!);
    const hit =
      raycaster.ray.intersectSphere(sphere, new THREE.Vector3()) ??
      raycaster.ray.closestPointToPoint(sphere.center, new THREE.Vector3());
    return hit.normalize().toArray() as unknown as Vec3;
  };
  // a grabbed tip does not turn the view
  viewport.onDrag({
    grab: (at) => (dragging = handleAt(at)) !== null,
    move: (at) => {
      if (dragging) drag(dragging, pointOnSphere(at));
    },
    release: () => void (dragging = null),
    hover: (at) => handleAt(at) !== null,
  });

  const names = {
    par: 'v∥',
    perp: 'v⊥',
    prime: 'v′',
    cross: 'n×v',
    terms: ['cos θ v', 'sin θ n×v', '(1 − cos θ)(v·n) n'],
  } as const;

  return {
    stage,
    stageCard,
    formulaCard,
    matrixCard,
    mainReadout,
    equivalenceReadout,
    betweenReadout,
    update(state, d) {
      current = { state, derived: d };
      const view = state.view;
      const n = d.n.unit;
      const s = (p: Vec3) => vec3.scale(p, d.scale);
      const origin: Vec3 = [0, 0, 0];

      // ---- the scene ----
      parts.visible = view === 'parts';
      terms.visible = view === 'terms';
      betweenGroup.visible = view === 'between';
      if (view === 'parts') {
        axisLine.set([vec3.scale(n, -AXIS_HALF_LENGTH), vec3.scale(n, AXIS_HALF_LENGTH)]);
        nArrow.set(origin, vec3.scale(n, AXIS_HALF_LENGTH), tagged('n', n)); // to the line's end: v∥ lies along n too
        circle.set(d.circle);
        arc.set(d.arc);
        // θ beside the middle of its arc, a little outside the circle
        const centre = s(d.vPar);
        const middle = d.arc[Math.floor(d.arc.length / 2)]!;
        thetaTag.position.set(...vec3.add(centre, vec3.scale(vec3.sub(middle, centre), 1.18)));
        setText(thetaTag.element, `θ = ${angle(state.angleDeg, 1)}`);
        arrows.v.set(origin, s(d.v), tagged('v', d.v));
        arrows.par.set(origin, s(d.vPar), tagged(names.par, d.vPar));
        arrows.perp.set(origin, s(d.vPerp), tagged(names.perp, d.vPerp));
        arrows.cross.set(origin, s(d.nxv), tagged(names.cross, d.nxv));
        arrows.prime.set(origin, s(d.vPrime), tagged(names.prime, d.vPrime));
        radii.set([s(d.v), s(d.vPar), s(d.vPrime)]);
      } else if (view === 'terms') {
        const { centre, scale } = d.termsDrawing;
        const at = (p: Vec3) => vec3.scale(vec3.sub(p, centre), scale);
        let sum: Vec3 = origin;
        d.terms.forEach((term, i) => {
          const next = vec3.add(sum, term);
          termArrows[i]!.set(at(sum), at(next), `${names.terms[i]}\n${tuple(term)}`); // two lines: long names
          sum = next;
        });
        termsPrime.set(at(origin), at(d.vPrime), tagged(names.prime, d.vPrime));
      } else {
        const b = d.between;
        const tip1 = vec3.scale(b.u1.unit, SPHERE_RADIUS),
          tip2 = vec3.scale(b.u2.unit, SPHERE_RADIUS);
        u1Arrow.set(origin, tip1, tagged('u₁', b.u1.unit));
        u2Arrow.set(origin, tip2, tagged('u₂', b.u2.unit));
        u1Handle.position.set(...tip1);
        u2Handle.position.set(...tip2);
        minAxisLine.set([vec3.scale(b.axis, -AXIS_HALF_LENGTH), vec3.scale(b.axis, AXIS_HALF_LENGTH)]);
        minAxis.set(origin, vec3.scale(b.axis, AXIS_HALF_LENGTH), tagged('n', b.axis));
        betweenArc.set(b.arc);
        const middle = b.arc[Math.floor(b.arc.length / 2)]!;
        betweenTheta.position.set(...vec3.scale(middle, 1.12));
        setText(betweenTheta.element, `θ = ${angle(b.angleRad / DEG, 1)}`);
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
      }
      viewport.requestRender();
      viewport.describe(
        view === 'between'
          ? t('axisAngle.describeBetween', {
              u1: tuple(d.between.u1.unit),
              u2: tuple(d.between.u2.unit),
              angle: angle(d.between.angleRad / DEG),
              n: tuple(d.between.axis),
              twist: angle(state.twistDeg),
            })
          : t('axisAngle.describe', {
              v: tuple(d.v),
              angle: angle(state.angleDeg),
              n: tuple(n),
              prime: tuple(d.vPrime),
            }),
      );

      // ---- the legend ----
      const visible = new Set(legendFor[view]);
      for (const [key, row] of Object.entries(legend)) row.el.hidden = !visible.has(key as keyof typeof legend);
      const role = (key: MessageKey) => t(key);
      if (view === 'parts') {
        legend.n.set('n', n, role('axisAngle.legendN'));
        legend.v.set('v', d.v, role('axisAngle.legendV'));
        legend.par.set(names.par, d.vPar, role('axisAngle.legendPar'));
        legend.perp.set(names.perp, d.vPerp, role('axisAngle.legendPerp'));
        legend.cross.set(names.cross, d.nxv, role('axisAngle.legendCross'));
        legend.prime.set(names.prime, d.vPrime, role('axisAngle.legendPrime'));
      } else if (view === 'terms') {
        (['term0', 'term1', 'term2'] as const).forEach((key, i) =>
          legend[key].set(names.terms[i]!, d.terms[i]!, role(`axisAngle.legendTerm${i as 0 | 1 | 2}`)),
        );
        legend.prime.set(names.prime, d.vPrime, role('axisAngle.legendSum'));
      } else {
        legend.u1.set('u₁', d.between.u1.unit, role('axisAngle.legendU1'));
        legend.u2.set('u₂', d.between.u2.unit, role('axisAngle.legendU2'));
        legend.minAxis.set('n', d.between.axis, role('axisAngle.legendMinAxis'));
      }
      setText(
        scaleNote,
        view === 'terms'
          ? t('axisAngle.termsScale', { scale: formatMagnitude(d.termsDrawing.scale, lang, 3) })
          : view === 'parts' && d.scale !== 1
            ? t('axisAngle.scale', { scale: formatMagnitude(d.scale, lang, 3) })
            : '',
      );
      scaleNote.hidden = scaleNote.textContent === '';
      dragHint.hidden = view !== 'between';

      // ---- the main card ----
      setText(
        axisNote,
        d.n.normalized
          ? t('axisAngle.axisNormalized', {
              typed: tuple(state.axis),
              length: formatMagnitude(d.n.length, lang, 7),
              n: tuple(n),
            })
          : '',
      );
      axisNote.hidden = !d.n.normalized;
      setText(
        specialNote,
        d.special === 'identity'
          ? t('axisAngle.identity', { angle: angle(state.angleDeg) })
          : d.special === 'halfTurn'
            ? t('axisAngle.halfTurn', { angle: angle(state.angleDeg) })
            : '',
      );

      // ---- the formula and the derivation ----
      derivation.set(
        `\\begin{aligned}v_\\parallel &= (v\\cdot n)\\,n = ${tex(d.vDotN)}\\,${col(n)} = ${col(d.vPar)}\\\\` +
          `v_\\perp &= v - (v\\cdot n)\\,n = ${col(d.v)} - ${col(d.vPar)} = ${col(d.vPerp)}\\\\` +
          `v' &= v_\\parallel + \\cos\\theta\\,v_\\perp + \\sin\\theta\\,n\\times v_\\perp\\\\` +
          `&= ${col(d.vPar)} ${plus(d.cos)}\\,${col(d.vPerp)} ${plus(d.sin)}\\,${col(d.nxv)}\\\\` +
          `&= ${col(vec3.add(d.vPar, d.vPrimePerp))}\\end{aligned}`,
      );
      const k = d.oneMinusCos * d.vDotN;
      rodriguesFormula.set(
        `\\begin{aligned}v' &= \\cos\\theta\\,v + \\sin\\theta\\,n\\times v + (1-\\cos\\theta)(v\\cdot n)\\,n\\\\` +
          `&= ${tex(d.cos)}\\,${col(d.v)} ${plus(d.sin)}\\,${col(d.nxv)} ${plus(k)}\\,${col(n)}\\\\` +
          `&= ${col(d.terms[0])} + ${col(d.terms[1])} + ${col(d.terms[2])} = ${col(d.termsSum)}\\end{aligned}`,
      );
      setText(
        coefficientNote,
        t('axisAngle.coefficients', {
          angle: angle(state.angleDeg),
          cos: formatNumber(d.cos, lang, 4),
          sin: formatNumber(d.sin, lang, 4),
          oneMinusCos: formatNumber(d.oneMinusCos, lang, 4),
          dot: formatNumber(d.vDotN, lang, 4),
          k: formatNumber(k, lang, 4),
        }),
      );

      // ---- the matrix ----
      matrixFormula.set(
        `\\begin{aligned}R(n,\\theta) &= \\cos\\theta\\,I + \\sin\\theta\\,K + (1-\\cos\\theta)\\,n n^{\\mathsf T}\\\\` +
          `K &= \\begin{pmatrix}0&-n_z&n_y\\\\n_z&0&-n_x\\\\-n_y&n_x&0\\end{pmatrix} = ${matrix(d.K)}\\\\` +
          `n n^{\\mathsf T} &= ${matrix(d.nnT)}\\\\R &= ${matrix(d.R)}\\\\R\\,v &= ${col(d.Rv)}\\end{aligned}`,
      );
      setText(
        rvNote,
        t('axisAngle.rv', { rv: tuple(d.Rv), prime: tuple(d.vPrime), diff: formatMagnitude(d.rvDiff, lang, 2) }),
      );
      k2Formula.set(
        `\\begin{aligned}K^2 &= n n^{\\mathsf T} - I = ${matrix(d.K2)}\\\\R &= I + \\sin\\theta\\,K + (1-\\cos\\theta)\\,K^2\\end{aligned}`,
      );
      setText(
        slipNote,
        t('axisAngle.slip', {
          error: formatMagnitude(d.k2Error, lang, 2),
          diff: formatMagnitude(d.formsDiff, lang, 2),
          det: formatNumber(d.slideMixDet, lang, 4),
        }),
      );

      // ---- equivalences ----
      setText(
        sameNote,
        t('axisAngle.same', {
          n: tuple(n),
          angle: angle(state.angleDeg),
          minusN: tuple(vec3.scale(n, -1)),
          minusAngle: angle(-state.angleDeg),
          plus: angle(otherTurnDeg(state.angleDeg)),
          diff1: formatMagnitude(d.oppositeDiff, lang, 2),
          diff2: formatMagnitude(d.otherTurnDiff, lang, 2),
        }),
      );
      setText(
        canonicalNote,
        d.special === 'identity'
          ? t('axisAngle.canonicalIdentity')
          : t('axisAngle.canonical', {
              n: tuple(d.canonical.axis),
              angle: angle(d.canonical.angleDeg),
              half: angle(180, 0),
            }),
      );

      // ---- u1 → u2 ----
      const b = d.between;
      const radians = (x: number) => formatMagnitude(x, lang, 16);
      const slideAxis = b.slideAxis
        ? `\\frac{1}{${texSmall(b.crossLength)}}\\,${col(b.cross, texSmall)} = ${col(b.slideAxis)}`
        : '\\frac{0}{0}';
      betweenFormula.set(
        `\\begin{aligned}n &= \\frac{u_1\\times u_2}{\\lVert u_1\\times u_2\\rVert} = ${slideAxis}\\\\` +
          `\\theta &= \\arccos(u_1\\cdot u_2) = \\arccos(${tex(b.dot)}) = ${texAngle(b.acosRad / DEG)}\\end{aligned}`,
      );
      const caseKey: Partial<Record<typeof b.case, MessageKey>> = {
        equal: 'axisAngle.caseEqual',
        opposite: 'axisAngle.caseOpposite',
        nearlyOpposite: 'axisAngle.caseNearlyOpposite',
        nearlyParallel: 'axisAngle.caseNearlyParallel',
      };
      const key = caseKey[b.case];
      // × 10ⁿ when tiny: a nearly parallel θ never reads 0.000000°
      setText(
        caseNote,
        key ? t(key, { n: tuple(b.axis), angle: formatAngle(b.angleRad / DEG, lang, angleUnit, 6, 'scientific') }) : '',
      );
      setText(
        digitsNote,
        t('axisAngle.digits', {
          acos: radians(b.acosRad),
          atan2: radians(b.atan2Rad),
          app: radians(b.angleRad),
          relative: formatMagnitude(b.acosRelative, lang, 2),
          verdict:
            b.acosLost === 0
              ? t('axisAngle.digitsNone')
              : t('axisAngle.digitsLost', { lost: b.acosLost, kept: 16 - b.acosLost }),
        }),
      );
      setText(twistWhy, t(TWIST_WHY[b.twistEffect]));
      setText(
        twistNote,
        t('axisAngle.twist', {
          twist: angle(state.twistDeg),
          turn: angle(b.turnRad / DEG),
          carried: tuple(b.image),
          u2: tuple(b.u2.unit),
          error: formatMagnitude(b.imageError, lang, 2),
          axis: `${'xyz'[b.frameAxis.index]}′`,
          image: tuple(b.frameAxis.image),
        }),
      );
    },
  };
}
