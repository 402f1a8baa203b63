/** Every built page: what a student and a lecturer meet, in a real Chromium. */
import AxeBuilder from '@axe-core/playwright';
import { test, expect, distinctColors, formulasTypeset } from './fixtures';

const PAGES = [
  { path: 'representations/', title: { en: 'Same rotation, every notation', fr: 'Une rotation, toutes les notations' } },
  { path: 'euler/', title: { en: 'Euler angles & gimbal lock', fr: 'Angles d’Euler et blocage de cardan' } },
] as const;

for (const p of PAGES) {
  test.describe(p.path, () => {
    for (const lang of ['en', 'fr'] as const) {
      test(`${lang}: loads with no console error, a non-blank canvas, <html lang>, axe clean`, async ({ page, consoleErrors }) => {
        await page.goto(`${p.path}?lang=${lang}`);
        await expect(page.getByRole('heading', { level: 1, name: p.title[lang] })).toBeVisible();
        await expect(page.locator('html')).toHaveAttribute('lang', lang);
        expect(await distinctColors(page)).toBeGreaterThan(20);
        const results = await new AxeBuilder({ page }).analyze();
        const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
        expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`)).toEqual([]);
        expect(consoleErrors).toEqual([]);
      });
    }

    test('a slider moves the readouts and the URL; reload restores the state', async ({ page }) => {
      await page.goto(`${p.path}?lang=en`);
      const slider = page.getByRole('slider', { name: 'γ' });
      await slider.fill('-35');
      await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('-35.00');
      await expect(page).toHaveURL(/euler=[^&]*,-35(&|$)/);
      await formulasTypeset(page);
      const readout = await page.locator('.panels').innerText();
      await page.reload();
      await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('-35.00');
      await formulasTypeset(page);
      expect(await page.locator('.panels').innerText()).toBe(readout);
    });

    test('keyboard only: Tab to a slider, arrows and Page Up move it', async ({ page }) => {
      await page.goto(`${p.path}?lang=en&euler=10,20,30`);
      const slider = page.getByRole('slider', { name: 'α' });
      for (let i = 0; i < 40 && !(await slider.evaluate((el) => el === document.activeElement)); i++) await page.keyboard.press('Tab');
      await expect(slider).toBeFocused();
      await page.keyboard.press('ArrowRight');
      await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('10.10');
      await page.keyboard.press('Tab');
      await page.keyboard.press('PageUp');
      await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('20.10');
      await expect(page).toHaveURL(/euler=20\.1,/);
    });

    test('language switch keeps the state', async ({ page }) => {
      await page.goto(`${p.path}?lang=en&euler=11,22,33`);
      await page.getByRole('link', { name: 'FR' }).click();
      await expect(page.getByRole('heading', { level: 1, name: p.title.fr })).toBeVisible();
      await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('22,00');
    });

    test('hostile URL parameters change nothing dangerous and leave a working page with a notice', async ({ page, consoleErrors }) => {
      let dialogs = 0;
      page.on('dialog', (d) => { dialogs++; void d.dismiss(); });
      await page.goto(`${p.path}?lang=en&conv=<img src=x onerror=alert(1)>&euler=1e999,NaN,<script>alert(2)</script>&to=1,2&layout="><b>x</b>&passive=<svg/onload=alert(3)>`);
      await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
      await expect(page.locator('.notice').first()).toContainText('Ignored URL parameter');
      await expect(page.locator('img[src="x"], b, svg[onload]')).toHaveCount(0);
      await page.getByRole('slider', { name: 'α' }).fill('12');
      await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('12.00');
      expect(dialogs).toBe(0);
      expect(consoleErrors).toEqual([]);
    });

    test('a lost WebGL context says so, and the picture comes back when it is restored', async ({ page, consoleErrors }) => {
      await page.goto(`${p.path}?lang=en`);
      expect(await distinctColors(page)).toBeGreaterThan(20);
      // the extension object is only handed out while the context is alive: keep it for the restore
      await page.locator('.viewport canvas').evaluate((c: HTMLCanvasElement) => {
        (window as unknown as { lose: WEBGL_lose_context }).lose = c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
      });
      const lose = (how: 'loseContext' | 'restoreContext') => page.evaluate((h) => (window as unknown as { lose: WEBGL_lose_context }).lose[h](), how);
      await lose('loseContext');
      await expect(page.getByRole('status').filter({ hasText: 'The 3D view was interrupted' })).toBeVisible();
      await page.getByRole('slider', { name: 'α' }).fill('40'); // the numbers keep working meanwhile
      await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('40.00');
      await lose('restoreContext');
      await expect(page.getByRole('status').filter({ hasText: 'The 3D view was interrupted' })).toBeHidden();
      await expect.poll(() => distinctColors(page)).toBeGreaterThan(20);
      expect(consoleErrors).toEqual([]);
    });

    test('?embed=1 shows only the demo', async ({ page }) => {
      await page.goto(`${p.path}?lang=en&embed=1`);
      await expect(page.locator('.viewport canvas')).toBeVisible();
      await expect(page.locator('header.site-header')).toHaveCount(0);
      await expect(page.locator('footer')).toHaveCount(0);
      await expect(page.getByRole('heading', { level: 1 })).toHaveCount(0);
    });
  });
}

test('gallery: every planned page, built ones linked, in FR and EN', async ({ page, consoleErrors }) => {
  await page.goto('?lang=en');
  await expect(page.getByRole('heading', { level: 1, name: 'Rotations in 3D — an interactive companion' })).toBeVisible();
  await expect(page.locator('.gallery li')).toHaveCount(11);
  await expect(page.locator('.gallery li.coming')).toHaveCount(9);
  await page.getByRole('link', { name: 'Euler angles & gimbal lock' }).click();
  await expect(page).toHaveURL(/\/euler\/\?.*lang=en/);
  await page.goto('?lang=fr');
  await expect(page.locator('html')).toHaveAttribute('lang', 'fr');
  await expect(page.getByRole('link', { name: 'Une rotation, toutes les notations' })).toBeVisible();
  const results = await new AxeBuilder({ page }).analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);
  expect(consoleErrors).toEqual([]);
});
