/**
 * S³ seen from −1 (issue 25): p(q₁) and p(−q₁) in numbers, q₁'s place (the origin, the unit sphere of the half
 * turns, inside or outside it), and the family q(θ) about n₁ at the scrub's θ: the double cover said with numbers.
 */
import { h, setText } from '../../../ui/dom';
import type { Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { MessageKey } from '../../../i18n';
import {
  S3_RADIUS,
  type Derived,
  type FamilyPhase,
  type S3Facts,
  type S3Image,
  type S3Place,
  type State,
} from '../state';
import { card, line, quaternionFormats } from './parts';

const PLACE: Readonly<Record<S3Place, MessageKey>> = {
  identity: 'quaternions.s3Identity',
  identityRounding: 'quaternions.s3IdentityRounding',
  minusOne: 'quaternions.s3MinusOne',
  minusOneRounding: 'quaternions.s3MinusOneRounding',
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

const Q1: Readonly<Record<S3Image, MessageKey>> = {
  point: 'quaternions.s3Point',
  minusOne: 'quaternions.s3NoImage',
  minusOneRounding: 'quaternions.s3NoImageRounding',
};
const MINUS: Readonly<Record<S3Image, MessageKey>> = {
  point: 'quaternions.s3MinusPoint',
  minusOne: 'quaternions.s3MinusNoImage',
  minusOneRounding: 'quaternions.s3MinusNoImageRounding',
};

/**
 * The card's S³ sentences for q₁'s facts, each one of its cases: q₁'s image or why it has none; −q₁'s by −p/|p|² only
 * when p(q₁) exists (else p(1) = the origin, or the projection itself at −1 to rounding); tan(θ₁/4) only with an
 * image; the place.
 */
export function s3Sentences(s3: S3Facts): {
  readonly q1: MessageKey;
  readonly minus: MessageKey;
  readonly distance: MessageKey;
  readonly place: MessageKey;
} {
  const minusWithoutP: MessageKey = s3.image === 'minusOne' ? 'quaternions.s3MinusOrigin' : 'quaternions.s3MinusDirect';
  return {
    q1: Q1[s3.image],
    minus: s3.image === 'point' ? MINUS[s3.minusImage] : minusWithoutP,
    distance: s3.image === 'point' ? 'quaternions.s3Distance' : 'quaternions.s3DistanceNone',
    place: PLACE[s3.place],
  };
}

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
  return {
    id: 's3',
    el,
    update(state, { s3 }) {
      const say = s3Sentences(s3);
      // a sentence without a point does not use its numbers
      const q1 = t(say.q1, { p: s3.p ? tuple(s3.p) : '', length: s3.pLength === null ? '' : magnitude(s3.pLength) });
      const minus = t(say.minus, {
        minus: s3.pMinus ? tuple(s3.pMinus) : '',
        minusLength: s3.pMinusLength === null ? '' : magnitude(s3.pMinusLength),
      });
      setText(values, t('quaternions.s3Values', { q1, minus }));
      setText(
        distance,
        t(say.distance, {
          theta: angle(s3.thetaDeg),
          axis: tuple(state.axis1),
          tan: format.number(s3.tanQuarter, 'entryFull'),
        }),
      );
      setText(place, t(say.place));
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
      // no image when 1 + w = 0 in doubles: at θ = 360° (familyOf snaps sin 360°'s rounding to 0) or next to it
      const key = family.p ? 'quaternions.familyValues' : 'quaternions.familyValuesNone';
      const p = family.p ? tuple(family.p) : '';
      setText(values, t(key, { theta: angle(family.thetaDeg), q: quatText(family.q), p }));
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
