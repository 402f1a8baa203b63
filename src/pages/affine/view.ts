/**
 * State → three lanes side by side (naive lerp, the seven steps, rigid), each with the key frames as
 * ghosts, an onion skin and the body at M(t); the M(t) of each as numbers; the seven steps with their
 * values; the polar decomposition by SVD and by the iteration; det over t; the order of operations.
 */
import * as THREE from 'three';
import { createViewport, homeScreenBasis } from '../../render/viewport';
import { label, marker } from '../../render/objects';
import { trace } from '../../render/gimbal';
import { mat4ToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texColumn, texMatrix, texNumber } from '../../ui/tex';
import { formatMatrix } from '../../ui/readout';
import { plot } from '../../ui/plot';
import { METHOD_COLOURS, methodTag } from '../../ui/palette';
import { siblingHref } from '../../ui/links';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, mat4, type Mat3, type Mat4 } from '../../math';
import {
  METHODS,
  NOSE,
  ONION_T,
  type DetPath,
  type DetShape,
  type Derived,
  type IterationPhase,
  type Method,
  type PolarReading,
  type State,
  type StepKind,
} from './state';

const VERDICT = { inside: 'affine.verdictInside', flat: 'affine.verdictFlat' } as const;
const POLAR_NOTE: Record<PolarReading, MessageKey> = {
  positive: 'affine.polarPositive',
  negative: 'affine.polarNegative',
  negativeTie: 'affine.polarNegativeTie',
  rank2: 'affine.polarRank2',
  rank1: 'affine.polarRank1',
  rank0: 'affine.polarRank0',
};
const POLAR_WARNING: Record<PolarReading, MessageKey | null> = {
  positive: null,
  negative: 'affine.polarNegativeWarning',
  negativeTie: 'affine.polarNegativeWarning',
  rank2: 'affine.polarRank2Warning',
  rank1: 'affine.polarRank1Warning',
  rank0: 'affine.polarRank0Warning',
};
const PHASE: Record<StepKind, MessageKey> = {
  grows: 'affine.phaseGrows',
  slower: 'affine.phaseSlower',
  halves: 'affine.phaseHalves',
  faster: 'affine.phaseFaster',
  squares: 'affine.phaseSquares',
  rounding: 'affine.phaseRounding',
};
/** The naive lerp's det, keys both positive: the shape of its dip. */
const NAIVE_POSITIVE: Record<DetShape, MessageKey> = {
  constant: 'affine.detNaiveConstant',
  crosses: 'affine.detCrosses',
  touches: 'affine.detTouches',
  positive: 'affine.detPositive',
  negative: 'affine.detNaiveSignStays',
};
/** A key with det ≤ 0: where each det goes, from t = 0 to t = 1. */
const NAIVE_SIGN: Record<DetShape, MessageKey> = {
  constant: 'affine.detNaiveConstant',
  crosses: 'affine.detNaiveSignCrosses',
  touches: 'affine.detNaiveSignTouches',
  positive: 'affine.detNaiveSignStays',
  negative: 'affine.detNaiveSignStays',
};
const STEPS_SIGN: Record<DetShape, MessageKey> = {
  constant: 'affine.detStepsConstant',
  crosses: 'affine.detStepsSignCrosses',
  touches: 'affine.detStepsSignTouches',
  positive: 'affine.detStepsSignStays',
  negative: 'affine.detStepsSignStays',
};
export const METHOD_COLOUR: Record<Method, string> = {
  naive: METHOD_COLOURS.componentwise,
  steps: METHOD_COLOURS.slerp,
  rigid: METHOD_COLOURS.rigid,
};
export const METHOD_NAME: Record<Method, MessageKey> = {
  naive: 'affine.naive',
  steps: 'affine.steps',
  rigid: 'affine.rigid',
};
const METHOD_WHAT: Record<Method, MessageKey> = {
  naive: 'affine.naiveWhat',
  steps: 'affine.stepsWhat',
  rigid: 'affine.rigidWhat',
};
const LANE_SPACING = 3.6;
const LANE_SCALE = 1.05;
const BOX: [number, number, number] = [1.5, 0.5, 1.0];

