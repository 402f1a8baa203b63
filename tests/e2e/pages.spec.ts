/** Every built page: what a student and a lecturer meet, in a real Chromium. */
import AxeBuilder from '@axe-core/playwright';
import type { Browser, Page } from '@playwright/test';
import { test, expect, distinctColors, formulasTypeset, readerScrolled, showState } from './fixtures';
import { launchOptions } from '../../playwright.config';
import { downloadPng, pngSize, pngStats } from './figure-helpers';
import { registry } from './registry';
import { CARD_IDS } from '../unit/card-ids';
import { galleryPicturesShown } from './gallery-pictures'; // issue 27

/** What the generic checks need to know of a page: its entry in PAGES, by its id, joins it to all of them. */
interface PageEntry {
  readonly title: { readonly en: string; readonly fr: string };
  /** A state with the page's fullest readouts (a lock, a singular case): the fit and compact checks use it. */
  readonly richState: string;
  /**
   * An angle slider (step 0.1°, Page Up +10°) by its accessible name, the text field beside it, and the
   * one URL parameter it writes: `state(deg)` sets it alone (`name=value`), `url(deg)` matches it in the URL.
   */
  readonly slider?: {
    readonly name: string;
    readonly field: string;
    state(deg: number): string;
    url(deg: number): RegExp;
  };
  /** A page with no 3D view and no angle slider (the exercises): its own parameter for the URL checks; the canvas and slider checks are skipped. */
  readonly noView?: { readonly param: string };
  /** The page's own parameter (the slider's) given a malformed value, and the start of the French notice about it. */
  readonly malformed: { readonly value: string; readonly fr: string };
  /** States besides the default where every region must still have its own name. */
  readonly regionStates: readonly string[];
}

const escaped = (deg: number) => String(deg).replace(/[.]/g, '\\.');
const eulerSlider = {
  name: 'α',
  field: 'α (°)',
  state: (deg: number) => `euler=${deg},20,30`,
  url: (deg: number) => new RegExp(`euler=${escaped(deg)},`),
};
const eulerMalformed = {
  value: '1,2',
  fr: 'Paramètre d’URL « euler » ignoré : il faut 3 nombres entre −10000 et 10000',
};

