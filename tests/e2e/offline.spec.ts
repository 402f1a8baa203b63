/** The offline build: one file per page that works from file:// with no request at all (`npm run build:offline`). */
import { resolve } from 'node:path';
import { existsSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { test, expect, distinctColors, formulasTypeset } from './fixtures';

const file = (name: string) =>
  `${pathToFileURL(resolve(import.meta.dirname, '../../dist-offline', name)).href}?lang=fr`;

for (const name of ['representations.html', 'euler.html']) {
  test(`${name} from file://: picture, typeset formulas, sliders and URL state, nothing fetched`, async ({
    page,
    consoleErrors,
  }) => {
    const fetched: string[] = [];
    page.on('request', (r) => {
      if (!/^(file|data):/.test(r.url())) fetched.push(r.url());
    });
    await page.goto(file(name));
    await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
    expect(await distinctColors(page)).toBeGreaterThan(20);
    await formulasTypeset(page);
    await page.getByRole('slider', { name: 'α' }).fill('12');
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('12,00');
    await expect(page).toHaveURL(/euler=12,/);
    await page.reload();
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('12,00');
    expect(fetched).toEqual([]);
    expect(consoleErrors).toEqual([]);
  });
}

test('the offline lecturer.html has no link to the API reference (absent offline) and says where it is', async ({
  page,
  consoleErrors,
}) => {
  await page.goto(file('lecturer.html'));
  const contents = page.getByRole('navigation', { name: 'Sur cette page' });
  await expect(contents).toContainText(
    'La référence de l’API du module de mathématiques n’est pas dans ces fichiers hors ligne : elle accompagne le site en ligne',
  );
  await expect(contents.getByRole('link', { name: /référence de l’API/ })).toHaveCount(0);
  expect(await page.locator('a[href*="api/"]').count()).toBe(0);
  // every other link of the page leads to a file that is there (a page beside it, this page's sections)
  for (const href of await page.locator('a[href]').evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).href)))
    if (href.startsWith('file:')) expect(existsSync(fileURLToPath(href.replace(/[?#].*$/, ''))), href).toBe(true);
  expect(consoleErrors).toEqual([]);
});

test('the offline gallery links to the page files and back', async ({ page }) => {
  await page.goto(file('index.html'));
  await page.getByRole('link', { name: 'Angles d’Euler et blocage de cardan' }).click();
  await expect(page).toHaveURL(/\/euler\.html\?.*lang=fr/);
  await expect(page.getByRole('heading', { level: 1, name: 'Angles d’Euler et blocage de cardan' })).toBeVisible();
  await page.getByRole('link', { name: 'Toutes les pages' }).click();
  await expect(page).toHaveURL(/\/index\.html\?lang=fr$/);
});