const rows3 = (m: Mat3) => mat3.toRows(m);
const rows4 = (m: Mat4) => mat4.toRows(m);

/**
 * The body: a box with an orange nose, drawn as any 4×4 makes it (both faces lit: a reflection turns it inside out).
 */
function body(color: string): THREE.Group {
  const group = new THREE.Group();
  group.matrixAutoUpdate = false;
  const tint = new THREE.Color(color).lerp(new THREE.Color(0xffffff), 0.7);
  const box = new THREE.Mesh(
    new THREE.BoxGeometry(...BOX),
    new THREE.MeshStandardMaterial({ color: tint, roughness: 0.6, side: THREE.DoubleSide }),
  );
  const nose = new THREE.Mesh(
    new THREE.BoxGeometry(0.12, BOX[1], BOX[2]),
    new THREE.MeshStandardMaterial({ color: 0xe69f00, roughness: 0.5, side: THREE.DoubleSide }),
  );
  nose.position.x = BOX[0] / 2 + 0.06;
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry), new THREE.LineBasicMaterial({ color }));
  group.add(box, nose, edges);
  return group;
}

/** The box's edges only: a key frame's ghost or a step of the onion skin. */
function outline(color: THREE.ColorRepresentation): THREE.LineSegments {
  const edges = new THREE.LineSegments(
    new THREE.EdgesGeometry(new THREE.BoxGeometry(...BOX)),
    new THREE.LineBasicMaterial({ color }),
  );
  edges.matrixAutoUpdate = false;
  return edges;
}

const setMatrix = (o: THREE.Object3D, m: Mat4) => {
  o.matrix.copy(mat4ToThree(m));
  o.matrixWorldNeedsUpdate = true;
};

export interface View {
  readonly stage: HTMLElement;
  /** Where the controls put the t scrubber: the first thing of the stage's card. */
  readonly scrubSlot: HTMLElement;
  readonly steps: HTMLElement;
  readonly polarReadout: HTMLElement;
  readonly detCard: HTMLElement;
  readonly orderCard: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const fmt = (x: number, d = 3) => formatNumber(x, lang, d);
  /** A number a sentence's claim rests on (det > 0, positive definite): a tiny non-zero one is never shown as 0. */
  const fmtClaim = (x: number, d = 3) => formatNumber(x, lang, d, 'scientific');
  const tuple = (v: readonly number[], d = 3) => formatTuple(v, lang, d);
  const mag = (x: number) => formatMagnitude(x, lang, 2);
  const tex = (m: Mat3) => texMatrix(rows3(m), lang, 3);
  /** Two matrices side by side must fit a 460 px card: 2 decimals there. */
  const tex2 = (m: Mat3) => texMatrix(rows3(m), lang, 2);
  const texVec = (v: readonly number[], d = 3) => texColumn(v, lang, d);

  // ---- the scene: three lanes, left to right on the home view's screen
  const viewport = createViewport(t, 3.4);
  const { right } = homeScreenBasis();
  const lanes = METHODS.map((method, k) => {
    const group = new THREE.Group();
    group.position
      .copy(right)
      .multiplyScalar((k - 1) * LANE_SPACING)
      .add(new THREE.Vector3(0, -0.2, 0));
    group.scale.setScalar(LANE_SCALE);
    const colour = METHOD_COLOUR[method];
    const ghosts = [outline(0x8a9099), outline(0x8a9099)];
    const onion = ONION_T.map(() => outline(new THREE.Color(colour).lerp(new THREE.Color(0xffffff), 0.55)));
    const moving = body(colour);
    const path = trace(new THREE.Color(colour).getHex());
    const tip = marker(new THREE.Color(colour).getHex(), 0.07);
    const name = label('', 'method');
    name.element.style.color = colour;
    name.position.set(0, k === 1 ? 2.3 : -1.25, 0); // the middle lane's name above: at 1024 px the three would touch
    group.add(...ghosts, ...onion, moving, path.line, tip, name);
    viewport.scene.add(group);
    return { method, ghosts, onion, moving, path, tip, name };
  });
  // the key frames named once, in the first lane
  const keyLabels = [label('M₁', 'key'), label('M₂', 'key')];
  lanes[0]!.moving.parent!.add(...keyLabels);

