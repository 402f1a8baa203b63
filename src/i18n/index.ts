/** Language: `?lang=`, else the browser's languages, else English. */
import { en, type MessageKey, type Messages } from './en';
import { fr } from './fr';

export type Lang = 'fr' | 'en';
export const LANGS: readonly Lang[] = ['fr', 'en'];
const CATALOGS: Record<Lang, Messages> = { fr, en };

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

/** Message lookup with `{name}` placeholders filled in (as text: callers put it in textContent). */
export function translator(lang: Lang): Translate {
  const messages = CATALOGS[lang];
  return (key, vars) => messages[key].replace(/\{(\w+)\}/g, (whole, name: string) => (vars && name in vars ? String(vars[name]) : whole));
}

/** Numbers for people: `digits` decimals, a decimal comma in French, a real minus sign. */
export function formatNumber(x: number, lang: Lang, digits = 4): string {
  if (!Number.isFinite(x)) return String(x);
  const rounded = Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x;
  const text = rounded.toFixed(digits);
  return (lang === 'fr' ? text.replace('.', ',') : text).replace('-', '−');
}

export type { MessageKey };
