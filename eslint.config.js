import js from '@eslint/js';
import tseslint from 'typescript-eslint';

/** Names a browser gives that src/math must not touch: it is pure and runs anywhere. */
const domGlobals = [
  'window',
  'document',
  'navigator',
  'location',
  'history',
  'localStorage',
  'sessionStorage',
  'requestAnimationFrame',
  'HTMLElement',
  'Element',
  'Node',
  'Event',
  'performance',
  'fetch',
  'self',
  'globalThis',
  'console',
];

/**
 * One-way imports: pages → ui → render → interop → math (src/dom.ts, the DOM builder, under ui and render); the
 * catalog and the gallery read the pages' metas, so below the pages nothing imports them.
 */
const layer = (files, forbidden, extra = []) => ({
  files,
  rules: {
    'no-restricted-imports': [
      'error',
      {
        patterns: [
          ...forbidden.map((dir) => ({
            group: [`**/${dir}`, `**/${dir}/**`],
            message: `Imports flow one way: pages → ui → render → interop → math (see DESIGN.md).`,
          })),
          ...extra,
        ],
      },
    ],
  },
});

/** The catalog (and its registry) and the gallery know every page: only the pages (src/pages/run.ts) may import them. */
const aboveTheFramework = {
  group: ['**/catalog', '**/catalog.ts', '**/registry', '**/registry.ts', '**/gallery', '**/gallery.ts'],
  message: 'The catalog and the gallery are above the framework: pass what it needs in (src/pages/run.ts does).',
};

/** A page's numbers go through its context's format, by role: no digit count of its own. */
const digitsByRole = [
  {
    group: ['**/i18n', '**/i18n/index', '**/i18n/index.ts'],
    importNames: ['formatNumber', 'formatTuple', 'formatAngle', 'formatMagnitude', 'formatScientific'],
    message: "Use the page context's format (ctx.format.number(x, role)…): digits by role, src/i18n/precision.ts.",
  },
  {
    group: ['**/ui/tex', '**/ui/tex.ts'],
    importNames: ['texNumber', 'texMatrix', 'texColumn'],
    message: "Use the page context's format (ctx.format.tex(x, role)…): digits by role, src/i18n/precision.ts.",
  },
];

export default tseslint.config(
  {
    ignores: [
      'dist/**',
      'node_modules/**',
      'test-results/**',
      'playwright-report/**',
      'bench/results/**',
      'bench/dist/**',
      'dist-bench-bare/**',
      'dist-lib/**',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: {
      globals: { window: 'readonly', document: 'readonly', console: 'readonly', process: 'readonly' },
    },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
      '@typescript-eslint/consistent-type-imports': 'error',
      // a page's messages.ts merges its keys into i18n's PageMessages with `interface … extends Record<…> {}`
      '@typescript-eslint/no-empty-object-type': ['error', { allowInterfaces: 'with-single-extends' }],
      'no-restricted-syntax': [
        'error',
        {
          selector: "AssignmentExpression[left.property.name='innerHTML']",
          message: 'Build DOM with textContent and elements: no user or URL text is ever inserted as HTML.',
        },
      ],
    },
  },
  // Form: Prettier lays out code at 120 columns; comments are wrapped by hand, strings and URLs may run on.
  {
    files: ['src/**/*.ts'],
    rules: {
      'max-len': [
        'error',
        { code: 120, ignoreStrings: true, ignoreTemplateLiterals: true, ignoreRegExpLiterals: true, ignoreUrls: true },
      ],
    },
  },
  // Scripts run in Node and, inside page.evaluate(), in the browser: both sets of globals are theirs.
  { files: ['bench/**/*.mjs', 'scripts/**/*.mjs'], rules: { 'no-undef': 'off' } },
  layer(
    ['src/math/**/*.ts'],
    ['interop', 'render', 'ui', 'pages', 'i18n', 'dom'],
    [
      aboveTheFramework,
      {
        group: ['three', 'three/*', 'gl-matrix', 'gl-matrix/*'],
        message:
          'src/math is pure: no three.js or gl-matrix inside it (they are oracles in tests and live in src/interop).',
      },
    ],
  ),
  {
    files: ['src/math/**/*.ts'],
    rules: {
      'no-restricted-globals': [
        'error',
        ...domGlobals.map((name) => ({ name, message: 'src/math is pure: no DOM or browser globals.' })),
      ],
    },
  },
  layer(['src/interop/**/*.ts'], ['render', 'ui', 'pages', 'i18n'], [aboveTheFramework]),
  layer(['src/render/**/*.ts'], ['ui', 'pages'], [aboveTheFramework]),
  layer(['src/ui/**/*.ts'], ['pages'], [aboveTheFramework]),
  layer(['src/i18n/**/*.ts'], ['ui', 'render', 'interop', 'pages'], [aboveTheFramework]),
  layer(['src/dom.ts'], ['ui', 'render', 'interop', 'pages', 'i18n'], [aboveTheFramework]),
  // Small functions: a page is cards, a card a few parts (nested functions count inside their parent).
  { files: ['src/**/*.ts'], rules: { 'max-lines-per-function': ['error', { max: 80, IIFEs: true }] } },
  { files: ['src/pages/**/*.ts'], rules: { 'no-restricted-imports': ['error', { patterns: digitsByRole }] } },
);
