/** Plain-DOM widgets, labelled and keyboard-usable; each keeps the last valid value on bad input. */
import { h, setText, uid } from './dom';
import {
  decimalsFor,
  exampleText,
  fieldDecimals,
  fieldText,
  parseAngle,
  parseMatrix,
  parseNumbers,
  shortNumber,
  type ParseError,
  type WholeMatrix,
} from './parse';
import { wrapDeg } from './euler-params';
import { looksLikeDegrees, nearFractionOfPi, piText } from './angle-units';
import {
  DECIMALS,
  formatAngle,
  formatNumber,
  type AngleUnit,
  type Lang,
  type MessageKey,
  type Translate,
} from '../i18n';

export interface Widget<T> {
  readonly el: HTMLElement;
  /** Shows a value coming from the state (never while the user is typing in the field). */
  set(value: T): void;
}

/**
 * The inline message of a field: an error (the field marked invalid) or a note on what was done with
 * what was typed; announced to screen readers, tied to the field by aria-describedby (after `hints`).
 * It belongs to the field's text: whoever writes a valid value into the field clears it, and an error
 * goes as soon as the text being typed is valid (`clearWhenValid`), not on blur: a message vanishing on
 * blur moves what is under it between mousedown and mouseup, and the click (on Check) is lost.
 */
function fieldMessage(
  field: HTMLInputElement,
  hints: readonly HTMLElement[] = [],
): {
  el: HTMLElement;
  error(text: string | null): void;
  note(text: string | null, action?: Action): void;
  clearWhenValid(valid: (text: string) => boolean): void;
} {
  const el = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  field.setAttribute('aria-describedby', [...hints.map((hint) => hint.id), el.id].join(' '));
  const show = (text: string | null, isError: boolean, action?: Action) => {
    setText(el, text ?? '');
    if (text && action) {
      const button = h('button', { type: 'button', class: 'quiet', text: action.label });
      button.addEventListener('click', action.run);
      el.append(' ', button);
    }
    el.classList.toggle('note', !isError);
    if (text && isError) field.setAttribute('aria-invalid', 'true');
    else field.removeAttribute('aria-invalid');
  };
  const clearWhenValid = (valid: (text: string) => boolean) =>
    field.addEventListener('input', () => {
      if (field.getAttribute('aria-invalid') === 'true' && valid(field.value)) show(null, true);
    });
  return { el, error: (text) => show(text, true), note: (text, action) => show(text, false, action), clearWhenValid };
}

/** A button in a field's note: what it says, and what it does. */
interface Action {
  readonly label: string;
  readonly run: () => void;
}

/**
 * A value read from a field: with `said`, what the reading did (a huge angle reduced), said instead of
 * the page's note; with `ask`, another reading the value looks like (90 typed in radians: 90°?), offered.
 */
type Read =
  | {
      readonly ok: true;
      readonly value: number;
      readonly said?: string;
      readonly ask?: { readonly text: string; readonly label: string; readonly value: number };
    }
  | { readonly ok: false; readonly message: string };

