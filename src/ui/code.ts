/**
 * Code the reader copies into their own program (a matrix for three.js, a GLSL line, an iframe):
 * shown as it is, focusable, with one Copy button that says when it has copied.
 */
import { h, setText } from './dom';
import type { Translate } from '../i18n';

export interface CodeBlock {
  readonly el: HTMLElement;
  set(code: string): void;
}

export interface CopyButton {
  readonly el: HTMLElement;
  /** What it copies, in its accessible name ("Copy GLSL"): a page has several Copy buttons. */
  name(what: string): void;
}

/** A Copy button for the text `text()` gives at the moment of the click; its status says what happened. */
export function copyButton(t: Translate, text: () => string, what: string): CopyButton {
  const button = h('button', { type: 'button', class: 'quiet', text: t('readout.copy') });
  const status = h('span', { class: 'copy-status', role: 'status' });
  button.addEventListener('click', () => {
    const done = (key: 'readout.copied' | 'readout.copyFailed') => setText(status, t(key));
    // without a clipboard (an http page, a denied permission) the code stays selectable in place
    if (!navigator.clipboard) return done('readout.copyFailed');
    navigator.clipboard.writeText(text()).then(
      () => done('readout.copied'),
      () => done('readout.copyFailed'),
    );
  });
  const name = (label: string) => {
    const full = t('readout.copyWhat', { what: label });
    if (button.getAttribute('aria-label') !== full) button.setAttribute('aria-label', full);
  };
  name(what);
  return { el: h('span', { class: 'copy' }, button, status), name };
}

/** `label` names the code for screen readers and above it (e.g. "three.js", "GLSL"). */
export function codeBlock(t: Translate, o: { label: string; caption?: boolean }): CodeBlock {
  const code = h('pre', { class: 'matrix-code', tabindex: 0, 'aria-label': o.label });
  const el = h(
    'figure',
    { class: 'code-block' },
    ...(o.caption === false ? [] : [h('figcaption', { text: o.label })]),
    code,
    copyButton(t, () => code.textContent ?? '', o.label).el,
  );
  return {
    el,
    set(text) {
      setText(code, text);
    },
  };
}
