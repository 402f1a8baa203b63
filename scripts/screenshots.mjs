// Screenshots of pages for a human look: node scripts/screenshots.mjs [url-path ...] (serves nothing: run `npm run preview` first).
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';

const base = process.env.BASE ?? 'http://127.0.0.1:4173/';
const paths = process.argv.slice(2).length
  ? process.argv.slice(2)
  : ['?lang=en', 'representations/?lang=en', 'representations/?lang=fr'];
const sizes = (process.env.SIZES ?? '1280x800').split(',').map((s) => s.split('x').map(Number));
mkdirSync('screenshots', { recursive: true });
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--disable-quic',
    '--no-first-run',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
  ],
});
for (const [width, height] of sizes) {
  const page = await browser.newPage({ viewport: { width, height } });
  page.on('console', (m) => console.log(`[console ${m.type()}] ${m.text()}`));
  page.on('pageerror', (e) => console.log(`[pageerror] ${e.message}`));
  for (const path of paths) {
    await page.goto(base + path);
    await page.waitForTimeout(800);
    const file = `screenshots/${path.replace(/[^a-z0-9]+/gi, '_') || 'index'}_${width}x${height}.png`;
    await page.screenshot({ path: file, fullPage: process.env.FULL === '1' });
    console.log(file);
  }
}
await browser.close();
