/** The slide map's data: every slide of the lecture, in its order, each link a page that uses all of its state. */
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseReportingUnknown, type Parsed } from '../../src/ui/page';
import { SLIDES } from '../../src/pages/lecturer/slides';
import { PAGE_IDS } from '../../src/pages/lecturer/state';
import { registry } from '../../src/catalog';
import { fromBuild } from '../../src/pages/affine/state';
import { urlNumbers } from '../../src/ui/url';
import { CARD_IDS } from './card-ids';

/** Every page's parse, by its folder: the slide map's pages are the registry's lecture pages. */
const states = import.meta.glob<{ parse: (params: URLSearchParams) => Parsed<unknown> }>('../../src/pages/*/state.ts', {
  eager: true,
});
const parserOf = (id: string) => states[`../../src/pages/${id}/state.ts`]?.parse;

const root = resolve(import.meta.dirname, '../..');
const lecture = readFileSync(resolve(root, 'tests/fixtures/rotations-lecture-fr.md'), 'utf8').split('\n');
/** A line as the map shows it: no Markdown bold, no link brackets, one kind of apostrophe. */
const plain = (line: string) =>
  line
    .replace(/\*\*/g, '')
    .replace(/^<(.*)>$/, '$1')
    .replace(/’/g, "'")
    .trim();

/**
 * The lecture's own slide breaks: the first line after two blank lines or more, unless it goes on the
 * slide before (a list item, a formula, the next question of the same exercise slide).
 */
const afterBreaks = lecture.flatMap((line, i) => {
  let blanks = 0;
  while (i - blanks - 1 >= 0 && lecture[i - blanks - 1]!.trim() === '') blanks++;
  return line.trim() !== '' && (blanks >= 2 || blanks === i) && !/^(- |\$\$|Q\. )/.test(line) ? [plain(line)] : [];
});
/** Lines after a break that are not a slide's title, and why. */
const NOT_TITLES: Record<string, string> = {
  'Axe angle': 'a column of the summary slide “Résumé pour les rotations”',
  Quaternion: 'a column of the summary slide “Résumé pour les rotations”',
  'Matrix interpolation': 'a picture’s caption on the comparison slide',
  'Euler angle interpolation': 'a picture’s caption on the comparison slide',
  'Quaternion interpolation': 'a picture’s caption on the comparison slide',
  'Mauvaise orientation de la forme': 'a picture’s caption on “Exemple de "Caméra sphérique"”',
};

