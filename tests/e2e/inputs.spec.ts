/** How the fields read what students type and paste (src/ui/parse.ts, widgets.ts), on the representations page. */
import { test, expect, showState } from './fixtures';
import type { Locator, Page } from '@playwright/test';

test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

/** A real paste (Ctrl+V) of `text` into `field`, then Enter. */
async function paste(page: Page, field: Locator, text: string): Promise<void> {
  await page.evaluate((t) => navigator.clipboard.writeText(t), text);
  await field.fill('');
  await field.focus();
  await page.keyboard.press('ControlOrMeta+V');
  await field.press('Enter');
}

const angle = (page: Page, name: string, unit = '°') => page.getByRole('textbox', { name: `${name} (${unit})` });
const Q = 'q = (x, y, z, w)'; // the quaternion field's label
const RZ90_Q = '0.00000, 0.00000, 0.70711, 0.70711';

test.describe('pasting a matrix', () => {
  const RZ90 = {
    'MATLAB/Octave': '[0 -1 0; 1 0 0; 0 0 1]',
    'numpy array(…)': 'array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])',
    'numpy printed': '[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]',
    Mathematica: '{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}',
    'spreadsheet cells': '0\t-1\t0\n1\t0\t0\n0\t0\t1\n',
    'three.js .elements': 'matrix.elements = [0, 1, 0, -1, 0, 0, 0, 0, 1]',
    'gl-matrix': 'mat3.fromValues(0, 1, 0, -1, 0, 0, 0, 0, 1)',
    'three.js Matrix4 .elements (16)': 'Float32Array(16) [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]',
  };
  test('every format of Rz(90°) pasted: MATLAB, numpy, Mathematica, spreadsheet cells, three.js, gl-matrix, a 4×4', async ({
    page,
    consoleErrors,
  }) => {
    test.slow(); // eight pastes, on a 2-core CI
    await page.goto('representations/?lang=en&euler=0,0,0');
    for (const [k, [format, text]] of Object.entries(RZ90).entries()) {
      await test.step(`${format}: Rz(90°)`, async () => {
        if (k > 0) {
          // the identity again, as Back shows it: no answer of the paste before is left on the page
          await showState(page, 'lang=en&euler=0,0,0');
          await expect(angle(page, 'γ')).toHaveValue('0.00');
          await expect(page.getByText(/^Read (9|16) numbers/)).toBeHidden();
        }
        await paste(page, page.getByRole('textbox', { name: 'Row 2' }), text);
        await expect(angle(page, 'γ')).toHaveValue('90.00');
        await expect(angle(page, 'α')).toHaveValue('0.00');
        await expect(page.getByLabel(Q, { exact: true })).toHaveValue(RZ90_Q);
        await expect(page.getByRole('textbox', { name: 'Row 1' })).toHaveValue('0.0000, -1.0000, 0.0000');
        await expect(page.getByText(/^Read (9|16) numbers (row|column) by (row|column)/)).toBeVisible();
        const block = page.getByText('A 4×4 matrix: its upper-left 3×3 block is used.');
        if (format.includes('(16)')) await expect(block).toBeVisible();
        else await expect(block).toBeHidden();
        expect(consoleErrors).toEqual([]);
      });
    }
  });

  test('a whole matrix pasted into a row that holds numbers replaces them and is taken at once (no Enter)', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    await expect(row1).toHaveValue('1.0000, 0.0000, 0.0000');
    await page.evaluate((t) => navigator.clipboard.writeText(t), RZ90['numpy array(…)']);
    await row1.click(); // the caret after the row's numbers, nothing selected
    await page.keyboard.press('End');
    await page.keyboard.press('ControlOrMeta+V');
    await expect(angle(page, 'γ')).toHaveValue('90.00');
    await expect(row1).toHaveValue('0.0000, -1.0000, 0.0000');
    expect(consoleErrors).toEqual([]);
  });

  test('a French spreadsheet’s cells pasted in English: the comma in each cell is its decimal mark', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await paste(page, page.getByRole('textbox', { name: 'Row 1' }), '0,5\t-0,8660254\t0\n0,8660254\t0,5\t0\n0\t0\t1');
    await expect(angle(page, 'γ')).toHaveValue('60.00');
  });

  test('a flat list of 9 is read as rows, and a button reads the same paste as columns and back', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await paste(page, page.getByRole('textbox', { name: 'Row 1' }), '[0,1,0,-1,0,0,0,0,1]'); // Rz(90°).elements
    await expect(page.getByText('Read 9 numbers row by row, as the lecture writes them.')).toBeVisible();
    await expect(angle(page, 'γ')).toHaveValue('-90.00');
    await page.getByRole('button', { name: 'Read them as columns' }).click();
    await expect(page.getByText('Read 9 numbers column by column, as you asked.')).toBeVisible();
    await expect(angle(page, 'γ')).toHaveValue('90.00');
    await expect(page).toHaveURL(/euler=0,0,90/);
    await page.getByRole('button', { name: 'Read them as rows' }).click();
    await expect(angle(page, 'γ')).toHaveValue('-90.00');
  });

  test('named three.js .elements is read as columns; "Read them as rows" flips it; moving a slider clears the line', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    await paste(page, page.getByRole('textbox', { name: 'Row 3' }), 'm.elements = [0,1,0,-1,0,0,0,0,1]');
    await expect(page.getByText('Read 9 numbers column by column, as .elements stores them.')).toBeVisible();
    await expect(angle(page, 'γ')).toHaveValue('90.00');
    await page.getByRole('button', { name: 'Read them as rows' }).click();
    await expect(angle(page, 'γ')).toHaveValue('-90.00');
    await page.getByRole('slider', { name: 'α' }).fill('10');
    await expect(page.getByText(/^Read 9 numbers/)).toBeHidden();
  });

  test('what every readout layout prints pastes back as the same matrix', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,90');
    const code = page.locator('.matrix-code');
    for (const layout of [
      'Lecture (rows)',
      'three.js Matrix3.set(…)',
      'three.js .elements',
      'gl-matrix array',
      'GLSL constructor',
    ]) {
      await page.getByRole('button', { name: layout, exact: true }).click();
      const text = await code.innerText();
      await page.getByRole('slider', { name: 'γ' }).fill('0');
      await expect(angle(page, 'γ')).toHaveValue('0.00');
      await paste(page, page.getByRole('textbox', { name: 'Row 1' }), text);
      await expect(angle(page, 'γ'), layout).toHaveValue('90.00');
    }
  });

  test('the three.js set() tab of a 3×3 says Matrix3 and 9 arguments', async ({ page }) => {
    await page.goto('representations/?lang=en');
    await page.getByRole('button', { name: 'three.js Matrix3.set(…)', exact: true }).click();
    await expect(page.locator('.matrix-code')).toContainText('new THREE.Matrix3().set(');
    await expect(page.getByText('set() takes its 9 arguments row by row')).toBeVisible();
  });
});

