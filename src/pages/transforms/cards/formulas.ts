/**
 * The mode's card: its formulas with their numbers (TR against RT, the rotation about p₀ or p̄, the inverse
 * of M = [sR t; 0 1]), the checks the page made, and how to read the product.
 */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { Translate } from '../../../i18n';
import type { Card } from '../../../ui/card';
import type { Formats } from '../../../ui/format';
import type { PageContext } from '../../../ui/page';
import { mat3, vec3 } from '../../../math';
import { MAX_VECTOR_DIGITS, type Derived, type State } from '../state';
import { angleText, modeHeading, texBlock, whyCommute } from './texts';

/** What the card shows in one mode, piece by piece. */
interface ModeTexts {
  readonly intro: string;
  readonly formulaA: string;
  readonly formulaB: string;
  readonly noteA: string;
  readonly noteB: string;
  readonly formulaC: string;
  readonly noteC: string;
  /** Shown only when M reflects. */
  readonly warning: string | null;
  readonly kind: string;
}

function orderTexts(t: Translate, f: Formats, state: State, d: Derived): ModeTexts {
  const o = d.order;
  const wide = f.withDecimals('entry', o.digits);
  const diff = vec3.sub(state.trans, o.Rt);
  const R = f.texMatrix(mat3.toRows(d.R), 'entry');
  return {
    intro: t('transforms.orderIntro'),
    formulaA:
      '\\begin{aligned}M_1 = TR &= \\left(\\begin{array}{c|c} I & t \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & t \\\\ \\hline 0 & 1\\end{array}\\right)\\\\' +
      'M_2 = RT &= \\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} I & t \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & Rt \\\\ \\hline 0 & 1\\end{array}\\right)\\end{aligned}',
    formulaB: `R = ${R}\\quad t = ${wide.texColumn(state.trans, 'entry')}\\quad Rt = ${wide.texColumn(o.Rt, 'entry')}`,
    noteA: t('transforms.orderCheck', { error: f.magnitude(o.productError, 'error') }),
    noteB: o.commute
      ? t('transforms.orderSame', { why: whyCommute(t, f, d) })
      : t('transforms.orderArc', {
          Rt: wide.tuple(o.Rt, 'entry'),
          angle: angleText(f, d),
          axis: f.tuple(o.axis, 'entry'),
          radius: f.magnitude(o.radius, 'tinyLength'),
          chord: f.magnitude(o.chord, 'tinyLength'),
          diff: wide.tuple(diff, 'entry'),
        }),
    formulaC: `TR - RT = \\left(\\begin{array}{c|c} 0 & t - Rt \\\\ \\hline 0 & 0\\end{array}\\right),\\quad t - Rt = ${wide.texColumn(diff, 'entry')}`,
    noteC: '',
    warning: null,
    kind: t('transforms.orderRightToLeft'),
  };
}

/** The rotation about p₀: R p₀ = p₀ (M = R), or R alone moves p₀. */
function pivotTexts(
  t: Translate,
  f: Formats,
  d: Derived,
): Pick<ModeTexts, 'intro' | 'formulaA' | 'noteB' | 'formulaC'> {
  const parts = d.pivot;
  const wide = f.withDecimals('entry', parts.digits);
  const moved = f.magnitude(parts.moved, 'tinyLength');
  return {
    intro: t('transforms.pivotIntro'),
    formulaA:
      '\\begin{aligned}T(p_0)\\,R\\,T(-p_0) &= \\left(\\begin{array}{c|c} I & p_0 \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)\\left(\\begin{array}{c|c} I & -p_0 \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ &= \\left(\\begin{array}{c|c} R & p_0 - R\\,p_0 \\\\ \\hline 0 & 1\\end{array}\\right)\\end{aligned}',
    ...(parts.fixed
      ? {
          noteB: t(`transforms.pivotFixed_${parts.fixed}`, {
            axis: f.tuple(d.order.axis, 'entry'),
            digits: MAX_VECTOR_DIGITS,
            moved,
          }),
          formulaC: `R\\,p_0 = p_0 = ${f.texColumn(parts.point, 'entry')},\\quad M = \\left(\\begin{array}{c|c} R & p_0 - R\\,p_0 \\\\ \\hline 0 & 1\\end{array}\\right) = \\left(\\begin{array}{c|c} R & 0 \\\\ \\hline 0 & 1\\end{array}\\right)`,
        }
      : {
          noteB: t('transforms.pivotAlone', { Rp: wide.tuple(parts.Rp, 'entry'), moved }),
          formulaC: `R\\,p_0 = ${wide.texColumn(parts.Rp, 'entry')} \\neq p_0 = ${wide.texColumn(parts.point, 'entry')}`,
        }),
  };
}

