/**
 * What the page shows for its state: the list (grouped by lecture part, with the sheet builder), one
 * exercise, a sheet, or the print view. An exercise's text (statement, hints, solution, concept link)
 * comes from texts/; until it has one, its id and its numbers stand in, so nothing breaks.
 */
import { cardSection } from '../../ui/card';
import { h, setText } from '../../ui/dom';
import { richText } from '../../ui/text-with-tex';
import { siblingHref } from '../../ui/links';
import { stateUrl, type PageContext } from '../../ui/page';
import { percentText, resetButton, type ProgressStore } from '../../ui/progress';
import { formats } from '../../ui/format';
import { listSeparator, type Lang, type MessageKey, type Translate } from '../../i18n';
import { check, toleranceNote, type AnswerKind, type Instance, type Verdict } from '../../exercises';
import { catalog } from '../../catalog';
import { TEXTS } from './texts';
import { answerFields, type AnswerFields } from './controls';
import { kindOf, partOf, scoreText, serialize, verdictText, type State } from './state';
import { packagedLink, solutionsAllowed } from './scorm';

export const KIND_NAME = {
  number: 'exercises.kindNumber',
  vec3: 'exercises.kindVec3',
  quat: 'exercises.kindQuat',
  mat3: 'exercises.kindMat3',
  mat4: 'exercises.kindMat4',
  euler: 'exercises.kindEuler',
  axisAngle: 'exercises.kindAxisAngle',
  expression: 'exercises.kindExpression',
} as const satisfies Record<AnswerKind, MessageKey>;

export const titleOf = (id: string, lang: Lang): string => TEXTS[id]?.title[lang] ?? id;

/** A parameter's value as read in a statement: numbers through the site's formatter, lists as tuples. */
function paramText(value: unknown, lang: Lang): string {
  if (typeof value === 'number')
    return formats(lang, 'deg').number(value, Number.isInteger(value) ? 'whole' : 'entryFull');
  if (Array.isArray(value)) return `(${value.map((v) => paramText(v, lang)).join(listSeparator(lang))})`;
  return typeof value === 'string' ? value : '—';
}

const statementOf = (instance: Instance, lang: Lang) => TEXTS[instance.id]?.statement(instance.params, lang);
const hintsOf = (instance: Instance, lang: Lang) => TEXTS[instance.id]?.hints(instance.params, lang) ?? [];
const solutionOf = (instance: Instance, lang: Lang) => TEXTS[instance.id]?.solution(instance.params, lang) ?? [];

/** The statement as rich text, or (no text yet) the exercise's numbers, one per line. */
function statement(t: Translate, lang: Lang, instance: Instance): HTMLElement {
  const text = statementOf(instance, lang);
  if (text !== undefined)
    return h('div', { class: 'ex-statement' }, ...text.split(/\n{2,}/).map((para) => richText(para)));
  return h(
    'div',
    { class: 'ex-statement' },
    h('p', { text: t('exercises.noText') }),
    h(
      'ul',
      { class: 'ex-params' },
      ...Object.entries(instance.params).map(([name, value]) =>
        h('li', { class: 'value', text: `${name} = ${paramText(value, lang)}` }),
      ),
    ),
  );
}

/**
 * The concept page, opened at this exercise's state, carrying the language and the angle unit. That
 * page may show the answer (the matrix asked, the angles sought): `link` is its link, given once the
 * exercise is answered or its solution opened; `before` says where it will be until then.
 */
function concept(ctx: PageContext<State>, instance: Instance): { link: HTMLElement; before: HTMLElement } | null {
  const text = TEXTS[instance.id];
  if (!text) return null;
  const { page, query } = text.concept(instance.params);
  const extra = new URLSearchParams(query as Record<string, string>).toString().replace(/%2C/gi, ',');
  const pageTitle = catalog().find((meta) => meta.id === page)?.title;
  const name = pageTitle ? ctx.t(pageTitle) : page;
  const href = siblingHref(page, ctx.lang, ctx.angleUnit) + (extra ? `&${extra}` : '');
  const to = packagedLink(href) ?? { href }; // a SCORM package holds no other page: the online site's
  return {
    link: h('p', { class: 'ex-concept' }, h('a', { ...to, text: ctx.t('exercises.concept', { page: name }) })),
    before: h('p', { class: 'ex-concept ex-concept-later', text: ctx.t('exercises.conceptLater', { page: name }) }),
  };
}

export interface ExerciseCard {
  readonly el: HTMLElement;
}

