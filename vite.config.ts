import type { Plugin, PluginOption } from 'vite';
import { defineConfig } from 'vitest/config';
import { VitePWA } from 'vite-plugin-pwa';
import { readdirSync, existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, 'src');
/**
 * Every folder of src/pages with an index.html is a page, served at /<page>/: the page registry's ids
 * (src/catalog.ts; tests/unit/registry.test.ts checks they are the same).
 */
const pages = readdirSync(resolve(root, 'pages')).filter((name) =>
  existsSync(resolve(root, 'pages', name, 'index.html')),
);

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
        // the page's own URL only (/exercises/?ex=…): a module of src/exercises is not the exercises page's
        const first = /^\/([^/?#]+)(?:\/(?:index\.html)?)?(?:[?#].*)?$/.exec(req.url ?? '')?.[1];
        if (first && pages.includes(first)) req.url = `/pages${req.url}`;
        next();
      });
    },
    generateBundle(_options, bundle) {
      for (const file of Object.values(bundle)) {
        const match = /^pages\/([^/]+)\/index\.html$/.exec(file.fileName);
        if (!match || file.type !== 'asset') continue;
        file.fileName = `${match[1]}/index.html`;
        // the manifest's link (vite-plugin-pwa writes it as the gallery sees it) moves up with the page too
        file.source = String(file.source)
          .replaceAll('"../../', '"../')
          .replaceAll('"./manifest.webmanifest"', '"../manifest.webmanifest"');
      }
    },
  };
}

/**
 * `vite build --mode offline` with OFFLINE_PAGE=<page or index>: that page as one HTML file that
 * opens from file:// (a lecture hall without network): its script, styles, KaTeX and KaTeX's fonts
 * inlined (woff2 only: every browser that runs WebGL2 reads it), no request at all.
 */
function offlineSingleFile(page: string): Plugin[] {
  const escape = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  return [
    {
      name: 'offline-woff2-only',
      enforce: 'pre',
      transform(code, id) {
        if (!/katex(\.min)?\.css$/.test(id)) return null;
        return code.replace(
          /,\s*url\([^)]+\.woff\)\s*format\("woff"\)\s*,\s*url\([^)]+\.ttf\)\s*format\("truetype"\)/g,
          '',
        );
      },
    },
    {
      name: 'offline-single-file',
      enforce: 'post',
      // after every plugin's generateBundle (Vite's own fill in the final code there): inline, then keep only the page
      writeBundle(options, bundle) {
        const outDir = options.dir!;
        const html = Object.values(bundle).find((file) => file.type === 'asset' && file.fileName.endsWith('.html'));
        if (!html || html.type !== 'asset') throw new Error(`offline build of ${page}: no HTML emitted`);
        let text = String(html.source).replace(/<link rel="modulepreload"[^>]*>\s*/g, '');
        for (const file of Object.values(bundle)) {
          if (file.type === 'chunk') {
            // "</script" or "<!--" inside the code would end or confuse an inline script
            const code = file.code.replace(/<\/script/gi, '<\\/script').replace(/<!--/g, '<\\!--');
            text = text.replace(
              new RegExp(`<script type="module" crossorigin src="[^"]*${escape(file.fileName)}"></script>`),
              () => `<script type="module">${code}</script>`,
            );
          } else if (file.fileName.endsWith('.css')) {
            text = text.replace(
              new RegExp(`<link rel="stylesheet" crossorigin href="[^"]*${escape(file.fileName)}">`),
              () => `<style>${String(file.source)}</style>`,
            );
          }
        }
        const icon = readFileSync(resolve(import.meta.dirname, 'public/favicon.svg')).toString('base64');
        text = text.replace(/href="[^"]*favicon\.svg"/, `href="data:image/svg+xml;base64,${icon}"`);
        if (/<script[^>]+src=|<link rel="stylesheet"|__VITE_PRELOAD__/.test(text))
          throw new Error(`offline build of ${page}: something was left outside the file`);
        for (const name of Object.keys(bundle)) rmSync(resolve(outDir, name), { force: true });
        for (const dir of ['assets', 'pages']) rmSync(resolve(outDir, dir), { recursive: true, force: true });
        writeFileSync(resolve(outDir, `${page}.html`), text);
      },
    },
  ];
}

/**
 * Issue 24, the bytes: three.js's own modules (src/) rather than its one-file build, so that the parts a single
 * page uses (the camera's ExtrudeGeometry, the interpolation's Points) go with that page: one module of the build
 * is one chunk, the union of what any page imports. Builds only: the dev server and Vitest keep the build file.
 */
const threeModules = [
  { find: /^three$/, replacement: resolve(import.meta.dirname, 'node_modules/three/src/Three.js') },
];

/**
 * Issue 27, the SCORM package: the offline build's self-contained exercises page, built beside the site as
 * dist/scorm/exercises.html, which the page's “SCORM package” button zips with its sheet (a sheet is made in the
 * browser, so its package can only be assembled there). A second build, of that one page, after the site's.
 */
