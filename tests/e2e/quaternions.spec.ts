/** The quaternions page: the table of 1, i, j, k, q and −q, a non-unit q, bad input, and the trace shortcut near 180°. */
import type { Page } from '@playwright/test';
import { test, expect, formulasTypeset, distinctColors } from './fixtures';

const Q1 = 'q₁ = (x, y, z, w)';
async function type(page: Page, name: string, text: string) {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(text);
  await field.press('Enter');
}
/** The 3D view's own pixels (labels and buttons hidden), once the frame after the last change is drawn. */
async function canvasShot(page: Page): Promise<Buffer> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  return page
    .locator('.viewport canvas')
    .screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
}

test.describe('quaternions', () => {
  test('the product table: a cell says its product both ways, by mouse and by keyboard (one tab stop, arrows move)', async ({
    page,
  }) => {
    await page.goto('quaternions/?lang=en');
    const table = page.getByRole('table', { name: /Products of 1, i, j, k/ });
    await expect(table.getByRole('columnheader')).toHaveCount(5);
    await expect(table.getByRole('rowheader')).toHaveCount(4);
    const said = page.getByRole('status').filter({ hasText: /^. · . = / });
    await table.getByRole('button', { name: 'j · k = i' }).click();
    await expect(said).toHaveText('j · k = i, but k · j = −i: swapping the factors changes the sign.');
    await expect(table.getByRole('button', { name: 'j · k = i' })).toHaveAttribute('aria-pressed', 'true');
    await expect(table.locator('button[tabindex="0"]')).toHaveCount(1);
    await page.keyboard.press('ArrowLeft');
    await expect(said).toHaveText('j · j = −1: i, j and k each square to −1.');
    await expect(table.getByRole('button', { name: 'j · j = −1' })).toBeFocused();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await expect(said).toHaveText('i · 1 = i and 1 · i = i: 1 commutes with everything.');
    await page.goto('quaternions/?lang=fr');
    await page.getByRole('table').getByRole('button', { name: 'k · i = j' }).click();
    await expect(page.getByRole('status').filter({ hasText: /^k · i/ })).toHaveText(
      'k · i = j, mais i · k = −j : échanger les facteurs change le signe.',
    );
  });

  test('−q1 keeps the picture: the same pixels, the numbers negated, θ1 moved by 360°', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('quaternions/?lang=en');
    const q1 = page.getByRole('textbox', { name: Q1, exact: true });
    await expect(q1).toHaveValue('0.0000, 0.0000, 0.7071, 0.7071');
    const before = await canvasShot(page);
    await page.getByRole('button', { name: 'Negate q₁: q₁ → −q₁' }).click();
    await expect(q1).toHaveValue('0.0000, 0.0000, -0.7071, -0.7071');
    await expect(page.getByRole('textbox', { name: 'θ₁ (°)' })).toHaveValue('-270.00');
    await expect(page).toHaveURL(/q1=0,0,-0\.70710678\d*,-0\.70710678\d*&/); // every digit the URL writes of −sin 45°, −cos 45°
    await expect(
      page.getByText('−q₁ = (0.0000, 0.0000, 0.7071, 0.7071): θ₁ = −270.00° about n₁ becomes 90.00° about n₁'),
    ).toBeVisible();
    expect((await canvasShot(page)).equals(before)).toBe(true);
    await page.getByRole('slider', { name: 'θ₁' }).fill('100'); // the shot does see a change of rotation
    expect((await canvasShot(page)).equals(before)).toBe(false);
    expect(consoleErrors).toEqual([]);
  });

  test('a typed non-unit q is normalized and said so; the URL keeps what was typed; q v q* with it scales by ‖q‖²', async ({
    page,
  }) => {
    await page.goto('quaternions/?lang=en');
    await type(page, Q1, '0, 0, 2, 2');
    await expect(page.getByRole('status').filter({ hasText: '‖q₁‖ =' })).toHaveText(
      '‖q₁‖ = 2.828427: not a unit quaternion, normalized to q₁/‖q₁‖ = (0.0000, 0.0000, 0.7071, 0.7071).',
    );
    await expect(page).toHaveURL(/q1=0,0,2,2&/);
    await expect(page.getByRole('textbox', { name: 'θ₁ (°)' })).toHaveValue('90.00');
    await expect(page.getByText('q₁ as typed, (0.0000, 0.0000, 2.0000, 2.0000), has ‖q₁‖ = 2.828427')).toBeVisible();
    await expect(
      page.getByText('q v q* = (0.0000, 8.0000, 4.0000) = 8.000000 × R v, with R v = (0.0000, 1.0000, 0.5000)'),
    ).toBeVisible();
    await page.reload();
    await expect(page.getByRole('status').filter({ hasText: '‖q₁‖ =' })).toContainText('normalized to');
    await page.getByRole('slider', { name: 'θ₁' }).fill('45'); // the slider gives a unit quaternion again
    await expect(page.getByRole('status').filter({ hasText: '‖q₁‖ =' })).toHaveCount(0);
  });

  test('bad input: a message at the field, the state kept (zero, too few numbers, not finite)', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('quaternions/?lang=en&q1=0,0,1,1');
    await expect(page).toHaveURL(/q1=0,0,1,1&/);
    const q1 = page.getByRole('textbox', { name: Q1, exact: true });
    // everything the page shows but the fields' own messages
    const readout = () =>
      page.locator('.panels').evaluate((el) => {
        const clone = el.cloneNode(true) as HTMLElement;
        clone.querySelectorAll('.field-error').forEach((x) => x.remove());
        return clone.textContent;
      });
    await formulasTypeset(page); // the formulas arrive after the first frame: compare what is there once typeset
    const kept = await readout();
    for (const [text, message] of [
      ['0, 0, 0, 0', 'The zero quaternion is no rotation: at least one component must be non-zero.'],
      ['1, 2', 'Expected 4 numbers, got 2: read as 1 | 2.'],
      ['1e999, 0, 0, 1', 'Too large to compute with: “1e999”.'],
      ['3e6, 0, 0, 1', 'Out of range: 3.00 × 10⁶. Expected between −1.00 × 10⁶ and 1.00 × 10⁶.'],
    ]) {
      await type(page, Q1, text!);
      await expect(page.getByText(message!, { exact: true })).toBeVisible();
      await expect(q1).toHaveAttribute('aria-invalid', 'true');
      await expect(page).toHaveURL(/q1=0,0,1,1&/);
      await expect(page.getByRole('textbox', { name: 'θ₁ (°)' })).toHaveValue('90.00');
    }
    expect(await readout()).toBe(kept);
    expect(consoleErrors).toEqual([]);
  });

  test('the trace shortcut near 180°: digits lost, then no result at 180°, while the site’s branch keeps every digit', async ({
    page,
  }) => {
    await page.goto('quaternions/?lang=en');
    await expect(page.getByText(/^Shortcut: q = .*\(no digit lost\)$/)).toBeVisible();
    await page.getByRole('button', { name: 'θ₁ = 179.9999°, nearly a half turn' }).click();
    await expect(page.getByRole('textbox', { name: 'θ₁ (°)' })).toHaveValue('179.9999'); // the preset's angle as held, not rounded up to the half turn it is not
    const shortcut = page.getByText(/^Shortcut: q = /);
    await expect(shortcut).toContainText(/about (9|10|11|12) of the 16 digits lost/);
    await expect(
      page.getByText(
        /^This site \(quat\.fromMat3\).*here 4z² = 1 − Mxx − Myy \+ Mzz.*\((no digit lost|about 1 of the 16 digits lost)\)$/,
      ),
    ).toBeVisible();
    await page.getByRole('button', { name: 'θ₁ = 180.0000°' }).click();
    await expect(page).toHaveURL(/q1=0,0,1,0&/);
    await expect(page.getByText('Shortcut: r = 0, and it divides by 2r = 0: no result at all.')).toBeVisible();
    await expect(
      page.getByText(
        /^This site \(quat\.fromMat3\).*q = \(0\.0000, 0\.0000, 1\.0000, 0\.0000\), off by 0 \(no digit lost\)$/,
      ),
    ).toBeVisible();
  });

  test('factors that commute: the heading, the note and the other order say so; v = 0 is unchanged, yet the orders differ (item 6)', async ({
    page,
  }) => {
    test.slow(); // six page loads
    const heading = page.locator('#product-heading');
    const other = page.getByText(/^The other order, /);
    await page.goto('quaternions/?lang=en&q1=0,0,1,1&q2=0,0,-2,1');
    await expect(heading).toHaveText('The product: here q₁q₂ = q₂q₁');
    await expect(page.getByText(/^Here s₁ × s₂ = 0 .*so q₁ and q₂ commute\.$/)).toBeVisible();
    await expect(other).toHaveText(/is the same vector: here R₁R₂ = R₂R₁, and the two objects are turned alike\.$/);
    await page.goto('quaternions/?lang=en&q1=0,0,1,1&q2=0,0,-2,1&v=0,0,0');
    await expect(heading).toHaveText('The product: here q₁q₂ = q₂q₁');
    await expect(other).toHaveText(/is the same vector: here R₁R₂ = R₂R₁/);
    await page.goto('quaternions/?lang=en&v=0,0,0'); // the default factors do not commute
    await expect(heading).toHaveText('The product: q₁q₂ ≠ q₂q₁');
    await expect(other).toHaveText(
      /is 0 too: a zero vector is unchanged by any rotation\. Yet the orders are two rotations: the right-hand object is turned otherwise\.$/,
    );
    await page.goto('quaternions/?lang=en&q1=1,0,0,0&q2=0,1,0,0'); // i and j: ij = −ji, one rotation
    await expect(heading).toHaveText('The product: here q₁q₂ = −q₂q₁');
    await expect(other).toHaveText(/is the same vector: here R₁R₂ = R₂R₁/);
    await page.goto('quaternions/?lang=en');
    await expect(heading).toHaveText('The product: q₁q₂ ≠ q₂q₁');
    await expect(other).toHaveText(/is another vector, \d\.\d+ away: the right-hand object is turned otherwise\.$/);
    await page.goto('quaternions/?lang=fr&q1=0,0,1,1&q2=0,0,-2,1');
    await expect(heading).toHaveText('Le produit : ici q₁q₂ = q₂q₁');
  });

  test('a product’s body turns under the pointer (the ArcBall): q1 changes, q2 stays', async ({ page }) => {
    await page.goto('quaternions/?lang=en');
    const before = new URL(page.url()).searchParams;
    const canvas = page.locator('.viewport canvas');
    await expect(canvas).toBeVisible();
    const q2 = () => new URL(page.url()).searchParams.get('q2');
    const q2Before = q2();
    // the q₁q₂ body sits left of the centre, below it: grab it by its label's position
    const tag = page.locator('.viewport .axis-label', { hasText: 'q₁q₂' }).first();
    const t = (await tag.boundingBox())!;
    const [x, y] = [t.x + t.width / 2, t.y + t.height / 2 + 45];
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + i * 5, y);
    await page.mouse.up();
    await expect.poll(() => new URL(page.url()).searchParams.get('q1')).not.toBe(before.get('q1'));
    expect(q2()).toBe(q2Before);
  });

  test('view=s3: q1 and −q1 seen from −1 in numbers, the family scrubbed by keyboard to 360° and 720°, the view switched and back in the URL, FR', async ({
    page,
  }) => {
    await page.goto('quaternions/?q1=0,0,0.866,0.5&view=s3&lang=en');
    const card = page.locator('[data-card="s3"]');
    await expect(
      card.getByText(
        /^p\(q₁\) = \(0\.0000, 0\.0000, 0\.5773\), \|p\(q₁\)\| = 0\.577; p\(−q₁\) = −p\/\|p\|² = \(0\.0000, 0\.0000, −1\.7321\)/,
      ),
    ).toBeVisible();
    await expect(
      card.getByText(
        /^θ₁ = 120\.00° about n₁ = \(0\.0000, 0\.0000, 1\.0000\): p\(q₁\) = tan\(θ₁\/4\) n₁, tan\(θ₁\/4\) = 0\.5773\.$/,
      ),
    ).toBeVisible();
    await expect(
      card.getByText('w₁ > 0 (|θ₁| < 180°): p(q₁) is inside the unit sphere, p(−q₁) outside.'),
    ).toBeVisible();
    expect(await distinctColors(page)).toBeGreaterThan(12);
    const phase = page.locator('[data-card="stage"]').getByRole('status');
    await expect(phase).toHaveText(/^The object is turned by θ; its point runs out along n₁, tan\(θ\/4\) = 1\.0000\.$/); // t = 0.25: 180°
    const t = page.getByRole('slider', { name: 't', exact: true });
    await t.focus();
    await page.keyboard.press('End');
    await expect(phase).toHaveText(/^θ = 720°: q = 1 again, the object and its point are both back\./);
    await expect(page).toHaveURL(/[?&]t=1(&|$)/);
    await page.getByRole('textbox', { name: 't, value' }).fill('0.5');
    await page.getByRole('textbox', { name: 't, value' }).press('Enter');
    await expect(phase).toHaveText(
      /^θ = 360°: the object is back where it started \(R = I\), but q = −1: its point is not back/,
    );
    await expect(
      page.getByText(
        /^θ = 720° × t = 360\.00°: q\(θ\) = \(0\.0000, 0\.0000, 0\.0000, −1\.0000\); p\(q\(θ\)\) has no image \(1 \+ w = 0\)$/,
      ),
    ).toBeVisible();
    // a half turn is on the sphere
    await page.getByRole('slider', { name: 'θ₁' }).fill('180');
    await expect(
      card.getByText('q₁ is a half turn (w₁ = 0): its point is on the unit sphere, and so is −q₁’s, opposite it.'),
    ).toBeVisible();
    // the view's select: back to the products, then Back to S³ (a history entry)
    await page.getByRole('combobox', { name: 'View' }).selectOption('products');
    await expect(page).not.toHaveURL(/view=/);
    await expect(page.getByRole('slider', { name: 't', exact: true })).toBeHidden();
    await page.goBack();
    await expect(page).toHaveURL(/view=s3/);
    await expect(page.getByRole('combobox', { name: 'View' })).toHaveValue('s3');
    await page.goto('quaternions/?q1=0,0,0.866,0.5&view=s3&t=0.75&lang=fr');
    await expect(page.getByRole('heading', { name: 'S³, vue depuis −1' })).toBeAttached();
    await expect(page.locator('[data-card="stage"]').getByRole('status')).toHaveText(
      /^L’objet est tourné comme en θ − 360° = 180,00°, mais q\(θ\) = −q\(θ − 360°\) : c’est l’autre point, tan\(θ\/4\) = −1,0000 au lieu de 1,0000\.$/,
    );
  });
});
