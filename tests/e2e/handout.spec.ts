/**
 * The exercises' handout (issue 23): real PDFs printed by Chromium, their text read back (tests/e2e/pdf-text.ts):
 * `solutions=0` leaves every solution out, and no exercise is split across two pages.
 */
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { pdfPageTexts } from './pdf-text';
import { EXERCISES } from '../../src/exercises';

/** Text as compared: ligatures undone (the PDF has “ﬃ”), no white space (the PDF spaces letters as it places them). */
const bare = (s: string) => s.normalize('NFKC').replace(/\s+/g, '');
const SHEET = `exercises/?lang=en&sheet=${EXERCISES.map((e) => e.id).join(',')}&seed=5&print=1`;

async function printed(page: Page, url: string): Promise<string[]> {
  await page.goto(url);
  await page.emulateMedia({ media: 'print' });
  await expect(page.locator('.ex-statements .ex-print-item')).toHaveCount(EXERCISES.length);
  await page.evaluate(() => document.fonts.ready);
  return pdfPageTexts(await page.pdf({ format: 'A4' })).map(bare);
}

/** Each element's printed prose (not its TeX, which the PDF holds apart, nor what print hides), as compared. */
const proseOf = (page: Page, selector: string) =>
  page.locator(selector).evaluateAll((els) =>
    els.map((el) => {
      const walk = document.createTreeWalker(el, NodeFilter.SHOW_TEXT);
      let text = '';
      for (let n = walk.nextNode(); n; n = walk.nextNode())
        if (!n.parentElement!.closest('.katex') && n.parentElement!.checkVisibility()) text += n.textContent;
      return text;
    }),
  );

test('solutions=0: the PDF has every statement and no solution; with solutions, the same reading finds them all', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const withSolutions = await printed(page, SHEET);
  const steps = (await proseOf(page, '.ex-solutions .ex-solution li')).map(bare).filter((s) => s.length >= 15);
  expect(steps.length).toBeGreaterThan(EXERCISES.length);
  const all = withSolutions.join('');
  for (const step of steps) expect(all, 'the reading finds each solution step').toContain(step);
  expect(all).toContain('Solutions');

  const handout = await printed(page, `${SHEET}&solutions=0`);
  await expect(page).toHaveURL(/solutions=0/);
  const text = handout.join('');
  for (const step of steps) expect(text).not.toContain(step);
  expect(text).not.toContain('Solutions');
  const statements = (await proseOf(page, '.ex-statements .ex-print-item')).map(bare);
  for (const statement of statements) expect(text).toContain(statement);
  expect(handout.length).toBeLessThan(withSolutions.length);
});

test('no exercise is split across pages: each one’s title and prose on one page (and the check fails without the rule)', async ({
  page,
}) => {
  test.setTimeout(90_000);
  /** The exercises whose printed prose (title first) is not whole on one page. */
  const split = async (pages: string[]) =>
    (await proseOf(page, '.ex-statements .ex-print-item'))
      .map(bare)
      .filter((prose) => !pages.some((p) => p.includes(prose)));
  const pages = await printed(page, `${SHEET}&solutions=0`);
  expect(pages.length).toBeGreaterThan(3);
  expect(await split(pages)).toEqual([]);
  // the same check on a print that may break inside an exercise finds the splits
  await page.addStyleTag({
    content: '.ex-print-item, .ex-print-item > h3 { break-inside: auto !important; break-after: auto !important; }',
  });
  const loose = pdfPageTexts(await page.pdf({ format: 'A4' })).map(bare);
  expect((await split(loose)).length).toBeGreaterThan(0);
});

test('the builder: a box for the solutions (ticked), its print link without them; solutions=0 alone is a notice', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en');
  for (const id of ['rodrigues', 'quat-product'])
    await page
      .locator('.ex-list li')
      .filter({ has: page.locator(`a[href*="ex=${id}&"]`) })
      .getByRole('checkbox')
      .check();
  const box = page.getByRole('checkbox', { name: /^With the solutions/ });
  await expect(box).toBeChecked();
  await expect(page.getByRole('link', { name: 'Print view (with solutions)' })).not.toHaveAttribute(
    'href',
    /solutions/,
  );
  await box.uncheck();
  await page.getByRole('link', { name: 'Print view (without solutions)' }).click();
  await expect(page).toHaveURL(/sheet=rodrigues,quat-product&seed=1&print=1&solutions=0/);
  await expect(page.locator('.ex-solutions')).toHaveCount(0);
  await expect(page.getByText('Without the solutions: a handout for the students.')).toBeVisible();
  await page.getByRole('link', { name: 'The same sheet with its solutions' }).click();
  await expect(page.locator('.ex-solutions .ex-print-item')).toHaveCount(2);
  await expect(page).not.toHaveURL(/solutions/);

  await page.goto('exercises/?lang=fr');
  await expect(
    page.getByText('Avec les corrigés (décochez pour une feuille à distribuer aux étudiants)'),
  ).toBeAttached();
  await page.goto('exercises/?lang=fr&ex=rodrigues&solutions=0');
  await expect(page.locator('.notice')).toContainText(
    'Paramètre d’URL « solutions » ignoré : solutions=0 vaut pour la version imprimable (print=1) : les corrigés restent',
  );
  await expect(page).not.toHaveURL(/solutions/);
});
