/**
 * State → the scene (the object turned by q1 q2 and by q2 q1, v turned by q1 into v′ about n1) and
 * every readout: the product, the composition, q v q* step by step, q and −q, unit or not, the
 * matrix and the trace shortcut, and a picture of q1 itself.
 */
import type * as THREE from 'three';
import { createViewport, HOME_DIRECTION } from '../../render/viewport';
import { axisArrow, label, rotatedBody, vectorArrow, worldAxes } from '../../render/objects';
import { arcballControl } from '../../render/arcball-control';
import { trace } from '../../render/gimbal';
import { quatToThree } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texMatrix, texNumber } from '../../ui/tex';
import { formatAngle, formatMagnitude, formatNumber, formatTuple } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { mat3, quat, vec3, type Vec3 } from '../../math';
import type { MessageKey } from '../../i18n';
import { withProductTurned, type Derived, type Lost, type Order, type VectorOrder, type State } from './state';

const V_COLOR = 0x5a6270; // grey
const V_PRIME_COLOR = 0xcc79a7; // reddish purple (Okabe-Ito): none of the axes' colours
const AXIS_COLOR = 0x222222;
/** The home view's direction (viewport.ts): the bodies sit left and right of the centre as seen from it. */
const HOME = HOME_DIRECTION.toArray() as Vec3;
const SCREEN_RIGHT = vec3.normalize(vec3.cross([0, 1, 0], HOME));
const SCREEN_UP = vec3.cross(HOME, SCREEN_RIGHT);
const BODY_OFFSET = 1.8;
// below the centre, where v and v′ seldom go (they start at the origin and are drawn up to 1.5 long)
const BODY_DROP = 0.45;
const BODY_SCALE = 0.6;

const BRANCH_TEXT: Readonly<Record<Derived['matrix']['branch'], string>> = {
  w: '4w² = 1 + trace',
  x: '4x² = 1 + Mxx − Myy − Mzz',
  y: '4y² = 1 − Mxx + Myy − Mzz',
  z: '4z² = 1 − Mxx − Myy + Mzz',
};

/** The sentences each predicate of CLAIMS (state.ts) picks. */
const HEADING: Readonly<Record<Order, MessageKey>> = {
  commute: 'quaternions.productCommute',
  antiCommute: 'quaternions.productAntiCommute',
  neither: 'quaternions.product',
};
const ORDER_NOTE: Readonly<Record<Order, MessageKey | null>> = {
  commute: 'quaternions.commute',
  antiCommute: 'quaternions.antiCommute',
  neither: null,
};
const OTHER_ORDER: Readonly<Record<VectorOrder, MessageKey>> = {
  other: 'quaternions.stepOther',
  same: 'quaternions.stepOtherSameV',
  zero: 'quaternions.stepOtherZero',
};

