/**
 * A sheet as a SCORM package (issue 27), against scorm-again as the LMS: the builder's zip, unzipped and
 * framed by a host page whose `window.API` is scorm-again's Scorm12API; a right and a partly wrong answer give
 * the interactions, the partial score and the status expected; a reload (a new API loaded with what the first one kept, the
 * page's own storage emptied) brings the progress back from cmi.suspend_data.
 */
import { readFile } from 'node:fs/promises';
import { resolve } from 'node:path';
import { unzipSync, strFromU8 } from 'fflate';
import AxeBuilder from '@axe-core/playwright';
import { test, expect } from './fixtures';
import { generate } from '../../src/exercises';
import type { Frame, Page } from '@playwright/test';

const LMS = 'http://lms.test/';
const scormAgain = resolve(import.meta.dirname, '../../node_modules/scorm-again/dist/scorm12.min.js');

/** The LMS's page: scorm-again's SCORM 1.2 API on its window (loaded with `kept`, a first visit's data), the SCO framed. */
const hostPage = (kept: string) => `<!doctype html><html lang="en"><head><title>LMS</title>
<script src="scorm12.min.js"></script>
<script>
  window.API = new Scorm12API({ logLevel: 5, autocommit: false });
  const kept = ${kept};
  if (kept) window.API.loadFromJSON(kept);
</script></head>
<body><iframe title="SCO" src="sco/exercises.html" style="width: 1200px; height: 700px"></iframe></body></html>`;

/** The builder's “SCORM package” for two exercises at seed 5 with a pass mark of 90 %: its files. */
async function downloadPackage(page: Page): Promise<{ name: string; files: Record<string, Uint8Array> }> {
  await page.goto('exercises/?lang=en');
  for (const id of ['gimbal-lock', 'rodrigues'])
    await page
      .locator('.ex-list li')
      .filter({ has: page.locator(`a[href*="ex=${id}&"]`) })
      .getByRole('checkbox')
      .check();
  await page.getByLabel(/^Seed/).fill('5');
  await page.getByLabel(/^Pass mark/).fill('180');
  await expect(
    page.getByText('A pass mark is a percentage from 0 to 100 (up to 2 decimals), or nothing.'),
  ).toBeVisible();
  expect((await new AxeBuilder({ page }).include('.ex-builder').analyze()).violations).toEqual([]);
  await page.getByLabel(/^Pass mark/).fill('90');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'SCORM package' }).click(),
  ]);
  await expect(page.getByText('Package downloaded.')).toBeVisible();
  // said of the package made: another pass mark is another package
  await page.getByLabel(/^Pass mark/).fill('85');
  await expect(page.getByText('Package downloaded.')).toHaveCount(0);
  return {
    name: download.suggestedFilename(),
    files: unzipSync(new Uint8Array(await readFile((await download.path())!))),
  };
}

/** Serves the host page, scorm-again and the unzipped package at LMS, as an LMS's server would. */
async function serveLms(page: Page, files: Record<string, Uint8Array>, kept: () => string): Promise<void> {
  const script = await readFile(scormAgain);
  await page.route(`${LMS}**`, (route) => {
    const path = new URL(route.request().url()).pathname.slice(1);
    if (path === 'host.html') return route.fulfill({ contentType: 'text/html', body: hostPage(kept()) });
    if (path === 'scorm12.min.js') return route.fulfill({ contentType: 'text/javascript', body: script });
    const file = path.startsWith('sco/') ? files[path.slice(4)] : undefined;
    if (file) return route.fulfill({ contentType: 'text/html', body: Buffer.from(file) });
    return route.fulfill({ status: 404, body: '' });
  });
}

const sco = (page: Page): Frame => page.frame({ url: /\/sco\/exercises\.html/ })!;
const cmi = (page: Page) =>
  page.evaluate(() => (window as unknown as { API: { renderCMIToJSONObject(): unknown } }).API.renderCMIToJSONObject());

