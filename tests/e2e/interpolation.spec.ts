/** The interpolation page: four methods at one t, the shortest-path check, the presets, the plots. */
import type { Page } from '@playwright/test';
import AxeBuilder from '@axe-core/playwright';
import { test, expect, formulasTypeset, readerScrolled, distinctColors } from './fixtures';
import { downloadText } from './figure-helpers';

/** The 3D view's pixels in each quarter (matrix lerp top left, Euler top right, LERP bottom left, SLERP bottom right), labels hidden. */
async function quarters(page: Page): Promise<string[]> {
  const png = await page
    .locator('.viewport canvas')
    .screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
  return page.evaluate(
    async (bytes) => {
      const bitmap = await createImageBitmap(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
      const g = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
      g.drawImage(bitmap, 0, 0);
      const w = Math.floor(bitmap.width / 2),
        h = Math.floor(bitmap.height / 2);
      return [
        [0, 0],
        [w, 0],
        [0, h],
        [w, h],
      ].map(([x, y]) => {
        const data = g.getImageData(x!, y!, w, h).data;
        let hash = 0;
        for (let i = 0; i < data.length; i += 4)
          hash = (hash * 31 + data[i]! + 7 * data[i + 1]! + 13 * data[i + 2]!) % 1_000_000_007;
        return String(hash);
      });
    },
    [...png],
  );
}

const row = (page: Page, name: string) =>
  page.locator('table.interp-methods tbody tr').filter({ has: page.getByRole('rowheader', { name, exact: true }) });

test.describe('interpolation', () => {
  test('the t slider moves all four bodies and markers, and every method’s numbers', async ({ page }) => {
    await page.goto('interpolation/?lang=en&t=0.2');
    await expect(page.getByRole('textbox', { name: 't, value' })).toHaveValue('0.20');
    const before = await quarters(page);
    const cells = async () =>
      Promise.all(
        ['Matrix lerp', 'Euler lerp', 'LERP', 'SLERP'].map((m) => row(page, m).locator('td').first().innerText()),
      );
    const numbers = await cells();
    await page.getByRole('slider', { name: 't' }).fill('0.8');
    await expect(page).toHaveURL(/t=0\.8(&|$)/);
    await expect.poll(async () => (await quarters(page)).filter((q, i) => q !== before[i]).length).toBe(4);
    const after = await cells();
    after.forEach((x, i) => expect(x).not.toBe(numbers[i]));
    // SLERP turns at a constant speed: the angle from R1 at t = 0.8 is 0.8 θ, θ = 117.9° between these ends
    await expect(row(page, 'SLERP').locator('td').first()).toHaveText('94.3°');
    // a screen reader's virtual cursor and a print do not scroll: the formulas and plots below come all the same
    await test.step('without a scroll, every formula is typeset and every plot drawn', async () => {
      expect(await page.evaluate(() => window.scrollY)).toBe(0);
      await expect(page.locator('.formula[data-pending]')).toHaveCount(0);
      await expect(page.locator('.formula:not(:has(.katex))')).toHaveCount(0);
      await expect(page.locator('.plot-host:not(:has(canvas))')).toHaveCount(0);
      expect(await page.locator('.plot-host canvas').count()).toBeGreaterThan(0);
    });
  });

  test('the plots follow t: a cursor line, the legend’s values at t in the page’s language; hover reads any t, leaving comes back', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=fr&t=0.25');
    const plot = page.getByRole('figure', { name: /Vitesse angulaire/ });
    await plot.scrollIntoViewIfNeeded();
    const legend = plot.locator('.u-legend');
    await expect(legend).toContainText('0,25'); // t in French, the values beside it
    const slerp = legend.locator('tr', { hasText: 'SLERP' }).locator('.u-value');
    await expect(slerp).toHaveText('117,9'); // SLERP: θ per unit of t at every t, θ = 117,9° between these ends
    const cursor = plot.locator('.plot-cursor');
    const x = async () => (await cursor.boundingBox())!.x;
    const at25 = await x();
    await page.getByRole('slider', { name: 't' }).fill('0.75');
    await expect(legend).toContainText('0,75');
    await expect.poll(x).toBeGreaterThan(at25 + 50);
    const over = (await plot.locator('.u-over').boundingBox())!;
    await page.mouse.move(over.x + 2, over.y + over.height / 2);
    await expect(legend).toContainText('0,00'); // the pointer's t, at the left end
    await page.mouse.move(over.x + over.width / 2, over.y - 80);
    await expect(legend).toContainText('0,75'); // back to the page's t
  });

  test('the shortest-path check changes the SLERP path when q1 · q2 < 0, and nothing otherwise', async ({ page }) => {
    await page.goto('interpolation/?lang=en&from=179,30,20&to=-179,30,20');
    await formulasTypeset(page); // the page's layout settled: the check box does not move under the click
    const check = page.getByRole('checkbox', { name: 'Shortest path (if q1 · q2 < 0, use −q2)' });
    await expect(check).toBeChecked();
    await expect(page.getByText('q1 · q2 < 0: the two ways round from R1 to R2')).toBeVisible();
    await expect(row(page, 'SLERP').locator('td').nth(2)).toHaveText('2.0°');
    await expect(row(page, 'Euler lerp').locator('td').nth(2)).toHaveText('358.0°');
    const short = await quarters(page);
    await check.uncheck();
    await expect(page).toHaveURL(/shortest=0/);
    await expect(row(page, 'SLERP').locator('td').nth(2)).toHaveText('358.0°');
    await expect(page.getByText('Not checked: LERP and SLERP go the long way')).toBeVisible();
    await expect.poll(async () => (await quarters(page))[3]).not.toBe(short[3]);
    // the Euler lerp and the matrix lerp do not use quaternions: their turns stay as they were
    await expect(row(page, 'Euler lerp').locator('td').nth(2)).toHaveText('358.0°');
    await expect(row(page, 'Matrix lerp').locator('td').nth(2)).toHaveText('2.0°');

    await page.goto('interpolation/?lang=en&from=0,0,0&to=100,30,40');
    await expect(page.getByText('q1 · q2 ≥ 0: q1 → q2 is already the short way')).toBeVisible();
    const positive = await quarters(page);
    await check.uncheck();
    await expect(page).toHaveURL(/shortest=0/);
    expect(await quarters(page)).toEqual(positive);
  });

  test('a preset: nearly opposite quaternions, the long way, spike LERP’s speed at t = ½', async ({ page }) => {
    await page.goto('interpolation/?lang=en&t=0.3');
    await page.getByRole('button', { name: 'Nearly opposite quaternions' }).click();
    await expect(page).toHaveURL(/conv=XYZ&from=179,30,20&to=-179,30,20&t=0\.5&shortest=0/);
    await expect(page.getByRole('textbox', { name: 'α (°)' })).toHaveValue('179.00');
    await expect(page.getByRole('checkbox', { name: /Shortest path/ })).not.toBeChecked();
    const speed = async (m: string) =>
      Number((await row(page, m).locator('td').nth(1).innerText()).replace(/[^\d.]/g, ''));
    expect(await speed('LERP')).toBeGreaterThan(50 * (await speed('SLERP')));
    expect(await speed('SLERP')).toBeCloseTo(358, 0);
    // the plot of the angular speeds is drawn, its legend naming each method
    const plot = page.getByRole('figure', { name: /Angular speed/ });
    await plot.scrollIntoViewIfNeeded();
    await expect(plot.locator('canvas')).toBeVisible();
    await expect(plot.locator('.u-legend')).toContainText('LERP');
    await expect(plot.locator('.u-legend')).toContainText('Matrix lerp');
  });

  test('the matrix lerp between a 180° pair goes flat at t = ½: det 0, its angle undefined, said in words', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&from=0,0,0&to=180,0,0&t=0.5');
    await expect(page.getByText('Matrix lerp: det M = 0.000, max |MᵀM − I| = 1.00: not a rotation')).toBeVisible();
    await expect(row(page, 'Matrix lerp').locator('td').first()).toHaveText('undefined');
    await expect(row(page, 'SLERP').locator('td').first()).toHaveText('90.0°');
    // at the ends the matrix lerp is R1 or R2: a rotation, said so (the review found "not a rotation" there)
    await page.getByRole('slider', { name: 't' }).fill('0');
    await expect(
      page.getByText(
        /^Matrix lerp: det M = 1\.000, max \|MᵀM − I\| = (0|\d\.\d\d × 10⁻¹[56]): a rotation here, as at the ends/,
      ),
    ).toBeVisible();
  });

  test('SLERP’s formula shows Ω and its weights; R1 exp(t log(R1ᵀR2)) is SLERP to rounding', async ({ page }) => {
    await page.goto('interpolation/?lang=fr&t=0.25');
    await readerScrolled(page); // its formulas lie below the first screen
    await expect(page.locator('.formula .katex').first()).toBeVisible();
    await expect(
      page.getByText(/Son plus grand écart à la matrice de SLERP pour ce t : .* × 10⁻¹[⁵⁶⁷]\. C’est SLERP\./),
    ).toBeVisible();
  });

  test('a typed end that is not 3 numbers is refused where it was typed, the last state kept', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('interpolation/?lang=en');
    const field = page.getByRole('textbox', { name: 'End R2 (α, β, γ) (°)' });
    await field.fill('10, 20');
    await field.press('Enter');
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await expect(page).toHaveURL(/to=100,30,40/);
    await field.fill('370, 20, 30');
    await field.press('Enter');
    await expect(page).toHaveURL(/to=370,20,30/); // kept as typed, the canonical form beside
    await expect(
      page.getByText(
        'R2 = (370.0°, 20.0°, 30.0°): the angles as typed. Within the sliders’ ranges the same orientation is (10.0°, 20.0°, 30.0°)',
      ),
    ).toBeVisible();
    expect(consoleErrors).toEqual([]);
  });

  test('Euler angles are kept as typed: the URL keeps to=-170,95,60 after load and after another field is edited (issue 21, item 1)', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&conv=ZYX&from=10,80,-30&to=-170,95,60');
    const field = page.getByRole('textbox', { name: 'End R2 (α, β, γ) (°)' });
    await expect(field).toHaveValue('-170.0, 95.0, 60.0');
    await expect(page).toHaveURL(/from=10,80,-30&to=-170,95,60&/);
    await expect(
      page.getByText(
        /^R2 = \(−170\.0°, 95\.0°, 60\.0°\): the angles as typed\. Within the sliders’ ranges the same orientation is \(10\.0°, 85\.0°, −120\.0°\)/,
      ),
    ).toBeVisible();
    const alpha = page.getByRole('textbox', { name: 'α (°)' });
    await alpha.fill('400');
    await alpha.press('Enter');
    await expect(page).toHaveURL(/from=400,80,-30&to=-170,95,60&/);
    await expect(alpha).toHaveValue('400.00');
    await expect(page.getByRole('slider', { name: 'α' })).toHaveValue('180'); // the thumb stops at its end
    await page.getByRole('slider', { name: 't' }).fill('0.3');
    await expect(page).toHaveURL(/from=400,80,-30&to=-170,95,60&t=0\.3/);
    await expect(field).toHaveValue('-170.0, 95.0, 60.0');
  });

  test('the typed angles give q2 its sign: to = (0, 0, 250) unchecked goes the long way, 250° (issue 21, item 1)', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&conv=ZYX&from=0,0,0&to=0,0,250&shortest=0');
    await expect(
      page.getByText('Not checked: LERP and SLERP go the long way, q1 → q2, a turn of 250.0°.'),
    ).toBeVisible();
    await expect(row(page, 'SLERP').locator('td').nth(2)).toHaveText('250.0°');
    await expect(row(page, 'Euler lerp').locator('td').nth(2)).toHaveText('250.0°');
    await page.getByRole('checkbox', { name: /Shortest path/ }).check();
    await expect(row(page, 'SLERP').locator('td').nth(2)).toHaveText('110.0°');
  });

  test('the matrix lerp through det = 0 jumps 180°: its total turn counts the jump, and says so (issue 21, item 10)', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&conv=zxz&from=40,0,-10&to=90,180,45&t=0.25');
    await expect(row(page, 'Matrix lerp').locator('td').nth(2)).toHaveText('180.0°');
    await expect(
      page.getByText(
        'Matrix lerp jumps 180.0° between t = 0.49 and t = 0.51, across the t where it is undefined: its turn in all includes the jump.',
      ),
    ).toBeVisible();
    await expect(row(page, 'Matrix lerp').locator('td').first()).toHaveText('0.0°');
  });

  test('the TeX export at shortest = 0 carries the caveat: the SLERP shown turns 358°, not log’s θ = 2° (issue 21, item 15)', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&from=179,30,20&to=-179,30,20&shortest=0');
    await formulasTypeset(page);
    const { text } = await downloadText(page, /Download TeX/);
    expect(text).toContain('\\theta &= 2.0^\\circ');
    expect(text).toContain('\\text{SLERP } q_1 \\to q_2:\\ 2\\Omega &= 358.0^\\circ = 360^\\circ - \\theta');
  });

  test('a lecturer’s set-state: t alone keeps the ends; conv alone keeps both orientations', async ({ page }) => {
    await page.goto('interpolation/?lang=en&from=10,20,30&to=-40,50,60&shortest=0');
    await page.evaluate(() => window.postMessage({ type: 'rotations:set-state', state: { t: 0.9 } }, '*'));
    await expect(page).toHaveURL(/from=10,20,30&to=-40,50,60&t=0\.9&shortest=0/);
    const slerp = await row(page, 'SLERP').locator('td').first().innerText();
    await page.evaluate(() => window.postMessage({ type: 'rotations:set-state', state: { conv: 'zxz' } }, '*'));
    await expect(page.getByRole('combobox', { name: 'Convention' })).toHaveValue('zxz');
    await expect(row(page, 'SLERP').locator('td').first()).toHaveText(slerp);
  });

  test('Play runs t from 0 to 1 (in still steps under reduced motion)', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await page.goto('interpolation/?lang=en&t=0.7');
    await page.getByRole('button', { name: 'Play all four' }).click();
    await expect(page.getByRole('button', { name: 'Stop' })).toBeVisible();
    await expect(page.getByRole('textbox', { name: 't, value' })).toHaveValue('1.00', { timeout: 8000 });
    await expect(page.getByRole('button', { name: 'Play all four' })).toBeVisible();
  });

  test('at t = 0 a body dragged turns R1 (the ArcBall): the α β γ sliders and the URL follow; in between, a drag orbits the view', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&t=0.5');
    const canvas = page.locator('.viewport canvas');
    const box = (await canvas.boundingBox())!;
    const slerp = page.locator('.viewport .axis-label', { hasText: /^SLERP$/ });
    const drag = async () => {
      const tag = (await slerp.boundingBox())!;
      const [x, y] = [tag.x + tag.width / 2, tag.y + tag.height / 2 + 0.22 * box.height];
      await page.mouse.move(x, y);
      await page.mouse.down();
      for (let i = 1; i <= 8; i++) await page.mouse.move(x + i * 5, y);
      await page.mouse.up();
    };
    await drag();
    await expect(page).toHaveURL(/from=0,0,0&/); // t = ½: the view orbited, no end moved
    await page.getByRole('slider', { name: 't' }).fill('0');
    await drag();
    await expect(page).not.toHaveURL(/from=0,0,0&/);
    await expect(page).toHaveURL(/to=100,30,40&/);
    await expect(page.getByRole('textbox', { name: 'β (°)' })).not.toHaveValue('0.00');
  });

  test('the S³ inset: q2 and −q2 both drawn, the nearer chosen as `if dot < 0` does, the points at t by keyboard, FR', async ({
    page,
  }) => {
    await page.goto('interpolation/?conv=XYZ&from=179,30,20&to=-179,30,20&t=0.5&shortest=0&lang=en');
    const card = page.locator('[data-card="s3"]');
    await card.scrollIntoViewIfNeeded();
    await expect(
      card.getByText(
        /^q1 · q2 = −0\.\d+ < 0: −q2 is the nearer to q1 of q2 and −q2 \(‖q1 \+ q2‖ = 0\.0175, ‖q1 − q2‖ = 1\.9999\), so `if dot < 0` takes −q2/,
      ),
    ).toBeVisible();
    await expect(card.getByText(/^p\(q1\) = \(.+\); p\(q2\) = \(.+\); p\(−q2\) = \(.+\)$/)).toBeVisible();
    await expect.poll(() => distinctColors(page, '.card-view canvas')).toBeGreaterThan(12);
    const atT = card.getByText(/^At t = [\d.]+: p/);
    await expect(atT).toHaveText(
      /^At t = 0\.50: p\(SLERP\) = \(.+\); p\(LERP\) = \(.+\); the chord’s point p\(\(1 − t\) q1 \+ t q2\) = \(.+\)$/,
    );
    await expect(card.getByText(/^At t = 0\.50, LERP’s point is SLERP’s/)).toBeVisible();
    const before = await atT.textContent();
    await page.getByRole('slider', { name: 't' }).focus();
    await page.keyboard.press('ArrowRight');
    await expect(atT).toHaveText(/^At t = 0\.51: /);
    await expect(card.getByText(/^LERP’s point is on SLERP’s circle, but not at SLERP’s point/)).toBeVisible();
    expect(await atT.textContent()).not.toBe(before);
    await page.goto('interpolation/?conv=XYZ&from=0,0,0&to=100,30,40&lang=fr');
    await expect(
      page.locator('[data-card="s3"]').getByText(/^q1 · q2 = 0,\d+ ≥ 0 : de q2 et −q2, c’est q2 le plus proche de q1/),
    ).toBeAttached();
  });
});

