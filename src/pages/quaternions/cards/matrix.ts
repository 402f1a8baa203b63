/** Quaternion ↔ matrix: R(q1), the trace shortcut back and the app's branch, and the near-180° presets. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { mat3 } from '../../../math';
import { withAngle, type Derived, type Lost, type State } from '../state';
import { line, quaternionFormats } from './parts';
import { MATRIX_TEX, SHORTCUT_TEX } from './tex';

/** Just short of a half turn: the shortcut's loss shows; the URL's 7 digits keep w ≈ 9 × 10⁻⁷. */
const NEAR_HALF_TURN_DEG = 179.9999;

const BRANCH_TEXT: Readonly<Record<Derived['matrix']['branch'], string>> = {
  w: '4w² = 1 + trace',
  x: '4x² = 1 + Mxx − Myy − Mzz',
  y: '4y² = 1 − Mxx + Myy − Mzz',
  z: '4z² = 1 − Mxx − Myy + Mzz',
};

/** The matrix of q1, and the two ways back with what each loses. */
function matrixReadout(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const { quatText, magnitude } = quaternionFormats(format);
  const matrixFormula = formula();
  matrixFormula.set(MATRIX_TEX);
  const matrixNumbers = formula();
  const shortcutFormula = formula();
  shortcutFormula.set(SHORTCUT_TEX);
  const traceLine = line(),
    exactLine = line(),
    shortcutLine = line(),
    appLine = line();
  const el = h(
    'div',
    {},
    h('p', { text: t('quaternions.matrixIntro') }),
    matrixFormula.el,
    matrixNumbers.el,
    h('p', { text: t('quaternions.shortcutIntro') }),
    shortcutFormula.el,
    traceLine,
    exactLine,
    shortcutLine,
    appLine,
    h('p', { class: 'explain', text: t('quaternions.shortcutWhy') }),
  );
  const lost = (l: Lost): string =>
    l.kind === 'none'
      ? t('quaternions.lostNone')
      : l.kind === 'all'
        ? t('quaternions.lostAll')
        : t('quaternions.lostDigits', { count: l.count });
  const update = (d: Derived) => {
    const m = d.matrix;
    const onePlus = format.number(1 + m.trace, 'entryFull', 'scientific');
    matrixNumbers.set(`R(q_1) = ${format.texMatrix(mat3.toRows(m.R), 'entryFull')}`);
    const r = format.number(m.r, 'entryFull', 'scientific');
    setText(traceLine, t('quaternions.trace', { trace: format.number(m.trace, 'trace'), onePlus, r }));
    setText(exactLine, t('quaternions.exact', { q: quatText(m.exact) }));
    setText(
      shortcutLine,
      d.claims.shortcut === 'result'
        ? t('quaternions.shortcutResult', {
            q: quatText(m.shortcut),
            error: magnitude(m.shortcutError),
            lost: lost(d.claims.shortcutLost),
          })
        : t(d.claims.shortcut === 'negativeRoot' ? 'quaternions.shortcutNegative' : 'quaternions.shortcutZero', {
            onePlus,
          }),
    );
    setText(
      appLine,
      t('quaternions.appResult', {
        branch: BRANCH_TEXT[m.branch],
        q: quatText(m.app),
        error: magnitude(m.appError),
        lost: lost(d.claims.appLost),
      }),
    );
  };
  return { el, update };
}

export function matrixCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const readout = matrixReadout(ctx);
  const preset = (deg: number, key: 'quaternions.near180' | 'quaternions.at180') => {
    const button = h('button', {
      type: 'button',
      class: 'quiet',
      text: t(key, { angle: format.angle(deg, 'angleFull') }),
    });
    button.addEventListener('click', () => ctx.setState(withAngle(ctx.getState(), 1, deg)));
    return button;
  };
  const el = cardSection(
    'card secondary',
    'matrix-heading',
    t('quaternions.matrix'),
    readout.el,
    h(
      'div',
      { class: 'segments' },
      preset(NEAR_HALF_TURN_DEG, 'quaternions.near180'),
      preset(180, 'quaternions.at180'),
    ),
  );
  return { id: 'matrix', el, update: (_state, d) => readout.update(d) };
}