/** How a slider's field shows and reads its value; the value itself stays in the slider's units. */
interface FieldCodec {
  /** The field's text (ASCII minus, so that it can be typed back). */
  text(value: number): string;
  /** The slider's aria-valuetext. */
  spoken(value: number): string;
  read(text: string, min: number, max: number): Read;
  /** After a typed commit that the page shows otherwise (720° shown as 0°): what was done, or null. */
  note(typed: number, shown: number, min: number, max: number): string | null;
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

const message = (t: Translate, e: ParseError) => t(e.key, e.vars);

/** A plain number field: one number within [min, max], in the page's language. */
function numberCodec(o: SliderOptions): FieldCodec {
  return {
    text: (x) => formatNumber(x, o.lang, fieldDecimals(x, o.digits)).replace('−', '-'),
    spoken: (x) => `${formatNumber(x, o.lang, Math.max(0, o.digits - 1))}${o.unit}`,
    read(text, min, max) {
      const parsed = parseNumbers(text, 1, o.lang);
      if (!parsed.ok) return { ok: false, message: message(o.t, parsed) };
      const x = parsed.values[0]!;
      if (x < min || x > max)
        return {
          ok: false,
          message: o.t('input.outOfRange', {
            value: shortNumber(x, o.lang),
            min: shortNumber(min, o.lang),
            max: shortNumber(max, o.lang),
          }),
        };
      return { ok: true, value: x };
    },
    note: () => null,
  };
}

/** A slider's value and range now, and the value the page set during a commit, if it did. */
interface SliderHeld {
  current: number;
  min: number;
  max: number;
  fromPage: number | undefined;
}

/** A slider's range input and its text field. */
function sliderInputs(o: SliderOptions, id: string): { range: HTMLInputElement; field: HTMLInputElement } {
  const range = h('input', {
    type: 'range',
    id,
    min: o.min,
    max: o.max,
    step: o.step,
    name: o.name,
    'aria-valuetext': '',
  });
  const field = h('input', {
    type: 'text',
    inputmode: 'decimal',
    class: 'angle-field',
    'aria-label': o.unit ? `${o.label} (${o.unit})` : `${o.label}, ${o.t('input.value')}`,
    autocomplete: 'off',
    spellcheck: 'false',
  });
  return { range, field };
}

/**
 * A typed value committed: the field then shows what the page made of it (720° → 0°), with a note saying so
 * and a question the codec asks (with its button), if any.
 */
function commitTyped(
  field: HTMLInputElement,
  msg: ReturnType<typeof fieldMessage>,
  codec: FieldCodec,
  held: SliderHeld,
  commit: (x: number) => void,
): void {
  const typed = codec.read(field.value, held.min, held.max);
  if (!typed.ok) return msg.error(typed.message);
  commit(typed.value);
  field.value = codec.text(held.current); // what the page made of it, e.g. 720° → 0°
  const note =
    typed.said ?? (held.fromPage === undefined ? null : codec.note(typed.value, held.fromPage, held.min, held.max));
  const { ask } = typed;
  msg.note(
    [note, ask?.text].filter((text) => text).join(' ') || null,
    ask && {
      label: ask.label,
      run: () => {
        commit(ask.value);
        field.value = codec.text(held.current);
        msg.note(null);
      },
    },
  );
}

/** A number: a slider and a text field kept in sync (keyboard: arrows, Page Up/Down on both). */
export function slider(
  o: SliderOptions,
  codec: FieldCodec = numberCodec(o),
): Widget<number> & { setRange(min: number, max: number): void } {
  const id = uid('slider');
  const { range, field } = sliderInputs(o, id);
  const held: SliderHeld = { current: 0, min: o.min, max: o.max, fromPage: undefined };
  const msg = fieldMessage(field);
  msg.clearWhenValid((text) => codec.read(text, held.min, held.max).ok);
  const el = h(
    'div',
    { class: 'angle' },
    h('label', { for: id, text: o.label }),
    range,
    h('span', { class: 'angle-value' }, field, h('span', { text: o.unit, 'aria-hidden': 'true' })),
    msg.el,
  );
  const show = (x: number) => {
    held.current = x;
    range.value = String(x);
    range.setAttribute('aria-valuetext', codec.spoken(x));
    if (document.activeElement !== field) {
      field.value = codec.text(x);
      msg.error(null);
    }
  };
  const commit = (x: number) => {
    msg.error(null);
    show(x);
    held.fromPage = undefined;
    o.onInput(x);
  };
  range.addEventListener('input', () => commit(Number(range.value)));
  field.addEventListener('change', () => commitTyped(field, msg, codec, held, commit));
  field.addEventListener('keydown', (e) => {
    const steps = { ArrowUp: 10, ArrowDown: -10, PageUp: 100, PageDown: -100 }[e.key];
    if (steps === undefined) return;
    e.preventDefault();
    const scale = 10 ** o.digits;
    commit(Math.min(held.max, Math.max(held.min, Math.round((held.current + steps * o.step) * scale) / scale)));
    field.value = codec.text(held.current);
  });
  return {
    el,
    set(x) {
      held.fromPage = x;
      show(x);
    },
    setRange(lo, hi) {
      held.min = lo;
      held.max = hi;
      range.min = String(lo);
      range.max = String(hi);
    },
  };
}

/**
 * An angle, held in degrees (the slider, `onInput`, states and URLs), shown in the page's unit: in
 * 'rad' the field shows and takes radians (`1.5708`, `pi/2`, `-π`) and its label says so. The field
 * takes any finite angle; what the page shows instead (720° as 0°) is said under it.
 */
export function angleSlider(o: {
  label: string;
  name: string;
  minDeg: number;
  maxDeg: number;
  t: Translate;
  lang: Lang;
  unit?: AngleUnit;
  onInput: (deg: number) => void;
}): ReturnType<typeof slider> {
  const unit = o.unit ?? 'deg';
  // a plain number that looks like the other unit: 90 typed in radians (90°?), 3.1416 in degrees (π rad?)
  const otherUnit = (text: string, deg: number): { ask?: { text: string; label: string; value: number } } => {
    const plain = parseNumbers(text, 1, o.lang);
    if (!plain.ok) return {};
    const typed = plain.values[0]!;
    if (unit === 'rad' && looksLikeDegrees(typed)) {
      const vars = { deg: shortNumber(typed, o.lang), rad: formatNumber((typed * Math.PI) / 180, o.lang, 4) };
      return { ask: { text: o.t('input.meantDegrees', vars), label: o.t('input.useDegrees', vars), value: typed } };
    }
    const fraction = unit === 'deg' ? nearFractionOfPi(deg) : null;
    if (!fraction) return {};
    const vars = { pi: piText(fraction.k, fraction.n), deg: shortNumber((180 * fraction.k) / fraction.n, o.lang) };
    return {
      ask: {
        text: o.t('input.meantRadians', vars),
        label: o.t('input.useRadians', vars),
        value: (180 * fraction.k) / fraction.n,
      },
    };
  };
  // a typed angle keeps its decimals up to angleTyped (radians two more, as formatAngle gives them)
  const typed = DECIMALS.angleTyped;
  const angle = (deg: number) => formatAngle(deg, o.lang, unit, unit === 'deg' ? decimalsFor(deg, typed) : typed);
  const same = (a: number, b: number) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a));
  return slider(
    { ...o, min: o.minDeg, max: o.maxDeg, step: 0.1, unit: unit === 'deg' ? '°' : 'rad', digits: typed },
    {
      text: (deg) =>
        (unit === 'deg'
          ? formatNumber(deg, o.lang, fieldDecimals(deg, typed))
          : formatNumber((deg * Math.PI) / 180, o.lang, typed + 2)
        ).replace('−', '-'),
      spoken: (deg) => formatAngle(deg, o.lang, unit, DECIMALS.angle),
      read(text) {
        const parsed = parseAngle(text, o.lang, unit);
        if (!parsed.ok) return { ok: false, message: message(o.t, parsed) };
        const said = parsed.reduced
          ? o.t('input.sameAngle', { typed: `${text.trim().slice(0, 30)} rad`, shown: angle(parsed.deg) })
          : undefined;
        return { ok: true, value: parsed.deg, ...(said ? { said } : {}), ...otherUnit(text, parsed.deg) };
      },
      note(typed, shown, min, max) {
        if (same(typed, shown)) return null;
        if (same(wrapDeg(typed), shown)) return o.t('input.sameAngle', { typed: angle(typed), shown: angle(shown) });
        return o.t('input.sameRotation', {
          typed: angle(typed),
          shown: angle(shown),
          min: angle(min),
          max: angle(max),
        });
      },
    },
  );
}

