/** State → picture and readouts: the body turned by R, the checks, the matrix in every layout, three.js, formulas. */
import { createViewport } from '../../render/viewport';
import { rotatedBody, worldAxes } from '../../render/objects';
import { arcballControl } from '../../render/arcball-control';
import { quatToThree, threeOrderOf } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula } from '../../ui/formula';
import { texMatrix, texNumber } from '../../ui/tex';
import { codeNumber, matrixReadout } from '../../ui/readout';
import { formatAngle, formatMagnitude, formatNumber, listSeparator, type MessageKey } from '../../i18n';
import { mat3, vec3, type Quat } from '../../math';
import type { PageContext } from '../../ui/page';
import { quatInOrder, withRotation, type Derived, type State } from './state';

const GREEK = ['α', 'β', 'γ'] as const;

export interface View {
  readonly stage: HTMLElement;
  readonly readouts: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang, angleUnit } = ctx;
  const viewport = createViewport(t);
  const body = rotatedBody();
  viewport.scene.add(worldAxes(), body);
  // the body itself turns under the pointer, as the lecture's ArcBall turns it; the fields follow
  let shown: Quat = [0, 0, 0, 1];
  arcballControl(viewport, {
    radius: 0.95,
    orientation: () => shown,
    onTurn: (q) => ctx.setState(withRotation(ctx.getState(), q)),
  });

  const conventionNote = h('p', { class: 'explain' });
  const familyNote = h('p', { class: 'explain' });
  const gimbalNote = h('p', { class: 'warning', role: 'status' });
  const product = formula();
  const stage = h(
    'div',
    { class: 'stage' },
    viewport.el,
    h('div', { class: 'card secondary' }, conventionNote, product.el, familyNote, gimbalNote),
  );

  const checkItems = [h('li'), h('li'), h('li')] as const;
  const checksNote = h('p', { class: 'explain' });
  const checks = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'checks-heading' },
    h('h2', { id: 'checks-heading', text: t('rep.checks') }),
    h('ul', { class: 'checks' }, ...checkItems),
    checksNote,
  );

  const readout = matrixReadout(t, lang, (layout) => ctx.setState({ ...ctx.getState(), layout }));
  const passiveNote = h('p', { class: 'explain' });
  const matrixTitle = h('h2', { id: 'readout-heading' });
  const readoutCard = h(
    'section',
    { class: 'card', 'aria-labelledby': 'readout-heading' },
    matrixTitle,
    readout.el,
    passiveNote,
  );

  const threeCode = h('p', { class: 'code' });
  const threeCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'three-heading' },
    h('h2', { id: 'three-heading', text: t('rep.threeOrder') }),
    threeCode,
    h('p', { class: 'explain', text: t('rep.threeAnglesNote') }),
  );

  const quatFormula = formula();
  const formulaCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'formula-heading' },
    h('h2', { id: 'formula-heading', text: t('rep.formula') }),
    quatFormula.el,
  );

  /** An angle given in degrees, as TeX in the reader's unit. */
  const texAngle = (deg: number, digits: number) =>
    angleUnit === 'deg'
      ? `${texNumber(deg, lang, digits)}^\\circ`
      : `${texNumber((deg * Math.PI) / 180, lang, digits + 2)}\\,\\mathrm{rad}`;
  const texSeparator = lang === 'fr' ? '\\,;\\ ' : ',\\ '; // French: a thin space before ';', as listSeparator
  const texTuple = (values: readonly number[]) => `(${values.map((x) => texNumber(x, lang, 4)).join(texSeparator)})`;
  const tooLarge = (x: number) => t('rep.tooLarge', { sign: x < 0 ? '−' : '' });

  return {
    stage,
    readouts: h('div', { class: 'panels-group' }, checks, readoutCard, threeCard, formulaCard),
    update(state, d) {
      shown = d.q;
      body.quaternion.copy(quatToThree(d.q));
      viewport.requestRender();
      const angles = state.anglesDeg.map((x) => formatAngle(x, lang, angleUnit));
      viewport.describe(t('rep.describe', { summary: `${state.convention} (${angles.join(listSeparator(lang))})` }));

      const factors = d.product.map((f) => `R${f.axis}(${GREEK[f.index]})`).join(' ');
      setText(
        conventionNote,
        t(d.intrinsic ? 'rep.intrinsic' : 'rep.extrinsic', { name: state.convention, product: factors }),
      );
      setText(familyNote, t(d.properEuler ? 'rep.proper' : 'rep.tait'));
      const texFactors = d.product.map((f) => `R_${f.axis}(${texAngle(state.anglesDeg[f.index]!, 1)})`).join('\\,');
      product.set(`\\begin{aligned}R &= ${texFactors}\\\\ &= ${texMatrix(mat3.toRows(d.R), lang, 3)}\\end{aligned}`);
      setText(gimbalNote, d.lockedCombination ? t('rep.gimbal', { what: d.lockedCombination }) : '');

      // The checks test what the fields hold: the typed M when there is one, else R.
      const [orth, det, norm] = checkItems;
      const { of: m, orthogonality, determinant } = d.checks;
      setText(
        orth,
        t('rep.checkOrthogonality', {
          m,
          value: Number.isFinite(orthogonality.value) ? formatMagnitude(orthogonality.value, lang, 3) : tooLarge(1),
        }),
      );
      setText(
        det,
        t('rep.checkDeterminant', {
          m,
          value: Number.isFinite(determinant.value)
            ? formatNumber(determinant.value, lang, m === 'M' ? 4 : 12, 'scientific')
            : tooLarge(determinant.value),
        }),
      );
      setText(norm, t('rep.checkNorm', { value: formatNumber(d.checks.norm.value, lang, 12) }));
      orth.className = orthogonality.pass ? 'pass' : 'fail';
      det.className = determinant.pass ? 'pass' : 'fail';
      norm.className = d.checks.norm.pass ? 'pass' : 'fail';
      setText(checksNote, m === 'M' ? t('rep.checksTyped') : '');

      const title: MessageKey = d.typedMatrix
        ? state.passive
          ? 'rep.matrixNearestPassive'
          : 'rep.matrixNearest'
        : state.passive
          ? 'rep.matrixPassive'
          : 'rep.matrix';
      setText(matrixTitle, t(title));
      readout.set(mat3.toRows(d.shown), state.layout);
      setText(
        passiveNote,
        t(state.passive ? 'rep.passiveNote' : 'rep.activeNote', { fields: d.typedMatrix ? 'M' : 'R' }),
      );

      const twin = threeOrderOf(state.convention);
      const rad = state.anglesDeg.map((x) => (x * Math.PI) / 180);
      if (!twin) {
        setText(threeCode, t('rep.threeNone', { name: state.convention, quat: d.q.map(codeNumber).join(', ') }));
      } else {
        const inOrder = twin.reversed ? [...rad].reverse() : rad;
        const perAxis = [0, 0, 0];
        [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
        setText(
          threeCode,
          t(twin.reversed ? 'rep.threeReversed' : 'rep.threeSame', {
            args: perAxis.map(codeNumber).join(', '),
            order: twin.order,
            name: state.convention,
          }),
        );
      }

      // q from (n, θ), in the reader's order, on three short lines (a narrow card).
      const { axis, angle } = d.axisAngle;
      const vector = '\\mathbf{n}\\sin\\tfrac{\\theta}{2}',
        scalar = '\\cos\\tfrac{\\theta}{2}';
      const parts = state.qOrder === 'wxyz' ? [scalar, vector] : [vector, scalar];
      quatFormula.set(
        `\\begin{gathered}q = \\left(${parts.join(texSeparator)}\\right)` +
          `\\\\ \\mathbf{n} = ${texTuple(axis)},\\quad \\theta = ${texAngle((angle * 180) / Math.PI, 2)}` +
          `\\\\ q = ${texTuple(quatInOrder([...vec3.scale(axis, Math.sin(angle / 2)), Math.cos(angle / 2)], state.qOrder))}\\end{gathered}`,
      );
    },
  };
}
