/**
 * The gallery's pictures (issue 27): one per registered page, its default state as its "Download figure" draws it (a
 * screenshot of its main region for a page without a 3D view), made by scripts/make-gallery-pictures.mjs into
 * public/gallery/<id>.webp and committed; each with an alt text saying what it shows, in EN and FR.
 */
import type { MessageKey } from './i18n';

/**
 * The files' size in pixels: 16:9 as the figure, about 1.5× the card's width at 1280 px (≈ 300 CSS px), so that a
 * phone's card (≈ 330 px) and a 2× screen stay sharp enough; each file at most `maxBytes`, at WebP `quality`.
 */
export const GALLERY_PICTURE = { width: 480, height: 270, quality: 0.85, maxBytes: 20 * 1024 } as const;

/** The picture's path under public/ (and in the built site, beside the gallery's index.html). */
export const pictureFile = (pageId: string): string => `gallery/${pageId}.webp`;

/** What each page's picture shows, by page id (tests/unit/gallery-pictures.test.ts: every registered page has one). */
export const PICTURE_ALT: Readonly<Record<string, MessageKey>> = {
  representations: 'gallery.alt.representations',
  euler: 'gallery.alt.euler',
  'axis-angle': 'gallery.alt.axisAngle',
  quaternions: 'gallery.alt.quaternions',
  interpolation: 'gallery.alt.interpolation',
  affine: 'gallery.alt.affine',
  transforms: 'gallery.alt.transforms',
  camera: 'gallery.alt.camera',
  arcball: 'gallery.alt.arcball',
  normals: 'gallery.alt.normals',
  exercises: 'gallery.alt.exercises',
  lecturer: 'gallery.alt.lecturer',
};
