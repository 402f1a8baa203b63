/** "Download figure" in e2e: the footer's panel driven as a reader does, the PNG read back (size from its IHDR, pixels in the browser). */
import { expect, type Download, type Page } from '@playwright/test';
import { readFile } from 'node:fs/promises';

export interface FigureChoice {
  readonly size: '1920 × 1080 (16:9)' | '1280 × 720 (16:9)' | '1080 × 1080 (square)';
  readonly background: 'Transparent' | 'White' | typeof DARK;
  readonly readout?: boolean;
}

/** The background option for a dark slide (issue 23). */
export const DARK = 'Transparent, for a dark slide (light lines and labels)';

/** The footer's panel: its controls are found in it (a page may have its own "Size"). */
export const figurePanel = (page: Page) => page.locator('details.figure-tools');

export async function openFigurePanel(page: Page): Promise<void> {
  const summary = page.getByText('Download figure', { exact: true });
  if (!(await figurePanel(page).evaluate((d) => (d as HTMLDetailsElement).open))) await summary.click();
}

async function downloaded(page: Page, button: string | RegExp): Promise<{ download: Download; bytes: Buffer }> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    figurePanel(page).getByRole('button', { name: button }).click(),
  ]);
  return { download, bytes: await readFile((await download.path())!) };
}

/** Chooses the figure's options in the panel and downloads its PNG. */
export async function downloadPng(page: Page, choice: FigureChoice): Promise<{ name: string; png: Buffer }> {
  await openFigurePanel(page);
  const panel = figurePanel(page);
  await panel.getByRole('combobox', { name: 'Size' }).selectOption({ label: choice.size });
  await panel.getByRole('combobox', { name: 'Background' }).selectOption({ label: choice.background });
  await panel
    .getByRole('checkbox', { name: 'With the main formula beside the view' })
    .setChecked(choice.readout ?? false);
  const { download, bytes } = await downloaded(page, 'Download PNG');
  await expect(page.locator('.figure-status')).toHaveText(`Downloaded ${download.suggestedFilename()}`);
  return { name: download.suggestedFilename(), png: bytes };
}

export async function downloadText(
  page: Page,
  button: 'Download SVG' | RegExp,
): Promise<{ name: string; text: string }> {
  await openFigurePanel(page);
  const { download, bytes } = await downloaded(page, button);
  return { name: download.suggestedFilename(), text: bytes.toString('utf8') };
}

/** A PNG's width and height, from its IHDR chunk. */
export function pngSize(png: Buffer): [number, number] {
  expect(png.subarray(12, 16).toString('latin1')).toBe('IHDR');
  return [png.readUInt32BE(16), png.readUInt32BE(20)];
}

export interface PngStats {
  /** The variance of the luminance over the image (a blank one has ~0). */
  readonly variance: number;
  /** RGBA of the four corners' pixels. */
  readonly corners: readonly (readonly number[])[];
  /** Pixels within `tolerance` of `color` in each rectangle asked for. */
  readonly matches: readonly number[];
}

/**
 * Two PNGs of one figure, pixel by pixel: of the pixels opaque and near black in `dark` (a black arrow, a label's
 * letters), how many there are and how many are light (luminance over 180) in `light`.
 */
export async function darkPixelsTurnedLight(
  page: Page,
  dark: Buffer,
  light: Buffer,
): Promise<{ dark: number; light: number }> {
  return page.evaluate(
    async (images) => {
      const pixels = async (base64: string) => {
        const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${base64}`)).blob());
        const g = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
        g.drawImage(bitmap, 0, 0);
        return g.getImageData(0, 0, bitmap.width, bitmap.height).data;
      };
      const [a, b] = [await pixels(images[0]), await pixels(images[1])];
      const luminance = (d: Uint8ClampedArray, i: number) => 0.3 * d[i]! + 0.6 * d[i + 1]! + 0.1 * d[i + 2]!;
      let darkCount = 0,
        lightCount = 0;
      for (let i = 0; i < a.length; i += 4) {
        if (a[i + 3]! < 250 || luminance(a, i) > 50) continue;
        darkCount++;
        if (b[i + 3]! > 200 && luminance(b, i) > 180) lightCount++;
      }
      return { dark: darkCount, light: lightCount };
    },
    [dark.toString('base64'), light.toString('base64')] as const,
  );
}

/** Reads the PNG's pixels in the browser: its variance, its corners, and how many pixels of a colour are in some rectangles. */
export async function pngStats(
  page: Page,
  png: Buffer,
  color: readonly number[] = [0, 0, 0],
  rects: readonly (readonly [number, number, number, number])[] = [],
): Promise<PngStats> {
  return page.evaluate(
    async ({ base64, color, rects }) => {
      const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${base64}`)).blob());
      const c = new OffscreenCanvas(bitmap.width, bitmap.height);
      const g = c.getContext('2d')!;
      g.drawImage(bitmap, 0, 0);
      const { data, width, height } = g.getImageData(0, 0, bitmap.width, bitmap.height);
      let sum = 0,
        sum2 = 0,
        n = 0;
      for (let i = 0; i < data.length; i += 4 * 7) {
        const y = (0.3 * data[i]! + 0.6 * data[i + 1]! + 0.1 * data[i + 2]!) * (data[i + 3]! / 255);
        sum += y;
        sum2 += y * y;
        n++;
      }
      const at = (x: number, y: number) => [...data.subarray((y * width + x) * 4, (y * width + x) * 4 + 4)];
      const matches = rects.map(([x0, y0, w, h]) => {
        let count = 0;
        for (let y = Math.max(0, Math.round(y0)); y < Math.min(height, y0 + h); y++) {
          for (let x = Math.max(0, Math.round(x0)); x < Math.min(width, x0 + w); x++) {
            const p = at(x, y);
            if (
              p[3]! > 200 &&
              Math.abs(p[0]! - color[0]!) + Math.abs(p[1]! - color[1]!) + Math.abs(p[2]! - color[2]!) < 60
            )
              count++;
          }
        }
        return count;
      });
      return {
        variance: sum2 / n - (sum / n) ** 2,
        corners: [at(0, 0), at(width - 1, 0), at(0, height - 1), at(width - 1, height - 1)],
        matches,
      };
    },
    { base64: png.toString('base64'), color, rects },
  );
}
