/** The normals page: two renders under one M, normals by M and by (M⁻¹)ᵀ; typed M, presets, det < 0, singular M, bad input. */
import type { Page } from '@playwright/test';
import { test, expect, readerScrolled } from './fixtures';

/** The canvas (labels hidden) as a PNG. */
async function shot(page: Page): Promise<Buffer> {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  return page
    .locator('.viewport canvas')
    .screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
}

type Highlights = { left: [number, number]; right: [number, number]; mean: [number, number] };

/**
 * Each render's highlight seen from its silhouette: the centroid of its brightest pixels minus the
 * centroid of its pixels (those that differ from the empty view's), for the left and the right half
 * of the canvas (arrows hidden). Same mesh, camera and light: the same highlight means the same normals.
 */
function highlights(page: Page, png: Buffer, emptyPng: Buffer): Promise<Highlights> {
  return page.evaluate(
    async ([bytes, emptyBytes]: number[][]) => {
      const decode = async (b: number[]) => {
        const bitmap = await createImageBitmap(new Blob([new Uint8Array(b)], { type: 'image/png' }));
        const c = new OffscreenCanvas(bitmap.width, bitmap.height);
        const g = c.getContext('2d')!;
        g.drawImage(bitmap, 0, 0);
        return g.getImageData(0, 0, bitmap.width, bitmap.height);
      };
      const { data, width, height } = await decode(bytes!);
      const empty = (await decode(emptyBytes!)).data;
      const half = (from: number, to: number) => {
        let n = 0,
          sx = 0,
          sy = 0,
          sum = 0,
          max = 0;
        const lum: [number, number, number][] = [];
        for (let y = 0; y < height; y++)
          for (let x = from; x < to; x++) {
            const i = 4 * (y * width + x);
            if (
              Math.abs(data[i]! - empty[i]!) +
                Math.abs(data[i + 1]! - empty[i + 1]!) +
                Math.abs(data[i + 2]! - empty[i + 2]!) <
              6
            )
              continue;
            const l = 0.3 * data[i]! + 0.59 * data[i + 1]! + 0.11 * data[i + 2]!;
            n++;
            sx += x;
            sy += y;
            sum += l;
            max = Math.max(max, l);
            lum.push([x, y, l]);
          }
        const bright = lum.filter((p) => p[2] >= max - 6);
        const bx = bright.reduce((s, p) => s + p[0], 0) / bright.length,
          by = bright.reduce((s, p) => s + p[1], 0) / bright.length;
        return { offset: [bx - sx / n, by - sy / n] as [number, number], mean: sum / n };
      };
      const l = half(0, Math.floor(width / 2)),
        r = half(Math.floor(width / 2), width);
      return { left: l.offset, right: r.offset, mean: [l.mean, r.mean] as [number, number] };
    },
    [[...png], [...emptyPng]],
  );
}

/** The view with nothing in it: M = 0 draws no pixel. */
async function emptyView(page: Page): Promise<Buffer> {
  await page.goto('normals/?lang=en&scale=0,0,0&arrows=0');
  return shot(page);
}

const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);

