/** The exercises page: solving by typing the answer read from the page's own statement, mistakes named, hints, sheets, print, progress. */
import { Matrix3, Matrix4, Euler } from 'three';
import AxeBuilder from '@axe-core/playwright';
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';

const DEG = Math.PI / 180;
const nums = (s: string) => (s.match(/-?\d+(?:\.\d+)?/g) ?? []).map(Number);
/** The TeX of the statement (KaTeX keeps it in a MathML annotation), once typeset. */
async function statementTex(page: Page): Promise<string> {
  await expect(page.locator('.ex-statement .tex[data-pending]')).toHaveCount(0);
  const tex = (await page.locator('.ex-statement annotation[encoding="application/x-tex"]').allTextContents()).join(
    ' ',
  );
  return tex.replace(/\{,\}/g, '.').replace(/;/g, ','); // French: decimal comma, ' ; ' between numbers
}
const prose = (page: Page) => page.locator('.ex-statement').first().innerText();
const tuples = (tex: string) =>
  [...tex.matchAll(/\(([^()]*)\)/g)]
    .map((m) => m[1]!)
    .filter((s) => /^[\s\d.,\\-]+$/.test(s))
    .map(nums);
const pmatrices = (tex: string) =>
  [...tex.matchAll(/\\begin\{pmatrix\}(.*?)\\end\{pmatrix\}/g)].map((m) => m[1]!.split('\\\\').map(nums));
const qmul = ([x1, y1, z1, w1]: number[], [x2, y2, z2, w2]: number[]) => [
  w1! * x2! + x1! * w2! + y1! * z2! - z1! * y2!,
  w1! * y2! - x1! * z2! + y1! * w2! + z1! * x2!,
  w1! * z2! + x1! * y2! - y1! * x2! + z1! * w2!,
  w1! * w2! - x1! * x2! - y1! * y2! - z1! * z2!,
];
const cross = (a: number[], b: number[]) => [
  a[1]! * b[2]! - a[2]! * b[1]!,
  a[2]! * b[0]! - a[0]! * b[2]!,
  a[0]! * b[1]! - a[1]! * b[0]!,
];
const dot = (a: number[], b: number[]) => a.reduce((s, x, i) => s + x * b[i]!, 0);
const row = (values: number[]) => values.map((x) => x.toFixed(5)).join(', ');

