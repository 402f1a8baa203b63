/** The Euler page: gimbal lock, the lost axis, and the two paths played out. */
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';

/**
 * How many pixels of the 3D view show a hue (within 7°, saturated: shading changes a colour's
 * brightness, not its hue), labels and overlays hidden. 41.5° is the Euler path's orange, 206° slerp's blue.
 */
async function pixelsOfHue(page: Page, hueDeg: number): Promise<number> {
  const png = await page
    .locator('.viewport canvas')
    .first()
    .screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
  return page.evaluate(
    async ([bytes, want]: readonly [readonly number[], number]) => {
      const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
      const g = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
      g.drawImage(bitmap, 0, 0);
      const data = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let count = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, gr, b] = [data[i]! / 255, data[i + 1]! / 255, data[i + 2]! / 255];
        const max = Math.max(r, gr, b),
          range = max - Math.min(r, gr, b);
        if (range < 0.35 || range / max < 0.6) continue;
        const hue =
          max === r
            ? 60 * (((gr - b) / range + 6) % 6)
            : max === gr
              ? 60 * ((b - r) / range + 2)
              : 60 * ((r - gr) / range + 4);
        if (Math.abs(hue - want) < 7) count++;
      }
      return count;
    },
    [[...png], hueDeg] as const,
  );
}

