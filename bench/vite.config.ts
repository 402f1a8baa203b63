// Bundles the benchmark scripts for plain Node: ours, three.js and gl-matrix all bundled alike.
import { defineConfig } from 'vite';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
export default defineConfig({
  root,
  logLevel: 'warn',
  resolve: { alias: [{ find: /^gl-matrix$/, replacement: 'gl-matrix/esm/index.js' }] },
  ssr: { noExternal: true },
  build: {
    ssr: true,
    target: 'node20',
    minify: false,
    outDir: resolve(root, 'bench/dist'),
    emptyOutDir: true,
    rollupOptions: {
      input: { math: resolve(root, 'bench/math.ts') },
      output: { format: 'es', entryFileNames: '[name].mjs' },
    },
  },
});
