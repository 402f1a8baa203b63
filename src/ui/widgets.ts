/** Plain-DOM widgets, labelled and keyboard-usable; each keeps the last valid value on bad input. */
import { h, setText, uid } from './dom';
import { parseNumber, parseNumbers } from './parse';
import { formatNumber, type Lang, type Translate } from '../i18n';

export interface Widget<T> {
  readonly el: HTMLElement;
  /** Shows a value coming from the state (never while the user is typing in the field). */
  set(value: T): void;
}

/** The inline message of a field: announced to screen readers, tied to the field by aria-describedby. */
function fieldError(field: HTMLInputElement): { el: HTMLElement; show(text: string | null): void } {
  const el = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  field.setAttribute('aria-describedby', el.id);
  return {
    el,
    show(text) {
      setText(el, text ?? '');
      if (text) field.setAttribute('aria-invalid', 'true');
      else field.removeAttribute('aria-invalid');
    },
  };
}

export interface AngleSliderOptions {
  readonly label: string;
  readonly name: string;
  readonly minDeg: number;
  readonly maxDeg: number;
  readonly t: Translate;
  readonly lang: Lang;
  readonly onInput: (deg: number) => void;
}

/** An angle in degrees: a slider and a number field kept in sync (arrows, Page Up/Down = ±10°). */
export function angleSlider(o: AngleSliderOptions): Widget<number> & { setRange(minDeg: number, maxDeg: number): void } {
  const id = uid('angle');
  const range = h('input', { type: 'range', id, min: o.minDeg, max: o.maxDeg, step: 0.1, name: o.name, 'aria-valuetext': '' });
  const field = h('input', { type: 'text', inputmode: 'decimal', class: 'angle-field', 'aria-label': `${o.label} (°)`, autocomplete: 'off', spellcheck: 'false' });
  const error = fieldError(field);
  const el = h('div', { class: 'angle' }, h('label', { for: id, text: o.label }), range, h('span', { class: 'angle-value' }, field, h('span', { text: '°', 'aria-hidden': 'true' })), error.el);
  let current = 0;
  let minDeg = o.minDeg, maxDeg = o.maxDeg;
  const show = (deg: number) => {
    current = deg;
    range.value = String(deg);
    range.setAttribute('aria-valuetext', `${formatNumber(deg, o.lang, 1)}°`);
    if (document.activeElement !== field) {
      field.value = formatNumber(deg, o.lang, 2).replace('−', '-');
      error.show(null);
    }
  };
  const commit = (deg: number) => {
    error.show(null);
    show(deg);
    o.onInput(deg);
  };
  range.addEventListener('input', () => commit(Number(range.value)));
  field.addEventListener('change', () => {
    const x = parseNumber(field.value);
    if (x === null) return error.show(o.t('input.invalidNumber', { text: field.value.slice(0, 30) }));
    if (x < minDeg || x > maxDeg) return error.show(o.t('input.outOfRange', { value: field.value.slice(0, 30), min: minDeg, max: maxDeg }));
    commit(x);
  });
  field.addEventListener('keydown', (e) => {
    const step = { ArrowUp: 1, ArrowDown: -1, PageUp: 10, PageDown: -10 }[e.key];
    if (step === undefined) return;
    e.preventDefault();
    commit(Math.min(maxDeg, Math.max(minDeg, Math.round((current + step) * 100) / 100)));
    field.value = formatNumber(current, o.lang, 2).replace('−', '-');
  });
  return {
    el, set: show,
    setRange(min, max) {
      minDeg = min; maxDeg = max;
      range.min = String(min); range.max = String(max);
    },
  };
}

export interface NumbersFieldOptions {
  readonly label: string;
  readonly count: number;
  readonly t: Translate;
  readonly lang: Lang;
  readonly digits?: number;
  /** Returns an error message for values that parse but are not acceptable, or null. */
  readonly onCommit: (values: number[]) => string | null;
}

/** A vector, quaternion or matrix row typed as text: `1, 2, 3`, `[1 2 3]`, `(1;2;3)`, decimal commas. */
export function numbersField(o: NumbersFieldOptions): Widget<readonly number[]> & { showError(text: string | null): void } {
  const id = uid('numbers');
  const field = h('input', { type: 'text', id, inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', class: 'numbers-field' });
  const error = fieldError(field);
  const el = h('div', { class: 'numbers' }, h('label', { for: id, text: o.label }), field, error.el);
  const format = (values: readonly number[]) =>
    values.map((x) => formatNumber(x, o.lang, o.digits ?? 4).replace('−', '-')).join(o.lang === 'fr' ? ' ; ' : ', ');
  field.addEventListener('change', () => {
    const parsed = parseNumbers(field.value, o.count);
    if (!parsed.ok) return error.show(o.t(parsed.key, parsed.vars));
    error.show(o.onCommit(parsed.values));
  });
  field.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') field.dispatchEvent(new Event('change'));
  });
  return {
    el,
    set(values) {
      if (document.activeElement !== field) field.value = format(values);
    },
    showError: (text) => error.show(text),
  };
}

/** A labelled select whose options are values with display texts. */
export function select<T extends string>(label: string, options: readonly { value: T; text: string; group?: string }[], onChange: (value: T) => void): Widget<T> {
  const id = uid('select');
  const el = h('select', { id });
  const groups = new Map<string, HTMLElement>();
  for (const option of options) {
    const parent = option.group ? groups.get(option.group) ?? el.appendChild(h('optgroup', { label: option.group })) : el;
    if (option.group) groups.set(option.group, parent);
    parent.appendChild(h('option', { value: option.value, text: option.text }));
  }
  el.addEventListener('change', () => onChange(el.value as T));
  return { el: h('div', { class: 'select' }, h('label', { for: id, text: label }), el), set: (value) => void (el.value = value) };
}

export function checkbox(label: string, onChange: (checked: boolean) => void): Widget<boolean> {
  const input = h('input', { type: 'checkbox', id: uid('check') });
  input.addEventListener('change', () => onChange(input.checked));
  return { el: h('div', { class: 'check' }, input, h('label', { for: input.id, text: label })), set: (v) => void (input.checked = v) };
}
