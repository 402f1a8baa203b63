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
  meta, messages, parse, serialize, derive,
  mount(ctx) {
    const { t, lang } = ctx;
    const store = progressStore();
    document.body.classList.add('exercises-page');
    const root = h('div', { class: 'ex-root' });
    ctx.demo.append(root);
    // no 3D view marks the first frame here: the first one that shows the exercise (read by `npm run bench`)
    requestAnimationFrame(() => setTimeout(() => performance.mark('first-frame')));
    const back = () => h('p', { class: 'ex-back' }, h('a', { href: siblingHref('exercises', lang, ctx.angleUnit), text: `← ${t('exercises.allExercises')}` }));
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
        if (state.print) return root.replaceChildren(back(), printView(ctx, state, instances));
        const ids = instances.map((i) => i.id);
        const sheet = mode === 'sheet';
        const progress = progressLine(t, () => store.solvedCount(ids, state.seed), new Set(ids).size, 'exercises.sheetProgress');
        const cards = instances.map((instance, i) => exerciseCard(ctx, store, instance, { n: sheet ? i + 1 : undefined, onSolved: progress.refresh }).el);
        const newInstance = h('button', { type: 'button', class: 'quiet', text: t('exercises.newInstance') });
        newInstance.addEventListener('click', () => ctx.setState({ ...ctx.getState(), seed: nextSeed(state.seed) }));
        const link = copyButton(t, () => pageUrl(ctx, serialize(ctx.getState())), t('exercises.thisLink'));
        const tools = h('section', { class: 'card ex-tools secondary', 'aria-labelledby': 'ex-tools-heading' },
          h('h2', { id: 'ex-tools-heading', text: sheet ? t('exercises.sheetHeading', { count: instances.length, seed: state.seed }) : t('exercises.instance', { seed: state.seed }) }),
          sheet ? progress.el : null,
          h('p', { class: 'ex-actions' }, newInstance, h('span', { class: 'ex-copy-label', text: t('exercises.linkHere') }), link.el,
            h('a', { href: pageUrl(ctx, serialize({ ...state, print: true })), text: t('exercises.printView') })));
        root.replaceChildren(back(), tools, ...cards);
      },
    };
  },
});
