/** The Euler page: gimbal lock, the lost axis, and the two paths played out. */
import { test, expect } from './fixtures';

test.describe('euler', () => {
  test('“Go to gimbal lock” locks, says which freedom is lost, and the lost axis cannot be reached to first order', async ({ page }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    await expect(page.getByText('rank 3;')).toBeVisible();
    await page.getByRole('button', { name: 'Go to gimbal lock' }).click();
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
    await expect(page.getByText('rank 2;')).toBeVisible();
    await expect(page.getByText('To first order no change of α, β, γ turns about n')).toBeVisible();
    await expect(page).toHaveURL(/euler=30,90,20/);
  });

  test('each convention change takes the old rings’ labels away: the count of labels stays the same', async ({ page }) => {
    await page.goto('euler/?lang=en');
    const labels = page.locator('.axis-label');
    await expect(labels.filter({ hasText: 'β' })).toHaveCount(1);
    const count = await labels.count();
    const select = page.getByRole('combobox', { name: 'Convention' });
    for (const c of ['ZXZ', 'xyz', 'YZY', 'zyx', 'XYZ']) {
      await select.selectOption(c);
      await expect(page).toHaveURL(new RegExp(`conv=${c}&`));
      await expect(labels).toHaveCount(count);
    }
    for (const name of ['α', 'β', 'γ', 'n']) await expect(labels.filter({ hasText: new RegExp(`^${name}$`) })).toHaveCount(1);
  });

  test('a lecturer’s set-state changing conv alone: labels stay as many, the orientation is kept, as with the select', async ({ page }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    const labels = page.locator('.axis-label');
    await expect(labels.filter({ hasText: 'β' })).toHaveCount(1);
    const count = await labels.count();
    for (const conv of ['zxz', 'YXY', 'xzy', 'ZYZ', 'XYZ']) {
      await page.evaluate((c) => window.postMessage({ type: 'rotations:set-state', state: { conv: c } }, '*'), conv);
      await expect(page.getByRole('combobox', { name: 'Convention' })).toHaveValue(conv);
      await expect(labels).toHaveCount(count);
    }
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('60.00'); // back in XYZ: the same angles
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('30.00');
  });

  test('at 10, 90, 20 the exact turn about n is given (−80, 85, 110), with its jump, and “Apply this turn” sets it', async ({ page }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=10,90,20');
    await expect(page.getByText('The middle angle is 0.00° from gimbal lock.')).toBeVisible();
    await expect(page.getByText(/rank 2; singular values 1\.414, 1\.000, \d\.\d\d × 10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+: numerically singular/)).toBeVisible();
    await expect(page.getByText('n = (0.000, −0.174, 0.985) (the black arrow n)')).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: /^n$/ })).toBeVisible();
    await expect(page.getByText('Exactly, the orientation turned 5.0° about n has the angles (−80.0°, 85.0°, 110.0°): the angle that moves most jumps by 90.0°.')).toBeVisible();
    await page.getByRole('button', { name: 'Apply this turn' }).click();
    await expect(page).toHaveURL(/euler=-80,85,110&/);
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('85.00');
  });

  test('near the lock: rank 3 with a tiny σ_min, rates of 1/σ_min, the distance in × 10ⁿ form; French and radians too', async ({ page }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=10,89.9999,20');
    await expect(page.getByText('The middle angle is 1.00 × 10⁻⁴° from gimbal lock.')).toBeVisible();
    await expect(page.getByText(/rank 3; singular values 1\.414, 1\.000, 1\.23 × 10⁻⁶\./)).toBeVisible();
    await expect(page.getByText(/dα\/dθ = −?572957\.\d\d, dβ\/dθ = −?0\.00, dγ\/dθ = −?572957\.\d\d .*1\/σ_min = 810285/)).toBeVisible();
    await expect(page.getByText(/Near the lock a small turn about n needs a large jump/)).toBeVisible();
    await page.goto('euler/?lang=fr&units=rad&conv=XYZ&euler=10,89.9999,20');
    await expect(page.getByText('L’angle intermédiaire est à 1,7453 × 10⁻⁶ rad du blocage de cardan.')).toBeVisible();
    await expect(page.getByText(/valeurs singulières 1,414\u202f; 1,000\u202f; 1,23 × 10⁻⁶\./)).toBeVisible();
    await expect(page.getByText(/dα\/dθ = −?572957,\d\d ; dβ\/dθ = −?0,00 ; dγ\/dθ/)).toBeVisible();
    await expect(page.getByText(/en tournant de 0,087 rad autour de n a pour angles \(−1,396 rad\u202f; 1,484 rad\u202f; 1,920 rad\) ; l’angle qui varie le plus saute de 1,571 rad\./)).toBeVisible();
  });

  test('the lecture card follows the convention and its lock: XYZ at β = −90° says α − γ, as the lock readout does; ZXZ shows its own product', async ({ page }) => {
    const tex = () => page.locator('#lecture-heading ~ .formula annotation').first().textContent();
    await page.goto('euler/?lang=en&conv=XYZ&euler=-123.45,-90,-67.89');
    await expect(page.getByText('Only α − γ matters')).toBeVisible();
    await expect(page.getByText('Only α − γ = −55.6° matters')).toBeVisible();
    await expect.poll(tex).toContain('R_x(\\alpha)\\,R_y(-90^\\circ)\\,R_z(\\gamma) = R_x(\\alpha-\\gamma)\\,R_y(-90^\\circ)');
    await expect(page.getByText('The lecture’s slide shows the same for XYZ at β = π/2:')).toBeVisible();
    await expect(page.getByText(/differ by at most (0|\d\.\d × 10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+)\./)).toBeVisible();
    await page.goto('euler/?lang=en&conv=ZXZ&euler=10,180,20');
    await expect(page.getByText('Only α − γ matters')).toBeVisible();
    await expect.poll(tex).toContain('R_z(\\alpha)\\,R_x(180^\\circ)\\,R_z(\\gamma) = R_z(\\alpha-\\gamma)\\,R_x(180^\\circ)');
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    await expect(page.getByText('This is the lecture’s own example')).toBeVisible();
    await expect.poll(tex).toContain('R_x(\\alpha)\\,R_y(90^\\circ)\\,R_z(\\gamma) = R_x(\\alpha+\\gamma)\\,R_y(90^\\circ)');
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
