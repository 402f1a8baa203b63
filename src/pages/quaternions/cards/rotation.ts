/** v typed, and q v q* step by step, by the lecture's three terms and by the matrix. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { numbersField } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Vec3 } from '../../../math';
import { withVector, type Derived, type State } from '../state';
import { committer } from './inputs';
import { line, quaternionFormats } from './parts';
import { ROTATION_TEX } from './tex';

/** The readout under the v field: q v q* and the lecture's form of it. */
function rotationReadout(ctx: PageContext<State>) {
  const { t } = ctx;
  const { tuple, magnitude } = quaternionFormats(ctx.format);
  const stepQv = line(),
    stepLeft = line(),
    stepResult = line();
  const rotationFormula = formula();
  rotationFormula.set(ROTATION_TEX);
  const termScaled = line(),
    termAlong = line(),
    termTurned = line(),
    termSum = line(),
    byMatrix = line();
  const agreement = line('explain');
  const el = h(
    'div',
    {},
    stepQv,
    stepLeft,
    stepResult,
    h('p', { text: t('quaternions.lectureForm') }),
    rotationFormula.el,
    termScaled,
    termAlong,
    termTurned,
    termSum,
    byMatrix,
    agreement,
  );
  const update = ({ rotation }: Derived) => {
    setText(stepQv, t('quaternions.stepQv', { value: tuple(rotation.qv) }));
    setText(stepLeft, t('quaternions.stepLeft', { value: tuple(rotation.left) }));
    setText(stepResult, t('quaternions.stepResult', { value: tuple(rotation.result), vPrime: tuple(rotation.vPrime) }));
    setText(termScaled, t('quaternions.termScaled', { value: tuple(rotation.scaled) }));
    setText(termAlong, t('quaternions.termAlong', { value: tuple(rotation.along) }));
    setText(termTurned, t('quaternions.termTurned', { value: tuple(rotation.turned) }));
    setText(termSum, t('quaternions.termSum', { value: tuple(rotation.lecture) }));
    setText(byMatrix, t('quaternions.byMatrix', { value: tuple(rotation.matrix) }));
    setText(agreement, t('quaternions.agreement', { error: magnitude(rotation.agreement) }));
  };
  return { el, update };
}

export function rotationCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang } = ctx;
  const commit = committer(ctx);
  const vField = numbersField({
    label: t('quaternions.vLabel'),
    count: 3,
    t,
    lang,
    onCommit: (values) => commit(withVector(ctx.getState(), values as unknown as Vec3)),
  });
  const readout = rotationReadout(ctx);
  const el = cardSection(
    'card secondary stack-fields',
    'rotation-heading',
    t('quaternions.rotation'),
    vField.el,
    readout.el,
  );
  return {
    id: 'rotation',
    el,
    update(state, d) {
      vField.set(state.v);
      readout.update(d);
    },
  };
}
