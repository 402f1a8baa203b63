/**
 * The embed builder: a page, its language, full or compact, a size (16:9 presets or free values); the
 * page itself as a live preview at that size (scaled to fit), and the <iframe> code of the state it reports.
 */
import { LANGS, translator, type Lang } from '../../i18n';
import { h, setText, uid } from '../../ui/dom';
import { select } from '../../ui/widgets';
import { codeBlock } from '../../ui/code';
import type { PageContext } from '../../ui/page';
import type { Card } from '../../ui/card';
import { HEIGHT_RANGE_PX, PAGE_IDS, SIZE_PRESETS, WIDTH_RANGE_PX, type Derived, type State } from './state';
import { iframeCode } from '../../ui/embed';
import type { PageId } from './slides';
import { listenTo, messageLog, pageTitle, pageUrl } from './view';

/**
 * A whole number of pixels within a range: checked as it is typed, taken when committed (Enter, leaving
 * the field) — not at each keystroke, where `1e3` on the way to `1e300` would be a size nobody asked for.
 * A bad value is said beside it and the last good one kept.
 */
function sizeField(
  ctx: PageContext<State>,
  label: string,
  range: readonly [number, number],
  onValue: (px: number) => void,
) {
  const id = uid('size');
  const input = h('input', {
    id,
    type: 'number',
    inputmode: 'numeric',
    min: range[0],
    max: range[1],
    step: 1,
    'aria-describedby': `${id}-error`,
  });
  const error = h('span', { id: `${id}-error`, class: 'field-error', role: 'status' });
  const read = () => {
    const px = Number(input.value);
    const ok = input.value.trim() !== '' && Number.isInteger(px) && px >= range[0] && px <= range[1];
    input.setAttribute('aria-invalid', String(!ok));
    setText(error, ok ? '' : ctx.t('lecturer.sizeInvalid', { min: range[0], max: range[1] }));
    return ok ? px : null;
  };
  input.addEventListener('input', read);
  input.addEventListener('change', () => {
    const px = read();
    if (px !== null) onValue(px);
  });
  return {
    el: h('div', { class: 'size-field' }, h('label', { for: id, text: label }), input, error),
    set(px: number) {
      if (document.activeElement !== input) input.value = String(px);
    },
  };
}

type Set = (change: Partial<State>) => void;

/** Full or compact: two radios. */
function layoutChoice(ctx: PageContext<State>, set: Set) {
  const { t } = ctx;
  const layoutName = uid('layout');
  const layoutRadio = (compact: boolean) => {
    const input = h('input', {
      type: 'radio',
      name: layoutName,
      id: uid('layout'),
      value: compact ? 'compact' : 'full',
    });
    input.addEventListener('change', () => input.checked && set({ compact }));
    return {
      input,
      el: h(
        'span',
        { class: 'check' },
        input,
        h('label', { for: input.id, text: t(compact ? 'lecturer.compact' : 'lecturer.full') }),
      ),
    };
  };
  const compactRadio = layoutRadio(true),
    fullRadio = layoutRadio(false);
  const projector = projectorChoice(ctx, set);
  const el = h(
    'fieldset',
    { class: 'builder-layout' },
    h('legend', { text: t('lecturer.layout') }),
    compactRadio.el,
    fullRadio.el,
    projector.el,
  );
  return {
    el,
    update(state: State) {
      compactRadio.input.checked = state.compact;
      fullRadio.input.checked = !state.compact;
      projector.input.checked = state.embedDisplay === 'projector';
    },
  };
}

/** The embed's `display=projector` (issue 23, item 4): larger type, heavier lines and labels, for a projector. */
function projectorChoice(ctx: PageContext<State>, set: Set) {
  const input = h('input', { type: 'checkbox', id: uid('projector') });
  input.addEventListener('change', () => set({ embedDisplay: input.checked ? 'projector' : 'normal' }));
  const el = h('span', { class: 'check' }, input, h('label', { for: input.id, text: ctx.t('lecturer.projector') }));
  return { input, el };
}

/** The size: 16:9 presets, or a width and a height typed. */
function sizeChoice(ctx: PageContext<State>, set: Set) {
  const { t } = ctx;
  const width = sizeField(ctx, t('lecturer.width'), WIDTH_RANGE_PX, (widthPx) => set({ widthPx }));
  const height = sizeField(ctx, t('lecturer.height'), HEIGHT_RANGE_PX, (heightPx) => set({ heightPx }));
  const presets = SIZE_PRESETS.map(([w, hPx]) => {
    const button = h('button', {
      type: 'button',
      class: 'segment',
      'aria-pressed': 'false',
      text: t('lecturer.preset', { w, h: hPx }),
    });
    button.addEventListener('click', () => set({ widthPx: w, heightPx: hPx }));
    return button;
  });
  const el = h(
    'fieldset',
    { class: 'builder-size' },
    h('legend', { text: t('lecturer.size') }),
    h('div', { class: 'segments' }, ...presets),
    width.el,
    height.el,
  );
  return {
    el,
    update(state: State, derived: Derived) {
      width.set(state.widthPx);
      height.set(state.heightPx);
      presets.forEach((button, i) => button.setAttribute('aria-pressed', String(i === derived.preset)));
    },
  };
}

