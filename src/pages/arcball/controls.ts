/** Inputs → new states: the object (mode, θ, q, the keyboard's trackball), p₁ and p₂, the gesture and its t. */
import { h, setText } from '../../ui/dom';
import { angleSlider, numbersField, select, slider } from '../../ui/widgets';
import { scrubber } from '../../ui/scrub';
import { formatAngle, formatMagnitude, formatNumber, formatTuple, listSeparator } from '../../i18n';
import type { PageContext } from '../../ui/page';
import { quat, type Quat, type Vec2 } from '../../math';
import {
  DRIFT_SIZES,
  GESTURES,
  SECOND_START_DEG,
  MODES,
  SCREEN_RADIUS,
  SIZE_RANGE,
  withAngle,
  withCursor,
  withCursorMove,
  withGesture,
  withMode,
  withQuat,
  withSize,
  withT,
  type Derived,
  type Gesture,
  type Mode,
  type Press,
  type Residual,
  type State,
} from './state';

export interface Controls {
  readonly object: HTMLElement;
  readonly cursors: HTMLElement;
  readonly drift: HTMLElement;
  readonly invariance: HTMLElement;
  readonly beyond: HTMLElement;
  update(state: State, derived: Derived): void;
}

const MODE_TEXT = { arcball: 'arcball.modeArcball', spherical: 'arcball.modeSpherical' } as const;
const GESTURE_TEXT = {
  circle: 'arcball.gestureCircle',
  square: 'arcball.gestureSquare',
  lrl: 'arcball.gestureLrl',
} as const;
const KEY_STEP = 0.05;