/** One exercise of each answer kind, with its right answer computed here from the statement's numbers. */
const SOLVERS: Record<string, { id: string; solve(page: Page): Promise<Record<string, string>> }> = {
  number: {
    id: 'gimbal-lock',
    async solve(page) {
      const conv = /convention (\w{3})/.exec(await prose(page))![1]!;
      return { 'Answer (°)': new Set(conv.toUpperCase()).size === 3 ? '90' : '0' };
    },
  },
  vec3: {
    id: 'rodrigues',
    async solve(page) {
      const tex = await statementTex(page);
      const [v, axis] = tuples(tex) as [number[], number[]];
      const n = axis.map((x) => x / Math.hypot(...axis)); // written (1, 2, 2)/3 or as it is
      const th = Number(/\\theta = (-?[\d.]+)\^\\circ/.exec(tex)![1]) * DEG;
      const nxv = cross(n, v),
        nv = dot(n, v);
      return {
        'Vector (x, y, z)': row(
          v.map((x, i) => x * Math.cos(th) + nxv[i]! * Math.sin(th) + n[i]! * nv * (1 - Math.cos(th))),
        ),
      };
    },
  },
  quat: {
    id: 'quat-product',
    async solve(page) {
      const [q1, q2] = tuples(await statementTex(page)) as [number[], number[]];
      return { 'Quaternion [x, y, z, w], scalar w last': row(qmul(q1, q2)) };
    },
  },
  mat3: {
    id: 'normal-matrix',
    async solve(page) {
      const [M] = pmatrices(await statementTex(page)) as [number[][]];
      const N = new Matrix3()
        .set(...(M.flat() as [number, number, number, number, number, number, number, number, number]))
        .invert()
        .transpose();
      const e = N.elements; // column-major
      return {
        'Row 1': row([e[0]!, e[3]!, e[6]!]),
        'Row 2': row([e[1]!, e[4]!, e[7]!]),
        'Row 3': row([e[2]!, e[5]!, e[8]!]),
      };
    },
  },
  mat4: {
    id: 'rotate-about-point',
    async solve(page) {
      const [R, p0] = pmatrices(await statementTex(page)) as [number[][], number[][]];
      const p = p0.flat();
      const t = p.map((x, i) => x - dot(R[i]!, p));
      return {
        'Row 1': row([...R[0]!, t[0]!]),
        'Row 2': row([...R[1]!, t[1]!]),
        'Row 3': row([...R[2]!, t[2]!]),
        'Row 4': '0, 0, 0, 1',
      };
    },
  },
  euler: {
    id: 'matrix-to-euler',
    async solve(page) {
      const [R] = pmatrices(await statementTex(page)) as [number[][]];
      const conv = /convention (\w{3})/.exec(await prose(page))![1]!;
      // three.js orders are intrinsic (R = R_A R_B R_C); an extrinsic abc is the intrinsic CBA
      const order = (conv === conv.toUpperCase() ? conv : [...conv.toUpperCase()].reverse().join('')) as 'XYZ';
      const m = new Matrix4().set(
        ...([...R[0]!, 0, ...R[1]!, 0, ...R[2]!, 0, 0, 0, 0, 1] as Parameters<Matrix4['set']>),
      );
      const e = new Euler().setFromRotationMatrix(m, order);
      const angle = (axis: string) => (e[axis.toLowerCase() as 'x'] / DEG).toFixed(4);
      return Object.fromEntries([...conv].map((axis, i) => [`${'αβγ'[i]}, about ${axis} (°)`, angle(axis)]));
    },
  },
  axisAngle: {
    id: 'quat-to-axis-angle',
    async solve(page) {
      const q = tuples(await statementTex(page)).find((t) => t.length === 4)!;
      const half = Math.acos(Math.max(-1, Math.min(1, q[3]!)));
      return {
        'Unit axis n (x, y, z)': row(q.slice(0, 3).map((x) => x / Math.sin(half))),
        'Angle θ (°)': ((2 * half) / DEG).toFixed(4),
      };
    },
  },
  expression: { id: 'rotate-about-point-expr', solve: async () => ({ Expression: '[R, p0 - R*p0; 0, 1]' }) },
};
const KIND_LABEL: Record<string, string> = {
  number: 'a number',
  vec3: 'a vector',
  quat: 'a quaternion',
  mat3: 'a 3×3 matrix',
  mat4: 'a 4×4 matrix',
  euler: 'Euler angles',
  axisAngle: 'an axis and an angle',
  expression: 'an expression',
};

async function fill(page: Page, values: Record<string, string>) {
  for (const [name, value] of Object.entries(values))
    await page.getByRole('textbox', { name, exact: true }).fill(value);
}
const verdict = (page: Page) => page.locator('.ex-verdict').first();

test('every answer kind on the list has a solver here', async ({ page }) => {
  await page.goto('exercises/?lang=en');
  const kinds = new Set((await page.locator('.ex-kind').allTextContents()).map((s) => s.replace('answer: ', '')));
  expect([...kinds].filter((k) => !Object.values(KIND_LABEL).includes(k))).toEqual([]);
});

for (const [kind, { id, solve }] of Object.entries(SOLVERS)) {
  for (const seed of [1, 2]) {
    test(`${kind}: ${id} seed ${seed}, solved by typing the answer read from its statement`, async ({
      page,
      consoleErrors,
    }) => {
      await page.goto(`exercises/?lang=en&ex=${id}&seed=${seed}`);
      await expect(page.locator('.ex-card h2').first()).not.toHaveText(id); // its text has landed
      await fill(page, await solve(page));
      await page.getByRole('button', { name: 'Check' }).click();
      await expect(verdict(page)).toHaveText(/^✓ Correct\. Checked/);
      await expect(page.getByText(`Solved for seed ${seed}.`)).toBeVisible();
      expect(consoleErrors).toEqual([]);
    });
  }
}

