/**
 * TeX to standalone SVG (paths only, no fonts) with MathJax 3, for "Download figure": KaTeX writes
 * HTML. Imported only on click (a chunk of its own), never by a page's first bundle.
 */
import { mathjax } from 'mathjax-full/js/mathjax.js';
import { TeX } from 'mathjax-full/js/input/tex.js';
import { SVG } from 'mathjax-full/js/output/svg.js';
import { liteAdaptor } from 'mathjax-full/js/adaptors/liteAdaptor.js';
import { RegisterHTMLHandler } from 'mathjax-full/js/handlers/html.js';
import 'mathjax-full/js/input/tex/base/BaseConfiguration.js';
import 'mathjax-full/js/input/tex/ams/AmsConfiguration.js';
import 'mathjax-full/js/input/tex/color/ColorConfiguration.js';
import 'mathjax-full/js/input/tex/boldsymbol/BoldsymbolConfiguration.js';
import 'mathjax-full/js/input/tex/textmacros/TextMacrosConfiguration.js';
import 'mathjax-full/js/input/tex/newcommand/NewcommandConfiguration.js';
import 'mathjax-full/js/input/tex/configmacros/ConfigMacrosConfiguration.js';

const adaptor = liteAdaptor();
RegisterHTMLHandler(adaptor);
const document = mathjax.document('', {
  InputJax: new TeX({
    packages: ['base', 'ams', 'color', 'boldsymbol', 'textmacros', 'newcommand', 'configmacros'],
    // KaTeX's own names that MathJax spells otherwise
    macros: { bm: ['\\boldsymbol{#1}', 1], R: '\\mathbb{R}' },
  }),
  OutputJax: new SVG({ fontCache: 'local' }),
});

/** One formula as an SVG file's text; `error` names what MathJax could not typeset (an undefined macro). */
export function texToSvg(tex: string, display = true): { svg: string; error: string | null } {
  const node = document.convert(tex, { display });
  const svg = adaptor.firstChild(node) as Parameters<typeof adaptor.outerHTML>[0];
  const text = adaptor.outerHTML(svg);
  const error =
    /data-mjx-error="([^"]*)"/.exec(text)?.[1] ?? (/<merror|data-mml-node="merror"/.test(text) ? 'merror' : null);
  // a standalone file needs the xlink namespace MathJax's <use> refer to: declared once (MathJax may already)
  const withXlink = /<svg [^>]*xmlns:xlink=/.test(text)
    ? text
    : text.replace('<svg ', '<svg xmlns:xlink="http://www.w3.org/1999/xlink" ');
  return { svg: `<?xml version="1.0" encoding="UTF-8"?>\n${withXlink}`, error };
}
