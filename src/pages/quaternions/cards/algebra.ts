/** The product table of 1, i, j, k, and q1's conjugate, norm and inverse. */
import { h, setText } from '../../../ui/dom';
import { formula } from '../../../ui/formula';
import type { Translate } from '../../../i18n';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { UNITS, unitProduct, type Derived, type State, type Unit } from '../state';
import { line, quaternionFormats } from './parts';

const UNITS_TEX = String.raw`\begin{gathered} \mathbf{i}^2 = \mathbf{j}^2 = \mathbf{k}^2 = \mathbf{ijk} = -1 \\ \mathbf{ij} = -\mathbf{ji} = \mathbf{k}, \quad \mathbf{jk} = -\mathbf{kj} = \mathbf{i}, \quad \mathbf{ki} = -\mathbf{ik} = \mathbf{j} \end{gathered}`;

const productText = (p: ReturnType<typeof unitProduct>) => `${p.sign < 0 ? '−' : ''}${p.unit}`;

/**
 * The product table of 1, i, j, k: a real table (row × column), each cell a button; one tab stop,
 * the arrow keys move between cells, and the cell picked says its product both ways.
 */
function unitTable(t: Translate): HTMLElement {
  const said = h('p', { class: 'value', role: 'status' });
  const cells: HTMLButtonElement[] = [];
  const pick = (a: Unit, b: Unit) => {
    const ab = productText(unitProduct(a, b)),
      ba = productText(unitProduct(b, a));
    const key =
      a === '1' || b === '1'
        ? 'quaternions.pickedOne'
        : a === b
          ? 'quaternions.pickedSquare'
          : 'quaternions.pickedSwap';
    setText(said, t(key, { a, b, ab, ba }));
  };
  const select = (index: number, focus: boolean) => {
    cells.forEach((cell, i) => {
      cell.tabIndex = i === index ? 0 : -1;
      cell.setAttribute('aria-pressed', String(i === index));
    });
    if (focus) cells[index]!.focus();
    pick(UNITS[Math.floor(index / 4)]!, UNITS[index % 4]!);
  };
  const rows = UNITS.map((a, r) =>
    h(
      'tr',
      {},
      h('th', { scope: 'row', text: a }),
      ...UNITS.map((b, c) => {
        const product = productText(unitProduct(a, b));
        const cell = h('button', {
          type: 'button',
          class: 'unit-cell',
          'aria-label': t('quaternions.cellLabel', { a, b, product }),
          text: product,
        });
        cells.push(cell);
        const index = 4 * r + c;
        cell.addEventListener('click', () => select(index, false));
        cell.addEventListener('keydown', (e) => {
          const step = { ArrowRight: [0, 1], ArrowLeft: [0, -1], ArrowDown: [1, 0], ArrowUp: [-1, 0] }[e.key];
          if (!step) return;
          e.preventDefault();
          const [dr, dc] = step as [number, number];
          select(4 * ((r + dr + 4) % 4) + ((c + dc + 4) % 4), true);
        });
        return h('td', {}, cell);
      }),
    ),
  );
  const table = h(
    'table',
    { class: 'unit-table' },
    h('caption', { text: t('quaternions.tableCaption') }),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', 'aria-label': t('quaternions.tableCorner'), text: '×' }),
        ...UNITS.map((b) => h('th', { scope: 'col', text: b })),
      ),
    ),
    h('tbody', {}, ...rows),
  );
  select(4 * 1 + 2, false); // i · j
  return h('div', {}, table, said);
}

export function algebraCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const { tuple, quatText, norm: normText } = quaternionFormats(ctx.format);
  const unitsFormula = formula();
  unitsFormula.set(UNITS_TEX);
  const conjugate = line(),
    norm = line(),
    inverse = line();
  const el = cardSection(
    'card secondary',
    'algebra-heading',
    t('quaternions.algebra'),
    unitTable(t),
    h('div', {}, unitsFormula.el, h('p', { text: t('quaternions.algebraOf') }), conjugate, norm, inverse),
  );
  return {
    id: 'algebra',
    el,
    update(_state, d) {
      setText(conjugate, t('quaternions.conjugate', { value: quatText(d.algebra.conjugate) }));
      setText(norm, t('quaternions.norm', { value: normText(d.norm1) }));
      setText(
        inverse,
        t(d.unit1 ? 'quaternions.inverseUnit' : 'quaternions.inverse', {
          value: quatText(d.algebra.inverse),
          identity: tuple(d.algebra.identity),
        }),
      );
    },
  };
}
