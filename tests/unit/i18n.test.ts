import { describe, expect, it } from 'vitest';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';
import { detectLang, formatNumber, translator, type PageCatalog } from '../../src/i18n';
import { registry } from '../../src/catalog';

/** Every page's own catalog, by its folder. */
const pageCatalogs = Object.fromEntries(
  Object.entries(import.meta.glob<{ messages: PageCatalog }>('../../src/pages/*/messages.ts', { eager: true })).map(
    ([path, { messages }]) => [/([^/]+)\/messages\.ts$/.exec(path)![1]!, messages],
  ),
);

/** The shared catalog and every registered page's own: each a whole, and none repeating another's key. */
const CATALOGS: Record<string, PageCatalog> = {
  shared: { en, fr },
  ...Object.fromEntries(registry.ids.filter((id) => id in pageCatalogs).map((id) => [id, pageCatalogs[id]!])),
};

describe('i18n', () => {
  it('every registered page has its own catalog (messages.ts), and every catalog is a registered page’s', () => {
    expect(registry.unlisted(Object.keys(pageCatalogs))).toEqual({ missing: [], unknown: [] });
  });
  it.each(Object.entries(CATALOGS))(
    '%s: fr and en have the same keys, none empty, the same placeholders',
    (_, catalog) => {
      expect(Object.keys(catalog.fr).sort()).toEqual(Object.keys(catalog.en).sort());
      const holes = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
      for (const key of Object.keys(catalog.en)) {
        expect(catalog.fr[key]!.trim(), key).not.toBe('');
        expect(holes(catalog.fr[key]!), key).toEqual(holes(catalog.en[key]!));
      }
    },
  );
  it.each(Object.entries(CATALOGS))('%s: no French message left in English', (_, catalog) => {
    // two of English's commonest words, outside placeholders and `code` (a URL's `from`, `keys=`): a string left untranslated
    const english = (s: string) =>
      (s.replace(/\{\w+\}|`[^`]*`/g, '').match(/\b(the|is|and|of|with|its|when|from)\b/g) ?? []).length >= 2;
    expect(Object.keys(catalog.fr).filter((key) => english(catalog.fr[key]!))).toEqual([]);
  });
  it('no key is in two catalogs (a page’s string never shadows a shared one)', () => {
    const keys = Object.values(CATALOGS).flatMap((c) => Object.keys(c.en));
    expect(keys.length).toBe(new Set(keys).size);
  });
  it('a page’s translator finds its own strings and the shared ones', () => {
    const t = translator('fr', CATALOGS.euler);
    expect(t('euler.play')).toBe(CATALOGS.euler!.fr['euler.play']);
    expect(t('site.gallery')).toBe('Toutes les pages');
  });
  it('uses the lecture’s French terms', () => {
    const all = Object.values(CATALOGS)
      .map((c) => Object.values(c.fr).join(' '))
      .join(' ');
    for (const term of [
      'angles d’Euler',
      'blocage de cardan',
      'axe-angle',
      'quaternion unitaire',
      'matrice de rotation',
      'intrinsèque',
      'extrinsèque',
    ]) {
      expect(all.toLowerCase()).toContain(term.toLowerCase());
    }
  });
  it('?lang= wins, then the browser languages, then English', () => {
    expect(detectLang('fr', ['en-US'])).toBe('fr');
    expect(detectLang(null, ['fr-CA', 'en'])).toBe('fr');
    expect(detectLang('de', ['de-DE'])).toBe('en');
    expect(detectLang('<script>', [])).toBe('en');
  });
  it('fills placeholders as text and formats numbers per language', () => {
    expect(translator('en')('input.outOfRange', { value: '<b>', min: 0, max: 1 })).toBe(
      'Out of range: <b>. Expected between 0 and 1.',
    );
    expect(formatNumber(-0.5, 'fr', 2)).toBe('−0,50');
    expect(formatNumber(-0.00001, 'en', 2)).toBe('0.00');
  });
});
