import { test, expect, distinctColors } from './fixtures';

test.describe('representations', () => {
  test('loads with no console error, draws the object, a slider changes the readouts', async ({ page, consoleErrors }) => {
    await page.goto('representations/?lang=en');
    await expect(page.getByRole('heading', { level: 1, name: 'Same rotation, every notation' })).toBeVisible();
    expect(await distinctColors(page)).toBeGreaterThan(20);
    const q = page.getByLabel('q', { exact: true });
    const before = await q.inputValue();
    await page.getByRole('slider', { name: 'β' }).fill('60');
    await expect(q).not.toHaveValue(before);
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('60.00');
    await expect(page).toHaveURL(/euler=30,60,45/);
    expect(consoleErrors).toEqual([]);
  });
});
