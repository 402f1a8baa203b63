/**
 * The notices above a page's demo: every URL parameter that was not used, with its reason, and with
 * `?units=rad` the angles that look like radians though URLs hold degrees (with a link to what was meant).
 */
import { DECIMALS, formatNumber, listSeparator, type Lang, type Translate } from '../i18n';
import { h } from './dom';
import { looksLikeRadians } from './angle-units';
import { parseNumbers, shortNumber } from './parse';
import { urlNumbers } from './url';
import type { Ignored } from './page';

/** A notice the reader can dismiss. */
export function notice(t: Translate, ...content: (Node | string)[]): HTMLElement {
  const dismiss = h('button', { type: 'button', class: 'quiet', text: t('notice.dismiss') });
  const el = h('p', { class: 'notice' }, ...content, ' ', dismiss);
  dismiss.addEventListener('click', () => el.remove());
  return el;
}

/** One notice per parameter not used, in the page's language. */
export function ignoredNotices(ignored: readonly Ignored[], t: Translate): HTMLElement[] {
  return ignored.map(({ name, reason }) =>
    notice(t, t('notice.ignored', { name: name.slice(0, 40), reason: t(reason.key, reason.vars) })),
  );
}

interface RadiansOptions {
  readonly t: Translate;
  readonly lang: Lang;
  /** The page's URL without its query. */
  readonly base: string;
  /** Every parameter of the URL, the site's too. */
  readonly all: URLSearchParams;
  /** The page's own parameters. */
  readonly own: URLSearchParams;
  readonly ignored: readonly Ignored[];
  /** The page's parameters that are angles. */
  readonly angleParams: readonly string[];
}

/**
 * URL angles are in degrees whatever the unit shown: with units=rad, say so where it bites (angle=3.14159 is
 * 3.14159°). For every angle parameter whose values are all 0 or radian-like (at most 2π, not whole), one not 0:
 * euler=0,1.5708,0; never euler=0,45,3.5.
 */
export function radiansNotices(o: RadiansOptions): HTMLElement[] {
  const { t, lang } = o;
  return o.angleParams.flatMap((name) => {
    const text = o.own.get(name);
    if (text === null || o.ignored.some((i) => i.name === name)) return [];
    const read = parseNumbers(text, text.split(',').length, 'en');
    if (!read.ok || !read.values.every((x) => x === 0 || looksLikeRadians(x)) || read.values.every((x) => x === 0))
      return [];
    const list = (values: readonly number[], digits: number) =>
      values.map((x) => formatNumber(x, lang, digits)).join(listSeparator(lang));
    const asRadians = new URLSearchParams(o.all);
    asRadians.set(name, urlNumbers(read.values.map((x) => (x * 180) / Math.PI)));
    const vars = {
      name,
      value: text,
      typed: read.values.map((x) => shortNumber(x, lang)).join(listSeparator(lang)),
      // as every angle, two decimals more in radians than in degrees
      rad: list(
        read.values.map((x) => (x * Math.PI) / 180),
        DECIMALS.angleFine + 2,
      ),
      deg: list(
        read.values.map((x) => (x * 180) / Math.PI),
        DECIMALS.angleFine,
      ),
    };
    const href = `${o.base}?${asRadians.toString().replace(/%2C/gi, ',')}`;
    return [notice(t, t('notice.degreesInUrl', vars), ' ', h('a', { href, text: t('notice.meantRadians', vars) }))];
  });
}
