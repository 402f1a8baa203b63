/** The lecturer page: the slide map's links, the embed builder's code in a host page, the postMessage demo. */
import AxeBuilder from '@axe-core/playwright';
import { test, expect } from './fixtures';
import { SLIDES } from '../../src/pages/lecturer/slides';

for (const lang of ['en', 'fr'] as const) {
  test(`${lang}: the slide map, every slide by its title, axe clean, no console error`, async ({
    page,
    consoleErrors,
  }) => {
    await page.goto(`lecturer/?lang=${lang}`);
    await expect(page.getByRole('heading', { level: 1 })).toHaveText(
      lang === 'en'
        ? 'For lecturers: the slide map, embeds, postMessage'
        : 'Pour l’enseignant : le plan des diapositives, l’intégration, postMessage',
    );
    const rows = page.locator('.slide-row');
    await expect(rows).toHaveCount(SLIDES.length);
    // French always, the English beside it on English pages
    await expect(rows.nth(4).getByRole('heading')).toHaveText(
      lang === 'en'
        ? "5. “Rotation: Focus angles d'Euler” (Rotation: Euler angles in focus (limitations))"
        : "5. « Rotation: Focus angles d'Euler »",
    );
    await expect(rows.first()).toContainText(lang === 'en' ? 'Nothing to show' : 'Rien à montrer');
    // previews load near the screen only
    await expect(page.locator('.slide-preview iframe').first()).toBeAttached();
    expect(await page.locator('.slide-preview iframe').count()).toBeLessThan(10);
    const results = await new AxeBuilder({ page }).exclude('iframe').analyze();
    expect(
      results.violations
        .filter((v) => v.impact === 'serious' || v.impact === 'critical')
        .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`),
    ).toEqual([]);
    expect(consoleErrors).toEqual([]);
  });
}

test('every deep link answers 200; one per page opens it at its state, with no notice', async ({
  page,
  context,
  request,
}) => {
  test.setTimeout(90_000);
  await page.goto('lecturer/?lang=fr');
  const links = await page
    .locator('.slide-actions a')
    .evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).href));
  expect(links).toHaveLength(SLIDES.filter((s) => s.page).length);
  for (const href of links) {
    expect(href).toMatch(/lang=fr/);
    expect((await request.get(href)).status(), href).toBe(200);
  }
  // every query parses on its page with nothing ignored, and every focus names a card (tests/unit/lecturer-slides):
  // here one link per page, in a browser, says so with no notice
  const onePerPage = [...new Map(links.map((href) => [new URL(href).pathname, href])).values()];
  for (let i = 0; i < onePerPage.length; i += 3) {
    await Promise.all(
      onePerPage.slice(i, i + 3).map(async (href) => {
        const tab = await context.newPage();
        await tab.goto(href);
        await expect(tab.locator('#demo > *').first(), href).toBeVisible();
        await expect(tab.getByRole('heading', { level: 1 })).toBeVisible();
        await expect(tab.locator('.notice'), href).toHaveCount(0);
        await tab.close();
      }),
    );
  }
});

test('the embed builder: the copied code, in a host page, loads the state set in the preview', async ({
  page,
  context,
  baseURL,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('lecturer/?lang=en&page=axis-angle&w=640&h=360');
  const builder = page.getByRole('region', { name: 'Embed builder' });
  await expect(builder.getByLabel('Page')).toHaveValue('axis-angle');
  await expect(builder.getByRole('button', { name: '640 × 360' })).toHaveAttribute('aria-pressed', 'true');
  const preview = page.frameLocator('.builder-frame');
  await preview.getByRole('slider', { name: 'θ' }).fill('33');
  await expect(builder.locator('pre')).toContainText('angle=33&');
  await expect(builder.getByRole('log')).toContainText('rotations:state');
  await builder.getByLabel('Language of the embed').selectOption('fr');
  await expect(page).toHaveURL(/elang=fr/);
  await expect(builder.locator('pre')).toContainText('lang=fr');
  await builder.getByRole('button', { name: 'Copy The <iframe> code' }).click();
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(code).toMatch(
    /^<iframe src="http:\/\/127\.0\.0\.1:\d+\/axis-angle\/\?[^"]*angle=33&amp;[^"]*embed=1&amp;panels=compact" title="Axe-angle et Rodrigues" width="640" height="360" style="border:0" loading="lazy"/,
  );
  // the host: a page of the same origin with only the code in it
  const host = await context.newPage();
  await host.goto(baseURL!);
  await host.setContent(`<!doctype html><title>Host</title>${code}`);
  await expect(host.frameLocator('iframe').getByRole('textbox', { name: 'θ (°)' })).toHaveValue('33,00');
  // the lecturer page's own state round-trips
  await page.reload();
  await expect(builder.getByLabel('Page')).toHaveValue('axis-angle');
  await expect(builder.getByLabel('Language of the embed')).toHaveValue('fr');
  await expect(builder.getByLabel('Width (px)')).toHaveValue('640');
});

test('a bad size is said where it was typed and the last valid one kept', async ({ page }) => {
  await page.goto('lecturer/?lang=en&w=1280&h=720');
  const width = page.getByLabel('Width (px)');
  await width.fill('12');
  await expect(page.getByText('Expected a whole number of pixels from 240 to 3840')).toBeVisible();
  await expect(page).toHaveURL(/w=1280/);
  await width.fill('800');
  await width.press('Enter');
  await expect(page).toHaveURL(/w=800/);
  await expect(page.getByText('Expected a whole number of pixels from 240 to 3840')).toHaveCount(0);
  // typed key by key, a size on the way (1e3 on the way to 1e300) is never taken
  await width.fill('');
  await width.pressSequentially('1e300');
  await width.press('Enter');
  await expect(page.getByText('Expected a whole number of pixels from 240 to 3840')).toBeVisible();
  await expect(page).toHaveURL(/w=800/);
  await expect(page.locator('.builder-code, code, textarea').filter({ hasText: 'width="1000"' })).toHaveCount(0);
});

test('the postMessage demo: a set-state changes the page and the log shows rotations:state; a bad value, rotations:error', async ({
  page,
}) => {
  await page.goto('lecturer/?lang=en');
  const api = page.getByRole('region', { name: 'A slide that drives the page: postMessage' });
  const log = api.getByRole('log');
  const frame = page.frameLocator('.demo-frame');
  await expect(frame.getByRole('textbox', { name: 'α (°)' })).toHaveValue('30.00');
  await api.getByRole('button', { name: 'Send a whole state' }).click();
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
  await expect(log.locator('li').first()).toContainText(
    'rotations:state {"page":"euler","state":{"conv":"XYZ","euler":"5,90,15"',
  );
  await api.getByRole('button', { name: 'Send a bad value' }).click();
  await expect(log.locator('li').first()).toContainText('rotations:error {"page":"euler","ignored":[{"name":"euler"');
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00'); // kept
  await expect(log.locator('li').filter({ hasText: 'rotations:resize' }).first()).toBeAttached();
});
