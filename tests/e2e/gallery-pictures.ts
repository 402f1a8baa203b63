/**
 * The gallery's pictures (issue 27), checked on the gallery test's own loads (tests/e2e/pages.spec.ts): one per page,
 * lazy, sized, its alt text in the page's language, and each loaded once scrolled into view.
 */
import type { Page } from '@playwright/test';
import { expect } from './fixtures';
import { registry } from './registry';
import { GALLERY_PICTURE, PICTURE_ALT, pictureFile } from '../../src/gallery-pictures';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';

export async function galleryPicturesShown(page: Page, lang: 'en' | 'fr'): Promise<void> {
  const catalog: Readonly<Record<string, string>> = { en, fr }[lang]; // the shared catalog, read by any key
  await expect(page.locator('.gallery img')).toHaveCount(registry.ids.length);
  for (const id of registry.ids) {
    const picture = page.locator(`.gallery img[src="${pictureFile(id)}"]`);
    await expect(picture).toHaveAttribute('alt', catalog[PICTURE_ALT[id]!]!);
    await expect(picture).toHaveAttribute('loading', 'lazy');
    await expect(picture).toHaveAttribute('width', String(GALLERY_PICTURE.width));
    await expect(picture).toHaveAttribute('height', String(GALLERY_PICTURE.height));
    await picture.scrollIntoViewIfNeeded();
    await expect
      .poll(() => picture.evaluate((img: HTMLImageElement) => img.complete && img.naturalWidth))
      .toBe(GALLERY_PICTURE.width);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
}