test('a transposed matrix and a reversed product are named; Enter checks; a bad field stops the check', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en&ex=rotate-about-point&seed=3');
  const right = await SOLVERS.mat4!.solve(page);
  const rows = Object.values(right).map(nums);
  const transposed = rows.map((_, i) => rows.map((r) => r[i]!));
  await fill(page, Object.fromEntries(transposed.map((r, i) => [`Row ${i + 1}`, row(r)])));
  await page.getByRole('textbox', { name: 'Row 4' }).press('Enter');
  await expect(verdict(page)).toHaveText(/^✗ Not yet\. This is the transpose of the right matrix/);
  await page.getByRole('textbox', { name: 'Row 2' }).fill('1, 2, x');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.getByRole('textbox', { name: 'Row 2' })).toHaveAttribute('aria-invalid', 'true');
  await expect(verdict(page)).toBeHidden();

  await page.goto('exercises/?lang=fr&ex=quat-product&seed=3');
  const [q1, q2] = tuples(await statementTex(page)) as [number[], number[]];
  const field = page.getByRole('textbox', { name: 'Quaternion [x ; y ; z ; w], partie réelle w en dernier' });
  await field.fill(
    qmul(q2, q1)
      .map((x) => x.toFixed(5).replace('.', ','))
      .join(' ; '),
  );
  await field.press('Enter');
  await expect(verdict(page)).toHaveText(/^✗ Pas encore\. Les facteurs sont multipliés dans l’autre ordre/);
});

test('partial credit: two entries off are marked and said, the score shown and kept as the best (EN, FR, gallery)', async ({
  page,
  consoleErrors,
}) => {
  let credit = 0;
  for (const [lang, name, said] of [
    ['en', 'Row', 'Row 2: entries 1 and 3 are off.'],
    ['fr', 'Ligne', 'Ligne 2 : coefficients 1 et 3 faux.'],
  ] as const) {
    await page.goto(`exercises/?lang=${lang}&ex=rotate-about-point&seed=3`);
    const rows = Object.values(await SOLVERS.mat4!.solve(page)).map(nums);
    // the entries an answer of zeros has right too (the last row's 0 0 0 among them) are not credited: counted here
    const free = rows.flat().filter((x) => Math.abs(x) <= 1e-3).length;
    expect(free).toBeGreaterThanOrEqual(3);
    credit = (14 - free) / (16 - free);
    const percent = Math.round(100 * credit);
    const pc = lang === 'fr' ? `${percent}\u202f%` : `${percent}%`;
    const score =
      lang === 'fr'
        ? `Note : ${14 - free}/${16 - free} (${pc}) : 14 coefficients justes sur 16, moins les ${free} qu’une réponse de zéros aurait justes.`
        : `Score: ${14 - free}/${16 - free} (${pc}): 14 of the 16 entries right, less the ${free} that an answer of zeros would have right.`;
    rows[1] = rows[1]!.map((x, j) => (j === 0 || j === 2 ? x + 1 : x));
    const typed = (r: number[]) =>
      lang === 'fr'
        ? row(r)
            .replace(/\./g, ',')
            .replace(/, (?=-?\d)/g, ' ; ')
        : row(r);
    await fill(page, Object.fromEntries(rows.map((r, i) => [`${name} ${i + 1}`, typed(r)])));
    await page.getByRole('textbox', { name: `${name} 4`, exact: true }).press('Enter');
    await expect(verdict(page)).toContainText(said);
    await expect(verdict(page)).toContainText(score);
    await expect(page.getByRole('textbox', { name: `${name} 2`, exact: true })).toHaveAttribute('aria-invalid', 'true');
    for (const other of [1, 3, 4])
      await expect(page.getByRole('textbox', { name: `${name} ${other}`, exact: true })).not.toHaveAttribute(
        'aria-invalid',
      );
    await expect(page.locator('.ex-off-grid .off')).toHaveCount(2);
    await expect(page.locator('.ex-solved')).toContainText(pc);
    if (lang === 'en') {
      const { violations } = await new AxeBuilder({ page }).include('.ex-card').analyze(); // the marks: axe clean
      expect(violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual([]);
    }
  }
  await page.goto('./?lang=fr');
  const all = Math.round((100 * credit) / 29); // the best of one exercise over the 29, none other checked
  await expect(page.locator('.ex-score-all')).toHaveText(
    new RegExp(`^Note sur l’ensemble des exercices .*: ${all}\u202f%\\.$`),
  );
  expect(consoleErrors).toEqual([]);
});

test('hints one at a time, the solution, and the concept link to a page that loads with no notice', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('exercises/?lang=en&ex=rodrigues&seed=5');
  await page
    .getByRole('button', { name: 'Show hint 1 of 3' })
    .or(page.getByRole('button', { name: 'Show hint 1 of 2' }))
    .click();
  await expect(page.locator('.ex-hints li')).toHaveCount(1);
  await expect(page.locator('.ex-hints li').first()).toContainText(/^Hint 1 of [23]/);
  await page.getByRole('button', { name: /Show hint 2 of/ }).click();
  await expect(page.locator('.ex-hints li')).toHaveCount(2);
  const solution = page.getByRole('list', { name: 'Solution' });
  await expect(solution).toBeHidden();
  await page.getByRole('button', { name: 'Show the solution' }).click();
  await expect(solution).toBeVisible();
  expect(await solution.locator('li').count()).toBeGreaterThan(0);
  await page.getByRole('link', { name: /^See it on the “.+” page$/ }).click();
  await expect(page).toHaveURL(/\/axis-angle\/\?.*lang=en/);
  await expect(page.getByRole('heading', { level: 1, name: 'Axis-angle & Rodrigues' })).toBeVisible();
  await expect(page.locator('.notice')).toHaveCount(0);
  expect(consoleErrors).toEqual([]);
});

