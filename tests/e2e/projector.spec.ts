/**
 * `display=projector` (issue 23, item 4) on every registered page, at a projector's 1024×768 and 1280×720, in
 * French (the longer text): type at least 1.2× the normal one, the 3D view at least 45 % of the window as the page
 * opens, no sideways scroll, axe clean; the header's switch, remembered across a reload and another page, and
 * the URL's display= winning over it; an embed following its URL only; the embed builder's projector option.
 */
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { registry } from './registry';

/** The registered pages with no 3D view: type and no sideways scroll only. */
const NO_VIEW = ['exercises', 'lecturer'];
const SIZES = [
  { width: 1024, height: 768 },
  { width: 1280, height: 720 },
] as const;

/** The body's type, the document's sideways overflow, and the share of the window the 3D view covers, in sight. */
function measure(page: Page) {
  return page.evaluate(() => {
    const view = document.querySelector('.viewport')?.getBoundingClientRect();
    const seen = view
      ? Math.max(0, Math.min(view.right, innerWidth) - Math.max(view.left, 0)) *
        Math.max(0, Math.min(view.bottom, innerHeight) - Math.max(view.top, 0))
      : 0;
    return {
      fontPx: parseFloat(getComputedStyle(document.body).fontSize),
      overflowPx: document.documentElement.scrollWidth - document.documentElement.clientWidth,
      viewShare: seen / (innerWidth * innerHeight),
      views: document.querySelectorAll('.viewport').length,
    };
  });
}

test('the pages measured here are the registered ones', () => {
  expect(registry.ids.length).toBeGreaterThan(NO_VIEW.length);
  for (const id of NO_VIEW) expect(registry.ids).toContain(id);
});

