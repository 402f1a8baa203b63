/** The special cases: which one this M is, when N = M or N ∝ M, and why translations do not matter. */
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import { readings } from '../readings';
import type { CaseHere, Derived, State } from '../state';

const CASE_TEXT: Record<CaseHere, MessageKey> = {
  singular: 'normals.hereSingular',
  rotation: 'normals.hereRotation',
  orthogonalMirror: 'normals.hereOrthogonalMirror',
  uniform: 'normals.hereUniform',
  eigenCube: 'normals.hereGeneralNoError',
  eigen: 'normals.hereEigen',
  nearlyEigen: 'normals.hereNearlyEigen',
  general: 'normals.hereGeneral',
};

export function specialCasesCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const read = readings(format);
  const caseRotation = h('p', {}),
    caseUniform = h('p', {}),
    caseTranslation = h('p', {}),
    caseHere = h('p', { class: 'normals-here' });
  const el = cardSection(
    'card secondary',
    'normals-cases-heading',
    t('normals.casesHeading'),
    caseHere,
    caseRotation,
    caseUniform,
    caseTranslation,
    h('p', { class: 'explain', text: t('normals.slideRemark') }),
  );
  return {
    id: 'special-cases',
    el,
    update(_state, d) {
      setText(
        caseHere,
        t(CASE_TEXT[d.claims.caseHere], {
          diff: d.nMinusM === null ? '' : format.magnitude(d.nMinusM, 'error'),
          s: read.uniformScale(d),
          angle: read.maxError(d),
        }),
      );
      setText(caseRotation, t('normals.caseRotation'));
      setText(caseUniform, t('normals.caseUniform'));
      setText(caseTranslation, t('normals.caseTranslation', { offset: format.tuple(d.layout.offset, 'entry') }));
    },
  };
}
