/** The Euler page: gimbal lock, the lost axis, and the two paths played out. */
import { test, expect } from './fixtures';

test.describe('euler', () => {
  test('“Go to gimbal lock” locks, says which freedom is lost, and the lost axis cannot be reached', async ({ page }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    await expect(page.getByText('rank 3;')).toBeVisible();
    await page.getByRole('button', { name: 'Go to gimbal lock' }).click();
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
    await expect(page.getByText('rank 2;')).toBeVisible();
    await expect(page.getByText(/It misses 5\.00° of the 5° asked/)).toBeVisible();
    await expect(page).toHaveURL(/euler=30,90,20/);
  });

  test('the t slider moves the dots along both paths; Play runs them to the other orientation', async ({ page }) => {
    await page.goto('euler/?lang=en&t=0');
    const at = page.getByText(/^At t = /);
    await expect(at).toContainText('At t = 0.00: interpolating the angles has turned the object 0.0°, slerp 0.0°');
    await page.getByRole('slider', { name: 't' }).fill('0.5');
    await expect(at).toContainText('At t = 0.50:');
    await expect(page).toHaveURL(/t=0\.5/);
    await page.getByRole('button', { name: 'Play both paths' }).click();
    await expect(page.getByRole('button', { name: 'Stop' })).toBeVisible();
    await expect(at).toContainText('At t = 1.00: interpolating the angles has turned the object 98.3°, slerp 81.2°; the two orientations are 0.0° apart', { timeout: 5000 });
    await expect(page.getByRole('button', { name: 'Play both paths' })).toBeVisible();
    await expect(page).toHaveURL(/t=1(&|$)/);
  });

  test('with reduced motion, Play shows the same places in still steps of 0.25', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.goto('euler/?lang=en&t=0');
    await page.evaluate(() => {
      const seen = new Set<string>();
      (window as unknown as { seen: Set<string> }).seen = seen;
      new MutationObserver(() => seen.add(/At t = ([\d.]+)/.exec(document.body.innerText)?.[1] ?? '')).observe(document.body, { subtree: true, characterData: true, childList: true });
    });
    await page.getByRole('button', { name: 'Play both paths' }).click();
    await expect(page.getByText(/^At t = 1\.00/)).toBeVisible({ timeout: 5000 });
    const seen = await page.evaluate(() => [...(window as unknown as { seen: Set<string> }).seen].sort());
    expect(seen).toEqual(['0.00', '0.25', '0.50', '0.75', '1.00']); // and nothing in between
  });
});
