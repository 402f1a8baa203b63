/** The ArcBall page: the projection of p₁, p₂ typed or dragged, the object dragged by pointer and by keyboard, the drift. */
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';

async function type(page: Page, name: string, text: string) {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(text);
  await field.press('Enter');
}
/** The default q in the URL: 30° about z. */
const DEFAULT_Q = '0,0,0.25881904510252074,0.9659258262890683'; // 30° about z, every digit
const urlParam = (page: Page, name: string) => new URL(page.url()).searchParams.get(name);

test.describe('arcball', () => {
  test('typed p₁ and p₂ are projected on the sphere or the hyperbola, with the rotation between; out of range is refused, the last kept', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('arcball/?lang=en');
    await type(page, 'p₁ (x, y)', '0.5, 0');
    await expect(
      page.getByText('p₁: d = 0.5000, on the sphere (d < 1/√2): q = (0.5000, 0.0000, 0.8660)'),
    ).toBeVisible();
    await type(page, 'p₂ (x, y)', '1, 0');
    await expect(
      page.getByText('p₂: d = 1.0000, on the hyperbola (d ≥ 1/√2): q = (1.0000, 0.0000, 0.5000)'),
    ).toBeVisible();
    // q̂₁ = (½, 0, √3/2) at 30° from the screen, q̂₂ = (2, 0, 1)/√5 at 26.57°: 33.43° about y
    await expect(page.getByText('R turns q̂₁ to q̂₂: 33.43° about n = (0.0000, 1.0000, 0.0000).')).toBeVisible();
    await expect(page).toHaveURL(/p1=0\.5,0&p2=1,0/);
    await type(page, 'p₂ (x, y)', '4, 0');
    await expect(page.getByText('Out of range: 4. Expected between −3 and 3.')).toBeVisible(); // the URL's range and message
    await expect(page).toHaveURL(/p2=1,0/);
    expect(consoleErrors).toEqual([]);
  });

  test('on the hyperbola q is longer than 1 (never shorter), ‖q‖ per point', async ({ page }) => {
    await page.goto('arcball/?lang=en');
    await expect(page.getByText(/^p₂: d = 0\.8276, on the hyperbola .* ‖q‖ = 1\.0247 > 1, normalized/)).toBeVisible();
    await expect(page.getByText(/^p₁: d = 0\.3606, on the sphere .* ‖q‖ = 1, normalized/)).toBeVisible();
    await expect(page.getByText(/q is longer than 1 there/)).toBeVisible();
    await expect(page.locator('main')).not.toContainText('shorter');
  });

  test('at 1/√2 d is shown with the digits that keep it on its side; p₁ = p₂: R the identity; in French, longer too', async ({
    page,
  }) => {
    // just past 1/√2 = 0.70710678…: 0.7071 would read as below it
    await page.goto('arcball/?lang=en&p1=0.7071067812,0&p2=0.7071067812,0');
    await expect(page.getByText(/^p₁: d = 0\.70711, on the hyperbola .* ‖q‖ = 1, normalized/)).toBeVisible();
    await expect(
      page.getByText('p₁ and p₂ project on the same direction (‖q̂₁ × q̂₂‖ ≤ 10⁻⁹): R is the identity.'),
    ).toBeVisible();
    await page.goto('arcball/?lang=fr');
    await expect(page.getByText(/‖q‖ = 1,0247 > 1/)).toBeVisible();
    await expect(page.getByText(/q y est plus long que 1/)).toBeVisible();
  });

  test('a pointer drag on the object turns it: q and the URL change; a drag outside the ball turns the view, not q', async ({
    page,
  }) => {
    await page.goto('arcball/?lang=en');
    const box = (await page.locator('.viewport canvas').boundingBox())!;
    const q0 = await page.getByRole('textbox', { name: 'Orientation q (x, y, z, w)' }).inputValue();
    // near the ball's centre (the origin, at the view's centre), a little below it: on the object, off the handles
    const x = box.x + box.width / 2,
      y = box.y + box.height / 2 + 30;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(x + 8 * i, y - 3 * i);
    await page.mouse.up();
    await expect(page.getByRole('textbox', { name: 'Orientation q (x, y, z, w)' })).not.toHaveValue(q0);
    await expect.poll(() => urlParam(page, 'q')).not.toBe(DEFAULT_Q);
    await page.waitForTimeout(400); // the URL follows the state within 150 ms
    const q1 = urlParam(page, 'q');
    // the top-right corner is far outside the ball: the view orbits and q stays
    await page.mouse.move(box.x + box.width - 20, box.y + 20);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width - 80, box.y + 40, { steps: 5 });
    await page.mouse.up();
    await page.waitForTimeout(300);
    expect(urlParam(page, 'q')).toBe(q1);
  });

  test('dragging the handle of p₂ moves p₂', async ({ page }) => {
    await page.goto('arcball/?lang=en');
    const tag = (await page.locator('.axis-label', { hasText: 'p₂' }).boundingBox())!;
    // the name is drawn just in front of its handle: go up from it until the handle offers itself
    let at: { x: number; y: number } | null = null;
    for (let dy = 0; dy <= 48 && !at; dy += 3) {
      await page.mouse.move(tag.x + tag.width / 2, tag.y + tag.height / 2 - dy);
      if ((await page.locator('.viewport').evaluate((el) => (el as HTMLElement).style.cursor)) === 'grab')
        at = { x: tag.x + tag.width / 2, y: tag.y + tag.height / 2 - dy };
    }
    expect(at).not.toBeNull();
    await page.mouse.down();
    await page.mouse.move(at!.x - 60, at!.y + 20, { steps: 6 });
    await page.mouse.up();
    await expect.poll(() => urlParam(page, 'p2')).not.toBe('0.75,0.35');
    expect(urlParam(page, 'p1')).toBe('-0.3,0.2');
    expect(urlParam(page, 'q')).toBe(DEFAULT_Q);
  });

  test('the keyboard trackball: a visible cursor that arrows move; pressed, they turn the object', async ({ page }) => {
    await page.goto('arcball/?lang=en');
    const pad = page.getByRole('button', { name: 'Keyboard trackball' });
    await pad.focus();
    await expect(page.getByText('Cursor at (0.00, 0.00), released')).toBeVisible();
    await page.keyboard.press('ArrowRight');
    await expect(page.getByText('Cursor at (0.05, 0.00), released')).toBeVisible();
    expect(urlParam(page, 'q')).toBe(DEFAULT_Q);
    await page.keyboard.press('Enter');
    await expect(page.getByText('Cursor at (0.05, 0.00), pressed: the arrows turn the object.')).toBeVisible();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowUp');
    await expect.poll(() => urlParam(page, 'q')).not.toBe(DEFAULT_Q);
    await expect(page.getByRole('textbox', { name: 'Orientation q (x, y, z, w)' })).not.toHaveValue(
      '0.0000, 0.0000, 0.2588, 0.9659',
    );
  });

  test('a closed gesture played to its end leaves the ArcBall turned and the spherical camera back', async ({
    page,
  }) => {
    await page.goto('arcball/?lang=en');
    await page.getByRole('combobox', { name: 'Gesture' }).selectOption('square');
    await page.getByRole('slider', { name: 't' }).fill('1');
    await expect(page).toHaveURL(/gesture=square&size=0\.5&t=1/);
    const table = page.getByRole('table', { name: 'The same gesture, three ways' });
    const arcball = table.getByRole('row', { name: /ArcBall/ });
    const spherical = table.getByRole('row', { name: /spherical/ });
    await expect(spherical.getByRole('cell').nth(1)).toHaveText('0.0000°');
    const left = Number((await arcball.getByRole('cell').nth(1).innerText()).replace('°', ''));
    expect(left).toBeGreaterThan(10);
    // a larger square drifts more
    await page.getByRole('slider', { name: 'Size' }).fill('0.8');
    await expect
      .poll(async () => Number((await arcball.getByRole('cell').nth(1).innerText()).replace('°', '')))
      .toBeGreaterThan(left);
  });

  test('mode=shoemake: arc and turn labels read a double; the drift table’s third row comes back; a mouse drag out and back, and the keyboard’s, return q; in French too', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('arcball/?lang=en&mode=shoemake');
    await expect(page.getByRole('combobox', { name: 'A drag turns the object' })).toHaveValue('shoemake');
    /** A label's angle and the unit of its last digit. */
    const degrees = async (selector: string, prefix: string) => {
      const text = (await page.locator(selector).innerText()).replace(',', '.');
      const m = new RegExp(`^${prefix} (\\d+)\\.?(\\d*)°$`).exec(text);
      expect(m, text).not.toBeNull();
      return { value: Number(`${m![1]}.${m![2]}`), decimals: m![2]!.length };
    };
    // Shoemake's turn reads twice the arc q̂₁ → q̂₂ (the arc shown with a digit more where it needs one)
    await expect(page.locator('.arcball-turn-label')).toBeVisible();
    const arc = await degrees('.arcball-arc-label', 'arc'),
      turn = await degrees('.arcball-turn-label', 'turn');
    expect(arc.value).toBeGreaterThan(1);
    expect((2 * arc.value).toFixed(turn.decimals)).toBe(turn.value.toFixed(turn.decimals));
    const said = await page.locator('.arcball-shoemake-note').innerText();
    const [, turnSaid, arcSaid] = /turns the object by ([\d.]+)° = 2 × ([\d.]+)°/.exec(said)!;
    expect((2 * Number(arcSaid)).toFixed(2)).toBe(turnSaid);
    expect(Math.abs(Number(arcSaid) - arc.value)).toBeLessThanOrEqual(0.5 * 10 ** -arc.decimals);
    const table = page.getByRole('table', { name: 'The same gesture, three ways' });
    await expect(
      table
        .getByRole('row', { name: /Shoemake \(1992\)/ })
        .getByRole('cell')
        .nth(1),
    ).toHaveText('0.0000°');
    await expect(page.getByText('with the cursor back at its start, the object is back exactly')).toBeVisible();

    const field = page.getByRole('textbox', { name: 'Orientation q (x, y, z, w)' });
    const q0 = await field.inputValue();
    const box = (await page.locator('.viewport canvas').boundingBox())!;
    const x = box.x + box.width / 2,
      y = box.y + box.height / 2 + 30; // on the object, off the handles
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 70, y - 20, { steps: 6 });
    await page.mouse.move(x + 40, y - 60, { steps: 6 });
    await expect(field).not.toHaveValue(q0);
    await page.mouse.move(x, y, { steps: 6 }); // back by another way: from the press, the way does not count
    await page.mouse.up();
    await expect(field).toHaveValue(q0);

    const pad = page.getByRole('button', { name: 'Keyboard trackball' });
    await pad.focus();
    await page.keyboard.press('Enter');
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowUp');
    await expect(field).not.toHaveValue(q0);
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowDown');
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowLeft');
    await expect(page.getByText('Cursor at (0.00, 0.00), pressed')).toBeVisible();
    await expect(field).toHaveValue(q0);
    // one range, one message for a typed cursor: the URL's ±3
    const p1Field = page.getByRole('textbox', { name: 'p₁ (x, y)' }),
      p2Field = page.getByRole('textbox', { name: 'p₂ (x, y)' });
    for (const typed of ['1e300, 0', '-999999, 0']) {
      await p1Field.fill(typed);
      await p1Field.press('Enter');
      await expect(page.getByText(/Expected between −3 and 3\./)).toBeVisible();
    }
    // p₁ = p₂: no arc, no axis, no turn said; p₁ at the centre is behind the object: a press there turns the object
    for (const f of [p1Field, p2Field]) {
      await f.fill('0, 0');
      await f.press('Enter');
    }
    await expect(page.locator('.arcball-shoemake-note')).toHaveText(
      /no arc, no axis; a drag from p₁ to p₂ does not turn/,
    );
    const q1 = await field.inputValue();
    await page.mouse.move(x, y - 30); // the centre of the view: the object, over p₁'s handle
    await page.mouse.down();
    await page.mouse.move(x + 50, y - 40, { steps: 4 });
    await page.mouse.up();
    await expect(field).not.toHaveValue(q1);
    await expect(p1Field).toHaveValue('0, 0'); // as typed: the press did not move p₁
    await expect.poll(() => urlParam(page, 'p1')).toBe('0,0');
    await expect.poll(() => urlParam(page, 'mode')).toBe('shoemake');

    await page.goto('arcball/?lang=fr&mode=shoemake');
    const tableau = page.getByRole('table', { name: 'Le même geste, de trois façons' });
    await expect(
      tableau
        .getByRole('row', { name: /Shoemake \(1992\)/ })
        .getByRole('cell')
        .nth(1),
    ).toHaveText('0,0000°');
    await expect(page.locator('.arcball-turn-label')).toHaveText(/^rotation \d+,\d°$/);
    await expect(page.getByRole('link', { name: 'ArcballControls' })).toHaveAttribute(
      'href',
      'https://threejs.org/docs/#examples/en/controls/ArcballControls',
    );
    expect(consoleErrors).toEqual([]);
  });

  test('a set-state naming only q keeps p₁, p₂ and the gesture', async ({ page }) => {
    await page.goto('arcball/?lang=en&p1=0.1,0.1&gesture=lrl');
    await page.evaluate(() => window.postMessage({ type: 'rotations:set-state', state: { q: [0, 1, 0, 0] } }, '*'));
    await expect(page).toHaveURL(/q=0,1,0,0/);
    expect([urlParam(page, 'p1'), urlParam(page, 'gesture')]).toEqual(['0.1,0.1', 'lrl']);
  });
});
