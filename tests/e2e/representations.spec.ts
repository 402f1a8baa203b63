/** The representations page: every notation typed, what the page says about bad or unusual input. */
import { test, expect, distinctColors, formulasTypeset } from './fixtures';
import type { Page } from '@playwright/test';

const Q = 'q = (x, y, z, w)';
const row = (page: Page, n: number, lang: 'en' | 'fr' = 'en') =>
  page.getByRole('textbox', { name: `${lang === 'en' ? 'Row' : 'Ligne'} ${n}`, exact: true });
async function type(page: Page, name: string, text: string) {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(text);
  await field.press('Enter');
}
/** Every region's accessible name (the cards), in page order. */
const regionNames = (page: Page) =>
  page.getByRole('region').evaluateAll((els) =>
    els.map((el) => {
      const id = el.getAttribute('aria-labelledby');
      return id ? (document.getElementById(id)?.textContent ?? '') : (el.getAttribute('aria-label') ?? '');
    }),
  );
/** No number printed raw: no e+/e−, Infinity, NaN or hyphen-minus before a digit in the readouts' text. */
async function expectFormattedNumbers(page: Page) {
  const text = await page.locator('.panels').evaluate((el) => {
    const clone = el.cloneNode(true) as HTMLElement;
    clone.querySelectorAll('.code, .matrix-code, .katex-mathml, input, .hint').forEach((x) => x.remove()); // code is code; hints show what to type
    return clone.innerText;
  });
  expect(text).not.toMatch(/\de[+−-]?\d|Infinity|NaN|-\d/);
}

