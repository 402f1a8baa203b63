// `npm test` runs its end-to-end tests in a real Chromium: without one, say so at once and how to get
// one, rather than fail with a stack trace after minutes of typechecking, unit tests and builds.
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

const SYSTEM_CHROMIUM = '/usr/bin/chromium'; // the one playwright.config.ts prefers
let bundled = '';
try {
  bundled = chromium.executablePath();
} catch {
  // no Playwright browser registered
}
if (!existsSync(SYSTEM_CHROMIUM) && !(bundled && existsSync(bundled))) {
  process.stderr
    .write(`No Chromium for the end-to-end tests (looked for ${SYSTEM_CHROMIUM} and Playwright's own browser).
Get one of them, then run npm test again:
  - Debian/Ubuntu:  sudo apt-get install chromium      (CI does this: .ci/run)
  - any system:     npx playwright install chromium
`);
  process.exit(1);
}
