/** The lecture's seven steps with the values of M₁, M₂ and t, and what the shortcut of step 4 costs. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Formats } from '../../../ui/format';
import type { MessageKey, Translate } from '../../../i18n';
import { mat3, mat4, type Mat3 } from '../../../math';
import type { Derived, KeyParts, State } from '../state';

const STEP_TITLES: readonly MessageKey[] = [
  'affine.step1',
  'affine.step2',
  'affine.step3',
  'affine.step4',
  'affine.step5',
  'affine.step6',
  'affine.step7',
];

const SHORTCUT_TEX =
  '\\begin{gathered}r = \\sqrt{1 + M_{xx} + M_{yy} + M_{zz}}\\\\ q = \\Big(\\tfrac{M_{zy} - M_{yz}}{2r},\\ \\tfrac{M_{xz} - M_{zx}}{2r},\\ \\tfrac{M_{yx} - M_{xy}}{2r},\\ \\tfrac{r}{2}\\Big)\\end{gathered}';
const SLERP_TEX = `q(t) = \\mathrm{SLERP}(q_1, q_2, t) = \\frac{\\sin((1-t)\\,\\Omega)}{\\sin\\Omega}\\,q_1 + \\frac{\\sin(t\\,\\Omega)}{\\sin\\Omega}\\,q_2`;

/** Each step's formula, with this state's numbers. */
function stepFormulas(state: State, d: Derived, format: Formats): string[] {
  const { k1, k2 } = d,
    s = d.at.steps;
  /** Two matrices side by side must fit a 460 px card: their role's fewer decimals. */
  const compact = (m: Mat3) => format.texMatrix(mat3.toRows(m), 'entryCompact');
  const tex = (m: Mat3) => format.texMatrix(mat3.toRows(m), 'entry');
  const at = format.tex(state.t, 't');
  return [
    `p_1 = ${format.texColumn(k1.p, 'entry')} \\qquad p_2 = ${format.texColumn(k2.p, 'entry')}`,
    `\\begin{gathered}R_1 = ${compact(k1.R)}\\quad R_2 = ${compact(k2.R)}\\\\ D_1 = ${compact(k1.D)}\\quad D_2 = ${compact(k2.D)}\\end{gathered}`,
    `\\begin{aligned}D(t) &= (1-t)\\,D_1 + t\\,D_2\\\\ D(${at}) &= ${tex(s.D)}\\end{aligned}`,
    SHORTCUT_TEX,
    SLERP_TEX,
    `R(${at}) = ${tex(s.R)}`,
    `\\begin{aligned}M(t) &= \\left(\\begin{array}{c|c} R(t)\\,D(t) & p(t) \\\\ \\hline 0 & 1\\end{array}\\right)\\\\ M(${at}) &= ${format.texMatrix(mat4.toRows(s.M), 'entry')}\\end{aligned}`,
  ];
}

/** The line above each step's formula ('' where none). */
function stepNotes(state: State, d: Derived, format: Formats): string[] {
  const { k1, k2 } = d,
    s = d.at.steps;
  return [
    '',
    '',
    `p(t) = (1 − t) p₁ + t p₂ = ${format.tuple(s.p, 'entry')}`,
    `q₁ = ${format.tuple(k1.q, 'entryFull')}   q₂ = ${format.tuple(k2.q, 'entryFull')}`,
    `q(${format.number(state.t, 't')}) = ${format.tuple(s.q, 'entryFull')}`,
    '',
    '',
  ];
}

/** Step 4's shortcut on each key: its trace, r, its q and how far off the robust one; or where it divides by 0. */
function shortcutText(t: Translate, format: Formats, k: KeyParts, n: 1 | 2): string {
  const sub = n === 1 ? '₁' : '₂';
  const trace = format.number(k.trace, 'entryFull');
  return k.shortcut.q
    ? t('affine.shortcutKey', {
        sub,
        trace,
        r: format.number(k.shortcut.r, 'entryFull', 'scientific'),
        q: format.tuple(k.shortcut.q, 'entryFull'),
        error: format.magnitude(k.shortcut.error!, 'error'),
      })
    : t('affine.shortcutFailsKey', { sub, trace });
}

/**
 * Said only where the shortcut gives a q (r = 0 is the key's own 'divides by zero' line); its error as
 * measured, never assumed.
 */
function near180Text(t: Translate, format: Formats, d: Derived): string {
  const worst = d.shortcutNear180;
  return worst && worst.shortcut.error !== null
    ? t('affine.shortcutNear180', {
        angle: format.angle(worst.angleDeg, 'angleFine'),
        r: format.number(worst.shortcut.r, 'brief', 'scientific'),
        gain: format.magnitude(1 / (2 * worst.shortcut.r), 'error'),
        error: format.magnitude(worst.shortcut.error, 'error'),
      })
    : '';
}

export function stepsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const formulas = STEP_TITLES.map(() => formula());
  const notes = STEP_TITLES.map(() => h('p', { class: 'value' }));
  const shortcutNote = h('p', { class: 'explain' });
  const shortcutWarning = h('p', { class: 'warning' });
  const slerpNote = h('p', { class: 'explain' });
  const checkNote = h('p', { class: 'value' });
  const after = (i: number) =>
    i === 3 ? [shortcutNote, shortcutWarning] : i === 4 ? [slerpNote] : i === 6 ? [checkNote] : [];
  const el = cardSection(
    'card secondary',
    'steps-heading',
    t('affine.stepsHeading'),
    h('p', { class: 'explain', text: t('affine.stepsIntro') }),
    h(
      'ol',
      { class: 'steps' },
      ...STEP_TITLES.map((key, i) =>
        h('li', {}, h('p', { class: 'step-title', text: t(key) }), notes[i]!, formulas[i]!.el, ...after(i)),
      ),
    ),
  );
  return {
    id: 'steps',
    el,
    update(state, d) {
      stepFormulas(state, d, format).forEach((tex, i) => formulas[i]!.set(tex));
      stepNotes(state, d, format).forEach((text, i) => setText(notes[i]!, text));
      setText(shortcutNote, `${shortcutText(t, format, d.k1, 1)} ${shortcutText(t, format, d.k2, 2)}`);
      setText(shortcutWarning, near180Text(t, format, d));
      setText(
        slerpNote,
        t(d.flipped ? 'affine.slerpFlipped' : 'affine.slerpKept', { dot: format.number(d.dot, 'dot') }),
      );
      setText(checkNote, t('affine.checkInterpolate', { error: format.magnitude(d.at.agreement, 'error') }));
    },
  };
}
