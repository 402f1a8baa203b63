/** Download figure: the PNG at the chosen size with its labels, insets and background; the formulas as TeX and SVG. */
import { test, expect, formulasTypeset } from './fixtures';
import { downloadPng, downloadText, figurePanel, openFigurePanel, pngSize, pngStats } from './figure-helpers';
import { DARK, darkPixelsTurnedLight } from './figure-helpers';
import { launchOptions } from '../../playwright.config';

const LOCK = 'euler/?lang=en&conv=XYZ&euler=0,90,0';

test('euler at the lock: transparent corners, white corners, the size asked, a file named after the state', async ({
  page,
}) => {
  await page.goto(LOCK);
  const transparent = await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'Transparent' });
  expect(transparent.name).toMatch(/^euler_conv-XYZ_euler-0,90,0_.*_1280x720_transparent\.png$/);
  expect(pngSize(transparent.png)).toEqual([1280, 720]);
  const clear = await pngStats(page, transparent.png);
  for (const corner of clear.corners) expect(corner[3]).toBe(0);
  expect(clear.variance).toBeGreaterThan(20);
  const white = await pngStats(page, (await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'White' })).png);
  for (const corner of white.corners) expect(corner).toEqual([255, 255, 255, 255]);
  const square = await downloadPng(page, { size: '1080 × 1080 (square)', background: 'White' });
  expect(pngSize(square.png)).toEqual([1080, 1080]);
  expect((await pngStats(page, square.png)).variance).toBeGreaterThan(20);
  await expect(
    page.getByRole('status').filter({ hasText: /^Downloaded euler_.*_1080x1080_white\.png$/ }),
  ).toBeVisible();
});

test('the labels are drawn into the image, where the view shows them', async ({ page }) => {
  await page.goto(LOCK);
  // the world's x label, in its colour: where it is on screen, mapped to the 16:9 image (the view's height is kept)
  const label = page.locator('.axis-label.x', { hasText: /^x$/ });
  const box = (await label.boundingBox())!;
  const view = (await page.locator('.viewport canvas').boundingBox())!;
  expect(view.width / view.height).toBeLessThanOrEqual(16 / 9);
  const color = await label.evaluate((el) => getComputedStyle(el).color.match(/\d+/g)!.map(Number));
  const { png } = await downloadPng(page, { size: '1920 × 1080 (16:9)', background: 'White' });
  const k = 1080 / view.height;
  const cx = 960 + (box.x + box.width / 2 - view.x - view.width / 2) * k;
  const cy = 540 + (box.y + box.height / 2 - view.y - view.height / 2) * k;
  const r = 14 * k;
  const stats = await pngStats(page, png, color, [
    [cx - r, cy - r, 2 * r, 2 * r],
    [0, 0, 2 * r, 2 * r],
  ]);
  expect(stats.matches[0]).toBeGreaterThan(20); // the letter's pixels
  expect(stats.matches[1]).toBe(0); // and not in an empty corner
});

test('for a dark slide: the black arrows and the labels turn light, the file named apart from the white and transparent ones', async ({
  page,
}) => {
  await page.goto('axis-angle/?lang=en');
  const label = page.locator('.axis-label', { hasText: /^n(?![×\w′])/ }).first();
  const ink = await label.evaluate((el) => getComputedStyle(el).color.match(/\d+/g)!.map(Number));
  expect(ink[0]! + ink[1]! + ink[2]!).toBeLessThan(200); // n and its arrow are black on screen
  const white = await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'White' });
  const clear = await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'Transparent' });
  const dark = await downloadPng(page, { size: '1280 × 720 (16:9)', background: DARK });
  expect(white.name).toMatch(/_1280x720_white\.png$/);
  expect(clear.name).toMatch(/_1280x720_transparent\.png$/);
  expect(dark.name).toMatch(/_1280x720_dark\.png$/);
  expect(dark.name.replace('_dark', '')).toBe(white.name.replace('_white', ''));
  // every black pixel of the white figure (the n arrow, the letters) is light in the dark one
  const turned = await darkPixelsTurnedLight(page, white.png, dark.png);
  expect(turned.dark).toBeGreaterThan(1000);
  expect(turned.light / turned.dark).toBeGreaterThan(0.95);
  const control = await darkPixelsTurnedLight(page, white.png, clear.png); // the check can fail: not so in the transparent one
  expect(control.light / control.dark).toBeLessThan(0.05);
  // the n label where the view shows it: dark letters in the white figure, light ones in the dark figure
  const box = (await label.boundingBox())!;
  const view = (await page.locator('.viewport canvas').boundingBox())!;
  const k = 720 / view.height;
  const [cx, cy] = [
    640 + (box.x + box.width / 2 - view.x - view.width / 2) * k,
    360 + (box.y + box.height / 2 - view.y - view.height / 2) * k,
  ];
  const around: [number, number, number, number] = [cx - 12 * k, cy - 12 * k, 24 * k, 24 * k];
  expect((await pngStats(page, white.png, ink, [around])).matches[0]).toBeGreaterThan(15);
  const lightInk = ink.map((c) => 255 - c);
  expect((await pngStats(page, dark.png, lightInk, [around])).matches[0]).toBeGreaterThan(15);
  expect((await pngStats(page, dark.png)).corners.every((c) => c[3] === 0)).toBe(true);
});

