/**
 * The exercises page's state: the list (with the sheet builder), one exercise (`ex`), or a sheet
 * (`sheet`, in the given order), all with one `seed`; `print=1` is the printable version of an
 * exercise or a sheet, `solutions=0` leaves its solutions out (a student's handout). Unknown ids are
 * reported (the framework's notice) and never thrown.
 */
import { EXERCISES, generate, ORDER, type AnswerKind, type Instance, type Verdict } from '../../exercises';
import { ParamReader } from '../../ui/url';
import { percentText } from '../../ui/progress';
import type { Ignored, Parsed } from '../../ui/page';
import type { Lang, MessageKey, Translate } from '../../i18n';

export interface State {
  readonly ex: string | null;
  /** A lecturer's sheet, in the order given, each exercise once (a repeated id would be the same instance). */
  readonly sheet: readonly string[] | null;
  /** A positive integer: the same seed always gives the same numbers. */
  readonly seed: number;
  readonly print: boolean;
  /** The print view's solutions, after its statements (off: a handout for the students). */
  readonly solutions: boolean;
}

export const DEFAULT_STATE: State = { ex: null, sheet: null, seed: 1, print: false, solutions: true };
/** Below 10⁶: shown as a plain number, and short enough to read out in class. */
export const MAX_SEED = 999_999;
/** A sheet longer than this is not a sheet (a URL cannot make the page generate thousands). */
export const MAX_SHEET = 60;

const KIND = new Map(EXERCISES.map((e) => [e.id, e.kind]));
export const kindOf = (id: string): AnswerKind => KIND.get(id)!;
export const isExercise = (id: string): boolean => KIND.has(id);

/**
 * The lecture's parts, each starting at its first exercise in ORDER (new exercises fall into their part by their
 * place).
 */
const PART_STARTS: readonly (readonly [string, MessageKey])[] = [
  ['euler-to-matrix', 'exercises.partEuler'],
  ['rotation-between', 'exercises.partAxisAngle'],
  ['quat-product', 'exercises.partQuaternions'],
  ['slerp', 'exercises.partInterpolation'],
  ['rotate-about-point', 'exercises.partAffine'],
  ['view-matrix', 'exercises.partCamera'],
];

export interface Part {
  readonly title: MessageKey;
  /** The exercises offered, in the lecture's order. */
  readonly ids: readonly string[];
}

export const PARTS: readonly Part[] = PART_STARTS.map(([first, title], i) => {
  const from = ORDER.indexOf(first);
  const to = i + 1 < PART_STARTS.length ? ORDER.indexOf(PART_STARTS[i + 1]![0]) : ORDER.length;
  return { title, ids: ORDER.slice(from, to).filter(isExercise) };
});

export const partOf = (id: string): MessageKey => PARTS.find((p) => p.ids.includes(id))?.title ?? PARTS[0]!.title;

/** Shown in a notice: a few ids, each cut short (URL text is shown as text, never as HTML). */
const listed = (ids: readonly string[]) =>
  ids
    .slice(0, 5)
    .map((id) => `“${id.slice(0, 40)}”`)
    .join(', ') + (ids.length > 5 ? ', …' : '');