export interface NumbersFieldOptions {
  readonly label: string;
  readonly count: number;
  readonly t: Translate;
  readonly lang: Lang;
  readonly digits?: number;
  /**
   * The values are angles: shown and typed in this unit (the label says which; radians also as `pi/2`,
   * as in the angle sliders' fields), and always in degrees for `onCommit` and `set`.
   */
  readonly angleUnit?: AngleUnit;
  /** Angles typed with the other unit's mark (`1.5708 rad` in degrees, `90°` in radians) are taken, converted. */
  readonly otherUnit?: boolean;
  /**
   * The values a field takes, as the URL takes them (ParamReader.numbers' default): a typed state is a state a link can
   * carry.
   */
  readonly range?: readonly [number, number];
  /**
   * Returns an error message for values that parse but are not acceptable, a note on what was made of them, or null.
   */
  readonly onCommit: (values: number[]) => FieldAnswer;
}

/** What a commit says under the field: an error (the value refused), a note (taken, and how), or nothing. */
export type FieldAnswer = string | { readonly note: string } | null;

type TextField = Widget<readonly number[]> & {
  /**
   * `force`: also while the field has the focus (after the field's own text was taken apart). Text
   * typed that reads as these values stays as typed (`1e-300, 1, 1` is not rewritten `0.0000, 1.0000, 1.0000`).
   */
  set(values: readonly number[], force?: boolean): void;
  showError(text: string | null): void;
  /**
   * The numbers read from `text`, each one whose text is still the one the field showed for a value
   * replaced by that value itself: the shown digits of a value never replace it (editing y of a shown
   * `0.0000, 1.0000, 1.0000` that holds 1e-300 keeps 1e-300).
   */
  keep(text: string, values: readonly number[]): number[];
};

