import { describe, expect, it } from 'vitest';
import katex from 'katex';
import { EXERCISES, generate } from '../../src/exercises';
import { TEXTS } from '../../src/pages/exercises/texts';
import { parseReportingUnknown, type Parsed } from '../../src/ui/page';
import type { Lang } from '../../src/i18n';

const states = import.meta.glob<{ parse: (params: URLSearchParams) => Parsed<unknown> }>('../../src/pages/*/state.ts', {
  eager: true,
});
const parseOf = (page: string) => states[`../../src/pages/${page}/state.ts`]?.parse;
const SEEDS = [1, 2, 3, 7, 42, 99, 123, 200];
const LANGS: readonly Lang[] = ['en', 'fr'];

/** Every piece of TeX in a text ($$…$$ and $…$) typesets; the rest has no stray dollar. */
function expectTypesets(text: string): void {
  const pieces = text.split(/(\$\$[^$]+\$\$|\$[^$]+\$)/);
  for (const piece of pieces) {
    if (piece.startsWith('$'))
      expect(
        () => katex.renderToString(piece.replace(/^\$\$?|\$\$?$/g, ''), { throwOnError: true, strict: 'error' }),
        piece,
      ).not.toThrow();
    else expect(piece, `a stray $ in “${text.slice(0, 80)}”`).not.toContain('$');
  }
}

describe('the exercises’ texts', () => {
  it('every exercise has its text', () => {
    expect(EXERCISES.map((e) => e.id).filter((id) => !TEXTS[id])).toEqual([]);
  });
  describe.each(EXERCISES.map((e) => e.id).filter((id) => TEXTS[id]))('%s', (id) => {
    const text = TEXTS[id]!;
    it('has a title, a statement, 2–3 hints and a solution in both languages, all typesetting', () => {
      expect(text.title.en).not.toBe('');
      expect(text.title.fr).not.toBe(text.title.en);
      for (const seed of SEEDS) {
        const { params } = generate(id, seed);
        for (const lang of LANGS) {
          const hints = text.hints(params, lang),
            steps = text.solution(params, lang);
          expect(hints.length).toBeGreaterThanOrEqual(2);
          expect(hints.length).toBeLessThanOrEqual(3);
          expect(steps.length).toBeGreaterThanOrEqual(1);
          for (const piece of [text.statement(params, lang), ...hints, ...steps]) expectTypesets(piece);
        }
        expect(text.statement(params, 'fr')).not.toBe(text.statement(params, 'en'));
      }
    });
    it('links to a page that parses its state with no parameter ignored', () => {
      for (const seed of SEEDS) {
        const link = text.concept(generate(id, seed).params);
        const parse = parseOf(link.page);
        expect(parse, `no page “${link.page}”`).toBeDefined();
        expect(
          parseReportingUnknown(parse!, new URLSearchParams(link.query as Record<string, string>)).ignored,
        ).toEqual([]);
      }
    });
  });
});