test.describe('a field’s error belongs to its text', () => {
  test('an error clears when the field is filled from the state: numbers field, matrix row, slider field', async ({
    page,
    consoleErrors,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel(Q, { exact: true });
    const row = page.getByRole('textbox', { name: 'Row 2' });
    const beta = angle(page, 'β');
    for (const field of [q, row, beta]) {
      await field.fill('abc');
      await field.press('Tab');
      await expect(field).toHaveAttribute('aria-invalid', 'true');
    }
    await expect(page.getByText('Not a number: “abc”.')).toHaveCount(3);
    await page.getByRole('slider', { name: 'α' }).fill('30');
    await expect(q).toHaveValue('0.25882, 0.00000, 0.00000, 0.96593');
    for (const field of [q, row, beta]) await expect(field).not.toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByText('Not a number')).toHaveCount(0);
    expect(consoleErrors).toEqual([]);
  });
});

test.describe('counting numbers with commas', () => {
  test('English: 1,0,0 in q is three numbers; 1,0 in the axis is two; the rule is said under each field', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel(Q, { exact: true });
    await q.fill('1,0,0');
    await q.press('Enter');
    await expect(page.getByText('Expected 4 numbers, got 3: read as 1 | 0 | 0.')).toBeVisible();
    const axis = page.getByRole('textbox', { name: 'Axis n' });
    await axis.fill('1,0');
    await axis.press('Enter');
    await expect(page.getByText('Expected 3 numbers, got 2: read as 1 | 0.')).toBeVisible();
    await expect(
      page
        .locator('.numbers')
        .filter({ has: axis })
        .getByText('Separate numbers with commas, spaces or semicolons; decimal point: 0.6, -0.8, 0', { exact: true }),
    ).toBeVisible();
    await expect(axis).toHaveAccessibleDescription(/^Separate numbers .* Expected 3 numbers, got 2/);
  });

  test('English: 10,5 20 mixes a bare comma and a space: refused, one number or two?', async ({ page }) => {
    await page.goto('representations/?lang=en');
    const axis = page.getByRole('textbox', { name: 'Axis n' });
    await axis.fill('10,5 20');
    await axis.press('Enter');
    await expect(
      page.getByText('“10,5”: one number or two? The numbers are separated by commas and by spaces'),
    ).toBeVisible();
  });

  test('French: 1,0,0 is three numbers, 1,5 one; what a field shows pastes back the same', async ({ page }) => {
    await page.goto('representations/?lang=fr&euler=10,20,30');
    const q = page.getByLabel(Q, { exact: true });
    await q.fill('1,0,0');
    await q.press('Enter');
    await expect(page.getByText('4 nombres attendus, il y en a 3 : 1 | 0 | 0.')).toBeVisible();
    const axis = page.getByRole('textbox', { name: 'Axe n' });
    await axis.fill('1,5 ; 0');
    await axis.press('Enter');
    await expect(page.getByText('3 nombres attendus, il y en a 2 : 1,5 | 0.')).toBeVisible();
    await page.getByRole('slider', { name: 'α' }).fill('10'); // the state fills both fields again
    const shown = await q.inputValue();
    expect(shown).toContain(' ; ');
    await page.getByRole('slider', { name: 'α' }).fill('50');
    await paste(page, q, shown);
    await expect(q).not.toHaveAttribute('aria-invalid', 'true');
    await expect(q).toHaveValue(shown);
    await expect(angle(page, 'α')).toHaveValue('10,00');
  });
});

