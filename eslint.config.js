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

/** One-way imports: pages → render/ui → interop → math. */
const layer = (files, forbidden, extra = []) => ({
  files,
  rules: {
    'no-restricted-imports': [
      'error',
      {
        patterns: [
          ...forbidden.map((dir) => ({
            group: [`**/${dir}`, `**/${dir}/**`],
            message: `Imports flow one way: pages → render/ui → interop → math (see DESIGN.md).`,
          })),
          ...extra,
        ],
      },
    ],
  },
});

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
    ['interop', 'render', 'ui', 'pages', 'i18n'],
    [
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
  layer(['src/interop/**/*.ts'], ['render', 'ui', 'pages', 'i18n']),
  layer(['src/render/**/*.ts', 'src/ui/**/*.ts', 'src/i18n/**/*.ts'], ['pages']),
);
