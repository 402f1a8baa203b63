/**
 * The list of every exercise by lecture part (title, kind, ✓ when solved or its best score, a link to it), and the
 * lecturer's sheet builder: the ticked exercises in the order ticked (each removable, movable), a
 * seed (or a random one), and the sheet's link to copy, open, or open as the print view.
 */
import { cardSection } from '../../ui/card';
import { h, setText, uid } from '../../ui/dom';
import { copyButton } from '../../ui/code';
import type { PageContext } from '../../ui/page';
import { percentText, type ProgressStore } from '../../ui/progress';
import { EXERCISES } from '../../exercises';
import { canPackage, packageRow } from './package';
import { KIND_NAME, pageUrl, progressLine, resetProgress, scoreLine, titleOf } from './view';
import { DEFAULT_STATE, MAX_SEED, nextSeed, PARTS, kindOf, serialize, sheetQuery, type State } from './state';

type Pick = (id: string, checked: boolean) => void;

/** One exercise of the list: its box (ticked: on the sheet), its link, its kind and its ✓. */
function exerciseItem(ctx: PageContext<State>, id: string, pick: Pick) {
  const { t, lang } = ctx;
  const title = titleOf(id, lang);
  const box = h('input', { type: 'checkbox', id: uid('pick'), 'aria-label': t('exercises.addToSheet', { title }) });
  box.addEventListener('change', () => pick(id, box.checked));
  const mark = h(
    'span',
    { class: 'ex-mark', hidden: true },
    h('span', { 'aria-hidden': 'true', text: '✓' }),
    h('span', { class: 'sr-only', text: t('exercises.solved') }),
  );
  const best = h('span', { class: 'ex-best', hidden: true }); // the best partial score, until solved
  const el = h(
    'li',
    {},
    box,
    h('a', { href: pageUrl(ctx, serialize({ ...DEFAULT_STATE, ex: id })), text: title }),
    h('span', { class: 'ex-kind', text: t('exercises.answerIs', { kind: t(KIND_NAME[kindOf(id)]) }) }),
    mark,
    best,
  );
  return { el, box, mark, best };
}

/** Every exercise by lecture part, with the progress over all of them; `boxes` gets each one's box. */
function exerciseList(
  ctx: PageContext<State>,
  store: ProgressStore,
  boxes: Map<string, HTMLInputElement>,
  pick: Pick,
): HTMLElement {
  const { t, lang } = ctx;
  const marks: { id: string; el: HTMLElement; best: HTMLElement }[] = [];
  const all = EXERCISES.map((e) => e.id);
  const progress = progressLine(t, () => store.solvedCount(all), all.length, 'exercises.progressAll');
  const score = scoreLine(t, lang, store, all);
  const refreshMarks = () => {
    for (const { id, el, best } of marks) {
      const solved = store.solvedSeeds(id).length > 0;
      const bestScore = store.bestScore(id);
      el.hidden = !solved;
      best.hidden = solved || bestScore === null;
      setText(best, bestScore === null ? '' : t('exercises.bestMark', { percent: percentText(bestScore, lang) }));
    }
    progress.refresh();
    score.refresh();
  };
  const parts = PARTS.filter((p) => p.ids.length > 0).map((part, i) =>
    h(
      'section',
      { class: 'ex-part', 'aria-labelledby': `ex-part-${i}` },
      h('h3', { id: `ex-part-${i}`, text: t(part.title) }),
      h(
        'ul',
        { class: 'ex-list' },
        ...part.ids.map((id) => {
          const item = exerciseItem(ctx, id, pick);
          boxes.set(id, item.box);
          marks.push({ id, el: item.mark, best: item.best });
          return item.el;
        }),
      ),
    ),
  );
  const list = cardSection(
    'card ex-all',
    'ex-all-heading',
    t('exercises.listHeading'),
    h('p', { class: 'explain', text: t('exercises.listIntro') }),
    h('div', { class: 'ex-progress-row' }, progress.el, resetProgress(t, store, refreshMarks)),
    score.el,
    ...parts,
  );
  refreshMarks();
  return list;
}

/** The sheet's seed, typed (1 to MAX_SEED) or drawn; `onSeed` hears every change, valid or not. */
function seedRow(ctx: PageContext<State>, onSeed: (seed: number) => void) {
  const { t, format } = ctx;
  let seed = 1;
  const seedId = uid('seed');
  const input = h('input', {
    type: 'text',
    id: seedId,
    inputmode: 'numeric',
    autocomplete: 'off',
    class: 'ex-seed',
    value: '1',
  });
  const error = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  input.setAttribute('aria-describedby', error.id);
  const randomButton = h('button', { type: 'button', class: 'quiet', text: t('exercises.random') });
  const max = format.number(MAX_SEED, 'whole');
  const readSeed = () => {
    const text = input.value.trim();
    const n = Number(text);
    if (/^\d+$/.test(text) && n >= 1 && n <= MAX_SEED) {
      seed = n;
      error.textContent = '';
      input.removeAttribute('aria-invalid');
    } else {
      setText(error, t('exercises.seedError', { max, seed }));
      input.setAttribute('aria-invalid', 'true');
    }
    onSeed(seed);
  };
  input.addEventListener('input', readSeed);
  randomButton.addEventListener('click', () => {
    input.value = String(nextSeed(seed));
    readSeed();
  });
  const row = h(
    'div',
    { class: 'ex-seed-row' },
    h('label', { for: seedId, text: t('exercises.seed', { max }) }),
    input,
    randomButton,
  );
  return { row, error, input };
}

/**
 * The sheet's link, to copy, to open, to open as the print view with or without its solutions (a box,
 * ticked by default); hidden while the sheet is empty.
 */
