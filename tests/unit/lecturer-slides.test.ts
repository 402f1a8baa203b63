/** The slide map's data: every slide of the lecture, in its order, each link a page that uses all of its state. */
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseReportingUnknown, type Parsed } from '../../src/ui/page';
import { SLIDES } from '../../src/pages/lecturer/slides';
import { PAGE_IDS } from '../../src/pages/lecturer/state';
import { registry } from '../../src/catalog';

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
      const found = lecture.findIndex((line, i) => i > at && plain(line) === plain(slide.fr));
      expect(found, `“${slide.fr}” after line ${at + 1}`).toBeGreaterThan(at);
      at = found;
    }
  });
  it('every slide break of the lecture is in the map, as many times as it occurs', () => {
    const titles = SLIDES.map((s) => plain(s.fr));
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
    const arc = on('Algorithme :', /hyperbola/).query!;
    const [x, y] = arc.p2!.split(',').map(Number) as [number, number];
    expect(Math.hypot(x, y)).toBeGreaterThan(Math.SQRT1_2); // beyond 1/√2: on the hyperbola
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