test('a SCORM package in scorm-again: interactions, score and status from two Checks; a reload keeps the progress', async ({
  page,
  consoleErrors,
}) => {
  const { name, files } = await downloadPackage(page);
  expect(name).toMatch(/^exercise-sheet-2-seed-5-[0-9a-z]+\.zip$/); // the sheet's key: two sheets, two names
  expect(Object.keys(files).sort()).toEqual(['exercises.html', 'imsmanifest.xml']);
  const manifest = strFromU8(files['imsmanifest.xml']!);
  expect(manifest).toContain('adlcp:scormtype="sco" href="exercises.html"');
  expect(manifest).toContain('<adlcp:masteryscore>90</adlcp:masteryscore>');

  let kept = 'null';
  await serveLms(page, files, () => kept);
  await page.goto(`${LMS}host.html`);
  await expect.poll(() => sco(page)?.locator('.ex-card h2').count()).toBe(2);
  const frame = sco(page);
  await expect(frame.locator('main h2').first()).toHaveText('A sheet of 2 exercises, seed 5');
  // the package's page has no way to make another package, nor another seed to report; no solutions (the builder's
  // box was left unticked); no switch that would reload it (the LMS's session would not survive); the site's links
  // open the site in a new window
  await expect(frame.getByRole('button', { name: 'SCORM package' })).toHaveCount(0);
  await expect(frame.getByRole('button', { name: 'Show the solution' })).toHaveCount(0);
  await expect(frame.getByRole('link', { name: 'Print view (without solutions)' })).toHaveAttribute(
    'href',
    /print=1&.*solutions=0|solutions=0&.*print=1/,
  );
  await expect(frame.getByRole('navigation', { name: 'Language' })).toHaveCount(0);
  const home = frame.locator('.site-header a.home');
  await expect(home).toHaveAttribute('href', /^http:\/\/127\.0\.0\.1:\d+\/\?lang=en/);
  await expect(home).toHaveAttribute('target', '_blank');
  const first = frame.locator('.ex-card').nth(0);
  const conv = /convention (\w{3})/.exec(await first.locator('.ex-statement').innerText())![1]!;
  await first.getByRole('textbox', { name: 'Answer' }).fill(new Set(conv.toUpperCase()).size === 3 ? '90' : '0');
  await first.getByRole('button', { name: 'Check' }).click();
  await expect(first.locator('.ex-verdict')).toHaveClass(/right/);
  // the concept page is not in the zip: its link is the online site's, in a new window (the LMS's frame stays)
  const concept = first.locator('.ex-concept a');
  await expect(concept).toHaveAttribute('href', /^http:\/\/127\.0\.0\.1:\d+\/euler\/\?lang=en&/);
  await expect(concept).toHaveAttribute('target', '_blank');
  const second = frame.locator('.ex-card').nth(1);
  // the right vector with its y off by 1: 2 of 3 entries right
  const [x, y, z] = generate('rodrigues', 5).answer as number[];
  const partly = `${x!.toFixed(4)}, ${(y! + 1).toFixed(4)}, ${z!.toFixed(4)}`;
  await second.getByRole('textbox', { name: 'Vector (x, y, z)' }).fill(partly);
  await second.getByRole('button', { name: 'Check' }).click();
  await expect(second.locator('.ex-verdict')).toHaveClass(/wrong/);
  await expect(second.locator('.ex-verdict')).toContainText('Score: 2/3 right (67%).');

  const { cmi: data } = (await cmi(page)) as {
    cmi: {
      core: { lesson_status: string; score: { raw: string; min: string; max: string } };
      suspend_data: string;
      interactions: Record<string, { id: string; type: string; student_response: string; result: string }>;
    };
  };
  expect(data.core.lesson_status).toBe('failed'); // (1 + 2/3) / 2 = 83.33 % < 90 %, both checked
  expect(data.core.score).toMatchObject({ raw: '83.33', min: '0', max: '100' });
  const interactions = Object.values(data.interactions).map(({ id, type, student_response, result }) => ({
    id,
    type,
    student_response,
    result,
  }));
  expect(interactions).toEqual([
    { id: 'gimbal-lock', type: 'fill-in', student_response: expect.stringMatching(/^(90|0)$/), result: 'correct' },
    { id: 'rodrigues', type: 'fill-in', student_response: partly, result: '0.6667' }, // 1.2's decimal result
  ]);

  // a reload: the LMS gives back what it kept; the page kept nothing in the browser (the next learner of a lab
  // machine would see it), so only suspend_data can restore
  kept = JSON.stringify({ suspend_data: data.suspend_data, core: { lesson_status: data.core.lesson_status } });
  expect(await frame.evaluate(() => localStorage.getItem('rotations:exercises-progress'))).toBeNull();
  await page.reload();
  await expect.poll(() => sco(page)?.locator('.ex-card h2').count()).toBe(2);
  const again = sco(page);
  await expect(again.getByText('1 of 2 solved on this sheet')).toBeVisible();
  await expect(again.locator('.ex-card').nth(0).locator('.ex-solved')).toHaveText('Solved for seed 5.');
  await expect(again.locator('.ex-card').nth(1).getByRole('textbox', { name: 'Vector (x, y, z)' })).toHaveValue(partly);
  await expect(again.locator('.ex-card').nth(1).locator('.ex-solved')).toHaveText(
    'Not solved yet; best score so far: 67%.',
  );
  // the package's page opened alone, outside any LMS: it says that nothing is recorded
  await page.goto(`${LMS}sco/exercises.html`);
  await expect(page.getByRole('status').filter({ hasText: 'No LMS was found around this page' })).toBeVisible();
  expect(consoleErrors).toEqual([]);
});
