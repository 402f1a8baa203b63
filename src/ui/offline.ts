/**
 * Issue 27, the site in a pocket: the service worker that keeps every page for offline use (vite.config.ts,
 * `siteOffline`: Workbox's precache), registered once the page is idle after its first frame, and the notice that
 * says a new deployment is waiting. The new version is used only when the reader presses Reload: never mid-lecture.
 */
import type { Translate } from '../i18n';
import { h } from './dom';
import { afterNextPaint, whenIdle } from './card-schedule';
import { notice } from './notices';

export interface OfflineOptions {
  readonly t: Translate;
  /** The site's root from this document: `./` from the gallery, `../` from a page (src/ui/links.ts). */
  readonly rootHref: string;
  /**
   * An embed (a lecturer's slide) or a frame: no notice. The waiting version is taken when every tab of the site has
   * been closed, or when a page of the site opened on its own is reloaded from its notice.
   */
  readonly quiet: boolean;
}

/**
 * The built site only: the dev server serves modules that change under it, and the offline single files open from
 * `file://`, where there is no service worker.
 */
const WITH_WORKER = import.meta.env.PROD && import.meta.env.MODE !== 'offline';

const REGISTER_WITHIN_MS = 5_000;

export function keepSiteOffline(o: OfflineOptions): void {
  if (!WITH_WORKER || !('serviceWorker' in navigator)) return;
  // after the first paint, in idle time (waited for up to 5 s: nothing is urgent here): registering, then the
  // precache's downloads, never delay the picture
  void afterNextPaint().then(() => whenIdle(() => void register(o), REGISTER_WITHIN_MS));
}

async function register(o: OfflineOptions): Promise<void> {
  const { Workbox } = await import('workbox-window');
  const scope = new URL(o.rootHref, window.location.href).href;
  const worker = new Workbox(new URL('sw.js', scope).href, { scope });
  if (!o.quiet)
    worker.addEventListener('waiting', (event) => {
      if (document.querySelector('.update-notice')) return;
      updateNotice(o.t, () => {
        const sw = event.sw;
        // already taken by another tab's Reload (its notice was pressed first): this page only has to reload
        if (!sw || sw.state === 'activated' || sw.state === 'redundant') return window.location.reload();
        // reloaded once the new worker is active (whether this page was controlled by the old one or, on a first
        // visit, by none): every file it loads is then the new version's
        sw.addEventListener('statechange', () => {
          if (sw.state === 'activated') window.location.reload();
        });
        worker.messageSkipWaiting();
      });
    });
  // refused (a private window, a browser or a test that blocks workers): the site works online as before, unkept
  await worker.register().catch(() => undefined);
}

/**
 * "New version — reload", fixed at the window's foot (the reader may be anywhere in the page) and early in the tab
 * order (after the skip link), with a Reload button and the notices' dismiss. A status: said once, not an alert.
 */
function updateNotice(t: Translate, reload: () => void): void {
  const text = h('span');
  const reloadButton = h('button', { type: 'button', class: 'primary', text: t('update.reload') });
  const el = notice(t, text, reloadButton);
  el.classList.add('update-notice');
  el.setAttribute('role', 'status');
  reloadButton.addEventListener('click', () => {
    reloadButton.disabled = true;
    reload();
  });
  const skip = document.querySelector('body > .skip');
  if (skip) skip.after(el);
  else document.body.prepend(el);
  text.textContent = t('update.ready'); // filled once in the page: a live region says what changes in it
}
