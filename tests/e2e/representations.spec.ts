/** The representations page: every notation typed, what the page says about bad or unusual input. */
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

  test('a typed matrix that is not a rotation: why, its nearest rotation everywhere else, and a button to take it', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    await row1.fill('2, 0, 0');
    await row1.press('Enter');
    const note = page.getByRole('status').filter({ hasText: 'This matrix is not a rotation' });
    await expect(note).toContainText('RᵀR differs from I by up to 3.00e+0');
    await expect(note).toContainText('det = 2.0000 instead of 1');
    await expect(row1).toHaveValue('2, 0, 0'); // what was typed stays
    await expect(page.getByLabel('q', { exact: true })).toHaveValue('0.00000, 0.00000, 0.00000, 1.00000');
    await page.getByRole('button', { name: 'Replace by the nearest rotation' }).click();
    await expect(row1).toHaveValue('1.0000, 0.0000, 0.0000');
    await expect(note).toBeHidden();
  });

  test('a whole matrix pasted in one row fills the three rows', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const row2 = page.getByRole('textbox', { name: 'Row 2' });
    await row2.fill('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]');
    await row2.press('Enter');
    await expect(page.getByRole('textbox', { name: 'Row 1' })).toHaveValue('0.0000, -1.0000, 0.0000');
    await expect(row2).toHaveValue('1.0000, 0.0000, 0.0000');
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('90.00');
    await expect(page.getByLabel('q', { exact: true })).toHaveValue('0.00000, 0.00000, 0.70711, 0.70711');
  });

  test('bad input is explained where it was typed, and the state stays', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=10,20,30');
    const row3 = page.getByRole('textbox', { name: 'Row 3' });
    await row3.fill('1, 2');
    await row3.press('Enter');
    await expect(row3).toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByText('Expected 3 numbers, got 2.')).toBeVisible();
    const q = page.getByLabel('q', { exact: true });
    await q.fill('0, 0, 0, 0');
    await q.press('Enter');
    await expect(page.getByText('The zero quaternion is no rotation')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('10.00');
    await expect(page).toHaveURL(/euler=10,20,30/);
  });

  test('a non-unit quaternion: its norm is shown and the normalized one is used', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel('q', { exact: true });
    await q.fill('0 0 2 2');
    await q.press('Enter');
    await expect(page.getByText('‖q‖ = 2.828427: not a unit quaternion')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('90.00');
  });

  test('passive view shows the transposed matrix and says how the lecture’s slide relates', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,90');
    const readout = page.locator('.matrix-code');
    await expect(readout).toContainText(/│\s+0\.0000\s+−1\.0000\s+0\.0000\s+│/);
    await page.getByRole('checkbox', { name: 'Passive view' }).check();
    await expect(readout).toContainText(/│\s+0\.0000\s+1\.0000\s+0\.0000\s+│/);
    await expect(page.getByText('the matrix shown is Rᵀ')).toBeVisible();
    await expect(page).toHaveURL(/passive=1/);
  });

  test('three.js Euler: same order, reversed for extrinsic, none for proper Euler', async ({ page }) => {
    await page.goto('representations/?lang=en&conv=XYZ');
    const three = page.locator('section', { has: page.getByRole('heading', { name: 'three.js Euler' }) });
    await expect(three).toContainText("'XYZ') — same order as XYZ");
    await page.getByLabel('Convention').selectOption('zyx');
    await expect(three).toContainText("'XYZ') — extrinsic zyx is intrinsic XYZ");
    await page.getByLabel('Convention').selectOption('ZXZ');
    await expect(three).toContainText('No three.js order: ZXZ is a proper Euler convention');
  });
});