test('camera: the inset is composited where it is on screen, with its caption', async ({ page }) => {
  await page.goto('camera/?lang=en');
  const { png } = await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'Transparent' });
  expect(pngSize(png)).toEqual([1280, 720]);
  // the inset is drawn over its own opaque clear colour in the top-right corner: opaque there, transparent at the top-left
  const stats = await pngStats(
    page,
    png,
    [0xf7, 0xf8, 0xfa],
    [
      [1280 - 120, 100, 60, 60],
      [20, 100, 60, 60],
    ],
  );
  expect(stats.matches[0]).toBeGreaterThan(1000);
  expect(stats.matches[1]).toBe(0);
});

test('with the main formula beside the view: the formula typeset in the image', async ({ page }) => {
  await page.goto(LOCK);
  const { name, png } = await downloadPng(page, { size: '1920 × 1080 (16:9)', background: 'White', readout: true });
  expect(name).toMatch(/_1920x1080_white_formula\.png$/);
  expect(pngSize(png)).toEqual([1920, 1080]);
  // black ink in the right-hand panel (the formula), none in the view's empty top-left corner
  const stats = await pngStats(
    page,
    png,
    [0x1b, 0x1d, 0x21],
    [
      [1250, 200, 650, 700],
      [0, 0, 200, 200],
    ],
  );
  expect(stats.matches[0]).toBeGreaterThan(2000);
  expect(stats.matches[1]).toBe(0);
});

test('the TeX download holds every formula shown, the main one first, each named', async ({ page }) => {
  await page.goto(LOCK);
  await formulasTypeset(page);
  const main = await page.locator('.formula:visible annotation[encoding="application/x-tex"]').first().textContent();
  const { name, text } = await downloadText(page, /Download TeX/);
  expect(name).toMatch(/^euler_conv-XYZ_euler-0,90,0_.*formulas\.tex$/);
  expect(text).toContain(`\\[ ${main!.trim()} \\]`);
  expect(text).toContain('% The lecture’s example, in your convention');
  expect(text.split('\n')[0]).toBe('% Euler angles & gimbal lock — Rotations in 3D — an interactive companion');
});

// every formula of these pages typesets in MathJax too (pmatrix, aligned, \operatorname, \mathbf, \textcolor, \mathsf…)
for (const path of [
  'euler/?conv=XYZ&euler=0,90,0',
  'camera/',
  'normals/',
  'axis-angle/',
  'quaternions/',
  'transforms/?mode=inverse',
]) {
  test(`${path}: every formula shown downloads as an SVG of paths`, async ({ page }) => {
    test.setTimeout(60_000);
    await page.goto(`${path}${path.includes('?') ? '&' : '?'}lang=en`);
    await formulasTypeset(page);
    await openFigurePanel(page);
    const select = figurePanel(page).getByRole('combobox', { name: 'Formula', exact: true });
    // the list is made when the panel opens and when it is focused: on a busy machine a formula may be typeset just after
    await expect(async () => {
      await select.focus();
      expect(await select.locator('option').count()).toBeGreaterThan(0);
    }).toPass();
    const options = await select.locator('option').allTextContents();
    await expect(select).toHaveValue('0'); // the first formula is shown as chosen, not a blank select
    for (let i = 0; i < options.length; i++) {
      await figurePanel(page).getByRole('combobox', { name: 'Formula', exact: true }).selectOption({ index: i });
      const { name, text } = await downloadText(page, 'Download SVG');
      expect(name).toMatch(new RegExp(`_formula-${i + 1}\\.svg$`));
      expect(text).toMatch(/^<\?xml[^>]*>\n<svg [^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
      expect(text).toContain('<path');
      expect(text, options[i]).not.toMatch(/merror|data-mjx-error/);
    }
  });
}

test('the panel is in the footer, labelled and keyboard-usable; not in an embed', async ({ page }) => {
  await page.goto(LOCK);
  const summary = page.getByText('Download figure', { exact: true });
  await summary.focus();
  await page.keyboard.press('Enter');
  await expect(page.getByRole('group', { name: 'The 3D view as a picture (PNG), for a slide' })).toBeVisible();
  await expect(figurePanel(page).getByRole('combobox', { name: 'Size' })).toBeVisible();
  await expect(page.getByRole('checkbox', { name: 'With the main formula beside the view' })).toBeVisible();
  await page.goto(`${LOCK}&embed=1`);
  await expect(page.getByText('Download figure')).toHaveCount(0);
  await page.goto('exercises/?lang=en');
  await openFigurePanel(page);
  await expect(page.getByRole('group', { name: 'The 3D view as a picture (PNG), for a slide' })).toBeHidden();
});

test('without WebGL the panel says so where the PNG button is; the formulas still download', async ({
  playwright,
  baseURL,
}) => {
  const browser = await playwright.chromium.launch(launchOptions(['--disable-webgl', '--disable-3d-apis']));
  try {
    const page = await browser.newPage({ baseURL });
    await page.goto(LOCK);
    await openFigurePanel(page);
    await expect(figurePanel(page).getByRole('button', { name: 'Download PNG' })).toBeDisabled();
    await expect(page.locator('.figure-status')).toContainText('WebGL is not available');
    const { text } = await downloadText(page, /Download TeX/);
    expect(text).toContain('\\[ ');
  } finally {
    await browser.close();
  }
});
