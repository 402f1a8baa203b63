/** Inputs → new states: the axis, θ and v; the named cases; u1, u2 (typed or dragged) and the twist ψ. */
import { h, setText } from '../../ui/dom';
import { angleSlider, numbersField, select } from '../../ui/widgets';
import { formatAngle, formatMagnitude, formatTuple } from '../../i18n';
import type { PageContext } from '../../ui/page';
import type { Vec3 } from '../../math';
import {
  ANGLE_RANGE_DEG,
  TWIST_RANGE_DEG,
  VIEWS,
  otherTurnDeg,
  withAngle,
  withAxis,
  withOppositeAxis,
  withOtherTurn,
  withPreset,
  withTwist,
  withU,
  withV,
  type BetweenPreset,
  type Derived,
  type SceneView,
  type State,
} from './state';

export interface Controls {
  readonly main: HTMLElement;
  readonly viewSelect: HTMLElement;
  readonly equivalences: HTMLElement;
  readonly between: HTMLElement;
  /** u1 or u2 dragged on the sphere in the 3D view. */
  dragTo(which: 'u1' | 'u2', u: Vec3): void;
  update(state: State, derived: Derived): void;
}

const VIEW_TEXT = {
  parts: 'axisAngle.viewParts',
  terms: 'axisAngle.viewTerms',
  between: 'axisAngle.viewBetween',
} as const;

export function createControls(
  ctx: PageContext<State>,
  readouts: { main: HTMLElement; equivalences: HTMLElement; between: HTMLElement },
): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  /** A typed vector: taken, or the field's message and the state kept. */
  const vectorField = (label: string, refused: string, take: (s: State, v: Vec3) => State | null) =>
    numbersField({
      label,
      count: 3,
      t,
      lang,
      onCommit: (values) => {
        const next = take(ctx.getState(), values as unknown as Vec3);
        if (!next) return refused;
        ctx.setState(next);
        return null;
      },
    });

  const axisField = vectorField(t('axisAngle.axis'), t('axisAngle.zeroAxis'), withAxis);
  const angleInput = angleSlider({
    label: 'θ',
    name: 'angle',
    minDeg: ANGLE_RANGE_DEG[0],
    maxDeg: ANGLE_RANGE_DEG[1],
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => set((s) => withAngle(s, deg)),
  });
  const vField = vectorField(t('axisAngle.v'), t('axisAngle.zeroV'), withV);
  const main = h(
    'section',
    { class: 'card', 'aria-labelledby': 'aa-rotation-heading' },
    h('h2', { id: 'aa-rotation-heading', text: t('axisAngle.rotation') }),
    axisField.el,
    angleInput.el,
    vField.el,
    readouts.main,
  );

  const viewChoice = select<SceneView>(
    t('axisAngle.view'),
    VIEWS.map((value) => ({ value, text: t(VIEW_TEXT[value]) })),
    (view) => set((s) => ({ ...s, view })),
  );
  viewChoice.el.classList.add('secondary'); // a compact embed shows the view its URL names

  const button = (text: string, onClick: () => void) => {
    const b = h('button', { type: 'button', class: 'quiet', text });
    b.addEventListener('click', onClick);
    return b;
  };
  const presetAngle = (deg: number) =>
    button(t('axisAngle.presetAngle', { angle: formatAngle(deg, lang, angleUnit, 0) }), () =>
      set((s) => withAngle(s, deg)),
    );
  const otherTurn = button('', () => set(withOtherTurn));
  const equivalences = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'aa-same-heading' },
    h('h2', { id: 'aa-same-heading', text: t('axisAngle.equivalences') }),
    readouts.equivalences,
    h(
      'div',
      { class: 'segments', role: 'group', 'aria-label': t('axisAngle.presets') },
      presetAngle(0),
      presetAngle(180),
      button(t('axisAngle.useOpposite'), () => set(withOppositeAxis)),
      otherTurn,
    ),
  );

  const u1Field = vectorField('u₁', t('axisAngle.zeroU'), (s, u) => withU(s, 'u1', u));
  const u2Field = vectorField('u₂', t('axisAngle.zeroU'), (s, u) => withU(s, 'u2', u));
  const u1Note = h('p', { class: 'explain' });
  const u2Note = h('p', { class: 'explain' });
  const twistInput = angleSlider({
    label: 'ψ',
    name: 'twist',
    minDeg: TWIST_RANGE_DEG[0],
    maxDeg: TWIST_RANGE_DEG[1],
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => set((s) => withTwist(s, deg)),
  });
  const presets: [BetweenPreset, string][] = [
    ['equal', 'u₁ = u₂'],
    ['opposite', 'u₁ = −u₂'],
    ['nearlyOpposite', t('axisAngle.presetNearlyOpposite')],
    ['nearlyParallel', t('axisAngle.presetNearlyParallel')],
  ];
  const between = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'aa-between-heading' },
    h('h2', { id: 'aa-between-heading', text: t('axisAngle.between') }),
    h('p', { class: 'explain secondary', text: t('axisAngle.betweenIntro') }),
    u1Field.el,
    u1Note,
    u2Field.el,
    u2Note,
    twistInput.el,
    h('p', { class: 'explain secondary', text: t('axisAngle.twistHint') }),
    h(
      'div',
      { class: 'segments secondary', role: 'group', 'aria-label': t('axisAngle.presets') },
      ...presets.map(([preset, text]) => button(text, () => set((s) => withPreset(s, preset)))),
    ),
    readouts.between,
  );
  readouts.between.classList.add('secondary');

  const normalizedNote = (el: HTMLElement, typed: Vec3, d: Derived['between']['u1']) => {
    setText(
      el,
      d.normalized
        ? t('axisAngle.uNormalized', {
            typed: formatTuple(typed, lang, 4),
            length: formatMagnitude(d.length, lang, 7),
            unit: formatTuple(d.unit, lang, 4),
          })
        : '',
    );
    el.hidden = !d.normalized;
  };

  return {
    main,
    viewSelect: viewChoice.el,
    equivalences,
    between,
    dragTo(which, u) {
      const next = withU(ctx.getState(), which, u);
      if (next) ctx.setState(next);
    },
    update(state, d) {
      // a compact embed shows the controls of the view it shows: u1, u2 and ψ with the rotation between them
      main.classList.toggle('secondary', state.view === 'between');
      between.classList.toggle('secondary', state.view !== 'between');
      axisField.set(state.axis);
      angleInput.set(state.angleDeg);
      vField.set(state.v);
      viewChoice.set(state.view);
      setText(
        otherTurn,
        t('axisAngle.useOtherTurn', { angle: formatAngle(otherTurnDeg(state.angleDeg), lang, angleUnit) }),
      );
      u1Field.set(state.u1);
      u2Field.set(state.u2);
      normalizedNote(u1Note, state.u1, d.between.u1);
      normalizedNote(u2Note, state.u2, d.between.u2);
      twistInput.set(state.twistDeg);
    },
  };
}
