/** The numbers at t: the matrix lerp's M(t) itself, each other method's quaternion (and the Euler lerp's angles). */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3, vec3 } from '../../../math';
import { perMethod, type Derived, type Method, type State } from '../state';
import { METHOD_COLOUR, METHOD_NAME } from './methods';

export function numbersCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const numbersIntro = h('p', {});
  const matrixFormula = formula();
  const matrixNote = h('p', { class: 'value' });
  const quatLines = perMethod(() => h('p', { class: 'value' })); // the matrix lerp's is its matrix, above
  const eulerLine = h('p', { class: 'value' });
  const heading = (m: Method) => h('h3', { style: `color: ${METHOD_COLOUR[m]}`, text: t(METHOD_NAME[m]) });
  // a card of numbers written out in full: the quaternions' entries and det M(t) get the full decimals
  const quatText = (q: readonly number[] | null) =>
    q === null ? t('interpolation.undefined') : format.tuple(q, 'entryFull');
  return {
    id: 'numbers',
    el: cardSection(
      'card secondary',
      'interp-numbers-heading',
      t('interpolation.numbers'),
      numbersIntro,
      heading('matrix'),
      matrixFormula.el,
      matrixNote,
      h('p', { class: 'explain', text: t('interpolation.lectureSlip') }),
      heading('euler'),
      eulerLine,
      quatLines.euler,
      heading('lerp'),
      quatLines.lerp,
      heading('slerp'),
      quatLines.slerp,
    ),
    update(state, { at }) {
      setText(numbersIntro, t('interpolation.numbersIntro', { t: format.number(state.t, 't') }));
      const M = format.texMatrix(mat3.toRows(at.M), 'entry');
      matrixFormula.set(`M(${format.tex(state.t, 't')}) = (1-t)\\,R_1 + t\\,R_2 = ${M}`);
      setText(
        matrixNote,
        t('interpolation.matrixNumbers', {
          det: format.number(at.det, 'entryFull'),
          error: format.magnitude(at.orthogonalityError, 'magnitude'),
          // |M(t) p| of a unit p: how much M(t) shrinks the traced point, a scale factor
          length: format.number(vec3.length(at.points.matrix), 'det'),
        }),
      );
      setText(eulerLine, t('interpolation.eulerAngles', { angles: format.angles(at.eulerDeg) }));
      for (const m of ['euler', 'lerp', 'slerp'] as const) setText(quatLines[m], `q(t) = ${quatText(at.q[m])}`);
    },
  };
}
