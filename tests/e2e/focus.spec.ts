/**
 * `?focus=<card id>` (issue 23, the slide map): the card is scrolled into the window, marked aria-current and
 * outlined, kept in a compact embed; a focus naming no card is a notice. And the ids the unit tests know
 * (tests/unit/card-ids.ts) are every page's own.
 */
import type { Page } from '@playwright/test';
import { test, expect, formulasTypeset } from './fixtures';
import { CARD_IDS } from '../unit/card-ids';
import { SLIDES } from '../../src/pages/lecturer/slides';

/**
 * The focused card's top in the upper half of the window (a compact embed's stage is `display: contents`: its
 * children's boxes).
 */
const inWindow = (page: Page, id: string) =>
  page.locator(`[data-card="${id}"]`).evaluate((el) => {
    const boxes = getComputedStyle(el).display === 'contents' ? [...el.children] : [el];
    const top = Math.min(...boxes.map((b) => b.getBoundingClientRect().top));
    return top >= 0 && top < window.innerHeight / 2;
  });

// the other pages' cards are checked as each loads (pages.spec.ts); the lecturer's page has no entry there
test('lecturer: its cards are the ids the unit tests check focus= against', async ({ page }) => {
  // not until `load`: that waits for the previews, each a whole page in an iframe (half a minute on a loaded machine)
  await page.goto('lecturer/?lang=en', { waitUntil: 'domcontentloaded' });
  await expect(page.locator('#demo [data-card]').first()).toBeAttached();
  const ids = await page
    .locator('#demo [data-card]')
    .evaluateAll((els) => els.map((el) => (el as HTMLElement).dataset.card));
  expect(ids).toEqual(CARD_IDS.lecturer);
});

test('every slide map row about a card carries its focus= in its open link, its preview and its embed code', async ({
  page,
  context,
}) => {
  test.setTimeout(90_000); // the lecturer page loads its first previews, each a whole page
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('lecturer/?lang=fr');
  const rows = await page.locator('.slide-row:not(.slide-empty)').evaluateAll((lis) =>
    lis.map((li) => ({
      open: li.querySelector<HTMLAnchorElement>('.slide-actions a')!.href,
      preview: li.querySelector<HTMLElement>('.slide-preview')!.dataset.src!,
    })),
  );
  const shown = SLIDES.filter((s) => s.page);
  expect(rows).toHaveLength(shown.length);
  for (const [i, row] of rows.entries())
    for (const href of [row.open, row.preview])
      expect(new URL(href).searchParams.get('focus'), href).toBe(shown[i]!.focus ?? null);
  // the copied embed code is the preview's compact page
  const row = page.locator('.slide-row').filter({ hasText: 'Correspondence quaternion et matrices' });
  await row.getByRole('button', { name: /code d’intégration de la diapositive/ }).click();
  await expect(row.getByText('Copié.')).toBeVisible();
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(code).toContain('focus=matrix');
  expect(code).toContain('panels=compact');
});

/** Each page's first slide about a card: its link and its compact embed, as a lecturer opens them. */
const firstOnEachPage = SLIDES.filter((s, i) => s.focus && SLIDES.findIndex((o) => o.focus && o.page === s.page) === i);
for (const slide of firstOnEachPage)
  test(`${slide.page}: “${slide.en}” opens on its card ${slide.focus}, in the window, marked, compact too`, async ({
    page,
  }) => {
    const focus = slide.focus!;
    const query = new URLSearchParams({ ...slide.query, lang: 'fr', focus });
    for (const [suffix, size] of [
      ['', { width: 1280, height: 800 }],
      ['&embed=1&panels=compact', { width: 1024, height: 576 }],
    ] as const) {
      await page.setViewportSize(size);
      await page.goto(`${slide.page}/?${query}${suffix}`);
      const card = page.locator(`[data-card="${focus}"]`);
      await expect(card).toHaveAttribute('aria-current', 'true');
      await expect(card).toBeVisible();
      await expect.poll(() => inWindow(page, focus)).toBe(true);
      await expect(page.locator('.notice')).toHaveCount(0);
    }
  });

test('the issue’s example: R(q) 4500 px down comes into the window, outlined; its compact embed shows it', async ({
  page,
}) => {
  const slide = SLIDES.find((s) => s.fr === 'Correspondence quaternion et matrices de rotation')!;
  const query = new URLSearchParams({ ...slide.query, lang: 'en', focus: 'matrix' });
  await page.goto(`quaternions/?${query}`);
  const card = page.locator('[data-card="matrix"]');
  await expect(card).toHaveAttribute('aria-current', 'true');
  await expect.poll(() => inWindow(page, 'matrix')).toBe(true);
  expect(await page.evaluate(() => window.scrollY)).toBeGreaterThan(1000);
  const outline = await card.evaluate((el) => getComputedStyle(el).outlineStyle);
  expect(outline).toBe('solid');
  // the other cards are not marked; the URL keeps the focus as the state changes
  await expect(page.locator('#demo [aria-current]')).toHaveCount(1);
  await expect.poll(() => new URL(page.url()).searchParams.get('focus')).toBe('matrix');

  await page.setViewportSize({ width: 1024, height: 576 });
  await page.goto(`quaternions/?${query}&embed=1&panels=compact`);
  await expect(card).toBeVisible(); // secondary, hidden in a compact embed unless focused
  await expect(page.locator('[data-card="algebra"]')).toBeHidden();
  await expect.poll(() => inWindow(page, 'matrix')).toBe(true);
  // beside the 3D view, which stays in the frame
  const view = await page.locator('.viewport').first().boundingBox();
  const box = (await card.boundingBox())!;
  expect(box.x).toBeGreaterThan(view!.x + view!.width - 1);
  expect(view!.y + view!.height).toBeGreaterThan(0);
  // the page is the frame's height: a focused card taller than the room beside the view scrolls in its column
  expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(576);
});

