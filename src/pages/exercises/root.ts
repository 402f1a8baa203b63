/**
 * The page's one card, `.ex-root`: what the state asks for, rebuilt when the state changes (a new
 * seed is another instance: other fields, other work): the list with the sheet builder, one exercise,
 * a sheet, or the print view.
 */
import { h } from '../../ui/dom';
import { copyButton } from '../../ui/code';
import { siblingHref } from '../../ui/links';
import { findLmsApi } from '../../ui/lms';
import { memoryStore, progressStore, type ProgressStore } from '../../ui/progress';
import type { Card } from '../../ui/card';
import type { PageContext } from '../../ui/page';
import type { Instance } from '../../exercises';
import { nextSeed, serialize, type Derived, type State } from './state';
import { exerciseCard, pageUrl, printView, progressLine } from './view';
import { listView } from './list';
import { lmsReport, packageHere, solutionsAllowed, type CheckReport } from './scorm';
import { canPackage, packageButton, siteHere } from './package';

// embedded, the exercise stands alone: no way out to the list (nor in a SCORM package, which holds no list)
const back = (ctx: PageContext<State>) =>
  ctx.embed || packageHere()
    ? null
    : h(
        'p',
        { class: 'ex-back secondary' },
        h('a', {
          href: siblingHref('exercises', ctx.lang, ctx.angleUnit),
          text: `← ${ctx.t('exercises.allExercises')}`,
        }),
      );
const degrees = (ctx: PageContext<State>) => h('p', { class: 'ex-units', text: ctx.t('exercises.degrees') });

/** A new instance (a link: Back returns to the numbers before), this page's link, the print view. */
function tools(ctx: PageContext<State>, state: State): HTMLElement {
  const { t } = ctx;
  const newInstance = h('a', {
    href: pageUrl(ctx, serialize({ ...state, seed: nextSeed(state.seed) })),
    text: t('exercises.newInstance'),
  });
  const link = copyButton(t, () => pageUrl(ctx, serialize(ctx.getState())), t('exercises.thisLink'));
  // a package's page is its one instance (its seed is fixed) at an address inside the LMS: no other, no link to it
  const own = packageHere() === null;
  return h(
    'p',
    { class: 'ex-actions ex-tools secondary' },
    own ? newInstance : '',
    own ? h('span', { class: 'ex-copy-label', text: t('exercises.linkHere') }) : '',
    own ? link.el : '',
    h('a', {
      href: pageUrl(ctx, serialize({ ...state, print: true, solutions: solutionsAllowed() })),
      text: t(solutionsAllowed() ? 'exercises.printView' : 'exercises.printViewNoSolutions'),
      ...(own ? {} : { target: '_blank', rel: 'noopener' }), // in the LMS's frame, leaving would end its session
    }),
    // an open sheet packaged as it is (no pass mark: a lecturer wanting one sets it in the builder)
    state.sheet && canPackage()
      ? packageButton(ctx, () => ({
          sheet: state.sheet!,
          seed: state.seed,
          passMarkPercent: null,
          solutions: false, // a graded sheet's default, as the builder's
          site: siteHere(),
        })).el
      : '',
  );
}

/** One exercise, or a sheet of them under its heading and progress. */
function exercisesShown(
  ctx: PageContext<State>,
  store: ProgressStore,
  state: State,
  { mode, instances }: { mode: Derived['mode']; instances: readonly Instance[] },
  lms: (ids: readonly string[], seed: number) => CheckReport | null,
): (HTMLElement | string)[] {
  const { t } = ctx;
  const ids = instances.map((i) => i.id);
  const report = lms(ids, state.seed); // first: what the LMS kept goes into the progress shown
  const sheet = mode === 'sheet';
  const progress = progressLine(t, () => store.solvedCount(ids, state.seed), ids.length, 'exercises.sheetProgress');
  const footer = tools(ctx, state);
  const cards = instances.map(
    (instance, i) =>
      exerciseCard(ctx, store, instance, {
        n: sheet ? i + 1 : undefined,
        tools: sheet ? undefined : footer,
        onSolved: progress.refresh,
        ...(report && { onChecked: (verdict, texts) => report(i, verdict, texts) }),
      }).el,
  );
  const head = sheet
    ? h(
        'section',
        { class: 'card ex-sheet-head', 'aria-labelledby': 'ex-sheet-heading' },
        h('h2', {
          id: 'ex-sheet-heading',
          text: t(instances.length === 1 ? 'exercises.sheetHeadingOne' : 'exercises.sheetHeading', {
            count: instances.length,
            seed: state.seed,
          }),
        }),
        progress.el,
        // a package's page opened outside its LMS (or refused by it) says that nothing is recorded
        packageHere() && !report ? h('p', { class: 'ex-no-lms', role: 'status', text: t('exercises.noLms') }) : '',
        degrees(ctx),
        footer,
      )
    : degrees(ctx);
  return [back(ctx) ?? '', head, ...cards];
}

export function rootCard(ctx: PageContext<State>): Card<State, Derived> {
  // in an LMS, a package's progress is the LMS's (cmi.suspend_data), its learner's alone
  const store = progressStore(packageHere() && findLmsApi(window) ? memoryStore() : undefined);
  document.body.classList.add('exercises-page');
  const el = h('div', { class: 'ex-root' });
  // no 3D view marks the first frame here: the first one that shows the exercise (read by `npm run bench`)
  requestAnimationFrame(() => setTimeout(() => performance.mark('first-frame')));
  let shown: string | null = null;
  // the LMS's session is of the first exercises shown (a package's sheet): another seed or sheet is not its
  let session: { key: string; report: CheckReport | null } | null = null;
  const lms = (ids: readonly string[], seed: number) => {
    const key = `${ids.join(',')}@${seed}`;
    session ??= { key, report: lmsReport(ids, seed, store, ctx.lang) };
    return session.key === key ? session.report : null;
  };
  return {
    id: 'exercises',
    el,
    update(state, derived) {
      const key = serialize(state).toString();
      if (key === shown) return;
      shown = key;
      const { mode, instances } = derived;
      el.className = `ex-root ex-${state.print ? 'print' : mode}-view`;
      if (mode === 'list') return el.replaceChildren(...listView(ctx, store));
      if (state.print) return el.replaceChildren(back(ctx) ?? '', printView(ctx, state, instances));
      el.replaceChildren(...exercisesShown(ctx, store, state, derived, lms));
    },
  };
}
