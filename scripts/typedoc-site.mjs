// TypeDoc plugin (typedoc.json): the API reference is part of the site at /api/, so every one of its
// pages links back to the gallery, relatively (the site works from any sub-folder of any host).
import { JSX } from 'typedoc';

/** @param {import('typedoc').Application} app */
export function load(app) {
  app.renderer.hooks.on('sidebar.begin', (context) =>
    JSX.createElement(
      'nav',
      { class: 'site-links', 'aria-label': 'Site' },
      JSX.createElement('a', { href: context.relativeURL('../') }, '← All pages (the gallery)'),
    ),
  );
}
