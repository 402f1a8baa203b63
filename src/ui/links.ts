/**
 * Where the site's pages are: folders on a web host (`/`, `/euler/`), or one file per page in the
 * offline build (`index.html`, `euler.html`, side by side).
 */
import type { Lang } from '../i18n';

const OFFLINE = import.meta.env.MODE === 'offline';

/** From a page, the gallery. */
export const galleryHref = (lang: Lang): string => (OFFLINE ? `./index.html?lang=${lang}` : `../?lang=${lang}`);

/** From the gallery, a page. */
export const pageHref = (id: string, lang: Lang): string => (OFFLINE ? `./${id}.html?lang=${lang}` : `./${id}/?lang=${lang}`);

/** From a page, another page. */
export const siblingHref = (id: string, lang: Lang): string => (OFFLINE ? `./${id}.html?lang=${lang}` : `../${id}/?lang=${lang}`);