const COMPONENT_TEX = String.raw`q_1 q_2 = \begin{pmatrix} x_1 w_2 + w_1 x_2 + y_1 z_2 - z_1 y_2 \\ y_1 w_2 + w_1 y_2 + z_1 x_2 - x_1 z_2 \\ z_1 w_2 + w_1 z_2 + x_1 y_2 - y_1 x_2 \\ w_1 w_2 - x_1 x_2 - y_1 y_2 - z_1 z_2 \end{pmatrix}`;
const VECTOR_TEX = String.raw`\begin{aligned} q_1 q_2 &= (s_1 w_2 + s_2 w_1 + s_1 \times s_2,\ w_1 w_2 - s_1 \cdot s_2) \\ q_2 q_1 &= (s_1 w_2 + s_2 w_1 + s_2 \times s_1,\ w_1 w_2 - s_1 \cdot s_2) \\ q_1 q_2 - q_2 q_1 &= (2\, s_1 \times s_2,\ 0) \end{aligned}`;
const COMPOSITION_TEX = String.raw`\begin{aligned} \mathcal{R}_{q_1 q_2}(v) &= (q_1 q_2)\, v\, (q_1 q_2)^* \\ &= (q_1 q_2)\, v\, (q_2^* q_1^*) \\ &= q_1 (q_2\, v\, q_2^*)\, q_1^* \\ &= \mathcal{R}_{q_1} \circ \mathcal{R}_{q_2}(v) \end{aligned}`;
const ROTATION_TEX = String.raw`\begin{aligned} \mathcal{R}_q(v) &= (s, w)\,(v, 0)\,(-s, w) \\ &= \big((w^2 - \|s\|^2)\, v + 2 (s \cdot v)\, s + 2w\, (s \times v),\ 0\big) \end{aligned}`;
const MATRIX_TEX = String.raw`R = \begin{pmatrix} 1 - 2(y^2 + z^2) & 2(xy - wz) & 2(xz + wy) \\ 2(xy + wz) & 1 - 2(x^2 + z^2) & 2(yz - wx) \\ 2(xz - wy) & 2(yz + wx) & 1 - 2(x^2 + y^2) \end{pmatrix}`;
const SHORTCUT_TEX = String.raw`\begin{gathered} r = \sqrt{1 + M_{xx} + M_{yy} + M_{zz}} \\ q = \left(\frac{M_{zy} - M_{yz}}{2r},\ \frac{M_{xz} - M_{zx}}{2r},\ \frac{M_{yx} - M_{xy}}{2r},\ \frac{r}{2}\right) \end{gathered}`;
const UNITS_TEX = String.raw`\begin{gathered} \mathbf{i}^2 = \mathbf{j}^2 = \mathbf{k}^2 = \mathbf{ijk} = -1 \\ \mathbf{ij} = -\mathbf{ji} = \mathbf{k}, \quad \mathbf{jk} = -\mathbf{kj} = \mathbf{i}, \quad \mathbf{ki} = -\mathbf{ik} = \mathbf{j} \end{gathered}`;

export interface View {
  readonly stage: HTMLElement;
  /** Readouts that the controls' cards show under their inputs. */
  readonly algebraReadout: HTMLElement;
  readonly rotationReadout: HTMLElement;
  readonly matrixReadout: HTMLElement;
  /** The cards that only show. */
  readonly product: HTMLElement;
  readonly composition: HTMLElement;
  readonly negation: HTMLElement;
  readonly unit: HTMLElement;
  readonly picture: HTMLElement;
  update(state: State, derived: Derived): void;
}

const SVG = 'http://www.w3.org/2000/svg';
function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attrs)) el.setAttribute(name, String(value));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** A point of the ball as the 3D view's start direction sees it (orthographic), in SVG coordinates (y down). */
const project = (p: Vec3): [number, number] => [vec3.dot(p, SCREEN_RIGHT), -vec3.dot(p, SCREEN_UP)];

