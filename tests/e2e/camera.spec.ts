/** The camera page: look-at typed, refused inputs, the spherical camera dragged and stuck, the pole. */
import type { Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { test, expect, formulasTypeset } from './fixtures';

async function type(page: Page, name: string, text: string) {
  const field = page.getByRole('textbox', { name, exact: true });
  await field.fill(text);
  await field.press('Enter');
}
/** The small view's pixels only (its frame and the labels hidden). */
async function insetShot(page: Page): Promise<Buffer> {
  const frame = (await page.locator('.inset-frame').boundingBox())!;
  return page.screenshot({
    clip: { x: frame.x + 3, y: frame.y + 20, width: frame.width - 6, height: frame.height - 23 },
    style: '.viewport > :not(canvas) { visibility: hidden !important; }',
  });
}
const viewText = async (page: Page) => {
  await formulasTypeset(page);
  return page.getByRole('region', { name: 'Cam and View = Cam⁻¹' }).locator('.formula').nth(1).innerText();
};

test.describe('camera', () => {
  test('typing eye and target moves the small view’s picture, View and p’s view coordinates; the URL says look-at', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en');
    await formulasTypeset(page);
    const picture = await insetShot(page);
    const view = await viewText(page);
    await type(page, 'Eye', '0, 0, 5');
    await expect(page).toHaveURL(/mode=lookat&eye=0,0,5&target=0,0,0&up=0,1,0/);
    await expect(page.getByText('View · p = (0.9000, 0.9000, −4.4500)')).toBeVisible();
    await expect.poll(async () => (await insetShot(page)).equals(picture)).toBe(false);
    expect(await viewText(page)).not.toBe(view);
    await expect(page.getByRole('combobox', { name: 'The camera is set by' })).toHaveValue('lookat');
    // the sliders show that camera: θ = 0, φ = 90°, radius 5
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue('0.00');
    await expect(page.getByRole('textbox', { name: 'φ (°)' })).toHaveValue('90.00');
    await type(page, 'Target', '0, 0, 1');
    await expect(page.getByText('View · p = (0.9000, 0.9000, −4.4500)')).toBeVisible();
    await expect(page).toHaveURL(/target=0,0,1&/);
    await expect(page.getByText(/^Cam · View = I: largest difference from I/)).toBeVisible();
  });

  test('eye = target, up along the view direction, zero up: camera.lookAt’s message at the field, the last camera kept', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('camera/?lang=en&eye=0,0,5');
    await formulasTypeset(page);
    const view = await viewText(page);
    const picture = await insetShot(page);
    await type(page, 'Eye', '0, 0, 0');
    const eyeField = page.getByRole('textbox', { name: 'Eye', exact: true });
    await expect(eyeField).toHaveAttribute('aria-invalid', 'true');
    await expect(
      page.getByText(
        'The eye is the target: the camera has no direction to look in. The last camera is kept. The page’s own camera.lookAt (src/math, not three.js’s) says: “The camera cannot look at its own position: eye and target must differ.” Where the page refuses, the libraries do not: three.js never throws',
      ),
    ).toContainText('gl-matrix returns the identity: eye and center are within its EPSILON. glm divides by zero');
    await type(page, 'Up', '0, 0, 2');
    await expect(
      page.getByText(
        /^up is along the view direction: .*“The up vector \(0, 0, 2\) is parallel to the view direction: choose an up that is not\.” .*gl-matrix returns View with zero right and up rows/,
      ),
    ).toBeVisible();
    await type(page, 'Up', '0, 0, 0');
    await expect(
      page.getByText(
        /^up = 0 gives no up direction\. .*“The up vector \(0, 0, 0\) is zero: it gives no direction up\.”/,
      ),
    ).toBeVisible();
    expect(await viewText(page)).toBe(view);
    expect((await insetShot(page)).equals(picture)).toBe(true);
    await expect(page).toHaveURL(/eye=0,0,5&/);
    // French: the reason in French, the math module's words quoted
    await page.goto('camera/?lang=fr&eye=0,0,5');
    await type(page, 'Œil (eye)', '0 ; 0 ; 0');
    await expect(
      page.getByText(
        /^L’œil est confondu avec la cible : .* camera\.lookAt de la page \(src\/math, pas celui de three\.js\) répond : « The camera cannot look at its own position/,
      ),
    ).toBeVisible();
    // a refused camera in the URL: a notice, and a working page
    await page.goto('camera/?lang=en&eye=1,1,1&target=1,1,1');
    await expect(page.locator('.notice')).toContainText(
      'Ignored URL parameter “eye”: the camera does not exist: The camera cannot look at its own position',
    );
    expect(consoleErrors).toEqual([]);
  });

  test('dragging the small view orbits the camera: θ and φ change, the URL follows; outside it the world view turns', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en');
    const frame = (await page.locator('.inset-frame').boundingBox())!;
    const from = { x: frame.x + frame.width / 2, y: frame.y + frame.height / 2 };
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(from.x + 8 * i, from.y + 4 * i);
    await page.mouse.up();
    const theta = Number(await page.getByRole('textbox', { name: 'θ (°)' }).inputValue());
    const phi = Number(await page.getByRole('textbox', { name: 'φ (°)' }).inputValue());
    expect(theta).toBeLessThan(-35); // dragged right: the camera goes left (θ decreases), as the world view's own orbit
    expect(phi).toBeLessThan(70);
    await expect.poll(() => Number(new URL(page.url()).searchParams.get('theta'))).toBeCloseTo(theta, 2);
    expect(Number(new URL(page.url()).searchParams.get('phi'))).toBeCloseTo(phi, 2);
    // a drag elsewhere on the canvas turns the world view, not the camera
    const box = (await page.locator('.viewport canvas').boundingBox())!;
    await page.mouse.move(box.x + 40, box.y + box.height - 60);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(box.x + 40 + 10 * i, box.y + box.height - 60);
    await page.mouse.up();
    await expect(page.getByRole('textbox', { name: 'θ (°)' })).toHaveValue(theta.toFixed(2));
  });

  test('the spherical camera is stuck: the house tipped from its front; the roll sets it upright; at the pole lookAt refuses', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en');
    await page.getByRole('button', { name: 'Its front, spherical' }).click();
    await expect(page.getByText('The house’s up on screen: −35.00° from the picture’s up.')).toBeVisible();
    await expect(page.getByText(/^The spherical camera cannot cancel it from here/)).toBeVisible();
    await expect(page).toHaveURL(/mode=spherical&theta=(30|29\.99999999999999\d)&phi=90&/); // θ computed from the look-at eye, every digit
    // θ, φ moved near the front: still tipped
    await page.getByRole('slider', { name: 'φ' }).fill('70');
    await expect(page.getByText(/^The house’s up on screen: −\d\d\.\d\d°/)).toBeVisible();
    await page.getByRole('button', { name: 'Its front + roll' }).click();
    await expect(page.getByText('The house stands upright in the picture.')).toBeVisible();
    await expect(page).toHaveURL(/mode=roll&theta=30&phi=90&roll=35&/);
    await expect(page.getByRole('combobox', { name: 'The camera is set by' })).toHaveValue('roll');
    await page.getByRole('button', { name: 'φ = 0 (the pole)' }).click();
    await expect(
      page.getByRole('status').filter({
        hasText: 'φ = 0.00°: the eye is on the vertical through the target, and up y is along the view direction',
      }),
    ).toContainText(
      'The page’s own camera.lookAt(eye, target, y) (src/math) refuses y here: “The up vector (0, 1, 0) is parallel to the view direction: choose an up that is not.”',
    );
    // at the pole θ is the roll: the page names the θ that sets the house upright, and does not say it cannot
    await expect(page.getByText('Here θ is the roll: θ = 120.00° sets the house upright.')).toBeVisible();
    await expect(page.getByText(/cannot cancel it/)).toHaveCount(0);
    // at the pole θ spins the picture, the eye stays
    const eye = await page.getByRole('textbox', { name: 'Eye', exact: true }).inputValue();
    const picture = await insetShot(page);
    await page.getByRole('slider', { name: 'θ' }).fill('80');
    await expect.poll(async () => (await insetShot(page)).equals(picture)).toBe(false);
    await expect(page.getByRole('textbox', { name: 'Eye', exact: true })).toHaveValue(eye);
  });

  test('at the pole θ = 120° sets the house upright, from the same eye; φ = 180° too; in radians every angle of the prose is in radians', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en&theta=120&phi=0');
    await expect(page.getByText('The house stands upright in the picture.')).toBeVisible();
    await expect(page.getByText('Here θ is the roll: θ = 120.00° sets the house upright.')).toBeVisible();
    await page.goto('camera/?lang=en&theta=0&phi=180');
    await expect(page.getByText('Here θ is the roll: θ = −60.00° sets the house upright.')).toBeVisible();
    await expect(
      page.getByRole('status').filter({ hasText: 'the limit as φ tends to 180.00° at this θ' }),
    ).toBeVisible();
    await page.goto('camera/?lang=en&units=rad&theta=-30&phi=0');
    await expect(page.getByText(/φ is its angle from \+y \(1\.57 rad on the horizon\)/)).toBeVisible();
    await expect(page.getByText(/tipped 0\.61 rad about its own front axis/)).toBeVisible();
    await expect(page.getByText('Here θ is the roll: θ = 2.0944 rad sets the house upright.')).toBeVisible();
    await expect(page.locator('main')).not.toContainText(/\d\s*°/);
  });

  test('a look-at camera far away switched to the spherical camera keeps its distance (no silent clamp to 8); eye = target in a link keeps up', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en&mode=lookat&eye=1000,2,3&target=0,0,0&up=0,1,0');
    const view = await viewText(page);
    await page.getByRole('combobox', { name: 'The camera is set by' }).selectOption('spherical');
    await expect(page.getByRole('textbox', { name: 'Radius, value' })).toHaveValue('1000.01');
    await expect(page).toHaveURL(/radius=1000\.006/);
    expect(await viewText(page)).toBe(view);
    await page.goto('camera/?lang=en&mode=lookat&eye=1,1,1&target=1,1,1&up=0,0,1');
    await expect(page.locator('.notice')).toContainText('Ignored URL parameter “eye”');
    await expect(page.locator('.notice')).not.toContainText('“up”');
    await expect(page.getByRole('textbox', { name: 'Up', exact: true })).toHaveValue('0.0000, 0.0000, 1.0000');
  });

  test('choosing the spherical camera from a rolled one says the roll it drops, until the next change', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en&mode=roll&roll=35');
    await page.getByRole('combobox', { name: 'The camera is set by' }).selectOption('spherical');
    const note = page.getByText('The spherical camera has no roll: the camera’s roll of 35.00° is dropped');
    await expect(note).toBeVisible();
    await page.getByRole('slider', { name: 'θ' }).fill('10');
    await expect(note).toHaveCount(0);
  });

  test('the four identities and p in view coordinates, in French with decimal commas', async ({ page }) => {
    await page.goto('camera/?lang=fr&eye=0,0,5&p=1,2,3');
    await expect(page.getByText('View · p = (1,0000 ; 2,0000 ; −2,0000)', { exact: false })).toBeVisible();
    await expect(page.getByText('Cam · (View · p) = (1,0000 ; 2,0000 ; 3,0000) : on retrouve p.')).toBeVisible();
    await expect(page.getByText(/^Plus grand écart des huit : /)).toBeVisible();
    await expect(page.getByRole('list', { name: 'Légende des vues 3D' })).toContainText(
      'back (0,0000 ; 0,0000 ; 1,0000)',
    );
  });

  test('lookAt in three.js, gl-matrix and glm: the typed eye, target and up in the three snippets, what each returns; in French; none at the pole', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en&mode=lookat&eye=1,2,3&target=0,0.5,0&up=1,1,0');
    const card = page.getByRole('region', { name: 'lookAt in three.js, gl-matrix and glm' });
    const code = (label: string) => card.getByRole('figure').filter({ has: page.getByText(label, { exact: true }) });
    await expect(code('three.js').locator('pre')).toContainText(
      'camera.position.set(1, 2, 3);\ncamera.up.set(1, 1, 0);\ncamera.lookAt(0, 0.5, 0);',
    );
    await expect(code('gl-matrix').locator('pre')).toContainText(
      'const eye = [1, 2, 3];\nconst center = [0, 0.5, 0];\nconst up = [1, 1, 0];\nconst out = mat4.create();\nmat4.lookAt(out, eye, center, up);',
    );
    await expect(code('glm (C++)').locator('pre')).toContainText('glm::vec3(1, 2, 3),\n  glm::vec3(0, 0.5, 0),');
    await expect(card.getByText('camera.matrixWorld is the page’s Cam (largest difference 0).')).toBeVisible();
    await expect(card.getByText('camera.matrixWorldInverse is the page’s View (largest difference 0).')).toBeVisible();
    await expect(card.getByText(/^rotation is Cam’s rotation only/)).toBeVisible();
    await expect(card.getByText(/^out is the page’s View/)).toBeVisible();
    await expect(card.getByText(/^m is the page’s View/)).toBeVisible();
    // gl-matrix's out, column by column: its last line the translation −Oᵀ eye, as the matrices card's View has it
    await expect(card.getByLabel(/^out, as stored/)).toContainText('0.351, -0.284, -3.714,  1.000]');
    await type(page, 'Eye', '2, 0, 4');
    await expect(code('gl-matrix').locator('pre')).toContainText('const eye = [2, 0, 4];');
    await page.goto('camera/?lang=fr&mode=lookat&eye=1,2,3&target=0,0.5,0&up=1,1,0');
    const carte = page.getByRole('region', { name: 'lookAt dans three.js, gl-matrix et glm' });
    await expect(carte.locator('pre').first()).toContainText('camera.position.set(1, 2, 3);'); // code stays code
    await expect(carte.getByText('camera.matrixWorld est la Cam de la page (plus grand écart 0).')).toBeVisible();
    await expect(carte.getByText(/^out est la View de la page \(plus grand écart 1,0 × 10/)).toBeVisible();
    await page.goto('camera/?lang=en&phi=0');
    const pole = page.getByRole('region', { name: 'lookAt in three.js, gl-matrix and glm' });
    await expect(pole.locator('.warning')).toContainText('camera.lookAt(eye, target, y) (src/math) refuses y here');
    await expect(pole.locator('pre').first()).toBeHidden();
    // not only hidden: what each library does there instead (φ = 0: up × back is exactly 0)
    await expect(pole.getByText(/^Where the page refuses, the libraries do not: three\.js never throws/)).toContainText(
      'gl-matrix returns View with zero right and up rows: up × back = 0, and it sets a vector of length 0 to 0. glm divides by zero',
    );
  });

  test('the yaw/pitch camera (issue 26): yaw −90°, pitch 0 looks along −z; the sliders by keyboard; pitch 95 held at 89°, said, kept as typed', async ({
    page,
  }) => {
    await page.goto('camera/?lang=en&mode=yawpitch&yaw=-90&pitch=0');
    const legend = page.getByRole('list', { name: 'Legend of the 3D views' });
    await expect(legend).toContainText('back (0.0000, 0.0000, 1.0000)');
    await expect(page.getByRole('combobox', { name: 'The camera is set by' })).toHaveValue('yawpitch');
    await expect(
      page.getByText('This camera looks along front = (0.0000, 0.0000, −1.0000): yaw −90.00°, pitch 0.00°.'),
    ).toContainText('the spherical camera has θ = 0.00°, φ = 90.00°');
    // the keyboard: the arrows step the sliders, End goes to the limit, which says why
    const pitch = page.getByRole('slider', { name: 'Pitch' });
    await pitch.focus();
    await pitch.press('ArrowUp');
    await expect(page).toHaveURL(/mode=yawpitch&eye=3\.2,2\.4,4\.2&yaw=-90&pitch=0\.1&/);
    await page.getByRole('slider', { name: 'Yaw' }).press('ArrowRight');
    await expect(page).toHaveURL(/yaw=-89\.9&/);
    const why = page.getByText(/^Why 89°: at ±90° front would be along up = y/);
    await expect(why).toHaveCount(0);
    await pitch.press('End');
    await expect(page).toHaveURL(/pitch=89&/);
    await expect(why).toContainText('|up × back| = cos(pitch) = 0.0175');
    const view = await viewText(page);
    // 95 typed: held at 89° and said at the field, which keeps 95; the URL keeps it too
    const field = page.getByRole('textbox', { name: 'Pitch (°)' });
    await field.fill('95');
    await field.press('Enter');
    await expect(page.getByText('Pitch 95.00° is beyond the limit: the camera is held at 89°.')).toBeVisible();
    await expect(page).toHaveURL(/pitch=95&/);
    await expect(field).toHaveValue('95.00');
    expect(await viewText(page)).toBe(view);
    // a link says it too; switching to the spherical camera keeps the picture
    await page.goto('camera/?lang=en&mode=yawpitch&yaw=-89.9&pitch=95');
    await expect(page.getByText('Pitch 95.00° is beyond the limit: the camera is held at 89°.')).toBeVisible();
    await expect(page.getByRole('textbox', { name: 'Pitch (°)' })).toHaveValue('95.00');
    expect(await viewText(page)).toBe(view);
    const axe = await new AxeBuilder({ page }).analyze(); // the held pitch's warning and the limit's why shown
    expect(axe.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual(
      [],
    );
    // the spherical camera can look along +y: it takes the pitch as given within ±90°, which the card says first
    const card = page.getByRole('region', { name: 'The yaw/pitch camera and the spherical one' });
    await expect(card).toContainText(
      'Pitch 95.00° is held at 89° here; the spherical camera can look along ±y: switched to it, it takes pitch 90.00°, θ = −0.10°, φ = 180.00°.',
    );
    const mode = page.getByRole('combobox', { name: 'The camera is set by' });
    await mode.selectOption('spherical');
    await expect(page).toHaveURL(/mode=spherical&theta=-0\.1&phi=180&radius=4&target=3\.2,6\.4,4\.2&/);
    // at the pole: the yaw is θ's limit (−90° − θ), the pitch beyond the limit, said; the round trip gives it back
    await expect(card).toContainText('yaw −89.90°, pitch 90.00°');
    await expect(card).toContainText('It looks along ±y, where front has no yaw of its own');
    await expect(card).toContainText('Pitch 90.00° is beyond the yaw/pitch camera’s ±89°');
    // from (3.2, 2.4, 4.2) looking straight up, the small view is blank: said, with the house in sight it is not
    const blank = page.getByText(/^Nothing of the scene is in sight: the house, the axes and p/);
    await expect(blank).toBeVisible();
    await mode.selectOption('yawpitch');
    await expect(page).toHaveURL(/mode=yawpitch&eye=3\.2,2\.4,4\.2&yaw=-89\.9&pitch=90&radius=4&/);
    await expect(page.getByText('Pitch 90.00° is beyond the limit: the camera is held at 89°.')).toBeVisible();
    await mode.selectOption('spherical');
    await expect(page).toHaveURL(/mode=spherical&theta=-0\.1&phi=180&radius=4&target=3\.2,6\.4,4\.2&/);
    await page.getByRole('button', { name: 'Its front, spherical' }).click();
    await expect(blank).toHaveCount(0);
  });
});
