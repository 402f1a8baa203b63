// `npm run bench:map`: what is inside each chunk of the site's build, module by module (the bench's
// pages part shows which chunks each page loads, and when). Builds in memory (dist/ is left as it is) with
// a plugin that reads Rolldown's chunks; each module's code gzipped alone (more than its share of the
// chunk's gzip, which compresses across modules, but it ranks them). Writes bench/results/map.md.
import { build, runnerImport } from 'vite';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

const root = resolve(import.meta.dirname, '..');
const { chunkName } = (await runnerImport(join(root, 'bench/trace.ts'), { configFile: false, root, logLevel: 'warn' }))
  .module;
const TOP = 8;

/** A module's name: its package (`three`, `katex`) or its path under the project. */
const owner = (rawId) => {
  const id = rawId.replace(/^\0/, ''); // a virtual module's id (Rolldown's runtime) starts with NUL
  const inPackage = /node_modules\/((@[^/]+\/)?[^/]+)/.exec(id);
  return inPackage ? inPackage[1] : relative(root, id.split('?')[0]);
};
const kb = (bytes) => (bytes / 1024).toFixed(1);

const chunks = [];
await build({
  configFile: join(root, 'vite.config.ts'),
  logLevel: 'warn',
  build: { write: false, emptyOutDir: false },
  plugins: [
    {
      name: 'bench-map',
      generateBundle(_options, bundle) {
        for (const chunk of Object.values(bundle)) {
          if (chunk.type !== 'chunk') continue;
          const byOwner = new Map();
          for (const [id, module] of Object.entries(chunk.modules)) {
            const gz = module.code ? gzipSync(module.code).length : 0;
            byOwner.set(owner(id), (byOwner.get(owner(id)) ?? 0) + gz);
          }
          chunks.push({
            name: chunkName(chunk.fileName),
            entry: chunk.isEntry ? relative(root, chunk.facadeModuleId ?? '') : null,
            gzip: gzipSync(chunk.code).length,
            imports: chunk.imports.map(chunkName),
            dynamicImports: chunk.dynamicImports.map(chunkName),
            owners: [...byOwner].sort((a, b) => b[1] - a[1]),
          });
        }
      },
    },
  ],
});
chunks.sort((a, b) => b.gzip - a.gzip);

const rows = chunks.map((c) => {
  const top = c.owners.slice(0, TOP).map(([name, gz]) => `${name} ${kb(gz)}`);
  const rest = c.owners.length > TOP ? `, … ${c.owners.length - TOP} more` : '';
  const loads = [...c.imports, ...c.dynamicImports.map((d) => `${d} (later)`)].join(', ') || '—';
  return `| ${c.name}${c.entry ? ` (entry: ${c.entry})` : ''} | ${kb(c.gzip)} | ${top.join(', ')}${rest} | ${loads} |`;
});
const report = `# What is in each chunk

\`npm run bench:map\`: each chunk of the site's build, its gzip size, and what it holds by package or
source file (each gzipped alone: they rank, they do not add up to the chunk's gzip); the chunks it
imports (at once, or later: a dynamic import). Which chunks a page loads, and when: bench/results/pages.md.

| chunk | gzip KB | its biggest parts, gzip KB | imports |
|---|---:|---|---|
${rows.join('\n')}
`;
mkdirSync(join(root, 'bench/results'), { recursive: true });
writeFileSync(join(root, 'bench/results/map.md'), report);
process.stdout.write(`${report}\n(bench/results/map.md)\n`);
