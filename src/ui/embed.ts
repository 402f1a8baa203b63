/**
 * The `<iframe>` code the site writes for a slide (the pages' "Copy embed code", the lecturer's page): the only HTML
 * written as text.
 */

/** Text for an HTML attribute written into embed code. */
export function escapeAttribute(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

/** 'fluid': 16:9 at the host's width (a compact embed); else a width (px, or the host's) and a height in px. */
export type EmbedSize = 'fluid' | { readonly widthPx: number | '100%'; readonly heightPx: number };

export function iframeCode(src: string, title: string, size: EmbedSize): string {
  const box =
    size === 'fluid'
      ? 'width="100%" style="border:0;aspect-ratio:16/9"'
      : `width="${size.widthPx}" height="${size.heightPx}" style="border:0"`;
  return `<iframe src="${escapeAttribute(src)}" title="${escapeAttribute(title)}" ${box} loading="lazy" allow="clipboard-write"></iframe>`;
}
