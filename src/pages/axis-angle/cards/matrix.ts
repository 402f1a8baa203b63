/** The matrix form: R = cos θ I + sin θ K + (1 − cos θ) n nᵀ with K and n nᵀ in numbers, R v, and the K² form. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, State } from '../state';
import { texTools } from './tex';

export function matrixCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const matrixFormula = formula();
  const k2Formula = formula();
  const rvNote = h('p', { class: 'value' });
  const slipNote = h('p', { class: 'explain' });
  const el = cardSection(
    'card secondary',
    'aa-matrix-heading',
    t('axis-angle.matrix'),
    matrixFormula.el,
    rvNote,
    h('p', { text: t('axis-angle.k2Intro') }),
    k2Formula.el,
    slipNote,
  );
  const { matrix, column: col } = texTools(format);
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');

  return {
    id: 'matrix',
    el,
    update(_state, d) {
      matrixFormula.set(
        `\\begin{aligned}R(n,\\theta) &= \\cos\\theta\\,I + \\sin\\theta\\,K + (1-\\cos\\theta)\\,n n^{\\mathsf T}\\\\` +
          `K &= \\begin{pmatrix}0&-n_z&n_y\\\\n_z&0&-n_x\\\\-n_y&n_x&0\\end{pmatrix} = ${matrix(d.K)}\\\\` +
          `n n^{\\mathsf T} &= ${matrix(d.nnT)}\\\\R &= ${matrix(d.R)}\\\\R\\,v &= ${col(d.Rv)}\\end{aligned}`,
      );
      setText(
        rvNote,
        t('axis-angle.rv', { rv: tuple(d.Rv), prime: tuple(d.vPrime), diff: format.magnitude(d.rvDiff, 'error') }),
      );
      k2Formula.set(
        `\\begin{aligned}K^2 &= n n^{\\mathsf T} - I = ${matrix(d.K2)}\\\\` +
          `R &= I + \\sin\\theta\\,K + (1-\\cos\\theta)\\,K^2\\end{aligned}`,
      );
      setText(
        slipNote,
        t('axis-angle.slip', {
          error: format.magnitude(d.k2Error, 'error'),
          diff: format.magnitude(d.formsDiff, 'error'),
          det: format.number(d.slideMixDet, 'detFull'),
        }),
      );
    },
  };
}
