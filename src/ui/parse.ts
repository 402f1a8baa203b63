/**
 * How the site reads the numbers people type and paste. Pure; errors are message keys with their
 * values, shown next to the field.
 *
 * One rule for lists and decimal marks, per language (URLs always use the English one):
 * - Spaces (tabs, new lines), `;`, `|` and brackets `[ ] ( ) { }` separate numbers.
 * - English: `.` is the decimal mark and `,` separates: `1,0` is two numbers.
 * - French: `,` is the decimal mark (`.` is accepted too), except that a comma separates when a space
 *   follows it (`1, 0, 0`) or when its group (the text between the separators above) holds another
 *   comma or a dot (`1,0,0`, `0.5,1`): `1,5` is 1.5, `1,0,0` is three numbers.
 * - Spreadsheet cells (tabs between them, no comma followed by a space): a cell's one comma between
 *   digits is its decimal mark in both languages, since it cannot separate numbers there (in English,
 *   cells that are all like `1,000` are refused: a thousands separator or a decimal comma? One cell
 *   that cannot be a thousand, `0,682` or `0,5`, says they are decimals).
 * - Numbers separated both by a bare comma and by spaces (`10,5 20` in English) are refused: is
 *   `10,5` one number or two? Separate them all the same way.
 * Also read: a real minus `−`, the site's own `1,5 × 10⁻³`, Mathematica's `1.5*^-3`, C's `1.0f`, three.js's
 * console output (`Vector3 {x: 1, y: 2, z: 3}`, `Quaternion {_x: …, _w: …}`, in x, y, z, w order), and
 * code around the numbers (`np.array(…, dtype=…)`, `new THREE.Matrix3().set(…)`, `m.elements = […]`,
 * `Float32Array(9) […]`, `R =`) is skipped. What the fields show reads back as the same numbers.
 */
import { formatNumber, type AngleUnit, type Lang, type MessageKey } from '../i18n';
import { EXACT_REDUCTION_ABOVE_RAD, reduceRadians } from './angle-units';

export type ParseError = {
  readonly ok: false;
  readonly key: MessageKey;
  readonly vars: Record<string, string | number>;
};
export type ParseResult = { readonly ok: true; readonly values: number[] } | ParseError;

