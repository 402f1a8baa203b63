/** The DOM builder, for ui and the pages: it lives below ui and render (src/dom.ts), which both use it. */
export * from '../dom';
