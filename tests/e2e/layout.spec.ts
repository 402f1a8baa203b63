/**
 * Every page's layout at the sizes it meets (issue 23, items 5–6): a short laptop
 * or a lecture hall's projector at 1024×640, a phone at 390×844; in both languages (French is longer).
 * Nothing scrolls sideways or leaves its card, the 3D view keeps a usable size and shape and stays in sight while
 * the page scrolls, a scrolling readout never hides a control, and an inset's title never covers its drawing.
 */
import type { Page } from '@playwright/test';
import { test, expect, formulasTypeset } from './fixtures';
import { registry } from './registry';

// 1280×800, every other spec's size, is the reference those check; here the two the issue found cramped
const SIZES = [
  { width: 1024, height: 640 },
  { width: 390, height: 844 },
] as const;
/** The one-column layout's widest window (styles.css: `@media (max-width: 820px)`). */
const ONE_COLUMN_PX = 820;
/**
 * The view's shape in two columns: from 4:3 (its own) to 16:9 (the widest that slides and screens use; a wider view
 * is a letterbox where a body seen from the side no longer fits), a pixel of rounding either way; and at least 40 % of
 * the window's width (the view's column is about half the page beside the controls).
 */
const ASPECT = { min: 4 / 3 - 0.01, max: 16 / 9 + 0.01 };
const MIN_WIDTH_SHARE = 0.4;
/** A page whose stage card must show its formulas whole lets its view go wider, with its reason. */
const WIDEST: Readonly<Record<string, { aspect: number; why: string }>> = {
  transforms: { aspect: 2.25, why: 'its steps card shows its formulas whole (transforms.spec.ts): 485×220 in French' },
};
/** On a phone the view is the page's width (its margins aside) and about a third of its height, never a sliver. */
const PHONE_MIN_HEIGHT_PX = 200;
/** More states of a page than its default: each loaded in turn (the stage's own selectors are tried on each). */
const STATES: Readonly<Record<string, readonly string[]>> = {
  exercises: ['id=euler-to-matrix&seed=7'],
};

async function open(page: Page, id: string, lang: string, state = ''): Promise<void> {
  await page.goto(`${id}/?lang=${lang}${state ? `&${state}` : ''}`, { waitUntil: 'load' });
  await page.evaluate(() => document.fonts.ready);
  await formulasTypeset(page);
}

/** What sticks out sideways: the page itself, and each element past its card's sides (not inside a scroll box of its own). */
function sidewaysOverflow(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const found: string[] = [];
    const root = document.documentElement;
    if (root.scrollWidth > root.clientWidth) found.push(`the page: ${root.scrollWidth} px in ${root.clientWidth}`);
    const clips = (el: Element) => /auto|scroll|hidden|clip/.test(getComputedStyle(el).overflowX);
    const name = (el: Element) => `${el.tagName.toLowerCase()}${el.className ? `.${String(el.className)}` : ''}`;
    for (const card of document.querySelectorAll('.card')) {
      const box = card.getBoundingClientRect();
      if (box.width === 0) continue;
      for (const el of card.querySelectorAll('*')) {
        const r = el.getBoundingClientRect();
        if (r.width === 0 || (r.left >= box.left - 0.5 && r.right <= box.right + 0.5)) continue;
        let clipped = false;
        for (let up = el.parentElement; up && up !== card && !clipped; up = up.parentElement) clipped = clips(up);
        if (!clipped)
          found.push(`${name(el)} (${Math.round(r.width)} px) past ${name(card)} (${Math.round(box.width)} px)`);
      }
    }
    return [...new Set(found)];
  });
}

/** The 3D view's box now, in the window. */
async function viewBox(page: Page) {
  return page
    .locator('.viewport')
    .first()
    .evaluate((el) => {
      const r = el.getBoundingClientRect();
      return { left: r.left, top: r.top, width: r.width, height: r.height, bottom: r.bottom };
    });
}

async function expectUsableView(
  page: Page,
  id: string,
  size: { width: number; height: number },
  where: string,
): Promise<void> {
  const view = await viewBox(page);
  const clientWidth = await page.evaluate(() => document.documentElement.clientWidth);
  if (size.width > ONE_COLUMN_PX) {
    expect.soft(view.width, `${where}: the view's width`).toBeGreaterThanOrEqual(MIN_WIDTH_SHARE * size.width);
    const aspect = view.width / view.height;
    expect.soft(aspect, `${where}: the view's shape (${view.width}×${view.height})`).toBeGreaterThanOrEqual(ASPECT.min);
    expect
      .soft(aspect, `${where}: the view's shape (${view.width}×${view.height})`)
      .toBeLessThanOrEqual(WIDEST[id]?.aspect ?? ASPECT.max);
  } else {
    const margins = 2 * 12; // the body's side padding on a phone (styles.css: clamp(12px, 3vw, 32px))
    expect.soft(view.width, `${where}: the view's width`).toBeGreaterThanOrEqual(clientWidth - margins - 1);
    expect.soft(view.height, `${where}: the view's height`).toBeGreaterThanOrEqual(PHONE_MIN_HEIGHT_PX);
  }
}

/**
 * Each box of the stage that scrolls (a readout longer than its room), scrolled to its end and back: every control in
 * it must still be inside its visible part, so scrolling a readout never hides the slider that drives it.
 */
