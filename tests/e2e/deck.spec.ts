/**
 * A lecturer's reveal.js 6 deck (issue 23): three compact embeds pasted from the embed builder, each on a slide
 * under an <h2>, served from another origin than the embeds', as a course site would be. Nothing but reveal.js's own defaults on
 * the host side: the presenter's keys, hidden slides, state across slides and the fit are the pages' work.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { FrameLocator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { iframeCode } from '../../src/ui/embed';

// a deck with three live WebGL embeds is a heavy page: more time than one page's test
test.describe.configure({ timeout: 120_000 });

const REVEAL = resolve(import.meta.dirname, '../../node_modules/reveal.js/dist');
/** The deck's own origin (localhost, the embeds' being 127.0.0.1): a course site that is not the companion's. */
const deckUrl = (baseURL: string) => `${baseURL.replace('127.0.0.1', 'localhost')}course/`;

/** The embeds, as the builder writes them (its compact layout at a 16:9 preset); the slide's title above each. */
const EMBEDS = [
  { id: 'euler', title: 'Gimbal lock', state: 'conv=XYZ&euler=30,60,20', slider: 'β' },
  { id: 'axis-angle', title: 'Rodrigues', state: 'axis=1,0,1&angle=120', slider: 'θ' },
  { id: 'transforms', title: 'TR or RT', state: 'mode=inverse&s=-1.5&t=0.5', slider: 'α' },
] as const;

interface Deck {
  /** reveal.js's slide size (its `width` and `height`), the window's too: the deck shown at scale 1 */
  readonly slide: readonly [number, number];
  /** the builder's size preset for the embeds */
  readonly frame: readonly [number, number];
}

/**
 * The deck: a title slide, the three embeds (slides 1 to 3), then enough text slides that an embed's slide goes
 * beyond reveal.js's viewDistance (3) and is set to display: none. The host sizes an iframe from every
 * rotations:resize it gets, whatever the height (the snippet a lecturer may have copied before it guarded
 * against 0), and records what it receives.
 */
