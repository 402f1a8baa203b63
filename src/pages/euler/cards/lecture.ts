/** The lecture's example at the lock: the product at the nearest lock, in closed form and in numbers; the slide's. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import type { Derived, LockEntry, State } from '../state';
import { AXES, GREEK, GREEK_TEX, lockCombination, lockPair } from './names';

/** The slide's own example and closed form ("Limitations des angles d'Euler"), as it prints them. */
const SLIDE_TEX =
  '\\begin{aligned}&R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)\\\\&\\quad= \\begin{pmatrix} 0 & 0 & 1 \\\\ \\sin(\\alpha+\\gamma) & \\cos(\\alpha+\\gamma) & 0 \\\\ -\\cos(\\alpha+\\gamma) & \\sin(\\alpha+\\gamma) & 0 \\end{pmatrix}\\end{aligned}';
const LOCK_RAD_TEX: Readonly<Record<number, string>> = { [-90]: '-\\pi/2', 0: '0', 90: '\\pi/2', 180: '\\pi' };

type Factor = { axis: number; index: number };

/** The product at the lock = R(outer ± inner) R(middle) = its closed form = its numbers. */
function lockTex(d: Derived, format: Formats): string {
  const { lock } = d;
  const [outer, inner] = lockPair(d);
  const combinationTex = `${GREEK_TEX[outer]}${lock.sign > 0 ? '+' : '-'}${GREEK_TEX[inner]}`;
  const middleTex = format.angleUnit === 'deg' ? `${lock.middleDeg}^\\circ` : LOCK_RAD_TEX[lock.middleDeg]!;
  const factorTex = (f: Factor) => `R_${AXES[f.axis]}(${f.index === 1 ? middleTex : GREEK_TEX[f.index]})`;
  const entryTex = (e: LockEntry) => {
    if (e.coefficient === 0) return '0';
    const sign = e.coefficient < 0 ? '-' : '';
    return e.term === 'one' ? `${sign}1` : `${sign}\\${e.term}(${combinationTex})`;
  };
  const rows = lock.entries.map((row) => row.map(entryTex).join(' & ')).join(' \\\\ ');
  const symbolic = `\\begin{pmatrix}${rows}\\end{pmatrix}`;
  const [first, middle] = d.ringFactors as [Factor, Factor];
  return (
    `\\begin{aligned}&${d.ringFactors.map(factorTex).join('\\,')} = ` +
    `R_${AXES[first.axis]}(${combinationTex})\\,${factorTex(middle)}\\\\` +
    `&\\quad= ${symbolic}\\\\&\\quad= ${format.texMatrix(lock.rows, 'entry')}` +
    `\\quad (${combinationTex} = ${format.texAngle(lock.combinationDeg)})\\end{aligned}`
  );
}

export function lectureCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const lectureIntro = h('p', {});
  const lectureFormula = formula();
  const lectureCheck = h('p', { class: 'value' });
  const lectureNote = h('p', { class: 'explain' });
  const slideNote = h('p', {});
  const slideFormula = formula();
  slideFormula.set(SLIDE_TEX);
  return {
    id: 'lecture',
    el: cardSection(
      'card secondary',
      'lecture-heading',
      t('euler.lecture'),
      lectureIntro,
      lectureFormula.el,
      lectureCheck,
      lectureNote,
      slideNote,
      slideFormula.el,
    ),
    update(_state, d) {
      const { lock } = d;
      lectureFormula.set(lockTex(d, format));
      const middle = `${GREEK[1]} = ${format.angle(lock.middleDeg, 'angleWhole')}`;
      setText(lectureIntro, t('euler.lectureIntro', { middle }));
      setText(lectureCheck, t('euler.lectureCheck', { error: format.magnitude(lock.closedFormError, 'error') }));
      setText(
        lectureNote,
        t(lock.sign > 0 ? 'euler.lectureSum' : 'euler.lectureDifference', {
          what: lockCombination(d),
          value: format.angle(lock.combinationDeg),
        }),
      );
      setText(slideNote, t(lock.isSlide ? 'euler.lectureIsSlide' : 'euler.lectureSlide'));
      slideFormula.el.hidden = lock.isSlide;
    },
  };
}
