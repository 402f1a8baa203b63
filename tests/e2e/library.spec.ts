/**
 * The math module as a library from file:// (`npm run build:lib`, which `npm test` runs before the e2e): a page
 * opened by double-click loads `dist-lib/math.iife.js` as a classic script (global `rotations`); the ES module
 * `math.js` is refused there (module scripts need CORS, which file:// has not), as the README says.
 */
import { writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { test, expect } from './fixtures';

const lib = (name: string) => pathToFileURL(resolve(import.meta.dirname, '../../dist-lib', name)).href;

/** An HTML file written for the test, opened from file://. */
function htmlFile(name: string, body: string): string {
  const path = test.info().outputPath(name);
  writeFileSync(path, `<!doctype html><html lang="en"><meta charset="utf-8"><title>${name}</title>${body}</html>`);
  return pathToFileURL(path).href;
}

test('math.iife.js from file://: the global rotations turns a quaternion into its matrix, no console error', async ({
  page,
  consoleErrors,
}) => {
  const url = htmlFile(
    'classic.html',
    `<script src="${lib('math.iife.js')}"></script>
<pre id="out"></pre>
<script>
  const q = rotations.quat.fromAxisAngle([0, 0, 1], Math.PI / 2);
  const rows = rotations.mat3.toRows(rotations.mat3.fromQuat(q)).map((row) => row.map((x) => Math.round(x * 1e9) / 1e9 + 0));
  document.getElementById('out').textContent = JSON.stringify(rows);
</script>`,
  );
  await page.goto(url);
  await expect(page.locator('#out')).toHaveText('[[0,-1,0],[1,0,0],[0,0,1]]'); // 90° about z: x → y
  expect(await page.evaluate(() => Object.keys((window as unknown as { rotations: object }).rotations).sort())).toEqual(
    ['DEG', 'arcball', 'axisAngle', 'camera', 'euler', 'mat3', 'mat4', 'quat', 's3', 'vec3'],
  );
  expect(consoleErrors).toEqual([]);
});

test('the ES module from file:// is refused (why the classic script exists)', async ({ context }) => {
  const page = await context.newPage(); // not the fixture's page: this one is meant to log an error
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  const url = htmlFile(
    'module.html',
    `<pre id="out">not loaded</pre>
<script type="module">
  import { quat } from '${lib('math.js')}';
  document.getElementById('out').textContent = String(quat.identity());
</script>`,
  );
  await page.goto(url);
  await expect.poll(() => errors.join('\n')).toMatch(/CORS|cross origin|Cross origin/i);
  await expect(page.locator('#out')).toHaveText('not loaded');
});