function deckHtml(baseURL: string, deck: Deck): string {
  const [w, h] = deck.frame;
  const embeds = EMBEDS.map(({ id, title, state }) => {
    const code = iframeCode(`${baseURL}${id}/?${state}&lang=en&embed=1&panels=compact`, title, {
      widthPx: w,
      heightPx: h,
    });
    return `<section><h2>${title}</h2>${code}</section>`;
  });
  const text = ['Quaternions', 'Interpolation', 'Cameras', 'Normals'].map(
    (t) => `<section><h2>${t}</h2><p>…</p></section>`,
  );
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Rotations, the course</title>
<link rel="stylesheet" href="reveal/reveal.css"><link rel="stylesheet" href="reveal/theme/white.css"></head>
<body><div class="reveal"><div class="slides">
<section><h1>Rotations</h1></section>${embeds.join('')}${text.join('')}
</div></div>
<script src="reveal/reveal.js"></script>
<script>
  window.received = [];
  addEventListener('message', (event) => {
    const frame = [...document.querySelectorAll('iframe')].find((f) => f.contentWindow === event.source);
    window.received.push({ frame: frame ? frame.title : null, data: event.data });
    if (frame && event.data && event.data.type === 'rotations:resize') frame.height = event.data.height;
  });
  Reveal.initialize({ width: ${deck.slide[0]}, height: ${deck.slide[1]} });
</script></body></html>`;
}

/**
 * The deck, from another origin than the embeds' (a course site), or from theirs: Chromium stops laying out a
 * hidden cross-origin frame, where a same-origin one (and other browsers) is laid out at 0 and its page hears of it.
 */
async function openDeck(page: Page, baseURL: string, deck: Deck, origin: 'other' | 'same' = 'other'): Promise<void> {
  await page.setViewportSize({ width: deck.slide[0], height: deck.slide[1] });
  const deckAt = origin === 'same' ? `${baseURL}course/` : deckUrl(baseURL);
  // a deck served by the test (no address of its own) framing 127.0.0.1 is what Chromium's local network access
  // checks hold back: granted, as a lecturer's browser would for a course on a public host framing a public site
  await page.context().grantPermissions(['local-network-access'], { origin: new URL(deckAt).origin });
  await page.route(`${deckAt}**`, (route) => {
    const path = new URL(route.request().url()).pathname.replace('/course/', '');
    if (path.startsWith('reveal/')) {
      const file = path.slice('reveal/'.length);
      const contentType = file.endsWith('.css') ? 'text/css' : 'text/javascript';
      return route.fulfill({ contentType, body: readFileSync(resolve(REVEAL, file)) });
    }
    return route.fulfill({ contentType: 'text/html', body: deckHtml(baseURL, deck) });
  });
  await page.goto(deckAt);
  await expect.poll(() => page.evaluate(() => typeof Reveal !== 'undefined' && Reveal.isReady())).toBe(true);
}

declare const Reveal: {
  isReady(): boolean;
  getIndices(): { h: number; v: number };
  slide(h: number): void;
};
interface Received {
  frame: string | null;
  data: unknown;
}

const slideIndex = (page: Page) => page.evaluate(() => Reveal.getIndices().h);
const received = (page: Page) => page.evaluate(() => (window as unknown as { received: Received[] }).received);
const embed = (page: Page, i: number): FrameLocator => page.frameLocator(`iframe[title="${EMBEDS[i]!.title}"]`);

/** The present slide in the middle of the deck: reveal.js's transition to it over (a click lands where it aims). */
async function settled(page: Page): Promise<void> {
  const offCentre = () =>
    page.evaluate(() => {
      const box = (el: Element) => el.getBoundingClientRect();
      const slide = box(document.querySelector('.slides > section.present')!);
      const slides = box(document.querySelector('.slides')!);
      return Math.abs(slide.left + slide.width / 2 - (slides.left + slides.width / 2));
    });
  await expect.poll(offCentre).toBeLessThan(1);
}

async function goTo(page: Page, h: number): Promise<void> {
  await page.evaluate((to) => Reveal.slide(to), h);
  await expect.poll(() => slideIndex(page)).toBe(h);
  await settled(page);
}

async function ready(frame: FrameLocator): Promise<void> {
  await expect(frame.locator('.viewport canvas')).toBeVisible();
}

const DECK_720: Deck = { slide: [1280, 720], frame: [1024, 576] };
const DECK_540: Deck = { slide: [960, 540], frame: [640, 360] };

/** PageDown and PageUp reach the deck from every embed, clicked into or not; the 3D view keeps the arrows until Escape. */
async function expectDeckKeys(page: Page): Promise<void> {
  await goTo(page, 0);
  await page.keyboard.press('PageDown'); // the deck has the keys: reveal.js's own
  await expect.poll(() => slideIndex(page)).toBe(1);
  for (const [i, { slider }] of EMBEDS.entries()) {
    const frame = embed(page, i);
    await ready(frame);
    await settled(page);
    // a click on a slider: PageDown goes to the deck, and the slider does not jump by a page
    const range = frame.getByRole('slider', { name: slider, exact: true }).first();
    await range.click();
    await expect(range).toBeFocused();
    const value = await range.inputValue();
    await page.keyboard.press('PageDown');
    await expect.poll(() => slideIndex(page)).toBe(i + 2);
    // the slide it was on is out of sight: its slider gave up the focus, so ← is the deck's, not a hidden slider's
    await expect(range).not.toBeFocused();
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => slideIndex(page)).toBe(i + 1);
    await settled(page);
    await expect(range).toHaveValue(value);
    // the arrows are the slider's while it has the focus
    await range.click();
    await expect(range).toBeFocused();
    const clicked = await range.inputValue();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => range.inputValue()).not.toBe(clicked);
    expect(await slideIndex(page)).toBe(i + 1);
    // a click into the 3D view: its arrows orbit it, PageDown still goes to the deck
    const canvas = frame.locator('.viewport canvas');
    await canvas.click({ position: { x: 20, y: 20 } });
    await expect(canvas).toBeFocused();
    const clip = (await canvas.boundingBox())!;
    const before = await page.screenshot({ clip });
    await page.keyboard.press('ArrowLeft');
    await expect.poll(async () => (await page.screenshot({ clip })).equals(before)).toBe(false); // it orbited
    expect(await slideIndex(page)).toBe(i + 1);
    await page.keyboard.press('Escape'); // the arrows back to the deck
    await expect(canvas).not.toBeFocused();
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => slideIndex(page)).toBe(i);
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => slideIndex(page)).toBe(i + 1);
    await settled(page);
    await canvas.click({ position: { x: 20, y: 20 } });
    await expect(canvas).toBeFocused();
    await page.keyboard.press('PageDown');
    await expect.poll(() => slideIndex(page)).toBe(i + 2);
  }
  const keys = (await received(page)).filter((m) => (m.data as { type?: string } | null)?.type === 'rotations:key');
  expect(keys.map((m) => m.frame)).toContain('Rodrigues');
  expect(keys[0]!.data).toEqual({ type: 'rotations:key', page: 'euler', key: 'PageDown' });
}

/** Each embed fits its slide under the title, and its content the frame (the builder's size, no scroll, nothing cut). */
async function expectEmbedsFit(page: Page, deck: Deck): Promise<void> {
  const [w, h] = deck.frame;
  for (const [i] of EMBEDS.entries()) {
    await goTo(page, i + 1);
    const section = page.locator('.slides > section.present');
    const iframe = section.locator('iframe');
    const frame = embed(page, i);
    await ready(frame);
    await frame.locator('body').evaluate(() => document.fonts.ready);
    // the shown formulas typeset (KaTeX loads only for a formula in sight: a compact embed may show none)
    await expect(frame.locator('.formula:not(:has(.katex))').filter({ visible: true })).toHaveCount(0);
    // reveal.js scales the slide to the window less its margin: the boxes are compared, the frame's own size read inside
    const title = (await section.locator('h2').boundingBox())!;
    const box = (await iframe.boundingBox())!;
    const slide = (await page.locator('.reveal .slides').boundingBox())!;
    expect(box.y).toBeGreaterThanOrEqual(title.y + title.height);
    expect(box.y + box.height).toBeLessThanOrEqual(slide.y + slide.height); // under the title, within the slide
    const fit = await frame.locator('body').evaluate(() => {
      const doc = document.documentElement;
      const cut = [...document.querySelectorAll('#demo *')]
        // the 3D view clips its own labels; KaTeX's MathML is for screen readers, clipped to nothing
        .filter((el) => !el.closest('.viewport, .katex-mathml') && el.getClientRects().length > 0)
        .filter((el) => {
          const r = el.getBoundingClientRect();
          return r.height > 0 && (r.bottom > innerHeight + 0.5 || r.right > innerWidth + 0.5);
        })
        .map((el) => `${el.tagName}.${el.className}`);
      const view = document.querySelector('.viewport')!.getBoundingClientRect();
      return {
        size: [innerWidth, innerHeight],
        scroll: [doc.scrollWidth - innerWidth, doc.scrollHeight - innerHeight],
        cut,
        viewShare: view.height / innerHeight,
      };
    });
    expect(fit.size).toEqual([w, h]); // the builder's size, kept: no rotations:resize changed it
    expect(fit.scroll).toEqual([0, 0]); // no scroll inside the frame
    expect(fit.cut).toEqual([]); // nothing cut at its bottom or right
    expect(fit.viewShare).toBeGreaterThan(0.9); // the 3D view fills the frame's height
  }
  await goTo(page, 1);
  await page.screenshot({ path: test.info().outputPath(`deck-${deck.slide.join('x')}.png`) });
}

// the 1280×720 deck, from another origin: each embed's fit, then the presenter's keys (on embeds as they loaded)
test('a 1280×720 deck: each 1024×576 embed fits its slide under the title, and its content the frame; PageDown and PageUp reach the deck from every embed, clicked into or not; the 3D view keeps the arrows until Escape', async ({
  page,
  baseURL,
}) => {
  test.setTimeout(240_000); // the fit and the keys, the two tests of one deck: their two budgets
  await openDeck(page, baseURL!, DECK_720);
  await test.step('each embed fits its slide under the title, and its content the frame', () =>
    expectEmbedsFit(page, DECK_720));
  await test.step('PageDown and PageUp reach the deck from every embed, clicked into or not; the 3D view keeps the arrows until Escape', () =>
    expectDeckKeys(page));
});

test('a hidden slide never sizes its embed to 0, and an embed keeps its state when the deck leaves its slide and comes back', async ({
  page,
  baseURL,
}) => {
  await openDeck(page, baseURL!, DECK_720, 'same');
  await goTo(page, 1);
  const frame = embed(page, 0);
  await ready(frame);
  await frame.getByRole('textbox', { name: 'β (°)' }).fill('75');
  await frame.getByRole('textbox', { name: 'β (°)' }).press('Enter');
  await expect(frame.getByRole('slider', { name: 'β' })).toHaveValue('75');
  await goTo(page, 6); // beyond reveal.js's viewDistance: the slide is display: none
  await expect(page.locator('.slides > section').nth(1)).toHaveCSS('display', 'none');
  // laid out hidden: the page's body is 0 high (its view's width stays what it was)
  const bodyHeight = (i: number) =>
    embed(page, i)
      .locator('body')
      .evaluate((b) => b.getBoundingClientRect().height);
  await expect.poll(() => bodyHeight(0)).toBe(0);
  await goTo(page, 5); // and again, the next embed's slide now hidden too
  await expect.poll(() => bodyHeight(1)).toBe(0);
  await goTo(page, 1);
  await expect(frame.getByRole('slider', { name: 'β' })).toHaveValue('75');
  for (const i of [2, 3]) await goTo(page, i);
  await goTo(page, 7);
  await goTo(page, 1);
  const resizes = (await received(page)).filter(
    (m) => (m.data as { type?: string } | null)?.type === 'rotations:resize',
  );
  expect(resizes.length).toBeGreaterThan(0);
  expect(resizes.filter((m) => !((m.data as { height: number }).height > 0))).toEqual([]);
  for (const [i] of EMBEDS.entries()) {
    await goTo(page, i + 1);
    const box = (await page.locator(`iframe[title="${EMBEDS[i]!.title}"]`).boundingBox())!;
    expect(box.height).toBeGreaterThan(500);
  }
});

test(`a 960×540 deck: each 640×360 embed fits its slide under the title, and its content the frame`, async ({
  page,
  baseURL,
}) => {
  await openDeck(page, baseURL!, DECK_540);
  await expectEmbedsFit(page, DECK_540);
});
