/**
 * M as it is stored (the lecture's layout, three.js, gl-matrix, GLSL), and the three.js code that builds it:
 * products of matrices, an Object3D's position, rotation and scale, a chain of local calls.
 */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { codeBlock } from '../../../ui/code';
import { matrixReadout } from '../../../ui/readout';
import { decimalsFor } from '../../../ui/parse';
import { cardSection, type Card } from '../../../ui/card';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import { mat4 } from '../../../math';
import {
  chainOf,
  chainSnippet,
  object3dSnippet,
  productsSnippet,
  type Call,
  type Chain,
  type Derived,
  type State,
} from '../state';

/** The product a chain of calls builds, factor by factor (consecutive translations as one T(v)). */
function texChain(f: Formats, calls: readonly Call[], scale: number): string[] {
  const out: string[] = [];
  let v: [number, number, number] | null = null;
  const flush = () => {
    if (v) out.push(`T\\big(${v.map((x) => f.tex(x, 'entry')).join(f.lang === 'fr' ? ';\\,' : ',\\,')}\\big)`);
    v = null;
  };
  for (const c of calls) {
    if (c.kind === 'translate') {
      v ??= [0, 0, 0];
      v['XYZ'.indexOf(c.axis)] = c.amount;
    } else {
      flush();
      const typed = f.withDecimals('angle', decimalsFor(c.deg, f.decimals('angleTyped')));
      out.push(`R_${c.axis.toLowerCase()}(${typed.tex(c.deg, 'angle')}^\\circ)`);
    }
  }
  flush();
  if (scale !== 1) out.push(`S(${f.tex(scale, 'det')})`);
  return out.length === 0 ? ['I'] : out;
}

/** A chain's product over as many lines as it takes (three factors a line): it must fit a 460 px card. */
function texProduct(name: string, factors: readonly string[], result: string): string {
  const lines: string[] = [];
  for (let i = 0; i < factors.length; i += 3)
    lines.push(`${i === 0 ? `\\mathtt{${name}.matrix} &= ` : '&\\quad '}${factors.slice(i, i + 3).join('\\,')}`);
  return factors.length <= 3 ? `${lines[0]} = ${result}` : `${lines.join('\\\\ ')}\\\\ &= ${result}`;
}

function texChainProducts(f: Formats, chain: Chain): string {
  const products = chain.objects.map((o) =>
    texProduct(o.name, texChain(f, o.calls, o.scale), o.label.replace('₁', '_1').replace('₂', '_2')),
  );
  return `\\begin{aligned}${products.join('\\\\[4pt]')}\\end{aligned}`;
}

export function storageCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const intro = h('p', {});
  const readout = matrixReadout(t, ctx.lang, (layout) => ctx.setState({ ...ctx.getState(), layout }));
  const products = codeBlock(t, { label: t('transforms.productsCode') });
  const object3d = codeBlock(t, { label: t('transforms.object3dCode') });
  const chain = codeBlock(t, { label: t('transforms.chainCode') });
  const chainFormula = formula();
  const object3dNote = h('p', { class: 'explain' });
  const el = cardSection(
    'card secondary',
    'transforms-storage-heading',
    t('transforms.storageHeading'),
    intro,
    readout.el,
    h('h3', { text: t('transforms.productsHeading') }),
    h('p', { class: 'explain', text: t('transforms.productsIntro') }),
    products.el,
    h('h3', { text: t('transforms.object3dHeading') }),
    object3dNote,
    object3d.el,
    h('h3', { text: t('transforms.chainHeading') }),
    h('p', { class: 'explain', text: t('transforms.chainIntro') }),
    chain.el,
    chainFormula.el,
    h('h3', { text: t('transforms.slideHeading') }),
    h('p', { text: t('transforms.slideRemark') }),
    h('p', { class: 'explain', text: t('transforms.slidePrecise') }),
  );
  return {
    id: 'storage',
    el,
    update(state, d) {
      const mode = state.mode;
      setText(intro, t(mode === 'order' ? 'transforms.storageIntroOrder' : 'transforms.storageIntro'));
      readout.set(mat4.toRows(d.M), state.layout);
      products.set(productsSnippet(state, d, t).code);
      object3d.set(object3dSnippet(state, d, t).code);
      const note =
        mode === 'order'
          ? 'transforms.object3dOrder'
          : mode === 'inverse'
            ? 'transforms.object3dInverse'
            : 'transforms.object3dPivot';
      setText(object3dNote, t(note));
      const c = chainOf(state, d);
      chain.set(chainSnippet(c).code);
      chainFormula.set(texChainProducts(ctx.format, c));
    },
  };
}
