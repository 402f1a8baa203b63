// The gallery's pictures (issue 27): node scripts/make-gallery-pictures.mjs, by hand after `npx vite build`; its output,
// public/gallery/<page id>.webp, is committed. Each page opens in its default state on a `vite preview` of dist/ (port
// PORT, 4291 by default) and "Download figure" makes its PNG, as a reader's click does (the page's own figure code:
// 1280 × 720, white); a page without a 3D view (exercises, the lecturer's page) gives a screenshot of its main region.
// The browser scales it down to GALLERY_PICTURE (src/gallery-pictures.ts) and encodes WebP; a file over its byte budget
// fails the script (and tests/unit/gallery-pictures.test.ts).
import { chromium } from '@playwright/test';
import { preview, runnerImport } from 'vite';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const load = async (file) =>
  (await runnerImport(join(root, file), { configFile: false, root, logLevel: 'warn' })).module;
const { registry } = await load('src/catalog.ts');
const { GALLERY_PICTURE, pictureFile } = await load('src/gallery-pictures.ts');
const { launchOptions } = await load('playwright.config.ts');
/** The figure's size as the panel offers it (FIGURE_SIZES' 16:9 one at 1280 × 720) and its background. */
const FIGURE = { size: '1280 × 720 (16:9)', background: 'white' };
const TEXT_WIDTH_PX = 960;
const NETWORK_QUIET_MS = 10_000;
const port = Number(process.env.PORT ?? 4291);

/**
 * The page drawn as a reader first sees it: the network quiet (the lecturer's lazy previews may keep it busy: then
 * after NETWORK_QUIET_MS), its fonts in, two frames drawn.
 */
async function settled(page) {
  await page.waitForLoadState('networkidle', { timeout: NETWORK_QUIET_MS }).catch(() => {});
  await page.evaluate(() => document.fonts.ready);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

/** The page's PNG as "Download figure" writes it: the panel opened, the size and background chosen, the button pressed. */
async function figurePng(page) {
  await page.locator('details.figure-tools > summary').click();
  const png = page.locator('.figure-png');
  await png.getByLabel('Size').selectOption({ label: FIGURE.size });
  await png.getByLabel('Background').selectOption(FIGURE.background);
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    png.getByRole('button', { name: 'Download PNG' }).click(),
  ]);
  return readFileSync(await download.path());
}

/**
 * A page without a 3D view: its main region, at the figure's aspect, from its top, laid out at TEXT_WIDTH_PX (its text
 * larger in the picture than at 1280 px).
 */
async function mainRegionPng(page) {
  await page.setViewportSize({ width: TEXT_WIDTH_PX, height: 800 });
  const box = await page.locator('main').boundingBox();
  const clip = { ...box, height: (box.width * GALLERY_PICTURE.height) / GALLERY_PICTURE.width };
  const png = await page.screenshot({ clip });
  await page.setViewportSize({ width: 1280, height: 800 });
  return png;
}

/** The PNG scaled down in the browser (a 2D canvas, in halving steps for a smooth result) and encoded as WebP. */
async function webp(page, png) {
  const dataUrl = await page.evaluate(
    async ({ src, width, height, quality }) => {
      const image = new Image();
      image.src = src;
      await image.decode();
      let from = image;
      let [w, h] = [image.width, image.height];
      do {
        [w, h] = [Math.max(width, Math.round(w / 2)), Math.max(height, Math.round(h / 2))];
        const step = document.createElement('canvas');
        Object.assign(step, { width: w, height: h });
        const g = step.getContext('2d');
        g.imageSmoothingQuality = 'high';
        g.fillStyle = '#ffffff';
        g.fillRect(0, 0, w, h);
        g.drawImage(from, 0, 0, w, h);
        from = step;
      } while (w > width);
      return from.toDataURL('image/webp', quality);
    },
    { src: `data:image/png;base64,${png.toString('base64')}`, ...GALLERY_PICTURE },
  );
  if (!dataUrl.startsWith('data:image/webp;')) throw new Error('this browser does not encode WebP');
  return Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64');
}

const server = await preview({
  root,
  configFile: join(root, 'vite.config.ts'),
  logLevel: 'warn',
  preview: { host: '127.0.0.1', port, strictPort: true },
});
const browser = await chromium.launch(launchOptions()); // the e2e suite's Chromium and flags
const failed = [];
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  page.on('pageerror', (e) => failed.push(`${page.url()}: ${e.message}`));
  mkdirSync(join(root, 'public/gallery'), { recursive: true });
  for (const { id } of registry.pages) {
    await page.goto(`http://127.0.0.1:${port}/${id}/?lang=en`, { waitUntil: 'load' });
    await settled(page);
    const hasView = (await page.locator('.viewport canvas').count()) > 0;
    const file = join(root, 'public', pictureFile(id));
    const bytes = await webp(page, hasView ? await figurePng(page) : await mainRegionPng(page));
    writeFileSync(file, bytes);
    const kb = bytes.length / 1024;
    console.log(`${pictureFile(id).padEnd(32)} ${kb.toFixed(1).padStart(5)} KB  ${hasView ? 'figure' : 'main region'}`);
    if (bytes.length > GALLERY_PICTURE.maxBytes) failed.push(`${id}: ${kb.toFixed(1)} KB, over the budget`);
  }
} finally {
  await browser.close();
  await new Promise((done) => server.httpServer.close(done));
}
if (failed.length) {
  console.error(failed.join('\n'));
  process.exit(1);
}