test.describe('angle fields', () => {
  test('720 in an Euler field stays 720°, and 100° in β stays 100°: the field and the URL keep them, the thumb stops at its end', async ({
    page,
  }) => {
    await page.goto('representations/?lang=en&euler=10,20,30');
    const alpha = angle(page, 'α');
    await alpha.fill('720');
    await alpha.press('Enter');
    await expect(page).toHaveURL(/euler=720,20,30/);
    await expect(alpha).toHaveValue('720.00');
    await expect(alpha).not.toHaveAttribute('aria-invalid', 'true');
    await expect(page.getByRole('slider', { name: 'α' })).toHaveValue('180');
    const beta = angle(page, 'β');
    await beta.fill('100');
    await beta.press('Enter');
    await expect(page).toHaveURL(/euler=720,100,30(&|$)/);
    await expect(beta).toHaveValue('100.00');
    await expect(page.getByRole('slider', { name: 'β' })).toHaveValue('90');
    await page.reload();
    await expect(angle(page, 'β')).toHaveValue('100.00');
    await expect(page).toHaveURL(/euler=720,100,30(&|$)/);
  });

  test('a degree field says what pi means in degrees', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const alpha = angle(page, 'α');
    await alpha.fill('pi/2');
    await alpha.press('Enter');
    await expect(page.getByText('This field takes degrees: pi/2 rad is 90°.')).toBeVisible();
    await expect(alpha).toHaveAttribute('aria-invalid', 'true');
  });

  test('?units=rad: the fields show and take radians (pi/4), the URL keeps degrees', async ({ page }) => {
    await page.goto('representations/?lang=en&units=rad&euler=90,0,0');
    const alpha = angle(page, 'α', 'rad');
    await expect(alpha).toHaveValue('1.5708');
    await alpha.fill('pi/4');
    await alpha.press('Enter');
    await expect(alpha).toHaveValue('0.7854');
    await expect(page).toHaveURL(/euler=45,0,0/);
    await alpha.fill('-π');
    await alpha.press('Enter');
    await expect(page).toHaveURL(/euler=-180,0,0/);
    await expect(page.getByRole('slider', { name: 'α' })).toHaveValue('-180');
  });
});