describe('the slide map', () => {
  it('links to the registry’s lecture pages, in its order, each with its parse', () => {
    expect(PAGE_IDS).toEqual(registry.lectureIds);
    for (const id of PAGE_IDS) expect(parserOf(id), id).toBeTypeOf('function');
  });
  it('every slide is a line of the lecture, in the lecture’s order (a repeated title at its next occurrence)', () => {
    let at = -1;
    for (const slide of SLIDES) {
      const first = slide.opening ?? slide.fr;
      const found = lecture.findIndex((line, i) => i > at && plain(line) === plain(first));
      expect(found, `“${first}” after line ${at + 1}`).toBeGreaterThan(at);
      at = found;
    }
  });
  it('a slide that goes on from the one before has its title, and its first line is a slide break', () => {
    const going = SLIDES.flatMap((slide, i) => (slide.opening ? [[slide, SLIDES[i - 1]!] as const] : []));
    expect(going.map(([slide]) => slide.opening)).toEqual([
      '<http://www.fho-emden.de/~hoffmann/gimbal09082002.pdf>',
      'Attention : Certaines bibliothèques (ancien OpenGL, Three.js)',
      'Algorithme :',
    ]);
    for (const [slide, before] of going) {
      expect(slide.fr).toBe(before.fr);
      expect(afterBreaks).toContain(plain(slide.opening!));
    }
  });
  it('every slide break of the lecture is in the map, as many times as it occurs', () => {
    const titles = SLIDES.map((s) => plain(s.opening ?? s.fr));
    for (const title of afterBreaks.filter((line) => !(line in NOT_TITLES))) {
      expect(titles, title).toContain(title);
      expect(titles.filter((t) => t === title).length, title).toBeGreaterThanOrEqual(
        afterBreaks.filter((l) => l === title).length,
      );
    }
    expect(SLIDES.length).toBeGreaterThanOrEqual(40);
  });
  it.each(SLIDES.map((slide, i) => [i + 1, slide] as const))(
    'slide %i: its page exists and uses every parameter of its state',
    (_, slide) => {
      expect(slide.en.trim()).not.toBe('');
      expect(slide.note.en.trim()).not.toBe('');
      expect(slide.note.fr.trim()).not.toBe('');
      if (!slide.page) {
        expect(slide.query).toBeUndefined();
        return;
      }
      expect(PAGE_IDS).toContain(slide.page);
      expect(existsSync(resolve(root, 'src/pages', slide.page, 'index.html'))).toBe(true);
      const { ignored } = parseReportingUnknown(
        parserOf(slide.page)!,
        new URLSearchParams(Object.entries(slide.query ?? {})),
      );
      expect(ignored).toEqual([]);
    },
  );
  it('the issue’s three examples show what their slides say', () => {
    const on = (fr: string, note: RegExp) => SLIDES.find((s) => s.fr === fr && note.test(s.note.en))!;
    expect(on("Rotation: Focus angles d'Euler", /Limitations/).query).toMatchObject({ conv: 'XYZ', euler: '30,90,20' });
    expect(on("Attention à l'opposé des quaternions", /q₁·q₂ < 0/).query).toMatchObject({ shortest: '0' });
    const arc = on('Interaction avec la caméra - Métaphore ArcBall / Trackball', /hyperbola/).query!;
    const [x, y] = arc.p2!.split(',').map(Number) as [number, number];
    expect(Math.hypot(x, y)).toBeGreaterThan(Math.SQRT1_2); // beyond 1/√2: on the hyperbola
  });
  it('every slide about a card links to it: its focus is a card of its page', () => {
    expect(registry.unlisted(Object.keys(CARD_IDS))).toEqual({ missing: [], unknown: [] });
    for (const slide of SLIDES.filter((s) => s.focus !== undefined))
      expect(CARD_IDS[slide.page!], `${slide.en}: focus=${slide.focus}`).toContain(slide.focus);
    // the slides about one rotation in every notation: the whole page is their subject
    expect(SLIDES.filter((s) => s.page && !s.focus).map((s) => [s.fr, s.page])).toEqual([
      ['Rotations 3D ont 3 degrés de libertés, Représentation non unique', 'representations'],
      ['Résumé pour les rotations', 'representations'],
    ]);
  });
  it('the issue’s mappings: Rx, Ry, Rz on the first Euler slide, the summary table where vectors turn and rotations compose', () => {
    const [first] = SLIDES.filter((s) => s.fr === "Rotation: Focus angles d'Euler");
    expect(first).toMatchObject({ page: 'euler', focus: 'factors', query: { conv: 'XYZ' } });
    const table = SLIDES.find((s) => s.fr === 'Résumé - Correspondence quaternion / matrice-vector')!;
    expect(table).toMatchObject({ page: 'quaternions', focus: 'composition' });
    const matrices = SLIDES.find((s) => s.fr === 'Correspondence quaternion et matrices de rotation')!;
    expect(matrices).toMatchObject({ page: 'quaternions', focus: 'matrix' });
  });
  it('the affine slides give both keys: a change of the page’s default leaves them as their notes say', () => {
    for (const slide of SLIDES.filter((s) => s.page === 'affine'))
      expect(Object.keys(slide.query!), slide.en).toEqual(expect.arrayContaining(['m1', 'm2']));
    const steps = SLIDES.find((s) => s.fr === 'Gestion des transformations affines')!;
    // the note's key: a turn of 170° with a stretch, a squash and a shear
    const key = fromBuild({
      translation: [0, 1.2, 0],
      eulerDeg: [0, 0, 170],
      scale: [1.5, 0.8, 0.8],
      shear: [0.3, 0, 0],
    });
    expect(steps.query!.m2).toBe(urlNumbers(key));
  });
  it('slides with nothing to show are title slides, and every page has at least one slide', () => {
    expect(SLIDES.filter((s) => !s.page).map((s) => s.fr)).toEqual(['Rotations', 'Interpolation', 'Interpolation']);
    for (const id of PAGE_IDS.filter((id) => id !== 'exercises'))
      expect(
        SLIDES.some((s) => s.page === id),
        id,
      ).toBe(true);
  });
});
