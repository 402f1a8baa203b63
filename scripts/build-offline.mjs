// `npm run build:offline`: dist-offline/index.html (the gallery) and dist-offline/<page>.html, each one
// self-contained file that opens from file:// (see offlineSingleFile in vite.config.ts).
import { build } from 'vite';
import { existsSync, readdirSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
// every folder of src/pages with an index.html, as vite.config.ts builds them: the page registry's ids
// (src/catalog.ts; tests/unit/registry.test.ts checks they are the same)
const pages = readdirSync(resolve(root, 'src/pages')).filter((name) =>
  existsSync(resolve(root, 'src/pages', name, 'index.html')),
);
rmSync(resolve(root, 'dist-offline'), { recursive: true, force: true });
for (const page of ['index', ...pages]) {
  process.env.OFFLINE_PAGE = page;
  await build({ configFile: resolve(root, 'vite.config.ts'), mode: 'offline', logLevel: 'warn' });
}
process.stdout.write(`dist-offline/: ${['index', ...pages].map((p) => `${p}.html`).join(', ')}\n`);