test.describe('a field never shows a number it does not hold (item 17)', () => {
  test('typed 1e-300, 1, 1 stays as typed; editing another row or component keeps 1e-300 (M not made singular)', async ({
    page,
  }) => {
    await page.goto('normals/?lang=en&m=1,0,0,0,1,0,0,0,1');
    await page.locator('details.normals-m').evaluate((d) => void ((d as HTMLDetailsElement).open = true));
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    const row2 = page.getByRole('textbox', { name: 'Row 2' });
    await row1.fill('1e-300, 1, 1');
    await row1.press('Enter');
    await expect(page).toHaveURL(/m=1e-300,1,1,0,1,0,0,0,1&/);
    await row2.fill('0, 2, 0');
    await row2.press('Enter');
    await expect(page).toHaveURL(/m=1e-300,1,1,0,2,0,0,0,1&/);
    await expect(row1).toHaveValue('1e-300, 1, 1');
  });
  test('a value shown with fewer digits than it holds is kept when another component of the field is edited', async ({
    page,
  }) => {
    await page.goto('normals/?lang=en&m=1e-300,1,1,0,1,0,0,0,1');
    await page.locator('details.normals-m').evaluate((d) => void ((d as HTMLDetailsElement).open = true));
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    await expect(row1).toHaveValue(/^1\.0+ × 10⁻³⁰⁰, 1\.0+, 1\.0+$/); // held, so shown: never 0.0000
    const shown = await row1.inputValue();
    await row1.fill(
      shown
        .split(', ')
        .map((x, i) => (i === 1 ? '2' : x))
        .join(', '),
    );
    await row1.press('Enter');
    await expect(page).toHaveURL(/m=1e-300,2,1,0,1,0,0,0,1&/);
  });
});

test.describe('pasting and typing (item 19)', () => {
  test('1,,2,3 is refused, said where, and the state kept', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel(Q, { exact: true });
    await q.fill('1,,2,3');
    await q.press('Enter');
    await expect(
      page.getByText('A number is missing between 1 and 2 in “1,,2,3”: type it, or remove a separator.'),
    ).toBeVisible();
    await expect(angle(page, 'γ')).toHaveValue('0.00');
  });
  test('JSON with quoted keys and three.js console lines are read by component name', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel(Q, { exact: true });
    await paste(page, q, '{"w":0.7071067811865476,"x":0,"y":0,"z":0.7071067811865476}');
    await expect(angle(page, 'γ')).toHaveValue('90.00');
    await paste(page, q, '_x: 0\n_y: 0\n_z: 0\n_w: 1');
    await expect(angle(page, 'γ')).toHaveValue('0.00');
  });
  test('a refused paste leaves the old text and quotes what was pasted', async ({ page }) => {
    await page.goto('representations/?lang=en&euler=0,0,0');
    const q = page.getByLabel(Q, { exact: true });
    await q.fill('0, 0, 0, 1');
    await page.evaluate((t) => navigator.clipboard.writeText(t), 'hello');
    await q.focus();
    await page.keyboard.press('End');
    await page.keyboard.press('ControlOrMeta+V');
    await expect(q).toHaveValue('0, 0, 0, 1');
    await expect(
      page.getByText('Not pasted (the field keeps its text): “hello”. Not a number: “hello”.'),
    ).toBeVisible();
  });
  test('a 3×4 [R | t] pasted into a 4×4 row is taken, its last row 0, 0, 0, 1, and the page says so', async ({
    page,
  }) => {
    await page.goto('affine/?lang=en');
    await page
      .locator('details.key-matrix')
      .first()
      .evaluate((d) => void ((d as HTMLDetailsElement).open = true));
    const key = page.getByRole('group', { name: 'M₁ as a 4×4 matrix' });
    await paste(page, key.getByRole('textbox', { name: 'Row 1' }), '[[0, -1, 0, 5], [1, 0, 0, 6], [0, 0, 1, 7]]');
    await expect(
      key.getByText(
        'Read 12 numbers row by row, as the text gives its rows. A 3×4 matrix [R | t]: its last row is 0, 0, 0, 1.',
      ),
    ).toBeVisible();
    await expect(key.getByRole('textbox', { name: 'Row 4' })).toHaveValue('0.0000, 0.0000, 0.0000, 1.0000');
    await expect(key.getByRole('textbox', { name: 'Row 1' })).toHaveValue('0.0000, -1.0000, 0.0000, 5.0000');
    await paste(page, key.getByRole('textbox', { name: 'Row 2' }), '[[2, 0, 0], [0, 1, 0], [0, 0, 1]]');
    await expect(key.getByText('A 3×3 matrix: taken as the linear part, with no translation')).toBeVisible();
    await expect(key.getByRole('textbox', { name: 'Row 1' })).toHaveValue('2.0000, 0.0000, 0.0000, 0.0000');
  });
  test('exercises: a numpy matrix typed into Row 1, then the first click on Check checks (no layout shift on blur)', async ({
    page,
  }) => {
    await page.goto('exercises/?lang=en&ex=normal-matrix&seed=1');
    const row1 = page.getByRole('textbox', { name: 'Row 1' });
    await row1.fill('array([[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]])'); // typed or dropped: no paste event
    await expect(page.getByText('Read 9 numbers row by row, as the text gives its rows.')).toBeVisible();
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(page.locator('.ex-verdict').first()).toHaveText(/^[✓✗]/);
  });
});

