/**
 * State → four bodies side by side on one scene (matrix lerp, Euler lerp, LERP, SLERP, each on its
 * unit sphere with the path of one body point), the numbers at t, the plots over t, the shortest path
 * and SLERP's formula with its numbers.
 */
import * as THREE from 'three';
import { createViewport, homeScreenBasis } from '../../render/viewport';
import { disposeObject, glassSphere, label, marker, rotatedBody, tracedPoint } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { arcballControl } from '../../render/arcball-control';
import { mat3ToThreeMatrix4, vec3ToThree } from '../../interop/three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { plot } from '../../ui/plot';
import { METHOD_COLOURS, methodTag } from '../../ui/palette';
import { texMatrix, texNumber } from '../../ui/tex';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, listSeparator, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, vec3, type Quat, type Vec3 } from '../../math';
import { METHODS, SAMPLES, TIP, perMethod, withEndTurned, type Derived, type Method, type State } from './state';

const DEG = Math.PI / 180;
const BODY_SCALE = 0.55; // the body and its frame inside the unit sphere
/** Where each method sits on screen (right, up), in units of the scene: a 2×2 grid facing the home view. */
const SLOTS: Readonly<Record<Method, readonly [number, number]>> = {
  matrix: [-1.25, 1.3],
  euler: [1.25, 1.3],
  lerp: [-1.25, -1.3],
  slerp: [1.25, -1.3],
};
export const METHOD_COLOUR: Readonly<Record<Method, string>> = {
  matrix: METHOD_COLOURS.componentwise,
  euler: METHOD_COLOURS.eulerLerp,
  lerp: METHOD_COLOURS.nlerp,
  slerp: METHOD_COLOURS.slerp,
};
export const METHOD_NAME: Readonly<Record<Method, MessageKey>> = {
  matrix: 'interp.matrix',
  euler: 'interp.euler',
  lerp: 'interp.lerp',
  slerp: 'interp.slerp',
};
/** The names over the four spheres and in the table: short enough for two side by side, and for a compact embed. */
const METHOD_LABEL: Readonly<Record<Method, MessageKey>> = {
  matrix: 'interp.matrixLabel',
  euler: 'interp.eulerLabel',
  lerp: 'interp.lerp',
  slerp: 'interp.slerp',
};
const FAINT_SLERP = new THREE.Color(METHOD_COLOURS.slerp).lerp(new THREE.Color(0xffffff), 0.6).getHex();
const OTHER_WAY = 0x6b7280;
/** Ticks along each path every 0.1 of t: their spacing is the method's speed. */
const TICK_EVERY = SAMPLES / 10;

interface Slot {
  readonly group: THREE.Group;
  readonly body: THREE.Group;
  readonly path: ReturnType<typeof trace>;
  readonly faint: ReturnType<typeof trace> | null;
  readonly ticks: THREE.Points;
  readonly dot: THREE.Mesh;
}

function createSlot(method: Method, name: string, position: THREE.Vector3): Slot {
  const colour = new THREE.Color(METHOD_COLOUR[method]).getHex();
  const group = new THREE.Group();
  group.position.copy(position);
  const sphere = glassSphere();
  const body = rotatedBody();
  body.matrixAutoUpdate = false;
  // its frame's x′ y′ z′ names, four times over, would hide the paths: the coloured arrows say it
  for (const tag of body.children.filter((o) => o instanceof CSS2DObject)) disposeObject(tag);
  const tip = tracedPoint(0, 1 / BODY_SCALE, 0x5a6270);
  tip.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), vec3ToThree(TIP));
  body.add(tip);
  const path = trace(colour);
  const faint = method === 'slerp' ? null : trace(FAINT_SLERP);
  const ticks = new THREE.Points(
    new THREE.BufferGeometry(),
    new THREE.PointsMaterial({ color: colour, size: 6, sizeAttenuation: false }),
  );
  ticks.frustumCulled = false;
  const dot = marker(colour, 0.075);
  const tag = label(name, 'method');
  tag.element.style.color = METHOD_COLOUR[method];
  tag.position.set(0, 1.2, 0);
  group.add(sphere, body, path.line, ...(faint ? [faint.line] : []), ticks, dot, tag);
  return { group, body, path, faint, ticks, dot };
}

