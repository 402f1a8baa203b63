/** The polar decomposition of the key chosen, two ways: by the SVD, and by the iteration Rᵢ₊₁ = ½ (Rᵢ + Rᵢ⁻ᵀ). */
import { h, setText } from '../../../ui/dom';
import { formula, type Formula } from '../../../ui/formula';
import { select } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Formats } from '../../../ui/format';
import type { MessageKey, Translate } from '../../../i18n';
import { mat3, type Mat3 } from '../../../math';
import type { Derived, IterationPhase, Key, Polar, PolarReading, State, StepKind } from '../state';

const POLAR_NOTE: Record<PolarReading, MessageKey> = {
  positive: 'affine.polarPositive',
  negative: 'affine.polarNegative',
  negativeTie: 'affine.polarNegativeTie',
  rank2: 'affine.polarRank2',
  rank1: 'affine.polarRank1',
  rank0: 'affine.polarRank0',
};
const POLAR_WARNING: Record<PolarReading, MessageKey | null> = {
  positive: null,
  negative: 'affine.polarNegativeWarning',
  negativeTie: 'affine.polarNegativeWarning',
  rank2: 'affine.polarRank2Warning',
  rank1: 'affine.polarRank1Warning',
  rank0: 'affine.polarRank0Warning',
};
const PHASE: Record<StepKind, MessageKey> = {
  grows: 'affine.phaseGrows',
  slower: 'affine.phaseSlower',
  halves: 'affine.phaseHalves',
  faster: 'affine.phaseFaster',
  squares: 'affine.phaseSquares',
  rounding: 'affine.phaseRounding',
};

/** Two matrices side by side must fit a 460 px card: their role's fewer decimals. */
const compact = (format: Formats, m: Mat3) => format.texMatrix(mat3.toRows(m), 'entryCompact');

/** By the SVD: W, Σ, V and W Vᵀ, then R and D, and what they say about this key. */
function svdPart(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const intro = h('p', {});
  const svd: Formula = formula();
  const polar: Formula = formula();
  const note = h('p', { class: 'explain' });
  const warning = h('p', { class: 'warning' });
  return {
    els: [h('h3', { text: t('affine.svdHeading') }), intro, svd.el, polar.el, note, warning],
    set(p: Polar, key: string) {
      const Sigma = mat3.fromRows([
        [p.sigma[0], 0, 0],
        [0, p.sigma[1], 0],
        [0, 0, p.sigma[2]],
      ]);
      setText(intro, t('affine.svdIntro', { key, det: format.number(p.det, 'detFull', 'scientific') }));
      const m = (x: Mat3) => compact(format, x);
      svd.set(
        `\\begin{gathered}W = ${m(p.W)}\\quad \\Sigma = ${m(Sigma)}\\\\ V = ${m(p.V)}\\quad W V^{\\mathsf T} = ${m(p.O)}\\end{gathered}`,
      );
      polar.set(`R = ${m(p.R)}\\quad D = ${m(p.D)}`);
      const vars = {
        detO: format.number(p.detO, 'det'),
        eigen: format.tuple(p.dEigen, 'det', 'scientific'),
        agree: format.magnitude(p.svdAgrees, 'error'),
        sigma: format.tuple(p.sigma, 'det', 'scientific'),
      };
      setText(
        note,
        [
          t(POLAR_NOTE[p.reading], vars),
          ...(p.rank > 0 ? [t(p.agrees ? 'affine.polarAgrees' : 'affine.polarDiffers', vars)] : []),
        ].join(' '),
      );
      const warningKey = POLAR_WARNING[p.reading];
      setText(warning, warningKey ? t(warningKey) : '');
    },
  };
}