// ── Many keys (issue 25, part 2): the test's own quaternions, [x, y, z, w], for 'XYZ' (R = Rx Ry Rz) ──────────────
type Q4 = [number, number, number, number];
const qMul = (a: Q4, b: Q4): Q4 => [
  a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
  a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
  a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
];
const qXYZ = ([a, b, c]: number[]): Q4 => {
  const half = (deg: number) => (deg * Math.PI) / 360;
  const [ax, ay, az] = [a!, b!, c!].map(half) as [number, number, number];
  return qMul(qMul([Math.sin(ax), 0, 0, Math.cos(ax)], [0, Math.sin(ay), 0, Math.cos(ay)]), [
    0,
    0,
    Math.sin(az),
    Math.cos(az),
  ]);
};
const qLog = (q: Q4): number[] => {
  const v = Math.hypot(q[0], q[1], q[2]);
  return v === 0 ? [0, 0, 0] : q.slice(0, 3).map((x) => (x * Math.atan2(v, q[3])) / v);
};
const qExp = (u: number[]): Q4 => {
  const a = Math.hypot(...u);
  return a === 0 ? [0, 0, 0, 1] : ([...u.map((x) => (x * Math.sin(a)) / a), Math.cos(a)] as Q4);
};
const qInv = (q: Q4): Q4 => [-q[0], -q[1], -q[2], q[3]];
const qSlerp = (a: Q4, b: Q4, h: number): Q4 => qMul(a, qExp(qLog(qMul(qInv(a), b)).map((x) => x * h)));
/** Piecewise SLERP and SQUAD at t through keys given as XYZ Euler angles (degrees), signs aligned. */
function ownKeys(keysDeg: number[][], t: number): { slerp: Q4; squad: Q4 } {
  const q: Q4[] = [];
  for (const k of keysDeg) {
    const p = qXYZ(k);
    const last = q[q.length - 1];
    q.push(last && p.reduce((s, x, i) => s + x * last[i]!, 0) < 0 ? (p.map((x) => -x) as Q4) : p);
  }
  const s = q.map((qi, i) =>
    i === 0 || i === q.length - 1
      ? qi
      : qMul(qi, qExp(qLog(qMul(qInv(qi), q[i + 1]!)).map((x, j) => -(x + qLog(qMul(qInv(qi), q[i - 1]!))[j]!) / 4))),
  );
  const i = Math.min(Math.floor(t), q.length - 2),
    h = t - i;
  const slerp = qSlerp(q[i]!, q[i + 1]!, h);
  return { slerp, squad: qSlerp(slerp, qSlerp(s[i]!, s[i + 1]!, h), 2 * h * (1 - h)) };
}
const keyRow = (page: Page, name: string) =>
  page.locator('table.interp-keys tbody tr').filter({ has: page.getByRole('rowheader', { name, exact: true }) });