test('typed work survives a reload and a language switch', async ({ page }) => {
  await page.goto('exercises/?lang=en&ex=quat-product&seed=4');
  await page.getByRole('textbox', { name: 'Quaternion [x, y, z, w], scalar w last' }).fill('0.5, -0.25, 0, 1');
  await page.reload();
  await expect(page.getByRole('textbox', { name: 'Quaternion [x, y, z, w], scalar w last' })).toHaveValue(
    '0.5, -0.25, 0, 1',
  );
  await page.getByRole('link', { name: 'FR' }).click();
  await expect(
    page.getByRole('textbox', { name: 'Quaternion [x ; y ; z ; w], partie réelle w en dernier' }),
  ).toHaveValue('0,5 ; -0,25 ; 0 ; 1');
});

test('the sheet builder: picked order, moved, a seed; its link opens the exercises in that order; the print view', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en');
  for (const id of ['quat-product', 'rodrigues', 'normal-matrix']) {
    await page
      .locator('.ex-list li')
      .filter({ has: page.locator(`a[href*="ex=${id}&"]`) })
      .getByRole('checkbox')
      .check();
  }
  const order = page.getByRole('list', { name: 'The sheet, in order' });
  const titles = await order.locator('.ex-order-title').allTextContents();
  expect(titles).toHaveLength(3);
  await page.getByRole('button', { name: `Move “${titles[1]}” up` }).click();
  await expect(order.locator('.ex-order-title')).toHaveText([titles[1]!, titles[0]!, ...titles.slice(2)]);
  await page.getByLabel(/^Seed/).fill('17');
  await page.getByRole('link', { name: 'Open the sheet' }).click();
  await expect(page).toHaveURL(/sheet=[^&]+&seed=17/);
  await expect(page.locator('.ex-card h2')).toHaveText(
    [titles[1]!, titles[0]!, ...titles.slice(2)].map((t, i) => `Exercise ${i + 1}: ${t}`),
  );
  await expect(page.getByText(`0 of ${titles.length} solved on this sheet`)).toBeVisible();

  await page.getByRole('link', { name: 'Print view (with solutions)' }).click();
  await expect(page).toHaveURL(/print=1/);
  await expect(page.getByRole('button', { name: 'Print' })).toBeVisible();
  await page.emulateMedia({ media: 'print' });
  await expect(page.locator('header.site-header')).toBeHidden();
  await expect(page.locator('footer')).toBeHidden();
  expect(await page.locator('button:visible').count()).toBe(0);
  await expect(page.locator('.ex-statements .ex-print-item h3')).toHaveCount(titles.length);
  expect(await page.locator('.ex-solutions').evaluate((el) => getComputedStyle(el).breakBefore)).toBe('page');
  expect(await page.locator('.ex-solutions .ex-solution li').count()).toBeGreaterThan(titles.length);
});