/** The sentence above the iteration's table: its phases, read from every row. */
function phasesText(t: Translate, format: Formats, p: Polar): string {
  const mag = (x: number) => format.magnitude(x, 'error');
  const steps = (ph: IterationPhase) =>
    ph.from === ph.to ? t('affine.iterStep', { n: ph.from }) : t('affine.iterSteps', { from: ph.from, to: ph.to });
  return p.phases
    .map((ph) =>
      t(PHASE[ph.kind], {
        steps: steps(ph),
        each: ph.from === ph.to ? '' : t('affine.phaseEach'),
        factor: mag(ph.factor),
        rounding: mag(p.rounding),
      }),
    )
    .join(t('affine.iterThen'));
}

/** The sentence under the table: where the iteration ended, after how many steps. */
function endText(t: Translate, format: Formats, p: Polar): string {
  const last = p.iteration!.at(-1)!;
  const count = p.iteration!.length - 1;
  const end = !p.converged
    ? 'affine.iterNotConverged'
    : p.kind === 'negative'
      ? 'affine.iterNegative'
      : 'affine.iterPositive';
  return t(end, {
    count,
    iterations: t(count === 1 ? 'affine.iteration' : 'affine.iterations'),
    det: format.number(mat3.determinant(last.Ri), 'detFull'),
    error: format.magnitude(last.toLimit, 'error'),
  });
}

function iterationTable(t: Translate, body: HTMLElement): HTMLElement {
  return h(
    'table',
    { class: 'iter-table' },
    h('caption', { text: t('affine.iterCaption') }),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: 'i' }),
        h('th', { scope: 'col', text: t('affine.iterToLimit') }),
        h('th', { scope: 'col', text: t('affine.iterOrthogonality') }),
        h('th', { scope: 'col', text: 'det Rᵢ' }),
      ),
    ),
    body,
  );
}

/** By the iteration: every row of it (or why it does not start), its phases, where it ended. */
function iterationPart(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const intro = h('p', {});
  const body = h('tbody');
  const table = iterationTable(t, body);
  const note = h('p', { class: 'explain' });
  return {
    els: [h('h3', { text: t('affine.iterHeading') }), intro, h('div', { class: 'iter-scroll' }, table), note],
    set(p: Polar, key: string) {
      body.replaceChildren();
      table.hidden = p.iteration === null;
      if (!p.iteration) {
        setText(intro, t(p.iterationStart === 'refused' ? 'affine.iterRefused' : 'affine.iterCannot', { key }));
        setText(note, '');
        return;
      }
      // every row: the sentence above the table reads its phases from them all
      for (const row of p.iteration) {
        body.append(
          h(
            'tr',
            {},
            h('th', { scope: 'row', text: String(row.i) }),
            h('td', { text: format.magnitude(row.toLimit, 'error') }),
            h('td', { text: format.magnitude(row.orthogonality, 'error') }),
            h('td', { text: format.number(mat3.determinant(row.Ri), 'detFull') }),
          ),
        );
      }
      setText(intro, t('affine.iterIntro', { key, phases: phasesText(t, format, p) }));
      setText(note, endText(t, format, p));
    },
  };
}

export function polarCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const which = select<Key>(
    t('affine.decompose'),
    [
      { value: 'm1', text: 'M₁' },
      { value: 'm2', text: 'M₂' },
    ],
    (polar) => ctx.setState({ ...ctx.getState(), polar }),
  );
  const svd = svdPart(ctx);
  const iteration = iterationPart(ctx);
  const el = cardSection(
    'card secondary',
    'polar-heading',
    t('affine.polarHeading'),
    which.el,
    h('div', {}, ...svd.els, ...iteration.els),
  );
  let shownPolar: Derived['polar'] | null = null;
  return {
    id: 'polar',
    el,
    update(state, d) {
      which.set(state.polar);
      // the polar decomposition of the chosen key: only when it changes
      if (shownPolar === d.polar) return;
      shownPolar = d.polar;
      const key = state.polar === 'm1' ? 'M₁' : 'M₂';
      svd.set(d.polar, key);
      iteration.set(d.polar, key);
    },
  };
}
