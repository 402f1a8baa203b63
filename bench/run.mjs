// `npm run bench [-- --check] [--only=<page,…|math>] [--rounds=N]`: the math part (bench/math.ts, bundled
// for plain Node), then the pages part (bench/pages.mjs), each with the flags it takes; exits non-zero
// if either fails, a budget over with --check included. The math part runs unless --only leaves it out.
import { build, runnerImport } from 'vite';
import { spawnSync } from 'node:child_process';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const argv = process.argv.slice(2);
const { parseArgs } = (await runnerImport(join(root, 'bench/args.ts'), { configFile: false, root, logLevel: 'warn' }))
  .module;
const { check, only } = parseArgs(argv); // a typo stops here, before minutes of building
const node = (script, args) =>
  spawnSync(process.execPath, [join(root, script), ...args], { cwd: root, stdio: 'inherit' });

const failed = [];
if (only === null || only.includes('math')) {
  await build({ configFile: join(root, 'bench/vite.config.ts'), logLevel: 'warn' });
  if (node('bench/dist/math.mjs', check ? ['--check'] : []).status !== 0) failed.push('math');
}
if (only === null || only.some((id) => id !== 'math')) {
  if (node('bench/pages.mjs', argv).status !== 0) failed.push('pages');
}
if (failed.length) {
  process.stderr.write(`npm run bench: ${failed.join(' and ')} failed${check ? ' (or over budget)' : ''}\n`);
  process.exit(1);
}