export interface View {
  readonly stage: HTMLElement;
  /** The t scrubber goes under the view, with the numbers at t. */
  readonly scrubberSlot: HTMLElement;
  readonly plots: HTMLElement;
  readonly shortestReadout: HTMLElement;
  readonly slerpCard: HTMLElement;
  readonly numbersCard: HTMLElement;
  /** Under the ends' inputs: their angles within the sliders' ranges, when the typed ones are not. */
  readonly canonicalNote: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const fmt = (x: number, d = 3) => formatNumber(x, lang, d);
  const angle = (deg: number, digits = 1) => formatAngle(deg, lang, angleUnit, digits);
  const toUnit = angleUnit === 'rad' ? DEG : 1;
  const name = (m: Method) => t(METHOD_NAME[m]);

  const viewport = createViewport(t, 2.6);
  const { right, up } = homeScreenBasis();
  const slots = perMethod((m) => {
    const [r, u] = SLOTS[m];
    const slot = createSlot(m, t(METHOD_LABEL[m]), right.clone().multiplyScalar(r).add(up.clone().multiplyScalar(u)));
    viewport.scene.add(slot.group);
    return slot;
  });
  // at t = 0 every body shows R1 and at t = 1 R2: there, dragging any of them turns that end (the ArcBall)
  let shownEnds: { t: number; q1: Quat; q2: Quat } | null = null;
  const atEnd = () => shownEnds !== null && (shownEnds.t === 0 || shownEnds.t === 1);
  for (const m of METHODS) {
    arcballControl(viewport, {
      center: slots[m].group.position.toArray(),
      radius: 1,
      enabled: atEnd,
      orientation: () => (shownEnds!.t === 0 ? shownEnds!.q1 : shownEnds!.q2),
      onTurn: (next) => ctx.setState(withEndTurned(ctx.getState(), shownEnds!.t === 0 ? 'from' : 'to', next)),
    });
  }
  const otherWay = trace(OTHER_WAY, true); // in the SLERP slot: the way round not taken, when q1 · q2 < 0
  slots.slerp.group.add(otherWay.line);
  const bodyMatrix = new THREE.Matrix4();
  const scale = new THREE.Matrix4().makeScale(BODY_SCALE, BODY_SCALE, BODY_SCALE);

