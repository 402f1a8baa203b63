/**
 * The page registry: one list of pages, each page's own meta.ts, that everything needing pages reads
 * (src/catalog.ts). A probe page added in memory reaches the gallery's groups, the lecture's order, the
 * slide map's ids and the section titles' check: what the README's "Adding a page" says.
 */
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import type { MessageKey } from '../../src/i18n';
import { en } from '../../src/i18n/en';
import { fr } from '../../src/i18n/fr';
import { LECTURE_SECTIONS_EN, LECTURE_SECTIONS_FR } from '../../src/i18n/sections';
import { metasOf, pageRegistry, type RegisteredMeta, type Registry } from '../../src/registry';
import { registry } from '../../src/catalog';
import { PAGE_IDS } from '../../src/pages/lecturer/state';

const pagesDir = resolve(import.meta.dirname, '../../src/pages');
/** The folders of src/pages that hold `file`. */
const foldersWith = (file: string) => readdirSync(pagesDir).filter((d) => existsSync(resolve(pagesDir, d, file)));
const sorted = (ids: readonly string[]) => [...ids].sort();

/**
 * The lecture pages' section keys with no title in `titles` (src/i18n/sections.ts, which may not import the
 * registry: i18n is below the pages), and the titles no page's section names.
 */
const sectionGaps = (r: Registry, titles: Readonly<Record<string, string>>) => ({
  untitled: r.sections.filter((key) => !(key in titles)),
  unused: Object.keys(titles).filter((key) => !(r.sections as readonly string[]).includes(key)),
});

const LECTURE = [
  'representations',
  'euler',
  'axis-angle',
  'quaternions',
  'interpolation',
  'affine',
  'transforms',
  'camera',
  'arcball',
  'normals',
  'exercises',
];

describe('the page registry (every src/pages/*/meta.ts)', () => {
  it('gives the lecture as it was: its parts in order, each with its pages in order', () => {
    expect(registry.parts.map((part) => [part.title, part.pages.map((m) => m.id)])).toEqual([
      ['part.rotations', ['representations', 'euler', 'axis-angle', 'quaternions']],
      ['part.interpolation', ['interpolation', 'affine']],
      ['part.transforms', ['transforms', 'camera', 'arcball', 'normals']],
      ['part.exercises', ['exercises']],
    ]);
    expect(registry.lectureIds).toEqual(LECTURE);
  });
  it('registers the lecturer page too, with no step: in the ids, in no part, with no previous or next', () => {
    expect(registry.ids).toEqual([...LECTURE, 'lecturer']);
    expect(registry.page('lecturer')!.lecture).toBeUndefined();
    expect(registry.neighbours('lecturer')).toEqual({ previous: null, next: null });
  });
  it('orders previous/next by the lecture', () => {
    expect(registry.neighbours('representations')).toEqual({ previous: null, next: registry.page('euler') });
    expect(registry.neighbours('quaternions').next!.id).toBe('interpolation'); // across a part
    expect(registry.neighbours('exercises')).toEqual({ previous: registry.page('normals'), next: null });
  });
  it('is every folder Vite builds (one with an index.html, online and offline), each with its meta.ts', () => {
    expect(foldersWith('index.html')).toEqual(sorted(registry.ids));
    expect(foldersWith('meta.ts')).toEqual(sorted(registry.ids));
  });
  it('gives the slide map its pages: the lecture pages, in order', () => {
    expect(PAGE_IDS).toEqual(registry.lectureIds);
  });
  it('the gallery can show every lecture page: title, goal, section and part are shared strings, in both languages', () => {
    for (const meta of registry.lecture)
      for (const key of [meta.title, meta.goal, meta.section, meta.lecture!.part]) {
        expect(en, `${meta.id}: ${key}`).toHaveProperty([key]);
        expect(fr, `${meta.id}: ${key}`).toHaveProperty([key]);
      }
  });
  it('every lecture page’s section has its title in src/i18n/sections.ts, and every title there is a page’s', () => {
    expect(sectionGaps(registry, LECTURE_SECTIONS_EN)).toEqual({ untitled: [], unused: [] });
    expect(sectionGaps(registry, LECTURE_SECTIONS_FR)).toEqual({ untitled: [], unused: [] });
  });
});

