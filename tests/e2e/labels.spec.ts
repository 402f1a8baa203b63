/**
 * Issue 23 (items 5, 6, 10): on every page with a 3D view, at 1280×800, 1024×640 and 390×844 in French (English at
 * 1280×800), at the default state and the states the issue names, no label of the view covers another label, an
 * arrow's tip, an inset or the Reset view button, and none is cut at the view's edge; in the PNG figure
 * (1920×1080 and 1280×720) the labels as drawn obey the same. Checked by geometry: the labels' boxes on
 * screen, the tips the view writes on its element (data-arrow-tips), the figure's placed boxes (data-figure).
 */
import type { Page } from '@playwright/test';
import { test, expect, showState } from './fixtures';
import { downloadPng } from './figure-helpers';
import { registry } from './registry';

/** Each page with a 3D view, and its states to check (the first is the one loaded; '' the default). */
const STATES: Readonly<Record<string, readonly string[]>> = {
  representations: ['', 'conv=ZXZ&euler=-123.45,0,-67.89', 'passive=1'],
  euler: ['', 'euler=0,90,0', 'conv=XYZ&euler=-123.45,-90,-67.89'],
  quaternions: ['', 'q1=0,0,2,0.000002&v=0.3,-1,0.8', 'q1=0,0,2,0'],
  'axis-angle': [
    '',
    'view=terms',
    'angle=0&view=terms',
    'view=between',
    'view=between&u1=1,0,0&u2=-1,0,0',
    'axis=1,0,1&angle=180&u1=1,0,0&u2=-1,0,0',
  ],
  affine: ['', 'm2=-1,0,0,0,0,1,0,0.5,0,0,-0.5,0,0,0,0,1&t=0.5', 'm2=1,0,0,0,0,1,0,0,0,0,0,0,0,0,0,1&polar=m2'],
  interpolation: ['', 'from=179,30,20&to=-179,30,20&shortest=0'],
  camera: ['', 'mode=roll&theta=30&phi=0&roll=35&p=0,0,-3', 'mode=lookat&eye=1,2,3&up=1,1,0'],
  arcball: ['', 'p1=0.9,-0.6&p2=-0.2,0.1&gesture=square&size=0.9&t=1', 'mode=spherical&gesture=lrl&t=0.5'],
  transforms: ['', 'mode=pivot', 'mode=barycenter&t=0.3', 'mode=inverse&s=-2'],
  normals: ['', 'scale=1.2,1,0&shear=0.5,0,0&mesh=teapot&turn=-123.45', 'scale=-1.5,0.75,1&flip=0'],
};
const NO_VIEW = { exercises: 'no 3D view', lecturer: 'no 3D view' };
const SIZES = [
  [1280, 800],
  [1024, 640],
  [390, 844],
] as const;
const FIGURES = ['1920 × 1080 (16:9)', '1280 × 720 (16:9)'] as const;

test('every registered page with a 3D view has its states here', () => {
  expect(registry.unlisted(Object.keys(STATES), NO_VIEW)).toEqual({ missing: [], unknown: [] });
});

interface Rect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}
type Named = Rect & { readonly text: string };
interface Scene {
  readonly bounds: Rect;
  readonly labels: readonly Named[];
  readonly tips: readonly (readonly [number, number])[];
  /** The insets' frames (with their titles) and the view's buttons. */
  readonly frames: readonly Named[];
}

/** What breaks the rule in a scene: a label meeting another or a frame, covering a tip, or cut at the edge. */
function clashes({ bounds, labels, tips, frames }: Scene): string[] {
  const meet = (a: Rect, b: Rect) =>
    a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  const name = (r: Named) => `“${r.text}” (${[r.x, r.y, r.width, r.height].map(Math.round).join(', ')})`;
  const out: string[] = [];
  labels.forEach((a, i) => {
    for (const b of [...labels.slice(i + 1), ...frames]) if (meet(a, b)) out.push(`${name(a)} meets ${name(b)}`);
    // a tip is a point: 2 px of rounding between the view's numbers and the boxes
    for (const [x, y] of tips)
      if (x > a.x + 2 && x < a.x + a.width - 2 && y > a.y + 2 && y < a.y + a.height - 2)
        out.push(`${name(a)} covers an arrow's tip at ${Math.round(x)}, ${Math.round(y)}`);
    const right = bounds.x + bounds.width,
      bottom = bounds.y + bounds.height;
    if (a.x < bounds.x - 1 || a.y < bounds.y - 1 || a.x + a.width > right + 1 || a.y + a.height > bottom + 1)
      out.push(`${name(a)} is cut at the view's edge`);
  });
  return out;
}