/** The page itself at the embed's size (scaled to fit), the code of the state it reports, and its messages. */
function preview(ctx: PageContext<State>) {
  const { t } = ctx;
  const embedLang = (s: State): Lang => s.embedLang ?? ctx.lang;
  const frame = h('iframe', { class: 'builder-frame' });
  const frameBox = h('div', { class: 'builder-preview' }, frame);
  const scaleNote = h('p', { class: 'builder-scale' });
  const code = codeBlock(t, { label: t('lecturer.code') });
  const log = messageLog(t, 'lecturer.builderLog');
  /** The preview's state as it last reported it (its own parameters): what the code embeds. */
  let reported = new URLSearchParams();
  const frameUrl = (s: State) =>
    pageUrl(ctx, s.page, reported, { lang: embedLang(s), embed: true, compact: s.compact, display: s.embedDisplay });
  const codeFor = (s: State) => {
    const src = frameUrl(s);
    return iframeCode(src, pageTitle(translator(embedLang(s)), s.page), { widthPx: s.widthPx, heightPx: s.heightPx });
  };
  listenTo(frame, (data, line) => {
    log.add(line);
    if (data.type !== 'rotations:state' || typeof data.state !== 'object' || data.state === null) return;
    reported = new URLSearchParams(
      Object.entries(data.state as Record<string, unknown>).map(([k, v]) => [k, String(v)]),
    );
    code.set(codeFor(ctx.getState()));
  });
  // the preview at the embed's own size, scaled down to the card: what the slide will show
  const fit = () => {
    const s = ctx.getState();
    const scale = Math.min(1, frameBox.clientWidth / s.widthPx);
    frame.style.transform = `scale(${scale})`;
    frameBox.style.height = `${Math.ceil(s.heightPx * scale)}px`;
    setText(scaleNote, t('lecturer.scale', { percent: ctx.format.number(100 * scale, 'whole') }));
  };
  new ResizeObserver(fit).observe(frameBox);
  return {
    els: [frameBox, scaleNote, code.el, log.el],
    update(state: State, previous: State | undefined) {
      frame.width = String(state.widthPx);
      frame.height = String(state.heightPx);
      frame.title = t('lecturer.previewOf', { page: pageTitle(t, state.page) });
      // another page starts from its default; another language or layout keeps the state the preview reported
      if (!previous || previous.page !== state.page) reported = new URLSearchParams();
      if (
        !previous ||
        previous.page !== state.page ||
        previous.compact !== state.compact ||
        previous.embedDisplay !== state.embedDisplay ||
        embedLang(previous) !== embedLang(state)
      ) {
        frame.src = frameUrl(state);
      }
      code.set(codeFor(state));
      fit();
    },
  };
}

export function embedBuilder(ctx: PageContext<State>): Card<State, Derived> {
  const { t } = ctx;
  const set = (change: Partial<State>) => ctx.setState({ ...ctx.getState(), ...change });
  const embedLang = (s: State): Lang => s.embedLang ?? ctx.lang;
  const page = select(
    t('lecturer.pickPage'),
    PAGE_IDS.map((id) => ({ value: id, text: pageTitle(t, id) })),
    (id: PageId) => set({ page: id }),
  );
  const language = select(
    t('lecturer.embedLang'),
    LANGS.map((l) => ({ value: l, text: l.toUpperCase() })),
    (l: Lang) => set({ embedLang: l === ctx.lang ? null : l }),
  );
  const layout = layoutChoice(ctx, set);
  const size = sizeChoice(ctx, set);
  const shown = preview(ctx);
  const el = h(
    'section',
    { class: 'card lecturer-builder', id: 'builder', 'aria-labelledby': 'builder-heading' },
    h('h2', { id: 'builder-heading', text: t('lecturer.builderHeading') }),
    h('p', { text: t('lecturer.builderIntro') }),
    h('div', { class: 'builder-controls' }, page.el, language.el, layout.el, size.el),
    ...shown.els,
  );
  return {
    id: 'builder',
    el,
    update(state, derived, previous) {
      page.set(state.page);
      language.set(embedLang(state));
      layout.update(state);
      size.update(state, derived);
      shown.update(state, previous);
    },
  };
}
