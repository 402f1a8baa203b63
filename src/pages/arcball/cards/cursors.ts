/**
 * p₁ and p₂ typed, their projections on the lecture's surface, and the rotation R between them (in Shoemake's mode,
 * the object's turn of twice its arc).
 */
import { h, setText } from '../../../ui/dom';
import { numbersField } from '../../../ui/widgets';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import { DEG, type Vec2 } from '../../../math';
import { P_LIMIT, withCursor, type Derived, type Projection, type ShoemakeCase, type State } from '../state';
import { doubledAngles } from './doubled';

/** A typed cursor: taken, or refused outside ±P_LIMIT by the field, with the URL's range and message. */
function cursorField(ctx: PageContext<State>, which: 'p1' | 'p2') {
  const { t, lang } = ctx;
  return numbersField({
    label: t(which === 'p1' ? 'arcball.p1' : 'arcball.p2'),
    count: 2,
    t,
    lang,
    range: [-P_LIMIT, P_LIMIT],
    onCommit: (values) => {
      const next = withCursor(ctx.getState(), which, values as unknown as Vec2); // within the range: never null
      if (next) ctx.setState(next);
      return null;
    },
  });
}

const SHOEMAKE_TEXT = {
  none: 'arcball.shoemakeNone',
  double: 'arcball.shoemakeDouble',
  halfTurn: 'arcball.shoemakeHalfTurn',
  pastHalfTurn: 'arcball.shoemakePastHalfTurn',
  turn: 'arcball.shoemakeTurn',
} as const satisfies Record<ShoemakeCase, string>;

/** "p₁ is at d … from the centre, on the sphere: q = …, of length …, q̂ = …". */
function projectedText(ctx: PageContext<State>, name: string, pr: Projection): string {
  const { t, format } = ctx;
  return t('arcball.projected', {
    name,
    d: ctx.format.withDecimals('entryFull', pr.dDigits).number(pr.d, 'entryFull'),
    branch: t(pr.branch === 'sphere' ? 'arcball.onSphere' : 'arcball.onHyperbola'),
    q: format.tuple(pr.q, 'entryFull'),
    length:
      pr.lengthVsOne === 'one'
        ? t('arcball.lengthOne')
        : t('arcball.lengthLonger', {
            length: ctx.format.withDecimals('entryFull', pr.lengthDigits).number(pr.length, 'entryFull'),
          }),
    unit: format.tuple(pr.unit, 'entryFull'),
  });
}

export function cursorsCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const p1Field = cursorField(ctx, 'p1'),
    p2Field = cursorField(ctx, 'p2');
  const projected = { p1: h('p', { class: 'value secondary' }), p2: h('p', { class: 'value secondary' }) }; // a compact embed keeps R
  const rotationNote = h('p', { class: 'value' });
  const shoemakeNote = h('p', { class: 'value arcball-shoemake-note' });
  const el = cardSection(
    'card',
    'arcball-cursors-heading',
    t('arcball.cursors'),
    h('p', { class: 'explain', text: t('arcball.cursorsIntro') }),
    p1Field.el,
    p2Field.el,
    h('div', {}, projected.p1, projected.p2, rotationNote, shoemakeNote),
  );
  return {
    id: 'cursors',
    el,
    update(state, d) {
      p1Field.set(state.p1);
      p2Field.set(state.p2);
      const b = d.between;
      setText(projected.p1, projectedText(ctx, 'p₁', b.q1));
      setText(projected.p2, projectedText(ctx, 'p₂', b.q2));
      const angle = format.angle(b.angleRad / DEG, 'angleFine');
      setText(
        rotationNote,
        b.axis ? t('arcball.rotation', { angle, axis: format.tuple(b.axis, 'entryFull') }) : t('arcball.rotationNone'),
      );
      // Shoemake's mode: the same two points turn the object by twice the arc (the stage labels both)
      shoemakeNote.hidden = state.mode !== 'shoemake';
      const doubled = doubledAngles(format, b.angleRad, b.turnRad, 'angleFine');
      setText(shoemakeNote, state.mode !== 'shoemake' ? '' : t(SHOEMAKE_TEXT[b.shoemakeCase], doubled));
    },
  };
}
