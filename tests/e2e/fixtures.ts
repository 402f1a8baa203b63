/** Shared e2e helpers: every page load fails the test on a console error or an uncaught exception. */
import { test as base, expect, type Page } from '@playwright/test';

export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('pageerror', (e) => errors.push(e.message));
    await use(errors);
    expect(errors, 'console errors').toEqual([]);
  },
});
export { expect };

/**
 * How many distinct colours a canvas shows (a blank one shows its background's two or three).
 * The labels, buttons and messages laid over it are hidden for the shot: only WebGL's pixels count.
 */
export async function distinctColors(page: Page, selector = '.viewport canvas'): Promise<number> {
  const canvas = page.locator(selector).first();
  await expect(canvas).toBeVisible();
  const png = await canvas.screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
  return page.evaluate(
    async (bytes) => {
      const blob = new Blob([new Uint8Array(bytes)], { type: 'image/png' });
      const bitmap = await createImageBitmap(blob);
      const c = new OffscreenCanvas(bitmap.width, bitmap.height);
      const g = c.getContext('2d')!;
      g.drawImage(bitmap, 0, 0);
      const data = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
      const colors = new Set<number>();
      for (let i = 0; i < data.length; i += 16)
        colors.add(((data[i]! >> 3) << 10) | ((data[i + 1]! >> 3) << 5) | (data[i + 2]! >> 3));
      return colors.size;
    },
    [...png],
  );
}

/**
 * What a reader's first scroll does (asks for KaTeX, which a page whose formulas all lie below the first screen loads
 * only then), without moving the page: the tests' positions stay the same.
 */
export async function readerScrolled(page: Page): Promise<void> {
  await page.evaluate(() => window.dispatchEvent(new Event('scroll')));
}

/** Waits until every formula has been typeset (KaTeX loads after the first frame) and fitted to its box (a frame later). */
export async function formulasTypeset(page: Page): Promise<void> {
  await readerScrolled(page);
  await expect(page.locator('.formula:not(:has(.katex)), .formula[data-pending]')).toHaveCount(0);
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

/** Another state of the same page, as Back or Forward brings it: no new page load (the page's own parameters only). */
export const showState = (page: Page, query: string) =>
  page.evaluate((q) => {
    history.pushState(null, '', `${location.pathname}?${q}`);
    dispatchEvent(new PopStateEvent('popstate'));
  }, query);