test.describe('radians and degrees, where they bite (item 18)', () => {
  test('?units=rad with a URL angle that looks like radians: the rule is said, and a link takes it as radians', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en&angle=3.14159&units=rad');
    await expect(
      page.getByText(
        'Angles in a URL are in degrees, whatever the unit shown: angle=3.14159 is 3.14159°, that is 0.0548 rad.',
      ),
    ).toBeVisible();
    await expect(angle(page, 'θ', 'rad')).toHaveValue('0.0548');
    await page.getByRole('link', { name: 'Did you mean 3.14159 rad = 180.00°?' }).click();
    await expect(angle(page, 'θ', 'rad')).toHaveValue('3.1416');
    await expect(page).toHaveURL(/angle=179\.999847960504\d*(&|$)/);
    await expect(page.getByText('Angles in a URL are in degrees')).toHaveCount(0); // 180° is not asked about
  });
  test('90 typed in radians: the same angle as 2.0354 rad, or did you mean 90°? A button takes it', async ({
    page,
  }) => {
    await page.goto('axis-angle/?lang=en&angle=30&units=rad');
    const theta = angle(page, 'θ', 'rad');
    await theta.fill('90');
    await theta.press('Enter');
    await expect(page.getByText('Did you mean 90° (1.5708 rad)?')).toBeVisible();
    await page.getByRole('button', { name: 'Use 90°' }).click();
    await expect(theta).toHaveValue('1.5708');
    await expect(page).toHaveURL(/angle=90(&|$)/);
  });
  test('3.1416 typed in degrees: did you mean π rad = 180°? A button takes it', async ({ page }) => {
    await page.goto('axis-angle/?lang=en&angle=30');
    const theta = angle(page, 'θ');
    await theta.fill('3.1416');
    await theta.press('Enter');
    await expect(page.getByText('Did you mean π rad = 180°?')).toBeVisible();
    await page.getByRole('button', { name: 'Use π rad' }).click();
    await expect(theta).toHaveValue('180.00');
    await expect(page).toHaveURL(/angle=180(&|$)/);
  });
  test('1e300 rad is reduced exactly: 4.0993 rad, not 3.0718', async ({ page }) => {
    await page.goto('axis-angle/?lang=en&angle=30&units=rad');
    const theta = angle(page, 'θ', 'rad');
    await theta.fill('1e300');
    await theta.press('Enter');
    await expect(page.getByText('1e300 rad is the same angle as 4.0993 rad.')).toBeVisible();
    await expect(theta).toHaveValue(/^(4\.0993|-2\.1839)$/); // as the page shows it, within its range
  });
});