const MAX_CHARS = 2000; // a 4×4 printed by numpy in full precision is about 700
const NUMBER = /^[+-]?(\d+(\.\d*)?|\.\d+)(e[+-]?\d+)?f?$/i;
const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** Minus signs, `× 10ⁿ`, `×10^n` and `*^n` made plain, before anything is split. */
function normalize(text: string): string {
  return text
    .slice(0, MAX_CHARS)
    .replace(/[−–]/g, '-')
    .replace(
      /\s*[×*·]\s*10(?:\^\s*([+-]?\d+)|([⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+))/g,
      (_, caret: string | undefined, sup: string | undefined) =>
        `e${caret ?? [...sup!].map((c) => (c === '⁻' ? '-' : c === '⁺' ? '+' : String(SUPERSCRIPTS.indexOf(c)))).join('')}`,
    )
    .replace(/\*\^/g, 'e');
}

/** French: the one comma of a group without a dot, between digits, is a decimal comma. */
function frenchDecimalCommas(text: string): string {
  return text.replace(/[^\s,;|│[\](){}](?:[^\s;|│[\](){}]*[^\s,;|│[\](){}])?/g, (group) =>
    group.split(',').length === 2 && !group.includes('.') && /\d,\d/.test(group) ? group.replace(',', '.') : group,
  );
}

/** A key of an object's text: a name, bare or quoted as JSON writes it (`x`, `_w`, `"w"`, `'y'`). */
const KEY = String.raw`["']?([A-Za-z_$][\w$]*)["']?`;
const PAIR_START = new RegExp(String.raw`\s*[,;]\s*(?=["']?[A-Za-z_$][\w$]*["']?\s*:)`); // no group: split() would keep it
const PAIR = new RegExp(String.raw`^\s*${KEY}\s*:\s*(.*?)\s*$`);

/**
 * An object printed by a console or written as JSON, three.js's `Vector3 {x: 1, y: 2, z: 3}`,
 * `Quaternion {_x: …, _y: …, _z: …, _w: …}`, `{"w": 1, "x": 0, …}`, or the lines of an expanded
 * object (`_x: 0 ; _y: 0.7071 ; …`), other keys (as `isQuaternion: true`) skipped: its numbers by
 * their names, in x, y, z, w order, as text to read on; null when it holds no such keys (a plain `{1; 0; 0}`).
 */
function objectValues(body: string): string | null {
  const pairs = body.split(PAIR_START).map((pair) => PAIR.exec(pair));
  if (pairs.some((pair) => pair === null)) return null;
  const axes = pairs
    .filter((pair) => /^_?[xyzw]$/.test(pair![1]!))
    .map((pair) => ({ axis: 'xyzw'.indexOf(pair![1]!.replace('_', '')), value: pair![2]! }));
  if (axes.length < 2 || new Set(axes.map((a) => a.axis)).size !== axes.length) return null;
  return ` ${axes
    .sort((a, b) => a.axis - b.axis)
    .map((a) => a.value)
    .join(' ')} `;
}

/** The numbers of a text and how it groups them into rows (by `;`, new lines, or `] [`). */
interface Reading {
  readonly values: number[];
  /** How many numbers each row holds, in order. */
  readonly rowCounts: number[];
}

const PIECES = /(\n)|([[({])|([\])}])|(;)|((?:[^\S\n]|[,|│])+)|([^\s,;|│[\](){}]+)/g;
const LETTER = /[A-Za-z_$]/;
/** Code before the numbers: a name (`R`, `np.array`) or an assignment or prompt (`=`, `:=`, `>>>`). */
const CODE = /[A-Za-z_$]|^[=:>.]+$/;

type Piece = { readonly kind: string; readonly text: string };
const isNumber = (p: Piece) => p.kind === 'word' && NUMBER.test(p.text);
const invalid = (word: string): ParseError => ({
  ok: false,
  key: 'input.invalidNumber',
  vars: { text: word.slice(0, 30) },
});

/** The text with console notes and object keys gone, and its decimal commas made points; or why it is refused. */
function plainText(text: string, lang: Lang): string | ParseError {
  let plain = normalize(text)
    .replace(/\b[A-Za-z_$][\w$]*\(\d+\)/g, ' ') // a console's length note: Float32Array(9) [ … ]
    .replace(/^\s*\(\d+\)(?=\s*[[{])/, ' '); //                            (9) [ … ]
  plain = plain.replace(/(?:[A-Za-z_$][\w$]*\s*)?\{([^{}]*)\}/, (whole, body: string) => objectValues(body) ?? whole);
  if (!/[{}]/.test(plain) && /:/.test(plain)) plain = objectValues(plain) ?? plain; // an expanded object's lines, without braces
  const cells = /\t/.test(plain) && !/,\s/.test(plain);
  if (cells && lang === 'en') {
    // `1,250` alone could be a thousand; a cell that cannot be a thousands group (`0,682`, `0,5`) says the commas are
    // decimal
    const commaCells = plain.match(/(?<=^|[\s;|])[+-]?\d+,\d+(?=$|[\s;|])/g) ?? [];
    const grouped = commaCells.find((cell) => /^[+-]?[1-9]\d{0,2},\d{3}$/.test(cell));
    if (grouped && commaCells.every((cell) => /^[+-]?[1-9]\d{0,2},\d{3}$/.test(cell)))
      return { ok: false, key: 'input.thousands', vars: { text: grouped } };
  }
  return lang === 'fr' || cells ? frenchDecimalCommas(plain) : plain;
}

/**
 * Code before the numbers is skipped when it opens them (`(`, `[`, `{`, `=`, `:`); after them, only
 * `name=value`. Any other word (`1/2`, `%`) is said not to be a number: never dropped.
 */
function codeAround(pieces: readonly Piece[], first: number, last: number): ParseError | null {
  const words = pieces.slice(0, first).filter((p) => p.kind === 'word');
  const prefix = pieces
    .slice(0, first)
    .map((p) => p.text)
    .join('');
  const stray = words.find((p) => !CODE.test(p.text));
  if (stray) return invalid(stray.text);
  if (LETTER.test(prefix) && !/[[({=:]/.test(prefix)) return invalid(words[0]!.text);
  const suffix = pieces
    .slice(last + 1)
    .map((p) => p.text)
    .join('')
    .replace(/\b\w+\s*=\s*[\w.'"]+/g, '');
  const trailing = /[^\s,;|│[\](){}]+/.exec(suffix);
  return trailing ? invalid(trailing[0]) : null;
}

/** Separators that make the numbers ambiguous: `1,2 3` mixes them; `1,,2` or `1 ; ; 2` leaves a number out. */
function separatorError(between: readonly Piece[]): ParseError | null {
  const tight = between.findIndex(
    (p, i) => p.kind === 'gap' && p.text === ',' && isNumber(between[i - 1]!) && isNumber(between[i + 1]!),
  );
  const spaced = between.some(
    (p, i) => p.kind === 'gap' && !/[,|│]/.test(p.text) && isNumber(between[i - 1]!) && isNumber(between[i + 1]!),
  );
  if (tight > 0 && spaced)
    return {
      ok: false,
      key: 'input.mixedSeparators',
      vars: { text: `${between[tight - 1]!.text},${between[tight + 1]!.text}` },
    };
  // `1,,2` or `1 ; ; 2`: a number left out, most likely; never read as if the separators were one
  const previous = (i: number) =>
    between
      .slice(0, i)
      .reverse()
      .find((q) => q.kind !== 'gap');
  const empty = between.findIndex(
    (p, i) => (p.kind === 'gap' && /,[^\S\n]*,/.test(p.text)) || (p.text === ';' && previous(i)?.text === ';'),
  );
  if (empty <= 0) return null;
  const before = between.slice(0, empty).reverse().find(isNumber)!.text;
  const after = between.slice(empty).find(isNumber)!.text;
  const text = between
    .map((p) => p.text)
    .join('')
    .slice(0, 40);
  return { ok: false, key: 'input.emptyEntry', vars: { before, after, text } };
}

/** The numbers and how many each row has (a newline, a `;`, or a bracket opening after one closed starts a row). */
function collect(between: readonly Piece[]): Reading | ParseError {
  const values: number[] = [];
  const rowCounts: number[] = [];
  let inRow = 0;
  let closed = false; // a bracket closed since the last number: the next opening one starts a row
  const endRow = () => {
    if (inRow > 0) rowCounts.push(inRow);
    inRow = 0;
  };
  for (const p of between) {
    if (p.kind === 'word') {
      if (!NUMBER.test(p.text)) return invalid(p.text);
      const x = Number(p.text.replace(/f$/i, ''));
      if (!Number.isFinite(x)) return { ok: false, key: 'input.notFinite', vars: { text: p.text.slice(0, 30) } };
      values.push(x);
      inRow++;
      closed = false;
    } else if (p.kind === 'row' || (p.kind === 'open' && closed)) endRow();
    else if (p.kind === 'close') closed = true;
  }
  endRow();
  return { values, rowCounts };
}

function read(text: string, lang: Lang): Reading | ParseError {
  const plain = plainText(text, lang);
  if (typeof plain !== 'string') return plain;
  const pieces: Piece[] = [...plain.matchAll(PIECES)].map((m) => ({
    kind: m[1] ? 'row' : m[2] ? 'open' : m[3] ? 'close' : m[4] ? 'row' : m[5] ? 'gap' : 'word',
    text: m[0],
  }));
  const first = pieces.findIndex(isNumber);
  if (first < 0) {
    const word = pieces.find((p) => p.kind === 'word');
    return word ? invalid(word.text) : { values: [], rowCounts: [] };
  }
  let last = pieces.length - 1;
  while (!isNumber(pieces[last]!)) last--;
  const between = pieces.slice(first, last + 1);
  return codeAround(pieces, first, last) ?? separatorError(between) ?? collect(between);
}

/** The fewest decimals (up to `max`) that show x as it is. */
export function decimalsFor(x: number, max: number): number {
  for (let d = 0; d < max; d++) if (Math.abs(Number(x.toFixed(d)) - x) <= 1e-9 * Math.max(1, Math.abs(x))) return d;
  return max;
}

/**
 * The decimals a field shows x with: `digits`, or as many as x was written with when that is more
 * (12.345 in a 1-decimal field shows 12.345), up to 10 significant figures. A computed value with all
 * its figures (29.999999999999996) is rounded to `digits`. So a typed or linked value is shown as held.
 */
export function fieldDecimals(x: number, digits: number): number {
  const text = String(Math.abs(x));
  if (text.includes('e')) return digits;
  const [whole = '', fraction = ''] = text.split('.');
  const significant = (whole === '0' ? fraction.replace(/^0+/, '') : whole + fraction).length;
  return significant <= 10 ? Math.max(digits, fraction.length) : digits;
}

/** A number as short as it can be shown exactly, through the site's formatter (`1`, `0,5`, `1.00 × 10⁻⁸`). */
export function shortNumber(x: number, lang: Lang): string {
  return formatNumber(x, lang, decimalsFor(x, 6), 'scientific');
}

/**
 * How the text was read, for a message: `1 | 0` (at most 20 numbers), signs as typed: `-0,14` read in English is `−0 |
 * 14`.
 */
function readAs(values: readonly number[], lang: Lang): string {
  return (
    values
      .slice(0, 20)
      .map((x) => (Object.is(x, -0) ? '−0' : shortNumber(x, lang)))
      .join(' | ') + (values.length > 20 ? ' | …' : '')
  );
}

/**
 * Below this fraction of the largest number of a list, a number is the rounding noise of a computation
 * (cos 90° = 6 × 10⁻¹⁷ beside 1): shown as 0. Any other number that the decimals would show as 0 is
 * shown in × 10ⁿ form (a typed `1e-300, 0, 0`).
 */
const NOISE = 1e-14;

/** What a numbers field shows: reads back as the same numbers (ASCII minus, so that it can be typed). */
export function fieldText(values: readonly number[], lang: Lang, digits: number): string {
  const noise = NOISE * Math.max(...values.map(Math.abs));
  return values
    .map((x) =>
      formatNumber(
        x,
        lang,
        fieldDecimals(x, digits),
        Math.abs(x) > noise || typedLooking(x) ? 'scientific' : 'zero',
      ).replace('−', '-'),
    )
    .join(lang === 'fr' ? ' ; ' : ', ');
}

/**
 * A tiny value someone wrote (1e-300, 2.5e-20) rather than rounding noise of a computation (cos 90° =
 * 6.123233995736766e-17): its shortest text has few significant digits. Such a value is shown, not zeroed.
 */
function typedLooking(x: number): boolean {
  const mantissa = Math.abs(x).toExponential().split('e')[0]!.replace('.', '');
  return x !== 0 && mantissa.length <= 6;
}

/** A few numbers written as they are typed, for the hint under a field: `0.6, -0.8, 0` / `0,6 ; -0,8 ; 0`. */
export function exampleText(count: number, lang: Lang): string {
  const values = Array.from({ length: count }, (_, i) => [0.6, -0.8][i] ?? 0);
  return values.map((x) => shortNumber(x, lang).replace('−', '-')).join(lang === 'fr' ? ' ; ' : ', ');
}

/** Exactly `count` finite numbers, or the reason why not (saying how the text was read). */
export function parseNumbers(text: string, count: number, lang: Lang): ParseResult {
  const reading = read(text, lang);
  if ('ok' in reading) return reading;
  const { values } = reading;
  if (values.length === count) return { ok: true, values };
  if (values.length === 0)
    return { ok: false, key: count === 1 ? 'input.emptyOne' : 'input.empty', vars: { expected: count } };
  // `0,3; 0,2` in English: a decimal comma, most likely; the message says how to write it
  const comma = lang === 'en' && /\d,\d/.test(text);
  const key =
    count === 1
      ? comma
        ? 'input.wrongCountOneComma'
        : 'input.wrongCountOne'
      : comma
        ? 'input.wrongCountComma'
        : 'input.wrongCount';
  return { ok: false, key, vars: { expected: count, count: values.length, read: readAs(values, lang) } };
}

export type MatrixOrder = 'rows' | 'columns';

/** A whole matrix read from one paste, and why in that order. */
export interface WholeMatrix {
  /** size × size, row by row. */
  readonly rows: number[][];
  /**
   * How many numbers were read: size²; or 16 for a 3×3 (its upper-left block is taken); or, for a 4×4,
   * 9 (a 3×3: the linear part) or 12 (a 3×4: [R | t]), the rest of the identity around them.
   */
  readonly count: number;
  readonly order: MatrixOrder;
  /**
   * 'named': the text names a layout (`name`); 'nested': it gives its rows; 'lecture': a flat list, read as the lecture
   * writes; 'chosen': the reader chose.
   */
  readonly why: 'named' | 'nested' | 'lecture' | 'chosen';
  readonly name: string | null;
}

export type MatrixParse =
  | { readonly ok: true; readonly kind: 'row'; readonly values: number[] }
  | { readonly ok: true; readonly kind: 'whole'; readonly whole: WholeMatrix }
  | ParseError;

/** Names in a text that tell a flat list's order: code that stores matrices column by column, or takes rows. */
const COLUMN_NAMES: readonly [RegExp, (m: RegExpMatchArray) => string][] = [
  [/\belements\b/, () => '.elements'],
  [/\bfromValues\b/, () => 'fromValues'],
  [/\bfromArray\b/, () => 'fromArray()'],
  [/\btoArray\b/, () => 'toArray()'],
  [/\bmat([34])\s*\(/, (m) => `mat${m[1]}(…)`],
  [/\bFloat(32|64)Array\b/, (m) => `Float${m[1]}Array`],
];
const ROW_NAMES: readonly [RegExp, (m: RegExpMatchArray) => string][] = [[/\.set\s*\(/, () => 'set(…)']];

function namedOrder(text: string): { order: MatrixOrder; name: string } | null {
  for (const [order, names] of [
    ['columns', COLUMN_NAMES],
    ['rows', ROW_NAMES],
  ] as const) {
    for (const [pattern, name] of names) {
      const m = text.slice(0, MAX_CHARS).match(pattern);
      if (m) return { order, name: name(m) };
    }
  }
  return null;
}

/** The shape of a whole matrix of `count` numbers, rows × columns: 3×3, 3×4 ([R | t], its last row left out) or 4×4. */
const SHAPES: Readonly<Record<number, readonly [number, number]>> = { 9: [3, 3], 12: [3, 4], 16: [4, 4] };

/**
 * One row of a size×size matrix, or the whole matrix pasted in one field: size² numbers (or 16 for a
 * 3×3, whose upper-left 3×3 block is taken; or 9 or 12 for a 4×4, a 3×3 linear part or a 3×4 [R | t],
 * completed by the identity's last row and column). Nested forms (rows in brackets, `;` between rows, one row
 * per line) are rows; code that names a column-major layout (`.elements`, `fromValues`, `mat3(…)`) is
 * columns; a flat list is read row by row, as the lecture writes, unless `order` says otherwise.
 */
export function parseMatrix(text: string, size: 3 | 4, lang: Lang, order?: MatrixOrder): MatrixParse {
  const reading = read(text, lang);
  if ('ok' in reading) return reading;
  const { values, rowCounts } = reading;
  if (values.length === size) return { ok: true, kind: 'row', values };
  const [height, width] = SHAPES[values.length] ?? [0, 0];
  if (height === 0 || (size === 3 && width !== height)) {
    return values.length === 0
      ? { ok: false, key: 'input.empty', vars: { expected: size } }
      : {
          ok: false,
          key: size === 3 ? 'input.wrongCountMatrix3' : 'input.wrongCountMatrix4',
          vars: { count: values.length, read: readAs(values, lang) },
        };
  }
  const named = namedOrder(normalize(text));
  const nested = rowCounts.length === height && rowCounts.every((k) => k === width);
  const how: Pick<WholeMatrix, 'order' | 'why' | 'name'> = order
    ? { order, why: 'chosen', name: null }
    : named
      ? { ...named, why: 'named' }
      : { order: 'rows', why: nested ? 'nested' : 'lecture', name: null };
  const at = (r: number, c: number) =>
    r < height && c < width ? values[how.order === 'rows' ? r * width + c : c * height + r]! : r === c ? 1 : 0;
  const rows = Array.from({ length: size }, (_, r) => Array.from({ length: size }, (_, c) => at(r, c)));
  return { ok: true, kind: 'whole', whole: { rows, count: values.length, ...how } };
}

/**
 * An angle typed in a slider's field, in the page's unit; the result is in degrees. Radians take a
 * tiny grammar: a number, times an optional `pi`/`π`, over an optional integer (`1.5708`, `pi/2`,
 * `-π`, `3pi/4`); no eval. A degree field says what π or `rad` means in degrees, and back; with
 * `convert`, an angle marked with the other unit (`1.5708 rad`, `pi/2 rad` in degrees, `90°` in
 * radians) is taken, converted (a bare `pi/2` in degrees is still asked about: a slip, most likely).
 */
export function parseAngle(
  text: string,
  lang: Lang,
  unit: AngleUnit,
  convert = false,
): { readonly ok: true; readonly deg: number; readonly reduced?: true } | ParseError {
  let plain = normalize(text).trim();
  if (lang === 'fr') plain = frenchDecimalCommas(plain);
  const m =
    /^([+-]?)\s*((?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?)?\s*\*?\s*(pi|π)?\s*(?:\/\s*(\d+))?\s*(°|deg|rad)?$/i.exec(
      plain,
    );
  if (!m || (m[2] === undefined && m[3] === undefined) || Number(m[4] ?? 1) === 0) {
    if (plain === '') return { ok: false, key: 'input.emptyOne', vars: {} };
    const list = parseNumbers(text, 1, lang); // a wrong count says how it was read: `1,5` in English is two numbers
    if (!list.ok && (list.key === 'input.wrongCountOne' || list.key === 'input.wrongCountOneComma')) return list;
    return {
      ok: false,
      key: unit === 'rad' ? 'input.invalidRadians' : 'input.invalidNumber',
      vars: { text: text.trim().slice(0, 30) },
    };
  }
  const value = ((m[1] === '-' ? -1 : 1) * Number(m[2] ?? 1) * (m[3] ? Math.PI : 1)) / Number(m[4] ?? 1);
  if (!Number.isFinite(value)) return { ok: false, key: 'input.notFinite', vars: { text: text.trim().slice(0, 30) } };
  const radians = m[3] !== undefined || m[5]?.toLowerCase() === 'rad';
  const degrees = m[5] === '°' || m[5]?.toLowerCase() === 'deg';
  // a huge angle in radians is reduced modulo 2π exactly before it becomes degrees, which would lose it
  const huge = Math.abs(value) > EXACT_REDUCTION_ABOVE_RAD;
  const fromRadians = (): { readonly ok: true; readonly deg: number; readonly reduced?: true } => {
    const deg = ((huge ? reduceRadians(value) : value) * 180) / Math.PI;
    return huge ? { ok: true, deg, reduced: true } : { ok: true, deg };
  };
  if (convert && unit === 'deg' && m[5]?.toLowerCase() === 'rad') return fromRadians();
  if (convert && unit === 'rad' && degrees) return { ok: true, deg: value };
  const expression = text
    .trim()
    .replace(/\s*(°|deg|rad)$/i, '')
    .slice(0, 30);
  if (unit === 'deg' && radians)
    return {
      ok: false,
      key: 'input.radiansInDegrees',
      vars: { text: expression, deg: shortNumber((value * 180) / Math.PI, lang) },
    };
  if (unit === 'rad' && degrees)
    return {
      ok: false,
      key: 'input.degreesInRadians',
      vars: { text: expression, rad: shortNumber((value * Math.PI) / 180, lang) },
    };
  return unit === 'rad' ? fromRadians() : { ok: true, deg: value };
}
