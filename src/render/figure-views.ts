/**
 * The 3D views "Download figure" can render: each view registers itself here when it is made
 * (src/render/viewport.ts), so the panel itself (src/ui/figure.ts) can load only when it is opened.
 */

import type { FigureBackground } from './figure';

/** A page's 3D view as "Download figure" sees it: `render` is null without WebGL. */
export interface FigureView {
  readonly el: HTMLElement;
  readonly render: ((width: number, height: number, background: FigureBackground) => HTMLCanvasElement) | null;
}

const views: FigureView[] = [];

export function registerFigureView(view: FigureView): void {
  views.push(view);
}

/** The view of the page now (a page may have rebuilt it). */
export function currentFigureView(): FigureView | null {
  return views.find((v) => v.el.isConnected) ?? null;
}