test('unknown ex and sheet ids: a notice naming them, and the list', async ({ page, consoleErrors }) => {
  await page.goto('exercises/?lang=en&ex=<b>nope</b>');
  await expect(page.locator('.notice')).toContainText(
    'Ignored URL parameter “ex”: no exercise “<b>nope</b>”: the list of exercises is shown',
  );
  await expect(page.locator('b')).toHaveCount(0);
  await expect(page.getByRole('heading', { name: 'Every exercise, in the lecture’s order' })).toBeVisible();
  await page.goto('exercises/?lang=fr&sheet=foo,bar');
  await expect(page.locator('.notice')).toContainText(
    'Paramètre d’URL « sheet » ignoré : aucun exercice “foo”, “bar” : voici la liste des exercices',
  );
  await expect(page.getByRole('heading', { name: 'Tous les exercices, dans l’ordre du cours' })).toBeVisible();
  expect(consoleErrors).toEqual([]);
});

test('progress: a solved exercise is ticked on the list and counted in the gallery; reset asks first', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en&ex=gimbal-lock&seed=1');
  await fill(page, await SOLVERS.number!.solve(page));
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(verdict(page)).toHaveText(/^✓/);
  await page.getByRole('link', { name: '← All exercises' }).click();
  await expect(
    page
      .locator('.ex-list li')
      .filter({ has: page.getByRole('link', { name: /gimbal/i }) })
      .first()
      .locator('.ex-mark'),
  ).toBeVisible();
  await page.goto('?lang=en');
  const card = page.locator('.gallery li').filter({ has: page.getByRole('link', { name: 'Exercises' }) });
  await expect(card.getByText(/^1 of \d+ solved$/)).toBeVisible();
  await card.getByRole('button', { name: 'Reset progress' }).focus();
  await page.keyboard.press('Enter');
  await expect(card.getByRole('button', { name: 'Really reset? Press again' })).toBeVisible();
  await expect(card.getByText(/^1 of \d+ solved$/)).toBeVisible();
  await page.keyboard.press('Enter');
  await expect(card.getByText(/^0 of \d+ solved$/)).toBeVisible();
});

test('after a field error, the first click on Check checks (the message goes as the text becomes valid, not on blur)', async ({
  page,
}) => {
  for (const [id, name, bad, good] of [
    ['gimbal-lock', 'Answer (°)', 'abc', '0'],
    ['quat-product', 'Quaternion [x, y, z, w], scalar w last', '1, 2', '0, 0, 0, 1'],
  ] as const) {
    await page.goto(`exercises/?lang=en&ex=${id}&seed=1`);
    const field = page.getByRole('textbox', { name, exact: true });
    await field.fill(bad);
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    await field.fill(good);
    await expect(field).not.toHaveAttribute('aria-invalid', 'true'); // while typing, before any blur
    await page.getByRole('button', { name: 'Check' }).click();
    await expect(verdict(page)).toHaveText(/^[✓✗]/);
  }
});

test('at 1024×640, Enter in the last row of a 4×4 brings the verdict into view', async ({ page }) => {
  await page.setViewportSize({ width: 1024, height: 640 });
  await page.goto('exercises/?lang=en&ex=inverse-srt&seed=1');
  for (const n of [1, 2, 3]) await page.getByRole('textbox', { name: `Row ${n}` }).fill('1, 0, 0, 0');
  await page.getByRole('textbox', { name: 'Row 4' }).fill('0, 0, 0, 1');
  await page.getByRole('textbox', { name: 'Row 4' }).press('Enter');
  await expect(verdict(page)).toHaveText(/^[✓✗]/);
  await expect(verdict(page)).toBeInViewport({ ratio: 1 });
});

