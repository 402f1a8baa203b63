/**
 * S³ seen from −1 (issue 25): p(q₁) and p(−q₁) in numbers, q₁'s place (the origin, the unit sphere of the half
 * turns, inside or outside it), and the family q(θ) about n₁ at the scrub's θ: the double cover said with numbers.
 */
import { h, setText } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import { S3_RADIUS, type Derived, type FamilyPhase, type S3Place, type State } from '../state';
import { card, line, quaternionFormats } from './parts';

const PLACE: Readonly<Record<S3Place, MessageKey>> = {
  identity: 'quaternions.s3Identity',
  minusOne: 'quaternions.s3MinusOne',
  halfTurn: 'quaternions.s3HalfTurn',
  inside: 'quaternions.s3Inside',
  outside: 'quaternions.s3Outside',
};
const PHASE: Readonly<Record<FamilyPhase, MessageKey>> = {
  start: 'quaternions.familyStart',
  first: 'quaternions.familyFirst',
  objectBack: 'quaternions.familyObjectBack',
  second: 'quaternions.familySecond',
  bothBack: 'quaternions.familyBothBack',
};

export function s3Card(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const { tuple, angle, magnitude } = quaternionFormats(format);
  const values = line(),
    distance = h('p', {}),
    place = h('p', {}),
    offPicture = h('p', { class: 'explain' });
  const el = card(
    's3-heading',
    t('quaternions.s3Heading'),
    h('p', { text: t('quaternions.s3Intro') }),
    values,
    distance,
    place,
    offPicture,
    h('p', { class: 'explain', text: t('quaternions.s3Family') }),
  );
  const none = t('quaternions.s3NoPoint');
  const point = (p: readonly number[] | null) => (p ? tuple(p) : none);
  const length = (x: number | null) => (x === null ? none : magnitude(x));
  return {
    id: 's3',
    el,
    update(state, { s3 }) {
      setText(
        values,
        t('quaternions.s3Values', {
          p: point(s3.p),
          length: length(s3.pLength),
          minus: point(s3.pMinus),
          minusLength: length(s3.pMinusLength),
        }),
      );
      setText(
        distance,
        t('quaternions.s3Distance', {
          theta: angle(s3.thetaDeg),
          axis: tuple(state.axis1),
          tan: format.number(s3.tanQuarter, 'entryFull'),
        }),
      );
      setText(place, t(PLACE[s3.place]));
      const off = [
        s3.pLength !== null && s3.pLength > S3_RADIUS ? 'p(q₁)' : null,
        s3.pMinusLength !== null && s3.pMinusLength > S3_RADIUS ? 'p(−q₁)' : null,
      ].filter((which) => which !== null);
      setText(
        offPicture,
        off.length === 0 ? '' : t('quaternions.s3OffPicture', { which: off.join(', '), radius: magnitude(S3_RADIUS) }),
      );
    },
  };
}

/** The family q(θ) at the scrub's θ, in numbers, and where it is in the double cover (under the S³ view). */
export function familyReadout(ctx: PageContext<State>) {
  const { t, format } = ctx;
  const { tuple, quatText, angle } = quaternionFormats(format);
  const values = line(),
    phase = h('p', { role: 'status' });
  const tanOf = (deg: number) => format.number(Math.tan((deg * Math.PI) / 720), 'entryFull');
  return {
    els: [values, phase],
    update(family: Derived['family']) {
      const p = family.p ? tuple(family.p) : t('quaternions.s3NoPoint');
      setText(values, t('quaternions.familyValues', { theta: angle(family.thetaDeg), q: quatText(family.q), p }));
      setText(
        phase,
        t(PHASE[family.phase], {
          tan: tanOf(family.thetaDeg),
          earlier: angle(family.thetaDeg - 360),
          tanEarlier: tanOf(family.thetaDeg - 360),
        }),
      );
    },
  };
}