test.describe('normals', () => {
  test('the default stretch: both renders named, the largest error, 90° kept by N only, the derivation with numbers', async ({
    page,
  }) => {
    await page.goto('normals/?lang=en');
    await expect(page.locator('.axis-label', { hasText: 'by M (wrong)' })).toBeVisible();
    await expect(page.locator('.axis-label', { hasText: 'by (M⁻¹)ᵀ (right)' })).toBeVisible();
    await expect(page.locator('.normals-legend')).toHaveText('normals by M (wrong) normals by N = (M⁻¹)ᵀ (right)', {
      useInnerText: true,
    }); // as it is seen: the cofactor's name is hidden
    // over the sphere the largest angle is 2·atan(4) − 90° = 61.93°
    await expect(page.getByText('Largest angle between M n and N n over the 1106 vertices: 61.93°')).toBeVisible();
    const rows = page.getByRole('table', { name: 'The angle between n′ and t′ = M t' }).locator('tbody tr');
    await expect(rows).toHaveCount(5);
    for (const row of await rows.all()) {
      await expect(row.locator('td').nth(1)).toHaveText('90.00°');
      await expect(row.locator('td').nth(0)).not.toHaveText('90.00°');
    }
    await expect(page.getByText('Your M stretches unevenly (Mᵀ M is not a multiple of I)')).toBeVisible();
    await readerScrolled(page); // the derivation lies below the first screen
    await expect(
      page.getByRole('region', { name: 'Why N = (M⁻¹)ᵀ, with your M' }).locator('.katex').first(),
    ).toBeVisible();
  });

  test('typed M with a shear makes the two renders differ in pixels; a rotation (N = M) does not, and lights the sphere as the identity does', async ({
    page,
  }) => {
    const empty = await emptyView(page);
    await page.goto('normals/?lang=en&m=1,0,0,0,1,0,0,0,1&arrows=0');
    const identity = await highlights(page, await shot(page), empty);
    // the two renders' highlights, one against the other: apart by the parallax alone when their normals agree
    const apart = (h: Highlights) => [h.left[0] - h.right[0], h.left[1] - h.right[1]];

    await page.locator('summary', { hasText: 'Type or paste K as a 3×3 matrix (m)' }).click();
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    await row1.fill('1 1.2 0');
    await row1.press('Enter');
    await expect(page).toHaveURL(/[?&]m=1,1\.2,0,0,1,0,0,0,1&/);
    await expect(page.getByText('K is the matrix typed below (m), which wins')).toBeVisible();
    const sheared = await highlights(page, await shot(page), empty);
    expect(distance(apart(sheared), apart(identity))).toBeGreaterThan(12);

    // N = M: a turned sphere is lit as the unturned one in both renders (and the mat3 uniform's layout is right)
    await page.getByRole('button', { name: 'Rotation (N = M)' }).click();
    await expect(page.getByText('Your M is a rotation: Mᵀ M = I, so (M⁻¹)ᵀ = M.')).toBeVisible();
    const rotated = await highlights(page, await shot(page), empty);
    expect(distance(rotated.left, identity.left)).toBeLessThan(3);
    expect(distance(rotated.right, identity.right)).toBeLessThan(3);
  });

  test('a scale typed drops m; a wrong count or a non-number is refused at the field and the state kept', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('normals/?lang=en&m=0.6,-0.48,0.64,0.8,0.36,-0.48,0,0.8,0.6');
    const scale = page.getByRole('textbox', { name: 'Scales sx, sy, sz (K’s diagonal)' });
    await scale.fill('1, 2');
    await scale.press('Enter');
    await expect(page.getByText('Expected 3 numbers, got 2')).toBeVisible();
    await expect(scale).toHaveAttribute('aria-invalid', 'true');
    await page.waitForTimeout(300);
    await expect(page).toHaveURL(/[?&]m=0\.6,-0\.48,/);
    await scale.fill('1, 2, 3');
    await scale.press('Enter');
    await expect(page).toHaveURL(/[?&]scale=1,2,3&shear=0,0,0&/);
    await expect(page).not.toHaveURL(/[?&]m=/);
    await page.locator('summary', { hasText: 'Type or paste K as a 3×3 matrix (m)' }).click();
    const row2 = page.getByRole('textbox', { name: 'Row 2' });
    await row2.fill('0 NaN 0');
    await row2.press('Enter');
    await expect(row2).toHaveAttribute('aria-invalid', 'true');
    await page.waitForTimeout(300);
    await expect(page).toHaveURL(/[?&]scale=1,2,3&/);
    expect(consoleErrors).toEqual([]);
  });

  test('det < 0: the mirror is said, and without the front-face flip the renderer shows the inside, dark', async ({
    page,
  }) => {
    const empty = await emptyView(page);
    await page.goto('normals/?lang=en&arrows=0');
    await page.getByRole('button', { name: 'Mirror (det < 0)' }).click();
    await expect(page.getByText('det M = −1.1250 < 0: M is a mirror.')).toBeVisible();
    await expect(
      page
        .getByRole('status')
        .filter({ hasText: 'the triangles’ winding is reversed, so the front face is flipped too' }),
    ).toBeVisible();
    const outside = await highlights(page, await shot(page), empty);
    await page.getByRole('checkbox', { name: 'Flip the front face when det M < 0' }).uncheck();
    await expect(page).toHaveURL(/[?&]flip=0(&|$)/);
    await expect(page.getByText('Not flipped: both renders show the inside of the mesh')).toBeVisible();
    const inside = await highlights(page, await shot(page), empty);
    expect(inside.mean[1]).toBeLessThan(outside.mean[1] - 20);
  });

  test('singular M: (M⁻¹)ᵀ does not exist, the cofactor matrix gives ± the plane’s normal, M n is 90° off', async ({
    page,
  }) => {
    await page.goto('normals/?lang=fr&scale=1,1,0');
    await expect(
      page
        .getByRole('status')
        .filter({ hasText: 'M est singulière : (M⁻¹)ᵀ n’existe pas ; le rendu de droite utilise la comatrice' }),
    ).toBeVisible();
    await expect(page.getByText('Plus grand angle entre M n et N n sur les 1106 sommets : 90,00°')).toBeVisible();
    await expect(
      page.getByText(/chaque normale va sur ± la normale du plan \((0|−0),0000\s;\s(0|−0),0000\s;\s(1|−1),0000\)/),
    ).toBeVisible();
    await expect(page.getByText('Matrix3.invert() donne la matrice nulle')).toBeVisible(); // French comments on a French page
    // the right render is named by what it uses, on the view and in its card
    await expect(page.getByText('normales par la comatrice C = det(M)(M⁻¹)ᵀ (justes)')).toBeVisible();
    await expect(page.getByText('normales par N = (M⁻¹)ᵀ (justes)')).toBeHidden();
  });

  test('tiny scales do not crash the page: (M⁻¹)ᵀ exists, the inputs, the table and the claims follow the numbers', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('normals/?lang=en&scale=1e-15,1,1');
    await expect(page.getByRole('textbox', { name: 'Scales sx, sy, sz (K’s diagonal)' })).not.toHaveValue('');
    const rows = page.getByRole('table', { name: 'The angle between n′ and t′ = M t' }).locator('tbody tr');
    await expect(rows).toHaveCount(5);
    await expect(page.locator('p.value', { hasText: /^det M = 1\.0000 × 10⁻¹⁵/ })).toBeVisible();
    await expect(page.getByText('det M = 1.0000 × 10⁻¹⁵ > 0: no mirror.')).toBeVisible(); // not “det M = 0.0000 > 0”
    await page.goto('normals/?lang=en&m=1,2,3,4,5,6,7,8,9&mesh=teapot');
    await expect(page.locator('.axis-label', { hasText: 'by cofactor C = det(M)(M⁻¹)ᵀ' })).toBeVisible();
    await expect(page.getByText('the wrong normal is exactly 90° off the right one')).toBeVisible();
    await expect(page.getByText('always less than 90°')).toHaveCount(0);
    await page.goto('normals/?lang=en&m=1,0,0,0,1,0,0,0,0.001&mesh=cube');
    await expect(page.getByText('n is an eigenvector of Mᵀ M')).toBeVisible();
    await expect(
      page.getByText('M n has the right direction at every vertex: the cube’s normals are eigenvectors of Mᵀ M'),
    ).toBeVisible();
    expect(consoleErrors).toEqual([]);
  });

  test('a bad m in the URL is named in a notice; the page keeps the default', async ({ page }) => {
    await page.goto('normals/?lang=en&m=1,2,3');
    await expect(page.locator('.notice')).toContainText(
      'Ignored URL parameter “m”: expected 9 numbers between −10 and 10',
    );
    await expect(page.getByRole('button', { name: 'Stretch (2, 0.5, 1)' })).toHaveAttribute('aria-pressed', 'true');
  });

  test('issue 21: t′ is printed as M t; an angle just under 90° never reads 90.00°; the cube’s clause only when its normals are eigenvectors of MᵀM', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('normals/?lang=en');
    const derivation = page.getByRole('region', { name: 'Why N = (M⁻¹)ᵀ, with your M' });
    await readerScrolled(page); // the derivation lies below the first screen
    // diag(2, 0.5, 1) t, not (0.379, −0.203, −0.222): M over its largest entry
    await expect(derivation.locator('.steps li').nth(1).locator('.katex-html')).toContainText(
      '(0.759, −0.406, −0.443)',
    );
    await expect(derivation.locator('.steps li').nth(1)).toContainText('the green arrow shows its direction only');

    await page.goto('normals/?lang=en&m=1,2,0,0.5,1.0001,0,0,0,1');
    await expect(page.getByText('M is invertible: (M n) · (N n)')).toContainText('always less than 90° off');
    await expect(page.locator('.normals-max')).toContainText(': 89.998°, at vertex');
    await expect(page.getByText(/90\.00°, at vertex/)).toHaveCount(0);
    await page.goto('normals/?lang=en&m=1,2,0,0.5,1.0001,0,0,0,1&units=rad');
    await expect(page.locator('.normals-max')).toContainText(': 1.57076 rad, at vertex'); // π/2 = 1.570796…: not 1.5708

    const here = page.locator('.normals-here').first();
    await page.goto('normals/?lang=en&mesh=cube&m=1,0,0,0,1,0,0,0,0.5&turn=90');
    await expect(here).toContainText(
      'the cube’s normals are eigenvectors of Mᵀ M, so M scales the cube along its own axes',
    );
    await page.goto('normals/?lang=en&mesh=cube&scale=1,1,0.5&turn=0.0001');
    await expect(here).toContainText('its normals are close to eigenvectors of Mᵀ M, though not on them');
    await expect(here).not.toContainText('cube');
    await page.goto('normals/?lang=en&mesh=cube&m=1,0,0,0,1,0,0,0,0.5&turn=30');
    await expect(here).toContainText('M n is off by up to 33.00°');
    expect(consoleErrors).toEqual([]);
  });
});
