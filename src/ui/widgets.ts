/** Plain-DOM widgets, labelled and keyboard-usable; each keeps the last valid value on bad input. */
import { h, setText, uid } from './dom';
import { parseMatrixRow, parseNumber, parseNumbers, type ParseResult } from './parse';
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

export interface SliderOptions {
  readonly label: string;
  readonly name: string;
  readonly min: number;
  readonly max: number;
  /** The slider's step; arrows in the field move by 10 steps, Page Up/Down by 100. */
  readonly step: number;
  /** Shown after the field and in its accessible name, e.g. '°'; '' for none. */
  readonly unit: string;
  readonly digits: number;
  readonly t: Translate;
  readonly lang: Lang;
  readonly onInput: (value: number) => void;
}

/** A number: a slider and a text field kept in sync (keyboard: arrows, Page Up/Down on both). */
export function slider(o: SliderOptions): Widget<number> & { setRange(min: number, max: number): void } {
  const id = uid('slider');
  const range = h('input', { type: 'range', id, min: o.min, max: o.max, step: o.step, name: o.name, 'aria-valuetext': '' });
  const field = h('input', { type: 'text', inputmode: 'decimal', class: 'angle-field', 'aria-label': o.unit ? `${o.label} (${o.unit})` : `${o.label}, ${o.t('input.value')}`, autocomplete: 'off', spellcheck: 'false' });
  const error = fieldError(field);
  const el = h('div', { class: 'angle' }, h('label', { for: id, text: o.label }), range, h('span', { class: 'angle-value' }, field, h('span', { text: o.unit, 'aria-hidden': 'true' })), error.el);
  let current = 0;
  let min = o.min, max = o.max;
  const fieldText = (x: number) => formatNumber(x, o.lang, o.digits).replace('−', '-');
  const show = (x: number) => {
    current = x;
    range.value = String(x);
    range.setAttribute('aria-valuetext', `${formatNumber(x, o.lang, Math.max(0, o.digits - 1))}${o.unit}`);
    if (document.activeElement !== field) {
      field.value = fieldText(x);
      error.show(null);
    }
  };
  const commit = (x: number) => {
    error.show(null);
    show(x);
    o.onInput(x);
  };
  range.addEventListener('input', () => commit(Number(range.value)));
  field.addEventListener('change', () => {
    const x = parseNumber(field.value);
    if (x === null) return error.show(o.t('input.invalidNumber', { text: field.value.slice(0, 30) }));
    if (x < min || x > max) return error.show(o.t('input.outOfRange', { value: field.value.slice(0, 30), min, max }));
    commit(x);
  });
  field.addEventListener('keydown', (e) => {
    const steps = { ArrowUp: 10, ArrowDown: -10, PageUp: 100, PageDown: -100 }[e.key];
    if (steps === undefined) return;
    e.preventDefault();
    const scale = 10 ** o.digits;
    commit(Math.min(max, Math.max(min, Math.round((current + steps * o.step) * scale) / scale)));
    field.value = fieldText(current);
  });
  return {
    el, set: show,
    setRange(lo, hi) {
      min = lo; max = hi;
      range.min = String(lo); range.max = String(hi);
    },
  };
}

/** An angle in degrees, to 0.1° on the slider (arrows ±1°, Page Up/Down ±10° in the field). */
export function angleSlider(o: { label: string; name: string; minDeg: number; maxDeg: number; t: Translate; lang: Lang; onInput: (deg: number) => void }): ReturnType<typeof slider> {
  return slider({ ...o, min: o.minDeg, max: o.maxDeg, step: 0.1, unit: '°', digits: 2 });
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

type TextField = Widget<readonly number[]> & {
  /** `force`: also while the field has the focus (after the field's own text was taken apart). */
  set(values: readonly number[], force?: boolean): void;
  showError(text: string | null): void;
};

/** A text field of numbers: parsed on change or Enter, its error shown under it, the last valid value kept. */
function textField(label: string, o: { t: Translate; lang: Lang; digits?: number }, parse: (text: string) => ParseResult, onCommit: (values: number[]) => string | null): TextField {
  const id = uid('numbers');
  const field = h('input', { type: 'text', id, inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', class: 'numbers-field' });
  const error = fieldError(field);
  const el = h('div', { class: 'numbers' }, h('label', { for: id, text: label }), field, error.el);
  field.addEventListener('change', () => {
    const parsed = parse(field.value);
    if (!parsed.ok) return error.show(o.t(parsed.key, parsed.vars));
    error.show(onCommit(parsed.values));
  });
  field.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') field.dispatchEvent(new Event('change'));
  });
  return {
    el,
    set(values, force = false) {
      if (force || document.activeElement !== field) field.value = values.map((x) => formatNumber(x, o.lang, o.digits ?? 4).replace('−', '-')).join(o.lang === 'fr' ? ' ; ' : ', ');
    },
    showError: (text) => error.show(text),
  };
}

/** A vector or quaternion typed as text: `1, 2, 3`, `[1 2 3]`, `(1;2;3)`, decimal commas. */
export function numbersField(o: NumbersFieldOptions): TextField {
  return textField(o.label, o, (text) => parseNumbers(text, o.count), o.onCommit);
}

export interface MatrixFieldOptions {
  readonly label: string;
  readonly size: 3 | 4;
  readonly t: Translate;
  readonly lang: Lang;
  readonly digits?: number;
  /** The whole matrix, row by row; returns an error message for the row just typed, or null. */
  readonly onCommit: (rows: number[][]) => string | null;
}

/**
 * A 3×3 or 4×4 matrix typed row by row, as the lecture writes it. Any row also takes the whole
 * matrix (9 or 16 numbers, row by row, brackets allowed: `[[1,0,0],[0,1,0],[0,0,1]]`), which is
 * how a matrix is pasted from elsewhere.
 */
export function matrixField(o: MatrixFieldOptions): Widget<readonly (readonly number[])[]> {
  const n = o.size;
  let draft: number[][] = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => (r === c ? 1 : 0)));
  const rows = draft.map((_, r) => textField(o.t('input.row', { n: r + 1 }), o, (text) => parseMatrixRow(text, n), (values) => {
    const next = values.length === n * n
      ? draft.map((_, i) => values.slice(i * n, i * n + n))
      : draft.map((row, i) => (i === r ? values : [...row]));
    const error = o.onCommit(next);
    if (error === null) {
      draft = next;
      if (values.length === n * n) rows.forEach((row, i) => row.set(next[i]!, true)); // spread what was pasted
    }
    return error;
  }));
  const legend = h('legend', { class: 'sr-only', text: o.label }); // the card's heading says it to the eye
  const hint = h('p', { class: 'hint', text: o.t('input.matrixHint', { count: n * n }) });
  return {
    el: h('fieldset', { class: 'matrix-field' }, legend, ...rows.map((row) => row.el), hint),
    set(matrix) {
      draft = matrix.map((row) => [...row]);
      rows.forEach((row, r) => row.set(matrix[r]!));
    },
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