export function createControls(
  ctx: PageContext<State>,
  o: {
    cursorsReadout: HTMLElement;
    showKeyboardCursor(p: Vec2 | null, pressed: boolean): void;
  },
): Controls {
  const { t, lang, angleUnit } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const tuple = (values: readonly number[]) => formatTuple(values, lang, 4);
  const angle = (rad: number, digits = 2) => formatAngle(rad / (Math.PI / 180), lang, angleUnit, digits);

  // ---- the object ----
  const modeChoice = select<Mode>(
    t('arcball.mode'),
    MODES.map((value) => ({ value, text: t(MODE_TEXT[value]) })),
    (mode) => set((s) => withMode(s, mode)),
  );
  const theta = angleSlider({
    label: 'θ',
    name: 'theta',
    minDeg: -360,
    maxDeg: 360,
    t,
    lang,
    unit: angleUnit,
    onInput: (deg) => set((s) => withAngle(s, deg)),
  });
  const about = h('p', { class: 'value' });
  const qField = numbersField({
    label: t('arcball.q'),
    count: 4,
    t,
    lang,
    onCommit: (values) => {
      const next = withQuat(ctx.getState(), values as unknown as Quat);
      if (!next) return t('arcball.zeroQ');
      ctx.setState(next);
      return null;
    },
  });
  qField.el.classList.add('secondary');
  modeChoice.el.classList.add('arcball-choice');
  const nonUnit = h('p', { class: 'explain' });

  // the keyboard's trackball: a visible cursor on the screen, pressed and released like a button
  const pad = h('button', {
    type: 'button',
    class: 'quiet arcball-pad',
    text: t('arcball.keyboard'),
    'aria-describedby': 'arcball-pad-help arcball-pad-status',
  });
  const padStatus = h('p', { class: 'value', id: 'arcball-pad-status', 'aria-live': 'polite' });
  let cursor: Vec2 = [0, 0];
  let press: Press | null = null;
  const showPad = () => {
    setText(padStatus, t(press ? 'arcball.keyboardDown' : 'arcball.keyboardUp', { p: formatTuple(cursor, lang, 2) }));
    o.showKeyboardCursor(cursor, press !== null);
  };
  pad.addEventListener('focus', showPad);
  pad.addEventListener('blur', () => {
    press = null;
    setText(padStatus, '');
    o.showKeyboardCursor(null, false);
  });
  pad.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? KEY_STEP / 5 : KEY_STEP;
    const move = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault(); // not a click: the key presses or releases the cursor
      press = press ? null : { from: cursor, q0: quat.normalize(ctx.getState().q) };
      showPad();
      return;
    }
    if (!move) return;
    e.preventDefault();
    const [x, y] = [cursor[0] + move[0]!, cursor[1] + move[1]!];
    const k = Math.min(1, SCREEN_RADIUS / Math.hypot(x, y));
    const next: Vec2 = [Math.round(x * k * 1e6) / 1e6, Math.round(y * k * 1e6) / 1e6];
    if (press) {
      const p = press;
      set((s) => withCursorMove(s, p, cursor, next));
    }
    cursor = next;
    showPad();
  });
  pad.addEventListener('click', (e) => {
    if (e.detail === 0) return; // from the keyboard: handled above
    pad.focus();
  });

  const object = h(
    'section',
    { class: 'card', 'aria-labelledby': 'arcball-object-heading' },
    h('h2', { id: 'arcball-object-heading', text: t('arcball.object') }),
    h('p', { class: 'explain', text: t('arcball.dragHint') }),
    modeChoice.el,
    theta.el,
    about,
    qField.el,
    nonUnit,
    h(
      'div',
      { class: 'arcball-keyboard' },
      pad,
      h('p', { class: 'explain', id: 'arcball-pad-help', text: t('arcball.keyboardHelp') }),
      padStatus,
    ),
  );

  // ---- p₁ and p₂ ----
  const cursorField = (which: 'p1' | 'p2') =>
    numbersField({
      label: t(which === 'p1' ? 'arcball.p1' : 'arcball.p2'),
      count: 2,
      t,
      lang,
      onCommit: (values) => {
        const next = withCursor(ctx.getState(), which, values as unknown as Vec2);
        if (!next) return t('arcball.outOfScreen');
        ctx.setState(next);
        return null;
      },
    });
  const p1Field = cursorField('p1'),
    p2Field = cursorField('p2');
  const cursors = h(
    'section',
    { class: 'card', 'aria-labelledby': 'arcball-cursors-heading' },
    h('h2', { id: 'arcball-cursors-heading', text: t('arcball.cursors') }),
    h('p', { class: 'explain', text: t('arcball.cursorsIntro') }),
    p1Field.el,
    p2Field.el,
    o.cursorsReadout,
  );

  // ---- the drift ----
  const gestureChoice = select<Gesture>(
    t('arcball.gesture'),
    GESTURES.map((value) => ({ value, text: t(GESTURE_TEXT[value]) })),
    (g) => set((s) => withGesture(s, g)),
  );
  gestureChoice.el.classList.add('arcball-choice');
  const size = slider({
    label: t('arcball.size'),
    name: 'size',
    min: SIZE_RANGE[0],
    max: SIZE_RANGE[1],
    step: 0.01,
    unit: '',
    digits: 2,
    t,
    lang,
    onInput: (x) => set((s) => withSize(s, x)),
  });
  const play = scrubber({
    t,
    lang,
    playLabel: t('arcball.play'),
    durationMs: 4000,
    onT: (x) => set((s) => withT(s, x)),
  });
  const cell = () => h('td', { class: 'value' });
  const rows = {
    arcball: { now: cell(), end: cell(), axis: cell() },
    spherical: { now: cell(), end: cell(), axis: cell() },
  };
  const row = (name: string, r: typeof rows.arcball) =>
    h('tr', {}, h('th', { scope: 'row', text: name }), r.now, r.end, r.axis);
  const table = h(
    'table',
    { class: 'arcball-drift' },
    h('caption', { text: t('arcball.driftTable') }),
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        ...(['arcball.colWay', 'arcball.colNow', 'arcball.colEnd', 'arcball.colAxis'] as const).map((k) =>
          h('th', { scope: 'col', text: t(k) }),
        ),
      ),
    ),
    h('tbody', {}, row(t('arcball.wayArcball'), rows.arcball), row(t('arcball.waySpherical'), rows.spherical)),
  );
  const sphericalNote = h('p', { class: 'value' });
  const bySize = h('p', { class: 'value' });
  const drift = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'arcball-drift-heading' },
    h('h2', { id: 'arcball-drift-heading', text: t('arcball.drift') }),
    h('p', { class: 'explain', text: t('arcball.driftIntro') }),
    gestureChoice.el,
    size.el,
    play.el,
    h('div', { class: 'arcball-scroll' }, table),
    sphericalNote,
    bySize,
    h('p', { class: 'explain', text: t('arcball.tradeOff') }),
  );

  // ---- no preferred axis; beyond the slide ----
  const invarianceNote = h('p', { class: 'value' });
  const invariance = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'arcball-invariance-heading' },
    h('h2', { id: 'arcball-invariance-heading', text: t('arcball.invariance') }),
    h('p', {
      class: 'explain',
      text: t('arcball.invarianceIntro', { angle: formatAngle(SECOND_START_DEG, lang, angleUnit, 0) }),
    }),
    invarianceNote,
  );
  const beyond = h(
    'section',
    { class: 'card secondary', 'aria-labelledby': 'arcball-beyond-heading' },
    h('h2', { id: 'arcball-beyond-heading', text: t('arcball.beyond') }),
    h('p', { text: t('arcball.shoemake') }),
    h('p', { text: t('arcball.three') }),
  );

  const turnText = (r: Residual) =>
    r.axis ? t('arcball.turnAbout', { angle: angle(r.angleRad), axis: tuple(r.axis) }) : t('arcball.turnNone');

  return {
    object,
    cursors,
    drift,
    invariance,
    beyond,
    update(state, d) {
      modeChoice.set(state.mode);
      theta.set(d.angleDeg);
      setText(about, t('arcball.about', { axis: tuple(state.axis) }));
      qField.set(state.q);
      setText(nonUnit, d.qNorm === 1 ? '' : t('arcball.nonUnit', { norm: formatMagnitude(d.qNorm, lang, 7) }));
      nonUnit.hidden = d.qNorm === 1;
      p1Field.set(state.p1);
      p2Field.set(state.p2);

      const g = d.gesture;
      gestureChoice.set(state.gesture);
      size.set(state.size);
      play.set(state.t);
      for (const [way, now, end] of [
        ['arcball', g.trackballNow, g.trackball],
        ['spherical', g.sphericalNow, g.spherical],
      ] as const) {
        setText(rows[way].now, angle(now.angleRad));
        setText(rows[way].end, angle(end.angleRad, 4));
        setText(rows[way].axis, end.axis ? tuple(end.axis) : '—');
      }
      setText(sphericalNote, t('arcball.spherical', { theta: angle(g.theta), phi: angle(g.phi) }));
      setText(
        bySize,
        t(g.bySizeGrows ? 'arcball.bySize' : 'arcball.bySizePlain', {
          sizes: DRIFT_SIZES.map((s) => formatNumber(s, lang, 1)).join(listSeparator(lang)),
          angles: g.bySize.map((s) => angle(s.angleRad, 1)).join(listSeparator(lang)),
        }),
      );

      const [a, b] = d.invariance.residuals;
      setText(
        invarianceNote,
        t('arcball.invarianceResult', {
          turn1: turnText(a),
          turn2: turnText(b),
          diff: formatMagnitude(d.invariance.difference, lang, 2),
        }),
      );
    },
  };
}