/** Equal to rounding: a text typed in radians and the degrees it is held in may differ in the last bit. */
const sameNumbers = (a: readonly number[], b: readonly number[]) =>
  a.length === b.length && a.every((x, i) => Object.is(x, b[i]) || Math.abs(x - b[i]!) <= 1e-15 * Math.abs(x));

type Parsed<T> = { readonly ok: true; readonly value: T } | ParseError;

/** The range of the URL's numbers (ParamReader.numbers' default): what a field takes, a link can carry. */
const FIELD_RANGE: readonly [number, number] = [-1e6, 1e6];

/** The error for the first value outside [min, max], or null; `shown` gives a value in the field's unit. */
function outOfRange(
  values: readonly number[],
  range: readonly [number, number] = FIELD_RANGE,
  lang: Lang,
  shown = (x: number) => x,
): ParseError | null {
  const [min, max] = range;
  const outside = values.find((x) => x < min || x > max);
  if (outside === undefined) return null;
  const text = (x: number) => shortNumber(shown(x), lang);
  return { ok: false, key: 'input.outOfRange', vars: { value: text(outside), min: text(min), max: text(max) } };
}

/**
 * The errors of a text that is numbers, only not as many as the field takes: a paste of some of them is part of what is
 * being typed.
 */
const COUNT_KEYS: ReadonlySet<MessageKey> = new Set<MessageKey>([
  'input.wrongCount',
  'input.wrongCountComma',
  'input.wrongCountOne',
  'input.wrongCountOneComma',
  'input.wrongCountMatrix3',
  'input.wrongCountMatrix4',
  'input.empty',
  'input.emptyOne',
]);

