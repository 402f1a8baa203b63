/**
 * The readouts' column: the checks of what the fields hold, the matrix in every layout, the three.js call,
 * and q from (n, θ).
 */
import { threeOrderOf } from '../../../interop/three';
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { codeNumber, matrixReadout } from '../../../ui/readout';
import { cardSection, cardGroup, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import { DEG, mat3, vec3 } from '../../../math';
import { quatInOrder, type Derived, type State } from '../state';

export function readoutsCard(ctx: PageContext<State>): Card<State, Derived> {
  const parts = [checksCard(ctx), matrixReadoutCard(ctx), threeCard(ctx), quaternionFormulaCard(ctx)];
  return cardGroup('readouts', h('div', { class: 'panels-group' }, ...parts.map((part) => part.el)), parts);
}

/** The checks test what the fields hold: the typed M when there is one, else R. */
function checksCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const checkItems = [h('li'), h('li'), h('li')] as const;
  const checksNote = h('p', { class: 'explain' });
  const tooLarge = (x: number) => t('representations.tooLarge', { sign: x < 0 ? '−' : '' });
  return {
    id: 'checks',
    el: cardSection(
      'card secondary',
      'checks-heading',
      t('representations.checks'),
      h('ul', { class: 'checks' }, ...checkItems),
      checksNote,
    ),
    update(_state, d) {
      const [orth, det, norm] = checkItems;
      const { of: m, orthogonality, determinant } = d.checks;
      setText(
        orth,
        t('representations.checkOrthogonality', {
          m,
          value: Number.isFinite(orthogonality.value)
            ? format.magnitude(orthogonality.value, 'magnitude')
            : tooLarge(1),
        }),
      );
      setText(
        det,
        t('representations.checkDeterminant', {
          m,
          value: Number.isFinite(determinant.value)
            ? format.number(determinant.value, m === 'M' ? 'detFull' : 'exact', 'scientific')
            : tooLarge(determinant.value),
        }),
      );
      setText(norm, t('representations.checkNorm', { value: format.number(d.checks.norm.value, 'exact') }));
      orth.className = orthogonality.pass ? 'pass' : 'fail';
      det.className = determinant.pass ? 'pass' : 'fail';
      norm.className = d.checks.norm.pass ? 'pass' : 'fail';
      setText(checksNote, m === 'M' ? t('representations.checksTyped') : '');
    },
  };
}

/** R (or its nearest rotation, or the passive Rᵀ) in the layout chosen. */
function matrixReadoutCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const readout = matrixReadout(t, ctx.lang, (layout) => ctx.setState({ ...ctx.getState(), layout }));
  const passiveNote = h('p', { class: 'explain' });
  const matrixTitle = h('h2', { id: 'readout-heading' });
  return {
    id: 'matrix-readout',
    el: h('section', { class: 'card', 'aria-labelledby': 'readout-heading' }, matrixTitle, readout.el, passiveNote),
    update(state, d) {
      const title: MessageKey = d.typedMatrix
        ? state.passive
          ? 'representations.matrixNearestPassive'
          : 'representations.matrixNearest'
        : state.passive
          ? 'representations.matrixPassive'
          : 'representations.matrix';
      setText(matrixTitle, t(title));
      readout.set(mat3.toRows(d.shown), state.layout);
      setText(
        passiveNote,
        t(state.passive ? 'representations.passiveNote' : 'representations.activeNote', {
          fields: d.typedMatrix ? 'M' : 'R',
        }),
      );
    },
  };
}

/** The same rotation in three.js: its Euler order (reversed or not), or the quaternion when it has none. */
function threeCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const threeCode = h('p', { class: 'code' });
  return {
    id: 'three-order',
    el: cardSection(
      'card secondary',
      'three-heading',
      t('representations.threeOrder'),
      threeCode,
      h('p', { class: 'explain', text: t('representations.threeAnglesNote') }),
    ),
    update(state, d) {
      const twin = threeOrderOf(state.convention);
      const rad = state.anglesDeg.map((x) => x * DEG);
      if (!twin) {
        setText(
          threeCode,
          t('representations.threeNone', { name: state.convention, quat: d.q.map(codeNumber).join(', ') }),
        );
        return;
      }
      const inOrder = twin.reversed ? [...rad].reverse() : rad;
      const perAxis = [0, 0, 0];
      [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
      setText(
        threeCode,
        t(twin.reversed ? 'representations.threeReversed' : 'representations.threeSame', {
          args: perAxis.map(codeNumber).join(', '),
          order: twin.order,
          name: state.convention,
        }),
      );
    },
  };
}

/** q from (n, θ), in the reader's order, on three short lines (a narrow card). */
function quaternionFormulaCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const quatFormula = formula();
  const texSeparator = lang === 'fr' ? '\\,;\\ ' : ',\\ '; // French: a thin space before ';', as listSeparator
  const texTuple = (values: readonly number[]) =>
    `(${values.map((x) => format.tex(x, 'entryFull')).join(texSeparator)})`;
  return {
    id: 'quaternion-formula',
    el: cardSection('card secondary', 'formula-heading', t('representations.formula'), quatFormula.el),
    update(state, d) {
      const { axis, angle } = d.axisAngle;
      const vector = '\\mathbf{n}\\sin\\tfrac{\\theta}{2}',
        scalar = '\\cos\\tfrac{\\theta}{2}';
      const parts = state.qOrder === 'wxyz' ? [scalar, vector] : [vector, scalar];
      const q = quatInOrder([...vec3.scale(axis, Math.sin(angle / 2)), Math.cos(angle / 2)], state.qOrder);
      quatFormula.set(
        `\\begin{gathered}q = \\left(${parts.join(texSeparator)}\\right)` +
          `\\\\ \\mathbf{n} = ${texTuple(axis)},\\quad \\theta = ${format.texAngle(angle / DEG, 'angleFine')}` +
          `\\\\ q = ${texTuple(q)}\\end{gathered}`,
      );
    },
  };
}
