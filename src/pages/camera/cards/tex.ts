/** The page's TeX: a coloured body, a tuple, and a matrix with each entry coloured by its column or row. */
import type { Formats } from '../../../ui/format';
import { mat4, type Mat4 } from '../../../math';
import { COLUMN_COLORS, css } from './scene';

export const colour = (k: number, body: string): string => `\\textcolor{${css(k)}}{${body}}`;

/** A tuple of entries as TeX: `(0.500,\ 1.000)`, in French `(0{,}500 ;\ 1{,}000)`. */
export const texTuple = (format: Formats, values: readonly number[]): string =>
  `(${values.map((x) => format.tex(x, 'entry')).join(format.lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;

/** A matrix as TeX, each entry coloured by `color(row, column)` (null: not coloured). */
function texColoured(format: Formats, m: Mat4, color: (r: number, c: number) => number | null): string {
  const rows = mat4.toRows(m).map((row, r) =>
    row
      .map((x, c) => {
        const n = format.tex(x, 'entry');
        const k = color(r, c);
        return k === null ? n : colour(k, n);
      })
      .join(' & '),
  );
  return `\\begin{pmatrix}${rows.join(' \\\\ ')}\\end{pmatrix}`;
}

/** Cam with its columns coloured (right, up, back, eye). */
export const texCam = (format: Formats, Cam: Mat4): string =>
  texColoured(format, Cam, (r, col) => (r < 3 ? COLUMN_COLORS[col]! : null));
/** View with its rotation's rows coloured: Oᵀ's rows are right, up, back. */
export const texView = (format: Formats, View: Mat4): string =>
  texColoured(format, View, (r, col) => (r < 3 && col < 3 ? COLUMN_COLORS[r]! : null));