/** One entry per registered page (src/pages/<id>/meta.ts), by its id; a test below fails on one missing or astray. */
const PAGES: Readonly<Record<string, PageEntry>> = {
  representations: {
    title: { en: 'Same rotation, every notation', fr: 'Une rotation, toutes les notations' },
    richState: 'conv=ZXZ&euler=-123.45,0,-67.89',
    slider: eulerSlider,
    malformed: eulerMalformed,
    regionStates: ['passive=1'],
  },
  euler: {
    title: { en: 'Euler angles & gimbal lock', fr: 'Angles d’Euler et blocage de cardan' },
    richState: 'conv=XYZ&euler=-123.45,-90,-67.89',
    slider: eulerSlider,
    malformed: eulerMalformed,
    regionStates: ['euler=0,90,0'],
  },
  quaternions: {
    title: { en: 'Quaternions: the algebra, and how they rotate', fr: 'Quaternions : l’algèbre et les rotations' },
    richState: 'q1=0,0,2,0.000002&v=0.3,-1,0.8',
    regionStates: ['q1=0,0,2,0', 'view=s3'],
    // θ₁ turns q1 about its axis, z here: q1 = (0, 0, sin(θ/2), cos(θ/2)), written with the URL's shortest exact digits
    slider: (() => {
      const short = (x: number) => String(x + 0).replace('e+', 'e');
      const aboutZ = (deg: number) =>
        `0,0,${short(Math.sin((deg * (Math.PI / 180)) / 2))},${short(Math.cos((deg * (Math.PI / 180)) / 2))}`;
      return {
        name: 'θ₁',
        field: 'θ₁ (°)',
        state: (deg: number) => `q1=${aboutZ(deg)}`,
        url: (deg: number) => new RegExp(`q1=${aboutZ(deg).replace(/[.]/g, '\\.')}(&|$)`),
      };
    })(),
    malformed: { value: '1,2', fr: 'Paramètre d’URL « q1 » ignoré : il faut 4 nombres entre −1000000 et 1000000' },
  },
  'axis-angle': {
    title: { en: 'Axis-angle & Rodrigues', fr: 'Axe-angle et Rodrigues' },
    richState: 'axis=1,0,1&angle=180&u1=1,0,0&u2=-1,0,0',
    regionStates: ['view=between&u1=1,0,0&u2=-1,0,0', 'angle=0&view=terms'],
    slider: {
      name: 'θ',
      field: 'θ (°)',
      state: (deg: number) => `angle=${deg}`,
      url: (deg: number) => new RegExp(`angle=${escaped(deg)}(&|$)`),
    },
    malformed: { value: '1,2', fr: 'Paramètre d’URL « angle » ignoré : il faut un nombre entre −10000 et 10000' },
  },
  affine: {
    title: { en: 'Affine interpolation & polar decomposition', fr: 'Interpolation affine et décomposition polaire' },
    richState: 'm2=-1,0,0,0,0,1,0,0.5,0,0,-0.5,0,0,0,0,1&t=0.5',
    regionStates: [
      'm2=1,0,0,0,0,1,0,0,0,0,0,0,0,0,0,1&polar=m2',
      // the screw of issue 25: Rz(90°) moved by (2, 0, 1), its helix beside rigid only's straight path
      'm2=0,-1,0,2,1,0,0,0,0,0,1,1,0,0,0,1',
    ],
    // α₁ turns M₁ about x (M₁ is the identity by default): m1 = Rx(α₁), written with the URL's shortest exact digits
    slider: (() => {
      const short = (x: number) => String(x + 0).replace('e+', 'e');
      const aboutX = (deg: number) => {
        const c = short(Math.cos(deg * (Math.PI / 180))),
          s = Math.sin(deg * (Math.PI / 180));
        return `1,0,0,0,0,${c},${short(-s)},0,0,${short(s)},${c},0,0,0,0,1`;
      };
      // the page builds Rx its own way: the last digits of cos and sin may differ from the test's
      const loose = (text: string) =>
        text
          .split(',')
          .map((x) => (x.length > 14 ? `${x.slice(0, 13).replace(/[.]/g, '\\.')}\\d*` : x.replace(/[.]/g, '\\.')))
          .join(',');
      return {
        name: 'α₁',
        field: 'α₁ (°)',
        state: (deg: number) => `m1=${aboutX(deg)}`,
        url: (deg: number) => new RegExp(`m1=${loose(aboutX(deg))}(&|$)`),
      };
    })(),
    malformed: { value: '1,2', fr: 'Paramètre d’URL « m1 » ignoré : il faut 16 nombres entre −1000000 et 1000000' },
  },
  interpolation: {
    title: { en: 'LERP vs SLERP', fr: 'LERP ou SLERP' },
    richState: 'from=179,30,20&to=-179,30,20&shortest=0',
    regionStates: ['from=179,30,20&to=-179,30,20&shortest=0', 'keys=0,0,0;0,0,90;60,0,90;60,120,90&t=1.5'],
    slider: {
      name: 'α',
      field: 'α (°)',
      state: (deg: number) => `from=${deg},20,30`,
      url: (deg: number) => new RegExp(`from=${escaped(deg)},`),
    },
    malformed: { value: '1,2', fr: 'Paramètre d’URL « from » ignoré : il faut 3 nombres entre −10000 et 10000' },
  },
  camera: {
    title: { en: 'The view matrix', fr: 'La matrice View' },
    richState: 'mode=roll&theta=30&phi=0&roll=35&p=0,0,-3',
    regionStates: ['mode=lookat&eye=1,2,3&up=1,1,0', 'mode=yawpitch&yaw=-90&pitch=95'], // issue 26: yaw/pitch, held
    slider: {
      name: 'θ',
      field: 'θ (°)',
      state: (deg: number) => `theta=${deg}`,
      url: (deg: number) => new RegExp(`theta=${escaped(deg)}(&|$)`),
    },
    malformed: { value: '1,2', fr: 'Paramètre d’URL « theta » ignoré : il faut un nombre entre −10000 et 10000' },
  },
  arcball: {
    title: { en: 'ArcBall', fr: 'ArcBall' },
    richState: 'p1=0.9,-0.6&p2=-0.2,0.1&gesture=square&size=0.9&t=1',
    regionStates: ['mode=spherical&gesture=lrl&t=0.5', 'mode=shoemake&gesture=square&t=1'],
    // θ turns q about its axis, z here: q = (0, 0, sin(θ/2), cos(θ/2)), written with the URL's shortest exact digits
    slider: (() => {
      const short = (x: number) => String(x + 0).replace('e+', 'e');
      const aboutZ = (deg: number) =>
        `0,0,${short(Math.sin((deg * (Math.PI / 180)) / 2))},${short(Math.cos((deg * (Math.PI / 180)) / 2))}`;
      return {
        name: 'θ',
        field: 'θ (°)',
        state: (deg: number) => `q=${aboutZ(deg)}`,
        url: (deg: number) => new RegExp(`q=${aboutZ(deg).replace(/[.]/g, '\\.')}(&|$)`),
      };
    })(),
    malformed: { value: '1,2', fr: 'Paramètre d’URL « q » ignoré : il faut 4 nombres entre −1000000 et 1000000' },
  },
  transforms: {
    title: { en: 'Order of transformations', fr: 'Ordre des transformations' },
    richState: 'mode=inverse&conv=ZXZ&euler=-123.45,40,-67.89&trans=1.5,-2,0.5&s=-1.5&t=0.5',
    slider: eulerSlider,
    malformed: eulerMalformed,
    regionStates: ['mode=pivot', 'mode=barycenter&t=0.3', 'mode=inverse&s=-2'],
  },
  normals: {
    title: { en: 'Transforming normals', fr: 'Transformer les normales' },
    richState: 'scale=1.2,1,0&shear=0.5,0,0&mesh=teapot&turn=-123.45',
    regionStates: ['scale=-1.5,0.75,1&flip=0', 'm=0.6,-0.48,0.64,0.8,0.36,-0.48,0,0.8,0.6'],
    // θ turns the mesh about y before K: it writes turn alone
    slider: {
      name: 'θ',
      field: 'θ (°)',
      state: (deg: number) => `turn=${deg}`,
      url: (deg: number) => new RegExp(`turn=${escaped(deg)}(&|$)`),
    },
    malformed: { value: '1,2', fr: 'Paramètre d’URL « turn » ignoré : il faut un nombre entre −10000 et 10000' },
  },
  exercises: {
    title: { en: 'Exercises', fr: 'Exercices' },
    richState: 'sheet=matrix-to-euler,rotate-about-point,quat-product&seed=3',
    regionStates: ['sheet=rodrigues,normal-matrix&seed=2', 'ex=quat-product&seed=3&print=1'],
    noView: { param: 'seed' },
    malformed: { value: 'abc', fr: 'Paramètre d’URL « seed » ignoré : il faut un entier de 1 à 999999' },
  },
  // one entry per new page, here
};
/** Registered pages the generic checks do not fit, and why (their own suite tests them). */
const OWN_SUITE: Readonly<Record<string, string>> = {
  lecturer: 'no 3D view, no state of a figure: a slide map and an embed builder (tests/e2e/lecturer.spec.ts)',
};
/** The pages of the generic suite, in the registry's order, each at its URL. */
const pages = registry.ids.filter((id) => id in PAGES).map((id) => ({ ...PAGES[id]!, id, path: `${id}/` }));

