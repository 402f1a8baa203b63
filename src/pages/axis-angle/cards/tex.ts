/** The TeX pieces of the page's formulas: numbers written in full, columns, matrices, angles. */
import { mat3, type Mat3 } from '../../../math';
import type { Formats } from '../../../ui/format';

export interface TexTools {
  number(x: number): string;
  /** `+ 0.5000` or `- 1.0000` (never `+ -1.0000`), for a coefficient after the first term. */
  plus(x: number): string;
  /** Tiny non-zero values in × 10ⁿ form, not as 0.0000 (‖u1×u2‖ of nearly parallel vectors is not 0). */
  small(x: number): string;
  column(v: readonly number[], number?: (x: number) => string): string;
  angle(deg: number): string;
  matrix(m: Mat3): string;
}

export function texTools(format: Formats): TexTools {
  const number = (x: number) => format.tex(x, 'entryFull');
  return {
    number,
    plus: (x) => (number(x).startsWith('-') ? `- ${number(-x)}` : `+ ${number(x)}`),
    small: (x) => format.tex(x, 'entryFull', 'scientific'),
    column: (v, each = number) => `\\begin{pmatrix}${v.map((x) => each(x)).join('\\\\')}\\end{pmatrix}`,
    angle: (deg) => format.texAngle(deg, 'angleFine'),
    matrix: (m) => format.texMatrix(mat3.toRows(m), 'entryFull'),
  };
}
