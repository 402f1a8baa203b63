/**
 * The gallery's list: every page of DESIGN.md in the lecture's order, each from its own meta.ts
 * (found by the glob).
 */
import type { PageMeta } from './ui/page';
import type { MessageKey } from './i18n';

const metas = import.meta.glob<{ meta: PageMeta }>('./pages/*/meta.ts', { eager: true });

/** The lecture's parts, in its order: the gallery's groups, and the order of the pages' previous/next links. */
export const PARTS: readonly { readonly title: MessageKey; readonly ids: readonly string[] }[] = [
  { title: 'part.rotations', ids: ['representations', 'euler', 'axis-angle', 'quaternions'] },
  { title: 'part.interpolation', ids: ['interpolation', 'affine'] },
  { title: 'part.transforms', ids: ['transforms', 'camera', 'arcball', 'normals'] },
  { title: 'part.exercises', ids: ['exercises'] },
];
const ORDER = PARTS.flatMap((part) => part.ids);

/** Every lecture page's meta, in the lecture's order. */
export function catalog(): PageMeta[] {
  // the lecture's pages only: the lecturer's page has a meta too, but is no step of the lecture
  return Object.values(metas)
    .map((m) => m.meta)
    .filter((meta) => ORDER.includes(meta.id))
    .sort((a, b) => ORDER.indexOf(a.id) - ORDER.indexOf(b.id));
}

/** The pages just before and after `id` in the lecture's order. */
export function lectureNeighbours(id: string): { previous: PageMeta | null; next: PageMeta | null } {
  const pages = catalog();
  const at = pages.findIndex((meta) => meta.id === id);
  return { previous: at > 0 ? pages[at - 1]! : null, next: at >= 0 && at < pages.length - 1 ? pages[at + 1]! : null };
}
