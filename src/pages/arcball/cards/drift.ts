/**
 * The twist drift of a closed gesture: the gesture, its size and t; what the ArcBall, the spherical camera and
 * Shoemake's ArcBall have turned by now and at the end, and the drift by size.
 */
import { h, setText } from '../../../ui/dom';
import { select, slider } from '../../../ui/widgets';
import { scrubber } from '../../../ui/scrub';
import { listSeparator } from '../../../i18n';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG } from '../../../math';
import { DRIFT_SIZES, GESTURES, SIZE_RANGE, withGesture, withSize, withT } from '../state';
import type { Derived, Gesture, State } from '../state';

const GESTURE_TEXT = {
  circle: 'arcball.gestureCircle',
  square: 'arcball.gestureSquare',
  lrl: 'arcball.gestureLrl',
} as const;

type Way = 'arcball' | 'spherical' | 'shoemake';

type AngleText = (rad: number, role?: 'angle' | 'angleFine' | 'angleResidual') => string;

/** The table: each way's turn now, at the end, and its axis at the end, filled from the gesture. */
function driftTable(ctx: PageContext<State>, angle: AngleText) {
  const { t, format } = ctx;
  const cell = (wraps = '') => h('td', { class: `value${wraps}` });
  // the axis's tuple wraps after its commas: the table fits at 1024 px and on a phone without scrolling
  const cells = () => ({ now: cell(), end: cell(), axis: cell(' arcball-axis') });
  const rows = { arcball: cells(), spherical: cells(), shoemake: cells() };
  const row = (name: string, r: typeof rows.arcball) =>
    h('tr', {}, h('th', { scope: 'row', text: name }), r.now, r.end, r.axis);
  const columns = ['arcball.colWay', 'arcball.colNow', 'arcball.colEnd', 'arcball.colAxis'] as const;
  const el = h(
    'table',
    { class: 'arcball-drift' },
    h('caption', { text: t('arcball.driftTable') }),
    h('thead', {}, h('tr', {}, ...columns.map((k) => h('th', { scope: 'col', text: t(k) })))),
    h(
      'tbody',
      {},
      row(t('arcball.wayArcball'), rows.arcball),
      row(t('arcball.waySpherical'), rows.spherical),
      row(t('arcball.wayShoemake'), rows.shoemake),
    ),
  );
  return {
    el,
    set(g: Derived['gesture']) {
      const ways: readonly (readonly [Way, typeof g.trackball, typeof g.trackball])[] = [
        ['arcball', g.trackballNow, g.trackball],
        ['spherical', g.sphericalNow, g.spherical],
        ['shoemake', g.shoemakeNow, g.shoemake],
      ];
      for (const [way, now, end] of ways) {
        setText(rows[way].now, angle(now.angleRad));
        setText(rows[way].end, angle(end.angleRad, 'angleResidual'));
        setText(rows[way].axis, end.axis ? format.tuple(end.axis, 'entryFull') : '—');
      }
    },
  };
}

export function driftCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, lang, format } = ctx;
  const set = (f: (s: State) => State) => ctx.setState(f(ctx.getState()));
  const angle: AngleText = (rad, role = 'angleFine') => format.angle(rad / DEG, role);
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
    digits: format.decimals('length'),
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
  const table = driftTable(ctx, angle);
  const sphericalNote = h('p', { class: 'value' });
  const shoemakeNote = h('p', { class: 'value' });
  const bySize = h('p', { class: 'value' });
  const el = cardSection(
    'card secondary',
    'arcball-drift-heading',
    t('arcball.drift'),
    h('p', { class: 'explain', text: t('arcball.driftIntro') }),
    gestureChoice.el,
    size.el,
    play.el,
    h('div', { class: 'arcball-scroll' }, table.el),
    sphericalNote,
    shoemakeNote,
    bySize,
    h('p', { class: 'explain', text: t('arcball.tradeOff') }),
  );
  return {
    id: 'drift',
    el,
    update(state, d, previous) {
      const g = d.gesture;
      gestureChoice.set(state.gesture);
      size.set(state.size);
      play.set(state.t);
      // the table and the notes follow the gesture, its size and t only: the object dragged leaves them as they were
      const same = previous && previous.gesture === state.gesture && previous.size === state.size;
      if (same && previous.t === state.t) return;
      table.set(g);
      setText(sphericalNote, t('arcball.spherical', { theta: angle(g.theta), phi: angle(g.phi) }));
      setText(
        shoemakeNote,
        g.shoemakeBack
          ? t('arcball.shoemakeBack')
          : t('arcball.shoemakeNotBack', { angle: angle(g.shoemake.angleRad, 'angleResidual') }),
      );
      setText(
        bySize,
        t(g.bySizeGrows ? 'arcball.bySize' : 'arcball.bySizePlain', {
          sizes: DRIFT_SIZES.map((s) => format.number(s, 'lengthPreset')).join(listSeparator(lang)),
          angles: g.bySize.map((s) => angle(s.angleRad, 'angle')).join(listSeparator(lang)),
        }),
      );
    },
  };
}
