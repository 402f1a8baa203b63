/** The gallery's pictures (issue 27): one WebP per registered page, within its byte budget, each with its own alt text. */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { registry } from '../../src/catalog';
import { GALLERY_PICTURE, PICTURE_ALT, pictureFile } from '../../src/gallery-pictures';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';

const PUBLIC = resolve(import.meta.dirname, '../../public');
/** The shared catalogs, by language, read by any key (the alt texts are there, not in a page's messages). */
const CATALOGS: Readonly<Record<'en' | 'fr', Readonly<Record<string, string>>>> = { en, fr };

/**
 * A WebP's size from its header (RIFF, then a lossy `VP8 ` frame — what Chromium's canvas encodes — or an extended
 * `VP8X` one); null if the bytes are no WebP.
 */
function webpSize(bytes: Buffer): { width: number; height: number } | null {
  if (bytes.toString('latin1', 0, 4) !== 'RIFF' || bytes.toString('latin1', 8, 12) !== 'WEBP') return null;
  const chunk = bytes.toString('latin1', 12, 16);
  if (chunk === 'VP8 ' && bytes.readUIntBE(23, 3) === 0x9d012a)
    return { width: bytes.readUInt16LE(26) & 0x3fff, height: bytes.readUInt16LE(28) & 0x3fff };
  if (chunk === 'VP8X') return { width: bytes.readUIntLE(24, 3) + 1, height: bytes.readUIntLE(27, 3) + 1 };
  return null;
}

describe('the gallery’s pictures', () => {
  it('every registered page has one, and none is of no page', () => {
    expect(registry.unlisted(Object.keys(PICTURE_ALT))).toEqual({ missing: [], unknown: [] });
    const files = readdirSync(resolve(PUBLIC, 'gallery')).map((name) => `gallery/${name}`);
    expect(files.sort()).toEqual(registry.ids.map(pictureFile).sort());
  });

  it.each(registry.ids)('%s: a WebP of the gallery’s size, within its byte budget', (id) => {
    const path = resolve(PUBLIC, pictureFile(id));
    expect(existsSync(path)).toBe(true);
    const bytes = readFileSync(path);
    expect(bytes.length).toBeGreaterThan(1000); // a picture, not an empty canvas's
    expect(bytes.length).toBeLessThanOrEqual(GALLERY_PICTURE.maxBytes);
    expect(webpSize(bytes)).toEqual({ width: GALLERY_PICTURE.width, height: GALLERY_PICTURE.height });
  });

  it('each alt text says what its picture shows: its own in each language, EN and FR apart', () => {
    for (const catalog of Object.values(CATALOGS)) {
      const alts = registry.ids.map((id) => catalog[PICTURE_ALT[id]!] ?? '');
      for (const alt of alts) expect(alt.length).toBeGreaterThan(40);
      expect(new Set(alts).size).toBe(alts.length);
      // what it shows, not what it is
      for (const alt of alts) expect(alt).not.toMatch(/screenshot|capture d’écran|picture of|image de/i);
    }
    for (const id of registry.ids) expect(CATALOGS.fr[PICTURE_ALT[id]!]).not.toBe(CATALOGS.en[PICTURE_ALT[id]!]);
  });
});
