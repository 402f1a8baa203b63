/** Language: `?lang=`, else the browser's languages, else English. */
import { en, type CommonKey, type Messages } from './en';
import { fr } from './fr';
import { DECIMALS, SIGNIFICANT } from './precision';

export * from './precision';

export type Lang = 'fr' | 'en';
export const LANGS: readonly Lang[] = ['fr', 'en'];

/**
 * The site's shared strings are in every bundle, in both languages; each page's own strings are in
 * its own `messages.ts`, bundled with that page only. (Loading only the reader's language, by a
 * dynamic import, saved 6 KB gzip but cost the first frame a round trip: +100 ms measured.)
 */
const CATALOGS: Record<Lang, Messages> = { en, fr };

/**
 * Each page's messages.ts adds its keys here (declaration merging), so `MessageKey` names every
 * string of the site and a mistyped key fails the typecheck wherever it is written.
 */
// eslint-disable-next-line @typescript-eslint/no-empty-object-type
export interface PageMessages {}
export type MessageKey = CommonKey | keyof PageMessages;

/** A page's own strings, in both languages (the same keys: a test checks). */
export interface PageCatalog {
  readonly en: Readonly<Record<string, string>>;
  readonly fr: Readonly<Record<string, string>>;
}

export function isLang(s: string | null | undefined): s is Lang {
  return s === 'fr' || s === 'en';
}

export function detectLang(param: string | null, browserLanguages: readonly string[]): Lang {
  if (isLang(param)) return param;
  for (const l of browserLanguages) {
    const base = l.toLowerCase().split('-')[0];
    if (isLang(base)) return base;
  }
  return 'en';
}

export type Translate = (key: MessageKey, vars?: Readonly<Record<string, string | number>>) => string;

/**
 * Message lookup (the shared strings, then the page's own) with `{name}` placeholders filled in, as text: callers put
 * it in textContent.
 */
export function translator(lang: Lang, page?: PageCatalog): Translate {
  const shared: Readonly<Record<string, string>> = CATALOGS[lang];
  const own = page?.[lang] ?? {};
  return (key, vars) =>
    (shared[key] ?? own[key] ?? key).replace(/\{(\w+)\}/g, (whole, name: string) =>
      vars && name in vars ? String(vars[name]) : whole,
    );
}

/**
 * The site's one number formatter. `digits` decimals with a decimal comma in French and a real minus
 * sign; a value past ±10⁶ in × 10ⁿ form (`6.64 × 10²⁹⁹`), as is a non-zero one that the decimals would
 * show as 0 when `small` is 'scientific' (a norm of 1e−200 is not 0). Non-finite values are never shown
 * as if they were numbers: `∞`, `−∞`, and `—` for NaN.
 */
export function formatNumber(
  x: number,
  lang: Lang,
  digits: number = DECIMALS.entryFull,
  small: 'zero' | 'scientific' = 'zero',
): string {
  if (Number.isNaN(x)) return '—';
  if (!Number.isFinite(x)) return x > 0 ? '∞' : '−∞';
  const magnitude = Math.abs(x);
  if (magnitude >= 1e6 || (small === 'scientific' && x !== 0 && magnitude < 0.5 * 10 ** -digits))
    return formatScientific(x, lang, Math.max(2, Math.min(digits, 4)));
  const rounded = magnitude < 0.5 * 10 ** -digits ? 0 : x;
  const text = rounded.toFixed(digits);
  return decimal(text, lang).replace('-', '−');
}

/**
 * A magnitude whose scale matters (an error, a norm, a singular value): `significant` figures, fixed
 * between 10⁻³ and 10⁶, else `m × 10ⁿ`; exactly 0 is `0`.
 */
export function formatMagnitude(x: number, lang: Lang, significant: number = SIGNIFICANT.magnitude): string {
  if (!Number.isFinite(x)) return formatNumber(x, lang);
  if (x === 0) return '0';
  const magnitude = Math.abs(x);
  if (magnitude < 1e-3 || magnitude >= 1e6) return formatScientific(x, lang, significant - 1);
  const digits = Math.max(0, significant - 1 - Math.floor(Math.log10(magnitude)));
  return decimal(x.toFixed(digits), lang).replace('-', '−');
}

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** `m × 10ⁿ` with `decimals` decimals in m, e.g. `−2.90 × 10⁶`, `6,64 × 10²⁹⁹`. */
export function formatScientific(x: number, lang: Lang, decimals = 2): string {
  const [mantissa, exponent] = x.toExponential(decimals).split('e') as [string, string];
  const power = String(Number(exponent)).replace(/./g, (c) => SUPERSCRIPT[c]!);
  return `${decimal(mantissa, lang).replace('-', '−')} × 10${power}`;
}

const decimal = (text: string, lang: Lang) => (lang === 'fr' ? text.replace('.', ',') : text);

/**
 * The separator between the numbers of a tuple: `, ` in English; in French ` ; ` (with a narrow
 * no-break space before it), since the comma is the decimal mark: `(0,8757 ; −0,4819 ; 0)`.
 */
export const listSeparator = (lang: Lang): string => (lang === 'fr' ? '\u202f; ' : ', ');

/** A tuple of numbers for reading, in parentheses, e.g. `(0.8757, −0.4819, 0.0000)`. */
export function formatTuple(
  values: readonly number[],
  lang: Lang,
  digits: number = DECIMALS.entryFull,
  small: 'zero' | 'scientific' = 'zero',
): string {
  return `(${values.map((x) => formatNumber(x, lang, digits, small)).join(listSeparator(lang))})`;
}

/** Degrees or radians: the page-wide choice of `?units=`; URLs always hold degrees. */
export type AngleUnit = 'deg' | 'rad';

/** An angle given in degrees, shown in the reader's unit: `61.0°` or `1.065 rad` (`small` as for formatNumber). */
export function formatAngle(
  deg: number,
  lang: Lang,
  unit: AngleUnit,
  digits: number = DECIMALS.angle,
  small: 'zero' | 'scientific' = 'zero',
): string {
  return unit === 'deg'
    ? `${formatNumber(deg, lang, digits, small)}°`
    : `${formatNumber((deg * Math.PI) / 180, lang, digits + 2, small)} rad`;
}
