/** The axis-angle page: Rodrigues taken apart, the named cases, and the rotation between two vectors, typed or dragged. */
import type { Page } from '@playwright/test';
import { test, expect, formulasTypeset, readerScrolled } from './fixtures';

async function type(page: Page, name: string, text: string) {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(text);
  await field.press('Enter');
}
const canvas = (page: Page) => page.locator('.viewport canvas');
/** The 3D view's pixels, its labels and buttons hidden. */
const shot = (page: Page) =>
  canvas(page).screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
/** A label's centre in the page, by its text. */
async function labelCentre(page: Page, text: string): Promise<{ x: number; y: number }> {
  const box = (await page.locator('.axis-label', { hasText: text }).boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test.describe('axis-angle', () => {
  test('every vector drawn is named with its components in the view and in the legend; the terms view sums to v′', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en');
    for (const text of [
      'n (−0.4800, 0.6400, 0.6000)',
      'v (1.2000, −1.2000, 0.8000)',
      'v∥ (0.4147, −0.5530, −0.5184)',
      'v⊥ (0.7853, −0.6470, 1.3184)',
      'n×v (1.2320, 1.1040, −0.1920)',
      'v′ (1.7644, 0.4219, −0.4785)',
    ]) {
      await expect(page.locator('.axis-label', { hasText: text })).toBeVisible();
    }
    const legend = page.getByRole('list', { name: 'Legend of the 3D view' });
    await expect(legend.getByRole('listitem')).toHaveCount(6);
    await expect(legend).toContainText('v′ (1.7644, 0.4219, −0.4785) — v turned by θ');
    await expect(
      page.getByText('R v = (1.7644, 0.4219, −0.4785) and v′ = (1.7644, 0.4219, −0.4785): the same vector'),
    ).toBeVisible();
    await page.getByRole('combobox', { name: 'The 3D view shows' }).selectOption('terms');
    await expect(page).toHaveURL(/view=terms/);
    // each term named on two lines, its components under its name
    for (const [name, values] of [
      ['cos θ v', '(0.2084, −0.2084, 0.1389)'],
      ['sin θ n×v', '(1.2133, 1.0872, −0.1891)'],
      ['(1 − cos θ)(v·n) n', '(0.3427, −0.4569, −0.4284)'],
    ]) {
      await expect(page.locator('.axis-label', { hasText: name! })).toHaveJSProperty(
        'textContent',
        `${name}\n${values}`,
      );
      await expect(page.locator('.axis-label', { hasText: name! })).toBeVisible();
    }
    await expect(
      page.locator('.axis-label', { hasText: 'v′ (1.7644, 0.4219, −0.4785)' }).filter({ visible: true }),
    ).toHaveCount(1);
    await expect(page.locator('.axis-label', { hasText: 'v∥' })).toBeHidden();
  });

  test('θ = 180° and θ = 0 are said when reached; (−n, −θ) and θ − 360° leave the picture as it is', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en');
    const status = page.getByRole('status').filter({ hasText: 'θ = ' });
    await page.getByRole('button', { name: 'θ = 180°' }).click();
    await expect(status).toHaveText(/^θ = 180\.00°: a half turn\. n and −n give the same rotation/);
    await expect(page).toHaveURL(/angle=180(&|$)/);
    await page.getByRole('button', { name: 'θ = 0°' }).click();
    await expect(status).toHaveText(/^θ = 0\.00°: the identity\. v′ = v, and the axis means nothing/);
    await page.getByRole('textbox', { name: 'θ (°)' }).fill('360');
    await page.getByRole('textbox', { name: 'θ (°)' }).press('Enter');
    await expect(status).toHaveText(/^θ = 360\.00°: the identity/);
    await page.getByRole('slider', { name: 'θ' }).fill('50');
    await expect(status).toBeHidden();

    const vPrime = page.locator('.axis-label', { hasText: /^v′/ });
    const before = await vPrime.textContent();
    await page.getByRole('button', { name: 'Write it (−n, −θ)' }).click();
    await expect(page.getByRole('textbox', { name: 'Axis n', exact: true })).toHaveValue('0.4800, -0.6400, -0.6000');
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('-50.00');
    await expect(vPrime).toHaveText(before!);
    await page.getByRole('button', { name: 'Write it θ = 310.0°' }).click();
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('310.00');
    await expect(vPrime).toHaveText(before!);
    await expect(
      page.getByText(
        /^\(n, θ\) = \(\(0\.4800, −0\.6400, −0\.6000\), 310\.00°\), \(−n, −θ\) = .* are the same rotation/,
      ),
    ).toBeVisible();
  });

  test('issue 24: a formula θ changes (patched into the page, not rebuilt) is the one a fresh load typesets', async ({
    page,
  }) => {
    test.slow(); // two page loads, each with every formula typeset
    const formulas = async () => {
      await readerScrolled(page);
      // every formula typeset (those out of sight in idle time: slow on a loaded machine), then fitted a frame later
      await expect(page.locator('.formula:not(:has(.katex)), .formula[data-pending]')).toHaveCount(0, {
        timeout: 20_000,
      });
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      return page.locator('.formula-body').evaluateAll((bodies) => bodies.map((body) => body.innerHTML));
    };
    await page.goto('axis-angle/?lang=en');
    await formulas();
    // a sign that flips changes a formula's shape (a minus more), the digits its text
    for (const angle of ['137', '-20']) await page.getByRole('slider', { name: 'θ' }).fill(angle);
    await expect(page).toHaveURL(/angle=-20(&|$)/);
    const patched = await formulas();
    await page.goto(page.url());
    expect(await formulas()).toEqual(patched);
  });

  test('a typed non-unit axis is normalized and the page says so; from the URL too', async ({ page }) => {
    await page.goto('axis-angle/?lang=en');
    await type(page, 'Axis n', '1, 1, 0');
    await expect(
      page.getByText(
        'The axis (1.0000, 1.0000, 0.0000) has length 1.414214: it is normalized for you, n = (0.7071, 0.7071, 0.0000).',
      ),
    ).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'n (0.7071, 0.7071, 0.0000)' })).toBeVisible();
    await expect(page).toHaveURL(/axis=1,1,0&/);
    await page.goto('axis-angle/?lang=fr&axis=0,0,2');
    await expect(
      page.getByText(
        'L’axe (0,0000\u202f; 0,0000\u202f; 2,0000) a pour norme 2,000000 : on le normalise, n = (0,0000\u202f; 0,0000\u202f; 1,0000).',
      ),
    ).toBeVisible();
  });

  test('bad input: a message at the field, the state kept, nothing in the console', async ({ page, consoleErrors }) => {
    await page.goto('axis-angle/?lang=en');
    const prime = await page.locator('.axis-label', { hasText: /^v′/ }).textContent();
    await type(page, 'Axis n', '0, 0, 0');
    const axis = page.getByRole('textbox', { name: 'Axis n', exact: true });
    await expect(axis).toHaveAttribute('aria-invalid', 'true');
    await expect(
      page.getByText('The zero vector has no direction: type a non-zero axis. The last valid axis is kept.'),
    ).toBeVisible();
    await type(page, 'Vector v', '0 0 0');
    await expect(page.getByText('v = 0 stays 0 under every rotation')).toBeVisible();
    await type(page, 'u₁', '1, abc, 0');
    await expect(page.getByText('Not a number: “abc”.')).toBeVisible();
    await type(page, 'u₂', '0; 0; 0');
    await expect(page.getByText('The zero vector has no direction: u₁ and u₂ must be non-zero.')).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: /^v′/ })).toHaveText(prime!);
    await page.waitForTimeout(300); // the URL is written 150 ms after a change: none came
    await expect(page).toHaveURL(
      /axis=-0\.48,0\.64,0\.6&angle=80&v=1\.2,-1\.2,0\.8&u1=-0\.36,0\.8,0\.48&u2=0\.48,-0\.6,0\.64/,
    );
    await page.goto('axis-angle/?lang=en&u1=0,0,0&axis=Infinity,0,0');
    await expect(
      page.locator('.notice', { hasText: 'Ignored URL parameter “u1”: expected a non-zero vector' }),
    ).toBeVisible();
    await expect(page.locator('.notice', { hasText: 'Ignored URL parameter “axis”' })).toBeVisible();
    expect(consoleErrors).toEqual([]);
  });

  test('typing u1 and u2: n and θ follow, as the slide computes them and as the app does; the view shows u1 → u2', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en');
    await type(page, 'u₁', '2, 0, 0');
    await expect(page.getByRole('combobox', { name: 'The 3D view shows' })).toHaveValue('between');
    await expect(
      page.getByText('(2.0000, 0.0000, 0.0000) has length 2.000000: normalized for you to (1.0000, 0.0000, 0.0000).'),
    ).toBeVisible();
    await type(page, 'u₂', '0, 1, 0');
    await expect(canvas(page)).toHaveAttribute(
      'aria-label',
      /u₁ = \(1\.0000, 0\.0000, 0\.0000\) taken to u₂ = \(0\.0000, 1\.0000, 0\.0000\): 90\.00° about n = \(0\.0000, 0\.0000, 1\.0000\)/,
    );
    await expect(page.locator('.axis-label', { hasText: 'n (0.0000, 0.0000, 1.0000)' })).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'θ = 90.0°' })).toBeVisible();
    await expect(
      page.getByText(/arccos\(u₁·u₂\) = 1\.570796326794897; .* no more than rounding, no digit lost\./),
    ).toBeVisible();
    await expect(page).toHaveURL(/u1=2,0,0&u2=0,1,0/);
  });

  test('dragging the tip of u2 on the sphere moves u2 (a unit vector), n and θ, and does not turn the view', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en&view=between&u1=1,0,0&u2=0,1,0');
    const xLabel = page.locator('.axis-label', { hasText: /^x$/ });
    const xBefore = await xLabel.boundingBox();
    const from = await labelCentre(page, 'u₂ (');
    const to = await labelCentre(page, 'u₁ (');
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++)
      await page.mouse.move(from.x + ((to.x - from.x) * i) / 10, from.y + ((to.y - from.y) * i) / 10);
    await page.mouse.up();
    const u2Field = page.getByRole('textbox', { name: 'u₂', exact: true });
    // the field follows the drag's last move once the page has handled it: wait for it, on a loaded CI
    await expect.poll(async () => Number((await u2Field.inputValue()).split(',')[0])).toBeGreaterThan(0.3); // towards u1
    const u2 = (await u2Field.inputValue()).split(',').map(Number);
    expect(Math.hypot(...u2)).toBeCloseTo(1, 3);
    await expect(page.locator('.axis-label', { hasText: 'θ = 90.0°' })).toBeHidden();
    expect(await xLabel.boundingBox()).toEqual(xBefore); // the view did not orbit
    await expect(page).not.toHaveURL(/u2=0,1,0/);
    // a press away from the tips turns the view, as before
    const box = (await canvas(page).boundingBox())!;
    await page.mouse.move(box.x + 20, box.y + box.height - 20);
    await page.mouse.down();
    await page.mouse.move(box.x + 120, box.y + box.height - 40, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => xLabel.boundingBox()).not.toEqual(xBefore);
  });

  test('the twist ψ turns the object about u2 while the image of u1 stays on u2', async ({ page }) => {
    await page.goto('axis-angle/?lang=en&view=between&u1=1,0,0&u2=0,1,0');
    const twist = page.getByText(/^ψ = .*: R = R\(u₂, ψ\) R\(n, θ\), a turn of .*, takes u₁ to/);
    await expect(twist).toHaveText(
      /^ψ = 0\.00°: .* takes u₁ to \(0\.0000, 1\.0000, 0\.0000\), on u₂ = \(0\.0000, 1\.0000, 0\.0000\) to (0|\d\.\d × 10⁻¹[⁵⁶⁷]); the object’s y′ axis is now \(−1\.0000, 0\.0000, 0\.0000\)\.$/,
    );
    const before = await shot(page);
    await page.getByRole('slider', { name: 'ψ' }).fill('90');
    await expect(twist).toHaveText(
      /^ψ = 90\.00°: .* takes u₁ to \(0\.0000, 1\.0000, 0\.0000\), on u₂ = \(0\.0000, 1\.0000, 0\.0000\) to (0|\d\.\d × 10⁻¹[⁵⁶⁷]); the object’s y′ axis is now \(0\.0000, 0\.0000, 1\.0000\)\.$/,
    );
    await expect(page).toHaveURL(/twist=90/);
    await expect.poll(async () => (await shot(page)).equals(before)).toBe(false); // the object turned
    await expect(page.locator('.axis-label', { hasText: 'u₂ (0.0000, 1.0000, 0.0000)' })).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'θ = 90.0°' })).toBeVisible(); // the smallest rotation is the same
  });

  test('what ψ does: opposite vectors, every ψ a half turn; parallel ones, a turn of |ψ|; else ψ = 0 the smallest (item 7)', async ({
    page,
  }) => {
    test.slow(); // four page loads
    const why = page.getByText(/^Turning about u₂ afterwards/);
    const twist = page.getByText(/^ψ = .*: R = R\(u₂, ψ\) R\(n, θ\), a turn of /);
    await page.goto('axis-angle/?lang=en&u1=0,0,1&u2=0,0,-2&twist=90&view=between');
    await expect(why).toContainText('every ψ gives a half turn');
    await expect(why).not.toContainText('smallest, θ itself');
    await expect(twist).toHaveText(/^ψ = 90\.00°: R = R\(u₂, ψ\) R\(n, θ\), a turn of 180\.00°, /);
    await page.getByRole('slider', { name: 'ψ' }).fill('-30');
    await expect(twist).toHaveText(/^ψ = −30\.00°: .*, a turn of 180\.00°, /);
    await page.goto('axis-angle/?lang=en&u1=0,0,1&u2=0,0,2&twist=90&view=between');
    await expect(why).toContainText('a turn of |ψ| about u₂ itself; ψ = 0, the identity, is the smallest');
    await expect(twist).toHaveText(/, a turn of 90\.00°, /);
    await page.goto('axis-angle/?lang=en&u1=1,0,0&u2=0,1,0&twist=90&view=between');
    await expect(why).toContainText('so ψ = 0 gives the smallest, θ itself');
    await expect(twist).toHaveText(/, a turn of 120\.00°, /); // cos(φ/2) = cos 45° cos 45° = ½
    await page.goto('axis-angle/?lang=fr&u1=0,0,1&u2=0,0,-2&twist=90&view=between');
    await expect(page.getByText(/^Tourner ensuite autour de u₂/)).toContainText('tout ψ donne un demi-tour');
  });

  test('the named cases of u1 → u2: equal, opposite (the circle of axes, the one picked), nearly opposite, nearly parallel (digits lost)', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en&u1=1,0,0');
    const cases = page.getByRole('status').filter({ hasText: /u₁|Nearly/ });
    await page.getByRole('button', { name: 'u₁ = u₂' }).click();
    await expect(cases).toHaveText(/^u₁ and u₂ point the same way: u₁ × u₂ = 0 \(to 10⁻¹²\), so the slide’s n is 0\/0/);
    await page.getByRole('button', { name: 'u₁ = −u₂' }).click();
    await expect(cases).toHaveText(
      /^u₁ and u₂ point opposite ways: .* every axis perpendicular to u₁ gives a smallest rotation: the dashed circle of possible axes\. The app picks n = \(0\.0000, 0\.0000, 1\.0000\)\.$/,
    );
    await expect(page.locator('.axis-label', { hasText: 'possible axes' })).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'θ = 180.0°' })).toBeVisible();
    await page.getByRole('button', { name: 'nearly opposite' }).click();
    await expect(cases).toHaveText(/^Nearly opposite \(θ = 179\.999943°\): /);
    await expect(page.locator('.axis-label', { hasText: 'possible axes' })).toBeVisible();
    await page.getByRole('button', { name: 'nearly parallel' }).click();
    await expect(cases).toHaveText(/^Nearly parallel \(θ = 0\.000057°\)/);
    await expect(page.locator('.axis-label', { hasText: 'possible axes' })).toBeHidden();
    await expect(
      page.getByText(
        /arccos differs from the reference by \d\.\d × 10⁻⁵ \(relative\): about 1[12] of the 16 significant digits lost, [45] left\./,
      ),
    ).toBeVisible();
    await expect(page).toHaveURL(/u2=1,0,0\.000001(&|$)/);
    // the link keeps what the page shows: a reload is still nearly parallel, with the same θ to its 16 digits and the same digits lost
    const digits = page.getByText(/^θ in radians: arccos/);
    const shown = await digits.textContent();
    await page.reload();
    await expect(cases).toHaveText(/^Nearly parallel \(θ = 0\.000057°\)/);
    await expect(digits).toHaveText(shown!);
  });

  test('a set-state naming only angle keeps everything else, a dragged u1 included', async ({ page }) => {
    await page.goto('axis-angle/?lang=en&u1=0.6,0.8,0&view=terms');
    await page.evaluate(() => window.postMessage({ type: 'rotations:set-state', state: { angle: 30 } }, '*'));
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('30.00');
    await expect(page.getByRole('textbox', { name: 'u₁', exact: true })).toHaveValue('0.6000, 0.8000, 0.0000');
    await expect(page.getByRole('combobox', { name: 'The 3D view shows' })).toHaveValue('terms');
    await expect(page).toHaveURL(/axis=-0\.48,0\.64,0\.6&angle=30&v=1\.2,-1\.2,0\.8&u1=0\.6,0\.8,0&/);
  });

  test('French: the formula’s numbers with decimal commas, the slide’s slip said kindly', async ({ page }) => {
    await page.goto('axis-angle/?lang=fr');
    await expect(
      page.getByText(
        /^θ = 80,00° : cos θ = 0,1736 ; sin θ = 0,9848 ; 1 − cos θ = 0,8264\. Avec v·n = −0,8640, \(1 − cos θ\)\(v·n\) = −0,7140\.$/,
      ),
    ).toBeVisible();
    await expect(
      page.getByText(/^Petite coquille à repérer : la diapositive « Axe Angle en Matrice » nomme K² la matrice n nᵀ/),
    ).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'v′ (1,7644\u202f; 0,4219\u202f; −0,4785)' })).toBeVisible();
  });

  test('a typed tiny component and a huge vector survive the URL: u₂ = (1, 1e-7, 0) reloads nearly parallel; 1e300, which no link carries, is refused at the field', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en&view=between&u1=1,0,0');
    await type(page, 'u₂', '1, 1e-7, 0');
    await expect(page).toHaveURL(/u2=1,1e-7,0(&|$)/);
    await type(page, 'Vector v', '1e300, 0, 0');
    await expect(
      page.getByText('Out of range: 1.00 × 10³⁰⁰. Expected between −1.00 × 10⁶ and 1.00 × 10⁶.'),
    ).toBeVisible(); // a field takes what a link can carry
    await page.reload();
    await expect(page.getByText(/^Nearly parallel/)).toBeVisible();
  });

  test('at 1024 px the page settles: no formula keeps resizing it (a host following rotations:resize would jump)', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1024, height: 640 });
    await page.goto('axis-angle/?lang=en&axis=0,0,1&angle=45&v=1,0,0');
    await page.evaluate(() => document.fonts.ready);
    await formulasTypeset(page); // KaTeX comes late on a loaded machine: its one settling is not a loop
    const changes = await page.evaluate(
      () =>
        new Promise<number>((done) => {
          let last = document.body.getBoundingClientRect().height,
            count = 0,
            frames = 0;
          const step = () => {
            const height = document.body.getBoundingClientRect().height;
            if (height !== last) count++;
            last = height;
            if (++frames < 40) requestAnimationFrame(step);
            else done(count);
          };
          requestAnimationFrame(step);
        }),
    );
    expect(changes).toBeLessThanOrEqual(1); // settling, at most once (the loop changed it at 62 of 64 frames)
  });

  test('a compact embed of the rotation between two vectors shows u₁, u₂ and ψ, and fits 1024×576', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1024, height: 576 });
    await page.goto('axis-angle/?lang=en&embed=1&panels=compact&view=between');
    await expect(page.getByRole('textbox', { name: 'u₁', exact: true })).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'u₂', exact: true })).toBeVisible();
    await expect(page.getByRole('slider', { name: 'θ', exact: true })).toBeHidden();
    expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(576);
  });
});
