/** State → picture and readouts: the body turned by R, the checks, the matrix in every layout, three.js, formulas. */
import { createViewport } from '../../render/viewport';
import { rotatedBody, worldAxes } from '../../render/objects';
import { quatToThree, threeOrderOf } from '../../interop/three';
import { h, setText } from '../../ui/dom';
import { formula, texMatrix, texNumber } from '../../ui/formula';
import { codeNumber, matrixReadout } from '../../ui/readout';
import { formatNumber } from '../../i18n';
import { mat3 } from '../../math';
import type { PageContext } from '../../ui/page';
import type { Derived, State } from './state';

const GREEK = ['α', 'β', 'γ'] as const;

export interface View {
  readonly stage: HTMLElement;
  readonly readouts: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createView(ctx: PageContext<State>): View {
  const { t, lang } = ctx;
  const viewport = createViewport(t);
  const body = rotatedBody();
  viewport.scene.add(worldAxes(), body);

  const conventionNote = h('p', { class: 'explain' });
  const familyNote = h('p', { class: 'explain' });
  const gimbalNote = h('p', { class: 'warning', role: 'status' });
  const product = formula();
  const stage = h('div', { class: 'stage' }, viewport.el, h('div', { class: 'card' }, conventionNote, product.el, familyNote, gimbalNote));

  const checkItems = [h('li'), h('li'), h('li')] as const;
  const checks = h('section', { class: 'card', 'aria-labelledby': 'checks-heading' },
    h('h2', { id: 'checks-heading', text: t('rep.checks') }), h('ul', { class: 'checks' }, ...checkItems));

  const readout = matrixReadout(t, lang, (layout) => ctx.setState({ ...ctx.getState(), layout }));
  const passiveNote = h('p', { class: 'explain' });
  const matrixTitle = h('h2', { id: 'readout-heading' });
  const readoutCard = h('section', { class: 'card', 'aria-labelledby': 'readout-heading' }, matrixTitle, readout.el, passiveNote);

  const threeCode = h('p', { class: 'code' });
  const threeCard = h('section', { class: 'card', 'aria-labelledby': 'three-heading' },
    h('h2', { id: 'three-heading', text: t('rep.threeOrder') }), threeCode, h('p', { class: 'explain', text: t('rep.threeAnglesNote') }));

  const quatFormula = formula();
  const formulaCard = h('section', { class: 'card', 'aria-labelledby': 'formula-heading' },
    h('h2', { id: 'formula-heading', text: t('rep.formula') }), quatFormula.el);

  const fmt = (x: number, d = 4) => formatNumber(x, lang, d);
  const tiny = (x: number) => (x === 0 ? '0' : x.toExponential(1).replace('-', '−'));

  return {
    stage,
    readouts: h('div', { class: 'panels-group' }, checks, readoutCard, threeCard, formulaCard),
    update(state, d) {
      body.quaternion.copy(quatToThree(d.q));
      viewport.requestRender();
      const angles = state.anglesDeg.map((x) => `${fmt(x, 1)}°`);
      viewport.describe(t('rep.describe', { summary: `${state.convention} (${angles.join(', ')})` }));

      const factors = d.product.map((f) => `R${f.axis}(${GREEK[f.index]})`).join(' ');
      setText(conventionNote, t(d.intrinsic ? 'rep.intrinsic' : 'rep.extrinsic', { name: state.convention, product: factors }));
      setText(familyNote, t(d.properEuler ? 'rep.proper' : 'rep.tait'));
      const texFactors = d.product.map((f) => `R_${f.axis}(${texNumber(state.anglesDeg[f.index]!, lang, 1)}^\\circ)`).join('\\,');
      product.set(`R = ${texFactors} = ${texMatrix(mat3.toRows(d.R), lang, 3)}`);
      setText(gimbalNote, d.lockedCombination ? t('rep.gimbal', { what: d.lockedCombination }) : '');

      const [orth, det, norm] = checkItems;
      setText(orth, `${t('rep.orthogonality')} — ${t('rep.maxError', { value: tiny(d.checks.orthogonality) })}`);
      setText(det, `${t('rep.determinant')} — det = ${fmt(d.checks.determinant, 12)}`);
      setText(norm, `${t('rep.unitNorm')} — ‖q‖ = ${fmt(d.checks.norm, 12)}`);
      orth.className = d.checks.orthogonality < 1e-9 ? 'pass' : 'fail';
      det.className = Math.abs(d.checks.determinant - 1) < 1e-9 ? 'pass' : 'fail';
      norm.className = Math.abs(d.checks.norm - 1) < 1e-9 ? 'pass' : 'fail';

      setText(matrixTitle, state.passive ? `Rᵀ (${t('rep.passive')})` : t('rep.matrix'));
      readout.set(mat3.toRows(d.shown), state.layout);
      setText(passiveNote, t(state.passive ? 'rep.passiveNote' : 'rep.activeNote'));

      const twin = threeOrderOf(state.convention);
      const rad = state.anglesDeg.map((x) => (x * Math.PI) / 180);
      if (!twin) {
        setText(threeCode, t('rep.threeNone', { name: state.convention, quat: d.q.map(codeNumber).join(', ') }));
      } else {
        const inOrder = twin.reversed ? [...rad].reverse() : rad;
        const perAxis = [0, 0, 0];
        [...twin.order].forEach((letter, i) => (perAxis['XYZ'.indexOf(letter)] = inOrder[i]!));
        setText(threeCode, t(twin.reversed ? 'rep.threeReversed' : 'rep.threeSame', { args: perAxis.map(codeNumber).join(', '), order: twin.order, name: state.convention }));
      }

      const { axis, angle } = d.axisAngle;
      const half = angle / 2;
      const n = (x: number) => texNumber(x, lang, 4);
      quatFormula.set(
        `\\begin{gathered}q = \\left(\\mathbf{n}\\sin\\tfrac{\\theta}{2},\\ \\cos\\tfrac{\\theta}{2}\\right),\\quad \\mathbf{n} = (${axis.map(n).join(',\\ ')}),\\ \\theta = ${texNumber((angle * 180) / Math.PI, lang, 2)}^\\circ` +
        `\\\\ q = (${[...axis.map((x) => x * Math.sin(half)), Math.cos(half)].map(n).join(',\\ ')})\\end{gathered}`,
      );
    },
  };
}
