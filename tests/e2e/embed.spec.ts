/** A lecturer's slide: the page in an iframe, driven by postMessage. */
import { test, expect } from './fixtures';

test('embedded in a host page: set-state in, state and resize out', async ({ page }) => {
  await page.route('http://127.0.0.1:4179/host.html', (route) => route.fulfill({
    contentType: 'text/html',
    body: `<!doctype html><html lang="en"><title>host</title><body>
      <iframe id="demo" src="/euler/?lang=en&embed=1" title="demo" style="width:1000px;height:700px;border:0"></iframe>
      <script>
        window.received = [];
        addEventListener('message', (e) => window.received.push(e.data));
      </script></body></html>`,
  }));
  await page.goto('host.html');
  const frame = page.frameLocator('#demo');
  await expect(frame.getByRole('slider', { name: 'β' })).toBeVisible();
  await expect.poll(() => page.evaluate(() => (window as unknown as { received: { type: string }[] }).received.some((m) => m.type === 'rotations:resize'))).toBe(true);
  await page.evaluate(() => (document.getElementById('demo') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'rotations:set-state', state: { euler: '5,90,15', conv: 'XYZ' } }, '*'));
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
  await expect(frame.getByText('Gimbal lock: the outer and inner rings')).toBeVisible();
  await expect.poll(() => page.evaluate(() => (window as unknown as { received: { type: string; page?: string; state?: Record<string, string> }[] }).received
    .filter((m) => m.type === 'rotations:state').at(-1))).toEqual({ type: 'rotations:state', page: 'euler', state: { conv: 'XYZ', euler: '5,90,15', to: '-80,30,150', t: '0.5' } });
  // garbage messages are ignored
  await page.evaluate(() => (document.getElementById('demo') as HTMLIFrameElement).contentWindow!.postMessage({ type: 'rotations:set-state', state: { euler: '<b>x</b>' } }, '*'));
  await page.evaluate(() => (document.getElementById('demo') as HTMLIFrameElement).contentWindow!.postMessage('nonsense', '*'));
  await expect(frame.getByRole('textbox', { name: 'β (°)' })).toHaveValue('90.00');
});

test('copy embed code gives the iframe for the current state and language', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('representations/?lang=fr&euler=1,2,3');
  await page.getByRole('button', { name: 'Copier le code d’intégration' }).click();
  await expect(page.getByText('Code d’intégration copié')).toBeVisible();
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(code).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:4179\/representations\/\?conv=XYZ&amp;euler=1,2,3&amp;lang=fr&amp;embed=1"/);
});
