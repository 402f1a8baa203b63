/** What the quaternions page's cards share: their frame, an SVG helper, and the page's numbers by role. */
import { h } from '../../../ui/dom';
import type { Formats } from '../../../ui/format';

const SVG = 'http://www.w3.org/2000/svg';
export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG, tag);
  for (const [name, value] of Object.entries(attrs)) el.setAttribute(name, String(value));
  if (text !== undefined) el.textContent = text;
  return el;
}

/** A secondary card with its heading. */
export function card(id: string, title: string, ...children: (Node | null)[]): HTMLElement {
  return h('section', { class: 'card secondary', 'aria-labelledby': id }, h('h2', { id, text: title }), ...children);
}

export const line = (cls = 'value') => h('p', { class: cls });

/** The page's numbers: vectors and quaternions in full, a quaternion's tiny components in × 10ⁿ form. */
export function quaternionFormats(format: Formats) {
  const texSeparator = format.lang === 'fr' ? '\\,;\\ ' : ',\\ ';
  return {
    tuple: (values: readonly number[]) => format.tuple(values, 'entryFull'),
    quatText: (q: readonly number[]) => format.tuple(q, 'entryFull', 'scientific'),
    magnitude: (x: number) => format.magnitude(x, 'magnitude'),
    norm: (x: number) => format.magnitude(x, 'nearOne'),
    angle: (deg: number) => format.angle(deg, 'angleFine'),
    tex: (x: number) => format.tex(x, 'entryFull'),
    texTuple: (values: readonly number[]) =>
      `\\left(${values.map((x) => format.tex(x, 'entryFull')).join(texSeparator)}\\right)`,
  };
}
export type QuaternionFormats = ReturnType<typeof quaternionFormats>;
