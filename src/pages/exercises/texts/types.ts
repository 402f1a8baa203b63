/**
 * What the exercises page says about each exercise: its statement, hints, worked solution and the
 * page that shows its concept. Text is plain, with TeX between `$…$` (inline) or `$$…$$` (display);
 * the TeX is built from the instance's numbers (format.ts's tn, tm, tt: digits by role), never from user text.
 */
import type { Lang } from '../../../i18n';

export type Params = Readonly<Record<string, unknown>>;

export interface Bilingual {
  readonly en: string;
  readonly fr: string;
}

/** The page that shows the concept, opened at this exercise's state (parameters that page parses with none ignored). */
export interface ConceptLink {
  readonly page: string;
  readonly query: Readonly<Record<string, string>>;
}

export interface ExerciseText {
  readonly title: Bilingual;
  /** What is asked, with the instance's numbers; says the answer's form (degrees, [x, y, z, w], rows). */
  statement(params: Params, lang: Lang): string;
  /** Two or three hints, from a nudge to nearly the method; none gives the numbers of the answer. */
  hints(params: Params, lang: Lang): readonly string[];
  /** The worked solution, step by step with the instance's numbers; the last step is the answer. */
  solution(params: Params, lang: Lang): readonly string[];
  concept(params: Params): ConceptLink;
}