function sheetLink(ctx: PageContext<State>) {
  const { t } = ctx;
  const linkText = h('p', { class: 'code ex-link', id: uid('link') });
  const open = h('a', { class: 'ex-open', text: t('exercises.open') });
  const print = h('a', { class: 'ex-open' });
  const withSolutions = h('input', { type: 'checkbox', id: uid('solutions'), checked: true });
  const copy = copyButton(t, () => linkText.textContent ?? '', t('exercises.sheetLink'));
  const el = h(
    'div',
    { class: 'ex-result' },
    h('p', { class: 'ex-result-label', text: t('exercises.sheetLink') }),
    linkText,
    h('p', { class: 'ex-actions' }, copy.el, open, print),
    h(
      'p',
      { class: 'check ex-with-solutions' },
      withSolutions,
      h('label', { for: withSolutions.id, text: t('exercises.withSolutions') }),
    ),
  );
  let shown: { picked: readonly string[]; seed: number } = { picked: [], seed: 1 };
  const show = (picked: readonly string[], seed: number) => {
    shown = { picked, seed };
    el.hidden = picked.length === 0;
    if (picked.length === 0) return;
    setText(linkText, pageUrl(ctx, sheetQuery(picked, seed, false)));
    open.href = pageUrl(ctx, sheetQuery(picked, seed, false));
    print.href = pageUrl(ctx, sheetQuery(picked, seed, true, withSolutions.checked));
    setText(print, t(withSolutions.checked ? 'exercises.printView' : 'exercises.printViewNoSolutions'));
  };
  withSolutions.addEventListener('change', () => show(shown.picked, shown.seed));
  return { el, show };
}

/** A small button with its own label (the arrows and the cross name their exercise). */
function toolButton(text: string, label: string, onClick: () => void, disabled = false) {
  const b = h('button', { type: 'button', class: 'quiet', text, 'aria-label': label, disabled });
  b.addEventListener('click', onClick);
  return b;
}

/** Puts the focus back on the button a move left it on (or the nearest that can still take it). */
function refocus(order: HTMLElement, focused: string | undefined, fallback: HTMLElement): void {
  const again = focused && order.querySelector<HTMLButtonElement>(`[data-focus="${focused}"]`);
  if (again && !again.disabled) again.focus();
  else if (focused)
    (
      order.querySelector<HTMLButtonElement>(
        `[data-focus="${focused.replace(/^(up|down)/, (w) => (w === 'up' ? 'down' : 'up'))}"]`,
      ) ?? fallback
    ).focus();
}

/** The sheet builder: the ticked exercises in order, the seed, the link; `onRemove` unticks one in the list. */
function sheetBuilder(ctx: PageContext<State>, onRemove: (id: string) => void) {
  const { t, lang } = ctx;
  let picked: string[] = [];
  let seed = 1;
  const order = h('ol', { class: 'ex-order', 'aria-labelledby': 'ex-order-heading' });
  const empty = h('p', { class: 'explain', text: t('exercises.builderEmpty') });
  const seeds = seedRow(ctx, (next) => {
    seed = next;
    showLink();
  });
  const link = sheetLink(ctx);
  const packaging = packageRow(ctx, () => ({ ids: picked, seed }));
  const showLink = () => {
    empty.hidden = picked.length > 0;
    packaging.el.hidden = picked.length === 0 || !canPackage();
    packaging.clear();
    link.show(picked, seed);
  };
  const move = (i: number, by: number) => {
    const next = [...picked];
    [next[i], next[i + by]] = [next[i + by]!, next[i]!];
    picked = next;
    showSheet();
  };
  const item = (id: string, i: number) => {
    const title = titleOf(id, lang);
    const up = toolButton('↑', t('exercises.moveUp', { title }), () => move(i, -1), i === 0);
    const down = toolButton('↓', t('exercises.moveDown', { title }), () => move(i, 1), i === picked.length - 1);
    const remove = toolButton('✕', t('exercises.remove', { title }), () => {
      picked = picked.filter((p) => p !== id);
      onRemove(id);
      showSheet();
    });
    up.dataset.focus = `up-${id}`;
    down.dataset.focus = `down-${id}`;
    return h(
      'li',
      {},
      h('span', { class: 'ex-order-title', text: title }),
      h('span', { class: 'ex-order-tools' }, up, down, remove),
    );
  };
  const showSheet = () => {
    const focused =
      document.activeElement instanceof HTMLElement && order.contains(document.activeElement)
        ? document.activeElement.dataset.focus
        : undefined;
    order.replaceChildren(...picked.map(item));
    refocus(order, focused, seeds.input);
    showLink();
  };
  const el = cardSection(
    'card ex-builder secondary',
    'ex-builder-heading',
    t('exercises.builderHeading'),
    h('p', { class: 'explain', text: t('exercises.builderIntro') }),
    h('h3', { id: 'ex-order-heading', text: t('exercises.builderOrder') }),
    empty,
    order,
    seeds.row,
    seeds.error,
    link.el,
    packaging.el,
  );
  showSheet();
  const pick = (id: string, checked: boolean) => {
    picked = checked ? [...picked, id] : picked.filter((p) => p !== id);
    showSheet();
  };
  return { el, pick };
}

export function listView(ctx: PageContext<State>, store: ProgressStore): HTMLElement[] {
  const boxes = new Map<string, HTMLInputElement>();
  // the list comes first (its boxes' ids before the builder's); a box is ticked only once both exist
  const list = exerciseList(ctx, store, boxes, (id, checked) => builder.pick(id, checked));
  const builder = sheetBuilder(ctx, (id) => void (boxes.get(id)!.checked = false));
  return [list, builder.el];
}