describe('adding a page: a probe page, in memory, reaches everything that lists pages', () => {
  const key = (k: string) => k as MessageKey;
  const probe: RegisteredMeta = {
    id: 'registry-probe',
    title: key('probe.title'),
    goal: key('probe.goal'),
    section: key('probe.section'),
    lecture: { part: 'part.rotations', step: 4.25 }, // after the quaternions, before the interpolation
  };
  const withProbe = pageRegistry([...registry.pages, probe]);

  it('the gallery: in its part’s group, at its step', () => {
    expect(withProbe.parts.map((part) => part.pages.map((m) => m.id))[0]).toEqual([
      'representations',
      'euler',
      'axis-angle',
      'quaternions',
      'registry-probe',
    ]);
    expect(withProbe.parts).toHaveLength(registry.parts.length);
  });
  it('the lecture order: previous and next of it and of its neighbours', () => {
    expect(withProbe.neighbours('registry-probe')).toEqual({
      previous: registry.page('quaternions'),
      next: registry.page('interpolation'),
    });
    expect(withProbe.neighbours('quaternions').next).toBe(probe);
    expect(withProbe.neighbours('interpolation').previous).toBe(probe);
  });
  it('the slide map’s ids and the list of ids', () => {
    expect(withProbe.lectureIds).toEqual([...LECTURE.slice(0, 4), 'registry-probe', ...LECTURE.slice(4)]);
    expect(withProbe.ids).toContain('registry-probe');
    expect(withProbe.page('registry-probe')).toBe(probe);
  });
  it('the section titles: its section is named as untitled until src/i18n/sections.ts gives it one', () => {
    expect(withProbe.sections).toContain('probe.section');
    expect(sectionGaps(withProbe, LECTURE_SECTIONS_EN)).toEqual({ untitled: ['probe.section'], unused: [] });
    const titled = { ...LECTURE_SECTIONS_EN, 'probe.section': '“Sonde” (Probe)' };
    expect(sectionGaps(withProbe, titled)).toEqual({ untitled: [], unused: [] });
  });
  it('the lists kept per page (the e2e PAGES entries, the bench, the catalogs): missing until it has its entry', () => {
    expect(withProbe.unlisted(registry.ids)).toEqual({ missing: ['registry-probe'], unknown: [] });
    expect(withProbe.unlisted([...registry.ids, 'registry-probe'])).toEqual({ missing: [], unknown: [] });
    expect(registry.unlisted([...registry.ids, 'registry-probe'])).toEqual({
      missing: [],
      unknown: ['registry-probe'],
    });
    expect(withProbe.unlisted(LECTURE, { lecturer: 'its own suite' })).toEqual({
      missing: ['registry-probe'],
      unknown: [],
    });
    expect(registry.unlisted(LECTURE, { lecturer: 'its own suite', 'registry-probe': 'gone' }).unknown).toEqual([
      'registry-probe',
    ]);
  });
  it('a part of its own: a new gallery group, where its step puts it', () => {
    const own = pageRegistry([...registry.pages, { ...probe, lecture: { part: key('part.probe'), step: 12 } }]);
    expect(own.parts.map((part) => part.title)).toEqual([...registry.parts.map((part) => part.title), 'part.probe']);
    expect(own.neighbours('exercises').next!.id).toBe('registry-probe');
  });
  it('registered with no step (as the lecturer page): in the ids, in no group, no step of the lecture', () => {
    const aside = pageRegistry([...registry.pages, { ...probe, lecture: undefined }]);
    expect(aside.ids).toContain('registry-probe');
    expect(aside.lectureIds).toEqual(LECTURE);
    expect(aside.parts).toEqual(registry.parts);
    expect(aside.neighbours('registry-probe')).toEqual({ previous: null, next: null });
  });
  it('found by the glob in its own folder: its id must be its folder’s name (its URL)', () => {
    expect(metasOf({ './pages/registry-probe/meta.ts': { meta: probe } })).toEqual([probe]);
    expect(() => metasOf({ './pages/other/meta.ts': { meta: probe } })).toThrow(/not its folder/);
  });
  it('refuses a second page with its id, a step already taken, a part split by another, an id that is no folder name', () => {
    expect(() => pageRegistry([...registry.pages, probe, probe])).toThrow(/two pages have the id “registry-probe”/);
    const at = (step: number, part = 'part.rotations') => ({ ...probe, lecture: { part: key(part), step } });
    expect(() => pageRegistry([...registry.pages, at(4)])).toThrow(/quaternions and registry-probe share step 4/);
    expect(() => pageRegistry([...registry.pages, at(5.5)])).toThrow(/part\.rotations are not consecutive/);
    expect(() => pageRegistry([...registry.pages, { ...probe, id: 'Probe page' }])).toThrow(/kebab-case/);
  });
});
