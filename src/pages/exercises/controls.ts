/**
 * An exercise's answer fields, of its kind: the framework's numbersField (number, vector, quaternion,
 * axis and angle, Euler angles) and matrixField (3×3, 4×4, with every pasted format), or a monospace
 * expression field. Each field's parse error stays at the field and Check is not run on it; the typed
 * texts are saved by id and seed, and restored (in the reader's language) after a reload or a switch.
 */
import { h, setText, uid } from '../../ui/dom';
import { matrixField, numbersField } from '../../ui/widgets';
import { parseNumbers } from '../../ui/parse';
import { urlNumber } from '../../ui/url';
import { EXERCISES, expressionProblem, type AnswerKind, type Instance } from '../../exercises';
import type { Lang, Translate } from '../../i18n';
import type { Work } from '../../ui/progress';

export interface AnswerFields {
  readonly el: HTMLElement;
  /** The answer in the engine's form, or null (the reason is then shown at the field). */
  read(): unknown;
  /** The typed texts, in the fields' order. */
  texts(): string[];
  /** Puts back texts saved earlier, each read as it was typed and shown in `lang`'s way. */
  restore(work: Work): void;
  /**
   * Marks the fields holding the entries off (the check's `off`): aria-invalid and the `ex-off` class on the row or
   * field, and for a matrix a grid of its entries under it, ✗ where off (said in words by the verdict); [] clears.
   */
  markOff(off: readonly number[]): void;
}

/** Which field holds entry k of an answer of this kind (a matrix: its row; an axis-angle's angle: the second). */
function fieldOfEntry(kind: AnswerKind, k: number, size: number): number {
  if (kind === 'mat3' || kind === 'mat4') return Math.floor(k / size);
  if (kind === 'euler') return k;
  return kind === 'axisAngle' && k === 3 ? 1 : 0;
}

/** The matrix's entries as a small grid under it, ✗ on those off (aria-hidden: the verdict says them). */
function offGrid(t: Translate, size: number, off: readonly number[]): HTMLElement {
  return h(
    'div',
    { class: 'ex-off-map', 'aria-hidden': 'true' },
    h('span', { class: 'ex-off-caption', text: t('exercises.offGrid') }),
    h(
      'div',
      { class: 'ex-off-grid', style: `grid-template-columns: repeat(${size}, 24px)` },
      ...Array.from({ length: size * size }, (_, k) =>
        h('span', { class: off.includes(k) ? 'off' : 'ok', text: off.includes(k) ? '✗' : '·' }),
      ),
    ),
  );
}

interface Field {
  readonly el: HTMLElement;
  readonly input: HTMLInputElement;
  /** How many numbers the field holds (null: an expression). */
  readonly count: number | null;
  /** The last value the field took, or null. */
  value(): readonly number[] | string | null;
  showError(text: string | null): void;
}

/**
 * A numbers field that remembers its last taken value. An angle field is in degrees, as the lecture's
 * exercises (its label says °), and takes `90°`, `90 deg`, `1.5708 rad` or `pi/2 rad` too.
 */
function numbers(t: Translate, lang: Lang, label: string, count: number, angle = false): Field {
  let last: number[] | null = null;
  const field = numbersField({
    label,
    count,
    t,
    lang,
    digits: 4,
    ...(angle ? { angleUnit: 'deg', otherUnit: true } : {}),
    onCommit: (values) => ((last = values), null),
  });
  return {
    el: field.el,
    input: field.el.querySelector('input')!,
    count,
    value: () => last,
    showError: field.showError,
  };
}

/** The expression kind: typed as text, its problems (unknown name, syntax, shape) said at the field by the engine. */
function expression(t: Translate, lang: Lang, id: string): Field {
  const inputId = uid('expression');
  const hint = h('p', { class: 'hint', id: uid('hint'), text: t('exercises.expressionHint') });
  const error = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  const input = h('input', {
    type: 'text',
    id: inputId,
    class: 'numbers-field ex-expression',
    autocomplete: 'off',
    spellcheck: 'false',
    autocapitalize: 'off',
    'aria-describedby': `${hint.id} ${error.id}`,
  });
  const showError = (text: string | null) => {
    setText(error, text ?? '');
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };
  const problem = () => (input.value.trim() === '' ? null : expressionProblem(id, input.value, lang));
  input.addEventListener('change', () => showError(problem()));
  // as the framework's fields: an error goes while typing, not on blur (which would move Check under the pointer)
  input.addEventListener('input', () => {
    if (input.getAttribute('aria-invalid') === 'true' && problem() === null) showError(null);
  });
  const el = h(
    'div',
    { class: 'numbers ex-expression-field' },
    h('label', { for: inputId, text: t('exercises.fieldExpression') }),
    input,
    hint,
    error,
  );
  return {
    el,
    input,
    count: null,
    value: () => (input.value.trim() === '' || problem() ? null : input.value),
    showError,
  };
}

const GREEK = ['α', 'β', 'γ'];

