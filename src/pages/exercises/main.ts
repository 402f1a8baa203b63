import { runPage } from '../../ui/page';
import { h } from '../../ui/dom';
import { progressStore } from '../../ui/progress';
import { meta } from './meta';
import { messages } from './messages';
import { derive, nextSeed, parse, serialize, type Derived, type State } from './state';
import { exerciseCard, pageUrl, printView, progressLine } from './view';
import { listView } from './list';
import { copyButton } from '../../ui/code';
import { siblingHref } from '../../ui/links';

runPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  angleUnits: false, // the exercises are in degrees, as the lecture's; their angle fields also take `rad`
  compactZoom: false, // no 3D view: the compact embed is the exercise card, reflowing to the host's width
  mount(ctx) {
    const { t, lang } = ctx;
    const store = progressStore();
    document.body.classList.add('exercises-page');
    const root = h('div', { class: 'ex-root' });
    ctx.demo.append(root);
    // no 3D view marks the first frame here: the first one that shows the exercise (read by `npm run bench`)
    requestAnimationFrame(() => setTimeout(() => performance.mark('first-frame')));
    // embedded, the exercise stands alone: no way out to the list
    const back = () =>
      ctx.embed
        ? null
        : h(
            'p',
            { class: 'ex-back secondary' },
            h('a', { href: siblingHref('exercises', lang, ctx.angleUnit), text: `← ${t('exercises.allExercises')}` }),
          );
    const degrees = () => h('p', { class: 'ex-units', text: t('exercises.degrees') });
    let shown: string | null = null;
    return {
      update(state, derived) {
        // the whole view follows the state (a new seed is another instance: other fields, other work)
        const key = serialize(state).toString();
        if (key === shown) return;
        shown = key;
        const { mode, instances } = derived;
        root.className = `ex-root ex-${state.print ? 'print' : mode}-view`;
        if (mode === 'list') return root.replaceChildren(...listView(ctx, store));
        if (state.print) return root.replaceChildren(back() ?? '', printView(ctx, state, instances));
        const ids = instances.map((i) => i.id);
        const sheet = mode === 'sheet';
        const progress = progressLine(
          t,
          () => store.solvedCount(ids, state.seed),
          ids.length,
          'exercises.sheetProgress',
        );
        // New instance is a link: Back returns to the numbers before, in this page's language and unit
        const newInstance = h('a', {
          href: pageUrl(ctx, serialize({ ...state, seed: nextSeed(state.seed) })),
          text: t('exercises.newInstance'),
        });
        const link = copyButton(t, () => pageUrl(ctx, serialize(ctx.getState())), t('exercises.thisLink'));
        const tools = h(
          'p',
          { class: 'ex-actions ex-tools secondary' },
          newInstance,
          h('span', { class: 'ex-copy-label', text: t('exercises.linkHere') }),
          link.el,
          h('a', { href: pageUrl(ctx, serialize({ ...state, print: true })), text: t('exercises.printView') }),
        );
        const cards = instances.map(
          (instance, i) =>
            exerciseCard(ctx, store, instance, {
              n: sheet ? i + 1 : undefined,
              tools: sheet ? undefined : tools,
              onSolved: progress.refresh,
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
              degrees(),
              tools,
            )
          : degrees();
        root.replaceChildren(back() ?? '', head, ...cards);
      },
    };
  },
});