test('every registered page has its entry in PAGES (or its reason in OWN_SUITE), and every entry is a registered page', () => {
  expect(registry.unlisted(Object.keys(PAGES), OWN_SUITE)).toEqual({ missing: [], unknown: [] });
});

const paramName = (p: PageEntry) => p.slider?.state(0).split('=')[0] ?? p.noView!.param;
const skipNoView = (p: PageEntry) => test.skip(!p.slider, 'no 3D view and no angle slider on this page');

/**
 * The page as it loads: its title, <html lang>, a non-blank canvas, axe clean (`axe`), no console error, its cards' ids.
 * axe runs here in English; every page's French is run through axe by projector.spec (in the projector display, whose
 * sizes are the larger): one run per page and language, the suite's costliest step on a 2-core CI.
 */
async function expectLoadedClean(
  page: Page,
  p: PageEntry & { id: string },
  lang: 'en' | 'fr',
  errors: string[],
  { axe }: { readonly axe: boolean },
) {
  await expect(page.getByRole('heading', { level: 1, name: p.title[lang] })).toBeVisible();
  await expect(page.locator('html')).toHaveAttribute('lang', lang);
  if (p.slider) expect(await distinctColors(page)).toBeGreaterThan(20);
  if (axe) await expectAxeClean(page, p);
  expect(errors).toEqual([]);
  // the cards a link's focus= may name: the ids the unit tests check the slide map against
  const cards = await page
    .locator('#demo [data-card]')
    .evaluateAll((els) => els.map((el) => (el as HTMLElement).dataset.card));
  expect(cards).toEqual(CARD_IDS[p.id]);
}

