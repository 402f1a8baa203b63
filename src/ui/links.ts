/**
 * Where the site's pages are: folders on a web host (`/`, `/euler/`), or one file per page in the
 * offline build (`index.html`, `euler.html`, side by side).
 */
import type { AngleUnit, Lang } from '../i18n';

const OFFLINE = import.meta.env.MODE === 'offline';

/** The reader's choices that follow them from page to page: the language, and radians when chosen. */
const carried = (lang: Lang, unit: AngleUnit) => `?lang=${lang}${unit === 'rad' ? '&units=rad' : ''}`;

/** From a page, the gallery. */
export const galleryHref = (lang: Lang, unit: AngleUnit = 'deg'): string =>
  OFFLINE ? `./index.html${carried(lang, unit)}` : `../${carried(lang, unit)}`;

/** From the gallery, a page. */
export const pageHref = (id: string, lang: Lang): string =>
  OFFLINE ? `./${id}.html?lang=${lang}` : `./${id}/?lang=${lang}`;

/** From a page, another page. */
export const siblingHref = (id: string, lang: Lang, unit: AngleUnit = 'deg'): string =>
  OFFLINE ? `./${id}.html${carried(lang, unit)}` : `../${id}/${carried(lang, unit)}`;
