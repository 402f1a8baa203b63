/**
 * The S³ inset (issue 25): the two keys' quaternions by the stereographic projection from −1 (src/render/s3-view.ts),
 * SLERP's short and long paths as the two arcs of the one great circle through q1, q2, −q1 and −q2, LERP's chord
 * (1 − t) q1 + t q2 before it is normalized (inside the ball of ℝ⁴; p is the central projection from −1 onto w = 0,
 * so the chord's image is straight), the current t's points (LERP's, normalized, on SLERP's circle; the chord's it
 * comes from, on the line from 1 through it), and the lecture's `if dot < 0` as the choice of the nearer of q2 and
 * −q2, both drawn. It shows the two keys `from` and `to`.
 * Its 3D view is built at the card's first update (idle time or scrolled near): the page's first frame does not pay
 * for a second WebGL context.
 */
import { createViewport, type Viewport } from '../../../render/viewport';
import { s3View, type S3View } from '../../../render/s3-view';
import { worldAxes } from '../../../render/objects';
import { h, setText } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import { memoLast } from '../../../ui/memo';
import { METHOD_COLOURS } from '../../../ui/palette';
import type { PageContext } from '../../../ui/page';
import { quat, s3, type Quat, type Vec3 } from '../../../math';
import type { Derived, State } from '../state';

/** The inset draws |p| ≤ this (a point past it is named in the numbers, not drawn). */
export const INSET_RADIUS = 3;
/** q2 = ±q1 when |q1 · q2| is within this of 1: no single great circle through them (any one would do). */
export const SAME_CIRCLE_TOLERANCE = 1e-12;
/** LERP's and SLERP's points at t are said to be the same when ‖LERP(t) − SLERP(t)‖ in ℝ⁴ is at most this. */
export const SAME_POINT_TOLERANCE = 1e-9;
const SAMPLES = 96;

/**
 * The central projection from −1 onto w = 0 of any point of ℝ⁴ with w > −1: (x, y, z)/(1 + w), s3.project's formula
 * off the sphere. It maps a segment to a segment, and the ray s·q (s > 0) of ℝ⁴ to a half-line from 0 (the image of 1).
 */
export function centralProject(q: Quat): Vec3 | null {
  const d = 1 + q[3];
  return d > 0 ? [q[0] / d, q[1] / d, q[2] / d] : null;
}

/** LERP's combination before it is normalized: the point of the chord from q1 to q2 at t, inside the ball of ℝ⁴. */
export const chordAt = (q1: Quat, q2: Quat, t: number): Quat =>
  q1.map((x, i) => (1 - t) * x + t * q2[i]!) as unknown as Quat;

/** LERP's point at t against SLERP's (both unit): their distance in ℝ⁴, and whether it is the same point. */
export function lerpAgainstSlerp(lerp: Quat, slerp: Quat) {
  const gap = Math.hypot(...lerp.map((x, i) => x - slerp[i]!));
  return { gap, samePoint: gap <= SAME_POINT_TOLERANCE };
}

const hex = (css: string) => Number.parseInt(css.slice(1), 16);
const LONG_COLOR = 0x6b7280;
const Q_COLOR = 0x222222;

/** What the inset draws and says, from the two keys' quaternions as the page derives them (pure). */
export const insetOf = memoLast((q1: Quat, q2: Quat, q2Used: Quat) => {
  const dot = quat.dot(q1, q2);
  const nearer = dot >= 0 ? q2 : quat.negate(q2);
  const degenerate = Math.abs(dot) > 1 - SAME_CIRCLE_TOLERANCE;
  const path = (to: Quat) =>
    s3.projectPath(
      Array.from({ length: SAMPLES + 1 }, (_, i) => quat.slerp(q1, to, i / SAMPLES, false)),
      INSET_RADIUS,
    );
  return {
    dot,
    /** Which of q2 and −q2 is nearer q1 on S³ (the larger dot, the shorter chord): the one `if dot < 0` keeps. */
    nearerIs: dot >= 0 ? ('q2' as const) : ('minusQ2' as const),
    chordToQ2: Math.hypot(...q1.map((x, i) => x - q2[i]!)),
    chordToMinusQ2: Math.hypot(...q1.map((x, i) => x + q2[i]!)),
    p1: s3.project(q1),
    p2: s3.project(q2),
    pMinus2: s3.project(quat.negate(q2)),
    degenerate,
    /** The whole great circle through q1 and q2, projected (empty when q2 = ±q1). */
    circle: degenerate ? [] : s3.projectPath(s3.greatCircle(q1, q2, 2 * SAMPLES), INSET_RADIUS),
    shortArc: path(nearer),
    longArc: degenerate ? [] : path(quat.negate(nearer)),
    /** LERP's chord (1 − t) q1 + t q2used before normalizing, projected point by point: a straight segment. */
    chord: Array.from({ length: SAMPLES + 1 }, (_, i) => centralProject(chordAt(q1, q2Used, i / SAMPLES))),
  };
});

export type Inset = ReturnType<typeof insetOf>;

interface Drawing {
  readonly viewport: Viewport;
  update(inset: Inset, slerpAt: Vec3 | null, lerpAt: Vec3 | null, chordPointAt: Vec3 | null): void;
}

const within = (p: Vec3 | null) => (p && Math.hypot(...p) <= INSET_RADIUS ? p : null);

