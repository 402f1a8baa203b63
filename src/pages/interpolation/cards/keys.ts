/**
 * Many keys: the keys typed (as in the URL, kept as typed), the four-key example, t's range, and what the two methods
 * do at the keys (each sentence a named predicate of state.ts's CLAIMS).
 */
import { listSeparator } from '../../../i18n';
import { h, setText, uid } from '../../../ui/dom';
import { cardSection, type Card } from '../../../ui/card';
import type { PageContext } from '../../../ui/page';
import {
  KEYS_REASON,
  KEY_JUMP_DEG,
  SQUAD_SMOOTH_DEG,
  keysText,
  parseKeys,
  withKeys,
  withKeysExample,
  type Derived,
  type State,
} from '../state';

/** The keys' field: Enter or leaving it takes the text; a bad one is refused under it, the last valid keys stay. */
function keysField(ctx: PageContext<State>) {
  const { t } = ctx;
  const id = uid('keys');
  const hint = h('p', { class: 'hint', id: uid('hint'), text: t('interpolation.keysHint') });
  const error = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  const field = h('input', {
    type: 'text',
    id,
    autocomplete: 'off',
    spellcheck: 'false',
    class: 'numbers-field',
    name: 'keys',
    'aria-describedby': `${hint.id} ${error.id}`,
  });
  const showError = (text: string) => {
    setText(error, text);
    if (text) field.setAttribute('aria-invalid', 'true');
    else field.removeAttribute('aria-invalid');
  };
  let taken = '';
  field.addEventListener('change', () => {
    if (field.value === taken) return;
    const keys = parseKeys(field.value);
    if (keys === null) return showError(t(KEYS_REASON.key, KEYS_REASON.vars));
    taken = field.value;
    showError('');
    ctx.setState(withKeys(ctx.getState(), keys));
  });
  field.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') field.dispatchEvent(new Event('change'));
  });
  const el = h(
    'div',
    { class: 'numbers' },
    h('label', { for: id, text: t('interpolation.keysField') }),
    field,
    hint,
    error,
  );
  return {
    el,
    set(state: State) {
      if (document.activeElement === field) return; // the reader's text stays while it is being typed
      taken = field.value = state.keysDeg ? keysText(state.keysDeg) : '';
      showError('');
    },
  };
}

export function keysCard(ctx: PageContext<State>): Card<State, Derived> {
  const { t, format } = ctx;
  const field = keysField(ctx);
  const example = h('button', { type: 'button', class: 'quiet', text: t('interpolation.keysExample') });
  example.addEventListener('click', () => ctx.setState(withKeysExample(ctx.getState())));
  const range = h('p', { class: 'explain' });
  const jumps = h('p', { class: 'explain' });
  const smooth = h('p', { class: 'explain' });
  const perT = t(ctx.angleUnit === 'rad' ? 'interpolation.perTRad' : 'interpolation.perTDeg');
  const speed = (deg: number, role: 'angle' | 'angleFine' = 'angle') => `${format.angleNumber(deg, role)} ${perT}`;
  return {
    id: 'keys',
    el: cardSection(
      'card',
      'interp-keys-heading',
      t('interpolation.keysHeading'),
      h('p', { class: 'explain secondary', text: t('interpolation.keysIntro') }),
      field.el,
      h('div', { class: 'segments secondary', role: 'group', 'aria-label': t('interpolation.presets') }, example),
      range,
      jumps,
      smooth,
    ),
    update(state, { keys }) {
      field.set(state);
      for (const p of [range, jumps, smooth]) p.hidden = keys === null;
      if (keys === null) return;
      const interval = `[0${listSeparator(ctx.lang)}${keys.n - 1}]`; // [0, 3], in French [0 ; 3]
      setText(range, t('interpolation.keysRange', { n: keys.n, max: keys.n - 1, interval }));
      setText(
        jumps,
        keys.jumps.length === 0
          ? t('interpolation.keysNoJump', { tolerance: speed(KEY_JUMP_DEG) })
          : keys.jumps
              .map((j) =>
                t('interpolation.keysJump', {
                  key: j.key,
                  before: speed(j.beforeDeg),
                  after: speed(j.afterDeg),
                  jump: speed(j.afterDeg - j.beforeDeg),
                }),
              )
              .join(' '),
      );
      setText(
        smooth,
        keys.squadSmooth
          ? t('interpolation.squadSmooth', { change: speed(keys.squadKeyChangeDeg, 'angleFine') })
          : t('interpolation.squadNotSmooth', {
              change: speed(keys.squadKeyChangeDeg, 'angleFine'),
              tolerance: speed(SQUAD_SMOOTH_DEG, 'angleFine'),
            }),
      );
    },
  };
}

/** A card about the two ends only (the shortest-path check, SLERP's numbers): hidden with many keys. */
export function twoKeysOnly(card: Card<State, Derived>): Card<State, Derived> {
  return {
    ...card,
    update(state, derived, previous) {
      card.el.hidden = derived.keys !== null;
      card.update?.(state, derived, previous);
    },
  };
}
