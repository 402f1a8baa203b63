/**
 * Issue 27, the site in a pocket: after one visit to the gallery, every page opens with the network cut (the service
 * worker's precache, vite.config.ts `siteOffline`); a new deployment waits for the reader's Reload.
 */
import type { BrowserContext, Page } from '@playwright/test';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import AxeBuilder from '@axe-core/playwright';
import { test, expect, distinctColors, formulasTypeset } from './fixtures';

// the other specs block service workers (playwright.config.ts): these are about it
test.use({ serviceWorkers: 'allow' });

/** Until the page's service worker is active: its install step is the precache, so every page is kept by then. */
const workerActive = (page: Page) =>
  expect
    .poll(() => page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.active?.state ?? null), {
      timeout: 20_000,
    })
    .toBe('activated');

/** KaTeX's main font is loaded (not only asked for: `check` alone is true for a font no rule names). */
const katexFontLoaded = (page: Page) =>
  page.evaluate(
    () =>
      document.fonts.check('16px KaTeX_Main') &&
      [...document.fonts].some((face) => face.family.replace(/"/g, '') === 'KaTeX_Main' && face.status === 'loaded'),
  );

test('after one visit to the gallery, pages never opened render with the network cut', async ({
  page,
  context,
  consoleErrors,
}) => {
  test.setTimeout(60_000);
  await page.goto('./?lang=en');
  await workerActive(page);
  const manifest = await page.evaluate(async () => {
    const href = document.querySelector<HTMLLinkElement>('link[rel="manifest"]')!.href;
    return (await fetch(href)).json();
  });
  expect(manifest).toMatchObject({ short_name: 'Rotations 3D', display: 'standalone', start_url: './' });
  // Chromium's own installability criteria (manifest, icons, a worker controlling the scope), but for the one a test
  // browser cannot meet: its contexts are incognito ones
  const cdp = await context.newCDPSession(page);
  expect((await cdp.send('Page.getAppManifest')).errors).toEqual([]);
  const { installabilityErrors } = await cdp.send('Page.getInstallabilityErrors');
  expect(installabilityErrors.map((e) => e.errorId).filter((id) => id !== 'in-incognito')).toEqual([]);
  await cdp.detach(); // its own session would keep the network on for the page
  await context.setOffline(true);
  await test.step('the camera page: heading, a drawn 3D view, formulas in KaTeX’s fonts', async () => {
    await page.goto('camera/?lang=fr');
    await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
    expect(await distinctColors(page)).toBeGreaterThan(20);
    await formulasTypeset(page);
    expect(await katexFontLoaded(page)).toBe(true);
    // a formula as SVG needs MathJax, not kept offline: said so, not as a failed 3D view
    await page.getByText('Télécharger la figure', { exact: true }).click();
    await page.locator('details.figure-tools').getByRole('button', { name: 'Télécharger le SVG' }).click();
    await expect(page.locator('.figure-status')).toContainText('demande le réseau');
    consoleErrors.splice(0, consoleErrors.length, ...consoleErrors.filter((e) => !/ERR_INTERNET_DISCONNECTED/.test(e)));
  });
  await test.step('an exercise by its URL, and the gallery again', async () => {
    await page.goto('exercises/?lang=en&ex=quat-product&seed=3');
    await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
    await expect(page.getByRole('button', { name: 'Check' })).toBeVisible();
    await formulasTypeset(page);
    expect(await katexFontLoaded(page)).toBe(true);
    await page.goto('./?lang=fr');
    await expect(page.getByRole('link', { name: 'Angles d’Euler et blocage de cardan' })).toBeVisible();
    // every card's picture, the lazy ones below the fold too, comes from the precache
    const pictures = page.locator('img.gallery-picture');
    for (const picture of await pictures.all()) await picture.scrollIntoViewIfNeeded();
    await expect
      .poll(() => pictures.evaluateAll((imgs) => imgs.map((img) => (img as HTMLImageElement).naturalWidth > 0)))
      .toEqual(Array(12).fill(true));
  });
  expect(consoleErrors).toEqual([]);
  // the network was cut indeed: what the worker does not keep (the API reference) is not there, and Chromium says so
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
  const [refused, fetched] = await Promise.all([
    page.waitForEvent('console', (m) => m.type() === 'error'),
    page.evaluate(() =>
      fetch('api/').then(
        () => 'fetched',
        () => 'failed',
      ),
    ),
  ]);
  expect([fetched, refused.text()]).toEqual(['failed', 'Failed to load resource: net::ERR_INTERNET_DISCONNECTED']);
  consoleErrors.splice(consoleErrors.indexOf(refused.text()), 1);
  await context.setOffline(false);
});

test('a new deployment is said with a notice and taken by its Reload; an embed says nothing', async ({
  page,
  context,
  consoleErrors,
}) => {
  test.setTimeout(60_000);
  await page.goto('euler/?lang=fr');
  await workerActive(page);
  await page.reload(); // now served by the worker, as a page is once the site was visited
  const first = await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.active!.scriptURL);
  // a new deployment: the worker's script changes (a new build's precache list does). `vite preview` reads the file at
  // every request; a route cannot stand in for it (Chromium fetches a worker's script past Playwright's routes).
  const worker = resolve(import.meta.dirname, '../..', process.env.E2E_DIST ?? 'dist', 'sw.js');
  const served = readFileSync(worker, 'utf8');
  writeFileSync(worker, `${served}\n// the next deployment\n`);
  try {
    await newVersion(page, context);
  } finally {
    writeFileSync(worker, served);
  }
  expect(first).toMatch(/\/sw\.js$/);
  expect(consoleErrors).toEqual([]);
});

/**
 * A worker waiting: the notice in a page and in another tab, none in an embed; Reload from the keyboard takes the new
 * version; the other tab's Reload, pressed after, still reloads it (its worker was already taken).
 */
async function newVersion(page: Page, context: BrowserContext): Promise<void> {
  const embed = await context.newPage();
  await embed.goto('euler/?lang=fr&embed=1');
  const other = await context.newPage();
  await other.goto('camera/?lang=en');
  await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
  const notice = page.getByRole('status').filter({ hasText: 'Nouvelle version du site' });
  await expect(notice).toBeVisible({ timeout: 20_000 });
  await expect(notice.getByRole('button', { name: 'Fermer' })).toBeVisible();
  expect((await new AxeBuilder({ page }).include('.update-notice').analyze()).violations).toEqual([]);
  // early in the tab order: after the skip link
  await page.locator('body').focus();
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  await expect(notice.getByRole('button', { name: 'Recharger' })).toBeFocused();
  await Promise.all([page.waitForEvent('load'), page.keyboard.press('Enter')]);
  await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
  await expect(page.locator('.update-notice')).toHaveCount(0);
  const now = await page.evaluate(async () => {
    const registration = (await navigator.serviceWorker.getRegistration())!;
    return { waiting: registration.waiting, controlled: navigator.serviceWorker.controller?.state };
  });
  expect(now).toEqual({ waiting: null, controlled: 'activated' });
  // the embed, open all along (a lecturer's slide), said nothing: shown as it was, no notice
  await expect(embed.locator('#demo')).toBeVisible();
  await expect(embed.locator('.update-notice')).toHaveCount(0);
  await embed.close();
  const otherNotice = other.getByRole('status').filter({ hasText: 'New version of the site' });
  await expect(otherNotice).toBeVisible();
  await Promise.all([other.waitForEvent('load'), otherNotice.getByRole('button', { name: 'Reload' }).click()]);
  await expect(other.getByRole('heading', { level: 1 })).toBeVisible();
  await expect(other.locator('.update-notice')).toHaveCount(0);
  await other.close();
}