function drawing(ctx: PageContext<State>): Drawing {
  const { t } = ctx;
  const viewport = createViewport(ctx.t, 1.35); // the unit sphere of the half turns fills the view
  // a card's own view, not the page's `.viewport`: the page's layout, its figure and its tests mean the stage's one
  viewport.el.classList.replace('viewport', 'card-view');
  viewport.scene.add(worldAxes(1.3));
  const view: S3View = s3View();
  viewport.scene.add(view.group);
  const circle = view.path(0xa9afb8, 0.005);
  const longArc = view.path(LONG_COLOR);
  const shortArc = view.path(hex(METHOD_COLOURS.slerp));
  const chord = view.path(hex(METHOD_COLOURS.nlerp));
  const origin = view.point(Q_COLOR, true);
  const [p1, p2, pMinus2] = [view.point(Q_COLOR), view.point(Q_COLOR), view.point(Q_COLOR, true)];
  const slerpPoint = view.point(hex(METHOD_COLOURS.slerp));
  const lerpPoint = view.point(hex(METHOD_COLOURS.nlerp), true);
  const chordPoint = view.point(hex(METHOD_COLOURS.nlerp));
  return {
    viewport,
    update(inset, slerpAt, lerpAt, chordPointAt) {
      circle.set(inset.circle);
      longArc.set(inset.longArc);
      shortArc.set(inset.shortArc);
      chord.set(inset.chord.every((p) => within(p)) ? inset.chord : []);
      // the identity is named 1 unless q1 is it
      origin.set(inset.p1?.every((x) => x === 0) ? null : [0, 0, 0], '1');
      p1.set(within(inset.p1), 'q1');
      p2.set(within(inset.p2), 'q2');
      pMinus2.set(within(inset.pMinus2), '−q2');
      slerpPoint.set(within(slerpAt), 'SLERP(t)');
      lerpPoint.set(within(lerpAt), 'LERP(t)');
      chordPoint.set(within(chordPointAt), t('interpolation.s3ChordLabel'));
      viewport.requestRender();
    },
  };
}

export function s3Card(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const tuple = (p: Vec3 | null) => (p ? format.tuple(p, 'entryFull') : t('interpolation.s3NoPoint'));
  const holder = h('div', { class: 'interp-s3-view' });
  const points = h('p', { class: 'value' });
  const nearer = h('p', {});
  const atT = h('p', { class: 'value' });
  const onArc = h('p', { class: 'explain' });
  let shown: Drawing | null = null;
  const el = cardSection(
    'card secondary',
    'interp-s3-heading',
    t('interpolation.s3Heading'),
    h('p', { text: t('interpolation.s3Intro') }),
    holder,
    points,
    nearer,
    atT,
    onArc,
    h('p', { class: 'explain', text: t('interpolation.s3Legend') }),
  );
  return {
    id: 's3',
    el,
    update(state, { ends, at }) {
      // without WebGL the page's own view says so once; this card keeps its numbers
      if (!shown) {
        shown = drawing(ctx);
        if (shown.viewport.webgl) holder.append(shown.viewport.el);
      }
      const inset = insetOf(ends.q1, ends.q2, ends.q2Used);
      const slerpAt = at.q.slerp && s3.project(at.q.slerp),
        lerpAt = at.q.lerp && s3.project(at.q.lerp);
      const chordPointAt = centralProject(chordAt(ends.q1, ends.q2Used, Math.min(state.t, 1)));
      shown.update(inset, slerpAt, lerpAt, chordPointAt);
      const chordQ2 = format.number(inset.chordToQ2, 'entryFull'),
        chordMinus = format.number(inset.chordToMinusQ2, 'entryFull');
      setText(
        points,
        t('interpolation.s3Points', { p1: tuple(inset.p1), p2: tuple(inset.p2), minus: tuple(inset.pMinus2) }),
      );
      const dot = format.number(inset.dot, 'entryFull', 'scientific');
      setText(
        nearer,
        inset.degenerate
          ? t('interpolation.s3Same', { dot })
          : t(inset.nearerIs === 'q2' ? 'interpolation.s3NearerQ2' : 'interpolation.s3NearerMinus', {
              dot,
              chordQ2,
              chordMinus,
            }),
      );
      const tText = format.number(state.t, 't');
      // LERP has no point where (1 − t) q1 + t q2 vanishes (the page says undefined); p has none at −1
      const lerp = at.q.lerp === null ? t('interpolation.undefined') : tuple(lerpAt);
      setText(atT, t('interpolation.s3AtT', { t: tText, slerp: tuple(slerpAt), lerp, chord: tuple(chordPointAt) }));
      onArc.hidden = at.q.lerp === null || at.q.slerp === null;
      if (at.q.lerp && at.q.slerp) {
        const { gap, samePoint } = lerpAgainstSlerp(at.q.lerp, at.q.slerp);
        setText(
          onArc,
          samePoint
            ? t('interpolation.s3SamePoint', { t: tText })
            : t('interpolation.s3OtherPoint', { gap: format.number(gap, 'entryFull', 'scientific') }),
        );
      }
      shown.viewport.describe(
        t('interpolation.s3Describe', { p1: tuple(inset.p1), p2: tuple(inset.p2), minus: tuple(inset.pMinus2) }),
      );
    },
  };
}
