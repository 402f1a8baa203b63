/** Without WebGL the page says so, and its numbers and formulas still work. */
import { test, expect } from './fixtures';
import { launchOptions } from '../../playwright.config';
import { PAGES } from './page-entries';

test.use({ launchOptions: launchOptions(['--disable-webgl', '--disable-3d-apis']) });

for (const { path, slider } of PAGES) {
  test(`${path} without WebGL: a message, and the numbers still follow`, async ({ page }) => {
    await page.goto(`${path}?lang=en`);
    await expect(page.getByText('This browser cannot show the 3D view (WebGL is not available)')).toBeVisible();
    await expect(page.locator('.viewport canvas')).toHaveCount(0);
    await expect(page.locator('.katex').first()).toBeVisible();
    await page.getByRole('slider', { name: slider.name }).fill('45');
    await expect(page.getByRole('textbox', { name: slider.field })).toHaveValue('45.00');
  });
}