async function expectAxeClean(page: Page, p: PageEntry): Promise<void> {
  const results = await new AxeBuilder({ page }).analyze();
  // axe 4.14 runs WCAG 2.5.3 (label-content-name-mismatch: a link's name holds its visible text, “click rad”); it applies to the °/rad links
  const ran = p.noView
    ? [...results.passes, ...results.violations, ...results.incomplete, ...results.inapplicable]
    : results.passes;
  expect(ran.map((r) => r.id)).toContain('label-content-name-mismatch');
  const serious = results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
  expect(serious.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(' | ')}`)).toEqual([]);
}

/** Every formula wholly visible in its box (no hint), and every label inside the 3D view. */
async function expectFormulasAndLabelsInside(page: Page, p: PageEntry): Promise<void> {
  await page.evaluate(() => document.fonts.ready);
  await formulasTypeset(page);
  const overflowing = () =>
    page
      .locator('.formula-body')
      .evaluateAll((els) =>
        els.filter((el) => el.scrollWidth > el.clientWidth + 1).map((el) => el.textContent?.slice(0, 60)),
      );
  await expect.poll(overflowing).toEqual([]);
  await expect(page.locator('.formula-hint:visible')).toHaveCount(0);
  if (!p.slider) return;
  const outside = async () => {
    const box = (await page.locator('.viewport').boundingBox())!;
    // the labels of the page's 3D view (a card's own view, the interpolation page's S³ card, holds its own)
    return page.locator('.viewport .axis-label').evaluateAll(
      (els, b) =>
        els
          .map((el) => ({ text: el.textContent, r: el.getBoundingClientRect() }))
          .filter(
            ({ r }) =>
              r.width > 0 && (r.left < b.x || r.top < b.y || r.right > b.x + b.width || r.bottom > b.y + b.height),
          )
          .map(({ text }) => text),
      box,
    );
  };
  await expect.poll(outside).toEqual([]);
}

/** A browser of its own with WebGL off, one per worker: launched for the first page that asks. */
const noWebgl = test.extend<object, { noWebglBrowser: Browser }>({
  noWebglBrowser: [
    async ({ playwright }, use) => {
      const browser = await playwright.chromium.launch(launchOptions(['--disable-webgl', '--disable-3d-apis']));
      await use(browser);
      await browser.close();
    },
    { scope: 'worker' },
  ],
});

// One page load serves several checks where the page shows a new state or size without one (popstate, a resize):
// each check is a step of its own, and every test starts from its own load.
for (const p of pages) {
  test.describe(p.path, () => {
    test('en, then fr by its link: loads clean (canvas, <html lang>, axe, no console error); a lost WebGL context; formulas and labels inside at 1024×640; the switch keeps the state', async ({
      page,
      consoleErrors,
    }) => {
      test.setTimeout(180_000); // the six tests it joins had 30 s each: two loads, two axe runs, four states
      await test.step('en: loads with no console error, a non-blank canvas, <html lang>, axe clean', async () => {
        await page.goto(`${p.path}?lang=en`);
        await expectLoadedClean(page, p, 'en', consoleErrors, { axe: true });
      });
      if (p.slider) {
        await test.step('a lost WebGL context says so, and the picture comes back when it is restored', async () => {
          expect(await distinctColors(page)).toBeGreaterThan(20);
          // the extension object is only handed out while the context is alive: keep it for the restore
          await page.locator('.viewport canvas').evaluate((c: HTMLCanvasElement) => {
            (window as unknown as { lose: WEBGL_lose_context }).lose = c
              .getContext('webgl2')!
              .getExtension('WEBGL_lose_context')!;
          });
          const lose = (how: 'loseContext' | 'restoreContext') =>
            page.evaluate((h) => (window as unknown as { lose: WEBGL_lose_context }).lose[h](), how);
          await lose('loseContext');
          await expect(page.getByRole('status').filter({ hasText: 'The 3D view was interrupted' })).toBeVisible();
          await page.getByRole('slider', { name: p.slider!.name }).fill('40'); // the numbers keep working meanwhile
          await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('40.00');
          await lose('restoreContext');
          await expect(page.getByRole('status').filter({ hasText: 'The 3D view was interrupted' })).toBeHidden();
          // a restored context compiles every shader program again before it draws: seconds on SwiftShader under load
          await expect.poll(() => distinctColors(page), { timeout: 20_000 }).toBeGreaterThan(20);
          expect(consoleErrors).toEqual([]);
        });
      }
      await page.setViewportSize({ width: 1024, height: 640 });
      await test.step('en: at 1024×640 every formula is wholly visible in its box, and every label inside the 3D view', async () => {
        await showState(page, `lang=en&${p.richState}`);
        await expectFormulasAndLabelsInside(page, p);
      });
      await test.step('language switch keeps the state', async () => {
        if (p.slider) await showState(page, `lang=en&${p.slider.state(22)}`);
        await page.getByRole('link', { name: 'FR' }).click();
        await expect(page.getByRole('heading', { level: 1, name: p.title.fr })).toBeVisible();
        if (p.slider) await expect(page.getByRole('textbox', { name: p.slider.field })).toHaveValue('22,00');
      });
      await test.step('fr: at 1024×640 every formula is wholly visible in its box, and every label inside the 3D view', async () => {
        await showState(page, `lang=fr&${p.richState}`);
        await expectFormulasAndLabelsInside(page, p);
      });
      await test.step('fr: loads with no console error, a non-blank canvas, <html lang> (axe in French: projector.spec)', async () => {
        await page.setViewportSize({ width: 1280, height: 800 });
        await showState(page, 'lang=fr');
        await expectLoadedClean(page, p, 'fr', consoleErrors, { axe: false });
      });
    });

    test('keyboard only: Tab to a slider, arrows and Page Up move it; the 3D view takes the focus, arrows turn it, + zooms, Home resets; a slider moves the readouts and the URL, reload restores the state; the PNG figure', async ({
      page,
    }) => {
      skipNoView(p);
      test.setTimeout(120_000); // the four tests it joins had 30 s each: two loads, three checks and a figure
      await page.goto(`${p.path}?lang=en&${p.slider!.state(10)}`);
      await test.step('keyboard only: Tab to a slider, arrows and Page Up move it', async () => {
        const slider = page.getByRole('slider', { name: p.slider!.name });
        for (let i = 0; i < 40 && !(await slider.evaluate((el) => el === document.activeElement)); i++)
          await page.keyboard.press('Tab');
        await expect(slider).toBeFocused();
        await page.keyboard.press('ArrowRight');
        await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('10.10');
        await page.keyboard.press('Tab');
        await page.keyboard.press('PageUp');
        await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('20.10');
        await expect(page).toHaveURL(p.slider!.url(20.1));
      });
      await test.step('keyboard: the 3D view takes the focus; arrows turn it, + zooms, Home resets', async () => {
        // Tab from the page's top again: a click on its heading moves where the next Tab starts
        await page.getByRole('heading', { level: 1 }).click();
        const canvas = page.locator('.viewport canvas');
        await expect(canvas).toHaveAttribute('aria-label', /arrow keys to turn it/);
        for (let i = 0; i < 60 && !(await canvas.evaluate((el) => el === document.activeElement)); i++)
          await page.keyboard.press('Tab');
        await expect(canvas).toBeFocused();
        const shot = () => canvas.screenshot({ style: '.viewport > :not(canvas) { visibility: hidden !important; }' });
        const home = await shot();
        const scrollBefore = await page.evaluate(() => window.scrollY);
        for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowLeft');
        await expect.poll(async () => (await shot()).equals(home)).toBe(false);
        expect(await page.evaluate(() => window.scrollY)).toBe(scrollBefore); // the arrows turn the view, not the page
        await page.keyboard.press('+');
        await page.keyboard.press('Home');
        await expect.poll(async () => (await shot()).equals(home)).toBe(true);
      });
      await test.step('a slider moves the readouts and the URL; reload restores the state', async () => {
        await page.getByRole('slider', { name: p.slider!.name }).fill('-35');
        await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('-35.00');
        await expect(page).toHaveURL(p.slider!.url(-35));
        await formulasTypeset(page);
        const readout = await page.locator('.panels').innerText();
        await page.reload();
        await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('-35.00');
        await formulasTypeset(page);
        expect(await page.locator('.panels').innerText()).toBe(readout);
      });
      await test.step('Download figure: a 1280 × 720 PNG of the view, not blank', async () => {
        await formulasTypeset(page);
        const { name, png } = await downloadPng(page, { size: '1280 × 720 (16:9)', background: 'White' });
        expect(name).toMatch(/^[a-z-]+_.*_1280x720_white\.png$/);
        expect(pngSize(png)).toEqual([1280, 720]);
        expect((await pngStats(page, png)).variance).toBeGreaterThan(20);
      });
    });

    test('hostile URL parameters change nothing dangerous and leave a working page with a notice', async ({
      page,
      consoleErrors,
    }) => {
      let dialogs = 0;
      page.on('dialog', (d) => {
        dialogs++;
        void d.dismiss();
      });
      await page.goto(
        `${p.path}?lang=en&conv=<img src=x onerror=alert(1)>&euler=1e999,NaN,<script>alert(2)</script>&to=1,2&layout="><b>x</b>&passive=<svg/onload=alert(3)>&${paramName(p)}=<svg/onload=alert(4)>`,
      );
      await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
      await expect(page.locator('.notice').first()).toContainText('Ignored URL parameter');
      await expect(page.locator('img[src="x"], b, svg[onload]')).toHaveCount(0);
      if (p.slider) {
        await page.getByRole('slider', { name: p.slider!.name }).fill('12');
        await expect(page.getByRole('textbox', { name: p.slider!.field })).toHaveValue('12.00');
      }
      expect(dialogs).toBe(0);
      expect(consoleErrors).toEqual([]);
    });

    test('?embed=1 shows only the demo', async ({ page }) => {
      await page.goto(`${p.path}?lang=en&embed=1`);
      await expect(page.locator(p.slider ? '.viewport canvas' : '#demo')).toBeVisible();
      await expect(page.locator('header.site-header')).toHaveCount(0);
      await expect(page.locator('footer')).toHaveCount(0);
      await expect(page.getByRole('heading', { level: 1 })).toHaveCount(0);
    });

    test('a compact embed (?panels=compact) fits a 16:9 slide at 1024×576 and 640×360, in both languages', async ({
      page,
    }) => {
      skipNoView(p);
      test.slow(); // three loads, six fits, on a 2-core CI
      const sizes = [
        [1024, 576],
        [640, 360],
      ] as const;
      // English is shorter than French everywhere (checked at every size by layout.spec): the French states here.
      // Each state loads at one size and is resized to the other, the first size alternating: both sizes are met
      // as the page loads and as the window changes.
      for (const [k, [lang, state]] of [
        ['en', ''],
        ['fr', p.richState],
        ['fr', `${p.richState}&units=rad&layout=threeSet`],
      ].entries()) {
        for (const [i, [width, height]] of (k % 2 === 0 ? sizes : [...sizes].reverse()).entries()) {
          const at = `${width}×${height} ${lang} ${state}${i === 0 ? '' : ' (resized)'}`;
          await page.setViewportSize({ width, height });
          if (i === 0) await page.goto(`${p.path}?lang=${lang}&embed=1&panels=compact&${state}`);
          await expect(page.locator('.viewport canvas')).toBeVisible();
          await expect(page.getByRole('slider', { name: p.slider!.name })).toBeVisible();
          await formulasTypeset(page);
          await expect
            .poll(() => page.evaluate(() => document.documentElement.scrollHeight), at)
            .toBeLessThanOrEqual(height);
          expect(await page.evaluate(() => document.documentElement.scrollWidth), at).toBeLessThanOrEqual(width);
          // issue 23, item 3: the 3D view fills the frame's height (under a notice, if any), no empty band below it
          await expect
            .poll(
              async () => (await page.locator('.viewport').boundingBox())!.height / height,
              `${at}: the view's share`,
            )
            .toBeGreaterThan(0.8);
        }
      }
    });

    test('at phone width a formula too wide for the screen scrolls and says so; every region has its own name', async ({
      page,
    }) => {
      await page.setViewportSize({ width: 390, height: 844 });
      await page.goto(`${p.path}?lang=en`);
      await test.step('at phone width a formula too wide for the screen scrolls and says so', async () => {
        await page.evaluate(() => document.fonts.ready);
        await formulasTypeset(page);
        // the hint follows the fit, a frame after each typesetting or font arrival: it settles to the truth
        const mismatched = () =>
          page.locator('.formula').evaluateAll(
            (els) =>
              els.filter((el) => {
                const body = el.querySelector('.formula-body')!;
                const hint = el.querySelector('.formula-hint') as HTMLElement;
                return body.clientWidth > 0 && body.scrollWidth > body.clientWidth + 1 === hint.hidden;
              }).length,
          );
        await expect.poll(mismatched, { timeout: 3000 }).toBe(0);
        expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
      });
      await test.step('every region has its own name', async () => {
        // the default state is the one loaded above; each other one loads as a link opens it
        for (const [k, state] of ['', ...p.regionStates].entries()) {
          if (k > 0) await page.goto(`${p.path}?lang=en&${state}`);
          const names = await page
            .locator('section[aria-labelledby]')
            .evaluateAll((els) =>
              els.map((el) => document.getElementById(el.getAttribute('aria-labelledby')!)?.textContent?.trim()),
            );
          expect(names.length, state).toBeGreaterThan(2);
          expect(new Set(names).size, names.join(' | ')).toBe(names.length);
        }
      });
    });

    test('an unknown, repeated or unusable URL parameter is named in a notice, in the page’s language', async ({
      page,
    }) => {
      const state = (n: number) => p.slider?.state(n) ?? `${paramName(p)}=${n}`;
      await page.goto(`${p.path}?lang=en&eulr=1,2,3&units=grad&${state(1)}&${state(4)}`);
      const notices = page.locator('.notice');
      await expect(
        notices.filter({ hasText: 'Ignored URL parameter “eulr”: not a parameter of this page' }),
      ).toHaveCount(1);
      await expect(notices.filter({ hasText: 'Ignored URL parameter “units”: expected one of deg, rad' })).toHaveCount(
        1,
      );
      await expect(
        notices.filter({ hasText: `Ignored URL parameter “${paramName(p)}”: given 2 times: the first one is used` }),
      ).toHaveCount(1);
      if (p.slider) await expect(page.getByRole('textbox', { name: p.slider.field })).toHaveValue('1.00');
      await page.goto(`${p.path}?lang=fr&${paramName(p)}=${p.malformed.value}`);
      await expect(notices).toContainText(p.malformed.fr);
    });
  });
}

