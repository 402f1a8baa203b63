/** Rodrigues' formula: the lecture's derivation (v∥, v⊥ turned in their plane), then its three terms, in numbers. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { vec3 } from '../../../math';
import type { Derived, State } from '../state';
import { texTools } from './tex';

export function formulaCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const derivation = formula();
  const rodriguesFormula = formula();
  const coefficientNote = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'aa-formula-heading',
    t('axis-angle.formula'),
    h('p', { class: 'explain', text: t('axis-angle.derivationIntro') }),
    derivation.el,
    h('p', { class: 'explain', text: t('axis-angle.formulaIntro') }),
    rodriguesFormula.el,
    coefficientNote,
  );
  const { number: tex, plus, column: col } = texTools(format);
  const entry = (x: number) => format.number(x, 'entryFull');

  return {
    id: 'formula',
    el,
    update(state, d) {
      const n = d.n.unit;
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
        t('axis-angle.coefficients', {
          angle: format.angle(state.angleDeg, 'angleFine'),
          cos: entry(d.cos),
          sin: entry(d.sin),
          oneMinusCos: entry(d.oneMinusCos),
          dot: entry(d.vDotN),
          k: entry(k),
        }),
      );
    },
  };
}