/** Whether this instance (or another seed of the exercise) was solved here. */
function solvedLine(ctx: PageContext<State>, store: ProgressStore, instance: Instance) {
  const { t, lang } = ctx;
  const el = h('p', { class: 'ex-solved' });
  const show = () => {
    const seeds = store.solvedSeeds(instance.id);
    const others = seeds.filter((s) => s !== instance.seed);
    const best = store.bestScore(instance.id);
    setText(
      el,
      seeds.includes(instance.seed)
        ? t('exercises.solvedThis', { seed: instance.seed })
        : others.length > 0
          ? t('exercises.solvedOther', { seeds: others.join(listSeparator(lang)) })
          : best !== null
            ? t('exercises.bestScore', { percent: percentText(best, lang) })
            : t('exercises.notSolved'),
    );
    el.classList.toggle('done', seeds.includes(instance.seed));
  };
  show();
  return { el, show };
}

/** The hints, one at a time, and the button that shows the next. */
function hintsPart(ctx: PageContext<State>, instance: Instance) {
  const { t, lang } = ctx;
  const hints = hintsOf(instance, lang);
  const list = h('ul', { class: 'ex-hints', 'aria-live': 'polite' });
  const button = h('button', { type: 'button', class: 'quiet' });
  let shown = 0;
  const showButton = () => {
    const done = shown >= hints.length;
    button.disabled = done;
    setText(
      button,
      hints.length === 0
        ? t('exercises.noHints')
        : done
          ? t('exercises.allHints')
          : t('exercises.nextHint', { n: shown + 1, total: hints.length }),
    );
  };
  const showNext = () => {
    list.append(
      h(
        'li',
        {},
        h('strong', { text: `${t('exercises.hintOf', { n: shown + 1, total: hints.length })} ` }),
        richText(hints[shown]!, { tag: 'span' }),
      ),
    );
    shown++;
    showButton();
  };
  return { list, button, showButton, showNext, total: hints.length, shown: () => shown };
}

/**
 * The solution, step by step, and the button that opens or closes it; `onOpen` when it opens. None in a package whose
 * lecturer left the solutions out (the button is then not shown).
 */
function solutionPart(ctx: PageContext<State>, instance: Instance, headingId: string, onOpen: () => void) {
  const { t, lang } = ctx;
  const steps = solutionsAllowed() ? solutionOf(instance, lang) : [];
  const el = h(
    'ol',
    { class: 'ex-solution', hidden: true, id: `${headingId}-solution`, 'aria-label': t('exercises.solutionHeading') },
    ...steps.map((step) => richText(step, { tag: 'li' })),
  );
  const button = h('button', {
    type: 'button',
    class: 'quiet',
    'aria-expanded': 'false',
    'aria-controls': el.id,
    text: t('exercises.showSolution'),
    disabled: steps.length === 0,
  });
  const show = (open: boolean) => {
    el.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
    setText(button, t(open ? 'exercises.hideSolution' : 'exercises.showSolution'));
    if (open) onOpen();
  };
  return { el, button, show, steps: steps.length };
}

/**
 * Check: the verdict under the button, brought into view, with the entries off (said, and marked at the fields) and
 * the score; every verdict → `onChecked`.
 */
function checker(
  ctx: PageContext<State>,
  instance: Instance,
  fields: AnswerFields,
  onChecked: (verdict: Verdict) => void,
) {
  const { t, lang } = ctx;
  const verdict = h('p', { class: 'ex-verdict', role: 'status' });
  const button = h('button', { type: 'button', class: 'primary', text: t('exercises.check') });
  const reducedMotion = () => window.matchMedia('(prefers-reduced-motion: reduce)').matches;
  const run = () => {
    const answer = fields.read();
    if (answer === null) return clear();
    const result = check(instance, answer, lang);
    verdict.className = `ex-verdict ${result.correct ? 'right' : 'wrong'}`;
    verdict.replaceChildren(
      verdictText(result, t),
      ...(result.offMessage ? [' ', h('span', { class: 'ex-off-text', text: result.offMessage })] : []),
      ' ',
      h('span', { class: 'ex-score', text: scoreText(result, t, lang) }),
    );
    fields.markOff(result.correct || result.mistake ? [] : result.off);
    onChecked(result);
    // Enter in the last row of a 4×4 at 1024×640 leaves the verdict below the fold
    verdict.scrollIntoView({ block: 'nearest', behavior: reducedMotion() ? 'auto' : 'smooth' });
  };
  const clear = () => {
    setText(verdict, '');
    verdict.className = 'ex-verdict';
    fields.markOff([]);
  };
  button.addEventListener('click', run);
  // Enter in any field checks, after the field itself took its text (its own keydown runs first)
  fields.el.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && e.target instanceof HTMLInputElement) run();
  });
  return { verdict, button, clear };
}