  // ---- the stage's card: t, and each method's M(t) as numbers, named in its colour
  const scrubSlot = h('div', {});
  const methodRows = METHODS.map((method) => {
    const name = methodTag(t(METHOD_NAME[method]), METHOD_COLOUR[method]);
    const det = h('span', { class: 'value' });
    const matrix = h('pre', {
      class: 'matrix-code method-matrix secondary',
      tabindex: 0,
      'aria-label': t('affine.matrixAt', { method: t(METHOD_NAME[method]) }),
    });
    const what = h('p', { class: 'explain', text: t(METHOD_WHAT[method]) });
    return {
      method,
      det,
      matrix,
      el: h(
        'div',
        { class: 'method-readout', 'data-method': method },
        h('p', { class: 'method-head' }, name, ' ', det),
        matrix,
        what,
      ),
    };
  });
  const verdict = h('p', { class: 'warning secondary', role: 'status' }); // a compact embed has the lanes' det
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h(
      'section',
      { class: 'card', 'aria-labelledby': 'methods-heading' },
      h('h2', { id: 'methods-heading', class: 'sr-only', text: t('affine.methods') }),
      scrubSlot,
      h('div', { class: 'affine-methods' }, ...methodRows.map((r) => r.el)),
      verdict,
    ),
  );

  // ---- the seven steps
  const stepTitles: MessageKey[] = [
    'affine.step1',
    'affine.step2',
    'affine.step3',
    'affine.step4',
    'affine.step5',
    'affine.step6',
    'affine.step7',
  ];
  const stepFormulas = stepTitles.map(() => formula());
  const stepNotes = stepTitles.map(() => h('p', { class: 'value' }));
  const shortcutNote = h('p', { class: 'explain' });
  const shortcutWarning = h('p', { class: 'warning' });
  const slerpNote = h('p', { class: 'explain' });
  const checkNote = h('p', { class: 'value' });
  const steps = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'steps-heading' },
    h('h2', { id: 'steps-heading', text: t('affine.stepsHeading') }),
    h('p', { class: 'explain', text: t('affine.stepsIntro') }),
    h(
      'ol',
      { class: 'steps' },
      ...stepTitles.map((key, i) =>
        h(
          'li',
          {},
          h('p', { class: 'step-title', text: t(key) }),
          stepNotes[i]!,
          stepFormulas[i]!.el,
          ...(i === 3 ? [shortcutNote, shortcutWarning] : i === 4 ? [slerpNote] : i === 6 ? [checkNote] : []),
        ),
      ),
    ),
  );

  // ---- the polar decomposition, two ways
  const svdIntro = h('p', {});
  const svdFormula = formula();
  const polarFormula = formula();
  const polarNote = h('p', { class: 'explain' });
  const polarWarning = h('p', { class: 'warning' });
  const iterIntro = h('p', {});
  const iterBody = h('tbody');
  const iterTable = h(
    'table',
    { class: 'iter-table' },
    h('caption', { text: t('affine.iterCaption') }),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: 'i' }),
        h('th', { scope: 'col', text: t('affine.iterToLimit') }),
        h('th', { scope: 'col', text: t('affine.iterOrthogonality') }),
        h('th', { scope: 'col', text: 'det Rᵢ' }),
      ),
    ),
    iterBody,
  );
  const iterNote = h('p', { class: 'explain' });
  const polarReadout = h(
    'div',
    {},
    h('h3', { text: t('affine.svdHeading') }),
    svdIntro,
    svdFormula.el,
    polarFormula.el,
    polarNote,
    polarWarning,
    h('h3', { text: t('affine.iterHeading') }),
    iterIntro,
    h('div', { class: 'iter-scroll' }, iterTable),
    iterNote,
  );

  // ---- det over t
  const detPlot = plot({
    title: t('affine.detPlot'),
    xLabel: 't',
    yLabel: 'det M(t)',
    t,
    lang,
    digits: 3,
    yRange: [0, 1],
    series: METHODS.map((m) => ({
      label: t(METHOD_NAME[m]),
      color: METHOD_COLOUR[m],
      dash: m === 'rigid' ? [6, 4] : undefined,
    })),
  });
  const detNote = h('p', { class: 'explain' });
  const detCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'det-heading' },
    h('h2', { id: 'det-heading', text: t('affine.detHeading') }),
    detPlot.el,
    detNote,
  );

  // ---- the order of operations
  const orderFormula = formula();
  orderFormula.set(
    '\\begin{aligned}M(t) &= T(p(t))\\,R(t)\\,D(t)\\\\ M(t)\\,x &= p(t) + R(t)\\,\\big(D(t)\\,x\\big)\\end{aligned}',
  );
  const transformsLink = h('a', { href: siblingHref('transforms', lang, angleUnit), text: t('affine.transformsLink') });
  const orderCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'order-heading' },
    h('h2', { id: 'order-heading', text: t('affine.orderHeading') }),
    orderFormula.el,
    h('p', { text: t('affine.order') }),
    h('p', { class: 'explain' }, t('affine.orderLink'), ' ', transformsLink),
  );

  let shownCurves: Derived['curves'] | null = null;
  let shownKeys: readonly Mat4[] | null = null;
  let shownPolar: Derived['polar'] | null = null;

  return {
    stage,
    scrubSlot,
    steps,
    polarReadout,
    detCard,
    orderCard,
    update(state, d) {
      // the scene: what depends on the keys only is set when they change
      if (shownKeys?.[0] !== state.m1 || shownKeys[1] !== state.m2) {
        shownKeys = [state.m1, state.m2];
        for (const lane of lanes) {
          setMatrix(lane.ghosts[0]!, state.m1);
          setMatrix(lane.ghosts[1]!, state.m2);
          lane.onion.forEach((o, i) => setMatrix(o, d.onion[i]![lane.method]));
          lane.path.set(d.nosePaths[lane.method]);
        }
        // the three lanes are wider than they are tall: the home view keeps the outer ones whole (a phone, a compact
        // embed)
        const box = new THREE.Box3();
        viewport.scene.updateMatrixWorld();
        for (const lane of lanes) box.expandByObject(lane.ghosts[0]!).expandByObject(lane.ghosts[1]!);
        viewport.frame(
          [0, 1, 2, 3, 4, 5, 6, 7].map(
            (i) =>
              [i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z] as const,
          ),
        );
        // each key named beside its centre, M₁ on the left and M₂ on the right: apart even when the two boxes overlap
        keyLabels.forEach((l, i) =>
          l.position
            .set(...mat4.transformPoint(i === 0 ? state.m1 : state.m2, [0, 0, 0]))
            .addScaledVector(right, i === 0 ? -1.35 : 1.35),
        );
      }
      for (const lane of lanes) {
        const M = d.at.M[lane.method];
        setMatrix(lane.moving, M);
        lane.tip.position.set(...mat4.transformPoint(M, NOSE));
        const text = `${t(METHOD_NAME[lane.method])}\ndet ${fmt(d.at.det[lane.method], 3)}`;
        if (lane.name.element.textContent !== text) lane.name.element.textContent = text;
      }
      viewport.requestRender();
      viewport.describe(
        t('affine.describe', { t: fmt(state.t, 2), naive: fmt(d.at.det.naive, 2), steps: fmt(d.at.det.steps, 2) }),
      );

      for (const row of methodRows) {
        setText(row.det, `det = ${fmt(d.at.det[row.method], 3)}`);
        setText(row.matrix, formatMatrix(rows4(d.at.M[row.method]), 'lecture', lang));
      }
      setText(verdict, d.verdict === 'none' ? '' : t(VERDICT[d.verdict], { det: fmtClaim(d.at.det.naive, 3) }));

      // the seven steps
      const { k1, k2 } = d,
        s = d.at.steps;
      stepFormulas[0]!.set(`p_1 = ${texVec(k1.p)} \\qquad p_2 = ${texVec(k2.p)}`);
      stepFormulas[1]!.set(
        `\\begin{gathered}R_1 = ${tex2(k1.R)}\\quad R_2 = ${tex2(k2.R)}\\\\ D_1 = ${tex2(k1.D)}\\quad D_2 = ${tex2(k2.D)}\\end{gathered}`,
      );
      setText(stepNotes[2]!, `p(t) = (1 − t) p₁ + t p₂ = ${tuple(s.p)}`);
      stepFormulas[2]!.set(
        `\\begin{aligned}D(t) &= (1-t)\\,D_1 + t\\,D_2\\\\ D(${texNumber(state.t, lang, 2)}) &= ${tex(s.D)}\\end{aligned}`,
      );
      setText(stepNotes[3]!, `q₁ = ${tuple(k1.q, 4)}   q₂ = ${tuple(k2.q, 4)}`);
      stepFormulas[3]!.set(
        '\\begin{gathered}r = \\sqrt{1 + M_{xx} + M_{yy} + M_{zz}}\\\\ q = \\Big(\\tfrac{M_{zy} - M_{yz}}{2r},\\ \\tfrac{M_{xz} - M_{zx}}{2r},\\ \\tfrac{M_{yx} - M_{xy}}{2r},\\ \\tfrac{r}{2}\\Big)\\end{gathered}',
      );
      const shortcut = (k: typeof k1, n: 1 | 2) =>
        k.shortcut.q
          ? t('affine.shortcutKey', {
              sub: n === 1 ? '₁' : '₂',
              trace: fmt(k.trace, 4),
              r: formatNumber(k.shortcut.r, lang, 4, 'scientific'),
              q: tuple(k.shortcut.q, 4),
              error: mag(k.shortcut.error!),
            })
          : t('affine.shortcutFailsKey', { sub: n === 1 ? '₁' : '₂', trace: fmt(k.trace, 4) });
      setText(shortcutNote, `${shortcut(k1, 1)} ${shortcut(k2, 2)}`);
      const worst = d.shortcutNear180;
      // said only where the shortcut gives a q (r = 0 is the key's own 'divides by zero' line); its error as measured,
      // never assumed
      setText(
        shortcutWarning,
        worst && worst.shortcut.error !== null
          ? t('affine.shortcutNear180', {
              angle: formatAngle(worst.angleDeg, lang, angleUnit, 2),
              r: formatNumber(worst.shortcut.r, lang, 2, 'scientific'),
              gain: mag(1 / (2 * worst.shortcut.r)),
              error: mag(worst.shortcut.error),
            })
          : '',
      );
      setText(stepNotes[4]!, `q(${fmt(state.t, 2)}) = ${tuple(s.q, 4)}`);
      stepFormulas[4]!.set(
        `q(t) = \\mathrm{SLERP}(q_1, q_2, t) = \\frac{\\sin((1-t)\\,\\Omega)}{\\sin\\Omega}\\,q_1 + \\frac{\\sin(t\\,\\Omega)}{\\sin\\Omega}\\,q_2`,
      );
      setText(slerpNote, t(d.flipped ? 'affine.slerpFlipped' : 'affine.slerpKept', { dot: fmt(d.dot, 4) }));
      stepFormulas[5]!.set(`R(${texNumber(state.t, lang, 2)}) = ${tex(s.R)}`);
      setText(stepNotes[5]!, '');
      stepFormulas[6]!.set(
        `\\begin{aligned}M(t) &= \\left(\\begin{array}{c|c} R(t)\\,D(t) & p(t) \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ M(${texNumber(state.t, lang, 2)}) &= ${texMatrix(rows4(s.M), lang, 3)}\\end{aligned}`,
      );
      setText(stepNotes[6]!, '');
      setText(checkNote, t('affine.checkInterpolate', { error: mag(d.at.agreement) }));

      // the polar decomposition of the chosen key: only when it changes
      if (shownPolar !== d.polar) {
        shownPolar = d.polar;
        const p = d.polar;
        const key = state.polar === 'm1' ? 'M₁' : 'M₂';
        const Sigma = mat3.fromRows([
          [p.sigma[0], 0, 0],
          [0, p.sigma[1], 0],
          [0, 0, p.sigma[2]],
        ]);
        setText(svdIntro, t('affine.svdIntro', { key, det: fmtClaim(p.det, 4) }));
        svdFormula.set(
          `\\begin{gathered}W = ${tex2(p.W)}\\quad \\Sigma = ${tex2(Sigma)}\\\\ V = ${tex2(p.V)}\\quad W V^{\\mathsf T} = ${tex2(p.O)}\\end{gathered}`,
        );
        polarFormula.set(`R = ${tex2(p.R)}\\quad D = ${tex2(p.D)}`);
        const vars = {
          detO: fmt(p.detO, 3),
          eigen: formatTuple(p.dEigen, lang, 3, 'scientific'),
          agree: mag(p.svdAgrees),
          sigma: formatTuple(p.sigma, lang, 3, 'scientific'),
        };
        setText(
          polarNote,
          [
            t(POLAR_NOTE[p.reading], vars),
            ...(p.rank > 0 ? [t(p.agrees ? 'affine.polarAgrees' : 'affine.polarDiffers', vars)] : []),
          ].join(' '),
        );
        const warning = POLAR_WARNING[p.reading];
        setText(polarWarning, warning ? t(warning) : '');
        iterBody.replaceChildren();
        iterTable.hidden = p.iteration === null;
        if (p.iteration) {
          // every row: the sentence above the table reads its phases from them all
          for (const row of p.iteration) {
            iterBody.append(
              h(
                'tr',
                {},
                h('th', { scope: 'row', text: String(row.i) }),
                h('td', { text: mag(row.toLimit) }),
                h('td', { text: mag(row.orthogonality) }),
                h('td', { text: fmt(mat3.determinant(row.Ri), 4) }),
              ),
            );
          }
          const steps = (ph: IterationPhase) =>
            ph.from === ph.to
              ? t('affine.iterStep', { n: ph.from })
              : t('affine.iterSteps', { from: ph.from, to: ph.to });
          const phases = p.phases
            .map((ph) =>
              t(PHASE[ph.kind], {
                steps: steps(ph),
                each: ph.from === ph.to ? '' : t('affine.phaseEach'),
                factor: mag(ph.factor),
                rounding: mag(p.rounding),
              }),
            )
            .join(t('affine.iterThen'));
          setText(iterIntro, t('affine.iterIntro', { key, phases }));
          const last = p.iteration.at(-1)!;
          const count = p.iteration.length - 1;
          const end = !p.converged
            ? 'affine.iterNotConverged'
            : p.kind === 'negative'
              ? 'affine.iterNegative'
              : 'affine.iterPositive';
          setText(
            iterNote,
            t(end, {
              count,
              iterations: t(count === 1 ? 'affine.iteration' : 'affine.iterations'),
              det: fmt(mat3.determinant(last.Ri), 4),
              error: mag(last.toLimit),
            }),
          );
        } else {
          setText(iterIntro, t(p.iterationStart === 'refused' ? 'affine.iterRefused' : 'affine.iterCannot', { key }));
          setText(iterNote, '');
        }
      }

      // det over t: new curves only when the keys change
      if (shownCurves !== d.curves) {
        shownCurves = d.curves;
        detPlot.setData(
          d.curves.ts,
          METHODS.map((m) => d.curves.det[m]),
        );
        const ends = (path: DetPath) => ({
          start: fmtClaim(path.start, 3),
          end: fmtClaim(path.end, 3),
          min: fmtClaim(path.min, 3),
          t: fmt(path.tAtMin, 2),
          tZero: fmt(path.tAtZero, 2),
        });
        const naive = d.keysPositive ? NAIVE_POSITIVE[d.naive.shape] : NAIVE_SIGN[d.naive.shape];
        const steps = d.keysPositive
          ? d.steps.shape === 'constant'
            ? 'affine.detStepsConstant'
            : d.stepsRise
              ? 'affine.detStepsRises'
              : 'affine.detStepsBetween'
          : STEPS_SIGN[d.steps.shape];
        setText(
          detNote,
          [
            t(naive, ends(d.naive)),
            t(steps, {
              ...ends(d.steps),
              low: fmtClaim(Math.min(d.k1.det, d.k2.det), 3),
              high: fmtClaim(d.stepsRise ? d.steps.max : Math.max(d.k1.det, d.k2.det), 3),
            }),
            t('affine.detRigid'),
          ].join(' '),
        );
      }
      detPlot.setCursor(state.t);
    },
  };
}
