/**
 * The matrix typed row by row. A matrix that is not a rotation stays in the fields (in the state), explained,
 * while everything else shows its nearest rotation; a button puts that one in the fields.
 */
import { h, setText } from '../../../ui/dom';
import { matrixField } from '../../../ui/widgets';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { listSeparator, type MessageKey } from '../../../i18n';
import { mat3 } from '../../../math';
import { withMatrix, type Derived, type MatrixKind, type State } from '../state';

const NEAREST: Record<MatrixKind, MessageKey> = {
  zero: 'representations.nearestZero',
  rank1: 'representations.nearestRank1',
  flat: 'representations.nearestFlat',
  reflection: 'representations.nearestReflection',
  stretch: 'representations.nearestStretch',
};

export function matrixInputCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang } = ctx;
  const matrixTitle = h('h2', { id: 'matrix-heading' });
  const matrixNote = h('div', { class: 'warning', role: 'status' });
  const useNearest = h('button', {
    type: 'button',
    class: 'primary',
    hidden: true,
    text: t('representations.useNearest'),
  });
  const matrix = matrixField({
    // any finite entries: the URL keeps the rotation found, not the typed matrix (1e300 shows a stretch)
    label: t('representations.matrixInput'),
    size: 3,
    t,
    lang,
    range: [-Number.MAX_VALUE, Number.MAX_VALUE],
    onCommit: (rows) => {
      ctx.setState(withMatrix(ctx.getState(), mat3.fromRows(rows)));
      return null;
    },
  });
  useNearest.addEventListener('click', () => ctx.setState({ ...ctx.getState(), typed: null }));
  const notRotation = whyNotRotation(ctx);

  return {
    id: 'matrix-input',
    el: h(
      'section',
      { class: 'card secondary', 'aria-labelledby': 'matrix-heading' },
      matrixTitle,
      matrix.el,
      matrixNote,
      useNearest,
    ),
    update(_state, d) {
      matrix.set(mat3.toRows(d.fields));
      setText(matrixTitle, t(d.typedMatrix ? 'representations.matrixTyped' : 'representations.matrixEdit'));
      useNearest.hidden = !d.typedMatrix;
      setText(matrixNote, d.typedMatrix ? notRotation(d) : '');
    },
  };
}

/** Why a typed matrix is not a rotation, and what its nearest rotation is. */
function whyNotRotation(ctx: PageContext<State>): (d: Derived) => string {
  const { t, lang, format } = ctx;
  const magnitude = (x: number) =>
    Number.isFinite(x) ? format.magnitude(x, 'magnitude') : t('representations.tooLarge', { sign: '' });
  const determinant = (x: number, kind: MatrixKind) =>
    !Number.isFinite(x)
      ? t('representations.tooLarge', { sign: x < 0 ? '−' : '' })
      : x === 0 && (kind === 'reflection' || kind === 'stretch')
        ? t('representations.tooSmall')
        : format.number(x, 'detFull', 'scientific');
  return (d) => {
    const typed = d.typedMatrix!;
    const reasons: string[] = [];
    if (d.fails!.orthogonality)
      reasons.push(t('representations.failsOrthogonality', { value: magnitude(typed.orthogonality) }));
    if (d.fails!.determinant)
      reasons.push(t('representations.failsDeterminant', { value: determinant(typed.determinant, typed.kind) }));
    const stretches = `(${typed.stretches.map((x) => format.magnitude(x, 'stretch')).join(listSeparator(lang))})`;
    const nearest = t(typed.tie ? 'representations.nearestReflectionTie' : NEAREST[typed.kind], { stretches });
    return `${t('representations.notRotation', { reasons: reasons.join(lang === 'fr' ? ' ; ' : '; ') })} ${nearest}`;
  };
}
