/**
 * The screw of the keys' rigid parts (mat4.screwOf): its axis, angle, slide and pitch in numbers, the origin at t by
 * the screw and by rigid only, and what the screw is here (each sentence a named predicate of state.ts).
 */
import { h, setText } from '../../../ui/dom';
import { methodTag } from '../../../ui/palette';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import type { Formats } from '../../../ui/format';
import type { MessageKey, Translate } from '../../../i18n';
import { DEG } from '../../../math';
import type { Derived, KeyName, ScrewParts, ScrewReading, State } from '../state';
import { METHOD_COLOUR, METHOD_NAME } from '../methods';

const READING: Record<ScrewReading, MessageKey> = {
  identity: 'affine.screwIdentity',
  translation: 'affine.screwTranslation',
  turn: 'affine.screwTurn',
  screw: 'affine.screwScrew',
};

/** The table's values: "none" where there is no axis, "infinite" for a pure translation's pitch. */
function screwValues(t: Translate, format: Formats, s: ScrewParts): string[] {
  const none = t('affine.screwNone');
  return [
    s.direction ? format.tuple(s.direction, 'entry') : none,
    s.point ? format.tuple(s.point, 'entry') : none,
    format.angle(s.angleRad / DEG),
    format.number(s.d, 'entry'),
    s.kind === 'translation'
      ? t('affine.screwInfinite')
      : s.kind === 'identity'
        ? none
        : format.number(s.pitch, 'entry'),
  ];
}

/** With a mirrored or flat key, the keys' own rotations differ from the polar ones the screw is of: say which. */
const READING_POLAR: Partial<Record<ScrewReading, MessageKey>> = {
  identity: 'affine.screwIdentityPolar',
  translation: 'affine.screwTranslationPolar',
};
const KEY_TEXT: Record<KeyName, string> = { m1: 'M₁', m2: 'M₂' };

/** First, when a key has a mirror or is flat: no rigid motion follows it, the screw is of mat3.polar's R. */
export function handSentence(t: Translate, s: ScrewParts): string {
  const keys = (names: readonly KeyName[]) =>
    names.length === 2 ? t('affine.keysAnd', { a: KEY_TEXT.m1, b: KEY_TEXT.m2 }) : KEY_TEXT[names[0]!];
  const parts = [
    s.mirrored.length > 0 ? t('affine.screwMirror', { keys: keys(s.mirrored) }) : '',
    s.flat.length > 0 ? t('affine.screwFlat', { keys: keys(s.flat) }) : '',
  ].filter((text) => text !== '');
  if (parts.length === 0) return '';
  return [...parts, t(s.polarUnique ? 'affine.screwPolarUnique' : 'affine.screwPolarNotUnique')].join(' ');
}

/** What the screw is, whether the origin's two paths coincide, the half turn, the dropped D. */
export function screwSentences(t: Translate, format: Formats, s: ScrewParts): string[] {
  const vars = {
    angle: format.angle(s.angleRad / DEG),
    d: format.number(s.d, 'entry'),
    pitch: format.number(s.pitch, 'entry'),
    radius: format.number(s.radius, 'entry'),
  };
  const polar = s.mirrored.length + s.flat.length > 0;
  return [
    t((polar && READING_POLAR[s.reading]) || READING[s.reading], vars),
    s.reading === 'identity' ? '' : t(s.pathsCoincide ? 'affine.screwPathsCoincide' : 'affine.screwPathsDiffer', vars),
    s.halfTurn ? t('affine.screwHalfTurn') : '',
    s.scaled ? t(polar ? 'affine.screwRigidOnlyPolar' : 'affine.screwRigidOnly') : '',
  ];
}

const ROWS: readonly MessageKey[] = [
  'affine.screwDirection',
  'affine.screwPoint',
  'affine.screwAngle',
  'affine.screwSlide',
  'affine.screwPitch',
];

export function screwCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const cells = ROWS.map(() => h('td', { class: 'value' }));
  const table = h(
    'table',
    { class: 'screw-table' },
    h('tbody', {}, ...ROWS.map((key, i) => h('tr', {}, h('th', { scope: 'row', text: t(key) }), cells[i]!))),
  );
  const originHeading = h('p', { class: 'screw-origin-heading' });
  const origin = (method: 'screw' | 'rigid') => {
    const value = h('span', { class: 'value', 'data-origin': method });
    return {
      value,
      el: h('p', { class: 'screw-origin' }, methodTag(t(METHOD_NAME[method]), METHOD_COLOUR[method]), ' ', value),
    };
  };
  const byScrew = origin('screw'),
    byRigid = origin('rigid');
  const sentences = [0, 1, 2, 3].map(() => h('p', { class: 'explain' }));
  sentences[3]!.classList.add('warning');
  // said before the numbers: with a mirrored or flat key, they are of the polar rigid parts, not of the keys
  const hand = h('p', { class: 'explain warning' });
  const el = cardSection(
    'card secondary',
    'screw-heading',
    t('affine.screwHeading'),
    h('p', { class: 'explain', text: t('affine.screwIntro') }),
    hand,
    table,
    originHeading,
    byScrew.el,
    byRigid.el,
    ...sentences,
    h('p', { class: 'explain', text: t('affine.screwDrawn') }),
  );
  let shown: ScrewParts | null = null;
  return {
    id: 'screw',
    el,
    update(state, d) {
      if (shown !== d.screw) {
        shown = d.screw;
        screwValues(t, format, d.screw).forEach((text, i) => setText(cells[i]!, text));
        setText(hand, handSentence(t, d.screw));
        hand.hidden = hand.textContent === '';
        screwSentences(t, format, d.screw).forEach((text, i) => {
          setText(sentences[i]!, text);
          sentences[i]!.hidden = text === '';
        });
      }
      setText(originHeading, t('affine.screwOrigin', { t: format.number(state.t, 't') }));
      setText(byScrew.value, format.tuple(d.at.origin.screw, 'entry'));
      setText(byRigid.value, format.tuple(d.at.origin.rigid, 'entry'));
    },
  };
}