function card(id: string, title: string, ...children: (Node | null)[]): HTMLElement {
  return h('section', { class: 'card secondary', 'aria-labelledby': id }, h('h2', { id, text: title }), ...children);
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const tuple = (values: readonly number[]) => formatTuple(values, lang, 4);
  const quatText = (q: readonly number[]) => formatTuple(q, lang, 4, 'scientific');
  const magnitude = (x: number) => formatMagnitude(x, lang, 3);
  const angle = (deg: number) => formatAngle(deg, lang, angleUnit, 2);
  const texSeparator = lang === 'fr' ? '\\,;\\ ' : ',\\ ';
  const texTuple = (values: readonly number[]) =>
    `\\left(${values.map((x) => texNumber(x, lang, 4)).join(texSeparator)}\\right)`;
  const line = (cls = 'value') => h('p', { class: cls });

  // ---- the scene ----
  const viewport = createViewport(t, 2.3);
  let shown: Derived['product'] | null = null;
  viewport.scene.add(worldAxes(1.6));
  const bodies = ([-1, 1] as const).map((side, i) => {
    const body = rotatedBody();
    body.scale.setScalar(BODY_SCALE);
    const at = vec3.add(vec3.scale(SCREEN_RIGHT, side * BODY_OFFSET), [0, -BODY_DROP, 0]);
    body.position.set(...at);
    const title = label(i === 0 ? 'q₁q₂' : 'q₂q₁', 'product');
    title.position.set(at[0], at[1] + 1.15, at[2]);
    viewport.scene.add(body, title);
    // each product's body turns under the pointer (the ArcBall); q₁ takes the turn, q₂ stays: the other body turns
    // otherwise
    const product = i === 0 ? 'q1q2' : 'q2q1';
    arcballControl(viewport, {
      center: at,
      radius: 0.95 * BODY_SCALE,
      orientation: () => (shown ? shown[product === 'q1q2' ? 'p12' : 'p21'] : [0, 0, 0, 1]),
      onTurn: (next) => {
        const before = shown![product === 'q1q2' ? 'p12' : 'p21'];
        ctx.setState(withProductTurned(ctx.getState(), product, quat.multiply(next, quat.conjugate(before))));
      },
    });
    return body;
  }) as [THREE.Group, THREE.Group];
  const vArrow = vectorArrow(V_COLOR);
  const vPrimeArrow = vectorArrow(V_PRIME_COLOR);
  const axis = axisArrow(1.35, AXIS_COLOR, 'n₁');
  const arc = trace(V_PRIME_COLOR, true);
  viewport.scene.add(vArrow.group, vPrimeArrow.group, axis.group, arc.line);

  const legend = h('p', { text: t('quaternions.legend') });
  const legendProducts = line();
  const drawnNote = h('p', { class: 'explain' });
  // a compact embed leaves the legend out: the scene's own labels name the two products and the vectors
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h('div', { class: 'card secondary' }, legend, legendProducts, drawnNote),
  );

  // ---- the algebra (under the table): q1 as typed ----
  const unitsFormula = formula();
  unitsFormula.set(UNITS_TEX);
  const conjugate = line(),
    norm = line(),
    inverse = line();
  const algebraReadout = h(
    'div',
    {},
    unitsFormula.el,
    h('p', { text: t('quaternions.algebraOf') }),
    conjugate,
    norm,
    inverse,
  );

  // ---- the product ----
  const componentFormula = formula();
  componentFormula.set(COMPONENT_TEX);
  const componentNumbers = formula();
  const vectorFormula = formula();
  vectorFormula.set(VECTOR_TEX);
  const symmetric = line(),
    cross = line(),
    products = line(),
    difference = line();
  const commuteNote = h('p', { class: 'explain' });
  const product = card(
    'product-heading',
    '',
    h('p', { text: t('quaternions.componentIntro') }),
    componentFormula.el,
    componentNumbers.el,
    h('p', { text: t('quaternions.vectorIntro') }),
    vectorFormula.el,
    symmetric,
    cross,
    products,
    difference,
    commuteNote,
  );

  // ---- the composition ----
  const compositionFormula = formula();
  compositionFormula.set(COMPOSITION_TEX);
  const stepR2 = line(),
    stepR1 = line(),
    stepProduct = line(),
    stepOther = line(),
    matrixCheck = line();
  const composition = card(
    'composition-heading',
    t('quaternions.composition'),
    h('p', { text: t('quaternions.compositionIntro') }),
    compositionFormula.el,
    stepR2,
    stepR1,
    stepProduct,
    stepOther,
    matrixCheck,
  );

  // ---- q v q* (under the v field) ----
  const stepQv = line(),
    stepLeft = line(),
    stepResult = line();
  const rotationFormula = formula();
  rotationFormula.set(ROTATION_TEX);
  const termScaled = line(),
    termAlong = line(),
    termTurned = line(),
    termSum = line(),
    byMatrix = line();
  const agreement = line('explain');
  const rotationReadout = h(
    'div',
    {},
    stepQv,
    stepLeft,
    stepResult,
    h('p', { text: t('quaternions.lectureForm') }),
    rotationFormula.el,
    termScaled,
    termAlong,
    termTurned,
    termSum,
    byMatrix,
    agreement,
  );

  // ---- q and −q ----
  const minusLine = line(),
    sameR = h('p', {});
  const minusRFormula = formula();
  const minusRNote = h('p', { text: t('quaternions.minusRNote') });
  const negation = card(
    'negation-heading',
    t('quaternions.negation'),
    minusLine,
    sameR,
    h('p', { text: t('quaternions.minusR') }),
    minusRFormula.el,
    minusRNote,
  );

  // ---- unit or not ----
  const unitNote = h('p', {});
  const unitNumbers = line();
  const unit = card(
    'unit-heading',
    t('quaternions.unit'),
    unitNote,
    unitNumbers,
    h('p', { class: 'explain', text: t('quaternions.unitWhy') }),
  );

  // ---- quaternion ↔ matrix (the presets are the controls') ----
  const matrixFormula = formula();
  matrixFormula.set(MATRIX_TEX);
  const matrixNumbers = formula();
  const shortcutFormula = formula();
  shortcutFormula.set(SHORTCUT_TEX);
  const traceLine = line(),
    exactLine = line(),
    shortcutLine = line(),
    appLine = line();
  const matrixReadout = h(
    'div',
    {},
    h('p', { text: t('quaternions.matrixIntro') }),
    matrixFormula.el,
    matrixNumbers.el,
    h('p', { text: t('quaternions.shortcutIntro') }),
    shortcutFormula.el,
    traceLine,
    exactLine,
    shortcutLine,
    appLine,
    h('p', { class: 'explain', text: t('quaternions.shortcutWhy') }),
  );

  // ---- a picture of q1: s in the unit ball, w on a gauge ----
  const ballGroup = svg('g', {});
  const picture = svg('svg', { viewBox: '-1.3 -1.22 3.25 2.44', class: 'quat-picture', role: 'img' });
  const equator = Array.from({ length: 65 }, (_, i) =>
    project([Math.cos((i * Math.PI) / 32), 0, Math.sin((i * Math.PI) / 32)]).join(','),
  ).join(' ');
  picture.append(
    svg('circle', { cx: 0, cy: 0, r: 1, class: 'ball' }),
    svg('polyline', { points: equator, class: 'equator' }),
  );
  (['x', 'y', 'z'] as const).forEach((name, i) => {
    const end: Vec3 = [i === 0 ? 1 : 0, i === 1 ? 1 : 0, i === 2 ? 1 : 0];
    const [x1, y1] = project(vec3.scale(end, -1)),
      [x2, y2] = project(end),
      [lx, ly] = project(vec3.scale(end, 1.14));
    picture.append(
      svg('line', { x1, y1, x2, y2, class: `axis ${name}` }),
      svg('text', { x: lx, y: ly, class: `axis-name ${name}` }, name),
    );
  });
  const gaugeX = 1.62;
  picture.append(svg('line', { x1: gaugeX, y1: -1, x2: gaugeX, y2: 1, class: 'gauge' }));
  for (const w of [1, 0, -1]) {
    picture.append(
      svg('line', { x1: gaugeX - 0.05, y1: -w, x2: gaugeX + 0.05, y2: -w, class: 'gauge' }),
      svg('text', { x: gaugeX + 0.1, y: -w + 0.045, class: 'tick' }, formatNumber(w, lang, 0)),
    );
  }
  picture.append(svg('text', { x: gaugeX, y: -1.1, class: 'tick', 'text-anchor': 'middle' }, 'w'), ballGroup);
  const pictureValues = line();
  const pictureCard = card(
    'picture-heading',
    t('quaternions.picture'),
    h('p', { text: t('quaternions.pictureIntro') }),
    h('div', { class: 'quat-picture-box' }, picture),
    pictureValues,
    h('p', { class: 'explain', text: t('quaternions.pictureMinus') }),
  );

  const lost = (l: Lost): string =>
    l.kind === 'none'
      ? t('quaternions.lostNone')
      : l.kind === 'all'
        ? t('quaternions.lostAll')
        : t('quaternions.lostDigits', { count: l.count });
  const productHeading = product.querySelector('h2')!;
  /** Four products added as the lecture writes them (its signs kept, a negative number in parentheses). */
  const termsTex = (terms: readonly number[], ops: readonly string[]) =>
    terms
      .map((x, i) => {
        const n = texNumber(x, lang, 4);
        return `${i === 0 ? '' : `${ops[i - 1]} `}${i > 0 && n.startsWith('-') ? `(${n})` : n}`;
      })
      .join(' ');

  return {
    stage,
    algebraReadout,
    rotationReadout,
    matrixReadout,
    product,
    composition,
    negation,
    unit,
    picture: pictureCard,
    update(state, d) {
      const v = state.v;
      const rotation = d.rotation;

      // the scene
      shown = d.product;
      bodies[0].quaternion.copy(quatToThree(d.product.p12));
      bodies[1].quaternion.copy(quatToThree(d.product.p21));
      const drawn = d.scene.drawnScale;
      vArrow.set([0, 0, 0], vec3.scale(v, drawn), `v ${tuple(v)}`);
      vPrimeArrow.set([0, 0, 0], vec3.scale(rotation.vPrime, drawn), `v′ ${tuple(rotation.vPrime)}`);
      arc.set(d.scene.arc.map((p) => vec3.scale(p, drawn)));
      axis.aim(state.axis1);
      viewport.requestRender();
      viewport.describe(t('quaternions.describe', { v: tuple(v), vPrime: tuple(rotation.vPrime) }));
      setText(
        legendProducts,
        t('quaternions.legendProducts', { p12: tuple(d.product.p12), p21: tuple(d.product.p21) }),
      );
      setText(drawnNote, drawn === 1 ? '' : t('quaternions.drawnScale', { factor: magnitude(drawn) }));

      // the algebra of q1 as typed
      setText(conjugate, t('quaternions.conjugate', { value: quatText(d.algebra.conjugate) }));
      setText(norm, t('quaternions.norm', { value: formatMagnitude(d.norm1, lang, 7) }));
      setText(
        inverse,
        t(d.unit1 ? 'quaternions.inverseUnit' : 'quaternions.inverse', {
          value: quatText(d.algebra.inverse),
          identity: tuple(d.algebra.identity),
        }),
      );

      // the product
      const p = d.product;
      const xyz = ['+', '+', '-'],
        w = ['-', '-', '-'];
      componentNumbers.set(
        `\\begin{aligned}q_1 q_2 &= \\begin{pmatrix}${p.terms12.map((terms, i) => termsTex(terms, i < 3 ? xyz : w)).join(' \\\\ ')}\\end{pmatrix}` +
          ` \\\\ &= ${texTuple(p.p12)}\\end{aligned}`,
      );
      setText(
        symmetric,
        t('quaternions.symmetric', {
          value: tuple(p.vector12.symmetric),
          scalar: formatNumber(p.vector12.scalar, lang, 4),
        }),
      );
      setText(cross, t('quaternions.cross', { cross12: tuple(p.vector12.cross), cross21: tuple(p.vector21.cross) }));
      setText(products, t('quaternions.products', { p12: tuple(p.p12), p21: tuple(p.p21) }));
      // in × 10ⁿ form when tiny: a difference that is not 0 never reads 0.0000
      setText(
        difference,
        t('quaternions.difference', { difference: quatText(p.difference), twice: quatText(p.twiceCross) }),
      );
      const order = d.claims.order,
        note = ORDER_NOTE[order];
      setText(productHeading, t(HEADING[order]));
      setText(commuteNote, note ? t(note) : '');

      // the composition
      const c = d.composition;
      setText(stepR2, t('quaternions.stepR2', { value: tuple(c.R2v) }));
      setText(stepR1, t('quaternions.stepR1', { value: tuple(c.R1R2v) }));
      setText(stepProduct, t('quaternions.stepProduct', { value: tuple(c.p12v) }));
      setText(
        stepOther,
        t(order === 'neither' ? OTHER_ORDER[d.claims.vector] : 'quaternions.stepOtherCommute', {
          value: tuple(c.R2R1v),
          distance: magnitude(d.claims.vectorDistance),
        }),
      );
      setText(
        matrixCheck,
        t('quaternions.matrixCheck', { error: magnitude(c.matrixError), order: magnitude(c.orderDifference) }),
      );

      // q v q*
      setText(stepQv, t('quaternions.stepQv', { value: tuple(rotation.qv) }));
      setText(stepLeft, t('quaternions.stepLeft', { value: tuple(rotation.left) }));
      setText(
        stepResult,
        t('quaternions.stepResult', { value: tuple(rotation.result), vPrime: tuple(rotation.vPrime) }),
      );
      setText(termScaled, t('quaternions.termScaled', { value: tuple(rotation.scaled) }));
      setText(termAlong, t('quaternions.termAlong', { value: tuple(rotation.along) }));
      setText(termTurned, t('quaternions.termTurned', { value: tuple(rotation.turned) }));
      setText(termSum, t('quaternions.termSum', { value: tuple(rotation.lecture) }));
      setText(byMatrix, t('quaternions.byMatrix', { value: tuple(rotation.matrix) }));
      setText(agreement, t('quaternions.agreement', { error: magnitude(rotation.agreement) }));

      // q and −q
      const n = d.negation;
      setText(
        minusLine,
        t('quaternions.minus', {
          value: quatText(n.minus),
          angle: angle(d.angle1Deg),
          minusAngle: angle(n.angleDeg),
          otherAngle: angle(-n.angleDeg),
          full: angleUnit === 'deg' ? '360°' : '2π',
        }),
      );
      setText(sameR, t('quaternions.sameR', { value: magnitude(n.sameR) }));
      minusRFormula.set(
        `-R(q_1) = ${texMatrix(mat3.toRows(n.minusR), lang, 4)},\\quad \\det(-R) = ${texNumber(n.minusRDeterminant, lang, 4)}`,
      );

      // unit or not
      const s = d.scaling;
      setText(
        unitNote,
        s.typed
          ? t('quaternions.unitTyped', { norm: formatMagnitude(d.norm1, lang, 7), typed: quatText(state.q1) })
          : t('quaternions.unitExample', { q: quatText(s.q) }),
      );
      setText(
        unitNumbers,
        t('quaternions.unitNumbers', {
          result: tuple(s.result),
          factor: formatMagnitude(s.normSquared, lang, 7),
          rotated: tuple(s.rotated),
        }),
      );

      // the matrix, and back
      const m = d.matrix;
      const onePlus = formatNumber(1 + m.trace, lang, 4, 'scientific');
      matrixNumbers.set(`R(q_1) = ${texMatrix(mat3.toRows(m.R), lang, 4)}`);
      setText(
        traceLine,
        t('quaternions.trace', {
          trace: formatNumber(m.trace, lang, 6),
          onePlus,
          r: formatNumber(m.r, lang, 4, 'scientific'),
        }),
      );
      setText(exactLine, t('quaternions.exact', { q: quatText(m.exact) }));
      setText(
        shortcutLine,
        d.claims.shortcut === 'result'
          ? t('quaternions.shortcutResult', {
              q: quatText(m.shortcut),
              error: magnitude(m.shortcutError),
              lost: lost(d.claims.shortcutLost),
            })
          : t(d.claims.shortcut === 'negativeRoot' ? 'quaternions.shortcutNegative' : 'quaternions.shortcutZero', {
              onePlus,
            }),
      );
      setText(
        appLine,
        t('quaternions.appResult', {
          branch: BRANCH_TEXT[m.branch],
          q: quatText(m.app),
          error: magnitude(m.appError),
          lost: lost(d.claims.appLost),
        }),
      );

      // the picture of q1
      const u = d.u1;
      const sPoint: Vec3 = [u[0], u[1], u[2]];
      const [sx, sy] = project(sPoint);
      const dot = (x: number, y: number, filled: boolean) =>
        svg('circle', { cx: x, cy: y, r: 0.055, class: filled ? 'point' : 'point opposite' });
      const text = (x: number, y: number, value: string) =>
        svg('text', { x: x + 0.08, y: y - 0.06, class: 'point-name' }, value);
      ballGroup.replaceChildren(
        svg('line', { x1: -sx, y1: -sy, x2: sx, y2: sy, class: 'antipodes' }),
        dot(sx, sy, true),
        text(sx, sy, 'q₁'),
        dot(-sx, -sy, false),
        text(-sx, -sy, '−q₁'),
        dot(gaugeX, -u[3], true),
        text(gaugeX, -u[3], 'w₁'),
        dot(gaugeX, u[3], false),
        text(gaugeX, u[3], '−w₁'),
      );
      const sText = tuple(sPoint),
        wText = formatNumber(u[3], lang, 4, 'scientific');
      picture.setAttribute('aria-label', t('quaternions.pictureLabel', { s: sText, w: wText }));
      setText(
        pictureValues,
        t('quaternions.pictureValues', { s: sText, length: formatNumber(vec3.length(sPoint), lang, 4), w: wText }),
      );
    },
  };
}