/** The view as the reader sees it, in its own pixels: its labels' boxes, its tips, its insets' frames and buttons. */
function screenScene(page: Page): Promise<Scene> {
  return page.locator('.viewport').evaluate((view) => {
    const canvas = view.querySelector('canvas')!.getBoundingClientRect();
    const box = (el: Element) => {
      const r = el.getBoundingClientRect();
      const text = el.textContent ?? '';
      return { text, x: r.left - canvas.left, y: r.top - canvas.top, width: r.width, height: r.height };
    };
    const shown = (el: HTMLElement) => el.offsetWidth > 0 && getComputedStyle(el).display !== 'none';
    return {
      bounds: { x: 0, y: 0, width: canvas.width, height: canvas.height },
      labels: [...view.querySelectorAll<HTMLElement>('.axis-label')].filter(shown).map(box),
      tips: JSON.parse(view.dataset.arrowTips ?? '[]') as [number, number][],
      frames: [...view.querySelectorAll<HTMLElement>('.inset-frame, button')].filter(shown).map(box),
    };
  });
}

/** The last figure's labels as placed in the image, its tips and its insets (image pixels). */
async function figureScene(page: Page): Promise<Scene> {
  const data = await page.locator('.viewport').getAttribute('data-figure');
  const figure = JSON.parse(data!) as {
    width: number;
    height: number;
    labels: Rect[];
    tips: [number, number][];
    insets: Rect[];
  };
  return {
    bounds: { x: 0, y: 0, width: figure.width, height: figure.height },
    labels: figure.labels.map((r, i) => ({ ...r, text: `label ${i}` })),
    tips: figure.tips,
    frames: figure.insets.map((r, i) => ({ ...r, text: `inset ${i}` })),
  };
}

/** After `change`, waits for the view to draw (it writes its tips at each frame), then for its labels to be clear. */
async function drawnClear(page: Page, what: string, change: () => Promise<unknown>): Promise<void> {
  const view = page.locator('.viewport');
  if ((await view.count()) > 0) await view.evaluate((el) => delete el.dataset.arrowTips);
  await change();
  await expect(view).toHaveAttribute('data-arrow-tips');
  await expect.poll(async () => clashes(await screenScene(page)), { message: what, timeout: 10_000 }).toEqual([]);
}

for (const [id, states] of Object.entries(STATES))
  for (const lang of ['en', 'fr'] as const)
    test(`${id} (${lang}): each label clear of the others, the arrows' tips, the insets and the button, inside the view, on screen${lang === 'en' ? ' and in the PNG' : ''}`, async ({
      page,
    }) => {
      test.slow(); // up to 6 states × 3 sizes, and 2 figures a state, on a busy 2-core machine
      let [width, height]: readonly [number, number] = SIZES[0];
      await page.setViewportSize({ width, height });
      for (const [k, state] of states.entries()) {
        const at = () => `${lang} ${state || 'default'} at ${width}×${height}`;
        // the first state loaded, each other one brought in at the size the one before was left at
        await drawnClear(page, at(), () =>
          k === 0 ? page.goto(`${id}/?lang=${lang}&${state}`) : showState(page, `lang=${lang}&${state}`),
        );
        // English at the first size and in the PNG; French, its labels the longer (decimal commas), at every size
        for (const size of lang === 'en' ? [] : SIZES.filter(([w, h]) => w !== width || h !== height)) {
          [width, height] = size;
          await drawnClear(page, at(), () => page.setViewportSize({ width, height }));
        }
        if (lang !== 'en') continue; // the figure places its labels as the screen does, checked in both languages above
        for (const size of FIGURES) {
          await downloadPng(page, { size, background: 'White' });
          expect(clashes(await figureScene(page)), `PNG ${size} of ${state || 'default'}`).toEqual([]);
        }
      }
    });