/** A text field of numbers: parsed on change or Enter, its error shown under it, the last valid value kept. */
function textField<T>(
  label: string,
  o: { t: Translate; lang: Lang; digits?: number },
  parse: (text: string) => Parsed<T>,
  onCommit: (value: T) => FieldAnswer,
  hint: HTMLElement | undefined,
  numbers: (text: string) => readonly number[] | null,
): TextField {
  const id = uid('numbers');
  const field = h('input', {
    type: 'text',
    id,
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    class: 'numbers-field',
  });
  const msg = fieldMessage(field, hint ? [hint] : []);
  msg.clearWhenValid((text) => parse(text).ok);
  const el = h('div', { class: 'numbers' }, h('label', { for: id, text: label }), field, hint, msg.el);
  let taken = ''; // the text last taken or shown: Enter fires a second, native change, which must not take it again
  // what the field last wrote, value by value
  let shown: { readonly tokens: readonly string[]; readonly values: readonly number[] } | null = null;
  const separator = o.lang === 'fr' ? ' ; ' : ', '; // fieldText's
  field.addEventListener('change', () => {
    if (field.value === taken) return;
    const parsed = parse(field.value);
    if (!parsed.ok) return msg.error(message(o.t, parsed));
    taken = field.value;
    shown = null; // the text is now the reader's own
    const answer = onCommit(parsed.value);
    if (answer !== null && typeof answer === 'object') msg.note(answer.note);
    else msg.error(answer);
  });
  field.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') field.dispatchEvent(new Event('change'));
  });
  // A one-line field drops or blanks the line breaks of a paste: keep them as ';', which still separates rows.
  // A paste that is a whole value by itself (a vector, a whole matrix) replaces the field's text and is
  // taken at once: added to the numbers already there it would be neither. A paste that is not numbers
  // (and does not complete the text into some) is refused where it was pasted: the text stays as it was.
  field.addEventListener('paste', (e) => {
    const text = (e.clipboardData?.getData('text/plain') ?? '').trim();
    const oneLine = text.replace(/\s*[\r\n]+\s*/g, ' ; ');
    if (text === '') return;
    const alone = parse(oneLine);
    if (alone.ok) {
      e.preventDefault();
      field.value = oneLine;
      field.dispatchEvent(new Event('change'));
      return;
    }
    const [start, end] = [field.selectionStart ?? field.value.length, field.selectionEnd ?? field.value.length];
    if (!COUNT_KEYS.has(alone.key) && !parse(field.value.slice(0, start) + oneLine + field.value.slice(end)).ok) {
      e.preventDefault();
      msg.error(o.t('input.pasteRefused', { text: oneLine.slice(0, 60), reason: message(o.t, alone) }));
      return;
    }
    if (!/[\r\n]/.test(text)) return;
    e.preventDefault();
    field.setRangeText(oneLine, field.selectionStart ?? 0, field.selectionEnd ?? 0, 'end');
  });
  return {
    el,
    set(values, force = false) {
      if (!force && document.activeElement === field) return;
      msg.error(null); // the field now shows a valid value: an error about earlier text no longer applies
      const typed = field.value === taken ? numbers(taken) : null;
      if (!force && typed && sameNumbers(typed, values)) return; // kept as typed
      field.value = taken = fieldText(values, o.lang, o.digits ?? 4);
      shown = { tokens: taken.split(separator), values };
    },
    showError: (text) => msg.error(text),
    keep(text, values) {
      const tokens = text.split(separator).map((token) => token.trim());
      if (!shown || tokens.length !== shown.tokens.length || values.length !== shown.values.length) return [...values];
      return values.map((x, i) => (tokens[i] === shown!.tokens[i] ? shown!.values[i]! : x));
    },
  };
}

/**
 * A vector, a quaternion or a few angles typed as text, by the language's rule (parse.ts), with that
 * rule as a hint under it. Angles in radians are shown with 4 decimals, as the angle sliders' fields.
 */
export function numbersField(o: NumbersFieldOptions): TextField {
  const unit = o.angleUnit;
  const rad = unit === 'rad';
  // Plain numbers by the list rule; for angles, when a piece is not a number, each piece as an angle
  // field reads it (`pi/2`, `-π/4`, `90°`, or a message on the wrong unit). `3 pi / 4` and `90 deg` are one piece.
  const parse = (text: string): Parsed<number[]> => {
    const list = parseNumbers(text, o.count, o.lang);
    if (list.ok) {
      const values = field.keep(text, list.values);
      return { ok: true, value: rad ? values.map((x) => (x * 180) / Math.PI) : values };
    }
    if (!unit || list.key !== 'input.invalidNumber') return list;
    const pieces = text
      .replace(/[[\](){}]/g, ' ')
      .replace(/\s*([*/])\s*/g, '$1')
      .replace(/(\d)\s+(?=pi|π)/gi, '$1')
      .replace(/\s+(?=°|(?:deg|rad)(?![a-z]))/gi, '')
      .split(o.lang === 'fr' ? /[\s;|]+|,(?=\s)/ : /[\s,;|]+/)
      .filter((piece) => piece !== '');
    const degrees: number[] = [];
    for (const piece of pieces) {
      const angle = parseAngle(piece, o.lang, unit, o.otherUnit);
      if (!angle.ok) return angle;
      degrees.push(angle.deg);
    }
    if (degrees.length !== o.count)
      return {
        ok: false,
        key: 'input.wrongCount',
        vars: { expected: o.count, count: degrees.length, read: pieces.join(' | ') },
      };
    return { ok: true, value: degrees };
  };
  const shown = (x: number) => (rad ? (x * Math.PI) / 180 : x);
  const inRange = (text: string): Parsed<number[]> => {
    const parsed = parse(text);
    return (parsed.ok && outOfRange(parsed.value, o.range, o.lang, shown)) || parsed;
  };
  const hint = h('p', {
    class: 'hint',
    id: uid('hint'),
    text: rad ? o.t('input.radiansHint') : o.t('input.numbersHint', { example: exampleText(o.count, o.lang) }),
  });
  const label = unit ? `${o.label} (${rad ? 'rad' : '°'})` : o.label;
  const field: TextField = textField(label, { ...o, digits: rad ? 4 : o.digits }, inRange, o.onCommit, hint, (text) => {
    const parsed = parse(text);
    return parsed.ok ? parsed.value.map(shown) : null; // in the field's unit, as `set` is given them
  });
  if (!rad) return field;
  return {
    ...field,
    set: (valuesDeg: readonly number[], force?: boolean) =>
      field.set(
        valuesDeg.map((x) => (x * Math.PI) / 180),
        force,
      ),
  };
}