test.describe('interpolation, many keys', () => {
  const KEYS = '0,0,0;0,0,90.0;60,0,90;420,120,90';
  const KEYS_DEG = [
    [0, 0, 0],
    [0, 0, 90],
    [60, 0, 90],
    [420, 120, 90],
  ];
  test('keys= as typed, the numbers at t = 1.3 against the test’s own SQUAD, t over [0, 3], keyboard, bad keys refused', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto(`interpolation/?lang=en&keys=${KEYS}&t=1.3`);
    await expect(page).toHaveURL(/keys=0,0,0;0,0,90;60,0,90;420,120,90(&|$)/); // 420 stays 420
    await expect(page.getByRole('textbox', { name: 't, value' })).toHaveValue('1.30');
    const own = ownKeys(KEYS_DEG, 1.3);
    for (const [name, q] of [
      ['Piecewise SLERP', own.slerp],
      ['SQUAD', own.squad],
    ] as const) {
      const cells = await keyRow(page, name).locator('td').allInnerTexts();
      // up to sign: the page's keys are aligned as the test's are, so the sign is the same
      cells.slice(0, 4).forEach((text, i) => expect(Number(text.replace('−', '-'))).toBeCloseTo(q[i]!, 4));
    }
    await expect(keyRow(page, 'Piecewise SLERP').locator('td').nth(4)).toHaveText('60.0'); // key 1 → 2: 60° about x
    await expect(
      page.getByText(
        'Piecewise SLERP’s angular speed jumps at key 1: 90.0 ° per unit of t before, 60.0 ° per unit of t after',
      ),
    ).toBeVisible();
    await expect(page.getByText(/^SQUAD’s angular speed is continuous at every key/)).toBeVisible();
    await expect(page.getByText('With 4 keys, t runs from 0 to 3.')).toBeVisible();
    await expect(page.getByText('Angular speed through the keys', { exact: true })).toBeVisible();
    await expect(page.locator('table.interp-methods:not(.interp-keys)')).toBeHidden(); // the four methods give way

    await test.step('the keyboard: the t slider runs to the last key; the keys field takes Enter', async () => {
      await page.getByRole('slider', { name: 't' }).focus();
      await page.keyboard.press('End');
      await expect(page).toHaveURL(/[?&]t=3(&|$)/);
      const field = page.getByRole('textbox', { name: 'Keys (α,β,γ; α,β,γ; …) in degrees' });
      await field.focus();
      await field.fill('1,2,3');
      await field.press('Enter');
      await expect(field).toHaveAttribute('aria-invalid', 'true');
      await expect(page.getByText('expected 2 to 8 triples α,β,γ separated by “;”')).toBeVisible();
      await field.fill(Array.from({ length: 9 }, (_, i) => `${i},0,0`).join(';'));
      await field.press('Enter');
      await expect(field).toHaveAttribute('aria-invalid', 'true');
      await expect(page).toHaveURL(/keys=0,0,0;0,0,90;60,0,90;420,120,90(&|$)/); // the last valid keys stay
      await field.fill('0,0,0; 0,0,45; 0,0,90');
      await field.press('Enter');
      await expect(page).toHaveURL(/keys=0,0,0;0,0,45;0,0,90(&|$)/);
      await expect(page).toHaveURL(/[?&]t=2(&|$)/); // t brought within the two segments
      await expect(page.getByText('Piecewise SLERP’s angular speed does not jump at any key')).toBeVisible();
      await page.getByRole('button', { name: 'Four keys' }).press('Enter');
      await page.getByRole('button', { name: 'Play both' }).press('Enter'); // Play runs t to the last key
      await expect(page.getByRole('textbox', { name: 't, value' })).toHaveValue('3.00', { timeout: 10_000 });
      await expect(page).toHaveURL(/keys=0,0,0;0,0,90;60,0,90;60,120,90&|keys=0,0,0;0,0,90;60,0,90;60,120,90$/);
      await page.getByRole('button', { name: 'The lecture’s comparison' }).press('Enter');
      await expect(page).not.toHaveURL(/keys=/); // back to two keys
      await expect(page.getByText('Angular speed through the keys', { exact: true })).toBeHidden();
    });
    expect(consoleErrors).toEqual([]);
  });

  test('bad keys= or a t beyond the last key: a notice naming the parameter; in French, the same page', async ({
    page,
  }) => {
    await page.goto('interpolation/?lang=en&keys=10,20,30');
    await expect(page.getByText('Ignored URL parameter “keys”: expected 2 to 8 triples')).toBeVisible();
    await page.goto('interpolation/?lang=en&keys=0,0,0;0,0,90;0,90,x');
    await expect(page.getByText('Ignored URL parameter “keys”')).toBeVisible();
    await page.goto('interpolation/?lang=en&keys=0,0,0;0,0,90;0,90,90&t=2.5');
    await expect(page.getByText('Ignored URL parameter “t”: expected a number between 0 and 2')).toBeVisible();
    await page.goto(`interpolation/?lang=fr&keys=${KEYS}&t=1.3`);
    await expect(keyRow(page, 'SLERP par morceaux').locator('td').nth(4)).toHaveText('60,0');
    await expect(page.getByText('La vitesse angulaire de SLERP par morceaux saute à la clé 1')).toBeVisible();
    await expect(
      page.getByText('Avec 4 clés, t va de 0 à 3. Un t hors de [0\u202f; 3] est refusé, avec un message'),
    ).toBeVisible();
    await expect(page.getByRole('button', { name: 'Lancer les deux' })).toBeVisible();
    const axe = await new AxeBuilder({ page }).analyze();
    const serious = axe.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical'); // as pages.spec
    expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`)).toEqual([]);
    // the widest at-t table (French names): no sideways scroll on a phone nor in a compact embed
    const noSidewaysScroll = () => page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth);
    await page.setViewportSize({ width: 390, height: 844 });
    await expect.poll(noSidewaysScroll).toBe(true);
    await page.setViewportSize({ width: 1024, height: 576 });
    await page.goto(`interpolation/?lang=fr&keys=${KEYS}&t=1.3&embed=1&panels=compact`);
    await expect(keyRow(page, 'SLERP par morceaux').locator('td').nth(4)).toBeVisible();
    await expect.poll(noSidewaysScroll).toBe(true);
  });
});