/** The card's frame: heading, part and seed, statement, the answer group, then what follows it. */
function exerciseFrame(
  ctx: PageContext<State>,
  instance: Instance,
  headingId: string,
  n: number | undefined,
  answer: readonly HTMLElement[],
  after: readonly (HTMLElement | undefined)[],
): HTMLElement {
  const { t, lang } = ctx;
  const id = instance.id;
  const title = titleOf(id, lang);
  return h(
    'section',
    { class: 'card ex-card', 'aria-labelledby': headingId, 'data-exercise': id },
    h('h2', { id: headingId, text: n === undefined ? title : t('exercises.numbered', { n, title }) }),
    h(
      'p',
      { class: 'ex-meta' },
      `${t('exercises.fromPart', { part: t(partOf(id)) })} · ${t('exercises.instance', { seed: instance.seed })}`,
    ),
    statement(t, lang, instance),
    h(
      'div',
      { class: 'ex-answer', role: 'group', 'aria-label': `${t('exercises.answerHeading')} — ${title}` },
      ...answer,
    ),
    ...after,
  );
}

/**
 * One exercise, interactive: statement, fields with their kind's tolerance, Check (Enter in any field
 * too) with the verdict right under it, brought into view and announced; hints one at a time, the
 * solution, the concept link once answered; solved → progress. The typed work, the hints shown and the
 * solution's state are kept across a reload. `n` numbers it in a sheet; `tools` is its footer.
 */
export function exerciseCard(
  ctx: PageContext<State>,
  store: ProgressStore,
  instance: Instance,
  o: {
    n?: number;
    tools?: HTMLElement;
    onSolved: () => void;
    /** Every Check's verdict and the fields' texts (an LMS hears them). */
    onChecked?: (verdict: Verdict, texts: readonly string[]) => void;
  },
): ExerciseCard {
  const { t, lang } = ctx;
  const id = instance.id;
  const kind = kindOf(id);
  const headingId = `ex-${o.n ?? 0}-${id}`;
  const fields = answerFields(t, lang, instance, kind);
  const solved = solvedLine(ctx, store, instance);
  const about = concept(ctx, instance);
  // one place, after the solution: under the verdict when the solution is closed
  const conceptBox = h('div', { class: 'ex-concept-box' });
  const showConcept = (open: boolean) => {
    if (about) conceptBox.replaceChildren(open ? about.link : about.before);
  };
  const checking = checker(ctx, instance, fields, (verdict) => {
    store.recordScore(id, verdict.score);
    if (verdict.correct) {
      store.markSolved(id, instance.seed);
      showConcept(true);
      o.onSolved();
    }
    solved.show();
    o.onChecked?.(verdict, fields.texts());
  });
  const hints = hintsPart(ctx, instance);
  const solution = solutionPart(ctx, instance, headingId, () => showConcept(true));
  const save = () =>
    store.saveWork(id, instance.seed, {
      lang,
      fields: fields.texts(),
      hints: hints.shown(),
      solution: !solution.el.hidden,
    });
  hints.button.addEventListener('click', () => {
    if (hints.shown() >= hints.total) return;
    hints.showNext();
    save();
  });
  solution.button.addEventListener('click', () => {
    solution.show(solution.el.hidden);
    save();
  });
  fields.el.addEventListener('input', () => {
    save();
    checking.clear(); // the verdict was about the answer as it was checked
  });
  fields.el.addEventListener('change', save); // a whole matrix pasted is spread over the rows without an input event

  const work = store.work(id, instance.seed);
  if (work) {
    fields.restore(work);
    while (hints.shown() < Math.min(work.hints ?? 0, hints.total)) hints.showNext();
  }
  hints.showButton();
  showConcept(store.solvedSeeds(id).includes(instance.seed));
  if (work?.solution && solution.steps > 0) solution.show(true);
  const answer = [
    fields.el,
    h('p', { class: 'ex-tolerance', text: toleranceNote(kind, lang) }),
    h('div', { class: 'ex-actions' }, checking.button, hints.button, solutionsAllowed() ? solution.button : ''),
  ];
  const after = [checking.verdict, solved.el, hints.list, solution.el, conceptBox, o.tools];
  return { el: exerciseFrame(ctx, instance, headingId, o.n, answer, after) };
}