test.describe('euler', () => {
  test('“Go to gimbal lock” locks, says which freedom is lost, and the lost axis cannot be reached to first order', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    await expect(page.getByText('rank 3;')).toBeVisible();
    await page.getByRole('button', { name: 'Go to gimbal lock' }).click();
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
    await expect(page.getByText('rank 2;')).toBeVisible();
    await expect(page.getByText('To first order no change of α, β, γ turns about n')).toBeVisible();
    await expect(page).toHaveURL(/euler=30,90,20/);
  });

  test('each convention change takes the old rings’ labels away: the count of labels stays the same', async ({
    page,
  }) => {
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
    for (const name of ['α', 'β', 'γ', 'n'])
      await expect(labels.filter({ hasText: new RegExp(`^${name}$`) })).toHaveCount(1);
  });

  test('a lecturer’s set-state changing conv alone: labels stay as many, the orientation is kept, as with the select', async ({
    page,
  }) => {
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

  test('at 10, 90, 20 the exact turn about n is given (−80, 85, 110), with its jump, and “Apply this turn” sets it', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=10,90,20');
    await expect(page.getByText('The middle angle is 0.00° from gimbal lock.')).toBeVisible();
    await expect(
      page.getByText(/rank 2; singular values 1\.414, 1\.000, \d\.\d\d × 10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+: numerically singular/),
    ).toBeVisible();
    await expect(page.getByText('n = (0.000, −0.174, 0.985) (the black arrow n)')).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: /^n$/ })).toBeVisible();
    await expect(
      page.getByText(
        'Exactly, the orientation turned 5.0° about n has the angles (−80.0°, 85.0°, 110.0°): the angle that moves most jumps by 90.0°.',
      ),
    ).toBeVisible();
    await page.getByRole('button', { name: 'Apply this turn' }).click();
    await expect(page).toHaveURL(/euler=-(80|79\.999999999999\d+),85,(110|109\.99999999999\d+)&/); // computed angles, every digit
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('85.00');
  });

  test('near the lock: rank 3 with a tiny σ_min, rates of 1/σ_min, the distance in × 10ⁿ form; French and radians too', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&conv=XYZ&euler=10,89.9999,20');
    await expect(page.getByText('The middle angle is 1.00 × 10⁻⁴° from gimbal lock.')).toBeVisible();
    await expect(page.getByText(/rank 3; singular values 1\.414, 1\.000, 1\.23 × 10⁻⁶\./)).toBeVisible();
    await expect(
      page.getByText(/dα\/dθ = −?572957\.\d\d, dβ\/dθ = −?0\.00, dγ\/dθ = −?572957\.\d\d .*1\/σ_min = 810285/),
    ).toBeVisible();
    await expect(page.getByText(/Near the lock a small turn about n needs a large jump/)).toBeVisible();
    await page.goto('euler/?lang=fr&units=rad&conv=XYZ&euler=10,89.9999,20');
    await expect(page.getByText('L’angle intermédiaire est à 1,7453 × 10⁻⁶ rad du blocage de cardan.')).toBeVisible();
    await expect(page.getByText(/valeurs singulières 1,414\u202f; 1,000\u202f; 1,23 × 10⁻⁶\./)).toBeVisible();
    await expect(page.getByText(/dα\/dθ = −?572957,\d\d ; dβ\/dθ = −?0,00 ; dγ\/dθ/)).toBeVisible();
    await expect(
      page.getByText(
        /en tournant de 0,087 rad autour de n a pour angles \(−1,396 rad\u202f; 1,484 rad\u202f; 1,920 rad\) ; l’angle qui varie le plus saute de 1,571 rad\./,
      ),
    ).toBeVisible();
  });

  test('the lecture card follows the convention and its lock: XYZ at β = −90° says α − γ, as the lock readout does; ZXZ shows its own product', async ({
    page,
  }) => {
    const tex = () => page.locator('#lecture-heading ~ .formula annotation').first().textContent();
    await page.goto('euler/?lang=en&conv=XYZ&euler=-123.45,-90,-67.89');
    await expect(page.getByText('Only α − γ matters')).toBeVisible();
    await expect(page.getByText('Only α − γ = −55.6° matters')).toBeVisible();
    await expect
      .poll(tex)
      .toContain('R_x(\\alpha)\\,R_y(-90^\\circ)\\,R_z(\\gamma) = R_x(\\alpha-\\gamma)\\,R_y(-90^\\circ)');
    await expect(page.getByText('The lecture’s slide shows the same for XYZ at β = π/2:')).toBeVisible();
    await expect(page.getByText(/differ by at most (0|\d\.\d × 10⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+)\./)).toBeVisible();
    await page.goto('euler/?lang=en&conv=ZXZ&euler=10,180,20');
    await expect(page.getByText('Only α − γ matters')).toBeVisible();
    await expect
      .poll(tex)
      .toContain('R_z(\\alpha)\\,R_x(180^\\circ)\\,R_z(\\gamma) = R_z(\\alpha-\\gamma)\\,R_x(180^\\circ)');
    await page.goto('euler/?lang=en&conv=XYZ&euler=30,60,20');
    await expect(page.getByText('This is the lecture’s own example')).toBeVisible();
    await expect
      .poll(tex)
      .toContain('R_x(\\alpha)\\,R_y(90^\\circ)\\,R_z(\\gamma) = R_x(\\alpha+\\gamma)\\,R_y(90^\\circ)');
  });

  test('the t slider moves the dots along both paths; Play runs them to the other orientation', async ({ page }) => {
    await page.goto('euler/?lang=en&t=0');
    const at = page.getByText(/^At t = /);
    await expect(at).toContainText(
      'At t = 0.00, the turn in all so far (the length of the path, not the angle from the start): 0.0° interpolating the angles, 0.0° by slerp',
    );
    await page.getByRole('slider', { name: 't' }).fill('0.5');
    await expect(at).toContainText('At t = 0.50,');
    await expect(page).toHaveURL(/t=0\.5/);
    await page.getByRole('button', { name: 'Play both paths' }).click();
    await expect(page.getByRole('button', { name: 'Stop' })).toBeVisible();
    await expect(at).toContainText(
      'At t = 1.00, the turn in all so far (the length of the path, not the angle from the start): 98.3° interpolating the angles, 81.2° by slerp; the two orientations are 0.0° apart',
      { timeout: 5000 },
    );
    await expect(page.getByRole('button', { name: 'Play both paths' })).toBeVisible();
    await expect(page).toHaveURL(/t=1(&|$)/);
  });

  test('with reduced motion, Play shows the same places in still steps of 0.25', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.goto('euler/?lang=en&t=0');
    await page.evaluate(() => {
      const seen = new Set<string>();
      (window as unknown as { seen: Set<string> }).seen = seen;
      new MutationObserver(() => seen.add(/At t = ([\d.]+)/.exec(document.body.innerText)?.[1] ?? '')).observe(
        document.body,
        { subtree: true, characterData: true, childList: true },
      );
    });
    await page.getByRole('button', { name: 'Play both paths' }).click();
    await expect(page.getByText(/^At t = 1\.00/)).toBeVisible({ timeout: 5000 });
    const seen = await page.evaluate(() => [...(window as unknown as { seen: Set<string> }).seen].sort());
    expect(seen).toEqual(['0.00', '0.25', '0.50', '0.75', '1.00']); // and nothing in between
  });

  test('in radians the other orientation is read and shown in radians (pi/2 too), and its label says so; in degrees too', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&units=rad');
    const field = page.getByRole('textbox', { name: 'Other orientation (α, β, γ) (rad)' });
    await expect(field).toHaveValue('-1.3963, 0.5236, 2.6180'); // −80°, 30°, 150°
    await field.fill('-1.4, 0.5, 2.6');
    await field.press('Enter');
    await expect(page).toHaveURL(/to=-80\.21409131831524,28\.64788975654116,148\.96902673401405&/); // the URL keeps every digit
    await field.fill('pi/2, 0, -π/4');
    await field.press('Enter');
    await expect(page).toHaveURL(/to=90,0,-45&/);
    await field.fill('30°, 0, 0');
    await field.press('Enter');
    await expect(page.getByText('This field takes radians: 30° is 0.523599 rad.')).toBeVisible();
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page).toHaveURL(/to=90,0,-45&/); // the last valid value kept
    await page.goto('euler/?lang=fr&units=rad');
    const champ = page.getByRole('textbox', { name: 'Autre orientation (α, β, γ) (rad)' });
    await champ.fill('1,5 ; pi/4 ; 0');
    await champ.press('Enter');
    await expect(page).toHaveURL(/to=85\.94366926962348,45,0&/);
    await page.goto('euler/?lang=en');
    await expect(page.getByRole('textbox', { name: 'Other orientation (α, β, γ) (°)' })).toHaveValue(
      '-80.0, 30.0, 150.0',
    );
  });

  test('angles typed beyond their range are kept as typed, the same angles (390° as 30°) or the same orientation said beside', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&euler=30,60,20');
    const field = page.getByRole('textbox', { name: 'Other orientation (α, β, γ) (°)' });
    await field.fill('390, 60, 20');
    await field.press('Enter');
    await expect(page).toHaveURL(/to=390,60,20&/);
    await expect(
      page.getByText(
        'α = 390.0° is the same angle as 30.0°: the Euler path interpolates the angles as typed, from (30.0°, 60.0°, 20.0°) to (390.0°, 60.0°, 20.0°).',
      ),
    ).toBeVisible();
    await expect(field).toHaveValue('390, 60, 20');
    await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await field.fill('30, 100, 20');
    await field.press('Enter');
    await expect(page).toHaveURL(/to=30,100,20&/);
    await expect(
      page.getByText(/^\(30\.0°, 100\.0°, 20\.0°\) is the same orientation as \(−150\.0°, 80\.0°, −160\.0°\)/),
    ).toBeVisible();
  });

  test('from 170° to −170° about x the traced point moves on both paths (it is on no axis of the body)', async ({
    page,
  }) => {
    await page.goto('euler/?lang=en&euler=170,0,0&to=-170,0,0');
    await expect(
      page.getByText('the object turns 340.0° in all; the grey point at the end of the rod travels 5.42.'),
    ).toBeVisible();
    await expect(page.getByText('Shortest path, slerp (solid): 20.0°; the grey point travels 0.32.')).toBeVisible();
  });

  test('scrubbing t turns two thin frames apart on the body: the angles’ (orange) and slerp’s (blue)', async ({
    page,
  }) => {
    // a state where both frames leave the body by t = 0.5 (measured: the dots alone add at most 70 orange pixels and no blue ones)
    await page.goto('euler/?lang=en&euler=0,0,0&to=0,80,170&t=0');
    await expect(page.getByText(/^At t = 0\.00/)).toBeVisible();
    const before = [await pixelsOfHue(page, 41.5), await pixelsOfHue(page, 206)];
    await page.getByRole('slider', { name: 't' }).fill('0.5');
    await expect(page.getByText(/^At t = 0\.50/)).toBeVisible();
    const after = [await pixelsOfHue(page, 41.5), await pixelsOfHue(page, 206)];
    expect(after[0]! - before[0]!, `orange pixels at t = 0 and 0.5: ${before[0]}, ${after[0]}`).toBeGreaterThan(150);
    expect(after[1]! - before[1]!, `blue pixels at t = 0 and 0.5: ${before[1]}, ${after[1]}`).toBeGreaterThan(50);
  });

  test('Play runs the whole path, from 0 to 1, whatever t was (still steps under reduced motion)', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.goto('euler/?lang=en&t=0.5');
    await page.evaluate(() => {
      const seen = ['0.50'];
      (window as unknown as { seen: string[] }).seen = seen;
      new MutationObserver(() => {
        const t = /At t = ([\d.]+)/.exec(document.body.innerText)?.[1] ?? '';
        if (seen.at(-1) !== t) seen.push(t);
      }).observe(document.body, { subtree: true, characterData: true, childList: true });
    });
    await page.getByRole('button', { name: 'Play both paths' }).click();
    await expect(page.getByText(/^At t = 1\.00/)).toBeVisible({ timeout: 5000 });
    expect(await page.evaluate(() => (window as unknown as { seen: string[] }).seen)).toEqual([
      '0.50',
      '0.00',
      '0.25',
      '0.50',
      '0.75',
      '1.00',
    ]);
  });
});
