/** Inputs → new states: every representation can be typed or dragged; bad input is explained where it was typed. */
import { mat3, quat, type Vec3 } from '../../math';
import { h, setText } from '../../ui/dom';
import { angleSlider, checkbox, matrixField, numbersField } from '../../ui/widgets';
import { eulerInputs } from '../../ui/euler-inputs';
import { formatNumber } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { checkMatrix, MATRIX_TOLERANCE, quatInput, withAngle, withConvention, withRotation, type Derived, type State } from './state';

export interface Controls {
  readonly euler: HTMLElement;
  readonly matrix: HTMLElement;
  readonly axisAngle: HTMLElement;
  readonly quaternion: HTMLElement;
  readonly passive: HTMLElement;
  update(state: State, derived: Derived): void;
}

export function createControls(ctx: PageContext<State>): Controls {
  const { t, lang } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const fmt = (x: number, d = 4) => formatNumber(x, lang, d);

  // Euler angles: the convention (24) and three sliders.
  const inputs = eulerInputs(t, lang, (c) => set((s) => withConvention(s, c)), (i, deg) => set((s) => withAngle(s, i, deg)));
  const eulerCard = h('section', { class: 'card', 'aria-labelledby': 'euler-heading' },
    h('h2', { id: 'euler-heading', text: t('rep.euler') }), ...inputs.elements);

  // Matrix: typed row by row. A matrix that is not a rotation stays in the fields, explained, while
  // every other representation shows its nearest rotation; a button puts that one in the fields.
  const matrixNote = h('div', { class: 'warning', role: 'status' });
  const useNearest = h('button', { type: 'button', class: 'primary', hidden: true, text: t('rep.useNearest') });
  let keepTypedMatrix = false; // true during the update caused by a typed non-rotation
  let nearestRows: readonly (readonly number[])[] = [];
  const showNearestNote = (text: string) => {
    setText(matrixNote, text);
    useNearest.hidden = text === '';
  };
  const matrix = matrixField({
    label: t('rep.matrixInput'), size: 3, t, lang,
    onCommit: (rows) => {
      const check = checkMatrix(mat3.fromRows(rows));
      keepTypedMatrix = !check.isRotation;
      set((s) => withRotation(s, quat.fromMat3(check.nearest)));
      keepTypedMatrix = false;
      if (!check.isRotation) {
        const reasons: string[] = [];
        if (check.orthogonality > MATRIX_TOLERANCE) reasons.push(t('rep.failsOrthogonality', { value: check.orthogonality.toExponential(2) }));
        if (Math.abs(check.determinant - 1) > MATRIX_TOLERANCE) reasons.push(t('rep.failsDeterminant', { value: fmt(check.determinant) }));
        showNearestNote(t('rep.notRotation', { reasons: reasons.join(lang === 'fr' ? ' ; ' : '; ') }));
        nearestRows = mat3.toRows(check.nearest);
      }
      return null;
    },
  });
  useNearest.addEventListener('click', () => {
    matrix.set(nearestRows);
    showNearestNote('');
  });
  const matrixCard = h('section', { class: 'card', 'aria-labelledby': 'matrix-heading' },
    h('h2', { id: 'matrix-heading', text: t('rep.matrix') }), matrix.el, matrixNote, useNearest);

  // Axis-angle: the axis typed, the angle dragged.
  let axis: Vec3 = [1, 0, 0];
  let angleDeg = 0;
  const axisField = numbersField({
    label: t('rep.axis'), count: 3, t, lang,
    onCommit: (values) => {
      const v = values as unknown as Vec3;
      if (!(Math.hypot(...v) > 0)) return t('rep.zeroAxis');
      axis = v;
      set((s) => withRotation(s, quat.fromAxisAngle(axis, (angleDeg * Math.PI) / 180)));
      return null;
    },
  });
  const angleInput = angleSlider({
    label: 'θ', name: 'theta', minDeg: 0, maxDeg: 180, t, lang,
    onInput: (deg) => {
      angleDeg = deg;
      set((s) => withRotation(s, quat.fromAxisAngle(axis, (deg * Math.PI) / 180)));
    },
  });
  const axisCard = h('section', { class: 'card', 'aria-labelledby': 'aa-heading' },
    h('h2', { id: 'aa-heading', text: t('rep.axisAngle') }), axisField.el, angleInput.el);

  // Quaternion: any non-zero one; a non-unit one is normalized, and the page says so.
  const quatNote = h('p', { class: 'warning', role: 'status' });
  const quatField = numbersField({
    label: 'q', count: 4, t, lang, digits: 5,
    onCommit: (values) => {
      const input = quatInput(values);
      if (!input) return t('rep.zeroQuat');
      setText(quatNote, Math.abs(input.norm - 1) > 1e-9 ? t('rep.nonUnit', { norm: fmt(input.norm, 6), normalized: input.q.map((x) => fmt(x, 5)).join(lang === 'fr' ? ' ; ' : ', ') }) : '');
      set((s) => withRotation(s, input.q));
      return null;
    },
  });
  const quatCard = h('section', { class: 'card', 'aria-labelledby': 'q-heading' },
    h('h2', { id: 'q-heading', text: t('rep.quaternion') }), quatField.el, quatNote);

  const passive = checkbox(t('rep.passive'), (checked) => set((s) => ({ ...s, passive: checked })));

  return {
    euler: eulerCard, matrix: matrixCard, axisAngle: axisCard, quaternion: quatCard, passive: passive.el,
    update(state, d) {
      inputs.update(state.convention, state.anglesDeg);
      if (!keepTypedMatrix) {
        matrix.set(mat3.toRows(d.R));
        showNearestNote('');
      }
      axis = d.axisAngle.axis;
      angleDeg = (d.axisAngle.angle * 180) / Math.PI;
      axisField.set(axis);
      angleInput.set(angleDeg);
      quatField.set(d.q);
      passive.set(state.passive);
    },
  };
}
