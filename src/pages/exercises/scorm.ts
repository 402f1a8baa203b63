/**
 * The exercises page inside an LMS (issue 27). A SCORM package's page carries its sheet in a
 * `<meta name="rotations-scorm">` (the sheet, its fixed seed, the lecturer's pass mark): that sheet is
 * what the page shows. Wherever an LMS's API is found (src/ui/lms.ts), each Check of a sheet's exercise is
 * reported to it; without one nothing here does anything.
 */
import { findLmsApi, lmsConnection, sheetSession, type SheetSession } from '../../ui/lms';
import type { ProgressStore } from '../../ui/progress';
import type { Verdict } from '../../exercises';
import type { Lang } from '../../i18n';
import { MAX_SEED, isExercise } from './state';

export const PACKAGE_META = 'rotations-scorm';

export interface PackageConfig {
  readonly sheet: readonly string[];
  readonly seed: number;
  /** A percentage of the sheet's score, 0 to 100 (2 decimals); null: none (the status is then “completed”). */
  readonly passMarkPercent: number | null;
  /** Whether a student may open the solutions (off by default: a graded sheet's solutions would give its answers). */
  readonly solutions: boolean;
  /** The site the package was made on (http or https): the concept pages, absent from the zip, are there. */
  readonly site: string | null;
}

const webAddress = (text: string | null): string | null => {
  try {
    return text !== null && /^https?:$/.test(new URL(text).protocol) ? new URL(text).href : null;
  } catch {
    return null;
  }
};

/** The package's query `sheet=…&seed=…&pass=…` as its builder wrote it (null when it is not one). */
export function readPackageConfig(content: string): PackageConfig | null {
  const params = new URLSearchParams(content);
  const sheet = (params.get('sheet') ?? '').split(',').filter(isExercise);
  const seed = Number(params.get('seed'));
  const pass = params.get('pass');
  const passMark = pass === null || pass === '' ? null : readPassMark(pass);
  if (sheet.length === 0 || !Number.isInteger(seed) || seed < 1 || seed > MAX_SEED) return null;
  if (passMark === undefined) return null;
  const solutions = params.get('solutions') === '1';
  return { sheet, seed, passMarkPercent: passMark, solutions, site: webAddress(params.get('site')) };
}

export function packageContent(config: PackageConfig): string {
  const p = new URLSearchParams({ sheet: config.sheet.join(','), seed: String(config.seed) });
  if (config.passMarkPercent !== null) p.set('pass', String(config.passMarkPercent));
  if (config.solutions) p.set('solutions', '1');
  if (config.site !== null) p.set('site', config.site);
  return p.toString().replace(/%2C/gi, ',');
}

/**
 * The pass mark as typed: '' none; a percentage from 0 to 100 with up to 2 decimals (a decimal comma too, an ending
 * % sign), else undefined (said at the field). SCORM 1.2's mastery score and 2004's normalized measure take them.
 */
export function readPassMark(text: string): number | null | undefined {
  const trimmed = text.trim().replace(/\s*%$/, '').replace(',', '.');
  if (trimmed === '') return null;
  return /^\d{1,3}(\.\d{1,2})?$/.test(trimmed) && Number(trimmed) <= 100 ? Number(trimmed) : undefined;
}

/** Whether this page may show the solutions: always, but in a package whose lecturer left them out. */
export const solutionsAllowed = (): boolean => packageHere()?.solutions ?? true;

/** This page's package, if it is one. */
export function packageHere(): PackageConfig | null {
  const meta = document.querySelector<HTMLMetaElement>(`meta[name="${PACKAGE_META}"]`);
  return meta ? readPackageConfig(meta.content) : null;
}

/**
 * A package's page shows its sheet at its seed whatever its URL says (an LMS may add its own query); the
 * print view, the reader's language and the site's parameters stay.
 */