export interface MatrixFieldOptions {
  readonly label: string;
  readonly size: 3 | 4;
  readonly t: Translate;
  readonly lang: Lang;
  readonly digits?: number;
  /** The entries a field takes (default ±10⁶, as the URL takes them). */
  readonly range?: readonly [number, number];
  /** The whole matrix, row by row; returns an error message for the row just typed, or null. */
  readonly onCommit: (rows: number[][]) => string | null;
}

/** The line that says how a whole paste was read. */
function readAsKey(whole: WholeMatrix): MessageKey {
  const rows = whole.order === 'rows';
  switch (whole.why) {
    case 'lecture':
      return 'input.readLecture';
    case 'nested':
      return 'input.readNested';
    case 'named':
      return rows ? 'input.readNamedRows' : 'input.readNamedColumns';
    case 'chosen':
      return rows ? 'input.readChosenRows' : 'input.readChosenColumns';
  }
}

const close = (a: readonly (readonly number[])[], b: readonly (readonly number[])[]) =>
  a.every((row, r) => row.every((x, c) => Math.abs(x - b[r]![c]!) <= 1e-9));

/** The line under a matrix's fields that says how a whole paste was read, and its button to read it the other way. */
function pasteReadLine(o: MatrixFieldOptions): {
  el: HTMLElement;
  button: HTMLElement;
  say(whole: WholeMatrix | null): void;
} {
  const n = o.size;
  const readText = h('span');
  const button = h('button', { type: 'button', class: 'quiet' });
  const el = h('div', { class: 'matrix-read', 'aria-live': 'polite', hidden: true }, readText, button);
  const say = (whole: WholeMatrix | null) => {
    el.hidden = whole === null;
    if (!whole) return;
    const completed = whole.count === 9 ? 'input.readLinear' : 'input.readAffine'; // into a 4×4
    setText(
      readText,
      [
        o.t(readAsKey(whole), { count: whole.count, name: whole.name ?? '' }),
        whole.count > n * n ? o.t('input.readBlock') : whole.count < n * n ? o.t(completed) : '',
      ]
        .join(' ')
        .trim(),
    );
    setText(button, o.t(whole.order === 'rows' ? 'input.readAsColumns' : 'input.readAsRows'));
  };
  return { el, button, say };
}

/** A row's text read: its numbers (a row; `keep` keeps the digits typed) or a whole matrix, within the range. */
function readMatrixRow(o: MatrixFieldOptions, text: string, keep: (values: number[]) => number[]) {
  const read = parseMatrix(text, o.size, o.lang);
  if (!read.ok) return read;
  const parsed = read.kind === 'row' ? { ...read, values: keep(read.values) } : read;
  return (
    outOfRange(parsed.kind === 'row' ? parsed.values : parsed.whole.rows.flat(), o.range, o.lang) ?? {
      ok: true as const,
      value: { parsed, text },
    }
  );
}

/**
 * A 3×3 or 4×4 matrix typed row by row, as the lecture writes it. Any row also takes a whole matrix
 * pasted from elsewhere (parse.ts: MATLAB, numpy, Mathematica, spreadsheets, three.js, gl-matrix);
 * a line under the fields says how it was read, with a button that reads the same paste the other way.
 */