/** The rotation about the teapot's barycenter p̄, against its bounding box's centre. */
function barycenterTexts(
  t: Translate,
  f: Formats,
  state: State,
  d: Derived,
): Pick<ModeTexts, 'intro' | 'formulaA' | 'noteB' | 'formulaC'> {
  const b = d.barycenter;
  const n = b.mesh.count;
  return {
    intro: t('transforms.baryIntro', { n, t: f.tuple(state.trans, 'entry') }),
    formulaA: `\\begin{aligned}\\bar p &= \\frac{1}{N}\\sum_{i=1}^{N} p_i = \\frac{1}{${n}}\\sum_{i=1}^{${n}} p_i = ${f.texColumn(b.barycenter, 'entryFull')}\\\\ c_{\\text{box}} &= \\tfrac12\\,(\\min_i p_i + \\max_i p_i) = ${f.texColumn(b.boxCentre, 'entryFull')}\\end{aligned}`,
    noteB: t('transforms.baryDistance', {
      distance: f.number(b.distance, 'lengthFull'),
      mesh: f.tuple(b.mesh.barycenter, 'entryFull'),
      box: f.tuple(b.mesh.boxCentre, 'entryFull'),
    }),
    formulaC: `\\lVert \\bar p - c_{\\text{box}} \\rVert = ${f.tex(b.distance, 'lengthFull')}`,
  };
}

/** What the pivot and the barycenter share: p − R p, and M p = p checked. */
function fixedPointTexts(t: Translate, f: Formats, state: State, d: Derived): ModeTexts {
  const pivot = state.mode === 'pivot';
  const parts = pivot ? d.pivot : d.barycenter;
  const p = pivot ? 'p_0' : '\\bar p';
  const wide = f.withDecimals('entry', parts.digits);
  const column = (v: readonly number[]) => wide.texColumn(v, 'entry');
  return {
    ...(pivot ? pivotTexts(t, f, d) : barycenterTexts(t, f, state, d)),
    formulaB: `\\begin{aligned}${p} - R\\,${p} &= ${column(parts.point)} - ${column(parts.Rp)} = ${column(parts.offset)}\\end{aligned}`,
    noteA: t('transforms.fixedCheck', {
      p: pivot ? 'p₀' : 'p̄',
      Mp: f.tuple(parts.Mp, 'entryFull'),
      error: f.magnitude(parts.fixedError, 'error'),
      product: f.magnitude(parts.productError, 'error'),
    }),
    noteC: '',
    warning: null,
    kind: t(pivot ? 'transforms.pivotSteps' : 'transforms.baryKind'),
  };
}

function inverseTexts(t: Translate, f: Formats, state: State, d: Derived): ModeTexts {
  const inv = d.inverse;
  const numbers = { s: f.number(state.s, 'det'), det: f.number(inv.det, 'detFull', 'scientific') };
  return {
    intro: t('transforms.inverseIntro'),
    formulaA: `\\begin{aligned}M^{-1} &= \\big(T(t)\\,R\\,S(s)\\big)^{-1} = S(\\tfrac1s)\\,R^{\\mathsf T}\\,T(-t)\\\\ &= \\left(\\begin{array}{c|c} \\tfrac{1}{s} R^{\\mathsf T} & -\\tfrac{1}{s} R^{\\mathsf T} t \\\\ \\hline 0 & 1\\end{array}\\right),\\quad \\tfrac1s = ${f.tex(1 / state.s, 'detFull')}\\end{aligned}`,
    formulaB: `\\mathtt{mat4.invert}(M) = ${texBlock(f, inv.numeric, 'entryFull')}`,
    noteA: t('transforms.inverseCheck', { error: f.magnitude(inv.inverseError, 'error') }),
    noteB: t('transforms.detNote', numbers),
    formulaC: `M\\,M^{-1} = ${texBlock(f, inv.product, 'entryFull')}`,
    noteC: t('transforms.productCheck', { error: f.magnitude(inv.productError, 'error') }),
    warning: inv.reflection ? t('transforms.reflection', numbers) : null,
    kind: t('transforms.inverseSteps'),
  };
}

export function formulasCard(ctx: PageContext<State>): Card<State, Derived> {
  const heading = h('h2', { id: 'transforms-mode-heading' });
  const intro = h('p', {});
  const [formulaA, formulaB, formulaC] = [formula(), formula(), formula()];
  const noteA = h('p', { class: 'value' });
  const noteB = h('p', {});
  const noteC = h('p', { class: 'value' });
  const warning = h('p', { class: 'warning' });
  const kind = h('p', { class: 'explain' });
  const el = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'transforms-mode-heading' },
    heading,
    intro,
    formulaA.el,
    formulaB.el,
    noteA,
    noteB,
    formulaC.el,
    noteC,
    warning,
    kind,
  );
  return {
    id: 'formulas',
    el,
    update(state, d) {
      const { t, format: f } = ctx;
      const texts =
        state.mode === 'order'
          ? orderTexts(t, f, state, d)
          : state.mode === 'inverse'
            ? inverseTexts(t, f, state, d)
            : fixedPointTexts(t, f, state, d);
      setText(heading, modeHeading(t, state, d));
      setText(intro, texts.intro);
      formulaA.set(texts.formulaA);
      formulaB.set(texts.formulaB);
      setText(noteA, texts.noteA);
      setText(noteB, texts.noteB);
      formulaC.set(texts.formulaC);
      setText(noteC, texts.noteC);
      warning.hidden = texts.warning === null;
      setText(warning, texts.warning ?? '');
      setText(kind, texts.kind);
    },
  };
}
