/** Inputs → new states: every representation can be typed or dragged; bad input is explained where it was typed. */
import { mat3, type Vec3 } from '../../math';
import { h, setText } from '../../ui/dom';
import { angleSlider, checkbox, matrixField, numbersField } from '../../ui/widgets';
import { eulerInputs } from '../../ui/euler-inputs';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, listSeparator, type MessageKey } from '../../i18n';
import type { PageContext } from '../../ui/page';
import {
  withAngle,
  withAxisAngle,
  withConvention,
  withMatrix,
  withQuat,
  withRotationVector,
  type Derived,
  type MatrixKind,
  type State,
} from './state';

export interface Controls {
  readonly euler: HTMLElement;
  readonly matrix: HTMLElement;
  readonly axisAngle: HTMLElement;
  readonly quaternion: HTMLElement;
  readonly passive: HTMLElement;
  update(state: State, derived: Derived): void;
}

const NEAREST: Record<MatrixKind, MessageKey> = {
  zero: 'rep.nearestZero',
  rank1: 'rep.nearestRank1',
  flat: 'rep.nearestFlat',
  reflection: 'rep.nearestReflection',
  stretch: 'rep.nearestStretch',
};

export function createControls(ctx: PageContext<State>): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  let current: Derived | undefined; // what the fields show, for inputs that change one part of it (θ keeps the axis)

  // Euler angles: the convention (24) and three sliders.
  const inputs = eulerInputs(
    t,
    lang,
    (c) => set((s) => withConvention(s, c)),
    (i, deg) => set((s) => withAngle(s, i, deg)),
    angleUnit,
  );
  const eulerCard = h(
    'section',
    { class: 'card', 'aria-labelledby': 'euler-heading' },
    h('h2', { id: 'euler-heading', text: t('shared.eulerAngles') }),
    ...inputs.elements,
  );

  // Matrix: typed row by row. A matrix that is not a rotation stays in the fields (in the state),
  // explained, while everything else shows its nearest rotation; a button puts that one in the fields.
  const matrixTitle = h('h2', { id: 'matrix-heading' });
  const matrixNote = h('div', { class: 'warning', role: 'status' });
  const useNearest = h('button', { type: 'button', class: 'primary', hidden: true, text: t('rep.useNearest') });
  const matrix = matrixField({
    // any finite entries: the URL keeps the rotation found, not the typed matrix (1e300 shows a stretch)
    label: t('rep.matrixInput'),
    size: 3,
    t,
    lang,
    range: [-Number.MAX_VALUE, Number.MAX_VALUE],
    onCommit: (rows) => {
      set((s) => withMatrix(s, mat3.fromRows(rows)));
      return null;
    },
  });
  useNearest.addEventListener('click', () => set((s) => ({ ...s, typed: null })));
  const matrixCard = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'matrix-heading' },
    matrixTitle,
    matrix.el,
    matrixNote,
    useNearest,
  );

  // Axis-angle: the axis typed, θ dragged (0…360°), both kept as asked; and the rotation vector θn.
  const axisField = numbersField({
    label: t('rep.axis'),
    count: 3,
    t,
    lang,
    onCommit: (values) => {
      const axis = values as unknown as Vec3;
      if (!(Math.hypot(...axis) > 0)) return t('rep.zeroAxis');
      set((s) => withAxisAngle(s, axis, current?.asked.angleDeg ?? 0));
      return null;
    },
  });
  const angleInput = angleSlider({
    label: 'θ',
    name: 'theta',
    minDeg: 0,
    maxDeg: 360,
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => set((s) => withAxisAngle(s, current?.asked.axis ?? [1, 0, 0], deg)),
  });
  const otherWay = h('p', { class: 'explain', 'aria-live': 'polite' });
  const rotationVectorField = numbersField({
    label: t('rep.rotationVector'),
    count: 3,
    t,
    lang,
    onCommit: (values) => {
      set((s) => withRotationVector(s, values as unknown as Vec3));
      return null;
    },
  });
  const axisCard = h(
    'section',
    { class: 'card secondary stack-fields', 'aria-labelledby': 'aa-heading' },
    h('h2', { id: 'aa-heading', text: t('rep.axisAngle') }),
    axisField.el,
    angleInput.el,
    otherWay,
    rotationVectorField.el,
  );

  // Quaternion: any non-zero one, in either order; a non-unit one is normalized, and the page says so.
  const quatNote = h('p', { class: 'warning', role: 'status' });
  const quatField = numbersField({
    label: t('rep.quatXyzw'),
    count: 4,
    t,
    lang,
    digits: 5,
    onCommit: (values) => {
      const next = withQuat(ctx.getState(), values);
      if (!next) return t('rep.zeroQuat');
      ctx.setState(next);
      return null;
    },
  });
  const quatLabel = quatField.el.querySelector('label')!;
  const scalarFirst = checkbox(t('rep.scalarFirst'), (checked) =>
    set((s) => ({ ...s, qOrder: checked ? 'wxyz' : 'xyzw' })),
  );
  const quatCard = h(
    'section',
    { class: 'card secondary stack-fields', 'aria-labelledby': 'q-heading' },
    h('h2', { id: 'q-heading', text: t('rep.quaternion') }),
    quatField.el,
    scalarFirst.el,
    h('p', { class: 'hint', text: t('rep.scalarFirstNote') }),
    quatNote,
  );

  const passive = checkbox(t('rep.passive'), (checked) => set((s) => ({ ...s, passive: checked })));
  passive.el.classList.add('secondary');

  const magnitude = (x: number) => (Number.isFinite(x) ? formatMagnitude(x, lang, 3) : t('rep.tooLarge', { sign: '' }));
  const determinant = (x: number, kind: MatrixKind) =>
    !Number.isFinite(x)
      ? t('rep.tooLarge', { sign: x < 0 ? '−' : '' })
      : x === 0 && (kind === 'reflection' || kind === 'stretch')
        ? t('rep.tooSmall')
        : formatNumber(x, lang, 4, 'scientific');

  return {
    euler: eulerCard,
    matrix: matrixCard,
    axisAngle: axisCard,
    quaternion: quatCard,
    passive: passive.el,
    update(state, d) {
      current = d;
      inputs.update(state.convention, state.anglesDeg);

      matrix.set(mat3.toRows(d.fields));
      const typed = d.typedMatrix;
      setText(matrixTitle, t(typed ? 'rep.matrixTyped' : 'rep.matrixEdit'));
      useNearest.hidden = !typed;
      if (!typed) setText(matrixNote, '');
      else {
        const reasons: string[] = [];
        if (d.fails!.orthogonality)
          reasons.push(t('rep.failsOrthogonality', { value: magnitude(typed.orthogonality) }));
        if (d.fails!.determinant)
          reasons.push(t('rep.failsDeterminant', { value: determinant(typed.determinant, typed.kind) }));
        const stretches = `(${typed.stretches.map((x) => formatMagnitude(x, lang, 4)).join(listSeparator(lang))})`;
        setText(
          matrixNote,
          `${t('rep.notRotation', { reasons: reasons.join(lang === 'fr' ? ' ; ' : '; ') })} ${t(typed.tie ? 'rep.nearestReflectionTie' : NEAREST[typed.kind], { stretches })}`,
        );
      }

      axisField.set(d.asked.axis);
      angleInput.set(d.asked.angleDeg);
      const canonicalDeg = (d.axisAngle.angle * 180) / Math.PI;
      setText(
        otherWay,
        d.halfTurn
          ? t('rep.halfTurn', {
              angle: formatAngle(180, lang, angleUnit),
              which: d.halfTurnAxis,
              axis: formatTuple(d.axisAngle.axis, lang, 4),
            })
          : d.otherWay
            ? t('rep.otherWay', {
                asked: formatAngle(d.asked.angleDeg, lang, angleUnit),
                canonical: formatAngle(canonicalDeg, lang, angleUnit),
              })
            : '',
      );
      rotationVectorField.set(d.rotationVector);

      setText(quatLabel, t(state.qOrder === 'wxyz' ? 'rep.quatWxyz' : 'rep.quatXyzw'));
      quatField.set(d.quatShown);
      scalarFirst.set(state.qOrder === 'wxyz');
      setText(
        quatNote,
        d.nonUnit
          ? t('rep.nonUnit', {
              norm: formatMagnitude(d.nonUnit.norm, lang, 7),
              normalized: formatTuple(d.nonUnit.normalized, lang, 5),
            })
          : '',
      );
      passive.set(state.passive);
    },
  };
}
