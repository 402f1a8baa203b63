/** SLERP's formula with its numbers, and the same path on the manifold: R1 exp(t log(R1ᵀ R2)). */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import { DEG, type Vec3 } from '../../../math';
import type { Derived, State } from '../state';

const MANIFOLD_KEY = {
  same: 'interpolation.manifoldSame',
  long: 'interpolation.manifoldShort',
  halfTurn: 'interpolation.manifoldHalfTurn',
} as const;

/** A unit axis as a TeX tuple (the list separator of the language). */
const axisTex = (v: Vec3, format: Formats) =>
  `(${v.map((x) => format.tex(x, 'entry')).join(format.lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;

function slerpTex(state: State, { at, ends }: Derived, format: Formats): string {
  const q2Tex = ends.flipped ? '(-q_2)' : 'q_2';
  const [w1, w2] = at.weights;
  return (
    '\\begin{aligned}' +
    `q(t) &= \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\,q_1 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\,${q2Tex}\\\\` +
    `\\cos\\Omega &= q_1\\cdot ${q2Tex} = ${format.tex(Math.cos(ends.omegaRad), 'entryFull')},` +
    `\\quad \\Omega = ${format.texAngle(ends.omegaRad / DEG)}\\\\` +
    `q(${format.tex(state.t, 't')}) &= ${format.tex(w1, 'entryFull')}\\,q_1 + ${format.tex(w2, 'entryFull')}\\,${q2Tex}` +
    '\\end{aligned}'
  );
}

function manifoldTex({ at, ends }: Derived, format: Formats): string {
  const { axis, angle: logAngleRad } = ends.log;
  const omegaDeg = ends.omegaRad / DEG;
  const fullTurn = format.angleUnit === 'deg' ? '360^\\circ' : '2\\pi';
  return (
    '\\begin{aligned}' +
    'R_1 \\exp\\!\\big(t \\log(R_1^{\\mathsf T} R_2)\\big) &= R_1\\,R_{n}(t\\,\\theta)\\\\' +
    `n = ${axisTex(axis, format)},\\ \\theta &= ${format.texAngle(logAngleRad / DEG)}` +
    // the exported TeX carries the note's caveat: the SLERP shown turns the other way round, 2Ω = 360° − θ
    (at.manifoldIs === 'long'
      ? `\\\\ \\text{SLERP } q_1 \\to q_2:\\ 2\\Omega &= ${format.texAngle(2 * omegaDeg)} = ${fullTurn} - \\theta`
      : '') +
    '\\end{aligned}'
  );
}

export function slerpCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const slerpFormula = formula();
  const slerpNote = h('p', { class: 'explain' });
  const manifoldFormula = formula();
  const manifoldNote = h('p', { class: 'value' });
  return {
    id: 'slerp',
    el: cardSection(
      'card secondary',
      'interp-slerp-heading',
      t('interpolation.slerpHeading'),
      slerpFormula.el,
      slerpNote,
      h('p', { text: t('interpolation.manifoldIntro') }),
      manifoldFormula.el,
      manifoldNote,
    ),
    update(state, d) {
      const omegaDeg = d.ends.omegaRad / DEG;
      slerpFormula.set(slerpTex(state, d, format));
      setText(
        slerpNote,
        d.ends.omegaZero
          ? t('interpolation.omegaZero')
          : t('interpolation.slerpNote', { omega: format.angle(omegaDeg), twice: format.angle(2 * omegaDeg) }),
      );
      manifoldFormula.set(manifoldTex(d, format));
      const difference = format.magnitude(d.at.manifoldDifference, 'error');
      setText(manifoldNote, t(MANIFOLD_KEY[d.at.manifoldIs], { difference }));
    },
  };
}