test('in reduced motion the page jumps to the card, with no smooth scroll', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto('quaternions/?lang=en&focus=matrix');
  // the first scrolled frame already has the card at the top (a smooth scroll would show it thousands of px below);
  // formulas typeset later above it move the page, not the card (scroll anchoring)
  const top = await page.evaluate(
    () =>
      new Promise<number>((resolve) => {
        const check = () =>
          window.scrollY > 0
            ? resolve(document.querySelector('[data-card="matrix"]')!.getBoundingClientRect().top)
            : requestAnimationFrame(check);
        check();
      }),
  );
  expect(top).toBeGreaterThanOrEqual(0);
  expect(top).toBeLessThan(100);
});

test('a part of a card group is reachable: the euler stage’s lock readout', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('euler/?lang=en&euler=30,90,20&focus=lock-readout');
  await expect(page.locator('[data-card="lock-readout"]')).toHaveAttribute('aria-current', 'true');
  await expect.poll(() => inWindow(page, 'lock-readout')).toBe(true);
});

for (const lang of ['en', 'fr'] as const)
  test(`${lang}: a focus naming no card is a notice with the page's ids, and leaves the links`, async ({ page }) => {
    await page.goto(`euler/?lang=${lang}&focus=R-q`);
    const notice = page.locator('.notice');
    await expect(notice).toHaveCount(1);
    await expect(notice).toContainText(
      lang === 'en'
        ? 'no card of this page is called “R-q”; its cards: stage, gimbal-view'
        : 'aucune carte de cette page',
    );
    await expect(notice).toContainText('factors, try-lost, lecture, paths');
    await expect(page.locator('#demo [aria-current]')).toHaveCount(0);
    await expect.poll(() => new URL(page.url()).searchParams.has('focus')).toBe(false);
    expect(await page.evaluate(() => window.scrollY)).toBe(0);
  });

test('the first Euler slide’s card: Rx, Ry, Rz written out and at the state’s angles, and their product', async ({
  page,
}) => {
  await page.goto('euler/?lang=en&conv=XYZ&euler=40,30,20&focus=factors');
  await formulasTypeset(page);
  const card = page.locator('[data-card="factors"]');
  const tex = await card.locator('annotation').first().textContent();
  for (const factor of [
    'R_x(\\alpha)',
    'R_y(\\beta)',
    'R_z(\\gamma)',
    'R &= R_x(\\alpha)\\,R_y(\\beta)\\,R_z(\\gamma)',
  ])
    expect(tex).toContain(factor);
  // cos 40° = 0.766, sin 30° = 0.500, cos 20° = 0.940: each factor at its own angle
  for (const entry of ['0.766', '-0.643', '0.866', '0.940', '-0.342']) expect(tex).toContain(entry);
  await expect(card).toContainText('Rx(α) Ry(β) Rz(γ)');
  await expect(card).toContainText('α = 40.0°, β = 30.0°, γ = 20.0°');
  // another convention: its own three factors, in its order
  await page.goto('euler/?lang=en&conv=ZXZ&euler=40,30,20&focus=factors');
  await formulasTypeset(page);
  expect(await card.locator('annotation').first().textContent()).toContain(
    'R &= R_z(\\alpha)\\,R_x(\\beta)\\,R_z(\\gamma)',
  );
});

// the newcomer review of issue 24: the browser restored the offset before the formulas and cards below had their height
test('a reload and Back come back to the card the reader was at, at the same height in the window', async ({
  page,
}) => {
  test.setTimeout(90_000); // three loads of a long page
  await page.goto('interpolation/?lang=en');
  const heading = page.getByRole('heading', { name: 'The numbers at t' });
  await heading.scrollIntoViewIfNeeded();
  await formulasTypeset(page);
  await page.evaluate(() => window.scrollBy(0, -150)); // the card a little below the window's top
  const topOf = () => heading.evaluate((el) => Math.round(el.getBoundingClientRect().top));
  const before = await topOf();
  expect(before).toBeGreaterThan(100);
  await page.reload();
  await expect.poll(async () => Math.abs((await topOf()) - before)).toBeLessThanOrEqual(2);
  await page.goto('euler/?lang=en');
  await page.goBack();
  await expect.poll(async () => Math.abs((await topOf()) - before)).toBeLessThanOrEqual(2);
});