test('each page links to the previous and the next page of the lecture, in its language', async ({ page }) => {
  await page.goto('representations/?lang=fr');
  const order = page.getByRole('navigation', { name: 'Dans l’ordre du cours' });
  await expect(order.getByRole('link')).toHaveCount(1); // the first page: no previous one
  await order.getByRole('link', { name: 'Angles d’Euler et blocage de cardan →' }).click();
  await expect(page).toHaveURL(/\/euler\/\?.*lang=fr/);
  await page
    .getByRole('navigation', { name: 'Dans l’ordre du cours' })
    .getByRole('link', { name: '← Une rotation, toutes les notations' })
    .click();
  await expect(page).toHaveURL(/\/representations\/\?.*lang=fr/);
  // radians, once chosen, follow the reader to the next page and back to the gallery
  await page.goto('euler/?lang=en&units=rad');
  await expect(page.getByRole('link', { name: 'Axis-angle & Rodrigues →' })).toHaveAttribute(
    'href',
    '../axis-angle/?lang=en&units=rad',
  );
  await expect(page.getByRole('link', { name: 'All pages' })).toHaveAttribute('href', '../?lang=en&units=rad');
});

test('gallery: every page, linked, in FR and EN', async ({ page, consoleErrors }) => {
  await page.goto('?lang=en');
  await expect(
    page.getByRole('heading', { level: 1, name: 'Rotations in 3D — an interactive companion' }),
  ).toBeVisible();
  // the lecture's pages, the lecturer's page and the API reference
  const cards = registry.lecture.length + 2;
  await expect(page.locator('.gallery li')).toHaveCount(cards);
  await expect(page.locator('.gallery li h3 a')).toHaveCount(cards);
  // the lecture's section titles: French as on the slides, with their English
  await expect(page.getByText('Lecture: “Focus sur quaternions” (Quaternions)')).toBeVisible();
  // grouped by the lecture's parts, in its order
  await expect(page.getByRole('heading', { level: 2 })).toHaveText([
    'Representing rotations',
    'Interpolating rotations and transforms',
    'Transforms, the camera, the ArcBall and normals',
    'Exercises',
    'For lecturers',
  ]);
  await expect(
    page.getByRole('region', { name: 'Representing rotations' }).getByRole('heading', { level: 3 }),
  ).toHaveText([
    'Same rotation, every notation',
    'Euler angles & gimbal lock',
    'Axis-angle & Rodrigues',
    'Quaternions: the algebra, and how they rotate',
  ]);
  await galleryPicturesShown(page, 'en'); // issue 27: each card's picture
  await page.getByRole('link', { name: 'Euler angles & gimbal lock' }).click();
  await expect(page).toHaveURL(/\/euler\/\?.*lang=en/);
  await page.goto('?lang=fr');
  await expect(page.locator('html')).toHaveAttribute('lang', 'fr');
  await expect(page.getByRole('link', { name: 'Une rotation, toutes les notations' })).toBeVisible();
  await expect(page.getByText('Cours : « Focus sur quaternions »')).toBeVisible();
  await galleryPicturesShown(page, 'fr'); // issue 27
  const results = await new AxeBuilder({ page }).analyze();
  expect(results.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => v.id)).toEqual(
    [],
  );
  expect(consoleErrors).toEqual([]);
});

