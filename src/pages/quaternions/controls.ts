/**
 * Inputs → new states: q1 and q2 typed or turned by their θ sliders, −q1, v, the near-180° presets; the table of 1, i,
 * j, k.
 */
import { h, setText } from '../../ui/dom';
import { angleSlider, numbersField } from '../../ui/widgets';
import { codeNumber } from '../../ui/readout';
import { formatAngle, formatMagnitude, formatTuple, type Translate } from '../../i18n';
import type { PageContext } from '../../ui/page';
import type { Quat, Vec3 } from '../../math';
import {
  COMPONENT_LIMIT,
  UNITS,
  negate1,
  unitProduct,
  withAngle,
  withQuat,
  withVector,
  type Derived,
  type Refusal,
  type State,
  type Unit,
  type Which,
} from './state';

export interface Controls {
  readonly inputs: HTMLElement;
  readonly algebra: HTMLElement;
  readonly rotation: HTMLElement;
  readonly matrix: HTMLElement;
  update(state: State, derived: Derived): void;
}

const SUB = { 1: '₁', 2: '₂' } as const;
/** Just short of a half turn: the shortcut's loss shows; the URL's 7 digits keep w ≈ 9 × 10⁻⁷. */
const NEAR_HALF_TURN_DEG = 179.9999;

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

export function createControls(
  ctx: PageContext<State>,
  readouts: { algebra: HTMLElement; rotation: HTMLElement; matrix: HTMLElement },
): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  // the limit written as the URL's notice writes it (formatNumber would say 1.00 × 10⁶)
  const refusal = (why: Refusal) =>
    why === 'zero' ? t('quaternions.zero') : t('quaternions.tooLarge', { limit: codeNumber(COMPONENT_LIMIT) });
  const commit = (next: State | Refusal) => {
    if (typeof next === 'string') return refusal(next);
    ctx.setState(next);
    return null;
  };

  const quaternion = (which: Which) => {
    const field = numbersField({
      label: t('quaternions.quatLabel', { sub: SUB[which] }),
      count: 4,
      t,
      lang,
      onCommit: (values) => commit(withQuat(ctx.getState(), which, values as unknown as Quat)),
    });
    const theta = angleSlider({
      label: `θ${SUB[which]}`,
      name: `theta${which}`,
      minDeg: -360,
      maxDeg: 360,
      t,
      lang,
      unit: angleUnit,
      onInput: (deg) => set((s) => withAngle(s, which, deg)),
    });
    const about = h('p', { class: 'value' });
    const nonUnit = h('p', { class: 'warning', role: 'status' });
    const nonUnitMore = h('p', { class: 'explain' });
    return { field, theta, about, nonUnit, nonUnitMore };
  };
  const q1 = quaternion(1),
    q2 = quaternion(2);
  const negate = h('button', { type: 'button', class: 'primary', text: t('quaternions.negate') });
  negate.addEventListener('click', () => set(negate1));
  const inputs = h(
    'section',
    { class: 'card stack-fields', 'aria-labelledby': 'inputs-heading' },
    h('h2', { id: 'inputs-heading', text: t('quaternions.inputs') }),
    h('p', { class: 'explain', text: t('quaternions.order') }),
    q1.field.el,
    q1.theta.el,
    q1.about,
    q1.nonUnit,
    q1.nonUnitMore,
    negate,
    q2.field.el,
    q2.theta.el,
    q2.about,
    q2.nonUnit,
    q2.nonUnitMore,
  );

  const algebra = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'algebra-heading' },
    h('h2', { id: 'algebra-heading', text: t('quaternions.algebra') }),
    unitTable(t),
    readouts.algebra,
  );

  const vField = numbersField({
    label: t('quaternions.vLabel'),
    count: 3,
    t,
    lang,
    onCommit: (values) => commit(withVector(ctx.getState(), values as unknown as Vec3)),
  });
  const rotation = h(
    'section',
    { class: 'card secondary stack-fields', 'aria-labelledby': 'rotation-heading' },
    h('h2', { id: 'rotation-heading', text: t('quaternions.rotation') }),
    vField.el,
    readouts.rotation,
  );

  const preset = (deg: number, key: 'quaternions.near180' | 'quaternions.at180') => {
    const button = h('button', {
      type: 'button',
      class: 'quiet',
      text: t(key, { angle: formatAngle(deg, lang, angleUnit, 4) }),
    });
    button.addEventListener('click', () => set((s) => withAngle(s, 1, deg)));
    return button;
  };
  const matrix = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'matrix-heading' },
    h('h2', { id: 'matrix-heading', text: t('quaternions.matrix') }),
    readouts.matrix,
    h(
      'div',
      { class: 'segments' },
      preset(NEAR_HALF_TURN_DEG, 'quaternions.near180'),
      preset(180, 'quaternions.at180'),
    ),
  );

  const show = (which: Which, state: State, d: Derived) => {
    const { field, theta, about, nonUnit, nonUnitMore } = which === 1 ? q1 : q2;
    const [q, axis, angleDeg, u, norm, unit] =
      which === 1
        ? [state.q1, state.axis1, d.angle1Deg, d.u1, d.norm1, d.unit1]
        : [state.q2, state.axis2, d.angle2Deg, d.u2, d.norm2, d.unit2];
    field.set(q);
    theta.set(angleDeg);
    setText(about, t('quaternions.about', { sub: SUB[which], axis: formatTuple(axis, lang, 4) }));
    const sub = SUB[which];
    setText(
      nonUnit,
      unit
        ? ''
        : t('quaternions.nonUnit', {
            sub,
            norm: formatMagnitude(norm, lang, 7),
            normalized: formatTuple(u, lang, 4, 'scientific'),
          }),
    );
    setText(
      nonUnitMore,
      unit ? '' : t('quaternions.nonUnitMore', { sub, squared: formatMagnitude(norm ** 2, lang, 7) }),
    );
    nonUnitMore.hidden = unit;
  };

  return {
    inputs,
    algebra,
    rotation,
    matrix,
    update(state, d) {
      show(1, state, d);
      show(2, state, d);
      vField.set(state.v);
    },
  };
}
