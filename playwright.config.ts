import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';

/**
 * End-to-end tests in a real Chromium against the built site (`dist/`, served by `vite preview`).
 * Debian's /usr/bin/chromium is used when it exists (CI installs it), else Playwright's own browser;
 * no browser is ever downloaded by the tests.
 */
const SYSTEM_CHROMIUM = '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];
// E2E_PORT and E2E_DIST let two checkouts (or two people) run the suite side by side.
const PORT = Number(process.env.E2E_PORT ?? 4179);
const DIST = resolve(import.meta.dirname, process.env.E2E_DIST ?? 'dist'); // absolute: Vite's root is src/

/** Chromium's launch options, with extra flags for a test that needs them (e.g. no WebGL). */
export function launchOptions(extraArgs: readonly string[] = []) {
  return {
    executablePath: existsSync(SYSTEM_CHROMIUM) ? SYSTEM_CHROMIUM : undefined,
    args: [...CHROMIUM_ARGS, ...extraArgs],
  };
} // not 4173, so a running `npm run preview` does not clash

export default defineConfig({
  testDir: 'tests/e2e',
  fullyParallel: true,
  workers: 2,
  retries: process.env.CI ? 1 : 0,
  timeout: 30_000,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 800 },
    launchOptions: launchOptions(),
    // issue 27: the site registers a service worker that downloads every page in idle time; a test would pay for
    // it in CPU (contexts are fresh per test, so no stale file could pass from one to another).
    // tests/e2e/pwa.spec.ts allows it.
    serviceWorkers: 'block',
  },
  webServer: {
    command: `npx vite preview --port ${PORT} --strictPort --bypass-lock --outDir ${DIST}`, // a preview left running for screenshots must not stop the tests
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