function hiddenStageControls(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const hidden: string[] = [];
    const stage = document.querySelector('.stage');
    if (!stage) return hidden;
    const scrolls = (el: Element) =>
      /auto|scroll/.test(getComputedStyle(el).overflowY) && el.scrollHeight > el.clientHeight + 1;
    for (const box of [stage, ...stage.querySelectorAll('*')].filter(scrolls)) {
      const controls = [...box.querySelectorAll('input, select, textarea, button, summary')].filter(
        (c) => c.getBoundingClientRect().width > 0,
      );
      for (const end of [box.scrollHeight, 0]) {
        box.scrollTop = end;
        const seen = box.getBoundingClientRect();
        const top = seen.top + box.clientTop;
        const bottom = top + box.clientHeight;
        for (const c of controls) {
          const r = c.getBoundingClientRect();
          if (r.top < top - 0.5 || r.bottom > bottom + 0.5)
            hidden.push(`${c.tagName.toLowerCase()}[${c.getAttribute('name') ?? c.textContent}] at scrollTop ${end}`);
        }
      }
    }
    return [...new Set(hidden)];
  });
}

/** Each inset whose title lies over its drawing (the frame's data-drawing: x,y,width,height in the view's pixels). */
function coveredInsets(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const covered: string[] = [];
    for (const frame of document.querySelectorAll<HTMLElement>('.viewport .inset-frame')) {
      const view = frame.closest('.viewport')!.getBoundingClientRect();
      const said = (frame.dataset.drawing ?? '').split(',').map(Number);
      if (said.length !== 4 || said.some((n) => !Number.isFinite(n))) {
        covered.push(`an inset says no drawing rectangle (data-drawing="${frame.dataset.drawing}")`);
        continue;
      }
      const [x, y, width, height] = said as [number, number, number, number];
      const title = frame.querySelector('.inset-label')!.getBoundingClientRect();
      const left = title.left - view.left - frame.clientLeft;
      const top = title.top - view.top - frame.clientTop;
      const apart =
        left + title.width <= x + 0.5 ||
        left >= x + width - 0.5 ||
        top + title.height <= y + 0.5 ||
        top >= y + height - 0.5;
      if (!apart)
        covered.push(
          `“${frame.textContent}”: its title ${Math.round(top + title.height)} px low, its drawing from ${y}`,
        );
      const box = frame.getBoundingClientRect();
      if (title.right > box.right + 0.5 || title.bottom > box.bottom + 0.5)
        covered.push(`“${frame.textContent}”: its title leaves its frame`);
    }
    return covered;
  });
}

/**
 * The page scrolled to the control in the middle of its panels: in two columns the stage sticks, on a phone the view
 * does, and the view is whole in the window. At the last control the demo's end pushes a sticky stage up (as it
 * must: it stays inside the demo), so there half of the view is asked.
 */
async function expectViewInSight(page: Page, size: { height: number }, where: string): Promise<void> {
  const controls = page.locator('.panels :is(input, select, textarea, button):visible');
  const count = await controls.count();
  if (count === 0) return;
  for (const [index, share] of [
    [Math.floor(count / 2), 1],
    [count - 1, 0.5],
  ] as const) {
    const control = controls.nth(index);
    await control.scrollIntoViewIfNeeded();
    await expect(control).toBeInViewport();
    const view = await viewBox(page);
    const seen = Math.min(view.bottom, size.height) - Math.max(view.top, 0);
    expect
      .soft(seen, `${where}: the view's height in sight, the page scrolled to control ${index + 1} of ${count}`)
      .toBeGreaterThanOrEqual(share * view.height - 0.5);
  }
}

/** One state: every check, then the same again for each choice of the stage's own selectors (e.g. what the view shows). */
async function checkState(
  page: Page,
  id: string,
  size: { width: number; height: number },
  where: string,
): Promise<void> {
  const hasView = (await page.locator('.viewport').count()) > 0;
  const checks = async (at: string) => {
    expect.soft(await sidewaysOverflow(page), `${at}: sideways`).toEqual([]);
    if (!hasView) return;
    await expectUsableView(page, id, size, at);
    expect.soft(await hiddenStageControls(page), `${at}: controls hidden by a scrolling readout`).toEqual([]);
    expect.soft(await coveredInsets(page), `${at}: inset titles`).toEqual([]);
  };
  await checks(where);
  for (const select of await page.locator('.stage select').all()) {
    const values = await select.locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
    for (const value of values) {
      await select.selectOption(value);
      await formulasTypeset(page);
      await checks(`${where}, ${value}`);
    }
  }
  if (hasView) await expectViewInSight(page, size, where);
}

// One load per language and state, checked at one size and then resized to the other (the page adapts as the window
// changes); the size it loads at alternates with the language, so each size is also met as the page loads.
for (const id of registry.ids) {
  test(`${id}: no sideways scroll, a usable view in sight, no hidden control, inset titles clear (EN, FR; ${SIZES.map((s) => `${s.width}×${s.height}`).join(', ')})`, async ({
    page,
  }) => {
    test.setTimeout(180_000); // two dozen states and selector choices, on a 2-core CI
    for (const [k, lang] of ['en', 'fr'].entries())
      for (const state of ['', ...(STATES[id] ?? [])]) {
        for (const [i, size] of (k === 0 ? SIZES : [...SIZES].reverse()).entries()) {
          const where = `${id} ${lang}${state ? ` ${state}` : ''} ${size.width}×${size.height}`;
          await page.setViewportSize(size);
          if (i === 0) await open(page, id, lang, state);
          else {
            await page.evaluate(() => window.scrollTo(0, 0));
            await formulasTypeset(page);
          }
          await checkState(page, id, size, i === 0 ? where : `${where} (resized)`);
        }
      }
  });
}
