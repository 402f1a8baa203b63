/**
 * The page registry for the e2e suites, in Node: src/catalog.ts loaded through Vite (its glob of every
 * src/pages/<id>/meta.ts is a Vite feature), so the suites read the very list the site is built from.
 */
import { runnerImport } from 'vite';
import { resolve } from 'node:path';
import type * as Catalog from '../../src/catalog';

const root = resolve(import.meta.dirname, '../..');
const { module } = await runnerImport<typeof Catalog>(resolve(root, 'src/catalog.ts'), {
  configFile: false,
  root,
  logLevel: 'warn',
});
export const { registry } = module;
