/**
 * The rotation between two vectors: u1, u2 (typed here or dragged in the view), the twist ψ about u2, named
 * cases; the smallest rotation's axis and angle, the digits arccos loses, and where ψ takes the object.
 */
import { h, setText } from '../../../ui/dom';
import { angleSlider } from '../../../ui/widgets';
import { formula } from '../../../ui/formula';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import { DEG, type Vec3 } from '../../../math';
import {
  TWIST_RANGE_DEG,
  withPreset,
  withTwist,
  withU,
  type BetweenPreset,
  type Derived,
  type State,
  type TwistEffect,
} from '../state';
import { quietButton, vectorField } from './inputs';
import { texTools } from './tex';

/** The sentence each twist effect (CLAIMS, state.ts) picks. */
const TWIST_WHY: Readonly<Record<TwistEffect, MessageKey>> = {
  smallestAtZero: 'axis-angle.twistWhy',
  allHalfTurns: 'axis-angle.twistWhyOpposite',
  turnIsPsi: 'axis-angle.twistWhyEqual',
};
const CASE_KEY: Partial<Record<Derived['between']['case'], MessageKey>> = {
  equal: 'axis-angle.caseEqual',
  opposite: 'axis-angle.caseOpposite',
  nearlyOpposite: 'axis-angle.caseNearlyOpposite',
  nearlyParallel: 'axis-angle.caseNearlyParallel',
};

export function betweenCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const inputs = betweenInputs(ctx);
  const readout = betweenReadout(ctx);
  readout.el.classList.add('secondary');
  const el = cardSection(
    'card secondary',
    'aa-between-heading',
    t('axis-angle.between'),
    h('p', { class: 'explain secondary', text: t('axis-angle.betweenIntro') }),
    ...inputs.els,
    readout.el,
  );
  return {
    id: 'between',
    el,
    update(state, d) {
      el.classList.toggle('secondary', state.view !== 'between');
      inputs.update(state, d);
      readout.update(state, d);
    },
  };
}

/** u1 and u2 with what normalizing did to them, ψ, and the named cases. */
function betweenInputs(ctx: PageContext<State>): { els: HTMLElement[]; update(state: State, d: Derived): void } {
  const { t, format } = ctx;
  const u1Field = vectorField(ctx, 'u₁', t('axis-angle.zeroU'), (s, u) => withU(s, 'u1', u));
  const u2Field = vectorField(ctx, 'u₂', t('axis-angle.zeroU'), (s, u) => withU(s, 'u2', u));
  const u1Note = h('p', { class: 'explain' });
  const u2Note = h('p', { class: 'explain' });
  const twistInput = angleSlider({
    label: 'ψ',
    name: 'twist',
    minDeg: TWIST_RANGE_DEG[0],
    maxDeg: TWIST_RANGE_DEG[1],
    t,
    lang: ctx.lang,
    unit: ctx.angleUnit,
    onInput: (deg) => ctx.setState(withTwist(ctx.getState(), deg)),
  });
  const presets: [BetweenPreset, string][] = [
    ['equal', 'u₁ = u₂'],
    ['opposite', 'u₁ = −u₂'],
    ['nearlyOpposite', t('axis-angle.presetNearlyOpposite')],
    ['nearlyParallel', t('axis-angle.presetNearlyParallel')],
  ];
  const normalizedNote = (el: HTMLElement, typed: Vec3, d: Derived['between']['u1']) => {
    setText(
      el,
      d.normalized
        ? t('axis-angle.uNormalized', {
            typed: format.tuple(typed, 'entryFull'),
            length: format.magnitude(d.length, 'nearOne'),
            unit: format.tuple(d.unit, 'entryFull'),
          })
        : '',
    );
    el.hidden = !d.normalized;
  };
  return {
    els: [
      u1Field.el,
      u1Note,
      u2Field.el,
      u2Note,
      twistInput.el,
      h('p', { class: 'explain secondary', text: t('axis-angle.twistHint') }),
      h(
        'div',
        { class: 'segments secondary', role: 'group', 'aria-label': t('axis-angle.presets') },
        ...presets.map(([preset, text]) => quietButton(text, () => ctx.setState(withPreset(ctx.getState(), preset)))),
      ),
    ],
    update(state, d) {
      u1Field.set(state.u1);
      u2Field.set(state.u2);
      normalizedNote(u1Note, state.u1, d.between.u1);
      normalizedNote(u2Note, state.u2, d.between.u2);
      twistInput.set(state.twistDeg);
    },
  };
}

/** n and θ from u1 × u2 and arccos, the case named, θ three ways, and where the twisted rotation takes u1 and x′. */
function betweenReadout(ctx: PageContext<State>): { el: HTMLElement; update(state: State, d: Derived): void } {
  const { t, format } = ctx;
  const betweenFormula = formula();
  const caseNote = h('p', { class: 'warning', role: 'status' });
  const digitsNote = h('p', { class: 'value' });
  const twistNote = h('p', { class: 'value' });
  const twistWhy = h('p', { class: 'explain' });
  const el = h(
    'div',
    {},
    betweenFormula.el,
    caseNote,
    digitsNote,
    h('p', { class: 'explain', text: t('axis-angle.digitsWhy') }),
    twistNote,
    twistWhy,
  );
  const tex = texTools(format);
  const tuple = (values: readonly number[]) => format.tuple(values, 'entryFull');
  const angle = (deg: number) => format.angle(deg, 'angleFine');
  const radians = (x: number) => format.magnitude(x, 'double');

  return {
    el,
    update(state, d) {
      const b = d.between;
      const slideAxis = b.slideAxis
        ? `\\frac{1}{${tex.small(b.crossLength)}}\\,${tex.column(b.cross, tex.small)} = ${tex.column(b.slideAxis)}`
        : '\\frac{0}{0}';
      betweenFormula.set(
        `\\begin{aligned}n &= \\frac{u_1\\times u_2}{\\lVert u_1\\times u_2\\rVert} = ${slideAxis}\\\\` +
          `\\theta &= \\arccos(u_1\\cdot u_2) = \\arccos(${tex.number(b.dot)}) = ${tex.angle(b.acosRad / DEG)}` +
          `\\end{aligned}`,
      );
      const key = CASE_KEY[b.case];
      // × 10ⁿ when tiny: a nearly parallel θ never reads 0.000000°
      const tiny = format.angle(b.angleRad / DEG, 'angleTiny', 'scientific');
      setText(caseNote, key ? t(key, { n: tuple(b.axis), angle: tiny }) : '');
      setText(
        digitsNote,
        t('axis-angle.digits', {
          acos: radians(b.acosRad),
          atan2: radians(b.atan2Rad),
          app: radians(b.angleRad),
          relative: format.magnitude(b.acosRelative, 'error'),
          verdict:
            b.acosLost === 0
              ? t('axis-angle.digitsNone')
              : t('axis-angle.digitsLost', { lost: b.acosLost, kept: 16 - b.acosLost }),
        }),
      );
      setText(twistWhy, t(TWIST_WHY[b.twistEffect]));
      setText(
        twistNote,
        t('axis-angle.twist', {
          twist: angle(state.twistDeg),
          turn: angle(b.turnRad / DEG),
          carried: tuple(b.image),
          u2: tuple(b.u2.unit),
          error: format.magnitude(b.imageError, 'error'),
          axis: `${'xyz'[b.frameAxis.index]}′`,
          image: tuple(b.frameAxis.image),
        }),
      );
    },
  };
}