/** An absolute link to a state of this page, in the reader's language and unit. */
export function pageUrl(ctx: PageContext<State>, params: URLSearchParams): string {
  return stateUrl(window.location.href.split(/[?#]/)[0]!, params, {
    lang: ctx.lang,
    embed: false,
    angleUnit: ctx.angleUnit,
    compact: false,
    display: 'normal',
    focus: null,
  });
}

/** The print view's tools (not printed): Print, the same sheet with or without its solutions, back to the page. */
function printTools(ctx: PageContext<State>, state: State): HTMLElement {
  const { t } = ctx;
  const printButton = h('button', { type: 'button', class: 'primary', text: t('exercises.print') });
  printButton.addEventListener('click', () => window.print());
  return h(
    'section',
    { class: 'card ex-print-tools', 'aria-labelledby': 'ex-print-tools' },
    h('h2', { id: 'ex-print-tools', class: 'sr-only', text: t('exercises.print') }),
    h('p', {
      text: t(state.solutions ? 'exercises.printIntro' : 'exercises.printIntroNoSolutions', { seed: state.seed }),
    }),
    h(
      'p',
      { class: 'ex-actions' },
      printButton,
      solutionsAllowed()
        ? h('a', {
            href: pageUrl(ctx, serialize({ ...state, solutions: !state.solutions })),
            text: t(state.solutions ? 'exercises.withoutSolutionsLink' : 'exercises.withSolutionsLink'),
          })
        : '',
      h('a', { href: pageUrl(ctx, serialize({ ...state, print: false })), text: t('exercises.interactive') }),
    ),
  );
}

/**
 * The print view: a header (the sheet's or the exercise's title, the seed, a line for the name and
 * the date), every statement numbered with room to answer, each whole on its page (styles.css), then
 * every solution from a new page on, unless `solutions=0` (a handout: the statements only).
 */
export function printView(ctx: PageContext<State>, state: State, instances: readonly Instance[]): HTMLElement {
  const { t, lang } = ctx;
  const numbered = (instance: Instance, i: number) =>
    t('exercises.numbered', { n: i + 1, title: titleOf(instance.id, lang) });
  const count = instances.length;
  const sheetTitle = t(count === 1 ? 'exercises.sheetTitleOne' : 'exercises.sheetTitle', { count });
  const title = state.sheet ? sheetTitle : titleOf(instances[0]!.id, lang);
  // room to answer, sized in the CSS by the answer's kind (a 4×4 needs more than a number)
  const room = (instance: Instance) =>
    h('div', { class: 'ex-answer-space', 'data-kind': kindOf(instance.id), 'aria-hidden': 'true' });
  return h(
    'div',
    { class: 'ex-print' },
    printTools(ctx, state),
    h(
      'header',
      { class: 'ex-print-head' },
      h('p', { class: 'ex-print-title', text: title }),
      h('p', { class: 'ex-print-seed', text: t('exercises.instance', { seed: state.seed }) }),
      h('p', { class: 'ex-name-date', text: t('exercises.nameDate') }),
    ),
    cardSection(
      'ex-statements',
      'ex-statements',
      t('exercises.printHeading'),
      ...instances.map((instance, i) =>
        h(
          'article',
          { class: 'ex-print-item' },
          h('h3', { text: numbered(instance, i) }),
          statement(t, lang, instance),
          room(instance),
        ),
      ),
    ),
    state.solutions &&
      cardSection(
        'ex-solutions',
        'ex-solutions',
        t('exercises.solutionsHeading'),
        ...instances.map((instance, i) =>
          h(
            'article',
            { class: 'ex-print-item' },
            h('h3', { text: numbered(instance, i) }),
            h(
              'ol',
              { class: 'ex-solution' },
              ...solutionOf(instance, lang).map((step) => richText(step, { tag: 'li' })),
            ),
          ),
        ),
      ),
  );
}

/** The progress line of a sheet or of the whole list, kept current. */
export function progressLine(
  t: Translate,
  count: () => number,
  total: number,
  key: 'exercises.progressAll' | 'exercises.sheetProgress',
): { el: HTMLElement; refresh(): void } {
  const el = h('p', { class: 'ex-progress' });
  const refresh = () => setText(el, t(key, { solved: count(), total }));
  refresh();
  return { el, refresh };
}

/** The score over `ids` (the best of each, 0 for those never checked), kept current. */
export function scoreLine(
  t: Translate,
  lang: Lang,
  store: ProgressStore,
  ids: readonly string[],
): { el: HTMLElement; refresh(): void } {
  const el = h('p', { class: 'ex-progress ex-score-all' });
  const refresh = () => setText(el, t('exercises.scoreAll', { percent: percentText(store.meanBestScore(ids), lang) }));
  refresh();
  return { el, refresh };
}

export function resetProgress(t: Translate, store: ProgressStore, after: () => void): HTMLElement {
  return resetButton(
    { reset: t('exercises.reset'), confirm: t('exercises.resetConfirm'), done: t('exercises.resetDone') },
    () => {
      store.reset();
      after();
    },
  );
}
