// `node scripts/make-icons.mjs`: the web manifest's icons (public/icons/, committed) drawn by Chromium from the site's
// mark, public/favicon.svg (three great circles: the axes' colours of src/ui/styles.css). Run it again when the mark
// changes. "any" icons: the mark on a white rounded square; "maskable": on the page colour to the edges, the mark
// inside the 80 % safe circle a launcher may crop to.
import { chromium } from '@playwright/test';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const mark = readFileSync(resolve(root, 'public/favicon.svg'), 'utf8');
const PAPER = '#f6f6f3'; // --paper, the manifest's background_color
const ICONS = [
  { file: 'icon-192.png', sizePx: 192, maskable: false },
  { file: 'icon-512.png', sizePx: 512, maskable: false },
  { file: 'maskable-512.png', sizePx: 512, maskable: true },
];

const browser = await chromium.launch({
  executablePath: existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined,
  args: ['--headless', '--no-sandbox', '--disable-gpu'],
});
try {
  for (const { file, sizePx, maskable } of ICONS) {
    const page = await browser.newPage({ viewport: { width: sizePx, height: sizePx } });
    // maskable: the mark within 60 % of the side (inside the safe circle of diameter 80 %); any: 84 % on a tile
    const tile = maskable
      ? `background:${PAPER};width:100%;height:100%`
      : `background:#fff;width:100%;height:100%;border-radius:18%`;
    const markPct = maskable ? 60 : 84;
    await page.setContent(
      `<body style="margin:0;background:transparent"><div style="${tile};display:grid;place-items:center">` +
        `<div style="width:${markPct}%;height:${markPct}%">${mark.replace('<svg ', '<svg width="100%" height="100%" ')}</div></div></body>`,
    );
    await page.screenshot({ path: resolve(root, 'public/icons', file), omitBackground: !maskable });
    await page.close();
  }
} finally {
  await browser.close();
}
process.stdout.write(`public/icons/: ${ICONS.map((i) => i.file).join(', ')}\n`);
