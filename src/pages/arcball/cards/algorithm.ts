/** The slide's algorithm with the numbers: d, q and q̂ of each cursor, then R's axis n and angle θ. */
import { h } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG } from '../../../math';
import type { Derived, Projection, State } from '../state';

/** The lines of one cursor: its distance d against 1/√2, its projection q and ‖q‖, q's direction q̂. */
function cursorLines(ctx: PageContext<State>, i: 1 | 2, pr: Projection, texTuple: (v: readonly number[]) => string) {
  const sphere = pr.branch === 'sphere';
  const length =
    pr.lengthVsOne === 'one'
      ? '= 1'
      : `= ${ctx.format.withDecimals('entryFull', pr.lengthDigits).tex(pr.length, 'entryFull')} > 1`;
  const d = ctx.format.withDecimals('entryFull', pr.dDigits).tex(pr.d, 'entryFull');
  const surface = sphere ? `\\bigl(p_${i},\\ \\sqrt{1-d_${i}^2}\\bigr)` : `\\bigl(p_${i},\\ \\tfrac{1}{2d_${i}}\\bigr)`;
  return (
    `d_${i} &= \\lVert p_${i}\\rVert = ${d} ${sphere ? '<' : '\\ge'} \\tfrac{1}{\\sqrt2}\\\\` +
    `q_${i} &= ${surface} = ${texTuple(pr.q)},\\quad \\lVert q_${i}\\rVert ${length}\\\\` +
    `\\hat q_${i} &= ${texTuple(pr.unit)}\\\\`
  );
}

function algorithmTex(ctx: PageContext<State>, d: Derived): string {
  const { format } = ctx;
  const sep = ctx.lang === 'fr' ? ' \\,;\\, ' : ',\\ ';
  const texTuple = (v: readonly number[]) => `(${v.map((x) => format.tex(x, 'entryFull')).join(sep)})`;
  const b = d.between;
  const cross = '\\lVert\\hat q_1\\times\\hat q_2\\rVert';
  const axis = b.axis
    ? texTuple(b.axis)
    : `\\text{—}\\quad (${cross} = ${format.tex(b.crossLength, 'length', 'scientific')} \\le 10^{-9})`;
  const angle = format.texAngle(b.angleRad / DEG, 'angleFine');
  return (
    `\\begin{aligned}${cursorLines(ctx, 1, b.q1, texTuple)}${cursorLines(ctx, 2, b.q2, texTuple)}` +
    `n &= \\frac{\\hat q_1\\times\\hat q_2}{${cross}} = ${axis}\\\\` +
    `\\theta &= \\operatorname{atan2}(${cross},\\ \\hat q_1\\cdot\\hat q_2) = ${angle}\\end{aligned}`
  );
}

export function algorithmCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const algorithm = formula();
  const el = cardSection(
    'card secondary',
    'arcball-formula-heading',
    t('arcball.algorithm'),
    algorithm.el,
    h('p', { class: 'explain', text: t('arcball.algorithmNote') }),
    h('p', { class: 'explain', text: t('arcball.surfaceNote') }),
  );
  return { id: 'algorithm', el, update: (_state, d) => algorithm.set(algorithmTex(ctx, d)) };
}