function scormPackagePage(): Plugin {
  let outDir = resolve(import.meta.dirname, 'dist');
  return {
    name: 'scorm-package-page',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir); // `--outDir` too: the package's page beside the site it is of
    },
    async closeBundle() {
      const { build } = await import('vite');
      const before = process.env.OFFLINE_PAGE;
      process.env.OFFLINE_PAGE = 'exercises';
      try {
        await build({
          configFile: resolve(import.meta.dirname, 'vite.config.ts'),
          mode: 'offline',
          logLevel: 'warn',
          build: { outDir: resolve(outDir, 'scorm') },
        });
      } finally {
        if (before === undefined) delete process.env.OFFLINE_PAGE;
        else process.env.OFFLINE_PAGE = before;
      }
    },
  };
}

/**
 * Issue 27, the site in a pocket: a service worker (Workbox's, by vite-plugin-pwa) that precaches every page, its
 * chunks, its CSS, KaTeX's woff2 fonts and the gallery's pictures at the first visit, so that any page opens with the network cut; and the
 * web manifest that makes the site installable. `registerType: 'prompt'`: a new deployment waits until the reader
 * presses Reload (src/ui/offline.ts registers the worker after the first frame and says so), never mid-lecture.
 * Left out of the precache: the API reference (dist/api, TypeDoc's pages: a lecturer's, online); the SCORM package's
 * page (dist/scorm); MathJax for the SVG
 * formulas of "Download figure" (1.6 MB; offline, the figure is exported as the offline files export it: TeX beside a
 * PNG without formulas); KaTeX's woff and ttf (every browser with WebGL2 and a service worker reads woff2).
 */
function siteOffline(): PluginOption {
  return VitePWA({
    registerType: 'prompt',
    injectRegister: false, // src/ui/offline.ts registers it, with the site's root as scope from any page
    filename: 'sw.js',
    manifestFilename: 'manifest.webmanifest',
    includeAssets: [],
    manifest: {
      // one manifest for the site (a page links one; the languages share the scope): both languages' names
      name: 'Rotations in 3D · Rotations 3D',
      short_name: 'Rotations 3D',
      description:
        'An interactive companion to the lecture on 3D rotations · Le cours sur les rotations 3D en version interactive',
      lang: 'en',
      start_url: './',
      scope: './',
      display: 'standalone',
      theme_color: '#0a5fa0', // --accent (src/ui/styles.css)
      background_color: '#f6f6f3', // --paper
      icons: [
        { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
        { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
        { src: 'icons/maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
      ],
    },
    workbox: {
      globPatterns: ['**/*.{html,js,css,woff2,svg,png,webp,webmanifest}'],
      // dist/scorm: the page a SCORM package is made of, fetched only by its button (1.3 MB)
      globIgnores: ['api/**', 'scorm/**', 'sw.js', 'workbox-*.js', 'assets/figure-svg-*.js'],
      // a page's URL state is the client's (?lang=fr&ex=…): every query opens the same precached file
      ignoreURLParametersMatching: [/./],
      navigateFallback: null, // many pages, not one app: a page never visited offline and not precached is not faked
      cleanupOutdatedCaches: true,
      maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
    },
  });
}

const offlinePage = process.env.OFFLINE_PAGE ?? 'index';
const htmlOf = (page: string) =>
  page === 'index' ? resolve(root, 'index.html') : resolve(root, 'pages', page, 'index.html');

export default defineConfig(({ mode, command }) => ({
  root,
  resolve: command === 'build' ? { alias: threeModules } : {},
  base: './',
  publicDir: mode === 'offline' ? false : resolve(import.meta.dirname, 'public'),
  plugins: mode === 'offline' ? offlineSingleFile(offlinePage) : [pagesAtTopLevel(), scormPackagePage(), siteOffline()],
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  build:
    mode === 'offline'
      ? {
          outDir: resolve(import.meta.dirname, 'dist-offline'),
          emptyOutDir: false, // scripts/build-offline.mjs builds one page per run into the same folder
          chunkSizeWarningLimit: 4000,
          assetsInlineLimit: Number.MAX_SAFE_INTEGER, // KaTeX's fonts as data: URLs
          modulePreload: false,
          rolldownOptions: { input: htmlOf(offlinePage), output: { codeSplitting: false } },
        }
      : {
          outDir: resolve(import.meta.dirname, 'dist'),
          emptyOutDir: true,
          // three.js and KaTeX make one page's bundle ≈ 850 kB (≈ 230 kB gzip); `npm run bench` watches the budget.
          chunkSizeWarningLimit: 1200,
          rolldownOptions: {
            input: { index: htmlOf('index'), ...Object.fromEntries(pages.map((page) => [page, htmlOf(page)])) },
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
}));
