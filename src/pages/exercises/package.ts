/**
 * A sheet as a SCORM 1.2 package (issue 27): `<sheet>.zip` with `imsmanifest.xml` and `exercises.html`,
 * the offline build's self-contained exercises page (built beside the site as scorm/exercises.html, see
 * vite.config.ts) with the sheet, its seed and the pass mark written into its head. Sheets are made by
 * the lecturer in the browser, so the zip is made there too; fflate is loaded only when the button is used.
 */
import { h, setText, uid } from '../../ui/dom';
import { download } from '../../ui/figure';
import type { PageContext } from '../../ui/page';
import type { State } from './state';
import { PACKAGE_META, packageContent, packageHere, type PackageConfig } from './scorm';

/** The page inside the package, and where the built site keeps it (beside the exercises page's folder). */
export const PACKAGE_PAGE = 'exercises.html';
const PACKAGE_SOURCE = '../scorm/exercises.html';

const xml = (text: string) =>
  text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * SCORM 1.2's manifest: one organization, one item, one SCO resource launching the page. The pass mark is also
 * the item's `adlcp:masteryscore`, by which a 1.2 LMS may set passed/failed itself (the same rule as the page's).
 */
export function scormManifest(o: {
  readonly identifier: string;
  readonly title: string;
  readonly passMarkPercent: number | null;
}): string {
  const mastery =
    o.passMarkPercent === null ? '' : `\n        <adlcp:masteryscore>${o.passMarkPercent}</adlcp:masteryscore>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${xml(o.identifier)}" version="1.0"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="sheet-organization">
    <organization identifier="sheet-organization">
      <title>${xml(o.title)}</title>
      <item identifier="sheet-item" identifierref="sheet-resource" isvisible="true">
        <title>${xml(o.title)}</title>${mastery}
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="sheet-resource" type="webcontent" adlcp:scormtype="sco" href="${PACKAGE_PAGE}">
      <file href="${PACKAGE_PAGE}"/>
    </resource>
  </resources>
</manifest>
`;
}

/** The self-contained page with the package's sheet in its head (read by `packageHere`), and its language. */
export function packagedPage(html: string, config: PackageConfig, lang: string): string {
  const meta = `<meta name="${PACKAGE_META}" content="${xml(packageContent(config))}">`;
  const withMeta = html.replace(/<head>/i, () => `<head>${meta}`);
  if (withMeta === html) throw new Error('the exercises page has no <head>');
  return withMeta.replace(/<html lang="[^"]*"/i, () => `<html lang="${xml(lang)}"`);
}

/** A file name of ASCII letters, digits and hyphens (LMSes and mail filters take it as is). */
export const zipName = (title: string) =>
  `${
    title
      .normalize('NFD')
      .replace(/[\u0300-\u036f]/g, '')
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-|-$/g, '') || 'sheet'
  }.zip`;

async function buildZip(config: PackageConfig, title: string, lang: string): Promise<Blob> {
  const response = await fetch(new URL(PACKAGE_SOURCE, window.location.href));
  if (!response.ok) throw new Error(`${PACKAGE_SOURCE}: ${response.status}`);
  const html = packagedPage(await response.text(), config, lang);
  const { zipSync, strToU8 } = await import('fflate');
  const identifier = `rotations-sheet-${config.seed}-${config.sheet.length}`;
  const files = {
    'imsmanifest.xml': strToU8(scormManifest({ identifier, title, passMarkPercent: config.passMarkPercent })),
    [PACKAGE_PAGE]: strToU8(html),
  };
  return new Blob([zipSync(files, { level: 6 }) as Uint8Array<ArrayBuffer>], { type: 'application/zip' });
}

/** The site's root, from the exercises page (at <site>/exercises/). */
export const siteHere = (): string => new URL('../', window.location.href).href.replace(/[?#].*$/, '');

/**
 * Where a package can be made: the built site (not the offline files, which cannot read the page beside them,
 * nor a package's own page).
 */
export const canPackage = (): boolean => window.location.protocol !== 'file:' && packageHere() === null;

/** The “SCORM package” button and its status; `config` says the sheet when pressed (null: nothing to package). */
export function packageButton(ctx: PageContext<State>, config: () => PackageConfig | null): HTMLElement {
  const { t } = ctx;
  const button = h('button', { type: 'button', class: 'quiet ex-scorm', text: t('exercises.scormPackage') });
  const status = h('span', { class: 'copy-status', role: 'status' });
  button.addEventListener('click', async () => {
    const c = config();
    if (!c) return;
    const title = t(c.sheet.length === 1 ? 'exercises.sheetTitleOne' : 'exercises.sheetTitle', {
      count: c.sheet.length,
    });
    button.disabled = true;
    setText(status, t('exercises.scormMaking'));
    try {
      download(
        await buildZip(c, `${title} (${t('exercises.instance', { seed: c.seed })})`, ctx.lang),
        zipName(t('exercises.scormFile', { count: c.sheet.length, seed: c.seed })),
      );
      setText(status, t('exercises.scormDone'));
    } catch {
      setText(status, t('exercises.scormFailed'));
    } finally {
      button.disabled = false;
    }
  });
  return h('span', { class: 'copy ex-scorm-box' }, button, status);
}

/** The pass mark as typed: '' none, a whole percentage 1 to 100, else undefined (said at the field). */
export function readPassMark(text: string): number | null | undefined {
  const trimmed = text.trim().replace(/\s*%$/, '');
  if (trimmed === '') return null;
  const n = Number(trimmed);
  return /^\d+$/.test(trimmed) && n >= 1 && n <= 100 ? n : undefined;
}

/** The builder's package row: the pass mark (a percentage, or none) and the button; `sheet` is what is built now. */
export function packageRow(
  ctx: PageContext<State>,
  sheet: () => { readonly ids: readonly string[]; readonly seed: number },
): HTMLElement {
  const { t } = ctx;
  const input = h('input', {
    type: 'text',
    id: uid('pass'),
    inputmode: 'numeric',
    autocomplete: 'off',
    class: 'ex-seed',
  });
  const error = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  input.setAttribute('aria-describedby', error.id);
  input.addEventListener('input', () => {
    const bad = readPassMark(input.value) === undefined;
    setText(error, bad ? t('exercises.passMarkError') : '');
    if (bad) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  });
  const button = packageButton(ctx, () => {
    const passMarkPercent = readPassMark(input.value);
    const { ids, seed } = sheet();
    if (passMarkPercent === undefined || ids.length === 0) {
      input.focus();
      return null;
    }
    return { sheet: ids, seed, passMarkPercent, site: siteHere() };
  });
  return h(
    'div',
    { class: 'ex-scorm-row' },
    h('p', { class: 'explain', text: t('exercises.scormIntro') }),
    h('div', { class: 'ex-seed-row' }, h('label', { for: input.id, text: t('exercises.passMark') }), input),
    error,
    h('p', { class: 'ex-actions' }, button),
  );
}