test('angles in degrees: no °/rad switch here, said once, units carried on links, angle fields take a unit', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en&ex=quat-to-axis-angle&seed=1&units=rad');
  await expect(page.getByRole('navigation', { name: 'Angles in' })).toHaveCount(0);
  await expect(page.getByText(/^Angles are in degrees, as in the lecture/)).toHaveCount(1);
  await expect(page.getByRole('link', { name: '← All exercises' })).toHaveAttribute('href', /units=rad/);
  const angle = page.getByRole('textbox', { name: 'Angle θ (°)' });
  for (const text of ['90°', '90 deg', '1.5708 rad', 'pi/2 rad']) {
    await angle.fill(text);
    await angle.press('Tab');
    await expect(angle, text).not.toHaveAttribute('aria-invalid', 'true');
  }
  await page.goto('exercises/?lang=en&ex=quat-to-axis-angle&seed=1');
  const right = await SOLVERS.axisAngle!.solve(page);
  const deg = Number(right['Angle θ (°)']);
  await fill(page, { ...right, 'Angle θ (°)': `${(deg * DEG).toFixed(6)} rad` });
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(verdict(page)).toHaveText(/^✓/);
  // a number that is an angle (where the gimbal locks) takes the units too
  await page.goto('exercises/?lang=en&ex=gimbal-lock&seed=1');
  const answer = page.getByRole('textbox', { name: 'Answer (°)' });
  const locking = (await SOLVERS.number!.solve(page))['Answer (°)']!;
  await answer.fill(locking === '90' ? 'pi/2 rad' : '0 rad');
  await answer.press('Enter');
  await expect(verdict(page)).toHaveText(/^✓/);
});

test('every unusable ex, seed, sheet or print value is said in a notice (FR/EN); a repeated id appears once and every count agrees', async ({
  page,
}) => {
  const cases: [string, RegExp][] = [
    ['lang=en&ex=nope', /Ignored URL parameter “ex”: no exercise “nope”/],
    [
      'lang=en&ex=rodrigues&seed=-5',
      /Ignored URL parameter “seed”: expected a whole number from 1 to 999999: seed 1 is shown/,
    ],
    [
      'lang=fr&ex=rodrigues&seed=0',
      /Paramètre d’URL « seed » ignoré : il faut un entier de 1 à 999999 : voici le tirage 1/,
    ],
    ['lang=en&ex=rodrigues&seed=1.5', /“seed”/],
    ['lang=en&sheet=', /“sheet”/],
    ['lang=fr&sheet=nope', /« sheet »/],
    ['lang=en&print=1', /“print”: the print view needs an exercise/],
    ['lang=en&ex=rodrigues&print=yes', /“print”/],
    ['lang=en&sheet=rodrigues,nope,rodrigues', /“rodrigues” is given more than once: it appears once/],
  ];
  for (const [query, notice] of cases) {
    await page.goto(`exercises/?${query}`);
    await expect(page.locator('.notice').filter({ hasText: notice }), query).toBeVisible();
  }
  await expect(page.getByRole('heading', { name: 'A sheet of 1 exercise, seed 1' })).toBeVisible();
  await expect(page.getByText('0 of 1 solved on this sheet')).toBeVisible();
  await expect(page.locator('.ex-card')).toHaveCount(1);
});