function fieldsOf(
  t: Translate,
  lang: Lang,
  instance: Instance,
  kind: AnswerKind,
): { fields: Field[]; matrix?: { el: HTMLElement; rows: () => number[][] | null; size: 3 | 4 } } {
  switch (kind) {
    case 'number': {
      const angle = EXERCISES.some((e) => e.id === instance.id && e.angle);
      return { fields: [numbers(t, lang, t('exercises.fieldNumber'), 1, angle)] };
    }
    case 'vec3':
      return { fields: [numbers(t, lang, t('exercises.fieldVec3'), 3)] };
    case 'quat':
      return { fields: [numbers(t, lang, t('exercises.fieldQuat'), 4)] };
    case 'axisAngle':
      return {
        fields: [numbers(t, lang, t('exercises.fieldAxis'), 3), numbers(t, lang, t('exercises.fieldAngle'), 1, true)],
      };
    case 'euler': {
      const conv =
        typeof instance.params.conv === 'string' && /^[xyzXYZ]{3}$/.test(instance.params.conv)
          ? instance.params.conv
          : null;
      return {
        fields: GREEK.map((angle, i) =>
          numbers(t, lang, conv ? t('exercises.fieldEuler', { angle, axis: conv[i]! }) : angle, 1, true),
        ),
      };
    }
    case 'expression':
      return { fields: [expression(t, lang, instance.id)] };
    case 'mat3':
    case 'mat4': {
      const size = kind === 'mat3' ? 3 : 4;
      let last: number[][] | null = null;
      const m = matrixField({
        label: t('exercises.fieldMatrix'),
        size,
        t,
        lang,
        digits: 4,
        onCommit: (rows) => ((last = rows), null),
      });
      const fields: Field[] = [...m.el.querySelectorAll<HTMLInputElement>('input')].map((input) => ({
        el: input,
        input,
        count: size,
        value: () => null,
        showError: () => undefined, // a row's own message is the widget's
      }));
      return { fields, matrix: { el: m.el, rows: () => last, size } };
    }
  }
}

/** The same numbers in `lang`'s way of typing them (a decimal comma and ` ; ` in French). */
function retyped(text: string, count: number, from: Lang, to: Lang): string {
  if (from === to) return text;
  const parsed = parseNumbers(text, count, from);
  if (!parsed.ok) return text; // not numbers in its own language either: shown as typed, and said so at the field
  return parsed.values
    .map((x) => (to === 'fr' ? urlNumber(x).replace('.', ',') : urlNumber(x)))
    .join(to === 'fr' ? ' ; ' : ', ');
}

export function answerFields(t: Translate, lang: Lang, instance: Instance, kind: AnswerKind): AnswerFields {
  const { fields, matrix } = fieldsOf(t, lang, instance, kind);
  const missing = h('p', { class: 'field-error', 'aria-live': 'polite' });
  const el = h('div', { class: 'ex-fields' }, ...(matrix ? [matrix.el] : fields.map((f) => f.el)), missing);
  const commitAll = () => fields.forEach((f) => f.input.dispatchEvent(new Event('change')));
  const grid = h('div', { class: 'ex-off-box' });
  if (matrix) missing.before(grid);
  const markOff = (off: readonly number[]) => {
    const marked = new Set(off.map((k) => fieldOfEntry(kind, k, matrix?.size ?? 0)));
    fields.forEach((f, i) => {
      if (marked.has(i)) {
        f.input.setAttribute('aria-invalid', 'true');
        f.input.classList.add('ex-off');
      } else if (f.input.classList.contains('ex-off')) {
        f.input.removeAttribute('aria-invalid'); // only the marks set here: a field's own parse error stays
        f.input.classList.remove('ex-off');
      }
    });
    grid.replaceChildren(...(matrix && off.length > 0 ? [offGrid(t, matrix.size, off)] : []));
  };
  return {
    el,
    markOff,
    texts: () => fields.map((f) => f.input.value),
    restore(work) {
      const from = work.lang === 'fr' ? 'fr' : 'en';
      fields.forEach((f, i) => {
        const text = work.fields[i];
        if (text === undefined || text === '') return;
        f.input.value = f.count === null ? text : retyped(text, f.count, from, lang);
        f.input.dispatchEvent(new Event('change'));
      });
    },
    read() {
      markOff([]); // the marks were about the answer as it was checked, not a field's error
      setText(missing, '');
      commitAll(); // a text typed but not yet taken (no change event yet) is taken now
      const empty = fields.find((f) => f.input.value.trim() === '');
      if (empty) {
        if (matrix) setText(missing, t('exercises.missingRows'));
        else empty.showError(t('exercises.missing'));
        empty.input.focus();
        return null;
      }
      const invalid = fields.find((f) => f.input.getAttribute('aria-invalid') === 'true');
      if (invalid) {
        setText(missing, t('exercises.fixFirst'));
        invalid.input.focus();
        return null;
      }
      if (matrix) return matrix.rows()?.flat() ?? null;
      const values = fields.map((f) => f.value());
      if (values.some((v) => v === null)) return null;
      switch (kind) {
        case 'number':
          return (values[0] as number[])[0];
        case 'axisAngle':
          return { axis: values[0], angleDeg: (values[1] as number[])[0] };
        case 'euler':
          return values.map((v) => (v as number[])[0]);
        case 'expression':
          return values[0];
        default:
          return values[0];
      }
    },
  };
}