  const speedUnit = t(angleUnit === 'rad' ? 'interp.perTRad' : 'interp.perTDeg');
  const speedUnitShort = angleUnit === 'rad' ? 'rad/t' : '°/t';
  // under the view: t, and each method at t in one row, its name in its colour
  const scrubberSlot = h('div', {});
  const rows = perMethod((m) => {
    const cells = {
      angle: h('td', { class: 'value' }),
      speed: h('td', { class: 'value' }),
      turn: h('td', { class: 'value' }),
    };
    const row = h(
      'tr',
      {},
      h('th', { scope: 'row' }, methodTag(t(METHOD_LABEL[m]), METHOD_COLOUR[m])),
      cells.angle,
      cells.speed,
      cells.turn,
    );
    return { row, ...cells };
  });
  const atHeading = h('caption', { class: 'sr-only' }); // the t field above says it to the eye
  const column = (key: MessageKey, vars?: Record<string, string>) => h('th', { scope: 'col', text: t(key, vars) });
  const table = h(
    'table',
    { class: 'interp-methods' },
    atHeading,
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        column('interp.method'),
        column('interp.angleFromStart'),
        column('interp.speed', { unit: speedUnitShort }),
        column('interp.totalTurn'),
      ),
    ),
    h('tbody', {}, ...METHODS.map((m) => rows[m].row)),
  );
  const matrixAtT = h('p', { class: 'explain matrix-at' }); // a compact embed leaves it to the picture
  const jumpNote = h('p', { class: 'explain' });
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h('div', { class: 'card' }, scrubberSlot, table, jumpNote, matrixAtT),
  );
  const canonicalNote = h('div', { class: 'explain' });

  // plots over t
  const angleUnitText = angleUnit === 'rad' ? 'rad' : '°';
  const series = METHODS.map((m) => ({ label: name(m), color: METHOD_COLOUR[m] }));
  const speedPlot = plot({
    title: t('interp.speedPlot'),
    xLabel: 't',
    yLabel: `ω (${speedUnit})`,
    series,
    t,
    lang,
    digits: 1,
    yRange: [0, 1],
  });
  const anglePlot = plot({
    title: t('interp.anglePlot'),
    xLabel: 't',
    yLabel: `θ(t) (${angleUnitText})`,
    series,
    t,
    lang,
    digits: 1,
    yRange: [0, 10 * toUnit],
  });
  const matrixPlot = plot({
    title: t('interp.matrixPlot'),
    xLabel: 't',
    yLabel: t('interp.matrixPlotY'),
    t,
    lang,
    digits: 3,
    yRange: [0, 1],
    series: [
      { label: t('interp.detSeries'), color: METHOD_COLOURS.componentwise },
      { label: t('interp.orthogonality'), color: METHOD_COLOURS.reference, dash: [6, 4] },
    ],
  });
  const plots = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'interp-plots-heading' },
    h('h2', { id: 'interp-plots-heading', text: t('interp.plots') }),
    h('p', { class: 'explain', text: t('interp.plotsIntro') }),
    speedPlot.el,
    anglePlot.el,
    matrixPlot.el,
  );

  // the shortest path
  const dotLine = h('p', { class: 'value' });
  const bothWays = h('p', {});
  const takenWay = h('p', { class: 'warning', role: 'status' });
  const shortestReadout = h(
    'div',
    {},
    dotLine,
    bothWays,
    takenWay,
    h('pre', {
      class: 'code',
      'aria-label': t('interp.codeLabel'),
      text: 'if dot(q1, q2) < 0:\n    q2 = −q2\nq(t) = SLERP(q1, q2, t)',
    }),
    h('p', { class: 'explain', text: t('interp.minusQ') }),
    h('p', { class: 'explain', text: t('interp.notAffected') }),
  );
  const minusDet = h('p', { class: 'value' });
  shortestReadout.append(minusDet);

  // SLERP's formula with its numbers, and the same on the manifold
  const slerpFormula = formula();
  const slerpNote = h('p', { class: 'explain' });
  const manifoldFormula = formula();
  const manifoldNote = h('p', { class: 'value' });
  const slerpCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'interp-slerp-heading' },
    h('h2', { id: 'interp-slerp-heading', text: t('interp.slerpHeading') }),
    slerpFormula.el,
    slerpNote,
    h('p', { text: t('interp.manifoldIntro') }),
    manifoldFormula.el,
    manifoldNote,
  );

  // the numbers at t: each method's quaternion (the matrix lerp: M(t) itself)
  const numbersIntro = h('p', {});
  const matrixFormula = formula();
  const matrixNote = h('p', { class: 'value' });
  const quatLines = perMethod(() => h('p', { class: 'value' })); // the matrix lerp's is its matrix, above
  const eulerLine = h('p', { class: 'value' });
  const numbersCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'interp-numbers-heading' },
    h('h2', { id: 'interp-numbers-heading', text: t('interp.numbers') }),
    numbersIntro,
    h('h3', { style: `color: ${METHOD_COLOUR.matrix}`, text: name('matrix') }),
    matrixFormula.el,
    matrixNote,
    h('p', { class: 'explain', text: t('interp.lectureSlip') }),
    h('h3', { style: `color: ${METHOD_COLOUR.euler}`, text: name('euler') }),
    eulerLine,
    quatLines.euler,
    h('h3', { style: `color: ${METHOD_COLOUR.lerp}`, text: name('lerp') }),
    quatLines.lerp,
    h('h3', { style: `color: ${METHOD_COLOUR.slerp}`, text: name('slerp') }),
    quatLines.slerp,
  );

  let shownCurves: Derived['curves'] | null = null;
  const tickPoints = (points: readonly Vec3[]) =>
    new THREE.Float32BufferAttribute(points.filter((_, i) => i % TICK_EVERY === 0).flat(), 3);
  const quatText = (q: readonly number[] | null) => (q === null ? t('interp.undefined') : formatTuple(q, lang, 4));
  const orUndefined = (x: number | null, f: (x: number) => string) => (x === null ? t('interp.undefined') : f(x));
  const angleTuple = (deg: readonly number[]) => `(${deg.map((x) => angle(x)).join(listSeparator(lang))})`;

  return {
    stage,
    scrubberSlot,
    plots,
    shortestReadout,
    slerpCard,
    numbersCard,
    canonicalNote,
    update(state, d) {
      const { at, curves, ends } = d;
      shownEnds = { t: state.t, q1: ends.q1, q2: ends.q2 };
      if (curves !== shownCurves) {
        // only when the ends change: scrubbing t hands back the same curves
        shownCurves = curves;
        for (const m of METHODS) {
          slots[m].path.set(curves.paths[m]);
          slots[m].faint?.set(curves.paths.slerp);
          slots[m].ticks.geometry.setAttribute('position', tickPoints(curves.paths[m]));
        }
        otherWay.set(curves.otherSlerpPath);
        otherWay.line.visible = !ends.shortAlready;
        const inUnit = (ys: readonly (number | null)[]) => ys.map((y) => (y === null ? null : y * toUnit));
        speedPlot.setData(
          curves.ts,
          METHODS.map((m) => inUnit(curves.speedDeg[m])),
        );
        anglePlot.setData(
          curves.ts,
          METHODS.map((m) => inUnit(curves.angleDeg[m])),
        );
        matrixPlot.setData(curves.ts, [curves.det, curves.orthogonalityError]);
      }
      speedPlot.setCursor(state.t);
      anglePlot.setCursor(state.t);
      matrixPlot.setCursor(state.t);

      // the bodies: the matrix lerp's is M(t) as it is (it shrinks and shears), the others their rotation
      for (const m of METHODS) {
        const M = m === 'matrix' ? at.M : mat3.fromQuat(at.q[m] ?? at.q.slerp!);
        slots[m].body.matrix.copy(bodyMatrix.copy(mat3ToThreeMatrix4(M)).multiply(scale));
        slots[m].body.matrixWorldNeedsUpdate = true;
        slots[m].dot.position.set(...at.points[m]);
      }
      viewport.requestRender();
      viewport.describe(
        t('interp.describe', {
          t: fmt(state.t, 2),
          det: fmt(at.det, 3),
          euler: orUndefined(at.angleDeg.euler, angle),
          lerp: orUndefined(at.angleDeg.lerp, angle),
          slerp: orUndefined(at.angleDeg.slerp, angle),
        }),
      );

      setText(atHeading, t('interp.atT', { t: fmt(state.t, 2) }));
      for (const m of METHODS) {
        const r = rows[m];
        setText(r.angle, orUndefined(at.angleDeg[m], angle));
        setText(
          r.speed,
          orUndefined(at.speedDeg[m], (x) => formatNumber(x * toUnit, lang, angleUnit === 'rad' ? 3 : 1)),
        );
        setText(r.turn, angle(curves.totalTurnDeg[m]));
      }
      const jumps = METHODS.flatMap((m) => {
        const jump = curves.jump[m];
        return jump === null
          ? []
          : [
              t('interp.jump', {
                method: name(m),
                jump: angle(jump.turnDeg),
                from: fmt(jump.fromT, 2),
                to: fmt(jump.toT, 2),
              }),
            ];
      });
      setText(jumpNote, jumps.join(' '));
      jumpNote.hidden = jumps.length === 0;
      setText(
        matrixAtT,
        t(at.isRotation ? 'interp.matrixNoteRotation' : 'interp.matrixNote', {
          det: fmt(at.det, 3),
          error: formatMagnitude(at.orthogonalityError, lang, 3),
        }),
      );
      const canonical = (['from', 'to'] as const).flatMap((end) => {
        const c = ends.canonicalDeg[end];
        return c === null
          ? []
          : [
              t(end === 'from' ? 'interp.canonicalFrom' : 'interp.canonicalTo', {
                typed: angleTuple(end === 'from' ? state.fromDeg : state.toDeg),
                canonical: angleTuple(c),
              }),
            ];
      });
      canonicalNote.replaceChildren(...canonical.map((text) => h('p', { text })));

      // shortest path
      const theta = ends.thetaDeg;
      // a q1 · q2 that 4 decimals would show as 0 is shown in × 10ⁿ form: its sign decides the sentences below
      setText(
        dotLine,
        t('interp.dot', {
          dot: formatNumber(ends.dot, lang, 4, 'scientific'),
          q1: formatTuple(ends.q1, lang, 4),
          q2: formatTuple(ends.q2, lang, 4),
        }),
      );
      setText(
        bothWays,
        ends.shortAlready
          ? t('interp.oneWay', { theta: angle(theta) })
          : t('interp.bothWays', { long: angle(360 - theta), theta: angle(theta) }),
      );
      setText(
        takenWay,
        ends.way === null
          ? ''
          : t(ends.way === 'short' ? 'interp.takesShort' : 'interp.takesLong', {
              long: angle(360 - theta),
              theta: angle(theta),
            }),
      );
      setText(minusDet, t('interp.minusDet', { det: fmt(ends.minusR2Det, 3) }));

      // SLERP's formula with its numbers
      const texAngle = (deg: number) =>
        angleUnit === 'deg' ? `${texNumber(deg, lang, 1)}^\\circ` : `${texNumber(deg * DEG, lang, 3)}\\,\\mathrm{rad}`;
      const q2Tex = ends.flipped ? '(-q_2)' : 'q_2';
      const [w1, w2] = at.weights;
      const omegaDeg = ends.omegaRad / DEG;
      slerpFormula.set(
        '\\begin{aligned}' +
          `q(t) &= \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\,q_1 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\,${q2Tex}\\\\` +
          `\\cos\\Omega &= q_1\\cdot ${q2Tex} = ${texNumber(Math.cos(ends.omegaRad), lang, 4)},\\quad \\Omega = ${texAngle(omegaDeg)}\\\\` +
          `q(${texNumber(state.t, lang, 2)}) &= ${texNumber(w1, lang, 4)}\\,q_1 + ${texNumber(w2, lang, 4)}\\,${q2Tex}` +
          '\\end{aligned}',
      );
      setText(
        slerpNote,
        ends.omegaZero
          ? t('interp.omegaZero')
          : t('interp.slerpNote', { omega: angle(omegaDeg), twice: angle(2 * omegaDeg) }),
      );
      const { axis, angle: logAngleRad } = ends.log;
      manifoldFormula.set(
        '\\begin{aligned}' +
          'R_1 \\exp\\!\\big(t \\log(R_1^{\\mathsf T} R_2)\\big) &= R_1\\,R_{n}(t\\,\\theta)\\\\' +
          `n = ${formatTupleTex(axis, lang)},\\ \\theta &= ${texAngle(logAngleRad / DEG)}` +
          // the exported TeX carries the note's caveat: the SLERP shown turns the other way round, 2Ω = 360° − θ
          (at.manifoldIs === 'long'
            ? `\\\\ \\text{SLERP } q_1 \\to q_2:\\ 2\\Omega &= ${texAngle(2 * omegaDeg)} = ${angleUnit === 'deg' ? '360^\\circ' : '2\\pi'} - \\theta`
            : '') +
          '\\end{aligned}',
      );
      const manifoldKey = (
        { same: 'interp.manifoldSame', long: 'interp.manifoldShort', halfTurn: 'interp.manifoldHalfTurn' } as const
      )[at.manifoldIs];
      setText(manifoldNote, t(manifoldKey, { difference: formatMagnitude(at.manifoldDifference, lang, 2) }));

      // the numbers at t
      setText(numbersIntro, t('interp.numbersIntro', { t: fmt(state.t, 2) }));
      matrixFormula.set(
        `M(${texNumber(state.t, lang, 2)}) = (1-t)\\,R_1 + t\\,R_2 = ${texMatrix(mat3.toRows(at.M), lang, 3)}`,
      );
      setText(
        matrixNote,
        t('interp.matrixNumbers', {
          det: fmt(at.det, 4),
          error: formatMagnitude(at.orthogonalityError, lang, 3),
          length: fmt(vec3.length(at.points.matrix), 3),
        }),
      );
      setText(eulerLine, t('interp.eulerAngles', { angles: angleTuple(at.eulerDeg) }));
      for (const m of ['euler', 'lerp', 'slerp'] as const) setText(quatLines[m], `q(t) = ${quatText(at.q[m])}`);
    },
  };
}

/** A unit axis as a TeX tuple (the list separator of the language). */
function formatTupleTex(v: Vec3, lang: 'fr' | 'en'): string {
  return `(${v.map((x) => texNumber(x, lang, 3)).join(lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;
}