export function matrixField(o: MatrixFieldOptions): Widget<readonly (readonly number[])[]> {
  const n = o.size;
  let draft: number[][] = Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => (r === c ? 1 : 0)));
  // The last whole paste, while the fields show it; `shown` is what the page set while taking it.
  let paste: { text: string; row: number; whole: WholeMatrix; shown?: readonly (readonly number[])[] } | null = null;
  let committing = false;
  const line = pasteReadLine(o);
  const readOther = line.button;
  const showPaste = (next: typeof paste) => {
    paste = next;
    line.say(next?.whole ?? null);
  };
  const commit = (next: number[][]) => {
    committing = true;
    try {
      return o.onCommit(next);
    } finally {
      committing = false;
    }
  };
  const takeWhole = (row: number, text: string, whole: WholeMatrix) => {
    showPaste({ text, row, whole });
    const error = commit(whole.rows);
    if (error === null) {
      draft = whole.rows;
      rows.forEach((field, i) => field.set(draft[i]!, true)); // spread what was pasted
    }
    return error;
  };
  const rows: TextField[] = draft.map((_, r) =>
    textField(
      o.t('input.row', { n: r + 1 }),
      o,
      (text) => readMatrixRow(o, text, (values) => rows[r]!.keep(text, values)),
      ({ parsed, text }) => {
        if (parsed.kind === 'whole') return takeWhole(r, text, parsed.whole);
        showPaste(null);
        const next = draft.map((row, i) => (i === r ? parsed.values : [...row]));
        const error = commit(next);
        if (error === null) draft = next;
        return error;
      },
      undefined,
      (text) => {
        const read = parseMatrix(text, n, o.lang);
        return read.ok && read.kind === 'row' ? read.values : null;
      },
    ),
  );
  // The line says how a whole matrix is read as soon as a row holds one, not when it is committed on blur:
  // appearing then, it would move what is under it between mousedown and mouseup, and the click is lost
  rows.forEach((row, r) =>
    row.el.addEventListener('input', (e) => {
      const text = (e.target as HTMLInputElement).value;
      const parsed = parseMatrix(text, n, o.lang);
      if (parsed.ok && parsed.kind === 'whole') showPaste({ text, row: r, whole: parsed.whole });
      else if (paste?.row === r) showPaste(null);
    }),
  );
  readOther.addEventListener('click', () => {
    if (!paste) return;
    const again = parseMatrix(paste.text, n, o.lang, paste.whole.order === 'rows' ? 'columns' : 'rows');
    if (again.ok && again.kind === 'whole') rows[paste.row]!.showError(takeWhole(paste.row, paste.text, again.whole));
  });
  const legend = h('legend', { class: 'sr-only', text: o.label }); // the card's heading says it to the eye
  const hint = h('p', { class: 'hint', text: o.t('input.matrixHint', { example: exampleText(n, o.lang) }) });
  return {
    el: h('fieldset', { class: 'matrix-field' }, legend, ...rows.map((row) => row.el), line.el, hint),
    set(matrix) {
      if (paste && committing) paste.shown = matrix;
      // the fields no longer show the paste
      else if (paste && !(paste.shown && close(matrix, paste.shown))) showPaste(null);
      draft = matrix.map((row) => [...row]);
      rows.forEach((row, r) => row.set(matrix[r]!));
    },
  };
}

/** A labelled select whose options are values with display texts. */
export function select<T extends string>(
  label: string,
  options: readonly { value: T; text: string; group?: string }[],
  onChange: (value: T) => void,
): Widget<T> {
  const id = uid('select');
  const el = h('select', { id });
  const groups = new Map<string, HTMLElement>();
  for (const option of options) {
    const parent = option.group
      ? (groups.get(option.group) ?? el.appendChild(h('optgroup', { label: option.group })))
      : el;
    if (option.group) groups.set(option.group, parent);
    parent.appendChild(h('option', { value: option.value, text: option.text }));
  }
  el.addEventListener('change', () => onChange(el.value as T));
  return {
    el: h('div', { class: 'select' }, h('label', { for: id, text: label }), el),
    set: (value) => void (el.value = value),
  };
}

export function checkbox(label: string, onChange: (checked: boolean) => void): Widget<boolean> {
  const input = h('input', { type: 'checkbox', id: uid('check') });
  input.addEventListener('change', () => onChange(input.checked));
  return {
    el: h('div', { class: 'check' }, input, h('label', { for: input.id, text: label })),
    set: (v) => void (input.checked = v),
  };
}
