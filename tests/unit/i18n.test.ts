import { describe, expect, it } from 'vitest';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';
import { detectLang, formatNumber, translator, type PageCatalog } from '../../src/i18n';
import { messages as representations } from '../../src/pages/representations/messages';
import { messages as eulerPage } from '../../src/pages/euler/messages';
import { messages as axisAngle } from '../../src/pages/axis-angle/messages';
import { messages as quaternions } from '../../src/pages/quaternions/messages';
import { messages as affine } from '../../src/pages/affine/messages';
import { messages as interpolation } from '../../src/pages/interpolation/messages';
import { messages as cameraPage } from '../../src/pages/camera/messages';
import { messages as arcballPage } from '../../src/pages/arcball/messages';
import { messages as transformsPage } from '../../src/pages/transforms/messages';
import { messages as normalsPage } from '../../src/pages/normals/messages';
import { messages as exercisesPage } from '../../src/pages/exercises/messages';
import { messages as lecturerPage } from '../../src/pages/lecturer/messages';

/** The shared catalog and every page's own: each a whole, and none repeating another's key. */
const CATALOGS: Record<string, PageCatalog> = {
  shared: { en, fr },
  representations,
  euler: eulerPage,
  'axis-angle': axisAngle,
  quaternions,
  affine,
  interpolation,
  arcball: arcballPage,
  camera: cameraPage,
  transforms: transformsPage,
  normals: normalsPage,
  exercises: exercisesPage,
  lecturer: lecturerPage,
};

describe('i18n', () => {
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
  it('no key is in two catalogs (a page’s string never shadows a shared one)', () => {
    const keys = Object.values(CATALOGS).flatMap((c) => Object.keys(c.en));
    expect(keys.length).toBe(new Set(keys).size);
  });
  it('a page’s translator finds its own strings and the shared ones', () => {
    const t = translator('fr', eulerPage);
    expect(t('euler.play')).toBe(eulerPage.fr['euler.play']);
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
