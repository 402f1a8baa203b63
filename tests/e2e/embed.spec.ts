/** A lecturer's slide: the page in an iframe, driven by postMessage. */
import { test, expect } from './fixtures';
import type { Page } from '@playwright/test';

type Received = {
  type: string;
  page?: string;
  state?: Record<string, string>;
  height?: number;
  ignored?: { name: string; reason: string }[];
};

/** A host page, as a lecturer writes one: it logs every message and sizes the iframe from rotations:resize. */
async function host(page: Page, src: string, widthPx = 1000): Promise<void> {
  await page.route('**/host.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html lang="en"><title>host</title><body style="margin:0">
      <iframe id="demo" src="${src}" title="demo" style="width:${widthPx}px;height:300px;border:0;display:block"></iframe>
      <script>
        window.received = [];
        addEventListener('message', (e) => {
          window.received.push(e.data);
          if (e.data && e.data.type === 'rotations:resize') document.getElementById('demo').style.height = e.data.height + 'px';
        });
      </script></body></html>`,
    }),
  );
  await page.goto('host.html');
}
const received = (page: Page) => page.evaluate(() => (window as unknown as { received: Received[] }).received);
const send = (page: Page, message: unknown) =>
  page.evaluate(
    (m) => (document.getElementById('demo') as HTMLIFrameElement).contentWindow!.postMessage(m, '*'),
    message,
  );
const iframeHeight = (page: Page) =>
  page.evaluate(() => document.getElementById('demo')!.getBoundingClientRect().height);

test('embedded in a host page: set-state in, state and resize out', async ({ page }) => {
  await host(page, '/euler/?lang=en&embed=1');
  const frame = page.frameLocator('#demo');
  await expect(frame.getByRole('slider', { name: 'β' })).toBeVisible();
  await expect.poll(async () => (await received(page)).some((m) => m.type === 'rotations:resize')).toBe(true);
  await test.step('the first height it reports is the page’s own: no card counted before its first update or at a placeholder height', async () => {
    const heights = async () =>
      (await received(page)).flatMap((m) => (m.type === 'rotations:resize' ? [m.height!] : []));
    const frameBody = () =>
      page.frames()[1]!.evaluate(() => Math.ceil(document.body.getBoundingClientRect().height - 1 / 64));
    await expect.poll(async () => (await heights()).at(-1) === (await frameBody())).toBe(true);
    const reported = await heights();
    // the first report waits for the formulas (at most 3 s after KaTeX came): what follows is a fitted formula's line
    expect(Math.abs(reported[0]! - reported.at(-1)!), `heights reported: ${reported.join(', ')}`).toBeLessThan(120);
  });
  await send(page, { type: 'rotations:set-state', state: { euler: '5,90,15', conv: 'XYZ' } });
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
  await expect(frame.getByText('Gimbal lock: the outer and inner rings')).toBeVisible();
  await expect
    .poll(async () => (await received(page)).filter((m) => m.type === 'rotations:state').at(-1))
    // `to` is the default's canonical angles, computed: every digit of them (−80, 30, 150 to rounding) until they are kept as given
    .toEqual({
      type: 'rotations:state',
      page: 'euler',
      state: {
        conv: 'XYZ',
        euler: '5,90,15',
        to: expect.stringMatching(/^-80(\.0{10,}\d+)?,30(\.0{10,}\d+)?,(150|149\.9{10,}\d+)$/),
        t: '0.5',
      },
    });
  // garbage is answered, and changes nothing
  await send(page, { type: 'rotations:set-state', state: { euler: '<b>x</b>', tilt: 3, t: { no: 1 } } });
  await send(page, 'nonsense');
  await expect
    .poll(async () => (await received(page)).filter((m) => m.type === 'rotations:error').at(-1))
    .toEqual({
      type: 'rotations:error',
      page: 'euler',
      ignored: [
        {
          name: 't',
          reason:
            'expected a string, a finite number, a boolean or an array of finite numbers (nested arrays are read row by row)',
        },
        { name: 'euler', reason: expect.stringContaining('expected 3 numbers') },
        { name: 'tilt', reason: 'not a parameter of this page' },
      ],
    });
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
});

test('set-state takes arrays of numbers, and conv alone keeps the orientation as the select does', async ({ page }) => {
  await host(page, '/representations/?lang=en&embed=1&conv=XYZ&euler=10,20,30');
  const frame = page.frameLocator('#demo');
  await expect(frame.getByRole('slider', { name: 'β' })).toBeVisible();
  await send(page, { type: 'rotations:set-state', state: { euler: [5, 60, 15] } });
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('60.00');
  const q = await frame.getByLabel('q = (x, y, z, w)', { exact: true }).inputValue();
  await send(page, { type: 'rotations:set-state', state: { conv: 'zyx' } });
  await expect(frame.getByRole('combobox', { name: 'Convention' })).toHaveValue('zyx');
  await expect(frame.getByLabel('q = (x, y, z, w)', { exact: true })).toHaveValue(q); // the same rotation, other angles
  // extrinsic zyx is intrinsic XYZ read backwards: the angles swap ends
  await expect(frame.getByRole('textbox', { name: 'α (°)' })).toHaveValue('15.00');
  await expect(frame.getByRole('textbox', { name: 'γ (°)' })).toHaveValue('5.00');
  expect((await received(page)).filter((m) => m.type === 'rotations:error')).toEqual([]);
});

test('set-state takes a matrix as nested arrays, row by row, as its string form (item 20)', async ({ page }) => {
  await host(page, '/normals/?lang=en&embed=1');
  const frame = page.frameLocator('#demo');
  await expect(frame.getByRole('slider', { name: 'θ' })).toBeVisible();
  await send(page, {
    type: 'rotations:set-state',
    state: {
      m: [
        [1, 2, 0],
        [0, 0.5, 0],
        [0, 0, 1],
      ],
    },
  });
  await frame.locator('details.normals-m').evaluate((d) => void ((d as HTMLDetailsElement).open = true)); // the rows, in their details
  await expect(frame.getByRole('textbox', { name: 'Row 1' })).toHaveValue('1.0000, 2.0000, 0.0000');
  await expect(frame.getByRole('textbox', { name: 'Row 2' })).toHaveValue('0.0000, 0.5000, 0.0000');
  await expect
    .poll(async () => (await received(page)).filter((m) => m.type === 'rotations:state').at(-1)?.state?.m)
    .toBe('1,2,0,0,0.5,0,0,0,1');
  expect((await received(page)).filter((m) => m.type === 'rotations:error')).toEqual([]);
});

test('the embed height follows the content both ways when the host narrows and widens the iframe', async ({ page }) => {
  await host(page, '/euler/?lang=en&embed=1', 1000);
  const frame = page.frameLocator('#demo');
  await expect(frame.getByRole('slider', { name: 'β' })).toBeVisible();
  await expect(frame.locator('.formula:not(:has(.katex))')).toHaveCount(0); // typeset after the first frame: the height settles then
  await frame.locator('body').evaluate(() => document.fonts.ready);
  await expect.poll(() => iframeHeight(page)).toBeGreaterThan(300);
  let wide = 0;
  await expect
    .poll(async () => {
      const before = wide;
      wide = await iframeHeight(page);
      return wide === before;
    })
    .toBe(true); // settled
  await page.evaluate(() => void (document.getElementById('demo')!.style.width = '600px'));
  await expect.poll(() => iframeHeight(page)).toBeGreaterThan(wide + 100); // one column: taller
  await page.evaluate(() => void (document.getElementById('demo')!.style.width = '1000px'));
  await expect.poll(() => iframeHeight(page)).toBeLessThan(wide + 2); // and back: no blank band
  await expect.poll(() => iframeHeight(page)).toBeGreaterThan(wide - 2);
  const [htmlHeight, bodyHeight] = await page
    .frameLocator('#demo')
    .locator('body')
    .evaluate((b) => [document.documentElement.scrollHeight, b.getBoundingClientRect().height]);
  expect(htmlHeight - bodyHeight).toBeLessThan(2); // nothing below the content
});

test('copy embed code gives the iframe for the current state and language, compact for a slide or full', async ({
  page,
  context,
  baseURL,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('representations/?lang=fr&euler=1,2,3');
  await page.getByRole('button', { name: 'Copier le code d’intégration' }).click();
  await expect(page.getByText('Code d’intégration copié')).toBeVisible();
  const src = `${baseURL}representations/?conv=XYZ&amp;euler=1,2,3&amp;lang=fr&amp;embed=1`;
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(
    `<iframe src="${src}&amp;panels=compact" title="Une rotation, toutes les notations" width="100%" style="border:0;aspect-ratio:16/9" loading="lazy" allow="clipboard-write"></iframe>`,
  );
  await page.getByLabel(/^Compact/).uncheck();
  await page.getByRole('button', { name: 'Copier le code d’intégration' }).click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toMatch(
    new RegExp(
      `^<iframe src="${src.replace(/[.?]/g, '\\$&')}" title="Une rotation, toutes les notations" width="100%" height="\\d+" style="border:0"`,
    ),
  );
});

test('a compact embed in a narrow column (360 px) stacks the view above its controls at full size, not zoomed to unreadable text', async ({
  page,
}) => {
  await page.setViewportSize({ width: 360, height: 640 });
  await page.goto('euler/?lang=en&embed=1&panels=compact');
  await expect(page.locator('.viewport canvas')).toBeVisible();
  expect(await page.evaluate(() => document.documentElement.style.zoom)).toBe('');
  const label = await page
    .getByRole('slider', { name: 'α', exact: true })
    .evaluate((el) => parseFloat(getComputedStyle(el.closest('.card') ?? el).fontSize));
  expect(label).toBeGreaterThanOrEqual(13);
  const view = (await page.locator('.viewport').boundingBox())!;
  const slider = (await page.getByRole('slider', { name: 'α', exact: true }).boundingBox())!;
  expect(slider.y).toBeGreaterThan(view.y + view.height - 1); // below the view
  expect(view.width).toBeGreaterThan(300);
  await page.setViewportSize({ width: 800, height: 450 }); // a slide: the 1024 layout, zoomed
  await expect.poll(() => page.evaluate(() => document.documentElement.style.zoom)).toBe(String(800 / 1024));
});