export function parse(params: URLSearchParams): Parsed<State> {
  const read = new ParamReader(params);
  const ignored: Ignored[] = [];
  const exText = params.get('ex');
  const sheetText = params.get('sheet');
  let ex: string | null = null;
  let sheet: string[] | null = null;
  if (sheetText !== null) {
    const ids = sheetText
      .split(',')
      .map((id) => id.trim())
      .filter((id) => id !== '');
    const unknown = ids.filter((id) => !isExercise(id));
    const known = ids.filter(isExercise);
    if (ids.length > MAX_SHEET)
      ignored.push({ name: 'sheet', reason: { key: 'exercises.reasonLongSheet', vars: { max: MAX_SHEET } } });
    else if (known.length === 0)
      ignored.push({
        name: 'sheet',
        reason: {
          key: ids.length === 0 ? 'exercises.reasonEmptySheet' : 'exercises.reasonUnknownIds',
          vars: { ids: listed(unknown) },
        },
      });
    else {
      sheet = [...new Set(known)];
      const repeated = [...new Set(known.filter((id, i) => known.indexOf(id) !== i))];
      if (unknown.length > 0)
        ignored.push({ name: 'sheet', reason: { key: 'exercises.reasonSomeUnknown', vars: { ids: listed(unknown) } } });
      if (repeated.length > 0)
        ignored.push({ name: 'sheet', reason: { key: 'exercises.reasonRepeated', vars: { ids: listed(repeated) } } });
    }
  }
  if (exText !== null) {
    if (sheet) ignored.push({ name: 'ex', reason: { key: 'exercises.reasonExWithSheet' } });
    else if (isExercise(exText)) ex = exText;
    else ignored.push({ name: 'ex', reason: { key: 'exercises.reasonUnknownIds', vars: { ids: listed([exText]) } } });
  }
  const seedText = params.get('seed');
  let seed = DEFAULT_STATE.seed;
  if (seedText !== null) {
    const n = Number(seedText.trim());
    if (/^\s*\d+\s*$/.test(seedText) && Number.isInteger(n) && n >= 1 && n <= MAX_SEED) seed = n;
    else ignored.push({ name: 'seed', reason: { key: 'exercises.reasonSeed', vars: { max: MAX_SEED } } });
  }
  let print = read.flag('print', DEFAULT_STATE.print);
  if (print && !ex && !sheet) {
    ignored.push({ name: 'print', reason: { key: 'exercises.reasonPrintAlone' } });
    print = false;
  }
  let solutions = read.flag('solutions', DEFAULT_STATE.solutions);
  if (!print && params.get('solutions') === '0') {
    ignored.push({ name: 'solutions', reason: { key: 'exercises.reasonSolutionsAlone' } });
    solutions = DEFAULT_STATE.solutions;
  }
  return { state: { ex, sheet, seed, print, solutions }, ignored: [...ignored, ...read.ignored] };
}

export function serialize(s: State): URLSearchParams {
  const p = new URLSearchParams();
  if (s.sheet) p.set('sheet', s.sheet.join(','));
  else if (s.ex) p.set('ex', s.ex);
  if (s.seed !== DEFAULT_STATE.seed || s.ex || s.sheet) p.set('seed', String(s.seed));
  if (s.print) p.set('print', '1');
  if (s.print && !s.solutions) p.set('solutions', '0');
  return p;
}

export type Mode = 'list' | 'exercise' | 'sheet';

export interface Derived {
  readonly mode: Mode;
  /** The exercises shown, in order, each with this seed's numbers. */
  readonly instances: readonly Instance[];
}

export function derive(s: State): Derived {
  const ids = s.sheet ?? (s.ex ? [s.ex] : []);
  return { mode: s.sheet ? 'sheet' : s.ex ? 'exercise' : 'list', instances: ids.map((id) => generate(id, s.seed)) };
}

/** A seed for "New instance" or the builder's "random": another positive integer, small enough to read. */
export function nextSeed(current: number, random: () => number = Math.random): number {
  for (;;) {
    const seed = 1 + Math.floor(random() * 9999);
    if (seed !== current) return seed;
  }
}

/** The query of a sheet at a seed, as the builder links to it (the print view with or without its solutions). */
export function sheetQuery(
  ids: readonly string[],
  seed: number,
  print: boolean,
  solutions = DEFAULT_STATE.solutions,
): URLSearchParams {
  return serialize({ ex: null, sheet: ids, seed, print, solutions });
}

/**
 * The verdict line under Check. A right answer's message already says so ("Correct." / "Juste.",
 * then the tolerance), so it only gets the ✓; a wrong one's message is the reason, after "✗ Not yet.".
 */
export function verdictText(verdict: Pick<Verdict, 'correct' | 'message'>, t: Translate): string {
  return verdict.correct ? `✓ ${verdict.message}` : `${t('exercises.wrong')} ${verdict.message}`;
}

/** The partial credit after a Check: "Score: 7/9 right (78%)." */
export function scoreText(
  verdict: Pick<Verdict, 'score' | 'entries' | 'free' | 'off'>,
  t: Translate,
  lang: Lang,
): string {
  const { entries, free } = verdict;
  const right = verdict.score === 1 ? entries : entries - verdict.off.length;
  const percent = percentText(verdict.score, lang);
  if (free === 0) return t('exercises.score', { right, entries, percent });
  // what an answer of zeros would have right is not credited: said, so that the fraction shown is the score
  return t('exercises.scoreLessFree', {
    credited: Math.max(0, right - free),
    counted: entries - free,
    percent,
    right,
    entries,
    free,
  });
}
