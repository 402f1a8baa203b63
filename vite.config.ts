import type { Plugin } from 'vite';
import { defineConfig } from 'vitest/config';
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, 'src');
/** Every folder of src/pages with an index.html is a page, served at /<page>/. */
const pages = readdirSync(resolve(root, 'pages')).filter((name) => existsSync(resolve(root, 'pages', name, 'index.html')));

/**
 * Pages live in src/pages/<page>/ but are served at /<page>/: in dev the URL is rewritten, in the
 * build each page's HTML is moved up one folder (and its relative asset paths with it).
 */
function pagesAtTopLevel(): Plugin {
  return {
    name: 'pages-at-top-level',
    enforce: 'post',
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        const first = req.url?.split('/')[1];
        if (first && pages.includes(first)) req.url = `/pages${req.url}`;
        next();
      });
    },
    generateBundle(_options, bundle) {
      for (const file of Object.values(bundle)) {
        const match = /^pages\/([^/]+)\/index\.html$/.exec(file.fileName);
        if (!match || file.type !== 'asset') continue;
        file.fileName = `${match[1]}/index.html`;
        file.source = String(file.source).replaceAll('"../../', '"../');
      }
    },
  };
}

export default defineConfig({
  root,
  base: './',
  publicDir: resolve(import.meta.dirname, 'public'),
  plugins: [pagesAtTopLevel()],
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    outDir: resolve(import.meta.dirname, 'dist'),
    emptyOutDir: true,
    // three.js and KaTeX make one page's bundle ≈ 850 kB (≈ 230 kB gzip); `npm run bench` watches the budget.
    chunkSizeWarningLimit: 1200,
    rolldownOptions: {
      input: {
        index: resolve(root, 'index.html'),
        ...Object.fromEntries(pages.map((page) => [page, resolve(root, 'pages', page, 'index.html')])),
      },
    },
  },
  test: {
    root: import.meta.dirname,
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    server: { deps: { inline: ['gl-matrix'] } },
    // One instance of gl-matrix's ES modules for tests and src/interop, so that the oracle's
    // float64 setting (tests/unit/gl64-setup.ts) applies to both.
    alias: [{ find: /^gl-matrix$/, replacement: 'gl-matrix/esm/index.js' }],
  },
});