// Without WebGL the page says so, and its numbers and formulas still work: a browser with WebGL off (one per worker).
for (const { path, slider } of pages.filter((p) => p.slider)) {
  noWebgl(`${path} without WebGL: a message, and the numbers still follow`, async ({ noWebglBrowser, baseURL }) => {
    const context = await noWebglBrowser.newContext({ baseURL });
    try {
      const page = await context.newPage();
      await page.goto(`${path}?lang=en`);
      await expect(page.getByText('This browser cannot show the 3D view (WebGL is not available)')).toBeVisible();
      await expect(page.locator('.viewport canvas')).toHaveCount(0);
      await readerScrolled(page); // on some pages every formula lies below the first screen
      await expect(page.locator('.katex').first()).toBeVisible();
      await page.getByRole('slider', { name: slider!.name }).fill('45');
      await expect(page.getByRole('textbox', { name: slider!.field })).toHaveValue('45.00');
    } finally {
      await context.close();
    }
  });
}

// History (item 21): discrete changes make entries of their own, drags follow in the current one; Back restores each state.
test('history: a mode, then a preset, then Back twice restores each state, and the page does not leave', async ({
  page,
}) => {
  await page.goto('camera/?lang=en&theta=30');
  const mode = page.getByRole('combobox', { name: 'The camera is set by' });
  const theta = page.getByRole('textbox', { name: 'θ (°)' });
  await expect(mode).toHaveValue('spherical');
  const entries = await page.evaluate(() => history.length);
  await page.getByRole('slider', { name: 'θ' }).fill('40'); // a slider follows in the first entry
  await expect(page).toHaveURL(/theta=40(&|$)/);
  await mode.selectOption('lookat');
  await expect(page).toHaveURL(/mode=lookat/);
  await page.getByRole('button', { name: 'φ = 0 (the pole)' }).click();
  await expect(page).toHaveURL(/phi=0(&|$)/);
  await expect(mode).toHaveValue('spherical');
  expect(await page.evaluate(() => history.length)).toBe(entries + 2);
  await page.goBack();
  await expect(page).toHaveURL(/mode=lookat/);
  await expect(mode).toHaveValue('lookat');
  await page.goBack();
  await expect(page).toHaveURL(/camera\/\?.*theta=40(&|$)/);
  await expect(mode).toHaveValue('spherical');
  await expect(theta).toHaveValue('40.00');
  await expect(page.getByRole('heading', { level: 1, name: 'The view matrix' })).toBeVisible();
  await page.goForward();
  await expect(mode).toHaveValue('lookat');
});
