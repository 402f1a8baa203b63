/**
 * A sheet as a SCORM 1.2 package (issue 27): `<sheet>.zip` with `imsmanifest.xml` and `exercises.html`,
 * the offline build's self-contained exercises page (built beside the site as scorm/exercises.html, see
 * vite.config.ts) with the sheet, its seed and the pass mark written into its head. Sheets are made by
 * the lecturer in the browser, so the zip is made there too; fflate is loaded only when the button is used.
 */
import { h, setText, uid } from '../../ui/dom';
import { sheetKey } from '../../ui/lms';
import { titleOf } from './view';
import type { PageContext } from '../../ui/page';
import type { State } from './state';
import { packageHere, readPassMark, type PackageConfig } from './scorm';
import type { PackageFormat } from './package-zip';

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

/** SCORM 2004's titles are up to 200 characters (an LMS may cut a longer one anywhere). */
const TITLE_LIMIT = 200;
const shortened = (text: string, limit: number) => (text.length <= limit ? text : `${text.slice(0, limit - 1)}…`);

/** The site's root, from the exercises page (at <site>/exercises/). */
export const siteHere = (): string => new URL('../', window.location.href).href.replace(/[?#].*$/, '');

/**
 * Where a package can be made: the built site (not the offline files, which cannot read the page beside them,
 * nor a package's own page).
 */
export const canPackage = (): boolean => window.location.protocol !== 'file:' && packageHere() === null;

/**
 * The “SCORM package” button and its status (`clear`ed when what it would package changes); `config` says the sheet
 * when pressed (null: nothing to package).
 */
export function packageButton(
  ctx: PageContext<State>,
  config: () => PackageConfig | null,
  format: () => PackageFormat = () => '1.2',
): { el: HTMLElement; clear: () => void } {
  const { t } = ctx;
  const button = h('button', { type: 'button', class: 'quiet ex-scorm', text: t('exercises.scormPackage') });
  const status = h('span', { class: 'copy-status', role: 'status' });
  button.addEventListener('click', async () => {
    const c = config();
    if (!c) return setText(status, t('exercises.scormFixFirst'));
    const title = t(c.sheet.length === 1 ? 'exercises.sheetTitleOne' : 'exercises.sheetTitle', {
      count: c.sheet.length,
    });
    // what the LMS lists: two sheets of as many exercises at one seed are told apart by their exercises
    const names = c.sheet.map((id) => titleOf(id, ctx.lang)).join(', ');
    const fullTitle = `${title} (${t('exercises.instance', { seed: c.seed })}): ${names}`;
    button.disabled = true;
    setText(status, t('exercises.scormMaking'));
    try {
      // loaded on the press, as fflate: the page's first load carries only the button
      const [{ buildZip }, { download }] = await Promise.all([import('./package-zip'), import('../../ui/figure')]);
      const zip = await buildZip(c, shortened(fullTitle, TITLE_LIMIT), ctx.lang, format());
      const file = `${t('exercises.scormFile', { count: c.sheet.length, seed: c.seed })} ${sheetKey(c.sheet, c.seed)}`;
      download(zip, zipName(file));
      setText(status, t('exercises.scormDone'));
    } catch {
      setText(status, t('exercises.scormFailed'));
    } finally {
      button.disabled = false;
    }
  });
  return { el: h('span', { class: 'copy ex-scorm-box' }, button, status), clear: () => setText(status, '') };
}

/**
 * The builder's package row: the pass mark (a percentage, or none), the format, whether the solutions go in, and the
 * button; `sheet` is what is built now (`clear` when it changes).
 */
export function packageRow(
  ctx: PageContext<State>,
  sheet: () => { readonly ids: readonly string[]; readonly seed: number },
): { el: HTMLElement; clear: () => void } {
  const { t } = ctx;
  const input = h('input', {
    type: 'text',
    id: uid('pass'),
    inputmode: 'decimal',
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
  const formatId = uid('format');
  const select = h(
    'select',
    { id: formatId },
    h('option', { value: '1.2', text: t('exercises.scormFormat12') }),
    h('option', { value: '2004', text: t('exercises.scormFormat2004') }),
  );
  const solutions = h('input', { type: 'checkbox', id: uid('package-solutions') });
  const button = packageButton(
    ctx,
    () => {
      const passMarkPercent = readPassMark(input.value);
      const { ids, seed } = sheet();
      if (passMarkPercent === undefined || ids.length === 0) {
        input.focus();
        return null;
      }
      return { sheet: ids, seed, passMarkPercent, solutions: solutions.checked, site: siteHere() };
    },
    () => (select.value === '2004' ? '2004' : '1.2'),
  );
  const row = h(
    'div',
    { class: 'ex-scorm-row' },
    h('p', { class: 'ex-result-label', text: t('exercises.scormHeading') }),
    h('p', { class: 'explain', text: t('exercises.scormIntro') }),
    h('div', { class: 'ex-seed-row' }, h('label', { for: input.id, text: t('exercises.passMark') }), input),
    error,
    h('div', { class: 'ex-seed-row' }, h('label', { for: formatId, text: t('exercises.scormFormat') }), select),
    h(
      'p',
      { class: 'check ex-with-solutions' },
      solutions,
      h('label', { for: solutions.id, text: t('exercises.packageSolutions') }),
    ),
    h('p', { class: 'ex-actions' }, button.el),
  );
  // “Package downloaded.” is of the package made: a changed pass mark, format or box is another one
  row.addEventListener('input', button.clear);
  row.addEventListener('change', button.clear);
  return { el: row, clear: button.clear };
}