export function showPackagedSheet(): void {
  const config = packageHere();
  if (!config) return;
  const url = new URL(window.location.href);
  for (const name of ['ex', 'sheet', 'seed']) url.searchParams.delete(name); // its print view stays reachable
  url.searchParams.set('sheet', config.sheet.join(','));
  url.searchParams.set('seed', String(config.seed));
  // the language the lecturer made it in (packagedPage writes it on <html>), unless the LMS's link says one
  if (!url.searchParams.has('lang')) url.searchParams.set('lang', document.documentElement.lang);
  // its print view without the solutions when they are left out (whatever was typed after its address)
  if (!config.solutions && url.searchParams.get('print') === '1') url.searchParams.set('solutions', '0');
  window.history.replaceState(window.history.state, '', url);
}

/** Reports a Check to the LMS: the exercise's place on the sheet, its verdict, the fields' texts. */
export type CheckReport = (index: number, verdict: Pick<Verdict, 'score'>, texts: readonly string[]) => void;

/** Fields' texts as one answer, and back (a matrix's rows, an axis and its angle). */
const FIELD_SEPARATOR = ' | ';

/**
 * The LMS's session for these exercises at this seed, or null (no LMS, or it refused). What it kept from
 * an earlier visit goes into the local progress first (best scores, solved marks, the typed answers when none is kept
 * here), so the cards restore it as they restore a reload.
 */
export function lmsReport(
  ids: readonly string[],
  seed: number,
  store: ProgressStore,
  lang: Lang,
  win: Window = window,
): CheckReport | null {
  const found = findLmsApi(win);
  if (!found) return null;
  const passMarkPercent = packageHere()?.passMarkPercent ?? null;
  const session: SheetSession | null = sheetSession(lmsConnection(found), { ids, seed, passMarkPercent });
  if (!session) return null;
  session.restored?.scores.forEach((score, i) => {
    if (score !== null) store.recordScore(ids[i]!, score);
    if (score !== null && score >= 1) store.markSolved(ids[i]!, seed);
    const response = session.restored!.responses[i]!;
    if (response !== '' && !store.work(ids[i]!, seed))
      store.saveWork(ids[i]!, seed, { lang, fields: response.split(FIELD_SEPARATOR) });
  });
  win.addEventListener('pagehide', () => session.finish());
  return (index, verdict, texts) =>
    session.report(index, { id: ids[index]!, response: texts.join(FIELD_SEPARATOR), score: verdict.score });
}

/** `./euler.html?…` (the offline build's link to a page) as that page's address on `site`. */
export const onlineHref = (offlineHref: string, site: string): string =>
  new URL(
    offlineHref.replace(/^\.\/([\w-]+)\.html/, (_, page: string) => (page === 'index' ? './' : `./${page}/`)),
    site,
  ).href;

/**
 * A link from a package's page to another page of the site: to that page on the site the package was made on,
 * in a new window (leaving the LMS's frame would end its session); null when this page is not a package's, or
 * the package knows no site.
 */
export function packagedLink(offlineHref: string): { href: string; target: '_blank'; rel: 'noopener' } | null {
  const site = packageHere()?.site;
  return site ? { href: onlineHref(offlineHref, site), target: '_blank', rel: 'noopener' } : null;
}

/**
 * A package's page, in its LMS's frame: the site's links around the sheet (the gallery, the lecture's previous and
 * next pages) lead to the site the package was made on, in a new window (the zip holds no other page, and leaving
 * the frame would end the LMS's session), or go when the package knows no site. The language and display switches
 * go too: they reload the page, and an LMS's session does not survive that (its API takes one Initialize); a
 * package is in the language it was made in.
 */
export function packagedChrome(doc: Document = document): void {
  if (!packageHere()) return;
  // and the embed code: a package is not embedded from the LMS
  doc
    .querySelectorAll('.site-header nav.languages, .site-header nav.displays, .embed-tools')
    .forEach((el) => el.remove());
  for (const a of doc.querySelectorAll<HTMLAnchorElement>('.site-header a.home, .lecture-order a')) {
    const to = packagedLink(a.getAttribute('href') ?? '');
    if (to) Object.assign(a, to);
    else a.remove();
  }
}