// in French, whose longer words and numbers (decimal commas, « ») are the harder fit; the switch is tested in both
for (const id of registry.ids) {
  for (const lang of ['fr'] as const) {
    test(`${id}, ${lang}: type ≥ 1.2×, the view ≥ 45 % of 1024×768 and of 1280×720, no sideways scroll, axe clean`, async ({
      page,
    }) => {
      test.setTimeout(90_000); // two sizes and axe, on a software renderer
      await page.setViewportSize(SIZES[0]);
      await page.goto(`${id}/?lang=${lang}&display=projector`);
      await expect(page.locator('body')).toHaveClass(/projector/);
      // the normal type: the same page without the class the projector's styles follow
      const normalFontPx = await page.evaluate(() => {
        document.body.classList.remove('projector');
        const px = parseFloat(getComputedStyle(document.body).fontSize);
        document.body.classList.add('projector');
        return px;
      });
      for (const size of SIZES) {
        await page.setViewportSize(size);
        await page.evaluate(() => window.scrollTo(0, 0));
        await expect
          .poll(async () => {
            const m = await measure(page);
            return {
              bigger: m.fontPx >= 1.2 * normalFontPx,
              noSidewaysScroll: m.overflowPx <= 0,
              hasView: m.views > 0,
              viewShareAtLeast45: m.viewShare >= 0.45,
            };
          }, `${size.width}×${size.height}`)
          .toEqual({
            bigger: true,
            noSidewaysScroll: true,
            hasView: !NO_VIEW.includes(id),
            viewShareAtLeast45: !NO_VIEW.includes(id),
          });
      }
      await page.setViewportSize(SIZES[0]);
      const results = await new AxeBuilder({ page }).exclude('iframe').analyze();
      const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
      expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`)).toEqual([]);
    });
  }
}

const isProjector = (page: Page) => page.evaluate(() => document.body.classList.contains('projector'));

for (const { lang, nav, screen, projector } of [
  { lang: 'en', nav: 'Display', screen: 'Screen', projector: 'Projector' },
  { lang: 'fr', nav: 'Affichage', screen: 'Écran', projector: 'Projecteur' },
] as const) {
  test(`${lang}: the header's switch sets the display, remembered across a reload and on another page; the URL's display= wins`, async ({
    page,
  }) => {
    test.setTimeout(120_000); // eleven loads
    await page.goto(`euler/?lang=${lang}&euler=10,20,30`);
    const switchNav = page.getByRole('navigation', { name: nav });
    await expect(switchNav.getByRole('link', { name: screen })).toHaveAttribute('aria-current', 'true');
    await switchNav.getByRole('link', { name: projector }).click();
    await expect(page).toHaveURL(/display=projector/);
    await expect(page).toHaveURL(/euler=10,20,30/); // the state kept
    expect(await isProjector(page)).toBe(true);
    await expect(page.getByRole('navigation', { name: nav }).getByRole('link', { name: projector })).toHaveAttribute(
      'aria-current',
      'true',
    );
    await page.reload();
    expect(await isProjector(page)).toBe(true);
    // another page, by a link that names no display: the remembered one
    await page.goto(`camera/?lang=${lang}`);
    expect(await isProjector(page)).toBe(true);
    await expect(page).toHaveURL(/display=projector/); // what is shown is what a copied link shows
    // the URL's display= wins, and stays through a reload
    await page.goto(`camera/?lang=${lang}&display=normal`);
    expect(await isProjector(page)).toBe(false);
    await page.reload();
    expect(await isProjector(page)).toBe(false);
    await expect(page).toHaveURL(/display=normal/);
    // a link into another page from here names no display: the remembered projector, untouched by the URL
    await page.goto(`exercises/?lang=${lang}`);
    expect(await isProjector(page)).toBe(true);
    await page.goto(`./?lang=${lang}`); // the gallery too
    expect(await isProjector(page)).toBe(true);
    // an embed shows its URL's display only
    await page.goto(`euler/?lang=${lang}&embed=1`);
    expect(await isProjector(page)).toBe(false);
    await page.goto(`euler/?lang=${lang}&embed=1&display=projector`);
    expect(await isProjector(page)).toBe(true);
    // back to the screen: remembered too
    await page.goto(`euler/?lang=${lang}`);
    await page.getByRole('navigation', { name: nav }).getByRole('link', { name: screen }).click();
    await expect(page).toHaveURL(/display=normal/);
    expect(await isProjector(page)).toBe(false);
    await page.goto(`camera/?lang=${lang}`);
    expect(await isProjector(page)).toBe(false);
  });
}

test('a compact embed with display=projector (a lecturer’s slide at 1024×576): bolder labels, its type and its height kept, no sideways scroll', async ({
  page,
}) => {
  test.setTimeout(120_000); // ten pages
  await page.setViewportSize({ width: 1024, height: 576 });
  for (const id of registry.ids.filter((i) => !NO_VIEW.includes(i))) {
    await page.goto(`${id}/?lang=fr&embed=1&panels=compact&display=projector`);
    await expect(page.locator('body'), id).toHaveClass(/projector/);
    await expect(page.locator('.axis-label:visible').first(), id).toHaveCSS('font-weight', '700');
    const shown = await page.evaluate(() => {
      const read = () => ({
        fontPx: parseFloat(getComputedStyle(document.body).fontSize),
        heightPx: document.documentElement.scrollHeight,
        overflowPx: document.documentElement.scrollWidth - document.documentElement.clientWidth,
      });
      const projector = read();
      document.body.classList.remove('projector');
      const normal = read();
      document.body.classList.add('projector');
      return { projector, normal };
    });
    // as tall as the normal one but for its 2 px borders
    expect({
      id,
      fontPx: shown.projector.fontPx,
      overflowPx: shown.projector.overflowPx,
      taller: shown.projector.heightPx - shown.normal.heightPx <= 12,
    }).toEqual({ id, fontPx: shown.normal.fontPx, overflowPx: 0, taller: true });
  }
});

test('the embed builder’s projector option: the preview and the code carry display=projector', async ({ page }) => {
  test.setTimeout(60_000);
  await page.goto('lecturer/?lang=en&page=euler');
  const builder = page.getByRole('region', { name: 'Embed builder' });
  const option = builder.getByLabel(/^Projector: larger type/);
  await expect(option).not.toBeChecked();
  await expect(builder.locator('pre')).not.toContainText('display=');
  await option.check();
  await expect(page).toHaveURL(/edisplay=projector/);
  await expect(builder.locator('pre')).toContainText('display=projector');
  await expect(page.frameLocator('.builder-frame').locator('body')).toHaveClass(/projector/);
  await page.reload();
  await expect(page.getByRole('region', { name: 'Embed builder' }).getByLabel(/^Projector: larger type/)).toBeChecked();
  await option.uncheck();
  await expect(builder.locator('pre')).not.toContainText('display=');
  await expect(page.frameLocator('.builder-frame').locator('body')).not.toHaveClass(/projector/);
});