test.describe('representations', () => {
  test('loads with no console error, draws the object, a slider changes the readouts', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=en');
    await expect(page.getByRole('heading', { level: 1, name: 'Same rotation, every notation' })).toBeVisible();
    expect(await distinctColors(page)).toBeGreaterThan(20);
    const q = page.getByLabel(Q, { exact: true });
    const before = await q.inputValue();
    await page.getByRole('slider', { name: 'β' }).fill('60');
    await expect(q).not.toHaveValue(before);
    await expect(page.getByRole('textbox', { name: 'β (°)' })).toHaveValue('60.00');
    await expect(page).toHaveURL(/euler=30,60,45/);
    expect(consoleErrors).toEqual([]);
  });

  test('every card has its own name, which says what it holds (active, passive, typed)', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const expectUnique = async (...names: string[]) => {
      const all = await regionNames(page);
      expect(new Set(all).size).toBe(all.length);
      for (const name of names) expect(all).toContain(name);
    };
    await expectUnique('R, row by row (type or paste a matrix)', 'Rotation matrix R', 'Live checks');
    await page.getByRole('checkbox', { name: 'Passive view' }).check();
    await expectUnique('R, row by row (type or paste a matrix)', 'Passive matrix Rᵀ');
    await type(page, 'Row 1', '2, 0, 0');
    await expectUnique('M, as typed (not a rotation)', 'Nearest rotation, passive: Rᵀ');
    await page.getByRole('checkbox', { name: 'Passive view' }).uncheck();
    await expectUnique('M, as typed (not a rotation)', 'Nearest rotation R');
  });

  test('a typed non-rotation: the checks test it and fail with its numbers; its nearest rotation elsewhere, named so', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await type(page, 'Row 1', '2, 0, 0');
    const note = page.getByRole('status').filter({ hasText: 'M is not a rotation' });
    await expect(note).toContainText('MᵀM differs from I by up to 3.00; det M = 2.0000 instead of 1.');
    await expect(note).toContainText(
      'M = R D, with D symmetric positive definite (its eigenvalues are the stretches: (2.000, 1.000, 1.000))',
    );
    await expect(row(page, 1)).toHaveValue('2, 0, 0'); // what was typed stays
    const checks = page.getByRole('region', { name: 'Live checks' });
    await expect(checks.locator('li.fail')).toHaveText(['MᵀM = I — largest error 3.00', 'det M = 1 — det M = 2.0000']);
    await expect(checks.locator('li.pass')).toHaveText(['‖q‖ = 1 — ‖q‖ = 1.000000000000']);
    await expect(checks).toContainText('M is the matrix as typed; q is that of its nearest rotation R');
    await expect(page.getByRole('region', { name: 'Nearest rotation R' }).locator('.matrix-code')).toContainText(
      /│\s+1\.0000\s+0\.0000\s+0\.0000\s+│/,
    );
    await expect(page.getByLabel(Q, { exact: true })).toHaveValue('0.00000, 0.00000, 0.00000, 1.00000');
    await page.getByRole('button', { name: 'Replace by the nearest rotation' }).click();
    await expect(row(page, 1)).toHaveValue('1.0000, 0.0000, 0.0000');
    await expect(note).toBeHidden();
    await expect(checks.locator('li.fail')).toHaveCount(0);
    await expect(checks.locator('li').first()).toHaveText(/^RᵀR = I — largest error /);
    expect(consoleErrors).toEqual([]);
  });

  test('1e20, 0, 0 typed in French: the nearest rotation is 38.35° about x, every number through the formatter', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=fr');
    await type(page, 'Ligne 1', '1e20 ; 0 ; 0');
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('38,35');
    await expect(page.getByRole('textbox', { name: 'Axe n (normalisé pour vous)' })).toHaveValue(
      /^1,0000 ; 0,0000 ; 0,0000$/,
    );
    const note = page.getByRole('status').filter({ hasText: 'M n’est pas une rotation' });
    await expect(note).toContainText('det M = 6,6446 × 10¹⁹ au lieu de 1');
    await expect(note).toContainText('MᵀM s’écarte de I jusqu’à 1,00 × 10⁴⁰');
    await formulasTypeset(page);
    await expectFormattedNumbers(page);
    expect(consoleErrors).toEqual([]);
  });

  test('a row 1e300 ; 0 ; 0 or 1e-300 ; 0 ; 0 in French: a rotation times a stretch, never called flat; 1e-300 is not shown as 0', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=fr');
    const note = page.getByRole('status').filter({ hasText: 'M n’est pas une rotation' });
    await type(page, 'Ligne 1', '1e300 ; 0 ; 0');
    await expect(note).toContainText('det M = 6,6446 × 10²⁹⁹ au lieu de 1');
    await expect(note).toContainText(
      /M est le produit d’une rotation et d’un étirement .* \(1,000 × 10³⁰⁰\s; 1,000\s; 0,6645\)/,
    );
    await expect(note).not.toContainText('écrase');
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('38,35');
    await type(page, 'Ligne 1', '1e-300 ; 0 ; 0');
    await page.getByRole('checkbox', { name: 'Vue passive' }).check(); // the fields are written again, from M
    await expect(row(page, 1, 'fr')).toHaveValue('1e-300 ; 0 ; 0'); // the same numbers: kept as typed, never 0
    await expect(note).toContainText(
      /M est le produit d’une rotation et d’un étirement .* \(1,000\s; 1,000\s; 6,645 × 10⁻³⁰¹\)/,
    );
    await expect(note).not.toContainText('écrase');
    await type(page, 'Ligne 1', '1 2 3 ; 4 5 6 ; 7 8 9');
    await expect(note).toContainText('det M = 0 : M écrase l’espace sur un plan');
    await expectFormattedNumbers(page);
    expect(consoleErrors).toEqual([]);
  });

  test('the body turns under the pointer (the lecture’s ArcBall): the angles and the URL follow; a drag beside it orbits the view', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const canvas = page.locator('.viewport canvas');
    const box = (await canvas.boundingBox())!;
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(cx + i * 6, cy);
    await page.mouse.up();
    await expect(page).not.toHaveURL(/euler=0,0,0(&|$)/);
    // the URL is written at most every 150 ms: wait until it no longer changes (the last move is in it)
    const settled = async () =>
      expect
        .poll(async () => {
          const before = page.url();
          await page.evaluate(() => new Promise((resolve) => setTimeout(resolve, 300)));
          return page.url() === before;
        })
        .toBe(true);
    await settled();
    const turned = page.url();
    // beside the body: the view orbits, the rotation stays
    await page.mouse.move(box.x + 12, box.y + 12);
    await page.mouse.down();
    await page.mouse.move(box.x + 80, box.y + 40);
    await page.mouse.up();
    await settled();
    expect(page.url()).toBe(turned);
  });

  test('a token that is not a number is named, never dropped; the echo keeps the signs', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=10,20,30');
    await row(page, 1).fill('1/2, 0, 0');
    await row(page, 1).press('Enter');
    await expect(page.getByText('Not a number: “1/2”.')).toBeVisible();
    await row(page, 2).fill('0,8067, -0,1422');
    await row(page, 2).press('Enter');
    await expect(page.getByText('got 4: read as 0 | 8067 | −0 | 1422.')).toBeVisible();
    await expect(page).toHaveURL(/euler=10,20,30/);
  });

  test('huge and tiny input: ∞ for a double, never Infinity; a tiny norm is not 0', async ({ page, consoleErrors }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await type(page, 'Row 2', '[[1e200, 0, 0], [0, 1e200, 1e200], [0, -1e200, 1e200]]');
    await expect(page.getByRole('region', { name: 'Live checks' }).locator('li.fail')).toHaveText([
      'MᵀM = I — largest error ∞ for a double (past 10³⁰⁸)',
      'det M = 1 — det M = ∞ for a double (past 10³⁰⁸)',
    ]);
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('45.00');
    await expectFormattedNumbers(page);
    await type(page, Q, '1e-200, 0, 0, 0');
    await expect(page.getByText('‖q‖ = 1.000000 × 10⁻²⁰⁰: not a unit quaternion')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('180.00');
    expect(consoleErrors).toEqual([]);
  });

  test('a reflection (det < 0) and the zero matrix say what their nearest rotation is', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=10,20,30');
    await type(page, 'Row 1', '[[1, 0, 0], [0, 1, 0], [0, 0, -1]]');
    const note = page.getByRole('status').filter({ hasText: 'M is not a rotation' });
    await expect(note).toContainText('det M = −1.0000 instead of 1. det M < 0: M is a reflection');
    // a mirror: its two smallest stretches are equal, so no rotation is the nearest (issue 21's review)
    await expect(note).toContainText(
      'Its two smallest stretches are equal (eigenvalues of D (1.000, 1.000, −1.000)), so no rotation is the nearest',
    );
    await expect(page.getByRole('region', { name: 'Live checks' }).locator('li.pass').first()).toHaveText(
      'MᵀM = I — largest error 0',
    );
    await type(page, 'Row 1', '0 0 0 0 0 0 0 0 0');
    await expect(note).toContainText(
      'The zero matrix is equally far from every rotation: none is nearest. The page turns by one of them, an arbitrary choice.',
    );
  });

  test('bad input is explained where it was typed, and the state stays', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=10,20,30');
    await row(page, 3).fill('1, 2');
    await row(page, 3).press('Enter');
    await expect(row(page, 3)).toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByText(/Expected 3 numbers for a row, or 9 or 16 for a whole matrix; got 2/)).toBeVisible();
    await type(page, Q, '0, 0, 0, 0');
    await expect(page.getByText('The zero quaternion is no rotation')).toBeVisible();
    await type(page, 'Axis n (normalized for you)', '0, 0, 0');
    await expect(page.getByText('The axis cannot be zero')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('10.00');
    await expect(page).toHaveURL(/euler=10,20,30/);
  });

  test('a non-unit quaternion: its norm is shown and the normalized one is used, until something else moves', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await type(page, Q, '0 0 2 2');
    const note = page.getByText(
      '‖q‖ = 2.828427: not a unit quaternion. The normalized q/‖q‖ is used: (0.00000, 0.00000, 0.70711, 0.70711).',
    );
    await expect(note).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('90.00');
    await page.getByRole('slider', { name: 'α' }).fill('10');
    await expect(note).toBeHidden();
  });

  test('scalar first: the q field, its label, the formula and the URL follow (w, x, y, z)', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,90');
    await page.getByRole('checkbox', { name: 'Scalar first: (w, x, y, z)' }).check();
    const q = page.getByLabel('q = (w, x, y, z)', { exact: true });
    await expect(q).toHaveValue('0.70711, 0.00000, 0.00000, 0.70711');
    await expect(page).toHaveURL(/qorder=wxyz/);
    await formulasTypeset(page);
    await expect(
      page.getByRole('region', { name: 'From axis-angle to quaternion' }).locator('annotation'),
    ).toContainText('q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\mathbf{n}');
    await type(page, 'q = (w, x, y, z)', '1, 0, 0, 0');
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('0.00');
    await expect(page).toHaveURL(/euler=0,0,0&.*qorder=wxyz/); // the URL is written a moment later
    await page.reload();
    await expect(page.getByLabel('q = (w, x, y, z)', { exact: true })).toHaveValue(
      '1.00000, 0.00000, 0.00000, 0.00000',
    );
  });

  test('θ goes to 360°: the field keeps 270° about n, the rotation vector and q show 90° about −n', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await type(page, 'Axis n (normalized for you)', '0, 0, 1');
    await page.getByRole('slider', { name: 'θ' }).fill('270');
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('270.00');
    await expect(page.getByRole('textbox', { name: 'Axis n (normalized for you)' })).toHaveValue('0, 0, 1'); // kept as typed
    await expect(page.getByText('270.0° about n is 90.0° about −n')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'Rotation vector θn (rad, as scipy’s rotvec)' })).toHaveValue(
      '0.0000, 0.0000, -1.5708',
    );
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('-90.00');
  });

  test('θ = 180°: n and −n are the same rotation, the page says so and which one it shows', async ({ page }) => {
    await page.goto('representations/?lang=en');
    const axis = page.getByRole('textbox', { name: 'Axis n (normalized for you)' });
    const rotationVector = page.getByRole('textbox', { name: 'Rotation vector θn (rad, as scipy’s rotvec)' });
    await expect(axis).toHaveValue('0.5905, 0.1131, 0.7991');
    await page.getByRole('slider', { name: 'θ' }).fill('180');
    await expect(axis).toHaveValue('0.5905, 0.1131, 0.7991');
    await expect(page.getByText('180.0° about n and 180.0° about −n are the same rotation')).toBeVisible();
    await expect(
      page.getByText(
        'use n = (0.5905, 0.1131, 0.7991), the canonical form: for a half turn, the axis whose first non-zero component is positive.',
      ),
    ).toBeVisible();
    await expect(rotationVector).toHaveValue('1.8550, 0.3555, 2.5104');
    await type(page, 'Axis n (normalized for you)', '-0.5905, -0.1131, -0.7991');
    await expect(axis).toHaveValue('-0.5905, -0.1131, -0.7991');
    await expect(page.getByText('use −n = (0.5905, 0.1131, 0.7991), the canonical form')).toBeVisible();
    await expect(rotationVector).toHaveValue('1.8551, 0.3553, 2.5104'); // π times the axis typed to 4 decimals, turned round
    await formulasTypeset(page);
    await expect(
      page.getByRole('region', { name: 'From axis-angle to quaternion' }).locator('.katex-mathml'),
    ).toContainText('0.5905');
  });

  test('the rotation vector θn can be typed (radians)', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await type(page, 'Rotation vector θn (rad, as scipy’s rotvec)', '0, 0, 1.5707963267948966');
    await expect(page.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('90.00');
    await expect(page.getByLabel(Q, { exact: true })).toHaveValue('0.00000, 0.00000, 0.70711, 0.70711');
  });

  test('?units=rad: the angle readouts of the page are in radians', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0&units=rad');
    await type(page, 'Axis n (normalized for you)', '0, 0, 1');
    await page.getByRole('slider', { name: 'θ' }).fill('270');
    await expect(page.getByText('4.712 rad about n is 1.571 rad about −n')).toBeVisible();
    await formulasTypeset(page);
    await expect(
      page.getByRole('region', { name: 'From axis-angle to quaternion' }).locator('.katex-mathml'),
    ).toContainText('1.5708');
    await expect(
      page.getByRole('region', { name: 'From axis-angle to quaternion' }).locator('.katex-mathml'),
    ).toContainText('rad');
  });

  test('passive view shows the transposed matrix, names it, and says how the lecture’s slide relates', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,90');
    const readout = page.locator('.matrix-code');
    await expect(readout).toContainText(/│\s+0\.0000\s+−1\.0000\s+0\.0000\s+│/);
    await page.getByRole('checkbox', { name: 'Passive view' }).check();
    await expect(readout).toContainText(/│\s+0\.0000\s+1\.0000\s+0\.0000\s+│/);
    await expect(page.getByRole('heading', { name: 'Passive matrix Rᵀ' })).toBeVisible();
    await expect(row(page, 1)).toHaveValue('0.0000, -1.0000, 0.0000'); // the fields still hold R
    await expect(page.getByText('the matrix shown is Rᵀ (the fields above hold R)')).toBeVisible();
    await expect(page.getByText('Row-major: each line is one row, as printed on the slides.')).toBeVisible();
    await expect(page.getByText('v′ = R v')).toHaveCount(0); // no caption states the active formula beside Rᵀ
    await expect(page).toHaveURL(/passive=1/);
    await type(page, 'Row 1', '0, -2, 0');
    await expect(page.getByRole('heading', { name: 'Nearest rotation, passive: Rᵀ' })).toBeVisible();
    await expect(page.getByText('the matrix shown is Rᵀ (the fields above hold M)')).toBeVisible();
  });

  test('three.js Euler: same order, reversed for extrinsic, none for proper Euler', async ({ page }) => {
    await page.goto('representations/?lang=en&conv=XYZ');
    const three = page.getByRole('region', { name: 'three.js Euler' });
    await expect(three).toContainText("'XYZ') — same order as XYZ");
    await page.getByLabel('Convention').selectOption('zyx');
    await expect(three).toContainText("'XYZ') — extrinsic zyx is intrinsic XYZ");
    await page.getByLabel('Convention').selectOption('ZXZ');
    await expect(three).toContainText('No three.js order: ZXZ is a proper Euler convention');
  });
});