test('layout: the exercise first, its tools in its footer, no “Seed 3” heading; embedded, no way out to the list', async ({
  page,
}) => {
  await page.goto('exercises/?lang=en&ex=rodrigues&seed=3');
  await expect(page.locator('main h2').first()).toHaveText('Rodrigues’ formula');
  await expect(page.getByRole('heading', { name: /^Seed \d+$/ })).toHaveCount(0);
  const card = page.locator('.ex-card');
  await expect(card.getByRole('link', { name: 'New instance (other numbers)' })).toBeVisible();
  await expect(card.getByRole('link', { name: 'Print view (with solutions)' })).toBeVisible();
  const [check, tools] = await Promise.all([
    card.getByRole('button', { name: 'Check' }).boundingBox(),
    card.getByRole('link', { name: 'New instance (other numbers)' }).boundingBox(),
  ]);
  expect(tools!.y).toBeGreaterThan(check!.y);
  await page.goto('exercises/?lang=en&sheet=rodrigues,gimbal-lock&seed=3');
  await expect(page.locator('main h2').first()).toHaveText('A sheet of 2 exercises, seed 3');
  await expect(
    page.locator('.ex-sheet-head').getByRole('link', { name: 'New instance (other numbers)' }),
  ).toBeVisible();
  await page.goto('exercises/?lang=en&ex=rodrigues&seed=3&embed=1');
  await expect(page.getByRole('link', { name: '← All exercises' })).toHaveCount(0);
});

test('the concept link (which may show the answer) comes once answered or the solution opened', async ({ page }) => {
  await page.goto('exercises/?lang=en&ex=euler-to-matrix&seed=2');
  const concept = page.getByRole('link', { name: /^See it on the “.+” page$/ });
  await expect(concept).toHaveCount(0);
  await expect(
    page.getByText(/page shows it; its link comes once you have answered or opened the solution/),
  ).toBeVisible();
  await page.getByRole('button', { name: 'Show the solution' }).click();
  await expect(concept.first()).toBeVisible();
});

test('kept across a reload: the hints shown and the open solution; Back after New instance keeps the language', async ({
  page,
}) => {
  await page.goto('exercises/?lang=fr&ex=rodrigues&seed=6');
  await page.getByRole('button', { name: /^Afficher l’indice 1 sur/ }).click();
  await page.getByRole('button', { name: /^Afficher l’indice 2 sur/ }).click();
  await page.getByRole('button', { name: 'Voir le corrigé' }).click();
  await page.reload();
  await expect(page.locator('.ex-hints li')).toHaveCount(2);
  await expect(page.getByRole('list', { name: 'Corrigé' })).toBeVisible();
  await page.getByRole('link', { name: 'Nouveau tirage (d’autres nombres)' }).click();
  await expect(page).toHaveURL(/seed=(?!6&)\d+.*lang=fr/);
  await page.goBack();
  await expect(page).toHaveURL(/seed=6.*lang=fr/);
  await expect(page.getByRole('button', { name: 'Vérifier' })).toBeVisible();
});

test('print: a header with the title, the seed and a name/date line, room to answer under each statement', async ({
  page,
}) => {
  await page.goto('exercises/?lang=fr&sheet=rodrigues,rotate-about-point&seed=4&print=1');
  await page.emulateMedia({ media: 'print' });
  await expect(page.getByText('Feuille d’exercices : 2 exercices')).toBeVisible();
  await expect(page.locator('.ex-print-head').getByText('Tirage 4')).toBeVisible();
  await expect(page.getByText(/^Nom : _+ +Date : _+$/)).toBeVisible();
  const rooms = page.locator('.ex-statements .ex-answer-space');
  await expect(rooms).toHaveCount(2);
  const [vector, matrix] = await Promise.all([rooms.nth(0).boundingBox(), rooms.nth(1).boundingBox()]);
  expect(matrix!.height).toBeGreaterThan(vector!.height); // a 4×4 needs more room than a vector
  expect((await page.pdf()).length).toBeGreaterThan(1000);
});

test('embedded compact at 400 px: the card reflows at full size (no zoom), its answer field as wide as the card', async ({
  page,
}) => {
  await page.setViewportSize({ width: 400, height: 700 });
  await page.goto('exercises/?lang=en&ex=quat-product&seed=2&embed=1&panels=compact');
  await expect(page.locator('.ex-card')).toBeVisible();
  expect(await page.evaluate(() => document.documentElement.style.zoom)).toBe('');
  const fontPx = await page
    .locator('.ex-card p')
    .first()
    .evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
  expect(fontPx).toBeGreaterThanOrEqual(14);
  const field = await page.getByRole('textbox').first().boundingBox();
  const card = await page.locator('.ex-card').boundingBox();
  expect(field!.width).toBeGreaterThan(card!.width * 0.7);
});
