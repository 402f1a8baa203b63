/** q1 q2 component by component and in vector form, and whether the two orders agree. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { MessageKey } from '../../../i18n';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Derived, Order, State } from '../state';
import { card, line, quaternionFormats, type QuaternionFormats } from './parts';
import { COMPONENT_TEX, VECTOR_TEX } from './tex';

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

/** q1 q2's components as sums of four products, as the lecture writes them, then their values. */
function componentsTex(p: Derived['product'], { tex, texTuple }: QuaternionFormats): string {
  /** Four products added as the lecture writes them (its signs kept, a negative number in parentheses). */
  const termsTex = (terms: readonly number[], ops: readonly string[]) =>
    terms
      .map((x, i) => {
        const n = tex(x);
        return `${i === 0 ? '' : `${ops[i - 1]} `}${i > 0 && n.startsWith('-') ? `(${n})` : n}`;
      })
      .join(' ');
  const xyz = ['+', '+', '-'],
    w = ['-', '-', '-'];
  return (
    `\\begin{aligned}q_1 q_2 &= \\begin{pmatrix}${p.terms12.map((terms, i) => termsTex(terms, i < 3 ? xyz : w)).join(' \\\\ ')}\\end{pmatrix}` +
    ` \\\\ &= ${texTuple(p.p12)}\\end{aligned}`
  );
}

export function productCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const formats = quaternionFormats(ctx.format);
  const { tuple, quatText } = formats;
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
  const el = card(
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
  const heading = el.querySelector('h2')!;
  return {
    id: 'product',
    el,
    update(_state, d) {
      const p = d.product;
      componentNumbers.set(componentsTex(p, formats));
      setText(
        symmetric,
        t('quaternions.symmetric', {
          value: tuple(p.vector12.symmetric),
          scalar: ctx.format.number(p.vector12.scalar, 'entryFull'),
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
      setText(heading, t(HEADING[order]));
      setText(commuteNote, note ? t(note) : '');
    },
  };
}
