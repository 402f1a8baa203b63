/**
 * What several cards write: the mode's heading, why TR = RT, R's angle, M in TeX as its blocks; and the
 * page's formats with the decimals derive chose (so that two vectors, or a tiny turn, read apart).
 */
import type { DecimalsRole, MessageKey, Translate } from '../../../i18n';
import type { Formats } from '../../../ui/format';
import { mat4, type Mat4 } from '../../../math';
import { MAX_VECTOR_DIGITS, type Derived, type Mode, type State } from '../state';

const MODE_HEADING: Record<Mode, MessageKey> = {
  order: 'transforms.orderHeading',
  pivot: 'transforms.pivotHeading',
  barycenter: 'transforms.baryHeading',
  inverse: 'transforms.inverseHeading',
};

/** R's angle, with as many decimals as a turn R ≠ I needs not to read 0. */
export function angleText(f: Formats, d: Derived): string {
  return f.withDecimals('angle', d.angleDigits).angle(d.angleDeg, 'angle');
}

export function modeHeading(t: Translate, state: State, d: Derived): string {
  return t(state.mode === 'order' && d.order.commute ? 'transforms.orderHeadingSame' : MODE_HEADING[state.mode]);
}

/** Why TR = RT, when it does ('' when not). */
export function whyCommute(t: Translate, f: Formats, d: Derived): string {
  const { commute } = d.order;
  return commute
    ? t(`transforms.orderWhy_${commute}`, {
        axis: f.tuple(d.order.axis, 'entry'),
        digits: MAX_VECTOR_DIGITS,
        chord: f.magnitude(d.order.chord, 'tinyLength'),
      })
    : '';
}

/** A 4×4 as its blocks: the linear part | the translation, over 0 0 0 | 1. */
export function texBlock(f: Formats, m: Mat4, role: DecimalsRole = 'entry'): string {
  const body = mat4
    .toRows(m)
    .slice(0, 3)
    .map((row) => row.map((x) => f.tex(x, role)).join(' & '))
    .join(' \\\\ ');
  return `\\left(\\begin{array}{rrr|r} ${body} \\\\ \\hline 0 & 0 & 0 & 1\\end{array}\\right)`;
}

export const colourTex = (colour: string, body: string): string => `\\textcolor{${colour}}{${body}}`;
