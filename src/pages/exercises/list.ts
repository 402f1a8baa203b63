/**
 * The list of every exercise by lecture part (title, kind, ✓ when solved, a link to it), and the
 * lecturer's sheet builder: the ticked exercises in the order ticked (each removable, movable), a
 * seed (or a random one), and the sheet's link to copy, open, or open as the print view.
 */
import { h, setText, uid } from '../../ui/dom';
import { copyButton } from '../../ui/code';
import type { PageContext } from '../../ui/page';
import type { ProgressStore } from '../../ui/progress';
import { EXERCISES } from '../../exercises';
import { formatNumber } from '../../i18n';
import { KIND_NAME, pageUrl, progressLine, resetProgress, titleOf } from './view';
import { MAX_SEED, nextSeed, PARTS, kindOf, serialize, sheetQuery, type State } from './state';

export function listView(ctx: PageContext<State>, store: ProgressStore): HTMLElement[] {
  const { t, lang } = ctx;
  let picked: string[] = [];
  let seed = 1;
  const boxes = new Map<string, HTMLInputElement>();
  const marks: { id: string; el: HTMLElement }[] = [];

  const all = EXERCISES.map((e) => e.id);
  const progress = progressLine(t, () => store.solvedCount(all), all.length, 'exercises.progressAll');
  const refreshMarks = () => {
    for (const { id, el } of marks) el.hidden = store.solvedSeeds(id).length === 0;
    progress.refresh();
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
          const title = titleOf(id, lang);
          const box = h('input', {
            type: 'checkbox',
            id: uid('pick'),
            'aria-label': t('exercises.addToSheet', { title }),
          });
          box.addEventListener('change', () => {
            picked = box.checked ? [...picked, id] : picked.filter((p) => p !== id);
            showSheet();
          });
          boxes.set(id, box);
          const mark = h(
            'span',
            { class: 'ex-mark', hidden: true },
            h('span', { 'aria-hidden': 'true', text: '✓' }),
            h('span', { class: 'sr-only', text: t('exercises.solved') }),
          );
          marks.push({ id, el: mark });
          return h(
            'li',
            {},
            box,
            h('a', { href: pageUrl(ctx, serialize({ ex: id, sheet: null, seed: 1, print: false })), text: title }),
            h('span', { class: 'ex-kind', text: t('exercises.answerIs', { kind: t(KIND_NAME[kindOf(id)]) }) }),
            mark,
          );
        }),
      ),
    ),
  );

  const list = h(
    'section',
    { class: 'card ex-all', 'aria-labelledby': 'ex-all-heading' },
    h('h2', { id: 'ex-all-heading', text: t('exercises.listHeading') }),
    h('p', { class: 'explain', text: t('exercises.listIntro') }),
    h('div', { class: 'ex-progress-row' }, progress.el, resetProgress(t, store, refreshMarks)),
    ...parts,
  );

  // the builder
  const order = h('ol', { class: 'ex-order', 'aria-labelledby': 'ex-order-heading' });
  const empty = h('p', { class: 'explain', text: t('exercises.builderEmpty') });
  const seedId = uid('seed');
  const seedInput = h('input', {
    type: 'text',
    id: seedId,
    inputmode: 'numeric',
    autocomplete: 'off',
    class: 'ex-seed',
    value: '1',
  });
  const seedError = h('p', { class: 'field-error', id: uid('error'), 'aria-live': 'polite' });
  seedInput.setAttribute('aria-describedby', seedError.id);
  const randomButton = h('button', { type: 'button', class: 'quiet', text: t('exercises.random') });
  const linkText = h('p', { class: 'code ex-link', id: uid('link') });
  const open = h('a', { class: 'ex-open', text: t('exercises.open') });
  const print = h('a', { class: 'ex-open', text: t('exercises.printView') });
  const copy = copyButton(t, () => linkText.textContent ?? '', t('exercises.sheetLink'));
  const result = h(
    'div',
    { class: 'ex-result' },
    h('p', { class: 'ex-result-label', text: t('exercises.sheetLink') }),
    linkText,
    h('p', { class: 'ex-actions' }, copy.el, open, print),
  );

  const readSeed = () => {
    const text = seedInput.value.trim();
    const n = Number(text);
    if (/^\d+$/.test(text) && n >= 1 && n <= MAX_SEED) {
      seed = n;
      seedError.textContent = '';
      seedInput.removeAttribute('aria-invalid');
    } else {
      setText(seedError, t('exercises.seedError', { max: formatNumber(MAX_SEED, lang, 0), seed }));
      seedInput.setAttribute('aria-invalid', 'true');
    }
    showLink();
  };
  seedInput.addEventListener('input', readSeed);
  randomButton.addEventListener('click', () => {
    seedInput.value = String(nextSeed(seed));
    readSeed();
  });

  const move = (i: number, by: number) => {
    const next = [...picked];
    [next[i], next[i + by]] = [next[i + by]!, next[i]!];
    picked = next;
    showSheet();
  };
  const button = (text: string, label: string, onClick: () => void, disabled = false) => {
    const b = h('button', { type: 'button', class: 'quiet', text, 'aria-label': label, disabled });
    b.addEventListener('click', onClick);
    return b;
  };
  const showLink = () => {
    result.hidden = picked.length === 0;
    empty.hidden = picked.length > 0;
    if (picked.length === 0) return;
    setText(linkText, pageUrl(ctx, sheetQuery(picked, seed, false)));
    open.href = pageUrl(ctx, sheetQuery(picked, seed, false));
    print.href = pageUrl(ctx, sheetQuery(picked, seed, true));
  };
  const showSheet = () => {
    const focused =
      document.activeElement instanceof HTMLElement && order.contains(document.activeElement)
        ? document.activeElement.dataset.focus
        : undefined;
    order.replaceChildren(
      ...picked.map((id, i) => {
        const title = titleOf(id, lang);
        const up = button('↑', t('exercises.moveUp', { title }), () => move(i, -1), i === 0);
        const down = button('↓', t('exercises.moveDown', { title }), () => move(i, 1), i === picked.length - 1);
        const remove = button('✕', t('exercises.remove', { title }), () => {
          picked = picked.filter((p) => p !== id);
          boxes.get(id)!.checked = false;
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
      }),
    );
    // a moved exercise keeps the focus on its button (or the nearest that can still take it)
    const again = focused && order.querySelector<HTMLButtonElement>(`[data-focus="${focused}"]`);
    if (again && !again.disabled) again.focus();
    else if (focused)
      (
        order.querySelector<HTMLButtonElement>(
          `[data-focus="${focused.replace(/^(up|down)/, (w) => (w === 'up' ? 'down' : 'up'))}"]`,
        ) ?? seedInput
      ).focus();
    showLink();
  };

  const builder = h(
    'section',
    { class: 'card ex-builder secondary', 'aria-labelledby': 'ex-builder-heading' },
    h('h2', { id: 'ex-builder-heading', text: t('exercises.builderHeading') }),
    h('p', { class: 'explain', text: t('exercises.builderIntro') }),
    h('h3', { id: 'ex-order-heading', text: t('exercises.builderOrder') }),
    empty,
    order,
    h(
      'div',
      { class: 'ex-seed-row' },
      h('label', { for: seedId, text: t('exercises.seed', { max: formatNumber(MAX_SEED, lang, 0) }) }),
      seedInput,
      randomButton,
    ),
    seedError,
    result,
  );
  showSheet();
  refreshMarks();
  return [list, builder];
}
